//! Stage 1 of the pipeline: bytes → [`Profile`].
//!
//! A profile is a height line z(x) along the road on a uniform grid, with the
//! drop-outs of the instrument filled by interpolation and flagged, as
//! ISO 13473-1:2019 section 7.3 asks. The reader (`reader`) turns text into
//! raw samples; the grid stage (`grid`) puts them on a uniform grid.

pub mod crg;
mod grid;
mod magic;
pub(crate) use grid::fill_dropouts;
mod reader;
pub mod surface;
pub mod transverse;
pub use crate::error::ReadError;
pub use surface::{Shape, Surface};

use serde::{Deserialize, Serialize};

pub use reader::MAX_FILE_BYTES;

/// Largest number of samples a profile may hold (documented limit; 25 m at
/// 0.01 mm, far beyond any stationary profilometer).
pub const MAX_SAMPLES: usize = 2_500_000;

/// Shortest usable profile: one ISO 13473-1 baseline of 100 mm.
pub const MIN_LENGTH_MM: f64 = 100.0;

/// Length unit of the numbers in a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LengthUnit {
    Mm,
    M,
    Um,
}

impl LengthUnit {
    /// How many of this unit make a metre; values are converted by dividing
    /// by it, which rounds correctly (10 µm → exactly the double nearest 1e-5 m).
    pub fn per_m(self) -> f64 {
        match self {
            LengthUnit::Mm => 1e3,
            LengthUnit::M => 1.0,
            LengthUnit::Um => 1e6,
        }
    }

    pub fn parse(text: &str) -> Option<LengthUnit> {
        match text.trim().to_ascii_lowercase().as_str() {
            "mm" | "millimetre" | "millimetres" | "millimeter" | "millimeters" => Some(LengthUnit::Mm),
            "m" | "metre" | "metres" | "meter" | "meters" => Some(LengthUnit::M),
            "um" | "µm" | "μm" | "micron" | "microns" | "micrometre" | "micrometres" | "micrometer" | "micrometers" => {
                Some(LengthUnit::Um)
            }
            _ => None,
        }
    }
}

/// How the grid of the profile is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum GridChoice {
    /// Keep the instrument's own spacing (resample only if it is non-uniform).
    #[default]
    Native,
    /// Resample to this spacing in mm (ISO 13473-1 uses 0.5 or 1.0 mm).
    SpacingMm(f64),
}

/// Options of the reader. Every field has a default that suits the common
/// profilometer files; see the docs/cli.md, "Profile files".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ReadOptions {
    /// Units of x and z together; `None` detects them (the column header
    /// first, then magnitudes). `x_units` and `z_units` override it per column.
    pub units: Option<LengthUnit>,
    /// Unit of the distance column (overrides `units`).
    pub x_units: Option<LengthUnit>,
    /// Unit of the height column (overrides `units`).
    pub z_units: Option<LengthUnit>,
    /// Sample spacing for one-column files (and dx of height matrices), in mm.
    pub spacing_mm: Option<f64>,
    /// Line spacing dy of height matrices, in mm (else from their header).
    pub line_spacing_mm: Option<f64>,
    /// Height values that mark a drop-out (compared exactly).
    pub sentinels: Vec<f64>,
    /// Grid of the resulting profile.
    pub grid: GridChoice,
    /// Cut the reference plates off a CAPTIF reading (heights above 30 mm at
    /// the ends, as captif-slp's `detect_plates` does); other formats have none.
    pub trim_plates: bool,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            units: None,
            x_units: None,
            z_units: None,
            spacing_mm: None,
            line_spacing_mm: None,
            sentinels: vec![-9999.0, 9999.0, -99999.0, 99999.0, -999999.0],
            grid: GridChoice::Native,
            trim_plates: true,
        }
    }
}

/// What the reader found and did: shown to the user next to the metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReadReport {
    /// `"captif-slp"`, `"two-column"` or `"one-column"`.
    pub format: String,
    pub delimiter: String,
    pub decimal_comma: bool,
    pub header_lines: usize,
    /// Unit of the distance column (mm for a one-column file, whose x
    /// comes from the spacing option).
    pub x_units: LengthUnit,
    /// How the distance unit was decided, in words.
    pub x_units_source: String,
    /// Unit of the height column.
    pub z_units: LengthUnit,
    /// How the height unit was decided, in words.
    pub z_units_source: String,
    /// Number of data rows read.
    pub rows: usize,
    /// Grid points that were drop-outs in the file and were interpolated.
    pub dropout_points: usize,
    /// Grid points inside gaps of the x column (missing rows), interpolated.
    pub gap_points: usize,
    /// Native mean spacing of the file, mm.
    pub native_spacing_mm: f64,
    /// Whether the samples were moved onto a new uniform grid.
    pub resampled: bool,
    /// Part of the file kept after cutting off reference plates, in mm of
    /// the file's x (start, end); `None` when nothing was cut.
    pub plates_trimmed_mm: Option<(f64, f64)>,
    /// Metadata of instrument headers (key, value).
    pub metadata: Vec<(String, String)>,
}

impl ReadReport {
    /// All points whose height is an interpolation, not a reading.
    pub fn interpolated_points(&self) -> usize {
        self.dropout_points + self.gap_points
    }
}

/// A texture profile on a uniform grid. Heights are in metres, drop-outs are
/// already interpolated and marked in `dropout`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    /// Position of the first sample along the file's x axis. ISO 13473-1
    /// baselines are laid from x = 0 of the file, so that cutting plates off
    /// a reading does not move them.
    pub start_m: f64,
    pub spacing_m: f64,
    pub heights_m: Vec<f64>,
    /// `true` where the height is interpolated over a drop-out or a gap.
    pub dropout: Vec<bool>,
    pub report: ReadReport,
}

