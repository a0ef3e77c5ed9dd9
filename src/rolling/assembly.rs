//! The one place a run's result is put together: the 2D run
//! ([`super::control::run`]) and the run along a road
//! ([`super::along::run_along`]) measure windows, reduce them to a
//! [`Measurement`], and [`assemble`] turns that into a [`RunResult`]
//! (an area scan runs its lines through the same two paths).

use crate::tyre::TyreModel;

use super::control::{standard_error, Run};
use super::result::{EnergyBalance, NodeHistories, RoadBalance, RoadSegment, RunHistories, RunResult, TextureParts};
use super::{Road, RunParams};

/// The slick tyre's local losses rolling steadily on a flat road, W: the
/// smooth-road hysteresis of the tread elements and of the local
/// indentation, part of the smooth-road RRC and so taken off the texture
/// part ([`super::control::smooth_tread_dissipation_w`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SmoothRoadLoss {
    pub tread_w: f64,
    pub indentation_w: f64,
}

impl SmoothRoadLoss {
    pub fn total_w(&self) -> f64 {
        self.tread_w + self.indentation_w
    }
}

/// The power flows of one measured window (or a mean of windows), W, and
/// its mean contact force, N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct WindowPower {
    pub(super) mean_force_n: f64,
    pub(super) seed_power_w: f64,
    pub(super) belt_input_w: f64,
    pub(super) belt_damping_w: f64,
    pub(super) tread_damping_w: f64,
    pub(super) indentation_damping_w: f64,
    pub(super) belt_storage_w: f64,
    pub(super) road_input_w: f64,
    pub(super) road_damping_w: f64,
    pub(super) road_exported_w: f64,
    pub(super) road_storage_w: f64,
}

impl WindowPower {
    pub(super) fn road_dissipation_w(&self) -> f64 {
        self.road_damping_w + self.road_exported_w
    }

    /// Texture power before the smooth-road tread share: what the belt's
    /// damping dissipates of the vibration the contact forces feed in at
    /// the fixed nodes, plus the tread dampers, the local indentation and
    /// the road. Dissipations,
    /// so a window whose end state differs from its start does not count
    /// stored energy as loss.
    pub(super) fn dissipation_w(&self) -> f64 {
        self.belt_damping_w + self.tread_damping_w + self.indentation_damping_w + self.road_dissipation_w()
    }

    /// The window as the belt law accounts for it: a law without a damping
    /// law of its own (modal data from a file) dissipates its input less
    /// its stored change ([`crate::tyre::Belt::accounts_damping`]).
    pub(super) fn for_belt_of(self, tyre: &TyreModel) -> WindowPower {
        if tyre.belt.accounts_damping() {
            self
        } else {
            WindowPower {
                belt_damping_w: self.belt_input_w - self.belt_storage_w,
                ..self
            }
        }
    }

    /// The mean of each flow over windows, each weighted by `weight`.
    pub(super) fn weighted_mean(windows: &[(WindowPower, f64)]) -> WindowPower {
        let total: f64 = windows.iter().map(|(_, w)| w).sum();
        let mean = |f: fn(&WindowPower) -> f64| windows.iter().map(|(p, w)| f(p) * w).sum::<f64>() / total;
        WindowPower {
            mean_force_n: mean(|p| p.mean_force_n),
            seed_power_w: mean(|p| p.seed_power_w),
            belt_input_w: mean(|p| p.belt_input_w),
            belt_damping_w: mean(|p| p.belt_damping_w),
            tread_damping_w: mean(|p| p.tread_damping_w),
            indentation_damping_w: mean(|p| p.indentation_damping_w),
            belt_storage_w: mean(|p| p.belt_storage_w),
            road_input_w: mean(|p| p.road_input_w),
            road_damping_w: mean(|p| p.road_damping_w),
            road_exported_w: mean(|p| p.road_exported_w),
            road_storage_w: mean(|p| p.road_storage_w),
        }
    }
}

