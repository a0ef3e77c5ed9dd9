//! Synthetic profiles of the seed's surface categories (ISO 10844, SMA, DAC,
//! TLA, PAC, DPAC, surface dressing), built the way the surfaces are built:
//! a line through a layer of chippings.
//!
//! Why a construction model and not a target spectrum: no numeric 1/3-octave
//! spectra or skewness per category were found to cite (the seed's fig. 25
//! and the measurement report's spectra are figures without tables), and a
//! spectrum with random phases would give Rsk ≈ 0 for every category, which
//! is exactly the property the seed found to matter (MODEL.md, "surface
//! dressings fall off the trend"). Macro texture is "formed by the individual
//! chippings" (M+P report table II, after Sandberg and Ejsmont 2002), so the
//! profile is made of chippings:
//!
//! - every chip has a round plan of diameter D drawn uniformly from the
//!   mix's chip fraction d/D, a thickness [`CHIP_THICKNESS_RATIO`] · D, and
//!   a superellipsoid upper face ([`CHIP_SHAPE_EXPONENT`]: flat on top,
//!   steep at the rim);
//! - the profile line crosses it at a random lateral offset, so it sees a
//!   chord of the chip (lower and shorter when off centre);
//! - chips follow one another along the line with exponential gaps;
//! - rolled asphalt mixes have their chip tops pressed into one plane and a
//!   floor of mortar or open pores below it ("negative texture" in Sandberg
//!   and Ejsmont's terms); a surface dressing has its chips standing on the
//!   old surface, tops at their own height, in a binder film ("positive
//!   texture").
//!
//! The chip fractions are the mixes' designations (sources per
//! [`Recipe::source`]); the shape ratios are texroll's stated assumptions,
//! listed in [`Recipe`] and in the README, except the dense mixes' mortar
//! depth, which is set so that the ISO 10844 surface has the MPD that
//! standard prescribes. Skewness and spectra are outputs, not inputs: that
//! conventional surfaces come out with negative Rsk and dressings with Rsk
//! much nearer zero is a check of the construction against the seed
//! (fig. 25).

use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::error::{check_range, Error};
use crate::profile::Profile;

/// Chip thickness over chip size. Rolled chips lie on their flattest face;
/// 0.6 is texroll's assumption for cubical crushed stone (no source found
/// for a mean value; EN 13043 limits only the share of flaky chips).
pub const CHIP_THICKNESS_RATIO: f64 = 0.6;

/// Exponent p of the chip's superellipsoid upper face (2 would be an
/// ellipsoid): crushed stone has flat faces and rounded edges, and lies flat
/// face up after rolling; texroll assumes p = 4, a rounded box. Must be even.
pub const CHIP_SHAPE_EXPONENT: i32 = 4;

/// How the chips sit in the surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Build {
    /// Asphalt concrete rolled hot: chip tops in one plane, the gaps filled
    /// with mortar up to `mortar_depth` chip thicknesses below that plane.
    RolledDense { mortar_depth: f64 },
    /// Stone skeleton with open gaps (gap-graded and porous mixes): the
    /// laser sees down into each gap to a depth uniform in
    /// [`pore_depth_min`, 1] chip thicknesses below the top plane.
    RolledOpen { pore_depth_min: f64 },
    /// Chips spread on a binder film over the old surface: chip bottoms on
    /// the surface, binder up to `binder_rise` chip thicknesses.
    Spread { binder_rise: f64 },
}

/// One surface category: what it is made of and how.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Recipe {
    pub category: Category,
    /// Chip fraction d/D of the surface layer, mm.
    pub chip_min_mm: f64,
    pub chip_max_mm: f64,
    pub build: Build,
    /// Mean gap between chips along the line over the mean chip size
    /// (texroll's assumption, scaled with the mix's air voids: dense 0.15,
    /// stone skeleton 0.25, porous 0.4).
    pub gap_ratio: f64,
    /// Where the chip fraction comes from.
    pub source: &'static str,
}

/// The seven categories of the seed (MODEL.md, "Surface categories").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Category {
    Iso,
    Sma,
    Dac,
    Tla,
    Pac,
    Dpac,
    Dressing,
}

impl Category {
    pub const ALL: [Category; 7] = [
        Category::Iso,
        Category::Sma,
        Category::Dac,
        Category::Tla,
        Category::Pac,
        Category::Dpac,
        Category::Dressing,
    ];

    /// The six the seed's regression keeps (dressings excluded, MODEL.md):
    /// all but the last of [`Category::ALL`].
    pub const CONVENTIONAL: &'static [Category] = Category::ALL.split_at(6).0;

