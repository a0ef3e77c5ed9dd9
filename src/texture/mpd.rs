//! Mean profile depth, ISO 13473-1:2019.
//!
//! The steps, each with its clause, in the order the standard applies them
//! (and captif-slp, the open implementation the reference values of
//! `../shared/data/README.md` come from):
//! 1. drop-outs interpolated (§7.3; done by the profile reader);
//! 2. resampling to 0.5 mm (or 1.0 mm) by averaging the readings in each
//!    interval (§7.4);
//! 3. spikes: successive heights that differ by at least α·Δx are both
//!    marked and treated as drop-outs (§7.5; α = 3 by default);
//! 4. second-order Butterworth low-pass at 2.4 mm, zero phase (Annex D);
//! 5. 100 mm baselines; a baseline with more than 10 % drop-outs (of the raw
//!    readings) or more than 5 % spikes is invalid (§7.3, §7.5); a last,
//!    partial baseline with less than 90 % of its samples is not used;
//! 6. slope suppression by linear regression on each baseline (§7.7);
//! 7. MSD = mean of the peak levels of the two halves − mean level (§7.8);
//! 8. MPD = mean of the valid MSDs (§7.9); ETD = 0.2 + 0.8 MPD (§8, in mm).

use serde::{Deserialize, Serialize};

use super::detrend::remove_line;
use super::filter::Biquad;
use crate::error::{check_range, Error};
use crate::profile::Profile;

/// Options of the MPD procedure, with the standard's values as defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MpdOptions {
    pub segment_length_mm: f64,
    pub resample_spacing_mm: f64,
    /// Spike criterion constant α (ISO 13473-1:2019 §7.5; 3 in the standard,
    /// captif-slp advises 6 for chip seals).
    pub spike_alpha: f64,
    /// Low-pass cut-off wavelength; `None` switches the filter off.
    pub lowpass_cutoff_mm: Option<f64>,
    pub max_dropout_fraction: f64,
    pub max_spike_fraction: f64,
}

impl Default for MpdOptions {
    fn default() -> Self {
        MpdOptions {
            segment_length_mm: 100.0,
            resample_spacing_mm: 0.5,
            spike_alpha: 3.0,
            lowpass_cutoff_mm: Some(2.4),
            max_dropout_fraction: 0.10,
            max_spike_fraction: 0.05,
        }
    }
}

impl MpdOptions {
    fn validate(&self) -> Result<(), Error> {
        check_range("segment_length_mm", self.segment_length_mm, 10.0, 1000.0)?;
        check_range("resample_spacing_mm", self.resample_spacing_mm, 0.01, 5.0)?;
        check_range("spike_alpha", self.spike_alpha, 0.5, 100.0)?;
        if let Some(c) = self.lowpass_cutoff_mm {
            check_range("lowpass_cutoff_mm", c, 0.1, 50.0)?;
            if c < 2.0 * self.resample_spacing_mm {
                return Err(Error::parameter(
                    "lowpass_cutoff_mm",
                    c,
                    "must be at least twice the resample spacing (Nyquist)",
                ));
            }
        }
        check_range("max_dropout_fraction", self.max_dropout_fraction, 0.0, 1.0)?;
        check_range("max_spike_fraction", self.max_spike_fraction, 0.0, 1.0)?;
        Ok(())
    }
}

/// One 100 mm baseline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub start_mm: f64,
    pub msd_mm: f64,
    pub dropout_fraction: f64,
    pub spike_fraction: f64,
    pub valid: bool,
}

/// Result of the MPD procedure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MpdResult {
    /// Mean of the valid MSDs; `None` when no baseline is valid.
    pub mpd_mm: Option<f64>,
    /// Sample standard deviation of the valid MSDs.
    pub stdev_mm: Option<f64>,
    pub valid_segments: usize,
    pub total_segments: usize,
    /// Points of the resampled profile marked as spikes.
    pub spike_points: usize,
    pub spacing_mm: f64,
    pub segments: Vec<Segment>,
}

/// Averages the heights in the intervals ((k−1)Δ, kΔ], k = 1, 2, … of
/// the target spacing Δ along the file's x (a reading at 0 joins the first
/// interval). Returns the positions kΔ and the means.
fn resample_by_averaging(heights_mm: &[f64], start_mm: f64, native_mm: f64, target_mm: f64) -> (Vec<f64>, Vec<f64>) {
    let mut pos = Vec::new();
    let mut means = Vec::new();
    let group_of = |i: usize| ((start_mm + i as f64 * native_mm) / target_mm - 1e-9).ceil().max(1.0) as i64;
    let (mut sum, mut count, mut group) = (0.0, 0usize, group_of(0));
    for (i, &z) in heights_mm.iter().enumerate() {
        let g = group_of(i);
        if g != group && count > 0 {
            pos.push(group as f64 * target_mm);
            means.push(sum / count as f64);
            sum = 0.0;
            count = 0;
        }
        group = g;
        sum += z;
        count += 1;
    }
    if count > 0 {
        pos.push(group as f64 * target_mm);
        means.push(sum / count as f64);
    }
    (pos, means)
}

/// Marks both samples of every step |Δz| ≥ α Δx (§7.5) and interpolates over them.
fn remove_spikes(z: &mut [f64], spacing_mm: f64, alpha: f64) -> Vec<bool> {
    let threshold = alpha * spacing_mm;
    let mut spike = vec![false; z.len()];
    for i in 1..z.len() {
        if (z[i] - z[i - 1]).abs() >= threshold {
            spike[i - 1] = true;
            spike[i] = true;
        }
    }
    for (v, &s) in z.iter_mut().zip(&spike) {
        if s {
            *v = f64::NAN;
        }
    }
    if spike.iter().all(|&s| s) {
        return spike;
    }
    crate::profile::fill_dropouts(z);
    spike
}

