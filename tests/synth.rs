//! Synthetic profiles: closed forms of the sine, and surrogates that keep
//! the spectrum of the profile they come from.

mod common;

use texroll::profile::{read_profile, ReadOptions};
use texroll::report::{metrics_report, AnalysisRequest};
use texroll::texture::synth::{sine_profile, surrogate, to_csv};

#[test]
fn a_synthetic_sine_reads_back_with_its_closed_form_metrics() {
    let p = sine_profile(0.016, 0.5e-3, 2.8, 2e-4).unwrap();
    let text = to_csv(&p, "test sine");
    let back = read_profile(text.as_bytes(), &ReadOptions::default()).unwrap();
    let m = metrics_report(&back, &AnalysisRequest::default()).unwrap();
    assert!((m.rms_mm - 0.5 / 2f64.sqrt()).abs() < 1e-4, "{}", m.rms_mm);
    assert!((m.rku.unwrap() - 1.5).abs() < 1e-3, "{:?}", m.rku);
    // L = 20 log10(A/√2 / 1 µm) in the 16 mm band.
    let k = m.spectrum.centre_wavelength_mm.iter().position(|&c| c == 16.0).unwrap();
    let expected = 20.0 * (0.5e-3 / 2f64.sqrt() / 1e-6).log10();
    assert!(
        (m.spectrum.level_db[k] - expected).abs() < 0.2,
        "{} vs {expected}",
        m.spectrum.level_db[k]
    );
    assert!(
        sine_profile(0.016, 0.5e-3, 2.8, 0.01).is_err(),
        "a spacing over λ/4 is refused"
    );
}

#[test]
fn surrogates_keep_the_spectrum_and_change_the_phases() {
    let original = read_profile(common::RANDOM_MACRO, &ReadOptions::default()).unwrap();
    let a = surrogate(&original, 1);
    let b = surrogate(&original, 2);
    assert_eq!(a.heights_m, surrogate(&original, 1).heights_m, "a seed is reproducible");
    assert_ne!(a.heights_m, b.heights_m);
    let req = AnalysisRequest::default();
    let (mo, ma) = (
        metrics_report(&original, &req).unwrap(),
        metrics_report(&a, &req).unwrap(),
    );
    assert!(
        (mo.rms_mm - ma.rms_mm).abs() < 0.01 * mo.rms_mm,
        "{} vs {}",
        mo.rms_mm,
        ma.rms_mm
    );
    // The defining property: the same Fourier amplitudes as the original
    // (after the seam trend both share), to rounding.
    let amplitudes = |h: &[f64]| {
        use rustfft::{num_complex::Complex, FftPlanner};
        let m = h.iter().sum::<f64>() / h.len() as f64;
        let mut buf: Vec<Complex<f64>> = h.iter().map(|z| Complex::new(z - m, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(h.len()).process(&mut buf);
        buf.iter().map(|c| c.norm()).collect::<Vec<f64>>()
    };
    let seamless = |p: &texroll::profile::Profile| {
        // The same seam trend as the road's: the line through the means of
        // the first and last tenth.
        let h = &p.heights_m;
        let k = (h.len() as f64 * 0.1).round() as usize;
        let (z0, z1) = (
            h[..k].iter().sum::<f64>() / k as f64,
            h[h.len() - k..].iter().sum::<f64>() / k as f64,
        );
        let slope = (z1 - z0) / (h.len() - k) as f64;
        h.iter()
            .enumerate()
            .map(|(i, z)| z - slope * i as f64)
            .collect::<Vec<f64>>()
    };
    let (fo, fa) = (amplitudes(&seamless(&original)), amplitudes(&a.heights_m));
    let scale = fo.iter().cloned().fold(0.0, f64::max);
    assert!(fo.iter().zip(&fa).skip(1).all(|(x, y)| (x - y).abs() < 1e-9 * scale));
    // The bands that carry the texture keep their ISO level within 1.5 dB (the Hann-windowed estimate of one
    // realisation varies with the phases); the
    // weaker ones are set by the Hann window's leakage from the strong ones,
    // which depends on the phases.
    let top = mo.spectrum.level_db.iter().cloned().fold(f64::MIN, f64::max);
    for ((c, lo), la) in mo
        .spectrum
        .centre_wavelength_mm
        .iter()
        .zip(&mo.spectrum.level_db)
        .zip(&ma.spectrum.level_db)
    {
        if *lo > top - 10.0 {
            assert!((lo - la).abs() < 1.5, "{c} mm: band levels {lo} vs {la}");
        }
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let corr = {
        let (x, y) = (&original.heights_m, &a.heights_m);
        let (mx, my) = (mean(x), mean(y));
        let sxy: f64 = x.iter().zip(y).map(|(p, q)| (p - mx) * (q - my)).sum();
        let sxx: f64 = x.iter().map(|p| (p - mx).powi(2)).sum();
        let syy: f64 = y.iter().map(|q| (q - my).powi(2)).sum();
        sxy / (sxx * syy).sqrt()
    };
    assert!(corr.abs() < 0.2, "the surrogate is a different profile: r = {corr}");
}

#[test]
fn a_measured_roads_mega_texture_laid_on_a_category_keeps_its_macro_texture() {
    // The mega bands take the reference's levels shifted by the macro
    // levels' difference (texroll::texture::mega); the macro bands stay.
    use texroll::texture::category::{synthesize, Category};
    use texroll::texture::mega::lay_mega_texture;
    use texroll::texture::texture_spectrum;
    let reference = texroll::profile::read_profile(common::CAPTIF_STATION1, &Default::default()).unwrap();
    let recipe = Category::parse("SMA").unwrap().recipe();
    let sma = synthesize(&recipe, 1, 2.8, 2e-4).unwrap();
    let laid = lay_mega_texture(&sma, &reference).unwrap();
    let spectrum = |p: &texroll::profile::Profile| texture_spectrum(&p.heights_m, p.spacing_m);
    let (before, after, other) = (spectrum(&sma), spectrum(&laid.profile), spectrum(&reference));
    assert!(laid.bands.len() >= 8, "{:?}", laid.bands);
    for &(nominal, _, target, level) in &laid.bands {
        assert!((level - target).abs() < 0.3, "{nominal} mm: {level} dB vs {target} dB");
    }
    let gap = |s: &texroll::texture::Spectrum| s.lma_db.unwrap() - s.lme_db.unwrap();
    assert!(
        gap(&before) > 10.0,
        "the synthesized SMA lacks mega texture: {}",
        gap(&before)
    );
    // Lme carries the bands both spectra have (the reference is 1.8 m, so
    // not its 500 mm band): within 0.5 dB of the reference's gap.
    assert!(
        (gap(&after) - gap(&other)).abs() < 0.5,
        "{} vs {}",
        gap(&after),
        gap(&other)
    );
    // The 1.8 m reference has no 500 mm band: that one is left, and named.
    assert_eq!(laid.unscaled_mm, vec![500.0]);
    // A sine's mega bands hold only its leakage: refused, not laid.
    let sine = texroll::texture::synth::sine_profile(0.01, 1e-3, 2.8, 2e-4).unwrap();
    let refused = lay_mega_texture(&sine, &reference).unwrap_err().to_string();
    assert!(refused.contains("leakage"), "{refused}");
    for (a, b) in before.bands.iter().zip(&after.bands) {
        if a.centre_wavelength_mm <= 40.0 {
            assert!(
                (a.level_db - b.level_db).abs() < 0.2,
                "{} mm moved",
                a.centre_wavelength_mm
            );
        }
    }
}
