//! The road as the contact solver sees it: elements of the tread's length,
//! each with its texture, its top and its contact law, repeating around the
//! profile.
//!
//! The seed repeats its 2.8 m profile to cover ten revolutions (appendix B,
//! road_texture.m). A measured profile does not end where it starts, so a
//! plain repetition puts a step at the seam. The linear trend through the
//! profile's two ends is removed first: z − (z_N − z₀) x/L, with z₀ and z_N
//! the means of the first and last tenth of the profile. Means over a tenth
//! (hundreds of mm) leave the texture itself alone: a 5 mm mean would carry
//! the local texture into a ramp over the whole road, which is long-wave
//! content the road does not have.

use rustfft::{num_complex::Complex, FftPlanner};

use crate::contact::{ContactLaw, ElementLaw, TreadParams};
use crate::error::Error;
use crate::profile::Profile;

/// Fraction of the profile averaged at each end to join the seam.
const SEAM_AVERAGE_FRACTION: f64 = 0.1;

/// The discretised road.
#[derive(Debug, Clone)]
pub struct Road {
    /// Top of each element's texture, m (relative to the profile's mean).
    pub top_m: Vec<f64>,
    pub laws: Vec<ElementLaw>,
    pub element_length_m: f64,
}

impl Road {
    /// Elements of length δx (= the tread element) from a profile.
    pub fn from_profile(profile: &Profile, tread: &TreadParams, law: ContactLaw) -> Result<Road, Error> {
        let dx = tread.element_length_m();
        let h = &profile.heights_m;
        let spacing = profile.spacing_m;
        let length = spacing * (h.len() - 1) as f64;
        let elements = (length / dx).floor() as usize;
        if elements < 8 {
            return Err(Error::Analysis(format!(
                "profile of {:.1} mm is shorter than 8 tread elements ({:.1} mm)",
                length * 1e3,
                8.0 * dx * 1e3
            )));
        }
        let seamless = remove_seam_trend(h);
        let mean = seamless.iter().sum::<f64>() / seamless.len() as f64;
        // Points per element: the profile's own, or 4 at least (the bearing
        // curve needs a few); linear interpolation between samples.
        let per_element = ((dx / spacing).round() as usize).max(4);
        let sample = |x: f64| {
            let u = (x / spacing).clamp(0.0, (h.len() - 1) as f64);
            let i = (u.floor() as usize).min(h.len() - 2);
            let t = u - i as f64;
            seamless[i] * (1.0 - t) + seamless[i + 1] * t - mean
        };
        let mut top = Vec::with_capacity(elements);
        let mut laws = Vec::with_capacity(elements);
        for e in 0..elements {
            let z: Vec<f64> = (0..per_element)
                .map(|k| sample((e as f64 + (k as f64 + 0.5) / per_element as f64) * dx))
                .collect();
            top.push(z.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
            laws.push(ElementLaw::from_texture(
                &z,
                dx,
                tread.block_width_m,
                tread.block_height_m,
                tread.shear_modulus_pa,
                law,
            ));
        }
        Ok(Road {
            top_m: top,
            laws,
            element_length_m: dx,
        })
    }

    pub fn elements(&self) -> usize {
        self.top_m.len()
    }

    /// Length of one repetition of the road, m.
    pub fn period_m(&self) -> f64 {
        self.elements() as f64 * self.element_length_m
    }

    /// Element under a material index (the road repeats).
    pub fn element(&self, index: i64) -> usize {
        index.rem_euclid(self.elements() as i64) as usize
    }

    /// The same road with element j of the result the element j − `shift`
    /// of this one: the texture that was at index 0 is at `shift`.
    pub fn rotated(mut self, shift: i64) -> Road {
        let e = self.elements();
        let k = shift.rem_euclid(e as i64) as usize;
        self.top_m.rotate_right(k);
        self.laws.rotate_right(k);
        self
    }
}

/// Height of the road's highest point above its mean plane, m: the profile
/// as the road takes it (seam trend removed, mean zero). The tread must not
/// meet it outside the contact grid (docs/model.md, "Grid margin").
pub fn peak_above_mean_m(profile: &Profile) -> f64 {
    let h = remove_seam_trend(&profile.heights_m);
    let mean = h.iter().sum::<f64>() / h.len() as f64;
    h.iter().fold(f64::NEG_INFINITY, |m, z| m.max(z - mean)).max(0.0)
}

/// Removes the line through the means of the first and last tenth (their
/// centres are `len − k` samples apart), so that both ends sit at one level.
pub(crate) fn remove_seam_trend(h: &[f64]) -> Vec<f64> {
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
pub(crate) fn edit_periodic_spectrum(heights_m: &[f64], edit: impl FnOnce(&mut [Complex<f64>])) -> (Vec<f64>, f64) {
    let h = remove_seam_trend(heights_m);
    let n = h.len();
    let mean = h.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = h.iter().map(|z| Complex::new(z - mean, 0.0)).collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(n).process(&mut buf);
    edit(&mut buf);
    planner.plan_fft_inverse(n).process(&mut buf);
    (buf.iter().map(|c| c.re / n as f64).collect(), mean)
}
