//! The synthesized surface categories (texture::category): what the seed and
//! the standards say of the surfaces, checked on the profiles, and the
//! seed's regression of RRC on RMS over the six conventional categories.

use texroll::report::{metrics_report, AnalysisRequest, MetricsReport, RrcRequest};
use texroll::stats::regression::linear_fit;
use texroll::texture::category::{synthesize, Category};
use texroll::texture::synth::to_csv;
use texroll::texture::MpdOptions;

const LENGTH_M: f64 = 2.8;
const SPACING_M: f64 = 2e-4;

/// Metrics with the spike constant α = 6, captif-slp's advice for coarse
/// surfaces: the chip flanks of open mixes are steeper than α = 3 allows.
fn metrics(category: Category, seed: u64) -> MetricsReport {
    let p = synthesize(&category.recipe(), seed, LENGTH_M, SPACING_M).unwrap();
    let mut req = AnalysisRequest::default();
    req.texture.mpd = MpdOptions {
        spike_alpha: 6.0,
        ..MpdOptions::default()
    };
    metrics_report(&p, &req).unwrap()
}

#[test]
fn iso_surface_has_the_mpd_of_iso_10844() {
    // ISO 10844:2011 prescribes MPD 0.5 ± 0.2 mm; the dense mixes' mortar
    // depth was set once to its centre, so this checks that calibration
    // (ten seeds, as when it was set) and the seed-to-seed spread.
    let mpd: Vec<f64> = (1..=10).map(|s| metrics(Category::Iso, s).mpd_mm.unwrap()).collect();
    let mean = mpd.iter().sum::<f64>() / mpd.len() as f64;
    assert!((mean - 0.5).abs() < 0.02, "mean MPD {mean}");
    assert!(mpd.iter().all(|m| (m - 0.5).abs() < 0.2), "{mpd:?}");
}

#[test]
fn conventional_surfaces_skew_down_and_dressings_less() {
    // M+P report §7.1.1, fig. 25: conventional surfaces have negative Rsk
    // (pits between chips), surface dressings a skewness near zero. Rsk is
    // not an input of the synthesis, so this tests the construction.
    let rsk = |c: Category| (1..=3).map(|s| metrics(c, s).rsk.unwrap()).sum::<f64>() / 3.0;
    let dressing = rsk(Category::Dressing);
    for &c in Category::CONVENTIONAL {
        let r = rsk(c);
        assert!(r < -0.3, "{}: Rsk {r}", c.name());
        assert!(dressing > r + 0.2, "dressing Rsk {dressing} vs {} {r}", c.name());
    }
}

#[test]
fn spectrum_peaks_at_the_chip_size() {
    // Macro texture is formed by the individual chippings (M+P report table
    // II): the highest 1/3-octave band lies between the chip fraction's
    // smallest size and twice its largest (a chip and the gap after it).
    for c in Category::ALL {
        let r = c.recipe();
        let m = metrics(c, 1);
        let (k, _) = m
            .spectrum
            .level_db
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap();
        let peak_mm = m.spectrum.centre_wavelength_mm[k];
        assert!(
            (r.chip_min_mm..=2.0 * r.chip_max_mm).contains(&peak_mm),
            "{}: peak at {peak_mm} mm for chips {}/{}",
            c.name(),
            r.chip_min_mm,
            r.chip_max_mm
        );
    }
}

#[test]
fn a_category_file_reads_back_as_the_same_profile() {
    let p = synthesize(&Category::Dpac.recipe(), 7, 0.5, SPACING_M).unwrap();
    let text = to_csv(&p, "test");
    let back = texroll::profile::read_profile(text.as_bytes(), &Default::default()).unwrap();
    assert_eq!(back.heights_m.len(), p.heights_m.len());
    let worst = p
        .heights_m
        .iter()
        .zip(&back.heights_m)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "the file keeps heights to 1 nm: {worst}");
    assert!(
        synthesize(&Category::Tla.recipe(), 1, 0.5, 1e-3).is_err(),
        "spacing over d/4 refused"
    );
}

#[test]
fn rrc_grows_with_rms_over_the_six_conventional_categories() {
    // MODEL.md / seed fig. 3.13: RRC rises linearly with RMS over the
    // conventional surfaces (measured slope 0.78e-3 per mm). Two seeds per
    // category, the default tyre, tread and operating point; nothing set
    // for this test. The slope is printed for the README.
    let cases: Vec<(Category, u64)> = Category::ALL.iter().flat_map(|&c| [(c, 1), (c, 2)]).collect();
    let request = RrcRequest::default();
    let run = |&(c, seed): &(Category, u64)| {
        let p = synthesize(&c.recipe(), seed, LENGTH_M, SPACING_M).unwrap();
        let text = to_csv(&p, c.name());
        let r = texroll::rolling_resistance(text.as_bytes(), &request, &mut |_| true).unwrap();
        assert!(r.result.converged, "{} seed {seed}", c.name());
        (c, r.metrics.rms_mm, r.result.rrc_texture)
    };
    let half = cases.len() / 2;
    let results: Vec<(Category, f64, f64)> = std::thread::scope(|s| {
        let first = s.spawn(|| cases[..half].iter().map(run).collect::<Vec<_>>());
        let mut second: Vec<_> = cases[half..].iter().map(run).collect();
        let mut all = first.join().unwrap();
        all.append(&mut second);
        all
    });
    let conventional: Vec<&(Category, f64, f64)> = results.iter().filter(|r| r.0 != Category::Dressing).collect();
    let x: Vec<f64> = conventional.iter().map(|r| r.1).collect();
    let y: Vec<f64> = conventional.iter().map(|r| r.2).collect();
    let fit = linear_fit(&x, &y).unwrap();
    println!(
        "six categories x 2 seeds: slope {:.3e} per mm RMS, intercept {:.3e}, R² {:.3}",
        fit.slope, fit.intercept, fit.r_squared
    );
    // The trend is significant: a positive slope whose two-sided p-value is
    // below 1 %. (R² was 0.89 on the pinned belt and is 0.76 on the belt on
    // its sidewalls, docs/validation.md: the categories' seed-to-seed
    // spread, not the trend, sets it.)
    assert!(fit.slope > 0.0 && fit.p_slope.unwrap() < 0.01, "{fit:?}");
    // The seed's dressings lie above the conventional trend (fig. 23 of the
    // measurement report): more RRC than their RMS predicts.
    for r in results.iter().filter(|r| r.0 == Category::Dressing) {
        let predicted = fit.intercept + fit.slope * r.1;
        assert!(r.2 > predicted, "dressing {} vs trend {predicted}", r.2);
    }
}
