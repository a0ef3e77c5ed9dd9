//! Texture across the tread (issue 29): the lateral statistics of the real
//! transverse profiles of ../shared/data (src/texture/lateral.rs), and the
//! 3D run against how alike the lines are across
//! (src/texture/correlated_area.rs; docs/validation.md, "Texture across
//! the tread").
#![cfg(not(target_arch = "wasm32"))]

use texroll::profile::transverse::read_transverse;
use texroll::profile::{read_profile, Profile};
use texroll::report::{run_profile, run_surface};
use texroll::texture::category::Category;
use texroll::texture::category_area::synthesize_area;
use texroll::texture::chip_tilt::TiltLaw;
use texroll::texture::correlated_area::laterally_correlated;
use texroll::texture::lateral::{lateral_stats, lateral_stats_below};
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

fn real_transverse_lines() -> (Vec<Vec<f64>>, f64) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/captif_transverse_cpx_demo.csv"
    );
    let t = read_transverse(&std::fs::read_to_string(path).unwrap()).unwrap();
    (t.lines, t.spacing_m)
}

/// Half the real lines' variance across is waves longer than 50 mm, and most
/// of that is one shape on all nine lines, whose macrotexture (below 50 mm)
/// is independent from line to line (docs/studies/lateral_band.sh). Below 50 mm the lines decorrelate
/// across within 1.53 mm, where the long waves in gave 11.15 mm, and their
/// tops spread half as much. The values docs/validation.md reports
/// (`texroll lateral --cutoff-mm 50` of the file).
#[test]
fn the_real_lines_long_waves_are_one_shape_across_and_their_macrotexture_decorrelates_fast() {
    let (lines, spacing_m) = real_transverse_lines();
    let (band, long) = lateral_stats_below(&lines, spacing_m, 10e-3, 50e-3).unwrap();
    assert!((band.correlation_length_mm.unwrap() - 1.53).abs() < 0.01, "{band:?}");
    assert!((band.tops_spread_mm - 0.125).abs() < 0.001, "{band:?}");
    assert!((long.variance_share - 0.53).abs() < 0.01, "{long:?}");
    assert!((long.common_shape_share.unwrap() - 0.80).abs() < 0.01, "{long:?}");
    // The band's lines are independent: no shape common to them.
    assert!(long.kept_common_shape_share.unwrap().abs() < 0.05, "{long:?}");
    let all = lateral_stats(&lines, spacing_m, 10e-3).unwrap();
    assert!(band.correlation_length_mm.unwrap() < 0.2 * all.correlation_length_mm.unwrap());
    assert!(band.tops_spread_mm < 0.5 * all.tops_spread_mm, "{band:?} {all:?}");
}

/// Below 50 mm, where the real road's long waves are out, the synthesized
/// categories' areas decorrelate across at 0.55-1.1 times the real road's
/// length, at level chips and at the measured tilt (ISO 0.62, SMA 0.95-0.97,
/// PAC 0.99-1.02; the docs' areas: 0.5 m × 200 mm at 0.5 mm, seed 1, every
/// line across): the areas' lateral length is the real one's order
/// (docs/validation.md, "The long waves across").
#[test]
fn the_synthesized_areas_decorrelate_across_as_the_real_road_below_50_mm() {
    let (lines, spacing_m) = real_transverse_lines();
    let (real, _) = lateral_stats_below(&lines, spacing_m, 10e-3, 50e-3).unwrap();
    let real_mm = real.correlation_length_mm.unwrap();
    for category in [Category::Iso, Category::Sma, Category::Pac] {
        for law in [TiltLaw::LEVEL, TiltLaw::MEASURED] {
            let (area, _) = synthesize_area(&category.recipe(), law, 1, 0.5, 0.2, 0.5e-3, 0.5e-3).unwrap();
            let across: Vec<Vec<f64>> = (0..area.nx).map(|ix| area.across(ix)).collect();
            let (band, _) = lateral_stats_below(&across, 0.5e-3, 10e-3, 50e-3).unwrap();
            let ratio = band.correlation_length_mm.unwrap() / real_mm;
            assert!((0.55..1.1).contains(&ratio), "{category:?} {law:?}: {band:?}");
        }
    }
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

#[test]
fn the_real_data_area_is_built_around_the_measured_line_and_its_alike_limit_is_the_lines_2d_run() {
    use texroll::texture::correlated_area::around_measured_line;
    // The measured chip seal itself as the centre line (issue 29's
    // real-data area), resampled as `synth --grid-mm 0.5` reads it.
    let line = read_profile(
        include_bytes!("../www/samples/captif_chipseal_station1.dat"),
        &texroll::profile::ReadOptions {
            grid: texroll::profile::GridChoice::SpacingMm(0.5),
            ..Default::default()
        },
    )
    .unwrap();
    let request = RrcRequest::default();
    let area = around_measured_line(&line, f64::INFINITY, 0.2, 2e-3, 1, f64::INFINITY).unwrap();
    let (alike, _) = run_surface(&area, &request, &mut |_| true).unwrap();
    let two_d = run_profile(&line, &request, &mut |_| true).unwrap();
    assert!(
        ((alike.rrc_texture - two_d.rrc_texture) / two_d.rrc_texture).abs() < 1e-12,
        "{} vs {}",
        alike.rrc_texture,
        two_d.rrc_texture
    );
    // The same with the indentation's loss law, whose memory the extrusion
    // must carry as the 2D run does.
    let lossy = RrcRequest {
        run: texroll::rolling::RunParams {
            tread: texroll::contact::TreadParams {
                indentation: texroll::contact::IndentationLoss::ConstantLoss { loss_factor: 0.2 },
                ..Default::default()
            },
            ..Default::default()
        },
        ..Default::default()
    };
    let (alike, _) = run_surface(&area, &lossy, &mut |_| true).unwrap();
    let two_d_lossy = run_profile(&line, &lossy, &mut |_| true).unwrap();
    assert!(
        ((alike.rrc_texture - two_d_lossy.rrc_texture) / two_d_lossy.rrc_texture).abs() < 1e-12,
        "{} vs {}",
        alike.rrc_texture,
        two_d_lossy.rrc_texture
    );
    // At ℓ = 24 mm, the length that reads as the real transverse profiles'
    // apparent 11.15 mm (docs/validation.md), the lines differ and the
    // belt's loss falls: seed 1 keeps 0.60 of the line's 2D run.
    let real = around_measured_line(&line, 24e-3, 0.2, 2e-3, 1, f64::INFINITY).unwrap();
    let centre = real.line(real.ny / 2);
    assert!(centre.iter().zip(&line.heights_m).all(|(a, b)| (a - b).abs() < 1e-15));
    let (r, _) = run_surface(&real, &request, &mut |_| true).unwrap();
    assert!(r.converged, "{:?}", r.failure);
    let kept = r.rrc_texture / two_d.rrc_texture;
    assert!((0.45..0.8).contains(&kept), "{kept}");
}
