//! 1/3-octave texture spectrum, ISO 13473-4 (DFT method, §9-10 of the 2008
//! TS; the informative method of the 2024 edition).
//!
//! L_tx(λ) = 20 log10(a(λ) / a_ref), a_ref = 1 µm, a the RMS texture
//! amplitude in the band. The profile is detrended (offset and slope), Hann
//! windowed, zero-padded, transformed with rustfft; the one-sided periodogram
//! is normalised so that its sum is the mean square of the profile
//! (Parseval, with the window's power Σw²/N divided out) and summed over
//! the wavenumbers inside each band.
//!
//! Bands: base-10 1/3 octaves, exact centres λ_m = 1000 mm · 10^(−m/10),
//! edges λ_m · 10^(±1/20), labelled by their nominal values (500, 400, 315 …
//! 0.5 mm …). A band is reported if its short edge is at least two sample
//! spacings (Nyquist) and its centre at most a quarter of the profile length
//! (four periods, so that the window's main lobe stays within about one band).
//!
//! Texture ranges (ISO 13473-2 / the M+P report): micro λc ≤ 0.4 mm,
//! macro 0.5-50 mm, mega 63-500 mm; Lmi, Lma, Lme are their energetic sums.

use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

use super::detrend::remove_line;

/// Reference amplitude of L_tx, 1 µm (ISO 13473-4).
pub const A_REF_M: f64 = 1e-6;

/// Nominal centre wavelengths (mm) for m = 3 … 43 (500 mm … 0.05 mm).
const NOMINAL_MM: [f64; 41] = [
    500.0, 400.0, 315.0, 250.0, 200.0, 160.0, 125.0, 100.0, 80.0, 63.0, 50.0, 40.0, 31.5, 25.0, 20.0, 16.0, 12.5, 10.0,
    8.0, 6.3, 5.0, 4.0, 3.15, 2.5, 2.0, 1.6, 1.25, 1.0, 0.8, 0.63, 0.5, 0.4, 0.315, 0.25, 0.2, 0.16, 0.125, 0.1, 0.08,
    0.063, 0.05,
];

/// Largest zero-padded transform, to bound memory in the browser.
const MAX_FFT: usize = 1 << 22;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Band {
    /// Nominal centre wavelength (the label), mm.
    pub centre_wavelength_mm: f64,
    /// Exact base-10 centre, mm.
    pub exact_centre_mm: f64,
    pub level_db: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Bands from the longest wavelength to the shortest.
    pub bands: Vec<Band>,
    pub lmi_db: Option<f64>,
    pub lma_db: Option<f64>,
    pub lme_db: Option<f64>,
}

/// Texture range of a band by its nominal centre.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Range {
    Micro,
    Macro,
    Mega,
}

fn range_of(nominal_mm: f64) -> Range {
    if nominal_mm <= 0.4 {
        Range::Micro
    } else if nominal_mm <= 50.0 {
        Range::Macro
    } else {
        Range::Mega
    }
}

/// Energetic sum 10 log10 Σ 10^(L/10) of the levels; `None` if there are none.
pub fn energetic_sum(levels: impl IntoIterator<Item = f64>) -> Option<f64> {
    let mut any = false;
    let s: f64 = levels
        .into_iter()
        .inspect(|_| any = true)
        .map(|l| 10f64.powf(l / 10.0))
        .sum();
    any.then(|| 10.0 * s.log10())
}

/// One-sided periodogram: mean-square contribution of each wavenumber bin,
/// and the bin spacing in cycles per metre.
fn periodogram(heights_m: &[f64], spacing_m: f64) -> (Vec<f64>, f64) {
    let z = remove_line(heights_m);
    let n = z.len();
    let m = (4 * n).next_power_of_two().min(MAX_FFT.max(n.next_power_of_two()));
    let w: Vec<f64> = (0..n)
        .map(|i| {
            let s = (std::f64::consts::PI * i as f64 / (n - 1).max(1) as f64).sin();
            s * s
        })
        .collect();
    let sum_w2: f64 = w.iter().map(|v| v * v).sum();
    let mut buf: Vec<Complex<f64>> = z.iter().zip(&w).map(|(v, wi)| Complex::new(v * wi, 0.0)).collect();
    buf.resize(m, Complex::new(0.0, 0.0));
    // One plan per size for all periodograms (an area scan's lateral
    // spectrum is one short FFT per column of points).
    super::fft::forward(m).process(&mut buf);
    // Parseval: Σ_k |X_k|² = m Σ (w z)²; mean square of z ≈ Σ(wz)² / Σw².
    let scale = 1.0 / (m as f64 * sum_w2);
    let half = m / 2;
    let power = (0..=half)
        .map(|k| {
            let p = buf[k].norm_sqr() * scale;
            if k == 0 || k == half {
                p
            } else {
                2.0 * p
            }
        })
        .collect();
    (power, 1.0 / (m as f64 * spacing_m))
}

/// The 1/3-octave spectrum of a profile.
pub fn texture_spectrum(heights_m: &[f64], spacing_m: f64) -> Spectrum {
    let length_m = spacing_m * (heights_m.len().saturating_sub(1)) as f64;
    let (power, dk) = periodogram(heights_m, spacing_m);
    let half_band = 10f64.powf(1.0 / 20.0);
    let mut bands = Vec::new();
    for (j, &nominal) in NOMINAL_MM.iter().enumerate() {
        let m = (j + 3) as f64;
        let centre_m = 10f64.powf(-m / 10.0);
        let (short_m, long_m) = (centre_m / half_band, centre_m * half_band);
        if short_m < 2.0 * spacing_m || centre_m > length_m / 4.0 {
            continue;
        }
        // Bins whose wavenumber lies in [1/long, 1/short).
        let k_lo = (1.0 / long_m / dk).ceil() as usize;
        let k_hi = ((1.0 / short_m / dk).ceil() as usize).min(power.len());
        let ms: f64 = power[k_lo.min(k_hi)..k_hi].iter().sum();
        let level_db = 10.0 * (ms / (A_REF_M * A_REF_M)).max(1e-30).log10();
        bands.push(Band {
            centre_wavelength_mm: nominal,
            exact_centre_mm: centre_m * 1e3,
            level_db,
        });
    }
    let sum_of = |r: Range| {
        energetic_sum(
            bands
                .iter()
                .filter(|b| range_of(b.centre_wavelength_mm) == r)
                .map(|b| b.level_db),
        )
    };
    Spectrum {
        lmi_db: sum_of(Range::Micro),
        lma_db: sum_of(Range::Macro),
        lme_db: sum_of(Range::Mega),
        bands,
    }
}
