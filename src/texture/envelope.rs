//! Enveloping of the profile (after von Meier, van Blokland & Heerkens 1992,
//! as the M+P report uses it): the tyre tread drapes over the peaks and does
//! not follow narrow pits, so the enveloped profile g is the lowest profile
//! above z whose curvature into a pit is limited: g ≥ z and g'' ≤ κ.
//!
//! g − κx²/2 is then concave, so it is the least concave majorant (upper
//! convex hull) of z − κx²/2; adding κx²/2 back gives g. The hull is found
//! exactly in O(n) (Andrew's monotone chain), with no iteration to converge.
//!
//! κ is a parameter (`max_curvature_per_m`). The seed does not give von
//! Meier's constant; the default, 500 m⁻¹ (radius of curvature 2 mm: the
//! tread follows a pit 4 mm wide and 1 mm deep, not a narrower one), is our
//! assumption, stated as such in the README, and enveloping is off unless asked.

use serde::{Deserialize, Serialize};

use crate::error::{check_range, Error};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EnvelopeOptions {
    pub max_curvature_per_m: f64,
}

impl Default for EnvelopeOptions {
    fn default() -> Self {
        EnvelopeOptions {
            max_curvature_per_m: 500.0,
        }
    }
}

/// The enveloped profile of heights on a grid of spacing `spacing_m`.
pub fn envelope(heights_m: &[f64], spacing_m: f64, options: &EnvelopeOptions) -> Result<Vec<f64>, Error> {
    let kappa = check_range("max_curvature_per_m", options.max_curvature_per_m, 1.0, 1e6)?;
    let n = heights_m.len();
    let centre = (n as f64 - 1.0) / 2.0;
    let x: Vec<f64> = (0..n).map(|i| (i as f64 - centre) * spacing_m).collect();
    let bowl = |xi: f64| 0.5 * kappa * xi * xi;
    let y: Vec<f64> = heights_m.iter().zip(&x).map(|(z, &xi)| z - bowl(xi)).collect();
    // Upper hull: keep turning clockwise.
    let mut hull: Vec<usize> = Vec::with_capacity(n);
    for i in 0..n {
        while hull.len() >= 2 {
            let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let cross = (x[b] - x[a]) * (y[i] - y[a]) - (y[b] - y[a]) * (x[i] - x[a]);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(i);
    }
    let mut g = vec![0.0; n];
    for pair in hull.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        for i in a..=b {
            let t = if b > a { (i - a) as f64 / (b - a) as f64 } else { 0.0 };
            g[i] = y[a] + t * (y[b] - y[a]) + bowl(x[i]);
        }
    }
    if n == 1 {
        g[0] = heights_m[0];
    }
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_narrow_pit_is_bridged_and_peaks_kept() {
        // Flat at 0 with a 3 mm deep pit 3 samples wide at 1 mm spacing.
        let mut z = vec![0.0; 41];
        for v in &mut z[19..22] {
            *v = -3e-3;
        }
        let g = envelope(&z, 1e-3, &EnvelopeOptions::default()).unwrap();
        assert!(g.iter().zip(&z).all(|(g, z)| g >= &(z - 1e-15)));
        // The envelope spans samples 18..22 by the parabola of curvature κ:
        // sag κ (x − x18)(x22 − x) / 2, i.e. 1 mm in the middle, 0.75 mm beside.
        assert!((g[20] + 1.0e-3).abs() < 1e-12, "{}", g[20]);
        assert!((g[19] + 0.75e-3).abs() < 1e-12, "{}", g[19]);
        assert!((g[21] + 0.75e-3).abs() < 1e-12, "{}", g[21]);
        assert!(g[0].abs() < 1e-12 && g[18].abs() < 1e-12 && g[40].abs() < 1e-12);
    }

    #[test]
    fn a_smooth_profile_is_unchanged() {
        // A sine whose curvature (A k²) stays below κ is its own envelope.
        let (a, lam) = (1e-3, 0.1);
        let k = 2.0 * std::f64::consts::PI / lam;
        assert!(a * k * k < 500.0);
        let z: Vec<f64> = (0..1000).map(|i| a * (k * i as f64 * 1e-3).sin()).collect();
        let g = envelope(&z, 1e-3, &EnvelopeOptions::default()).unwrap();
        let worst = g.iter().zip(&z).map(|(g, z)| (g - z).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-9, "{worst}");
    }
}