    pub fn name(self) -> &'static str {
        match self {
            Category::Iso => "ISO",
            Category::Sma => "SMA",
            Category::Dac => "DAC",
            Category::Tla => "TLA",
            Category::Pac => "PAC",
            Category::Dpac => "DPAC",
            Category::Dressing => "DRESSING",
        }
    }

    pub fn parse(name: &str) -> Result<Category, Error> {
        Category::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                Error::parameter(
                    "category",
                    name,
                    "must be one of ISO, SMA, DAC, TLA, PAC, DPAC, DRESSING",
                )
            })
    }

    /// What the category is built of (module docs).
    pub fn recipe(self) -> Recipe {
        const DENSE_GAP: f64 = 0.15;
        const SKELETON_GAP: f64 = 0.25;
        const POROUS_GAP: f64 = 0.4;
        // Open gaps reach at least half a chip thickness down (assumption).
        const OPEN: Build = Build::RolledOpen { pore_depth_min: 0.5 };
        let (chip_min_mm, chip_max_mm, build, gap_ratio, source) = match self {
            Category::Iso => (
                2.0,
                8.0,
                Build::RolledDense {
                    mortar_depth: ISO_MORTAR_DEPTH,
                },
                DENSE_GAP,
                "ISO 10844: dense asphalt 0/8 (coarse chips 2/8); mortar depth set to give its MPD of 0.5 mm",
            ),
            Category::Dac => (
                2.0,
                16.0,
                Build::RolledDense {
                    mortar_depth: ISO_MORTAR_DEPTH,
                },
                DENSE_GAP,
                "dense asphalt concrete 0/16 (Dutch DAB 0/16, EN 13108-1 AC 16 surf); coarse chips 2/16; mortar as ISO",
            ),
            Category::Sma => (
                4.0,
                11.0,
                OPEN,
                SKELETON_GAP,
                "stone mastic asphalt 0/11 (EN 13108-5 SMA 11); stone skeleton 4/11",
            ),
            Category::Tla => (
                2.0,
                6.0,
                OPEN,
                SKELETON_GAP,
                "thin layered asphalt 2/6, M+P report appendix A sections 3-4",
            ),
            Category::Pac => (
                4.0,
                16.0,
                OPEN,
                POROUS_GAP,
                "porous asphalt 0/16 (Dutch ZOAB 0/16, EN 13108-7 PA 16); stone skeleton 4/16",
            ),
            Category::Dpac => (
                4.0,
                8.0,
                OPEN,
                POROUS_GAP,
                "two-layer porous asphalt, top layer 4/8 over 11/16, M+P report appendix A",
            ),
            Category::Dressing => (
                5.0,
                8.0,
                Build::Spread { binder_rise: 0.5 },
                SKELETON_GAP,
                "5/8 surface dressing, M+P report appendix A section 40; binder to half the chip thickness",
            ),
        };
        Recipe {
            category: self,
            chip_min_mm,
            chip_max_mm,
            build,
            gap_ratio,
            source,
        }
    }
}

/// The dense mixes' mortar surface below the chip-top plane, in chip
/// thicknesses: set once so that the ISO surface's MPD over ten seeds is the
/// 0.5 mm that ISO 10844:2011 prescribes (0.5 ± 0.2 mm); DAC uses the same.
pub const ISO_MORTAR_DEPTH: f64 = 0.50;

/// A synthesized profile of `recipe`, `length_m` long at `spacing_m`,
/// reproducible by `seed`.
pub fn synthesize(recipe: &Recipe, seed: u64, length_m: f64, spacing_m: f64) -> Result<Profile, Error> {
    check_range("length_m", length_m, 0.1, 100.0)?;
    check_range("spacing_mm", spacing_m * 1e3, 0.01, recipe.chip_min_mm / 4.0)?;
    check_range("chip_min_mm", recipe.chip_min_mm, 0.5, 63.0)?;
    check_range("chip_max_mm", recipe.chip_max_mm, recipe.chip_min_mm, 63.0)?;
    check_range("gap_ratio", recipe.gap_ratio, 0.0, 5.0)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut profile = Profile::flat(spacing_m, length_m);
    let chips = lay_chips(recipe, &mut rng, profile.heights_m.len() as f64 * spacing_m);
    let z = surface_heights(recipe, &mut rng, &chips, profile.heights_m.len(), spacing_m);
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    profile.heights_m = z.into_iter().map(|h| h - mean).collect();
    Ok(profile)
}

/// The synthesized profile as a two-column file (x mm, z mm) whose header
/// names the category, its chips, the seed and the source of the fraction:
/// what `texroll synth --category` writes and the page loads.
pub fn category_file(category: Category, seed: u64, length_m: f64, spacing_m: f64) -> Result<String, Error> {
    let recipe = category.recipe();
    let profile = synthesize(&recipe, seed, length_m, spacing_m)?;
    let origin = format!(
        "category {}, chips {}/{} mm, seed {seed} ({})",
        category.name(),
        recipe.chip_min_mm,
        recipe.chip_max_mm,
        recipe.source
    );
    Ok(crate::texture::synth::to_csv(&profile, &origin))
}

/// One chip as the profile line meets it.
struct Chip {
    centre_m: f64,
    /// Half the chord the line cuts through the chip's round plan.
    half_chord_m: f64,
    /// Distance of the line from the chip's centre.
    offset_m: f64,
    radius_m: f64,
    thickness_m: f64,
    top_m: f64,
}

