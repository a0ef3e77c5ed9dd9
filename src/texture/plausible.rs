//! Can these numbers be road texture? A profile read in the wrong units, or
//! a survey line full of unevenness, still reads as numbers; run as texture
//! it gives results that look like results (RRC_texture −0.00012 and
//! contact forces of 20 MN on a profile whose heights were read as metres).
//! These checks refuse such a profile with the likely cause.
//!
//! The limits follow the texture ranges of PIARC (1987) as ISO 13473-1:2019
//! §3 adopts them: megatexture, the coarsest texture, has wavelengths up to
//! 500 mm and peak-to-peak amplitudes of 0.1-50 mm. An RMS above 50 mm is
//! beyond any texture, and so is a peak-to-valley above 100 mm, twice the
//! largest megatexture amplitude (a pothole's depth). The contact run
//! needs the texture under each 2.1 mm tread element: a sample spacing
//! above 10 mm resolves none of the macrotexture (0.5-50 mm).

use crate::error::Error;
use crate::profile::{LengthUnit, Profile};

use super::unevenness::{peak_to_valley_m, rms_m, split_at_500_mm, DEFAULT_CUTOFF_MM};

/// Largest RMS a texture profile may have, mm.
pub const MAX_TEXTURE_RMS_MM: f64 = 50.0;
/// Largest peak-to-valley a texture profile may have, mm.
pub const MAX_TEXTURE_PEAK_TO_VALLEY_MM: f64 = 100.0;
/// Largest sample spacing the contact run accepts, mm.
pub const MAX_CONTACT_SPACING_MM: f64 = 10.0;

fn unit_name(u: LengthUnit) -> &'static str {
    match u {
        LengthUnit::Mm => "mm",
        LengthUnit::M => "m",
        LengthUnit::Um => "µm",
    }
}

/// The size of heights against the limits, as (RMS, peak-to-valley) in mm,
/// or `None` when both are inside.
fn beyond_limits(z: &[f64]) -> Option<(f64, f64)> {
    let (rms, ptv) = (rms_m(z) * 1e3, peak_to_valley_m(z) * 1e3);
    (rms > MAX_TEXTURE_RMS_MM || ptv > MAX_TEXTURE_PEAK_TO_VALLEY_MM).then_some((rms, ptv))
}

/// Refuses a profile whose texture-range content (wavelengths below
/// 500 mm) is larger than any road texture: the heights' unit is the
/// likely cause. Unevenness alone never trips it.
pub fn check_texture(profile: &Profile) -> Result<(), Error> {
    check_texture_part(profile, &below_500_mm(profile))
}

/// The profile's part at wavelengths below 500 mm, m: its heights with the
/// unevenness filter's long waves at [`DEFAULT_CUTOFF_MM`] taken out.
fn below_500_mm(profile: &Profile) -> Vec<f64> {
    split_at_500_mm(&profile.heights_m, profile.spacing_m).0
}

/// [`check_texture`] of `profile` given its part below 500 mm, `texture`
/// (the texture [`crate::texture::unevenness::split_unevenness`] keeps at
/// [`DEFAULT_CUTOFF_MM`]).
pub(crate) fn check_texture_part(profile: &Profile, texture: &[f64]) -> Result<(), Error> {
    let Some((rms, ptv)) = beyond_limits(texture) else {
        return Ok(());
    };
    let r = &profile.report;
    Err(Error::Analysis(format!(
        "the heights cannot be road texture: at wavelengths below 500 mm their RMS is {rms:.1} mm and their \
         peak-to-valley {ptv:.1} mm (limits {MAX_TEXTURE_RMS_MM} mm and {MAX_TEXTURE_PEAK_TO_VALLEY_MM} mm, \
         the megatexture range of ISO 13473-1). Likely cause: the height unit, read as {} ({}); give it \
         (CLI --z-units, page: Height unit)",
        unit_name(r.z_units),
        r.z_units_source
    )))
}

