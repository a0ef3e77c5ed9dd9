//! Contact stiffness of one road element under one tread element: how the
//! force grows as the element's texture indents the tread.
//!
//! Andersson and Kropp (JSV 318, 2008) give each road element its own
//! nonlinear spring from the texture inside it and the tread's elasticity:
//! soft at first touch (few asperities, small area), stiffening to infinity
//! at full indentation of the tread layer (MODEL.md 3.2). The seed computes
//! the force of a flat circular punch on an incompressible elastic layer
//! (Yang 1998), F = 3π μ r⁴ d / (2 h³), with r the radius of the contact
//! area and h the un-indented tread height, and fits F = a d⁵.
//!
//! Here the law is tabulated from the element's own bearing-area curve:
//! at indentation s the contact length is the part of the element's profile
//! above z_max − s, the contact area A(s) that length times the element width,
//! the equivalent punch radius r(s) = √(A/π). The incremental stiffness of a
//! punch of radius r on a layer of thickness h bonded to the belt is
//!
//! ```text
//! k(r, h) = 8 μ r [1 + (3π/16) (r/h)³]
//! ```
//!
//! whose two limits are exact: 8μr, the flat punch on an incompressible
//! half-space (Boussinesq; 4μr/(1 − ν) with ν = ½) when r ≪ h, and
//! 3πμr⁴/(2h³), Yang's thin incompressible layer, when r ≫ h. The sum is our
//! interpolation between them. F(d) = ∫₀^d k(r(s), h_t − s) ds, integrated
//! on a table; F is monotone (k ≥ 0), as the solver needs, and diverges as
//! d → h_t. The seed's fifth-power fit is offered as
//! [`ContactLaw::FifthPower`], fitted to the same table by least squares.

use serde::{Deserialize, Serialize};

/// Which force-indentation law the road elements get.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ContactLaw {
    /// The element's own tabulated law (default).
    #[default]
    Tabulated,
    /// F = a d⁵ fitted to the tabulated law up to half the tread height (seed
    /// appendix B, road_texture.m).
    FifthPower,
}

/// Points of each element's table.
const TABLE_POINTS: usize = 48;
/// The table reaches this fraction of the tread height; beyond it the last
/// slope continues (a contact this deep means the load is unphysical).
const TABLE_DEPTH_FRACTION: f64 = 0.9;

/// The force-indentation law of one road element.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementLaw {
    /// Indentation grid, m (starts at 0, uniform).
    step_m: f64,
    /// Force at each grid point, N.
    force_n: Vec<f64>,
    /// a of F = a d⁵ when the fifth-power law is in use.
    fifth_power: Option<f64>,
}

/// The punch stiffness k(r, h), N/m (module docs).
pub fn punch_stiffness_n_per_m(shear_modulus_pa: f64, radius_m: f64, layer_m: f64) -> f64 {
    8.0 * shear_modulus_pa * radius_m * (1.0 + 3.0 * std::f64::consts::PI / 16.0 * (radius_m / layer_m).powi(3))
}

/// The count of the ascending `depths` at most `s`, counted on from
/// `from`, the count at an earlier s no larger: for indentations that only
/// rise, the count `depths.partition_point(|&d| d <= s)` gives, found by
/// moving forward (each depth passed once over a whole table) instead of
/// by a search each time.
fn count_within(depths: &[f64], from: usize, s: f64) -> usize {
    from + depths[from..].iter().take_while(|&&d| d <= s).count()
}

