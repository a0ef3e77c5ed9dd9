//! Unevenness removal: the wavelengths beyond the texture range, split off
//! before the contact run.
//!
//! ISO 13473-1 and ISO 13473-2 end megatexture at 500 mm; longer waves are
//! unevenness (ISO 13473-5 / ISO 8608 road roughness). A fixed axle cannot
//! ride them: over metres they lift the road by millimetres, which moves the
//! load with the position along the road and eats the grid's texture
//! clearance. They are taken out here, with a stated filter:
//!
//! - the removed part is the zero-phase (forward-backward) second-order
//!   Butterworth low-pass at the cut-off λc, amplitude gain
//!   1 / (1 + (λc/λ)⁴) (the squared magnitude of the analogue Butterworth,
//!   e.g. Oppenheim & Schafer §7.1): half at λc, 6 % at λc/2, 94 % at 2λc;
//! - the texture kept is the profile minus it, gain (λc/λ)⁴ / (1 + (λc/λ)⁴):
//!   the zero-phase Butterworth high-pass. Kept plus removed is the profile.
//!
//! The gain is applied in the frequency domain to the profile less its
//! end-to-end line, extended oddly about both ends ([`split_unevenness`]),
//! so the ends need no start-up: a level or a slope at an end passes into
//! the removed part without the transient of a recursive filter, whose
//! time constant is hundreds of samples at these cut-offs. What is left at
//! an end is the jump in curvature of the long waves there, spread over
//! about λc, and the end samples' own texture (tested: below 0.35 mm for a
//! ±10 mm, 5 m wave under ±1 mm texture).

use rustfft::{num_complex::Complex, FftPlanner};
use serde::{Deserialize, Serialize};

/// Cut-off of the unevenness filter by default, mm: the upper end of
/// megatexture, ISO 13473-1:2019 §3 and ISO 13473-2.
pub const DEFAULT_CUTOFF_MM: f64 = 500.0;

/// What the filter took out of a profile, reported beside the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnevennessRemoved {
    /// Cut-off wavelength λc, mm (half the amplitude removed there).
    pub cutoff_mm: f64,
    /// RMS of the removed part about its mean, mm.
    pub removed_rms_mm: f64,
    /// Peak-to-valley of the removed part, mm.
    pub removed_peak_to_valley_mm: f64,
    /// RMS of the profile (about its mean) before and after, mm.
    pub rms_before_mm: f64,
    pub rms_after_mm: f64,
}

/// The profile split into texture (λ shorter than about `cutoff_m`) and
/// unevenness: `(kept, removed)`, kept + removed = `heights_m`.
///
/// The straight line through the two end samples goes to the removed part
/// whole (a trend is the longest wave). The texture of those two samples
/// it carries comes back as a ramp of the rest, a long wave the filter
/// removes again, except within about λc of the ends, where the kept
/// texture is pulled to zero at the end sample. The rest, zero at both ends, is
/// extended oddly about each end (period 2N − 2), so that it continues with
/// its own slope and the only discontinuity left at an end is one of
/// curvature: a mirror (even) extension would put a kink there, which the
/// filter spreads into the texture band over about λc.
pub fn split_unevenness(heights_m: &[f64], spacing_m: f64, cutoff_m: f64) -> (Vec<f64>, Vec<f64>) {
    let n = heights_m.len();
    if n < 3 {
        return (heights_m.to_vec(), vec![0.0; n]);
    }
    let (first, last) = (heights_m[0], heights_m[n - 1]);
    let line = |i: usize| first + (last - first) * i as f64 / (n - 1) as f64;
    let d: Vec<f64> = heights_m.iter().enumerate().map(|(i, z)| z - line(i)).collect();
    // d0 … d(N-1), −d(N-2) … −d1: odd about both ends.
    let m = 2 * n - 2;
    let mut buf: Vec<Complex<f64>> = d
        .iter()
        .copied()
        .chain(d[1..n - 1].iter().rev().map(|v| -v))
        .map(|v| Complex::new(v, 0.0))
        .collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(m).process(&mut buf);
    let period_m = m as f64 * spacing_m;
    for (k, c) in buf.iter_mut().enumerate() {
        let harmonic = k.min(m - k) as f64;
        let gain = if harmonic == 0.0 {
            1.0
        } else {
            let r = cutoff_m * harmonic / period_m; // λc / λ
            1.0 / (1.0 + r.powi(4))
        };
        *c *= gain / m as f64;
    }
    planner.plan_fft_inverse(m).process(&mut buf);
    let removed: Vec<f64> = buf[..n].iter().enumerate().map(|(i, c)| c.re + line(i)).collect();
    let kept = heights_m.iter().zip(&removed).map(|(z, r)| z - r).collect();
    (kept, removed)
}

