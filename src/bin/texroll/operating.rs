//! The operating point options every simulating command shares.

use clap::Args;
use texroll::tyre::{BeltDamping, BeltEdges, OperatingPoint, TyreParams, TyreSpec};

/// `--speed-kmh` and `--load-n`, with the seed's operating point as default.
#[derive(Args, Clone, Copy, Debug)]
pub struct OperatingArgs {
    /// Vehicle speed, km/h.
    #[arg(long, default_value_t = OperatingPoint::default().speed_kmh)]
    pub speed_kmh: f64,
    /// Wheel load, N.
    #[arg(long, default_value_t = OperatingPoint::default().load_n)]
    pub load_n: f64,
}

impl OperatingArgs {
    pub fn point(&self) -> OperatingPoint {
        OperatingPoint {
            speed_kmh: self.speed_kmh,
            load_n: self.load_n,
        }
    }
}

/// How the belt's edges are held, as a command-line value.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default)]
pub enum EdgesArg {
    /// Carried by the sidewalls (the default model).
    #[default]
    Sidewalls,
    /// Pinned at the belt's own edges: texroll's tyre before issue 11.
    Pinned,
    /// An inextensible ring on its sidewalls, set from a fitted tyre's
    /// rigid-ring modes (issue 28).
    Ring,
}

/// `--belt-edges`, `--belt-alpha-per-s` and `--belt-damping-ratio`, shared by every command that
/// builds a tyre.
#[derive(Args, Clone, Debug)]
pub struct BeltArgs {
    /// The belt's law: the plate carried by the sidewalls (default), the
    /// plate pinned at the belt edges as texroll's earlier model did
    /// (docs/model.md, "The belt on its sidewalls"), or the inextensible
    /// ring on its sidewalls (docs/model.md, "The belt as a ring").
    #[arg(long, alias = "belt", value_enum, default_value_t = EdgesArg::Sidewalls)]
    pub belt_edges: EdgesArg,
    /// The belt's mass-proportional (Rayleigh) damping α, 1/s (default: the
    /// seed's 500, eq. 3.5; its table B.2 lists 300). A mode of ω is damped
    /// at ζ = α / (2ω).
    #[arg(long, default_value_t = BeltDamping::SEED_ALPHA_PER_S)]
    pub belt_alpha_per_s: f64,
    /// A modal damping ratio ζ for every belt mode, in place of α: mode
    /// (n, q) is damped by 2ζω₀ (0.002-0.5). A sensitivity option: no
    /// measured ζ of a passenger tyre is cited (docs/validation.md).
    #[arg(long, value_name = "ZETA", conflicts_with = "belt_alpha_per_s")]
    pub belt_damping_ratio: Option<f64>,
    /// Inflation pressure, kPa (50-500): it sets the belt's tensions and
    /// the sidewalls' stiffness (default 200: the seed's 2 bar).
    #[arg(long, default_value_t = TyreParams::default().inflation_pa / 1e3)]
    pub inflation_kpa: f64,
    /// A fitted tyre's MF-Tyre/MF-Swift property file (.tir, MF 5.2/6.1/6.2,
    /// SI units, at most 1 MiB): its geometry and rigid ring set the tyre,
    /// a ring on its sidewalls (docs/model.md, "The belt as a ring"), and
    /// its rolling-resistance moment the smooth-road RRC. The inflation
    /// pressure stays --inflation-kpa.
    #[arg(long, value_name = "FILE.tir")]
    pub tyre_file: Option<std::path::PathBuf>,
    /// The tyre's construction, from the parameter table: a value given is
    /// the run's, over a property file's.
    #[command(flatten)]
    pub construction: crate::model_args::TyreArgs,
}

impl BeltArgs {
    /// Sets the belt's law, the tyre's construction and the tyre file on
    /// `spec`; a file that cannot be read is named.
    pub fn apply(&self, spec: &mut TyreSpec) -> Result<(), String> {
        self.apply_to_tyre(&mut spec.tyre);
        *spec = spec
            .with_parameters(&self.construction.values)
            .map_err(|e| e.to_string())?;
        if let Some(path) = &self.tyre_file {
            // As the page and Python read it: a stray byte is replaced, not fatal.
            let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
            spec.file = Some(String::from_utf8_lossy(&bytes).into_owned());
            spec.fitted_tyre().map_err(|e| format!("{}: {e}", path.display()))?;
        }
        Ok(())
    }

    fn apply_to_tyre(&self, tyre: &mut TyreParams) {
        tyre.belt_edges = match self.belt_edges {
            EdgesArg::Sidewalls => BeltEdges::Sidewalls,
            EdgesArg::Pinned => BeltEdges::Pinned,
            EdgesArg::Ring => BeltEdges::Ring,
        };
        tyre.damping = match self.belt_damping_ratio {
            Some(ratio) => BeltDamping::Modal { ratio },
            None => BeltDamping::Rayleigh {
                alpha_per_s: self.belt_alpha_per_s,
            },
        };
        tyre.inflation_pa = self.inflation_kpa * 1e3;
    }
}