/// What a run measured, reduced over its windows.
pub(super) struct Measurement {
    /// Means over the measured windows.
    pub(super) power: WindowPower,
    /// Steady local losses of the same tyre on a flat road.
    pub(super) smooth: SmoothRoadLoss,
    /// RRC_texture of each window.
    pub(super) rrc_texture_windows: Vec<f64>,
    pub(super) measured_steps: usize,
    pub(super) load_converged: bool,
    /// Every step solved, the load met and the grid clear (per segment
    /// along a road).
    pub(super) converged: bool,
    pub(super) max_edge_force_n: f64,
    pub(super) histories: RunHistories,
    pub(super) node_histories: Option<NodeHistories>,
    pub(super) segments: Vec<RoadSegment>,
}

/// RRC of a dissipated power at the run's load and speed (seed eq. 2.3:
/// C_rr = P / (F_z V)).
pub(super) fn rrc_of_power(tyre: &TyreModel, power_w: f64) -> f64 {
    power_w / (tyre.spec.operating_point.load_n * tyre.speed_m_per_s())
}

/// The run's result from what it measured.
pub(super) fn assemble(run: &Run, road: &Road, params: &RunParams, m: Measurement) -> RunResult {
    let tyre = run.tyre;
    let w = &m.power;
    let power = w.dissipation_w() - m.smooth.total_w();
    let rrc_texture = rrc_of_power(tyre, power);
    let belt_balance = w.belt_input_w - w.belt_damping_w - w.belt_storage_w;
    let total_steps = run.st.step as f64;
    let (rrc_smooth, rrc_smooth_from_file) = params.smooth_rrc_on(tyre);
    let mut result = RunResult {
        rrc_total: rrc_smooth + rrc_texture,
        rrc_texture,
        rrc_smooth,
        rrc_smooth_from_file,
        power_w: power,
        road_power_w: w.road_dissipation_w(),
        road_continuum: None,
        seed_fixed_node_power_w: w.seed_power_w,
        mean_contact_force_n: w.mean_force_n,
        load_n: tyre.spec.operating_point.load_n,
        speed_kmh: tyre.spec.operating_point.speed_kmh,
        revolutions: total_steps / run.steps_per_rev,
        measured_revolutions: m.measured_steps as f64 / run.steps_per_rev,
        measured_steps: m.measured_steps,
        rrc_texture_standard_error: standard_error(&m.rrc_texture_windows),
        rrc_texture_windows: m.rrc_texture_windows,
        time_step_s: tyre.dt_s,
        nt: tyre.spec.grid.nt,
        contact_nodes: run.st.nodes(),
        contact_rows: tyre.grid.rows(),
        contact_columns: tyre.grid.columns(),
        converged: m.converged,
        grid_clear: m.max_edge_force_n == 0.0,
        max_edge_force_n: m.max_edge_force_n,
        texture_clearance_m: tyre.spec.grid.texture_clearance_m,
        load_converged: m.load_converged,
        unconverged_steps: run.unconverged,
        max_residual_m: run.max_residual,
        mean_iterations: run.iterations as f64 / total_steps.max(1.0),
        road_elements: road.elements(),
        road_period_m: road.period_m(),
        final_offset_m: run.st.offset_m,
        energy: EnergyBalance {
            belt_input_w: w.belt_input_w,
            belt_damping_w: w.belt_damping_w,
            belt_storage_change_w: w.belt_storage_w,
            belt_relative_error: belt_balance / w.belt_input_w.abs().max(1e-12),
            tread_damping_w: w.tread_damping_w,
            tread_smooth_road_w: m.smooth.tread_w,
            indentation_damping_w: w.indentation_damping_w,
            indentation_smooth_road_w: m.smooth.indentation_w,
            belt_damping_from_balance: !tyre.belt.accounts_damping(),
            road: RoadBalance::of(w.road_input_w, w.road_damping_w, w.road_exported_w, w.road_storage_w),
            texture_parts: TextureParts::of(
                w.belt_damping_w,
                w.tread_damping_w - m.smooth.tread_w,
                w.indentation_damping_w - m.smooth.indentation_w,
                w.road_dissipation_w(),
            ),
        },
        footprint: crate::tyre::footprint::footprint(tyre),
        failure: None,
        segments: m.segments,
        unevenness: None,
        wall_time_s: 0.0,
        histories: m.histories,
        node_histories: m.node_histories,
    };
    result.road_continuum = params
        .flexible_road
        .as_ref()
        .and_then(|r| r.continuum_on_run(&tyre.grid, &result.histories.force_maps_n));
    result.failure = result.failure_reason(params.load_tolerance, params.max_revolutions);
    result
}