/// Refuses a profile for the contact run: texture-range content as
/// [`check_texture`], a spacing too coarse for the contact law, and, when
/// the unevenness is not removed first, long waves beyond the limits.
pub fn check_for_contact(profile: &Profile, unevenness_removed: bool) -> Result<(), Error> {
    check_for_contact_part(profile, &below_500_mm(profile), unevenness_removed)
}

/// [`check_for_contact`] of `profile` given its part below 500 mm,
/// `texture` (what removing the unevenness at the default cutoff keeps, so
/// a caller that removes it there need not filter twice).
pub(crate) fn check_for_contact_part(
    profile: &Profile,
    texture: &[f64],
    unevenness_removed: bool,
) -> Result<(), Error> {
    check_texture_part(profile, texture)?;
    let spacing_mm = profile.spacing_m * 1e3;
    if spacing_mm > MAX_CONTACT_SPACING_MM {
        let r = &profile.report;
        return Err(Error::Analysis(format!(
            "the sample spacing is {spacing_mm:.3} mm; the contact run needs at most {MAX_CONTACT_SPACING_MM} mm \
             to resolve the texture under a tread element. Likely cause: the distance unit, read as {} ({}); \
             give it (CLI --x-units, page: Distance unit)",
            unit_name(r.x_units),
            r.x_units_source
        )));
    }
    if !unevenness_removed {
        if let Some((rms, ptv)) = beyond_limits(&profile.heights_m) {
            return Err(Error::Analysis(format!(
                "the profile rises and falls by {ptv:.1} mm (RMS {rms:.1} mm) over its {:.2} m, beyond texture \
                 (limits {MAX_TEXTURE_RMS_MM} mm RMS, {MAX_TEXTURE_PEAK_TO_VALLEY_MM} mm peak-to-valley): \
                 that is unevenness, which a fixed axle cannot ride. Keep the unevenness filter on \
                 (CLI --unevenness-cutoff-mm, default {DEFAULT_CUTOFF_MM})",
                profile.length_m()
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine_profile(amp_m: f64, lambda_m: f64, length_m: f64, dx: f64) -> Profile {
        let n = (length_m / dx) as usize;
        let z = (0..n)
            .map(|i| amp_m * (2.0 * std::f64::consts::PI * i as f64 * dx / lambda_m).sin())
            .collect();
        Profile::from_heights(dx, z, "test")
    }

    #[test]
    fn texture_in_metres_read_as_millimetres_is_refused() {
        // A 1 mm texture written in mm but read as m: 1000 times too large.
        let p = sine_profile(1.0, 0.02, 1.0, 0.5e-3);
        let msg = check_texture(&p).unwrap_err().to_string();
        assert!(msg.contains("Likely cause: the height unit"), "{msg}");
        assert!(check_texture(&sine_profile(1e-3, 0.02, 1.0, 0.5e-3)).is_ok());
    }

    #[test]
    fn unevenness_is_texture_only_when_kept() {
        // ±80 mm over 10 m waves, with 1 mm texture on top.
        let mut p = sine_profile(80e-3, 10.0, 20.0, 1e-3);
        for (i, z) in p.heights_m.iter_mut().enumerate() {
            *z += 1e-3 * (2.0 * std::f64::consts::PI * i as f64 * 1e-3 / 0.02).sin();
        }
        assert!(check_texture(&p).is_ok());
        assert!(check_for_contact(&p, true).is_ok());
        let msg = check_for_contact(&p, false).unwrap_err().to_string();
        assert!(msg.contains("that is unevenness"), "{msg}");
    }

    #[test]
    fn a_coarse_spacing_is_refused_for_the_contact_run() {
        let p = sine_profile(1e-3, 0.5, 20.0, 20e-3);
        assert!(check_texture(&p).is_ok());
        let msg = check_for_contact(&p, true).unwrap_err().to_string();
        assert!(msg.contains("the sample spacing is 20.000 mm"), "{msg}");
    }
}
