//! The course of a run: settle, control the load, measure (seed section 3.5:
//! "during initialization of the simulation the sum of contact forces is
//! monitored. If necessary, the indentation of the road p(t) is increased to
//! match the desired axle load"; eq. 3.13 over one revolution after the load
//! has converged and transients have faded).
//!
//! Every window is a whole number of road periods, at least one revolution
//! long: the tyre model is uniform around the circumference, so its state
//! depends only on the road under it, and start and end states match when
//! the road has come round (seed: "t2 chosen so that start and end states
//! match"). The mean force of such a window is free of the texture's own
//! fluctuation, so the load control (a secant on the road offset) converges
//! in a few windows; the first window whose mean force is within the
//! tolerance, after the transients of the last offset change have died, is
//! the measured one. A profile longer than three revolutions gets windows of
//! one revolution instead; its stored-energy change then shows in the
//! energy balance.

use serde::{Deserialize, Serialize};

use std::sync::Arc;

use crate::contact::TreadLaw;
use crate::error::Error;
use crate::tyre::TyreModel;

use super::assembly::{self, Measurement, SmoothRoadLoss, WindowPower};
use super::clip::ClipPlan;
use super::result::{NodeHistories, RunHistories, RunResult};
use super::stepper::Stepper;
use super::{Progress, Road, RunParams};
use crate::contact::IndentationLoss;

/// Where a run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    Settling,
    LoadControl,
    Measuring,
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

pub(super) struct Run<'a, 'p> {
    pub(super) st: Stepper<'a>,
    pub(super) tyre: &'a TyreModel,
    pub(super) params: &'p RunParams,
    pub(super) hist: RunHistories,
    pub(super) unconverged: usize,
    pub(super) max_residual: f64,
    pub(super) iterations: usize,
    pub(super) steps_per_rev: f64,
    pub(super) max_steps: i64,
    pub(super) last: super::stepper::StepReport,
    /// Largest edge-row force of the current measured window, N.
    pub(super) max_edge_force_n: f64,
    /// The run's length as progress reports it, revolutions.
    pub(super) progress_max_revolutions: f64,
}

impl<'a, 'p> Run<'a, 'p> {
    pub(super) fn new(st: Stepper<'a>, tyre: &'a TyreModel, params: &'p RunParams, max_steps: i64) -> Self {
        Run {
            st,
            tyre,
            params,
            hist: RunHistories::default(),
            unconverged: 0,
            max_residual: 0.0,
            iterations: 0,
            steps_per_rev: tyre.revolution_time_s() / tyre.dt_s,
            max_steps,
            last: super::stepper::StepReport {
                converged: true,
                ..Default::default()
            },
            max_edge_force_n: 0.0,
            progress_max_revolutions: params.max_revolutions,
        }
    }

    pub(super) fn step(&mut self, phase: Phase, progress: &mut dyn FnMut(Progress) -> bool) -> Result<(), Error> {
        if self.st.step >= self.max_steps {
            return Err(Error::Analysis(format!(
                "the run needs more than max_revolutions = {} revolutions (load control, then {} measured window(s) of whole road periods); raise max_revolutions",
                self.params.max_revolutions, self.params.measured_windows
            )));
        }
        let r = self.st.advance(phase == Phase::Measuring);
        self.last = r;
        if !r.converged {
            self.unconverged += 1;
        }
        self.max_residual = self.max_residual.max(r.residual_m);
        if phase == Phase::Measuring {
            self.max_edge_force_n = self.max_edge_force_n.max(r.edge_force_n);
        }
        self.iterations += r.iterations;
        self.hist.time_s.push(self.st.step as f64 * self.tyre.dt_s);
        self.hist.total_force_n.push(r.total_force_n);
        self.hist.offset_m.push(self.st.offset_m);
        if self.st.step % 64 == 0 {
            let p = Progress {
                revolutions: self.st.step as f64 / self.steps_per_rev,
                max_revolutions: self.progress_max_revolutions,
                phase,
            };
            if !progress(p) {
                return Err(Error::Cancelled);
            }
        }
        Ok(())
    }
}

/// Sums over one window.
pub(super) struct Window {
    pub(super) power: WindowPower,
    pub(super) hist: RunHistories,
    pub(super) dumps: Option<NodeHistories>,
}