/// Mean segment depth of one baseline after slope suppression.
fn msd(z_mm: &[f64]) -> f64 {
    let r = remove_line(z_mm);
    let half = r.len() / 2;
    let peak = |s: &[f64]| s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    0.5 * (peak(&r[..half]) + peak(&r[half..])) - mean
}

/// Index of the baseline a position belongs to: (0, L] is the first, the
/// reading at 0 included; (L, 2L] the second; and so on.
fn segment_of(pos_mm: f64, length_mm: f64) -> usize {
    ((pos_mm / length_mm - 1e-9).ceil().max(1.0) as usize) - 1
}

/// Computes the MPD of a profile per ISO 13473-1:2019.
pub fn mean_profile_depth(profile: &Profile, options: &MpdOptions) -> Result<MpdResult, Error> {
    options.validate()?;
    let native_mm = profile.spacing_m * 1e3;
    // Baselines lie at multiples of their length along the file's x; counting
    // from the last multiple before the first sample keeps them there for any
    // start (negative, or far along a road) without empty baselines before it.
    let seg_len = options.segment_length_mm;
    let absolute_mm = profile.start_m * 1e3;
    let start_mm = absolute_mm - (absolute_mm / seg_len).floor() * seg_len;
    let heights_mm: Vec<f64> = profile.heights_m.iter().map(|z| z * 1e3).collect();
    let (pos, mut z) = if native_mm < options.resample_spacing_mm * 0.999 {
        resample_by_averaging(&heights_mm, start_mm, native_mm, options.resample_spacing_mm)
    } else {
        let pos = (0..heights_mm.len()).map(|i| start_mm + i as f64 * native_mm).collect();
        (pos, heights_mm)
    };
    let spacing_mm = if pos.len() > 1 {
        (pos[pos.len() - 1] - pos[0]) / (pos.len() - 1) as f64
    } else {
        native_mm
    };
    let spike = remove_spikes(&mut z, spacing_mm, options.spike_alpha);
    if let Some(cutoff) = options.lowpass_cutoff_mm {
        z = Biquad::butterworth_lowpass(cutoff, spacing_mm).filtfilt(&z);
    }

    let n_seg = segment_of(*pos.last().unwrap_or(&0.0), seg_len) + 1;
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n_seg];
    for (i, &p) in pos.iter().enumerate() {
        members[segment_of(p, seg_len)].push(i);
    }
    let mut raw_total = vec![0usize; n_seg];
    let mut raw_dropouts = vec![0usize; n_seg];
    for (i, &d) in profile.dropout.iter().enumerate() {
        let s = segment_of(start_mm + i as f64 * native_mm, seg_len).min(n_seg - 1);
        raw_total[s] += 1;
        raw_dropouts[s] += d as usize;
    }

    let full = seg_len / spacing_mm;
    let mut segments = Vec::new();
    for (s, idx) in members.iter().enumerate() {
        if (idx.len() as f64) < 0.9 * full || idx.len() < 4 {
            continue;
        }
        let zs: Vec<f64> = idx.iter().map(|&i| z[i]).collect();
        let dropout_fraction = raw_dropouts[s] as f64 / raw_total[s].max(1) as f64;
        let spike_fraction = idx.iter().filter(|&&i| spike[i]).count() as f64 / idx.len() as f64;
        let msd_mm = msd(&zs);
        segments.push(Segment {
            start_mm: (absolute_mm / seg_len).floor() * seg_len + s as f64 * seg_len,
            msd_mm,
            dropout_fraction,
            spike_fraction,
            valid: msd_mm.is_finite()
                && dropout_fraction <= options.max_dropout_fraction
                && spike_fraction <= options.max_spike_fraction,
        });
    }
    let valid: Vec<f64> = segments.iter().filter(|s| s.valid).map(|s| s.msd_mm).collect();
    let mpd_mm = (!valid.is_empty()).then(|| valid.iter().sum::<f64>() / valid.len() as f64);
    let stdev_mm = (valid.len() > 1).then(|| {
        let m = mpd_mm.unwrap_or(0.0);
        (valid.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (valid.len() - 1) as f64).sqrt()
    });
    Ok(MpdResult {
        mpd_mm,
        stdev_mm,
        valid_segments: valid.len(),
        total_segments: segments.len(),
        spike_points: spike.iter().filter(|&&s| s).count(),
        spacing_mm,
        segments,
    })
}

/// Estimated texture depth from MPD, ISO 13473-1:2019 §8: ETD = 0.2 + 0.8 MPD (mm).
pub fn estimated_texture_depth_mm(mpd_mm: f64) -> f64 {
    0.2 + 0.8 * mpd_mm
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn averaging_groups_like_the_standard() {
        // 0.25 mm readings into 0.5 mm: (0, 0.25, 0.5) → 0.5, (0.75, 1.0) → 1.0.
        let (p, m) = resample_by_averaging(&[0.0, 1.0, 2.0, 3.0, 4.0], 0.0, 0.25, 0.5);
        assert_eq!(p, vec![0.5, 1.0]);
        assert_eq!(m, vec![1.0, 3.5]);
    }

    #[test]
    fn spikes_mark_both_neighbours() {
        let mut z = vec![0.0, 0.0, 5.0, 0.0, 0.0];
        let s = remove_spikes(&mut z, 0.5, 3.0);
        assert_eq!(s, vec![false, true, true, true, false]);
        assert_eq!(z, vec![0.0; 5]);
    }
}
