//! Raw samples → uniform grid, with drop-outs interpolated.
//!
//! ISO 13473-1:2019 §7.3: drop-outs are replaced by linear interpolation
//! between the nearest valid readings; at the start and end of the profile,
//! by the nearest valid reading. Rows missing from the x column (a step more
//! than 1.5 times the typical step) are gaps and are treated the same way.

use super::{GridChoice, Profile, RawSamples, ReadError, ReadOptions, MAX_SAMPLES, MIN_LENGTH_MM};

/// Steps that differ from the mean step by less than this fraction count as
/// uniform: instrument files round x to a few decimals (the CAPTIF file's
/// 0.0375 mm step is written as 0.037 or 0.038).
const UNIFORM_TOLERANCE: f64 = 0.1;

/// A step longer than this many typical steps is a gap of missing rows.
const GAP_FACTOR: f64 = 1.5;

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Fills NaN runs by linear interpolation in index (the grid is uniform) and
/// the ends by the nearest valid value. Returns the mask of filled points.
pub(crate) fn fill_dropouts(z: &mut [f64]) -> Vec<bool> {
    let mask: Vec<bool> = z.iter().map(|v| v.is_nan()).collect();
    let valid: Vec<usize> = (0..z.len()).filter(|&i| !mask[i]).collect();
    let (Some(&first), Some(&last)) = (valid.first(), valid.last()) else {
        return mask;
    };
    for i in 0..first {
        z[i] = z[first];
    }
    for i in last + 1..z.len() {
        z[i] = z[last];
    }
    for pair in valid.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if b > a + 1 {
            let (za, zb) = (z[a], z[b]);
            for (k, v) in z[a + 1..b].iter_mut().enumerate() {
                let t = (k + 1) as f64 / (b - a) as f64;
                *v = za + t * (zb - za);
            }
        }
    }
    mask
}

/// Heights on the grid `x0 + k h`, from the samples around each grid point:
/// linear interpolation for a grid as fine as the samples, the mean of the
/// samples in the cell for a coarser one (averaging avoids aliasing, as the
/// ISO 13473-1 resampling by averaging does). NaN marks a drop-out; the second
/// vector marks points inside gaps.
fn resample(x: &[f64], z: &[f64], h: f64, typical_step: f64) -> (Vec<f64>, Vec<bool>) {
    let x0 = x[0];
    let n = ((x[x.len() - 1] - x0) / h + 1e-9).floor() as usize + 1;
    let mut out = vec![f64::NAN; n];
    let mut gap = vec![false; n];
    let averaging = h > 2.0 * typical_step;
    let mut i = 0usize;
    for k in 0..n {
        let xk = x0 + k as f64 * h;
        if averaging {
            let (lo, hi) = (xk - 0.5 * h, xk + 0.5 * h);
            while i < x.len() && x[i] < lo {
                i += 1;
            }
            let (mut sum, mut count, mut any) = (0.0, 0usize, false);
            let mut j = i;
            while j < x.len() && x[j] < hi {
                any = true;
                if !z[j].is_nan() {
                    sum += z[j];
                    count += 1;
                }
                j += 1;
            }
            if count > 0 {
                out[k] = sum / count as f64;
            }
            gap[k] = !any;
        } else {
            while i + 1 < x.len() && x[i + 1] <= xk {
                i += 1;
            }
            if i + 1 >= x.len() {
                out[k] = z[x.len() - 1];
                continue;
            }
            let (xa, xb) = (x[i], x[i + 1]);
            if xb - xa > GAP_FACTOR * typical_step && xk > xa + 1e-12 {
                gap[k] = true;
                continue;
            }
            let t = (xk - xa) / (xb - xa);
            out[k] = z[i] + t * (z[i + 1] - z[i]);
        }
    }
    (out, gap)
}

pub(crate) fn to_uniform_grid(raw: RawSamples, options: &ReadOptions) -> Result<Profile, ReadError> {
    let RawSamples {
        x_m, z_m, mut report, ..
    } = raw;
    let length_mm = if x_m.len() > 1 {
        (x_m[x_m.len() - 1] - x_m[0]) * 1e3
    } else {
        0.0
    };
    if length_mm < MIN_LENGTH_MM {
        return Err(ReadError::TooShort {
            length_mm,
            min_mm: MIN_LENGTH_MM,
        });
    }
    if z_m.iter().all(|z| z.is_nan()) {
        return Err(ReadError::AllDropouts);
    }
    let steps: Vec<f64> = x_m.windows(2).map(|w| w[1] - w[0]).collect();
    let mean_step = (length_mm * 1e-3) / steps.len() as f64;
    let typical_step = median(&steps);
    let uniform = steps
        .iter()
        .all(|s| (s - mean_step).abs() <= UNIFORM_TOLERANCE * mean_step);

    let target_m = match options.grid {
        GridChoice::Native if uniform => None,
        GridChoice::Native => Some(typical_step),
        GridChoice::SpacingMm(s) => {
            if !(s.is_finite() && (0.001..=100.0).contains(&s)) {
                return Err(ReadError::Option {
                    name: "grid spacing_mm",
                    value: s.to_string(),
                    reason: "must lie between 0.001 and 100 mm".into(),
                });
            }
            Some(s * 1e-3)
        }
    };

    let (mut heights, gap, spacing_m) = match target_m {
        None => {
            let n = z_m.len();
            (z_m, vec![false; n], mean_step)
        }
        Some(h) => {
            let samples = ((length_mm * 1e-3) / h) as usize + 1;
            if samples > MAX_SAMPLES {
                return Err(ReadError::TooManySamples {
                    samples,
                    limit: MAX_SAMPLES,
                });
            }
            let (z, gap) = resample(&x_m, &z_m, h, typical_step);
            (z, gap, h)
        }
    };
    let filled = fill_dropouts(&mut heights);
    report.gap_points = gap.iter().filter(|&&g| g).count();
    report.dropout_points = filled.iter().zip(&gap).filter(|(&f, &g)| f && !g).count();
    report.resampled = target_m.is_some();
    Ok(Profile {
        start_m: x_m[0],
        spacing_m,
        heights_m: heights,
        dropout: filled,
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_interpolates_inside_and_holds_ends() {
        let mut z = vec![f64::NAN, 1.0, f64::NAN, f64::NAN, 4.0, f64::NAN];
        let mask = fill_dropouts(&mut z);
        assert_eq!(z, vec![1.0, 1.0, 2.0, 3.0, 4.0, 4.0]);
        assert_eq!(mask, vec![true, false, true, true, false, true]);
    }

    #[test]
    fn resample_linear_and_gap() {
        let x = [0.0, 1.0, 2.0, 5.0, 6.0];
        let z = [0.0, 1.0, 2.0, 5.0, 6.0];
        let (out, gap) = resample(&x, &z, 0.5, 1.0);
        assert_eq!(out[1], 0.5);
        assert!(gap[5] && gap[9] && !gap[4] && !gap[10]);
        assert_eq!(out[10], 5.0);
    }
}
