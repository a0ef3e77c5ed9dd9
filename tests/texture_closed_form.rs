//! Texture metrics of profiles whose metrics follow in closed form.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use texroll::profile::Profile;
use texroll::texture::{amplitude_metrics, mean_profile_depth, texture_spectrum, MpdOptions};

const DX_MM: f64 = 0.5;

/// A profile whose samples sit at x = 0.5, 1.0, … mm, so that every 100 mm
/// baseline holds exactly 200 samples, as ISO 13473-1 lays them.
fn profile(heights_mm: Vec<f64>) -> Profile {
    let mut p = Profile::from_heights(DX_MM * 1e-3, heights_mm.iter().map(|z| z * 1e-3).collect(), "test");
    p.start_m = DX_MM * 1e-3;
    p
}

/// A cos of wavelength λ even about the centre of every baseline (x = 50.25
/// mm + 100 k), so that slope suppression and the mean remove nothing.
fn cosine(a_mm: f64, lambda_mm: f64, segments: usize) -> Vec<f64> {
    (1..=segments * 200)
        .map(|i| a_mm * (2.0 * PI * (i as f64 * DX_MM - 50.25) / lambda_mm).cos())
        .collect()
}

/// A square wave of `period` samples, even about every baseline centre
/// (sample 100.5 of each 200), like `cosine`.
fn square(a_mm: f64, period: usize, segments: usize) -> Vec<f64> {
    (1..=segments * 200)
        .map(|i| a_mm * (2.0 * PI * (i as f64 - 100.5) / period as f64).cos().signum())
        .collect()
}