impl Window {
    /// The windows' mean flows, with the first window's histories (and the
    /// node power averaged over all).
    fn mean(mut windows: Vec<Window>) -> Window {
        let n = windows.len() as f64;
        let nodes = windows[0].hist.node_power_w.len();
        let node_power_w = (0..nodes)
            .map(|i| windows.iter().map(|w| w.hist.node_power_w[i]).sum::<f64>() / n)
            .collect();
        let flows: Vec<(WindowPower, f64)> = windows.iter().map(|w| (w.power, 1.0)).collect();
        Window {
            power: WindowPower::weighted_mean(&flows),
            hist: RunHistories {
                node_power_w,
                ..std::mem::take(&mut windows[0].hist)
            },
            dumps: windows[0].dumps.take(),
        }
    }
}

pub(super) struct Layout {
    pub(super) rows: usize,
    pub(super) cols: usize,
    pub(super) centre_col: usize,
    pub(super) history_node: usize,
}

impl Layout {
    /// Histories follow the column that carries most of the smooth-road
    /// load, at its most loaded row.
    pub(super) fn of(tyre: &TyreModel) -> Layout {
        let (rows, cols) = (tyre.grid.rows(), tyre.grid.columns());
        let centre_col = (0..cols)
            .max_by(|&a, &b| {
                let load = |c: usize| (0..rows).map(|r| tyre.f_init_n[r * cols + c]).sum::<f64>();
                load(a).total_cmp(&load(b))
            })
            .unwrap_or(cols / 2);
        let centre_row = (0..rows)
            .max_by(|&a, &b| tyre.f_init_n[a * cols + centre_col].total_cmp(&tyre.f_init_n[b * cols + centre_col]))
            .unwrap_or(rows / 2);
        Layout {
            rows,
            cols,
            centre_col,
            history_node: centre_row * cols + centre_col,
        }
    }
}

/// Transients: an element crosses the grid in rows/n_t steps; the belt
/// forgets in 2 ln(100)/α (1 % of its impulse response envelope e^{−αt/2}),
/// α of its least damped mode ([`TyreModel::belt_decay_per_s`]).
pub(super) fn settle_steps(tyre: &TyreModel) -> usize {
    tyre.grid.rows() / tyre.spec.grid.nt + belt_memory_steps(tyre).ceil() as usize
}

/// Steps in which the belt forgets a force: 2 ln(100)/α over δt, α of its
/// least damped mode (at least 1/s).
fn belt_memory_steps(tyre: &TyreModel) -> f64 {
    2.0 * 100f64.ln() / tyre.belt_decay_per_s().max(1.0) / tyre.dt_s
}