impl Chip {
    /// Height of the chip's upper face at `x_m` (−∞ off the chip): the upper
    /// half of a superellipsoid of exponent p = [`CHIP_SHAPE_EXPONENT`],
    /// top − (t/2)(1 − (1 − ρ^p)^(1/p)) at plan radius ρ, whose flank is
    /// vertical at the rim, half a thickness t below the top.
    fn face_m(&self, x_m: f64) -> f64 {
        let dx = x_m - self.centre_m;
        let rho2 = (dx * dx + self.offset_m * self.offset_m) / (self.radius_m * self.radius_m);
        chip_face_m(self.top_m, self.thickness_m, rho2)
    }
}

/// Height of a chip's upper face at squared plan radius ρ² (over the
/// chip's radius²), −∞ off the chip (module docs of [`Chip::face_m`]).
pub(crate) fn chip_face_m(top_m: f64, thickness_m: f64, rho2: f64) -> f64 {
    if rho2 > 1.0 {
        return f64::NEG_INFINITY;
    }
    let p = CHIP_SHAPE_EXPONENT;
    top_m - 0.5 * thickness_m * (1.0 - (1.0 - rho2.powi(p / 2)).powf(1.0 / p as f64))
}

pub(crate) fn mean_chip_m(recipe: &Recipe) -> f64 {
    0.5 * (recipe.chip_min_mm + recipe.chip_max_mm) * 1e-3
}

/// The chips along the line up to `length_m`, with exponential gaps.
fn lay_chips(recipe: &Recipe, rng: &mut ChaCha8Rng, length_m: f64) -> Vec<Chip> {
    let mean_gap_m = recipe.gap_ratio * mean_chip_m(recipe);
    let mut chips = Vec::new();
    let mut x_m = -recipe.chip_max_mm * 1e-3 * rng.gen::<f64>();
    while chips.last().is_none_or(|c: &Chip| c.centre_m < length_m) {
        let size_m = rng.gen_range(recipe.chip_min_mm..=recipe.chip_max_mm) * 1e-3;
        let radius_m = 0.5 * size_m;
        let offset_m = rng.gen_range(-radius_m..radius_m);
        let half_chord_m = (radius_m * radius_m - offset_m * offset_m).sqrt();
        let thickness_m = CHIP_THICKNESS_RATIO * size_m;
        // Rolled chips have their tops in one plane; spread chips stand on
        // the old surface with their tops at their own thickness.
        let top_m = match recipe.build {
            Build::Spread { .. } => thickness_m,
            _ => 0.0,
        };
        chips.push(Chip {
            centre_m: x_m + half_chord_m,
            half_chord_m,
            offset_m,
            radius_m,
            thickness_m,
            top_m,
        });
        x_m += 2.0 * half_chord_m - mean_gap_m * (1.0 - rng.gen::<f64>()).ln();
    }
    chips
}

/// The surface seen from above: the chip faces over the floor between them.
/// The floor is mortar or binder at one level, or (open mixes) a pore floor
/// drawn anew between each pair of chip centres, so that a face meets its
/// pore without a step.
fn surface_heights(recipe: &Recipe, rng: &mut ChaCha8Rng, chips: &[Chip], n: usize, spacing_m: f64) -> Vec<f64> {
    let thickness_m = CHIP_THICKNESS_RATIO * mean_chip_m(recipe);
    let mut z = vec![f64::NEG_INFINITY; n];
    for pair in chips.windows(2) {
        let floor_m = match recipe.build {
            Build::RolledDense { mortar_depth } => -mortar_depth * thickness_m,
            Build::Spread { binder_rise } => binder_rise * thickness_m,
            Build::RolledOpen { pore_depth_min } => -rng.gen_range(pore_depth_min..=1.0) * thickness_m,
        };
        let (from, to) = (
            sample_at(pair[0].centre_m, spacing_m, n),
            sample_at(pair[1].centre_m, spacing_m, n),
        );
        z[from..to].iter_mut().for_each(|h| *h = h.max(floor_m));
    }
    for chip in chips {
        let from = sample_at(chip.centre_m - chip.half_chord_m, spacing_m, n);
        let to = sample_at(chip.centre_m + chip.half_chord_m, spacing_m, n);
        for (i, h) in z.iter_mut().enumerate().take(to).skip(from) {
            *h = h.max(chip.face_m(i as f64 * spacing_m));
        }
    }
    z
}

/// The first sample at or after `x_m`, clamped to the profile.
fn sample_at(x_m: f64, spacing_m: f64, n: usize) -> usize {
    (x_m / spacing_m).ceil().clamp(0.0, n as f64) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_accepts_any_case_and_names_the_field_otherwise() {
        assert_eq!(Category::parse("dpac").unwrap(), Category::Dpac);
        let err = Category::parse("OGFC").unwrap_err().to_string();
        assert!(err.contains("category") && err.contains("OGFC"), "{err}");
    }

    #[test]
    fn same_seed_same_profile() {
        let r = Category::Sma.recipe();
        let a = synthesize(&r, 3, 0.5, 2e-4).unwrap();
        let b = synthesize(&r, 3, 0.5, 2e-4).unwrap();
        let c = synthesize(&r, 4, 0.5, 2e-4).unwrap();
        assert_eq!(a.heights_m, b.heights_m);
        assert_ne!(a.heights_m, c.heights_m);
    }
}
