//! Amplitude metrics of the profile: Ra, RMS, Rsk, Rku (M+P report eqs. 5-8,
//! the seed's appendix C; ISO 4287 defines the same quantities).
//!
//! Detrending: Z is the profile about its least-squares straight line over
//! the whole length (offset and slope suppressed), so that a tilted
//! measurement does not count as texture.

use serde::{Deserialize, Serialize};

use super::detrend::remove_line;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AmplitudeMetrics {
    pub ra_mm: f64,
    pub rms_mm: f64,
    /// Skewness: mean Z³ / RMS³ (negative: pits dominate).
    pub rsk: f64,
    /// Kurtosis: mean Z⁴ / RMS⁴ (3 for a Gaussian profile).
    pub rku: f64,
}

/// Amplitude metrics of heights in metres on a uniform grid; `None` for a
/// perfectly flat profile, whose Rsk and Rku are undefined.
pub fn amplitude_metrics(heights_m: &[f64]) -> Option<AmplitudeMetrics> {
    let z = remove_line(heights_m);
    let n = z.len() as f64;
    let moment = |p: i32| z.iter().map(|v| v.powi(p)).sum::<f64>() / n;
    let ra = z.iter().map(|v| v.abs()).sum::<f64>() / n;
    let m2 = moment(2);
    let rms = m2.sqrt();
    // Below 1 nm the profile is flat to the last digits of any instrument.
    if rms.is_nan() || rms <= 1e-9 {
        return None;
    }
    Some(AmplitudeMetrics {
        ra_mm: ra * 1e3,
        rms_mm: rms * 1e3,
        rsk: moment(3) / (m2 * rms),
        rku: moment(4) / (m2 * m2),
    })
}