/// |H|² of the zero-phase second-order Butterworth at wavelength λ (bilinear
/// transform): the gain the ISO 13473-1 low-pass applies to a sine.
fn butterworth_power_gain(lambda_mm: f64) -> f64 {
    let r = (PI * DX_MM / lambda_mm).tan() / (PI * DX_MM / 2.4).tan();
    1.0 / (1.0 + r.powi(4))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn sine_amplitude_metrics() {
    let a = 1.5;
    let m = amplitude_metrics(&profile(cosine(a, 10.0, 8)).heights_m).unwrap();
    assert!(close(m.rms_mm, a / 2f64.sqrt(), 1e-9), "RMS {}", m.rms_mm);
    // Ra of a cosine sampled at the midpoints of P = 20 intervals a period:
    // Σ|cos| in closed form is 2A / (P sin(π/P)) (→ 2A/π as P → ∞).
    let p = 20.0;
    assert!(close(m.ra_mm, 2.0 * a / (p * (PI / p).sin()), 1e-9), "Ra {}", m.ra_mm);
    assert!(m.rsk.abs() < 1e-9, "Rsk {}", m.rsk);
    assert!(close(m.rku, 1.5, 1e-9), "Rku {}", m.rku);
}

#[test]
fn sine_mpd_is_the_filtered_sampled_peak() {
    let (a, lambda) = (1.0, 10.0);
    let r = mean_profile_depth(&profile(cosine(a, lambda, 8)), &MpdOptions::default()).unwrap();
    // Peaks of the cos fall 0.25 mm beside the samples: cos(2π 0.25/λ).
    let expected = a * butterworth_power_gain(lambda) * (2.0 * PI * 0.25 / lambda).cos();
    assert_eq!(r.total_segments, 8);
    assert_eq!(r.valid_segments, 8);
    assert_eq!(r.spike_points, 0);
    // Inner baselines are free of the filter's end transients.
    for s in &r.segments[1..7] {
        assert!(close(s.msd_mm, expected, 1e-9), "MSD {} vs {expected}", s.msd_mm);
    }
    assert!(close(r.mpd_mm.unwrap(), expected, 2e-3));
}

#[test]
fn square_wave_amplitude_and_mpd() {
    let a = 2.0;
    let p = profile(square(a, 20, 6));
    let m = amplitude_metrics(&p.heights_m).unwrap();
    assert!(close(m.rms_mm, a, 1e-9) && close(m.ra_mm, a, 1e-9));
    assert!(m.rsk.abs() < 1e-9 && close(m.rku, 1.0, 1e-9));
    let unfiltered = MpdOptions {
        lowpass_cutoff_mm: None,
        ..MpdOptions::default()
    };
    // Steps of 2A = 4 mm over 0.5 mm exceed α Δx = 1.5 mm: spikes, by the
    // standard's rule, are removed; with α large enough they stay.
    let no_spikes = MpdOptions {
        spike_alpha: 20.0,
        ..unfiltered.clone()
    };
    let r = mean_profile_depth(&p, &no_spikes).unwrap();
    for s in &r.segments {
        assert!(close(s.msd_mm, a, 1e-3), "MSD {}", s.msd_mm);
    }
    let r = mean_profile_depth(&p, &unfiltered).unwrap();
    assert_eq!(r.valid_segments, 0, "every step is a spike: > 5 % of each baseline");
}

#[test]
fn filtered_square_wave_peak_follows_its_fourier_series() {
    // Low-passed, the sampled square wave is the sum of its DFT harmonics n
    // times |H|² at λ/n; its sampled maximum is the MSD of every inner
    // baseline. The reference filters in the frequency domain, the code in
    // the time domain.
    let (a, period) = (0.5, 40usize); // 20 mm; steps of 1 mm < α Δx
    let r = mean_profile_depth(&profile(square(a, period, 6)), &MpdOptions::default()).unwrap();
    let one_period: Vec<f64> = square(a, period, 1)[..period].to_vec();
    let lambda = period as f64 * DX_MM;
    let p = period as f64;
    let filtered: Vec<f64> = (0..period)
        .map(|k| {
            (0..period)
                .map(|n| {
                    let (re, im) = one_period.iter().enumerate().fold((0.0, 0.0), |(re, im), (j, z)| {
                        let w = 2.0 * PI * (n * j) as f64 / p;
                        (re + z * w.cos(), im - z * w.sin())
                    });
                    let harmonic = n.min(period - n);
                    let gain = if harmonic == 0 {
                        1.0
                    } else {
                        butterworth_power_gain(lambda / harmonic as f64)
                    };
                    let w = 2.0 * PI * (n * k) as f64 / p;
                    gain * (re * w.cos() - im * w.sin()) / p
                })
                .sum::<f64>()
        })
        .collect();
    let peak = filtered.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(
        (peak - a).abs() > 1e-3,
        "the filter must change the plateau for the test to bite"
    );
    for s in &r.segments[1..5] {
        assert!(
            close(s.msd_mm, peak, 1e-9),
            "MSD {} vs frequency domain {peak}",
            s.msd_mm
        );
    }
}

#[test]
fn sine_band_level_is_its_rms_in_db() {
    let a = 1.0;
    let p = profile(cosine(a, 10.0, 20));
    let s = texture_spectrum(&p.heights_m, p.spacing_m);
    let level = |lam: f64| s.bands.iter().find(|b| b.centre_wavelength_mm == lam).unwrap().level_db;
    let expected = 20.0 * (a * 1e-3 / 2f64.sqrt() / 1e-6).log10();
    assert!((level(10.0) - expected).abs() < 0.01, "{} vs {expected}", level(10.0));
    assert!(level(8.0) < expected - 40.0 && level(12.5) < expected - 40.0);
    // Energetic sums: only the macro range holds energy.
    assert!((s.lma_db.unwrap() - expected).abs() < 0.01);
    assert!(s.lme_db.unwrap() < expected - 40.0);
    // Bands run from a short edge of at least 2 Δx = 1 mm (the 1.25 mm band,
    // edges 1.12-1.41 mm) to a centre of at most L/4 = 500 mm (the 400 mm
    // band: the exact 500 mm centre is 501.2 mm).
    let shortest = s.bands.last().unwrap().centre_wavelength_mm;
    let longest = s.bands.first().unwrap().centre_wavelength_mm;
    assert_eq!((shortest, longest), (1.25, 400.0));
}

#[test]
fn square_wave_harmonics_in_their_bands() {
    let (a, period) = (1.0, 20usize); // 10 mm
    let p = profile(square(a, period, 20));
    let s = texture_spectrum(&p.heights_m, p.spacing_m);
    let level = |lam: f64| s.bands.iter().find(|b| b.centre_wavelength_mm == lam).unwrap().level_db;
    let harmonic = |n: f64| 4.0 * a / (period as f64 * (n * PI / period as f64).sin()) / 2f64.sqrt();
    let db = |rms_mm: f64| 20.0 * (rms_mm * 1e-3 / 1e-6).log10();
    assert!((level(10.0) - db(harmonic(1.0))).abs() < 0.02);
    // The third harmonic, 3.33 mm, lies in the 3.15 mm band.
    assert!((level(3.15) - db(harmonic(3.0))).abs() < 0.02);
}

#[test]
fn invariances() {
    let base: Vec<f64> = cosine(1.0, 10.0, 6)
        .iter()
        .zip(cosine(1.0, 63.0, 6))
        .zip(cosine(0.3, 3.3, 6))
        .map(|((a, b), c)| a + 0.3 * (2.0 * b).exp() + c)
        .collect();
    let m0 = amplitude_metrics(&profile(base.clone()).heights_m).unwrap();
    let mpd0 = mean_profile_depth(&profile(base.clone()), &MpdOptions::default())
        .unwrap()
        .mpd_mm
        .unwrap();
    assert!(m0.rsk.abs() > 0.1, "the test profile must be skewed: Rsk {}", m0.rsk);

    // Offset and slope: removed by the detrending and the slope suppression.
    let tilted: Vec<f64> = base
        .iter()
        .enumerate()
        .map(|(i, z)| z + 7.0 + 1e-3 * i as f64)
        .collect();
    let m = amplitude_metrics(&profile(tilted.clone()).heights_m).unwrap();
    assert!(close(m.rms_mm, m0.rms_mm, 1e-9) && close(m.rsk, m0.rsk, 1e-9) && close(m.rku, m0.rku, 1e-9));
    let mpd = mean_profile_depth(&profile(tilted), &MpdOptions::default())
        .unwrap()
        .mpd_mm
        .unwrap();
    assert!(close(mpd, mpd0, 1e-9));

    // Sign flip: peaks become pits.
    let flipped: Vec<f64> = base.iter().map(|z| -z).collect();
    let m = amplitude_metrics(&profile(flipped).heights_m).unwrap();
    assert!(close(m.rsk, -m0.rsk, 1e-9) && close(m.rms_mm, m0.rms_mm, 1e-12) && close(m.rku, m0.rku, 1e-9));

    // Scaling by c: lengths scale, moments ratios do not, levels move 20 log10 c.
    let c = 0.5;
    let scaled: Vec<f64> = base.iter().map(|z| c * z).collect();
    let m = amplitude_metrics(&profile(scaled.clone()).heights_m).unwrap();
    assert!(close(m.rms_mm, c * m0.rms_mm, 1e-12) && close(m.rsk, m0.rsk, 1e-9));
    let mpd = mean_profile_depth(&profile(scaled.clone()), &MpdOptions::default())
        .unwrap()
        .mpd_mm
        .unwrap();
    assert!(close(mpd, c * mpd0, 1e-9));
    let p0 = profile(base);
    let s0 = texture_spectrum(&p0.heights_m, p0.spacing_m);
    let ps = profile(scaled);
    let s = texture_spectrum(&ps.heights_m, ps.spacing_m);
    for (b, b0) in s.bands.iter().zip(&s0.bands) {
        assert!((b.level_db - b0.level_db - 20.0 * c.log10()).abs() < 1e-9);
    }
}

#[test]
fn a_spike_is_removed_and_counted() {
    let clean = cosine(1.0, 10.0, 4);
    let mut spiky = clean.clone();
    spiky[333] += 5.0;
    let r0 = mean_profile_depth(&profile(clean), &MpdOptions::default()).unwrap();
    let r = mean_profile_depth(&profile(spiky), &MpdOptions::default()).unwrap();
    // Both neighbours of each of the two steps into and out of the spike.
    assert_eq!(r.spike_points, 3);
    assert!(close(r.mpd_mm.unwrap(), r0.mpd_mm.unwrap(), 5e-3));
}

#[test]
fn a_baseline_with_too_many_dropouts_is_invalid() {
    let mut p = profile(cosine(1.0, 10.0, 4));
    // 11 % of the second baseline (samples 200..400) are drop-outs.
    for d in &mut p.dropout[210..232] {
        *d = true;
    }
    let r = mean_profile_depth(&p, &MpdOptions::default()).unwrap();
    let valid: Vec<bool> = r.segments.iter().map(|s| s.valid).collect();
    assert_eq!(valid, vec![true, false, true, true]);
}
