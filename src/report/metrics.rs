//! The texture metrics report of a profile file, and its preview for plotting.

use serde::{Deserialize, Serialize};

use super::request::AnalysisRequest;
use super::surface::SurfaceMetricsReport;
use crate::error::Error;
use crate::profile::{read_profile, Profile, ReadReport};
use crate::texture::{analyse_texture, Segment};

/// The spectrum as two parallel arrays, for plots and CSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpectrumArrays {
    pub centre_wavelength_mm: Vec<f64>,
    pub level_db: Vec<f64>,
}

/// A decimated view of the profile that keeps its peaks and pits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProfilePreview {
    pub x_m: Vec<f64>,
    pub z_mm: Vec<f64>,
}

/// The texture metrics of one profile, as shown and exported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetricsReport {
    pub mpd_mm: Option<f64>,
    pub mpd_stdev_mm: Option<f64>,
    pub etd_mm: Option<f64>,
    pub rms_mm: f64,
    pub ra_mm: f64,
    /// `None` (JSON null) for a flat profile; `notes` says why.
    pub rsk: Option<f64>,
    pub rku: Option<f64>,
    pub lmi_db: Option<f64>,
    pub lma_db: Option<f64>,
    pub lme_db: Option<f64>,
    pub valid_segments: usize,
    pub total_segments: usize,
    pub spike_points: usize,
    pub spike_alpha: f64,
    pub samples: usize,
    pub spacing_mm: f64,
    pub length_m: f64,
    pub interpolated_points: usize,
    pub enveloped: bool,
    pub spectrum: SpectrumArrays,
    pub segments: Vec<Segment>,
    pub read: ReadReport,
    /// Metrics left undefined, and why.
    #[serde(default)]
    pub notes: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preview: Option<ProfilePreview>,
}

impl MetricsReport {
    /// MPD, ETD, RMS, Ra, Rsk, Rku, L_mi, L_ma, L_me: the metrics a row of
    /// a batch or a campaign shows, in that order.
    pub fn headline_metrics(&self) -> [Option<f64>; 9] {
        [
            self.mpd_mm,
            self.etd_mm,
            Some(self.rms_mm),
            Some(self.ra_mm),
            self.rsk,
            self.rku,
            self.lmi_db,
            self.lma_db,
            self.lme_db,
        ]
    }
}

impl SurfaceMetricsReport {
    /// The headline metrics of [`MetricsReport::headline_metrics`] for an
    /// area scan: the means over its lines of MPD (and its ETD), RMS, L_ma
    /// and L_me; Ra, Rsk, Rku and L_mi are not reported per scan.
    pub fn headline_metrics(&self) -> [Option<f64>; 9] {
        let etd = self.mpd_mm.mean.map(crate::texture::estimated_texture_depth_mm);
        [
            self.mpd_mm.mean,
            etd,
            self.rms_mm.mean,
            None,
            None,
            None,
            None,
            self.lma_db.mean,
            self.lme_db.mean,
        ]
    }
}

/// Min and max of each of `buckets` equal runs of the profile, in order, so
/// that a plot of a few thousand points shows the same envelope as the
/// full profile.
pub fn preview(profile: &Profile, points: usize) -> ProfilePreview {
    let n = profile.len();
    let buckets = (points / 2).max(1);
    let mut out = ProfilePreview {
        x_m: Vec::new(),
        z_mm: Vec::new(),
    };
    if n <= points {
        for (i, z) in profile.heights_m.iter().enumerate() {
            out.x_m.push(i as f64 * profile.spacing_m);
            out.z_mm.push(z * 1e3);
        }
        return out;
    }
    for b in 0..buckets {
        let (lo, hi) = (b * n / buckets, ((b + 1) * n / buckets).max(b * n / buckets + 1));
        let run = &profile.heights_m[lo..hi];
        let (imin, imax) = run.iter().enumerate().fold((0, 0), |(a, c), (i, v)| {
            (if *v < run[a] { i } else { a }, if *v > run[c] { i } else { c })
        });
        for i in if imin <= imax { [imin, imax] } else { [imax, imin] } {
            out.x_m.push((lo + i) as f64 * profile.spacing_m);
            out.z_mm.push(run[i] * 1e3);
        }
    }
    out
}

/// Texture metrics of a profile already read.
pub fn metrics_report(profile: &Profile, request: &AnalysisRequest) -> Result<MetricsReport, Error> {
    crate::texture::plausible::check_texture(profile)?;
    let m = analyse_texture(profile, &request.texture)?;
    Ok(MetricsReport {
        mpd_mm: m.mpd.mpd_mm,
        mpd_stdev_mm: m.mpd.stdev_mm,
        etd_mm: m.etd_mm,
        rms_mm: m.amplitude.map_or(0.0, |a| a.rms_mm),
        ra_mm: m.amplitude.map_or(0.0, |a| a.ra_mm),
        rsk: m.amplitude.map(|a| a.rsk),
        rku: m.amplitude.map(|a| a.rku),
        lmi_db: m.spectrum.lmi_db,
        lma_db: m.spectrum.lma_db,
        lme_db: m.spectrum.lme_db,
        valid_segments: m.mpd.valid_segments,
        total_segments: m.mpd.total_segments,
        spike_points: m.mpd.spike_points,
        spike_alpha: request.texture.mpd.spike_alpha,
        samples: profile.len(),
        spacing_mm: profile.spacing_m * 1e3,
        length_m: profile.length_m(),
        interpolated_points: profile.report.interpolated_points(),
        enveloped: m.enveloped,
        spectrum: SpectrumArrays {
            centre_wavelength_mm: m.spectrum.bands.iter().map(|b| b.centre_wavelength_mm).collect(),
            level_db: m.spectrum.bands.iter().map(|b| b.level_db).collect(),
        },
        segments: m.mpd.segments,
        read: profile.report.clone(),
        notes: m.notes,
        preview: (request.preview_points > 0).then(|| preview(profile, request.preview_points)),
    })
}

/// Reads a profile file and computes its texture metrics: the whole of
/// `texroll metrics` and of the page's analysis.
pub fn analyse_file(bytes: &[u8], request: &AnalysisRequest) -> Result<MetricsReport, Error> {
    let profile = read_profile(bytes, &request.read)?;
    metrics_report(&profile, request)
}
