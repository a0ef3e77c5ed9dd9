//! How texture varies across the tyre: statistics of transverse profiles
//! (lines across the driving direction), to hold a synthesized area against
//! a real road's (issue 29; `../shared/data/captif_transverse_cpx_demo.csv`,
//! nine transverse lines of a CAPTIF surface).
//!
//! Each transverse line is detrended (least-squares line, as the amplitude
//! metrics are: ISO 13473-4 §9.2), and the statistics are pooled over the
//! lines:
//!
//! - the height distribution: RMS, skewness and kurtosis (ISO 4287's Rq,
//!   Rsk, Rku, as [`super::amplitude_metrics`]);
//! - the lateral correlation length: the lag at which the pooled
//!   autocorrelation first falls to 1/e, linearly interpolated between
//!   samples. For the exponential covariance exp(−|Δy|/ℓ) it is ℓ itself;
//! - the spread of the tops: the standard deviation of the heights of the
//!   line's tops, each top the highest point within ± half a window (a
//!   window of a chip's size finds one top per stone). Stones whose tops lie
//!   in one plane give a small spread; a real road's do not.
//!
//! Our definitions, stated so that a synthesized area and a measured one are
//! measured alike; none is a standard's metric.

use serde::{Deserialize, Serialize};

use super::detrend::remove_line;

/// Lateral statistics of a set of transverse lines (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LateralStats {
    pub lines: usize,
    pub rms_mm: f64,
    pub skewness: f64,
    pub kurtosis: f64,
    /// Lag of the first 1/e of the pooled autocorrelation, mm (None: it
    /// stays above 1/e over half the line's length).
    pub correlation_length_mm: Option<f64>,
    /// Standard deviation of the tops' heights, mm, and how many tops.
    pub tops_spread_mm: f64,
    pub tops: usize,
}

/// The statistics of `lines` (each a transverse line of heights in metres,
/// `spacing_m` apart along it), tops taken in windows of `top_window_m`.
/// `None` when no line has 3 samples or every line is flat.
pub fn lateral_stats(lines: &[Vec<f64>], spacing_m: f64, top_window_m: f64) -> Option<LateralStats> {
    let detrended: Vec<Vec<f64>> = lines.iter().filter(|l| l.len() >= 3).map(|l| remove_line(l)).collect();
    let n: usize = detrended.iter().map(Vec::len).sum();
    if n == 0 {
        return None;
    }
    let moment = |p: i32| detrended.iter().flatten().map(|v| v.powi(p)).sum::<f64>() / n as f64;
    let m2 = moment(2);
    if m2.sqrt() <= 1e-9 {
        return None;
    }
    let longest = detrended.iter().map(Vec::len).max().unwrap_or(0);
    let half_window = ((top_window_m / 2.0) / spacing_m).round().clamp(1.0, longest as f64) as usize;
    let tops: Vec<f64> = detrended.iter().flat_map(|l| tops_of(l, half_window)).collect();
    let tops_mean = tops.iter().sum::<f64>() / tops.len().max(1) as f64;
    let tops_var = tops.iter().map(|t| (t - tops_mean).powi(2)).sum::<f64>() / tops.len().max(1) as f64;
    Some(LateralStats {
        lines: detrended.len(),
        rms_mm: m2.sqrt() * 1e3,
        skewness: moment(3) / m2.powf(1.5),
        kurtosis: moment(4) / (m2 * m2),
        correlation_length_mm: e_folding_lag(&detrended).map(|lag| lag * spacing_m * 1e3),
        tops_spread_mm: tops_var.sqrt() * 1e3,
        tops: tops.len(),
    })
}

/// Heights of the points that are the highest within ± `half` samples,
/// away from the line's ends (a top cut by an end is not known to be one).
fn tops_of(z: &[f64], half: usize) -> Vec<f64> {
    if z.len() <= 2 * half {
        return Vec::new();
    }
    (half..z.len() - half)
        .filter(|&i| {
            let w = &z[i - half..=i + half];
            // The first of equal maxima, so that a flat top counts once.
            w.iter().position(|&v| v >= z[i]) == Some(half) && w.iter().all(|&v| v <= z[i])
        })
        .map(|i| z[i])
        .collect()
}

