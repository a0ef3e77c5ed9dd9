//! Texture across the tread (issue 29): the lateral statistics of the real
//! transverse profiles of ../shared/data (src/texture/lateral.rs), and the
//! 3D run against how alike the lines are across
//! (src/texture/correlated_area.rs; docs/validation.md, "Texture across
//! the tread").
#![cfg(not(target_arch = "wasm32"))]

use texroll::profile::transverse::read_transverse;
use texroll::profile::{read_profile, Profile};
use texroll::report::{run_profile, run_surface};
use texroll::texture::correlated_area::laterally_correlated;
use texroll::texture::lateral::lateral_stats;
use texroll::texture::synth::surrogate;
use texroll::RrcRequest;

#[test]
fn the_real_transverse_profiles_have_their_stated_rms_and_tops_off_one_plane() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/captif_transverse_cpx_demo.csv"
    );
    let t = read_transverse(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert_eq!(t.lines.len(), 9);
    assert!((t.spacing_m - 0.305e-3).abs() < 1e-9, "{}", t.spacing_m);
    // ../shared/data/README.md: RMS 0.31-0.40 mm per line after detrending.
    for line in &t.lines {
        let one = lateral_stats(std::slice::from_ref(line), t.spacing_m, 10e-3).unwrap();
        assert!(
            (0.31..=0.40).contains(&((one.rms_mm * 100.0).round() / 100.0)),
            "{one:?}"
        );
    }
    let all = lateral_stats(&t.lines, t.spacing_m, 10e-3).unwrap();
    // The values docs/validation.md reports (`texroll lateral` of the file).
    assert!((all.correlation_length_mm.unwrap() - 11.15).abs() < 0.01, "{all:?}");
    assert!((all.tops_spread_mm - 0.285).abs() < 0.001, "{all:?}");
    // Stone tops of a real road do not lie in one plane: their spread is of
    // the order of the texture's own RMS.
    assert!(all.tops_spread_mm > 0.5 * all.rms_mm, "{all:?}");
}

fn sample() -> Profile {
    read_profile(
        include_bytes!("../www/samples/generated_random_macrotexture.txt"),
        &Default::default(),
    )
    .unwrap()
}

#[test]
fn the_3d_run_is_the_2d_run_when_the_lines_are_alike_and_falls_as_they_decorrelate() {
    let line = sample();
    let request = RrcRequest::default();
    let three_d = |l_m: f64| {
        let area = laterally_correlated(&line, l_m, 0.22, 5e-3, 1, f64::INFINITY).unwrap();
        let (r, _) = run_surface(&area, &request, &mut |_| true).unwrap();
        assert!(r.converged, "{l_m}: {:?}", r.failure);
        r.rrc_texture
    };
    let two_d = run_profile(&surrogate(&line, 1), &request, &mut |_| true)
        .unwrap()
        .rrc_texture;
    // ℓ = ∞ is the extrusion of the first line: its 2D run.
    let alike = three_d(f64::INFINITY);
    assert!(((alike - two_d) / two_d).abs() < 1e-12, "{alike} vs {two_d}");
    // Less alike across, less loss: the columns' strips no longer lift the
    // belt together (docs/validation.md).
    let (wide, narrow) = (three_d(50e-3), three_d(5e-3));
    assert!(narrow < wide && wide < alike, "{narrow} < {wide} < {alike}");
    assert!(narrow / alike < 0.5, "{}", narrow / alike);
}
