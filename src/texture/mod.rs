//! Stage 2: [`Profile`] → texture metrics (ISO 13473-1, -2, -4; the M+P
//! report ch. 3). One metric family a file: `mpd`, `amplitude`, `spectrum`;
//! `envelope` is the optional pre-processing of von Meier et al.

pub mod alike_across;
mod amplitude;
pub mod areal;
pub mod category;
pub mod category_area;
pub mod chip_tilt;
pub mod correlated_area;
mod detrend;
mod envelope;
pub(crate) use crate::util::fft;
mod filter;
pub mod lateral;
pub mod mega;
mod mpd;
pub mod plausible;
mod spectrum;
pub mod synth;
pub mod unevenness;

use serde::{Deserialize, Serialize};

pub use amplitude::{amplitude_metrics, AmplitudeMetrics};
pub use envelope::{envelope, EnvelopeOptions};
pub use mpd::{estimated_texture_depth_mm, mean_profile_depth, MpdOptions, MpdResult, Segment};
pub use spectrum::{energetic_sum, texture_spectrum, Band, Spectrum, A_REF_M};

use crate::error::Error;
use crate::profile::Profile;

/// What to compute, and how.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct TextureOptions {
    pub mpd: MpdOptions,
    /// Envelope the profile before every metric (off when `None`).
    pub envelope: Option<EnvelopeOptions>,
}

/// All texture metrics of one profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TextureMetrics {
    pub mpd: MpdResult,
    pub etd_mm: Option<f64>,
    /// `None` for a flat profile (RMS below 1 nm), whose Rsk and Rku are
    /// undefined: a smooth reference road, still a real input.
    pub amplitude: Option<AmplitudeMetrics>,
    pub spectrum: Spectrum,
    pub enveloped: bool,
    /// Metrics left undefined, and why, in words.
    pub notes: Vec<String>,
}

/// Computes the texture metrics of a profile.
pub fn analyse_texture(profile: &Profile, options: &TextureOptions) -> Result<TextureMetrics, Error> {
    let enveloped;
    let profile = match &options.envelope {
        Some(env) => {
            enveloped = Profile {
                heights_m: envelope(&profile.heights_m, profile.spacing_m, env)?,
                ..profile.clone()
            };
            &enveloped
        }
        None => profile,
    };
    let mpd = mean_profile_depth(profile, &options.mpd)?;
    let amplitude = amplitude_metrics(&profile.heights_m);
    let mut notes = Vec::new();
    if amplitude.is_none() {
        notes.push("the profile is flat (RMS below 1 nm): Rsk and Rku are undefined, RMS and Ra are 0".to_string());
    }
    let mut spectrum = texture_spectrum(&profile.heights_m, profile.spacing_m);
    if amplitude.is_none() {
        // No texture has no level: 20 log10(0) is −∞, not the −300 dB floor.
        notes.push("the texture levels Lmi, Lma and Lme of a flat profile are undefined".to_string());
        spectrum.lmi_db = None;
        spectrum.lma_db = None;
        spectrum.lme_db = None;
    }
    Ok(TextureMetrics {
        notes,
        etd_mm: mpd.mpd_mm.map(estimated_texture_depth_mm),
        spectrum,
        mpd,
        amplitude,
        enveloped: options.envelope.is_some(),
    })
}