impl ElementLaw {
    /// The law of an element whose texture heights (m, any reference) are
    /// `heights_m`, sampled uniformly over its length `length_m`, under a
    /// tread element of width `width_m`, height `tread_height_m` and shear
    /// modulus `shear_modulus_pa`.
    pub fn from_texture(
        heights_m: &[f64],
        length_m: f64,
        width_m: f64,
        tread_height_m: f64,
        shear_modulus_pa: f64,
        law: ContactLaw,
    ) -> Self {
        let top = heights_m.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let mut depths: Vec<f64> = heights_m.iter().map(|z| top - z).collect();
        depths.sort_by(f64::total_cmp);
        let points = heights_m.len() as f64;
        // Bearing length at indentation s: the share of the points within s
        // of the top, times the element's length (the top point counts from
        // first touch, so a flat element has its full area at once). As a
        // ratio of counts, k copies of the points give the same law to the
        // bit: an area scan's strip of identical lines is the line's law.
        debug_assert!(depths.iter().all(|d| !d.is_nan()), "texture heights are numbers");
        // The indentations s below only rise, so the count of depths within
        // s moves forward from where it was ([`count_within`]).
        let mut touching = 0;
        let mut area = |s: f64| {
            touching = count_within(&depths, touching, s);
            (touching.max(1) as f64 / points * length_m).min(length_m) * width_m
        };
        let d_max = TABLE_DEPTH_FRACTION * tread_height_m;
        let step = d_max / (TABLE_POINTS - 1) as f64;
        let mut force = Vec::with_capacity(TABLE_POINTS);
        force.push(0.0);
        // Midpoint rule on sub-steps: the bearing curve is a step function.
        let sub = 8;
        let h = step / sub as f64;
        for i in 1..TABLE_POINTS {
            let mut f = force[i - 1];
            for j in 0..sub {
                let s = (i - 1) as f64 * step + (j as f64 + 0.5) * h;
                let r = (area(s) / std::f64::consts::PI).sqrt();
                f += punch_stiffness_n_per_m(shear_modulus_pa, r, tread_height_m - s) * h;
            }
            force.push(f);
        }
        let fifth_power = (law == ContactLaw::FifthPower).then(|| {
            // Least squares of F = a d⁵ over d ≤ h_t/2: a = Σ F d⁵ / Σ d¹⁰.
            let (mut num, mut den) = (0.0, 0.0);
            for (i, f) in force.iter().enumerate() {
                let d = i as f64 * step;
                if d <= tread_height_m / 2.0 {
                    num += f * d.powi(5);
                    den += d.powi(10);
                }
            }
            num / den
        });
        ElementLaw {
            step_m: step,
            force_n: force,
            fifth_power,
        }
    }

    /// Force F(d), N, and its slope dF/dd, N/m, at indentation d, m (0 for d ≤ 0).
    pub fn force_and_slope(&self, d_m: f64) -> (f64, f64) {
        if d_m <= 0.0 {
            return (0.0, 0.0);
        }
        if let Some(a) = self.fifth_power {
            return (a * d_m.powi(5), 5.0 * a * d_m.powi(4));
        }
        let x = d_m / self.step_m;
        let last = self.force_n.len() - 1;
        let i = (x.floor() as usize).min(last - 1);
        let slope = (self.force_n[i + 1] - self.force_n[i]) / self.step_m;
        (self.force_n[i] + slope * (d_m - i as f64 * self.step_m), slope)
    }

    /// A linear law F = k d up to `depth_m` (its table's reach): the
    /// closed-form case of the loss laws' tests.
    pub fn linear(stiffness_n_per_m: f64, depth_m: f64) -> Self {
        let step = depth_m / (TABLE_POINTS - 1) as f64;
        ElementLaw {
            step_m: step,
            force_n: (0..TABLE_POINTS).map(|i| stiffness_n_per_m * i as f64 * step).collect(),
            fifth_power: None,
        }
    }

    /// Indentation at which the law carries `force_n`, m (inverse of F).
    pub fn indentation_for(&self, force_n: f64) -> f64 {
        if force_n <= 0.0 {
            return 0.0;
        }
        if let Some(a) = self.fifth_power {
            return (force_n / a).powf(0.2);
        }
        let last = self.force_n.len() - 1;
        let i = self.force_n.partition_point(|&f| f < force_n).clamp(1, last) - 1;
        let slope = (self.force_n[i + 1] - self.force_n[i]) / self.step_m;
        i as f64 * self.step_m + (force_n - self.force_n[i]) / slope
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Counted forward over rising indentations, the depths within each
    /// are those a search finds: below every depth, on ties and on a depth
    /// itself, between them and beyond the deepest.
    #[test]
    fn the_forward_count_is_the_search() {
        let mut depths: Vec<f64> = (0..200)
            .map(|i| ((i * 37 % 101) as f64 * 0.013).powi(2) * 1e-3)
            .collect();
        depths.extend([0.0, 0.0, 2e-5, 2e-5, 2e-5]);
        depths.sort_by(f64::total_cmp);
        let mut from = 0;
        // A grid of indentations with every fifth depth itself among them.
        let mut rising: Vec<f64> = (0..400).map(|k| k as f64 * 0.5e-6 - 1e-6).collect();
        rising.extend(depths.iter().step_by(5).chain(&[2e-5, 1.0]));
        rising.sort_by(f64::total_cmp);
        for s in rising {
            from = count_within(&depths, from, s);
            assert_eq!(from, depths.partition_point(|&d| d <= s), "s = {s}");
        }
        assert_eq!(from, depths.len());
    }
}
