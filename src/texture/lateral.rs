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
//!
//! [`lateral_stats_below`] takes the waves longer than a cut-off out of each
//! line first (the zero-phase Butterworth high-pass of
//! [`super::unevenness`]), so that the statistics are those of one band:
//! with 50 mm, ISO 13473-1's macrotexture (wavelengths 0.5-50 mm). It
//! reports what it took out ([`LongWaves`]): a real line laser's 200 mm
//! lines carry a shape across the wheel path (a rut, a crown, or the
//! instrument's own bow) that the 1/e length reads as correlation, and that
//! a tyre rolling along meets as a constant, not as excitation.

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

/// What [`lateral_stats_below`] took out of the lines: their waves longer
/// than the cut-off.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LongWaves {
    /// The cut-off wavelength λc, mm (half the amplitude taken out there).
    pub cutoff_mm: f64,
    /// RMS of the long waves, pooled over the lines, mm.
    pub rms_mm: f64,
    /// Their power over the detrended lines' power. The filter's gain is
    /// soft, so this share and the kept waves' need not add to 1 (their
    /// cross term).
    pub variance_share: f64,
    /// The share of their variance that is one shape common to every line,
    /// where the lines are of equal length (`None` otherwise or for one
    /// line): 1 for a transverse shape of the road or the instrument, near 0
    /// for independent waves ([`common_shape_share`]).
    pub common_shape_share: Option<f64>,
    /// The same share of the waves kept: the control, near 0 where the
    /// lines' texture is independent.
    pub kept_common_shape_share: Option<f64>,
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

/// [`lateral_stats`] of the lines' waves shorter than `cutoff_m` (module
/// docs), and the longer waves taken out. Each line is detrended, then split
/// by [`super::unevenness::split_unevenness`] at `cutoff_m`.
pub fn lateral_stats_below(
    lines: &[Vec<f64>],
    spacing_m: f64,
    top_window_m: f64,
    cutoff_m: f64,
) -> Option<(LateralStats, LongWaves)> {
    let detrended: Vec<Vec<f64>> = lines.iter().filter(|l| l.len() >= 3).map(|l| remove_line(l)).collect();
    let (kept, long): (Vec<Vec<f64>>, Vec<Vec<f64>>) = detrended
        .iter()
        .map(|l| super::unevenness::split_unevenness(l, spacing_m, cutoff_m))
        .unzip();
    let stats = lateral_stats(&kept, spacing_m, top_window_m)?;
    let power = |ls: &[Vec<f64>]| ls.iter().flatten().map(|v| v * v).sum::<f64>();
    let n = long.iter().map(Vec::len).sum::<usize>() as f64;
    let long_power = power(&long);
    let waves = LongWaves {
        cutoff_mm: cutoff_m * 1e3,
        rms_mm: (long_power / n).sqrt() * 1e3,
        variance_share: long_power / power(&detrended),
        common_shape_share: common_shape_share(&long),
        kept_common_shape_share: common_shape_share(&kept),
    };
    Some((stats, waves))
}

/// The share of N lines' mean power that is one shape s common to all, for
/// lines s + e_k whose other parts e_k are independent and of equal power:
/// the mean line's power over the lines' mean power is r = c + (1 − c)/N,
/// so c = (N r − 1)/(N − 1), unbiased for independent e_k.
pub fn common_shape_share(lines: &[Vec<f64>]) -> Option<f64> {
    let len = lines.first()?.len();
    if lines.len() < 2 || lines.iter().any(|l| l.len() != len) {
        return None;
    }
    let count = lines.len() as f64;
    let mean: Vec<f64> = (0..len)
        .map(|i| lines.iter().map(|l| l[i]).sum::<f64>() / count)
        .collect();
    let total = lines.iter().flatten().map(|v| v * v).sum::<f64>() / count;
    (total > 0.0).then(|| {
        let r = mean.iter().map(|v| v * v).sum::<f64>() / total;
        (count * r - 1.0) / (count - 1.0)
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

    /// A bow across (a parabola of 1 mm sagitta over the line) on AR(1)
    /// texture of ℓ = 1 mm: the bow makes the 1/e length long; below a
    /// 50 mm cut-off the length is the texture's again, and the bow is what
    /// was taken out, one shape on every line. Independent long waves (a
    /// 150 mm sine at each line's own phase) are no common shape.
    #[test]
    fn a_bow_across_is_taken_out_below_the_cutoff() {
        let (n, dy) = (801, 0.25e-3);
        let rho = (-0.25f64).exp();
        let bow = |i: usize| {
            let u = 2.0 * i as f64 / (n - 1) as f64 - 1.0;
            1e-3 * (1.0 - u * u)
        };
        let bowed: Vec<Vec<f64>> = (0..40)
            .map(|s| {
                ar1(n, rho, s)
                    .iter()
                    .enumerate()
                    .map(|(i, z)| 0.3 * z + bow(i))
                    .collect()
            })
            .collect();
        let plain = lateral_stats(&bowed, dy, 5e-3).unwrap();
        assert!(plain.correlation_length_mm.unwrap() > 5.0, "{plain:?}");
        let (band, long) = lateral_stats_below(&bowed, dy, 5e-3, 50e-3).unwrap();
        let l = band.correlation_length_mm.unwrap();
        // The high-pass takes a little of the texture's own longest waves.
        assert!((0.8..1.05).contains(&l), "{band:?}");
        // Detrended, the parabola 1 − u² is (1/3 − u²): RMS 2/√45 mm; the
        // texture's 0.3 mm RMS adds its share.
        let bow_rms = 2.0 / 45f64.sqrt();
        assert!((long.rms_mm - bow_rms).abs() < 0.03, "{long:?}");
        let share = bow_rms * bow_rms / (bow_rms * bow_rms + 0.09);
        assert!((long.variance_share - share).abs() < 0.05, "{long:?}");
        assert!(long.common_shape_share.unwrap() > 0.9, "{long:?}");
        // Forty independent AR(1) lines: no common shape.
        assert!(long.kept_common_shape_share.unwrap().abs() < 0.03, "{long:?}");
        let waves: Vec<Vec<f64>> = (0..40)
            .map(|s| {
                let phase = s as f64 * 2.4;
                ar1(n, rho, s)
                    .iter()
                    .enumerate()
                    .map(|(i, z)| 0.3 * z + 1e-3 * (std::f64::consts::TAU * i as f64 * dy / 0.15 + phase).sin())
                    .collect()
            })
            .collect();
        let (_, independent) = lateral_stats_below(&waves, dy, 5e-3, 50e-3).unwrap();
        assert!(independent.common_shape_share.unwrap().abs() < 0.05, "{independent:?}");
        // One shape on every line, nothing else: all of it common.
        let same = vec![(0..n).map(bow).collect::<Vec<f64>>(); 5];
        assert!((common_shape_share(&same).unwrap() - 1.0).abs() < 1e-12);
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
