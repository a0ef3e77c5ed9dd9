//! Long roads rolled along once (src/rolling/along.rs): real lengths with
//! metre-scale unevenness meet the load in every segment, and a periodic
//! road gives per segment what the repeated-profile method gives.
#![cfg(not(target_arch = "wasm32"))]

use texroll::profile::Profile;
use texroll::report::run_profile;
use texroll::texture::category::{synthesize, Category};
use texroll::texture::synth::{iso8608_gd_n0_m3, iso8608_unevenness};
use texroll::RrcRequest;

/// A synthesized SMA 0/11 at 1 mm with ISO 8608 class B unevenness added.
fn uneven_road(length_m: f64, seed: u64) -> Profile {
    let mut p = synthesize(&Category::Sma.recipe(), seed, length_m, 1e-3).unwrap();
    let wave = iso8608_unevenness(iso8608_gd_n0_m3('B').unwrap(), p.len(), p.spacing_m, seed);
    p.heights_m.iter_mut().zip(&wave).for_each(|(z, w)| *z += w);
    p
}

fn assert_every_segment_meets_the_load(length_m: f64, segments: usize) {
    let road = uneven_road(length_m, 7);
    let request = RrcRequest::default();
    let r = run_profile(&road, &request, &mut |_| true).unwrap();
    assert_eq!(r.segments.len(), segments);
    // The filter took metres-scale waves of millimetres out first.
    let u = r.unevenness.as_ref().unwrap();
    assert!(u.removed_rms_mm > 2.0, "{u:?}");
    for s in &r.segments {
        assert!(
            s.load_error.abs() <= 0.005,
            "segment {:.1}-{:.1} m: load error {:+.3} %",
            s.start_m,
            s.end_m,
            100.0 * s.load_error
        );
        assert!(s.converged && s.grid_clear && s.rrc_texture > 0.0, "{s:?}");
    }
    assert!(r.converged && r.failure.is_none(), "{:?}", r.failure);
    // Each metre once: the measured steps cover the profile.
    let end = r.segments.last().unwrap().end_m;
    assert!((end - road.length_m()).abs() < 0.01, "{end} of {}", road.length_m());
}

#[test]
fn a_20_m_profile_with_class_b_unevenness_meets_the_load_in_every_segment() {
    assert_every_segment_meets_the_load(20.0, 2);
}

#[test]
fn a_100_m_profile_with_class_b_unevenness_meets_the_load_in_every_segment() {
    assert_every_segment_meets_the_load(100.0, 10);
}

#[test]
fn segments_of_a_periodic_road_agree_with_the_repeated_profile() {
    // The bundled random macrotexture laid end to end over 20 m at least.
    let one = texroll::profile::read_profile(
        include_bytes!("../www/samples/generated_random_macrotexture.txt"),
        &Default::default(),
    )
    .unwrap();
    let period = one.heights_m.len() - 1;
    let tiles = (20.0 / one.length_m()).ceil() as usize;
    let heights: Vec<f64> = (0..tiles * period + 1).map(|i| one.heights_m[i % period]).collect();
    let tiled = Profile::from_heights(one.spacing_m, heights, "tiled");
    let mut request = RrcRequest::default();
    request.run.measured_windows = 4;
    let repeated = run_profile(&one, &request, &mut |_| true).unwrap();
    let se = repeated.rrc_texture_standard_error.unwrap();
    let along = run_profile(&tiled, &RrcRequest::default(), &mut |_| true).unwrap();
    assert_eq!(along.segments.len(), 2);
    eprintln!(
        "repeated {:.4e} ± {:.1e}; along {:?}",
        repeated.rrc_texture,
        se,
        along
            .segments
            .iter()
            .map(|s| (s.rrc_texture, s.rrc_texture_standard_error))
            .collect::<Vec<_>>()
    );
    for s in &along.segments {
        // Within the repeated method's window noise (3 standard errors) plus
        // the along run's own (its segment's standard error).
        let allowed = 3.0 * (se.powi(2) + s.rrc_texture_standard_error.unwrap().powi(2)).sqrt();
        assert!(
            (s.rrc_texture - repeated.rrc_texture).abs() <= allowed,
            "segment {:.1}-{:.1} m: {:.4e} vs repeated {:.4e} ± {:.1e}",
            s.start_m,
            s.end_m,
            s.rrc_texture,
            repeated.rrc_texture,
            se
        );
    }
}
