//! A road's profile as one period of a periodic signal: the seam joined
//! (the trend between its ends removed) and its spectrum edited. The road
//! of a run ([`crate::rolling::Road`]), band studies, surrogates and the
//! mega texture all treat a profile this way, so the helper sits below them.

use rustfft::num_complex::Complex;

/// Fraction of the profile averaged at each end to join the seam.
const SEAM_AVERAGE_FRACTION: f64 = 0.1;

/// Removes the line through the means of the first and last tenth (their
/// centres are `len − k` samples apart), so that both ends sit at one level.
pub fn remove_seam_trend(h: &[f64]) -> Vec<f64> {
    let k = ((h.len() as f64 * SEAM_AVERAGE_FRACTION).round() as usize).clamp(1, h.len() / 4);
    let z0 = h[..k].iter().sum::<f64>() / k as f64;
    let z1 = h[h.len() - k..].iter().sum::<f64>() / k as f64;
    let slope = (z1 - z0) / (h.len() - k) as f64;
    h.iter().enumerate().map(|(i, z)| z - slope * i as f64).collect()
}

/// The road's periodic profile edited in the Fourier domain: the seam
/// trend removed as the road has it, the mean taken out, transformed over
/// its own length, `edit` applied to the coefficients, transformed back.
/// Returns the edited heights (mean zero) and the mean. Band edits and
/// surrogates both work this way.
pub fn edit_periodic_spectrum(heights_m: &[f64], edit: impl FnOnce(&mut [Complex<f64>])) -> (Vec<f64>, f64) {
    let h = remove_seam_trend(heights_m);
    let n = h.len();
    let mean = h.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = h.iter().map(|z| Complex::new(z - mean, 0.0)).collect();
    super::fft::forward(n).process(&mut buf);
    edit(&mut buf);
    super::fft::inverse(n).process(&mut buf);
    (buf.iter().map(|c| c.re / n as f64).collect(), mean)
}
