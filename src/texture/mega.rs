//! A measured road's mega texture laid on a synthesized one (issue 11, the
//! hypothesis of the synthesized categories' missing mega texture).
//!
//! The synthesized categories are built of chips and carry only the mega
//! texture their chips' random placing leaves: their mega level Lme lies
//! 8-16 dB below their macro level Lma (means of seeds 1-3,
//! docs/validation.md), where the measured CAPTIF chip seal's lies 5.5 dB
//! below. The seed found the roads' macro and mega levels moving
//! together across its 30 surfaces (R = 0.96, M+P report table IV; MODEL.md
//! 3.4). So the mega bands (63-500 mm, the ISO 13473-2 ranges of
//! [`super::texture_spectrum`]) of a synthesized profile are set to those of
//! a measured reference, shifted by the difference of the two macro levels:
//!
//! ```text
//! L(b) ← L_ref(b) + (Lma − Lma_ref)    for every mega band b both have
//! ```
//!
//! Each band is scaled in the Fourier domain over the profile's own length
//! (a zero-phase gain, as the band study's edits: [`crate::stats::bands`]),
//! which keeps the synthesized phases; the levels are then measured again
//! and the gains corrected, since the spectrum's Hann window leaks a little
//! between neighbouring bands. A band that is still 0.5 dB off after that is
//! an error. The profile's seam trend is dropped, as the simulated road drops
//! it. A band the reference is too short for (a 1.8 m profile has no 500 mm
//! band) stays as synthesized and is named in [`MegaLaid::unscaled_mm`].

use super::spectrum::{texture_spectrum, Spectrum};
use crate::error::Error;
use crate::profile::Profile;

/// Mega bands are those of nominal centre 63-500 mm.
const MEGA_MIN_MM: f64 = 63.0;
/// Rounds of measuring and correcting the gains.
const ROUNDS: usize = 4;
/// The largest miss of a band's target accepted after the rounds, dB.
const TOLERANCE_DB: f64 = 0.5;

/// What was laid: per mega band (nominal mm), the level before, the target
/// and the level after, dB.
#[derive(Debug, Clone, PartialEq)]
pub struct MegaLaid {
    pub profile: Profile,
    pub bands: Vec<(f64, f64, f64, f64)>,
    pub lme_before_db: f64,
    pub lme_after_db: f64,
    /// Mega bands of the profile the reference has no level for (nominal
    /// mm): left as they were.
    pub unscaled_mm: Vec<f64>,
}

fn mega_levels(s: &Spectrum) -> Vec<(f64, f64, f64)> {
    s.bands
        .iter()
        .filter(|b| b.centre_wavelength_mm >= MEGA_MIN_MM)
        .map(|b| (b.centre_wavelength_mm, b.exact_centre_mm, b.level_db))
        .collect()
}

/// The level of the band of nominal centre `nominal` mm, if the spectrum has it.
fn level_of(levels: &[(f64, f64, f64)], nominal: f64) -> Option<f64> {
    levels.iter().find(|b| b.0 == nominal).map(|b| b.2)
}

/// `profile` with its mega bands set to `reference`'s, shifted by the
/// difference of their macro levels (module docs).
pub fn lay_mega_texture(profile: &Profile, reference: &Profile) -> Result<MegaLaid, Error> {
    if !profile
        .heights_m
        .iter()
        .chain(&reference.heights_m)
        .all(|z| z.is_finite())
    {
        return Err(Error::Analysis("a height is not a finite number".into()));
    }
    let spectrum_of = |p: &Profile| texture_spectrum(&p.heights_m, p.spacing_m);
    let (own, other) = (spectrum_of(profile), spectrum_of(reference));
    let (Some(lma), Some(lma_ref)) = (own.lma_db, other.lma_db) else {
        return Err(Error::Analysis(
            "both profiles need a macro texture level to scale the mega texture by".into(),
        ));
    };
    let reference_levels = mega_levels(&other);
    let targets: Vec<(f64, f64, f64)> = mega_levels(&own)
        .into_iter()
        .filter_map(|(nominal, exact, _)| {
            reference_levels
                .iter()
                .find(|r| r.0 == nominal)
                .map(|r| (nominal, exact, r.2 + lma - lma_ref))
        })
        .collect();
    if targets.is_empty() {
        return Err(Error::Analysis(
            "the profiles share no mega-texture band (63-500 mm): each must be at least four times the band's wavelength long"
                .into(),
        ));
    }
    let n = profile.heights_m.len();
    let length_mm = n as f64 * profile.spacing_m * 1e3;
    let half_band = 10f64.powf(0.05);
    let mut gains_db = vec![0.0; targets.len()];
    let mut laid = profile.clone();
    // Each round corrects the gains by what the last measurement missed;
    // the first measures the profile itself.
    let before_levels = mega_levels(&own);
    let mut after_levels = before_levels.clone();
    let mut lme_after_db = own.lme_db;
    for _ in 0..ROUNDS {
        for (g, (nominal, _, target)) in gains_db.iter_mut().zip(&targets) {
            if let Some(level) = level_of(&after_levels, *nominal) {
                *g += target - level;
            }
        }
        let (heights, mean) = crate::util::periodic::edit_periodic_spectrum(&profile.heights_m, |coefficients| {
            for (k, c) in coefficients.iter_mut().enumerate() {
                let cycles = k.min(n - k) as f64;
                if cycles == 0.0 {
                    continue;
                }
                let wavelength_mm = length_mm / cycles;
                if let Some(j) = targets
                    .iter()
                    .position(|t| wavelength_mm >= t.1 / half_band && wavelength_mm < t.1 * half_band)
                {
                    *c *= 10f64.powf(gains_db[j] / 20.0);
                }
            }
        });
        laid.heights_m = heights.iter().map(|z| z + mean).collect();
        let now = spectrum_of(&laid);
        after_levels = mega_levels(&now);
        lme_after_db = now.lme_db;
    }
    let level_in = |levels: &[(f64, f64, f64)], nominal: f64| level_of(levels, nominal).unwrap_or(f64::NAN);
    let bands: Vec<(f64, f64, f64, f64)> = targets
        .iter()
        .map(|t| (t.0, level_in(&before_levels, t.0), t.2, level_in(&after_levels, t.0)))
        .collect();
    if let Some(&(nominal, _, target, level)) = bands
        .iter()
        .find(|b| (b.3 - b.2).abs().partial_cmp(&TOLERANCE_DB) != Some(std::cmp::Ordering::Less))
    {
        return Err(Error::Analysis(format!(
            "the {nominal} mm band reached {level:.1} dB, not its {target:.1} dB: its level is its neighbours' leakage, not a texture of its own"
        )));
    }
    let unscaled_mm = before_levels
        .iter()
        .map(|b| b.0)
        .filter(|&nominal| !targets.iter().any(|t| t.0 == nominal))
        .collect();
    Ok(MegaLaid {
        profile: laid,
        bands,
        lme_before_db: own.lme_db.unwrap_or(f64::NAN),
        lme_after_db: lme_after_db.unwrap_or(f64::NAN),
        unscaled_mm,
    })
}
