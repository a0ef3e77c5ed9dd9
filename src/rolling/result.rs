//! What a run returns: the rolling resistance, the checks that make it
//! trustworthy, and the histories behind it (for plots and `--dump`).

use serde::{Deserialize, Serialize};

use crate::tyre::footprint::Footprint;

/// Time series and maps for the plots of issue 4.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct RunHistories {
    /// Time of each step of the whole run, s, and the total contact force, N.
    pub time_s: Vec<f64>,
    pub total_force_n: Vec<f64>,
    /// Road offset (load control) at each step, m.
    pub offset_m: Vec<f64>,
    /// The node whose belt and tip displacements are recorded (patch centre).
    pub history_node: usize,
    /// Belt x2 and tip x1 of that node over the measured window, m.
    pub measured_time_s: Vec<f64>,
    pub node_belt_m: Vec<f64>,
    pub node_tip_m: Vec<f64>,
    pub node_force_n: Vec<f64>,
    /// One tread block (centre column) through the patch: time since it
    /// entered the grid over the revolution time, and its contact force, N.
    pub block_t_over_trev: Vec<f64>,
    pub block_force_n: Vec<f64>,
    /// Contact-force maps (rows × columns, row-major) at instants of the
    /// measured window, with their times, s.
    pub force_map_time_s: Vec<f64>,
    pub force_maps_n: Vec<Vec<f64>>,
    /// One tread block's passage through the patch, frame by frame, for
    /// the page's animation (`RunParams::animation_frames`; empty at 0).
    #[serde(default)]
    pub clip: super::clip::PatchClip,
    /// Time-averaged power F ẋ1 of each node over the measured window, W.
    pub node_power_w: Vec<f64>,
}

/// Per-node histories of the measured window, row-major per step (`--dump`;
/// docs/dump.md has the schema).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct NodeHistories {
    pub road_height_m: Vec<Vec<f64>>,
    pub force_n: Vec<Vec<f64>>,
    pub tip_m: Vec<Vec<f64>>,
    pub belt_m: Vec<Vec<f64>>,
    /// Tip and belt of every node at the step before the window's first,
    /// m: the tread compressions the first step's rates start from.
    #[serde(default)]
    pub tip_before_m: Vec<f64>,
    #[serde(default)]
    pub belt_before_m: Vec<f64>,
}

/// The energy balance of the measured window in the fixed frame, W.
///
/// The belt's: the power the contact forces feed in at the fixed nodes,
/// Σ F ẋ2, equals its modal damping plus the change of its stored energy
/// (an independent integration of the modal states, [`crate::tyre::BeltModes::damping_energy_over_step`]).
/// The tread's and the local indentation's: their losses on this road and,
/// for reference, the steady smooth-road (slick, flat) values that belong
/// to the smooth RRC.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnergyBalance {
    pub belt_input_w: f64,
    pub belt_damping_w: f64,
    pub belt_storage_change_w: f64,
    /// (input − damping − storage) / input.
    pub belt_relative_error: f64,
    pub tread_damping_w: f64,
    pub tread_smooth_road_w: f64,
    /// The local indentation's losses on this road and on the flat road
    /// (zero for the seed's elastic contact spring; issue 29).
    #[serde(default)]
    pub indentation_damping_w: f64,
    #[serde(default)]
    pub indentation_smooth_road_w: f64,
    /// True when the belt model has no damping law (modal data from a
    /// file): its damping is then input − storage, not an independent sum.
    pub belt_damping_from_balance: bool,
    /// A flexible road's balance (all zero on a rigid road).
    #[serde(default)]
    pub road: RoadBalance,
    /// The texture power by mechanism (issue 29).
    #[serde(default)]
    pub texture_parts: TextureParts,
}

/// The texture power by the mechanism that dissipates it, W, and each part's
/// share of it: the belt's damping, the tread elements' and the local
/// indentation's losses beyond their smooth-road values, and a flexible
/// road's. The parts add up to `power_w`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct TextureParts {
    pub belt_w: f64,
    pub tread_elements_w: f64,
    pub indentation_w: f64,
    pub road_w: f64,
    /// Each part over their sum, in the order above (the tread elements'
    /// part can be negative, so near a zero sum, a flat road's, the shares
    /// say little).
    pub shares: [f64; 4],
}