impl Profile {
    /// A flat profile (all heights zero) of a length and spacing, m: the
    /// smooth road of reference runs.
    pub fn flat(spacing_m: f64, length_m: f64) -> Profile {
        let n = (length_m / spacing_m).round() as usize + 1;
        Profile {
            start_m: 0.0,
            spacing_m,
            heights_m: vec![0.0; n],
            dropout: vec![false; n],
            report: ReadReport {
                format: "generated".into(),
                delimiter: String::new(),
                decimal_comma: false,
                header_lines: 0,
                x_units: LengthUnit::M,
                x_units_source: "generated".into(),
                z_units: LengthUnit::M,
                z_units_source: "generated".into(),
                rows: n,
                dropout_points: 0,
                gap_points: 0,
                native_spacing_mm: spacing_m * 1e3,
                resampled: false,
                plates_trimmed_mm: None,
                metadata: Vec::new(),
            },
        }
    }

    /// Builds a profile from heights already on a uniform grid, with no
    /// drop-outs (synthesized or test profiles).
    pub fn from_heights(spacing_m: f64, heights_m: Vec<f64>, label: &str) -> Profile {
        let n = heights_m.len();
        Profile {
            start_m: 0.0,
            spacing_m,
            dropout: vec![false; n],
            heights_m,
            report: ReadReport {
                format: label.to_string(),
                delimiter: String::new(),
                decimal_comma: false,
                header_lines: 0,
                x_units: LengthUnit::M,
                x_units_source: "given".into(),
                z_units: LengthUnit::M,
                z_units_source: "given".into(),
                rows: n,
                dropout_points: 0,
                gap_points: 0,
                native_spacing_mm: spacing_m * 1e3,
                resampled: false,
                plates_trimmed_mm: None,
                metadata: Vec::new(),
            },
        }
    }

    /// A profile from heights given in code, in mm on a uniform grid of
    /// `spacing_mm` whose first sample is at `start_mm` (ISO 13473-1 lays
    /// its baselines from x = 0): the Python package's arrays and `batch
    /// --stdin-jsonl`'s records. Checked as the reader checks a file: a
    /// positive spacing, finite heights, at least one 100 mm baseline, at
    /// most [`MAX_SAMPLES`] samples.
    pub fn from_heights_mm(
        heights_mm: impl ExactSizeIterator<Item = f64>,
        spacing_mm: f64,
        start_mm: f64,
    ) -> Result<Profile, crate::Error> {
        use crate::Error;
        if !(spacing_mm.is_finite() && spacing_mm > 0.0) {
            return Err(Error::Analysis(format!(
                "spacing_mm = {spacing_mm}: must be a positive number"
            )));
        }
        if !start_mm.is_finite() {
            return Err(Error::Analysis(format!(
                "start_mm = {start_mm}: must be a finite number"
            )));
        }
        let mut heights_m = Vec::with_capacity(heights_mm.len().min(MAX_SAMPLES + 1));
        for (i, z) in heights_mm.enumerate() {
            if !z.is_finite() {
                return Err(Error::Analysis(format!(
                    "heights_mm[{i}] = {z}: heights must be finite (interpolate drop-outs first)"
                )));
            }
            heights_m.push(z / 1e3);
        }
        let n = heights_m.len();
        let length_mm = n.saturating_sub(1) as f64 * spacing_mm;
        if length_mm < MIN_LENGTH_MM {
            return Err(ReadError::TooShort {
                length_mm,
                min_mm: MIN_LENGTH_MM,
            }
            .into());
        }
        if n > MAX_SAMPLES {
            return Err(ReadError::TooManySamples {
                samples: n,
                limit: MAX_SAMPLES,
            }
            .into());
        }
        let mut p = Profile::from_heights(spacing_mm / 1e3, heights_m, "array");
        p.start_m = start_mm / 1e3;
        p.report.native_spacing_mm = spacing_mm;
        Ok(p)
    }

    pub fn len(&self) -> usize {
        self.heights_m.len()
    }

    pub fn is_empty(&self) -> bool {
        self.heights_m.is_empty()
    }

    pub fn length_m(&self) -> f64 {
        self.spacing_m * self.len().saturating_sub(1) as f64
    }
}

/// What a file holds: a profile ([`Shape::Line`]) or one of the area scans.
/// An OpenCRG file is told by its header, text or binary; the rest by their
/// text ([`surface`]).
pub fn shape_of(bytes: &[u8]) -> Shape {
    if crg::is_crg_file(bytes) {
        Shape::Crg
    } else {
        surface::text_shape(bytes)
    }
}

/// Reads an area scan into a [`Surface`]: an OpenCRG file ([`crg`]), a point
/// list, a height matrix or parallel lines ([`surface`]).
pub fn read_surface(bytes: &[u8], options: &ReadOptions) -> Result<Surface, ReadError> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(ReadError::TooLarge {
            size: bytes.len(),
            limit: MAX_FILE_BYTES,
        });
    }
    if crg::is_crg_file(bytes) {
        crg::read_crg(bytes, options)
    } else {
        surface::read_text_surface(bytes, options)
    }
}

/// Reads a profile from the bytes of a file.
pub fn read_profile(bytes: &[u8], options: &ReadOptions) -> Result<Profile, ReadError> {
    if let Some(shape) = shape_of(bytes).area_scan_name() {
        return Err(ReadError::AreaScan { shape });
    }
    let raw = reader::parse(bytes, options)?;
    grid::to_uniform_grid(raw, options)
}

/// Samples as they stand in the file, in metres, NaN for drop-outs.
#[derive(Debug, Clone)]
pub(crate) struct RawSamples {
    pub x_m: Vec<f64>,
    pub z_m: Vec<f64>,
    pub report: ReadReport,
}
