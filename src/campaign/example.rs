//! The bundled example campaign (`www/samples/generated_campaign.csv`,
//! `texroll campaign --write-example`): generated, not measured, and its
//! header says so. Thirty surfaces: four seeds of each synthesized
//! conventional category and six surface dressings, with "measured"
//! columns made from each surface's own RMS by known lines plus seeded
//! noise, so that the analysis must give the lines back:
//!
//! - RRC = 0.0080 + 0.78e-3 · RMS/mm + N(0, 1.5e-4), and 1.2e-3 more on
//!   the dressings (they fall off the trend, as in the report); the slope is
//!   the report's (MODEL.md 3.4: 0.78e-3 per mm RMS);
//! - L_CPX = 92 dB + 2.5 dB · RMS/mm + N(0, 0.8 dB);
//! - SRT = 58 − 1.5 · RMS/mm + N(0, 3).

use super::{profile_bytes, SYNTH_PREFIX};
use crate::error::Error;
use crate::util::random::Normal;

/// (intercept, slope per mm RMS, noise deviation, dressing offset).
pub const RRC_LINE: (f64, f64, f64, f64) = (0.0080, 0.78e-3, 1.5e-4, 1.2e-3);
pub const NOISE_LINE: (f64, f64, f64) = (92.0, 2.5, 0.8);
pub const SKID_LINE: (f64, f64, f64) = (58.0, -1.5, 3.0);

/// The example's profile cells, name and category.
pub fn example_rows() -> Vec<(String, String, String)> {
    let mut rows = Vec::new();
    for cat in ["ISO", "SMA", "DAC", "TLA", "PAC", "DPAC"] {
        for seed in 1..=4 {
            rows.push((
                format!("{cat}-{seed}"),
                cat.to_string(),
                format!("{SYNTH_PREFIX}{cat}:{seed}"),
            ));
        }
    }
    for seed in 1..=6 {
        rows.push((
            format!("DRESSING-{seed}"),
            "DRESSING".into(),
            format!("{SYNTH_PREFIX}DRESSING:{seed}"),
        ));
    }
    rows
}

/// The "measured" (RRC, L_CPX, SRT) of surfaces of these RMS and
/// categories, drawn from the module's lines with noise from `seed`.
pub fn example_measurements(rms_mm: &[f64], categories: &[String], seed: u64) -> Vec<[f64; 3]> {
    let mut normal = Normal::seeded(seed);
    rms_mm
        .iter()
        .zip(categories)
        .map(|(&rms, category)| {
            let dressing = if category == "DRESSING" { RRC_LINE.3 } else { 0.0 };
            let rrc = RRC_LINE.0 + RRC_LINE.1 * rms + RRC_LINE.2 * normal.sample() + dressing;
            let noise = NOISE_LINE.0 + NOISE_LINE.1 * rms + NOISE_LINE.2 * normal.sample();
            let skid = SKID_LINE.0 + SKID_LINE.1 * rms + SKID_LINE.2 * normal.sample();
            [rrc, noise, skid]
        })
        .collect()
}

/// The RMS of each example surface, mm, as the campaign computes it.
pub fn example_rms_mm() -> Result<Vec<f64>, Error> {
    let no_files = |s: &str| Err(format!("{s}: the example has synthesized profiles only"));
    example_rows()
        .iter()
        .map(|(_, _, profile)| {
            let bytes = profile_bytes(profile, &no_files).map_err(Error::Analysis)?;
            Ok(crate::analyse_file(&bytes, &crate::AnalysisRequest::default())?.rms_mm)
        })
        .collect()
}

/// The seed of the bundled example's noise.
pub const EXAMPLE_SEED: u64 = 17;

/// The example table's text.
pub fn example_campaign_text() -> Result<String, Error> {
    let rows = example_rows();
    let categories: Vec<String> = rows.iter().map(|r| r.1.clone()).collect();
    let measured = example_measurements(&example_rms_mm()?, &categories, EXAMPLE_SEED);
    let mut out = format!(
        "# GENERATED example campaign, not measurements (texroll campaign --write-example).\n\
         # Profiles: synthesized categories (synth:CATEGORY:SEED). Measured columns from each surface's RMS:\n\
         # RRC = {} + {:e} RMS + N(0, {:e}), dressings {:e} higher; L_CPX = {} + {} RMS + N(0, {}) dB;\n\
         # SRT = {} {} RMS + N(0, {}); noise seed {EXAMPLE_SEED}.\n\
         name,category,profile,RRC [-],L_CPX [dB],SRT [-]\n",
        RRC_LINE.0,
        RRC_LINE.1,
        RRC_LINE.2,
        RRC_LINE.3,
        NOISE_LINE.0,
        NOISE_LINE.1,
        NOISE_LINE.2,
        SKID_LINE.0,
        SKID_LINE.1,
        SKID_LINE.2
    );
    for ((name, category, profile), [rrc, noise, skid]) in rows.iter().zip(measured) {
        out.push_str(&format!("{name},{category},{profile},{rrc:.6},{noise:.2},{skid:.1}\n"));
    }
    Ok(out)
}
