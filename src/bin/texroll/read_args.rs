//! The options of reading a profile file, shared by every command that
//! reads one (`metrics`, `rrc`, `batch`, `bands`, `sweep`, `regress`), and
//! the unevenness filter of those that run the contact model.

use clap::{Args, ValueEnum};
use texroll::profile::{GridChoice, LengthUnit, ReadOptions};
use texroll::texture::unevenness::DEFAULT_CUTOFF_MM;
use texroll::RrcRequest;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Units {
    Mm,
    M,
    Um,
}

impl From<Units> for LengthUnit {
    fn from(u: Units) -> LengthUnit {
        match u {
            Units::Mm => LengthUnit::Mm,
            Units::M => LengthUnit::M,
            Units::Um => LengthUnit::Um,
        }
    }
}

/// How to read a profile file (docs/cli.md, "Profile files").
#[derive(Args, Clone, Debug, Default)]
pub struct ReadArgs {
    /// Unit of both columns (default: each column's from its header, e.g.
    /// `Distance_m`, `z (mm)`, else detected from the x step).
    #[arg(long, value_enum)]
    pub units: Option<Units>,
    /// Unit of the distance column (overrides --units).
    #[arg(long, value_enum)]
    pub x_units: Option<Units>,
    /// Unit of the height column (overrides --units).
    #[arg(long, value_enum)]
    pub z_units: Option<Units>,
    /// Sample spacing of a one-column file, or dx of a height matrix, mm.
    #[arg(long)]
    pub spacing_mm: Option<f64>,
    /// Line spacing dy of a height matrix (an area scan), mm.
    #[arg(long)]
    pub line_spacing_mm: Option<f64>,
    /// Resample the profile to this spacing, mm (default: native).
    #[arg(long)]
    pub grid_mm: Option<f64>,
    /// Keep the reference plates of a CAPTIF reading (cut by default).
    #[arg(long)]
    pub keep_plates: bool,
}

impl ReadArgs {
    pub fn options(&self) -> ReadOptions {
        ReadOptions {
            units: self.units.map(Into::into),
            x_units: self.x_units.map(Into::into),
            z_units: self.z_units.map(Into::into),
            spacing_mm: self.spacing_mm,
            line_spacing_mm: self.line_spacing_mm,
            grid: self.grid_mm.map_or(GridChoice::Native, GridChoice::SpacingMm),
            trim_plates: !self.keep_plates,
            ..ReadOptions::default()
        }
    }
}

/// The unevenness filter before the contact run (docs/model.md, "Unevenness").
#[derive(Args, Clone, Copy, Debug)]
pub struct UnevennessArgs {
    /// Cut-off wavelength of the unevenness filter, mm: longer waves are
    /// removed before the contact run (zero-phase Butterworth, half the
    /// amplitude at the cut-off). Default: 500, the end of megatexture.
    #[arg(long, default_value_t = DEFAULT_CUTOFF_MM)]
    pub unevenness_cutoff_mm: f64,
    /// Run the contact model on the profile as read, long waves and all.
    #[arg(long)]
    pub keep_unevenness: bool,
}

impl UnevennessArgs {
    pub fn cutoff_mm(&self) -> Option<f64> {
        (!self.keep_unevenness).then_some(self.unevenness_cutoff_mm)
    }
}

/// How the commands that run the contact model take their road: the
/// reading options and the unevenness filter, as one group.
#[derive(Args, Clone, Debug)]
pub struct RoadArgs {
    #[command(flatten)]
    pub read: ReadArgs,
    #[command(flatten)]
    pub unevenness: UnevennessArgs,
    /// A flexible road under the tyre: the JSON `texroll road-fit --out`
    /// writes (docs/model.md, "Flexible road"). Default: a rigid road.
    #[arg(long = "road", value_name = "FIT_JSON")]
    pub flexible_road: Option<std::path::PathBuf>,
}

impl RoadArgs {
    /// Sets the request's reading options, unevenness cut-off and road.
    pub fn apply(&self, request: &mut RrcRequest) -> Result<(), String> {
        request.unevenness_cutoff_mm = self.unevenness.cutoff_mm();
        self.apply_keeping_unevenness(request)
    }

    /// [`RoadArgs::apply`] but for the unevenness filter, which stays the
    /// request's (`batch --request`).
    pub fn apply_keeping_unevenness(&self, request: &mut RrcRequest) -> Result<(), String> {
        request.analysis.read = self.read.options();
        if let Some(path) = &self.flexible_road {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let road =
                texroll::pavement::flexible_road_from_json(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            request.run.flexible_road = Some(road);
        }
        Ok(())
    }
}