impl TextureParts {
    pub fn of(belt_w: f64, tread_elements_w: f64, indentation_w: f64, road_w: f64) -> TextureParts {
        let total = belt_w + tread_elements_w + indentation_w + road_w;
        let share = |w: f64| if total == 0.0 { 0.0 } else { w / total };
        TextureParts {
            belt_w,
            tread_elements_w,
            indentation_w,
            road_w,
            shares: [
                share(belt_w),
                share(tread_elements_w),
                share(indentation_w),
                share(road_w),
            ],
        }
    }
}

/// A flexible road's energy balance over the measured window, W: the
/// contact forces' work on the road elements equals their dampers'
/// dissipation under the grid (Van Loan's integral, independent of the
/// work) plus the energy the elements carry out of the grid plus the change
/// of what is stored under it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct RoadBalance {
    pub input_w: f64,
    pub damping_w: f64,
    pub exported_w: f64,
    pub storage_change_w: f64,
    /// (input − damping − exported − storage) / input; 0 on a rigid road.
    pub relative_error: f64,
}

impl RoadBalance {
    pub fn of(input_w: f64, damping_w: f64, exported_w: f64, storage_change_w: f64) -> RoadBalance {
        let rest = input_w - damping_w - exported_w - storage_change_w;
        RoadBalance {
            input_w,
            damping_w,
            exported_w,
            storage_change_w,
            relative_error: if input_w == 0.0 { 0.0 } else { rest / input_w.abs() },
        }
    }
}

/// One segment of a road rolled along once ([`crate::rolling::along`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoadSegment {
    /// Where the segment starts and ends along the profile, m from its
    /// first sample (the patch centre's position).
    pub start_m: f64,
    pub end_m: f64,
    /// MPD (ISO 13473-1) and RMS of the road texture under the segment, mm
    /// (after the unevenness filter, as the tyre met it); MPD `None` when
    /// the segment holds no valid baseline.
    pub mpd_mm: Option<f64>,
    pub rms_mm: f64,
    pub rrc_texture: f64,
    /// The standard error of the segment's RRC_texture over its control
    /// windows (about half a revolution each): their sample deviation
    /// over √n, the window noise plus the texture's own variation.
    pub rrc_texture_standard_error: Option<f64>,
    /// Mean total contact force over the segment, N, and its error against
    /// the load, relative.
    pub mean_contact_force_n: f64,
    pub load_error: f64,
    pub converged: bool,
    pub grid_clear: bool,
}

/// The result of one simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    pub rrc_total: f64,
    pub rrc_texture: f64,
    pub rrc_smooth: f64,
    /// `rrc_smooth` is the tyre's property file's rolling-resistance moment
    /// (`RunParams::smooth_rrc_source`), not the constant.
    #[serde(default)]
    pub rrc_smooth_from_file: bool,
    /// Texture power, W: the belt's damping of what the contact forces feed
    /// in, plus the tread elements' and the local indentation's losses
    /// beyond their smooth-road values, plus a flexible road's
    /// (`energy.texture_parts`; docs/model.md, "Power").
    pub power_w: f64,
    /// Of it, what a flexible road dissipates, W (0 on a rigid road): its
    /// dampers' share under the grid and the energy its elements carry
    /// out behind the tyre. The other parts are in `energy.texture_parts`.
    #[serde(default)]
    pub road_power_w: f64,
    /// On a flexible road: its static deflection under this run's force
    /// maps, local as stepped against a half-space with the plate's
    /// stiffness (docs/model.md, "Flexible road").
    #[serde(default)]
    pub road_continuum: Option<crate::pavement::continuum::ContinuumRun>,
    /// The seed's eq. 3.13, Σ F ẋ1 at the fixed nodes, for comparison, W.
    pub seed_fixed_node_power_w: f64,
    pub mean_contact_force_n: f64,
    pub load_n: f64,
    pub speed_kmh: f64,
    /// Simulated distance, revolutions; and of it the measured window.
    pub revolutions: f64,
    pub measured_revolutions: f64,
    pub measured_steps: usize,
    /// RRC_texture of each measured window (`RunParams::measured_windows`);
    /// `rrc_texture` is their mean.
    #[serde(default)]
    pub rrc_texture_windows: Vec<f64>,
    /// The standard error of that mean (sample standard deviation of the
    /// windows over √n); none for one window.
    #[serde(default)]
    pub rrc_texture_standard_error: Option<f64>,
    pub time_step_s: f64,
    pub nt: usize,
    pub contact_nodes: usize,
    /// The node grid: rows along (row 0 at the leading edge) × columns.
    pub contact_rows: usize,
    pub contact_columns: usize,
    /// Every step converged, the load was met within its tolerance, and no
    /// element entered or left the grid in contact.
    pub converged: bool,
    /// No contact force on the grid's edge rows over the measured window
    /// (docs/model.md, "Grid margin"); the largest such force, N.
    pub grid_clear: bool,
    pub max_edge_force_n: f64,
    /// The texture clearance the grid was built for, m (`grid.texture_clearance_m`).
    pub texture_clearance_m: f64,
    pub load_converged: bool,
    pub unconverged_steps: usize,
    pub max_residual_m: f64,
    pub mean_iterations: f64,
    pub road_elements: usize,
    pub road_period_m: f64,
    pub final_offset_m: f64,
    pub energy: EnergyBalance,
    /// The smooth-road footprint of the run's tyre, which the run starts
    /// from, with the ranges it is checked against.
    pub footprint: Footprint,
    /// Why this run's RRC is not a result, in words with what to try;
    /// `None` when it is one ([`RunResult::failure_reason`]).
    #[serde(default)]
    pub failure: Option<String>,
    /// Per segment of a profile rolled along once (longer than
    /// `RunParams::segment_length_m`); empty for a repeated profile.
    #[serde(default)]
    pub segments: Vec<RoadSegment>,
    /// What the unevenness filter took out before the run (`None`: the
    /// filter was off).
    #[serde(default)]
    pub unevenness: Option<crate::texture::unevenness::UnevennessRemoved>,
    pub wall_time_s: f64,
    pub histories: RunHistories,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub node_histories: Option<NodeHistories>,
}