fn rms_about_mean(z: &[f64]) -> f64 {
    let n = z.len().max(1) as f64;
    let mean = z.iter().sum::<f64>() / n;
    (z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt()
}

fn peak_to_valley(z: &[f64]) -> f64 {
    let max = z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = z.iter().cloned().fold(f64::INFINITY, f64::min);
    (max - min).max(0.0)
}

/// Removes the unevenness of a profile's heights; returns the texture and
/// what was removed.
pub fn remove_unevenness(heights_m: &[f64], spacing_m: f64, cutoff_mm: f64) -> (Vec<f64>, UnevennessRemoved) {
    let (kept, removed) = split_unevenness(heights_m, spacing_m, cutoff_mm / 1e3);
    let report = UnevennessRemoved {
        cutoff_mm,
        removed_rms_mm: rms_about_mean(&removed) * 1e3,
        removed_peak_to_valley_mm: peak_to_valley(&removed) * 1e3,
        rms_before_mm: rms_about_mean(heights_m) * 1e3,
        rms_after_mm: rms_about_mean(&kept) * 1e3,
    };
    (kept, report)
}

/// Peak-to-valley of heights, m (shared with the plausibility checks).
pub(crate) fn peak_to_valley_m(z: &[f64]) -> f64 {
    peak_to_valley(z)
}

/// RMS about the mean, m.
pub(crate) fn rms_m(z: &[f64]) -> f64 {
    rms_about_mean(z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(lambda_m: f64, amp_m: f64, n: usize, dx: f64) -> Vec<f64> {
        (0..n)
            .map(|i| amp_m * (2.0 * PI * i as f64 * dx / lambda_m).sin())
            .collect()
    }

    #[test]
    fn sines_pass_with_the_butterworth_gain() {
        // Whole periods between the end samples: the odd extension of the
        // sine is the sine, and the gain is exact.
        let (dx, n) = (1e-3, 20_001); // 20 m at 1 mm
        for (lambda, kept_gain) in [(0.05, 1e4 / (1.0 + 1e4)), (0.5, 0.5), (2.0, 1.0 / 257.0)] {
            let z = sine(lambda, 1.0, n, dx);
            let (kept, removed) = split_unevenness(&z, dx, 0.5);
            for i in (0..n).step_by(997) {
                assert!(
                    (kept[i] - kept_gain * z[i]).abs() < 1e-9,
                    "λ {lambda} sample {i}: {} vs {}",
                    kept[i],
                    kept_gain * z[i]
                );
                assert!((kept[i] + removed[i] - z[i]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn a_line_is_removed_whole() {
        let z: Vec<f64> = (0..5000).map(|i| 0.3 + 2e-3 * i as f64).collect();
        let (kept, _) = split_unevenness(&z, 1e-3, 0.5);
        assert!(kept.iter().all(|k| k.abs() < 1e-12));
    }

    #[test]
    fn texture_survives_and_long_waves_go() {
        // A 5 m wave of ±10 mm that does not end at a node, under 1 mm texture.
        let (dx, n) = (1e-3, 20_000);
        let texture = sine(0.02, 1e-3, n, dx);
        let wave: Vec<f64> = (0..n)
            .map(|i| 10e-3 * (2.0 * PI * i as f64 * dx / 5.0 + 0.7).sin())
            .collect();
        let z: Vec<f64> = texture.iter().zip(&wave).map(|(a, b)| a + b).collect();
        let (kept, report) = remove_unevenness(&z, dx, DEFAULT_CUTOFF_MM);
        let err = |range: std::ops::Range<usize>| range.map(|i| (kept[i] - texture[i]).abs()).fold(0.0, f64::max);
        // Inside: (λc/λ)⁴ = 1e-4 of the wave is left, 1e-6 m.
        assert!(err(2000..n - 2000) < 5e-6, "{}", err(2000..n - 2000));
        // At the ends, the wave's jump in curvature, spread over about λc,
        // and the end sample's texture (here −0.31 mm at the last sample).
        assert!(err(0..n) < 0.35e-3, "{}", err(0..n));
        assert!((report.removed_rms_mm - 10.0 / 2f64.sqrt()).abs() < 0.2, "{report:?}");
        assert!((report.rms_after_mm - 1.0 / 2f64.sqrt()).abs() < 0.02, "{report:?}");
    }
}