pub(super) fn window(
    run: &mut Run,
    road: &Road,
    steps: usize,
    layout: &Layout,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<Window, Error> {
    window_ramped(run, road, steps, layout, None, progress)
}

/// [`window`] with the road offset moved linearly over the window to
/// `ramp_to_m` (none: held), so that load control along a road changes
/// the offset without a step: a step of the offset compresses every
/// element in contact within one δt, and its dampers take d (Δ/δt)² δt.
pub(super) fn window_ramped(
    run: &mut Run,
    road: &Road,
    steps: usize,
    layout: &Layout,
    ramp_to_m: Option<f64>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<Window, Error> {
    let ramp_from_m = run.st.offset_m;
    let tyre = run.tyre;
    let params = run.params;
    let dt = tyre.dt_s;
    let nt = tyre.spec.grid.nt as i64;
    let (rows, cols, centre_col) = (layout.rows, layout.cols, layout.centre_col);
    let nodes = run.st.nodes();
    let mut hist = RunHistories {
        history_node: layout.history_node,
        node_power_w: vec![0.0; nodes],
        ..Default::default()
    };
    let mut dumps = params.keep_node_histories.then(|| NodeHistories {
        tip_before_m: run.st.tip_m.clone(),
        belt_before_m: run.st.belt_m.clone(),
        ..NodeHistories::default()
    });
    run.max_edge_force_n = 0.0;
    let (mut seed, mut belt_in, mut belt, mut tread, mut force_sum) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut indentation = 0.0;
    let (mut road_in, mut road_damping, mut road_out) = (0.0, 0.0, 0.0);
    let road_start_j = run.st.road_stored_energy_j();
    let belt_energy = |st: &Stepper| {
        let init: f64 = tyre.f_init_n.iter().zip(&st.belt_m).map(|(f, x)| f * x).sum();
        st.belt_modes().fixed_frame_energy_j(st.belt_state()).unwrap_or(0.0) + init
    };
    let e_start = belt_energy(&run.st);
    // The block whose first element enters row 0 first after the start.
    let first_m = run.st.material_index(0, run.st.step) + 1;
    let period = params.tread.period_elements() as i64;
    let stagger = (centre_col * params.tread.column_stagger_elements) as i64;
    let block_m = (first_m..first_m + period)
        .find(|m| (m + stagger).rem_euclid(period) == 0)
        .unwrap_or(first_m);
    let block_len = params.tread.elements_per_block as i64;
    let map_every = steps
        .checked_div(params.force_map_instants)
        .map_or(usize::MAX, |v| v.max(1));
    let clip = ClipPlan::new(block_m, block_len, rows, nt, params.animation_frames, centre_col);
    for s in 0..steps {
        if let Some(to) = ramp_to_m {
            run.st.offset_m = ramp_from_m + (to - ramp_from_m) * (s + 1) as f64 / steps as f64;
        }
        let x1_prev = run.st.tip_m.clone();
        let f_prev = run.st.force_n.clone();
        let x2_prev = run.st.belt_m.clone();
        run.step(Phase::Measuring, progress)?;
        let st = &run.st;
        for i in 0..nodes {
            // x1 is a sampled field (trapezoid); the belt's forces are held
            // over the step, so their work on it is F(N) Δx2 exactly.
            let p = 0.5 * (st.force_n[i] + f_prev[i]) * (st.tip_m[i] - x1_prev[i]);
            seed += p;
            hist.node_power_w[i] += p;
            belt_in += st.force_n[i] * (st.belt_m[i] - x2_prev[i]);
        }
        tread += run.last.tread_damping_j;
        indentation += run.last.indentation_damping_j;
        belt += run.last.belt_damping_j;
        road_in += run.last.road_work_j;
        road_damping += run.last.road_damping_j;
        road_out += run.last.road_exported_j;
        force_sum += run.last.total_force_n;
        let t = st.step as f64 * dt;
        hist.measured_time_s.push(t);
        hist.node_belt_m.push(st.belt_m[layout.history_node]);
        hist.node_tip_m.push(st.tip_m[layout.history_node]);
        hist.node_force_n.push(st.force_n[layout.history_node]);
        let entered = st.step * nt - block_m;
        if entered >= 0 && entered - block_len < rows as i64 {
            let f: f64 = (block_m..block_m + block_len)
                .map(|m| st.step * nt - m)
                .filter(|&r| r >= 0 && r < rows as i64)
                .map(|r| st.force_n[r as usize * cols + centre_col])
                .sum();
            hist.block_t_over_trev
                .push(entered as f64 / nt as f64 * dt / tyre.revolution_time_s());
            hist.block_force_n.push(f);
        }
        if s % map_every == map_every / 2 && hist.force_maps_n.len() < params.force_map_instants {
            hist.force_map_time_s.push(t);
            hist.force_maps_n.push(st.force_n.clone());
        }
        if let Some(plan) = &clip {
            plan.record(&mut hist.clip, st, road, tyre, s);
        }
        if let Some(d) = dumps.as_mut() {
            d.road_height_m.push(
                (0..nodes)
                    .map(|i| {
                        let rigid =
                            st.offset_m + road.top(road.element(st.material_index(i / cols, st.step)), i % cols);
                        // A flexible road's top is where its deflection put it.
                        rigid - st.road_deflection_m(i)
                    })
                    .collect(),
            );
            d.force_n.push(st.force_n.clone());
            d.tip_m.push(st.tip_m.clone());
            d.belt_m.push(st.belt_m.clone());
        }
    }
    let span = steps as f64 * dt;
    hist.node_power_w.iter_mut().for_each(|p| *p /= span);
    Ok(Window {
        power: WindowPower {
            mean_force_n: force_sum / steps as f64,
            seed_power_w: seed / span,
            belt_input_w: belt_in / span,
            belt_damping_w: belt / span,
            tread_damping_w: tread / span,
            indentation_damping_w: indentation / span,
            belt_storage_w: (belt_energy(&run.st) - e_start) / span,
            road_input_w: road_in / span,
            road_damping_w: road_damping / span,
            road_exported_w: road_out / span,
            road_storage_w: (run.st.road_stored_energy_j() - road_start_j) / span,
        },
        hist,
        dumps,
    })
}

/// The slick tyre's steady local losses on a flat road: the smooth-road
/// hysteresis of the tread and of its local indentation, part of the
/// smooth-road RRC and so taken off the texture part. Solved directly as a
/// steady state ([`super::steady`]); should that solve not converge, or
/// the indentation have a loss law with memory (its steady state along an
/// element's path is nonlinear in the forces, which that solve is not
/// built for), the flat road is stepped to its steady state instead.
pub fn smooth_tread_dissipation_w(tyre: &TyreModel, params: &RunParams) -> Result<SmoothRoadLoss, Error> {
    smooth_tread_dissipation_with_w(tyre, params, params.tread.law(tyre.dt_s))
}

/// The same with the tread's law built already: a run's reference shares
/// the run's law ([`Stepper::shared_tread_law`]), so its Kelvin chain is
/// fitted once.
pub fn smooth_tread_dissipation_with_w(
    tyre: &TyreModel,
    params: &RunParams,
    law: Arc<dyn TreadLaw>,
) -> Result<SmoothRoadLoss, Error> {
    if params.tread.indentation != IndentationLoss::Elastic {
        return stepped_flat_road_tread_dissipation_with_w(tyre, params, law);
    }
    super::steady::flat_road_tread_dissipation_with_w(tyre, params, Arc::clone(&law))
        .map(|tread_w| SmoothRoadLoss {
            tread_w,
            indentation_w: 0.0,
        })
        .or_else(|_| stepped_flat_road_tread_dissipation_with_w(tyre, params, law))
}

/// The same by stepping the flat road in time until its transients have
/// died, at two offsets about the load: how it was computed before the
/// direct steady solve, kept as that solve's check (tests/rolling.rs).
pub fn stepped_flat_road_tread_dissipation_w(tyre: &TyreModel, params: &RunParams) -> Result<SmoothRoadLoss, Error> {
    stepped_flat_road_tread_dissipation_with_w(tyre, params, params.tread.law(tyre.dt_s))
}

fn stepped_flat_road_tread_dissipation_with_w(
    tyre: &TyreModel,
    params: &RunParams,
    law: Arc<dyn TreadLaw>,
) -> Result<SmoothRoadLoss, Error> {
    let (slick, road) = super::steady::slick_flat_road(params)?;
    let mut st = Stepper::with_tread_law(tyre, &road, &slick, law);
    let load = tyre.spec.operating_point.load_n;
    let settle = tyre.grid.rows() / tyre.spec.grid.nt + belt_memory_steps(tyre) as usize;
    // The steady state at an offset: (mean force, local losses).
    let steady = |st: &mut Stepper, offset: f64| {
        st.offset_m = offset;
        for _ in 0..settle {
            st.advance(false);
        }
        let steps = 32;
        let (mut force, mut tread, mut indentation) = (0.0, 0.0, 0.0);
        for _ in 0..steps {
            let r = st.advance(false);
            force += r.total_force_n;
            tread += r.tread_damping_j;
            indentation += r.indentation_damping_j;
        }
        let span = steps as f64 * tyre.dt_s;
        let loss = SmoothRoadLoss {
            tread_w: tread / span,
            indentation_w: indentation / span,
        };
        (force / steps as f64, loss)
    };
    // Two offsets bracketing the load (a secant step from the first), and the
    // dissipation interpolated to the load: the reference must carry the
    // same load as the measured run.
    let o1 = initial_offset(tyre, &road);
    let (f1, d1) = steady(&mut st, o1);
    let o2 = o1 + (load - f1) / (load / tyre.deflection_m.max(1e-4));
    let (f2, d2) = steady(&mut st, o2);
    if (f2 - f1).abs() < 1e-9 * load {
        return Ok(d2);
    }
    let at_load = |a: f64, b: f64| a + (b - a) * (load - f1) / (f2 - f1);
    Ok(SmoothRoadLoss {
        tread_w: at_load(d1.tread_w, d2.tread_w),
        indentation_w: at_load(d1.indentation_w, d2.indentation_w),
    })
}

/// The road's mean plane where the smooth-road tips are, lifted by the
/// typical indentation that carries the mean smooth-road force.
pub(super) fn initial_offset(tyre: &TyreModel, road: &Road) -> f64 {
    let loaded: Vec<f64> = tyre.f_init_n.iter().cloned().filter(|&f| f > 0.0).collect();
    let mean_f = loaded.iter().sum::<f64>() / loaded.len().max(1) as f64;
    let elements = road.elements();
    let sample: Vec<usize> = (0..elements).step_by((elements / 64).max(1)).collect();
    let n = sample.len() as f64;
    let mean_top = sample.iter().map(|&e| road.top(e, 0)).sum::<f64>() / n;
    let mean_indent = sample
        .iter()
        .map(|&e| road.law(e, 0).indentation_for(mean_f))
        .sum::<f64>()
        / n;
    tyre.deflection_m - mean_top + mean_indent
}

/// The standard error of the mean of `values` (their sample standard
/// deviation over √n); `None` for fewer than two.
pub(super) fn standard_error(values: &[f64]) -> Option<f64> {
    let n = values.len();
    if n < 2 {
        return None;
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    Some((var / n as f64).sqrt())
}

/// Runs `side` and `main` at once where threads exist, else one after the other.
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn beside<A: Send, B>(side: impl FnOnce() -> A + Send, main: impl FnOnce() -> B) -> (A, B) {
    std::thread::scope(|scope| {
        let handle = scope.spawn(side);
        let b = main();
        (handle.join().expect("the smooth-road reference run panicked"), b)
    })
}

#[cfg(target_arch = "wasm32")]
pub(super) fn beside<A, B>(side: impl FnOnce() -> A, main: impl FnOnce() -> B) -> (A, B) {
    let a = side();
    (a, main())
}

/// One run on a periodic road, as named stages: the measuring window's
/// length, the quasi-static start, load control then the measured windows
/// (beside the smooth-road reference), and the one assembly of the
/// result ([`assembly::assemble`]).
///
/// `smooth_reference` is the smooth-road reference
/// ([`smooth_tread_dissipation_w`]) when the caller has it already (it
/// depends on the tyre and the tread only, so a study of many profiles on
/// one tyre needs it once); `None` computes it beside the run.
pub fn run(
    st: Stepper,
    tyre: &TyreModel,
    road: &Road,
    params: &RunParams,
    smooth_reference: Option<SmoothRoadLoss>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RunResult, Error> {
    let steps_per_rev = tyre.revolution_time_s() / tyre.dt_s;
    let law = st.shared_tread_law();
    let mut run = Run::new(st, tyre, params, (params.max_revolutions * steps_per_rev).ceil() as i64);
    let steps = window_steps(tyre, road, params);
    let start = start_offset(&run, road);
    run.st.offset_m = start.offset_m;
    // The smooth-road reference of the tread runs beside the textured run:
    // on the second core natively, before it in wasm (no threads there).
    // An area run's large products and block factors split over a second
    // core when the budget has one (`crate::parallel::with_second_core`;
    // the same results).
    let share = run.st.shares_a_second_core();
    let mut textured = || {
        let mut measure = || control_and_measure(&mut run, road, steps, start.stiffness_n_per_m, progress);
        if share {
            crate::parallel::with_second_core(measure)
        } else {
            measure()
        }
    };
    let (smooth, measured) = match smooth_reference {
        Some(w) => (Ok(w), textured()),
        None => beside(|| smooth_tread_dissipation_with_w(tyre, params, law), textured),
    };
    let smooth_reference = smooth?;
    let (windows, first_load_ok) = measured?;
    let measurement = reduce_windows(&mut run, windows, steps, first_load_ok, smooth_reference);
    Ok(assembly::assemble(&run, road, params, measurement))
}

/// Steps of a measuring window: whole periods of road and tread pattern
/// together (the state depends on both through the material index
/// N n_t − r), lcm(elements, pattern, n_t)/n_t, if that is at most 1.5
/// revolutions; else whole road periods (the texture power is a dissipation
/// and does not need the tread state to match; the belt balance shows the
/// rest); at most 3 revolutions.
fn window_steps(tyre: &TyreModel, road: &Road, params: &RunParams) -> usize {
    let nt = tyre.spec.grid.nt;
    let steps_per_rev = tyre.revolution_time_s() / tyre.dt_s;
    let elements = road.elements();
    let lcm = |a: usize, b: usize| a / gcd(a, b) * b;
    let whole = |period_elements: usize| {
        let period_steps = lcm(period_elements, nt) / nt;
        period_steps * (steps_per_rev / period_steps as f64).ceil() as usize
    };
    let mut steps = whole(lcm(elements, params.tread.period_elements()));
    if steps as f64 > 1.5 * steps_per_rev {
        steps = whole(elements);
    }
    if steps as f64 > 3.0 * steps_per_rev {
        steps = steps_per_rev.ceil() as usize;
    }
    steps
}

/// Where load control starts: the offset at which the quasi-static contact
/// on this texture carries the load, with its tangent stiffness
/// ([`super::start`]); the smooth-road estimate when that does not solve.
fn start_offset(run: &Run, road: &Road) -> super::start::StartOffset {
    let tyre = run.tyre;
    let smooth = super::start::StartOffset {
        offset_m: initial_offset(tyre, road),
        stiffness_n_per_m: tyre.spec.operating_point.load_n / tyre.deflection_m.max(1e-4),
        unconverged_solves: 0,
        factorisations: 0,
    };
    match super::start::quasi_static_start(&run.st, road, smooth.offset_m) {
        Ok(s) if s.unconverged_solves == 0 => s,
        _ => smooth,
    }
}

/// Load control (settle, a window, a secant step of the offset, until the
/// window's mean force is the load or the revolutions run out), then the
/// further measured windows at that offset, straight on: each meets the
/// tread pattern at another phase (docs/model.md, "Noise of one run").
/// Returns the windows and whether the first met the load.
fn control_and_measure(
    run: &mut Run,
    road: &Road,
    steps: usize,
    start_stiffness_n_per_m: f64,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<(Vec<Window>, bool), Error> {
    let (tyre, params) = (run.tyre, run.params);
    let load = tyre.spec.operating_point.load_n;
    let settle = settle_steps(tyre);
    let layout = Layout::of(tyre);
    let mut stiffness = start_stiffness_n_per_m;
    let mut last: Option<(f64, f64)> = None;
    let (first, load_ok) = loop {
        for _ in 0..settle {
            run.step(Phase::Settling, progress)?;
        }
        let w = window(run, road, steps, &layout, progress)?;
        let remaining = run.max_steps - run.st.step;
        let error = (w.power.mean_force_n - load) / load;
        if error.abs() <= params.load_tolerance {
            break (w, true);
        }
        // Another attempt needs its settling and every measured window.
        if remaining < (settle + steps * params.measured_windows.max(1)) as i64 {
            break (w, false);
        }
        let offset = run.st.offset_m;
        if let Some((o0, f0)) = last {
            let secant = (w.power.mean_force_n - f0) / (offset - o0);
            if secant.is_finite() && secant > 0.0 {
                stiffness = secant.clamp(0.2 * stiffness, 5.0 * stiffness);
            }
        }
        last = Some((offset, w.power.mean_force_n));
        run.st.offset_m += (load - w.power.mean_force_n) / stiffness;
    };
    let mut windows = vec![first];
    let mut edge = run.max_edge_force_n;
    for _ in 1..params.measured_windows {
        windows.push(window(run, road, steps, &layout, progress)?);
        edge = edge.max(run.max_edge_force_n);
    }
    run.max_edge_force_n = edge;
    Ok((windows, load_ok))
}

/// The measured windows as one [`Measurement`]: each as its belt law
/// accounts for it, their mean, the first window's histories with the whole
/// run's force and offset.
fn reduce_windows(
    run: &mut Run,
    windows: Vec<Window>,
    steps: usize,
    first_load_ok: bool,
    smooth: SmoothRoadLoss,
) -> Measurement {
    let (tyre, params) = (run.tyre, run.params);
    let load = tyre.spec.operating_point.load_n;
    let windows: Vec<Window> = windows
        .into_iter()
        .map(|w| Window {
            power: w.power.for_belt_of(tyre),
            ..w
        })
        .collect();
    let rrc_texture_windows: Vec<f64> = windows
        .iter()
        .map(|w| assembly::rrc_of_power(tyre, w.power.dissipation_w() - smooth.total_w()))
        .collect();
    let count = windows.len();
    let w = Window::mean(windows);
    let load_ok = first_load_ok && ((w.power.mean_force_n - load) / load).abs() <= params.load_tolerance;
    let mut histories = w.hist;
    histories.time_s = std::mem::take(&mut run.hist.time_s);
    histories.total_force_n = std::mem::take(&mut run.hist.total_force_n);
    histories.offset_m = std::mem::take(&mut run.hist.offset_m);
    Measurement {
        power: w.power,
        smooth,
        rrc_texture_windows,
        measured_steps: count * steps,
        load_converged: load_ok,
        converged: run.unconverged == 0 && load_ok && run.max_edge_force_n == 0.0,
        max_edge_force_n: run.max_edge_force_n,
        histories,
        node_histories: w.dumps,
        segments: Vec::new(),
    }
}
