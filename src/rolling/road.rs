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

use crate::contact::{ContactLaw, ElementLaw, TreadParams};
use crate::error::Error;
use crate::profile::Profile;
use crate::util::periodic::remove_seam_trend;

/// The discretised road: one line of elements under every tread column
/// (a profile), or a line of its own under each column (an area scan,
/// [`Road::from_column_strips`]).
#[derive(Debug, Clone)]
pub struct Road {
    /// Top of each element's texture, m (relative to the road's mean),
    /// element after element, each with its `lines` lines across:
    /// `top_m[element * lines + line]`.
    pub top_m: Vec<f64>,
    pub laws: Vec<ElementLaw>,
    pub element_length_m: f64,
    /// 1 for a profile (the same road under every column), else the
    /// number of tread columns.
    pub lines: usize,
}

impl Road {
    /// Elements of length δx (= the tread element) from a profile.
    pub fn from_profile(profile: &Profile, tread: &TreadParams, law: ContactLaw) -> Result<Road, Error> {
        Road::from_column_strips(&[vec![profile.heights_m.as_slice()]], profile.spacing_m, tread, law)
    }

    /// Elements of length δx from an area scan: `strips[c]` holds the
    /// lines of texture under tread column c (one strip for all columns,
    /// as a profile gives). Each element's contact law is built from all
    /// the points of its strip over its length, the bearing area of the
    /// area under the element, and its top is their highest. The lines
    /// each lose their seam trend; the road's mean plane is the mean of the
    /// lines' means, so a strip of copies of one line is that line's road.
    pub fn from_column_strips(
        strips: &[Vec<&[f64]>],
        spacing: f64,
        tread: &TreadParams,
        law: ContactLaw,
    ) -> Result<Road, Error> {
        let dx = tread.element_length_m();
        let n = strips.iter().flatten().map(|l| l.len()).min().unwrap_or(0);
        let length = spacing * n.saturating_sub(1) as f64;
        let elements = (length / dx).floor() as usize;
        if elements < 8 || strips.iter().any(|s| s.is_empty()) {
            return Err(Error::Analysis(format!(
                "profile of {:.1} mm is shorter than 8 tread elements ({:.1} mm)",
                length * 1e3,
                8.0 * dx * 1e3
            )));
        }
        let seamless: Vec<Vec<Vec<f64>>> = strips
            .iter()
            .map(|strip| strip.iter().map(|h| remove_seam_trend(&h[..n])).collect())
            .collect();
        let line_means: Vec<f64> = seamless
            .iter()
            .flatten()
            .map(|h| h.iter().sum::<f64>() / h.len() as f64)
            .collect();
        // m0 + mean of the differences: exactly m0 when every line is the same.
        let m0 = line_means[0];
        let mean = m0 + line_means.iter().map(|m| m - m0).sum::<f64>() / line_means.len() as f64;
        // Points per element: the profile's own, or 4 at least (the bearing
        // curve needs a few); linear interpolation between samples.
        let per_element = ((dx / spacing).round() as usize).max(4);
        let sample = |h: &[f64], x: f64| {
            let u = (x / spacing).clamp(0.0, (n - 1) as f64);
            let i = (u.floor() as usize).min(n - 2);
            let t = u - i as f64;
            h[i] * (1.0 - t) + h[i + 1] * t - mean
        };
        let lines = strips.len();
        // Each element's laws (one per strip) on all cores: an area run's
        // road is elements × columns laws, each its own sort and table.
        let element_ids: Vec<usize> = (0..elements).collect();
        let per_strip = crate::parallel::map_on_all_cores(&element_ids, |&e| {
            seamless
                .iter()
                .map(|strip| {
                    let z: Vec<f64> = strip
                        .iter()
                        .flat_map(|h| {
                            (0..per_element)
                                .map(move |k| sample(h, (e as f64 + (k as f64 + 0.5) / per_element as f64) * dx))
                        })
                        .collect();
                    let top = z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                    let element_law = ElementLaw::from_texture(
                        &z,
                        dx,
                        tread.block_width_m,
                        tread.block_height_m,
                        tread.shear_modulus_pa,
                        law,
                    );
                    (top, element_law)
                })
                .collect::<Vec<_>>()
        });
        let (top, laws) = per_strip.into_iter().flatten().unzip();
        Ok(Road {
            top_m: top,
            laws,
            element_length_m: dx,
            lines,
        })
    }

    /// Top of element `element` under tread column `column`, m.
    pub fn top(&self, element: usize, column: usize) -> f64 {
        self.top_m[element * self.lines + self.line_of(column)]
    }

    /// Contact law of element `element` under tread column `column`.
    pub fn law(&self, element: usize, column: usize) -> &ElementLaw {
        &self.laws[element * self.lines + self.line_of(column)]
    }

    fn line_of(&self, column: usize) -> usize {
        if self.lines == 1 {
            0
        } else {
            column
        }
    }

    /// Whether the road is the same under each column and its mirror across
    /// the tread's centre line (`columns` columns): then a symmetric tyre's
    /// solution is symmetric too.
    pub fn is_mirror_symmetric(&self, columns: usize) -> bool {
        self.lines == 1
            || (0..self.elements()).all(|e| {
                (0..columns / 2).all(|c| {
                    let m = columns - 1 - c;
                    self.top(e, c) == self.top(e, m) && self.law(e, c) == self.law(e, m)
                })
            })
    }

    pub fn elements(&self) -> usize {
        self.top_m.len() / self.lines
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
        let k = shift.rem_euclid(e as i64) as usize * self.lines;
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