/// Below this magnitude a negative RRC_texture is rounding in the
/// difference of two dissipations (the flat road gives |RRC_texture|
/// < 2e-7 on the default tyre: tests/rolling.rs); beyond it the run is not
/// physical, since texture adds dissipation.
pub const NEGATIVE_RRC_TOLERANCE: f64 = 1e-6;

impl RunResult {
    /// Why the run's RRC is not a result: unconverged contact solves, a
    /// load that was not met, texture at the grid's edge, or a texture
    /// power below zero. Each reason says what to try.
    pub fn failure_reason(&self, load_tolerance: f64, max_revolutions: f64) -> Option<String> {
        let mut reasons = Vec::new();
        if self.unconverged_steps > 0 {
            reasons.push(format!(
                "the contact solver did not converge in {} time steps (largest residual {:.1e} m); \
                 a texture this sharp needs a finer tread grid (--elements-per-block)",
                self.unconverged_steps, self.max_residual_m
            ));
        }
        let missed: Vec<&RoadSegment> = self
            .segments
            .iter()
            .filter(|s| s.load_error.abs() > load_tolerance)
            .collect();
        if let Some(worst) = missed
            .iter()
            .max_by(|a, b| a.load_error.abs().total_cmp(&b.load_error.abs()))
        {
            reasons.push(format!(
                "the load was not met in {} of {} segments (worst {:+.2} % at {:.1}-{:.1} m, tolerance ±{:.2} %); \
                 a road this uneven needs the unevenness filter (--unevenness-cutoff-mm) or shorter segments",
                missed.len(),
                self.segments.len(),
                100.0 * worst.load_error,
                worst.start_m,
                worst.end_m,
                100.0 * load_tolerance
            ));
        } else if !self.load_converged {
            reasons.push(format!(
                "the load was not met: the mean contact force is {:.0} N for a load of {:.0} N \
                 ({:+.2} %, tolerance ±{:.2} %) after {:.1} revolutions; allow more (--max-revolutions, \
                 now {max_revolutions}) or remove the profile's unevenness",
                self.mean_contact_force_n,
                self.load_n,
                100.0 * (self.mean_contact_force_n - self.load_n) / self.load_n,
                100.0 * load_tolerance,
                self.revolutions
            ));
        }
        if !self.grid_clear {
            reasons.push(format!(
                "the texture met the tread at the contact grid's edge ({:.1} N), so part of the loss is the \
                 grid's; widen it (--contact-margin-mm)",
                self.max_edge_force_n
            ));
        }
        if self.rrc_texture.is_nan() || self.rrc_texture < -NEGATIVE_RRC_TOLERANCE {
            reasons.push(format!(
                "the texture part of the rolling resistance came out negative ({:.2e}, texture power {:.3} W), \
                 which texture cannot do; the run is not physical",
                self.rrc_texture, self.power_w
            ));
        }
        (!reasons.is_empty()).then(|| reasons.join("; "))
    }
}