/// The pooled autocorrelation ρ(k) = Σ z_i z_{i+k} / Σ z_i² over all
/// lines (the biased estimator, Box, Jenkins & Reinsel, Time Series
/// Analysis, §2.1.5), and its first fall to 1/e, in samples, interpolated.
fn e_folding_lag(lines: &[Vec<f64>]) -> Option<f64> {
    let power: f64 = lines.iter().flatten().map(|v| v * v).sum();
    let longest = lines.iter().map(Vec::len).max().unwrap_or(0);
    let target = (-1.0f64).exp();
    let rho = |k: usize| {
        lines
            .iter()
            .map(|l| l.iter().zip(l.iter().skip(k)).map(|(a, b)| a * b).sum::<f64>())
            .sum::<f64>()
            / power
    };
    let mut previous = 1.0;
    for k in 1..longest / 2 {
        let r = rho(k);
        if r <= target {
            return Some((k - 1) as f64 + (previous - target) / (previous - r));
        }
        previous = r;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An AR(1) line of unit-variance noise with ρ per sample: its
    /// correlation length is −Δy / ln ρ.
    fn ar1(n: usize, rho: f64, seed: u64) -> Vec<f64> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        // Box-Muller: a standard normal from two uniforms.
        let mut normal = || {
            let (u, v): (f64, f64) = (rng.gen_range(f64::EPSILON..1.0), rng.gen_range(0.0..1.0));
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let mut z = vec![0.0; n];
        let mut prev: f64 = normal();
        for v in z.iter_mut() {
            let e = normal();
            prev = rho * prev + (1.0 - rho * rho).sqrt() * e;
            *v = prev * 1e-3;
        }
        z
    }

    #[test]
    fn an_exponential_covariance_has_its_length() {
        // ℓ = 10 samples of 0.5 mm: 5 mm, within the estimator's spread.
        let rho = (-0.1f64).exp();
        let lines: Vec<Vec<f64>> = (0..40).map(|s| ar1(2000, rho, s)).collect();
        let stats = lateral_stats(&lines, 0.5e-3, 5e-3).unwrap();
        let l = stats.correlation_length_mm.unwrap();
        assert!((l - 5.0).abs() < 0.3, "{l}");
        // Gaussian heights: skewness 0, kurtosis 3, RMS 1 mm.
        assert!(
            stats.skewness.abs() < 0.05 && (stats.kurtosis - 3.0).abs() < 0.1,
            "{stats:?}"
        );
        assert!((stats.rms_mm - 1.0).abs() < 0.03, "{stats:?}");
    }

    #[test]
    fn a_sine_across_has_its_quarter_period_and_tops_in_one_plane() {
        // cos(2πy/λ) falls to 1/e at y = λ arccos(1/e) / 2π; its tops are
        // all at the amplitude, so they have no spread. Even about the
        // line's middle, so that detrending leaves it level.
        let (lambda, dy) = (10e-3, 0.05e-3);
        let line: Vec<f64> = (0..4001)
            .map(|i| 1e-3 * (std::f64::consts::TAU * (i as f64 - 2000.0) * dy / lambda).cos())
            .collect();
        let stats = lateral_stats(&[line], dy, lambda).unwrap();
        let expected = lambda * (-1.0f64).exp().acos() / std::f64::consts::TAU * 1e3;
        // The biased estimator's (1 − k/n) factor at k ≈ 40 of 4001 samples.
        assert!(
            (stats.correlation_length_mm.unwrap() - expected).abs() < 0.02 * expected,
            "{stats:?}"
        );
        assert!(stats.tops_spread_mm < 1e-6, "{stats:?}");
        assert_eq!(stats.tops, 19, "{stats:?}");
        assert!((stats.rms_mm - 1.0 / 2f64.sqrt()).abs() < 1e-3);
    }

    #[test]
    fn tops_at_scattered_heights_have_their_spread() {
        // Triangular stones 10 mm wide, tops at ±0.3 mm about a plane.
        let dy = 0.1e-3;
        let heights = [0.3e-3, -0.3e-3];
        let line: Vec<f64> = (0..2000)
            .map(|i| {
                let stone = i / 100;
                let r = (i % 100) as f64 - 50.0;
                heights[stone % 2] + 1e-3 - 2e-3 * r.abs() / 50.0
            })
            .collect();
        let stats = lateral_stats(&[line], dy, 10e-3).unwrap();
        assert!((stats.tops_spread_mm - 0.3).abs() < 0.01, "{stats:?}");
        assert!(stats.tops >= 18, "{stats:?}");
        assert!(lateral_stats(&[vec![0.0; 100]], dy, 10e-3).is_none());
    }
}
