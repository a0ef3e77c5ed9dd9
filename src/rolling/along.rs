//! A long road rolled along once, in segments.
//!
//! A profile longer than a segment (`RunParams::segment_length_m`, default
//! 10 m, the reporting unit of network texture surveys) is not repeated:
//! the tyre rolls over it once, and RRC_texture is reported per segment and
//! as their length-weighted mean. Repeating a long road would measure one
//! revolution of it somewhere (two metres of twenty); here every metre is
//! measured once.
//!
//! **Load control on a moving window.** The mean contact force at a fixed
//! road offset changes along a real road with the texture's bearing under
//! the patch, so no single offset holds the load (issue 12: a 20 m profile
//! met 3722 N of 4100 N). The offset of each control window (about half a
//! revolution) is set ahead of it, as the sum of
//!
//! - a feed-forward term: the quasi-static offset that carries the target
//!   force on the texture under that window ([`super::start`], four road
//!   positions in the window, the steady belt compliance, each element's
//!   contact law), and
//! - a feedback term: the dynamic bias, learnt from the windows already
//!   rolled (half the last window's force error over the contact
//!   stiffness), for what the quasi-static contact leaves out.
//!
//! The target is the load plus the segment's deficit so far spread over
//! its remaining steps (at most ±3 % of the load), so that each segment's
//! mean force meets the load even when a window misses it. The offset
//! moves to each window's value linearly over the window, never in a
//! step: a step compresses every element in contact within one δt, and
//! the tread dampers would take d (Δ/δt)² δt of it as texture loss.
//!
//! **Lead-in.** The run starts over the road's last part (the road is
//! periodic, its seam trend removed, [`super::road`]): the transients
//! settle, and one control window learns the bias, before the patch centre
//! reaches the profile's first sample. The measurement then runs exactly
//! one pass of the road, so each element is under the patch centre once.
//!
//! **What a segment reports.** Each step's dissipation is booked to the
//! segment under the patch centre. The belt's memory, 2/α (4 ms, 9 cm at
//! 80 km/h), is short beside a segment, so a segment's loss is its own.

use crate::error::Error;
use crate::profile::Profile;
use crate::tyre::TyreModel;

use super::assembly::{self, Measurement, SmoothRoadLoss, WindowPower};
use super::control::{self, settle_steps, standard_error, Layout, Phase, Run, Window};
use super::result::{RoadSegment, RunHistories, RunResult};
use super::start::QuasiStatic;
use super::stepper::Stepper;
use super::{Progress, Road, RunParams};

/// Segment length by default, m: the ERPUG / network-survey reporting
/// length of texture (MPD per 10 m).
pub const DEFAULT_SEGMENT_LENGTH_M: f64 = 10.0;
/// Control windows are about this long, revolutions.
const CONTROL_WINDOW_REVOLUTIONS: f64 = 0.5;
/// Road positions of the quasi-static feed-forward in each control window.
const POSITIONS_PER_WINDOW: usize = 4;
/// The share of a window's force error the dynamic bias takes on.
const BIAS_GAIN: f64 = 0.5;
/// Largest catch-up of a segment's deficit in one window, relative to the load.
const MAX_CATCH_UP: f64 = 0.03;
/// Points of the whole-run force and offset histories kept (every k-th
/// step beyond, for the plots).
const MAX_HISTORY_POINTS: usize = 20_000;

/// One control window as measured.
struct Measured {
    segment: usize,
    steps: usize,
    power: WindowPower,
    max_edge_force_n: f64,
    unconverged_steps: usize,
}

/// Step boundaries of `parts` near-equal parts of `steps`.
fn split(steps: usize, parts: usize) -> Vec<usize> {
    (0..=parts).map(|k| (k * steps + parts / 2) / parts).collect()
}

/// `POSITIONS_PER_WINDOW` steps spread over [start, start + len).
fn positions(start: usize, len: usize) -> Vec<i64> {
    let p = POSITIONS_PER_WINDOW;
    (0..p).map(|j| (start + (2 * j + 1) * len / (2 * p)) as i64).collect()
}

/// Rolls a profile longer than a segment along once (module docs). `road`
/// is the profile's road as built; `smooth_reference` as in [`control::run`].
pub fn run_along(
    profile: &Profile,
    road: Road,
    tyre: &TyreModel,
    params: &RunParams,
    smooth_reference: Option<SmoothRoadLoss>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RunResult, Error> {
    let nt = tyre.spec.grid.nt;
    let load = tyre.spec.operating_point.load_n;
    let steps_per_rev = tyre.revolution_time_s() / tyre.dt_s;
    let settle = settle_steps(tyre);
    let window_steps = (CONTROL_WINDOW_REVOLUTIONS * steps_per_rev).ceil() as usize;
    let lead_in = settle + window_steps;
    let layout = Layout::of(tyre);
    let centre_row = layout.history_node / layout.cols;
    let measured = road.elements() / nt;
    let segments = ((profile.length_m() / params.segment_length_m).round() as usize).max(1);
    // The patch centre is over the profile's first element when measuring starts.
    let road = road.rotated((lead_in * nt) as i64 - centre_row as i64);
    let quiet = RunParams {
        keep_node_histories: false,
        force_map_instants: 0,
        animation_frames: 0,
        ..params.clone()
    };
    let st = Stepper::new(tyre, &road, params);
    let law = st.shared_tread_law();
    let mut run = Run::new(st, tyre, params, (lead_in + measured) as i64 + 1);
    run.progress_max_revolutions = (lead_in + measured) as f64 / steps_per_rev;

    let mut textured = || -> Result<(Vec<Measured>, Option<Window>), Error> {
        let mut qs = QuasiStatic::new(&run.st);
        let smooth_stiffness = load / tyre.deflection_m.max(1e-4);
        qs.at_steps(positions(settle, window_steps));
        let start = qs.offset_for(&run.st, load, control::initial_offset(tyre, &road), smooth_stiffness)?;
        let stiffness = start.stiffness_n_per_m;
        let mut qs_offset = start.offset_m;
        run.st.offset_m = qs_offset;
        for _ in 0..settle {
            run.step(Phase::Settling, progress)?;
        }
        let lead = control::window(&mut run, &road, window_steps, &layout, progress)?;
        let mut bias = (load - lead.power.mean_force_n) / stiffness;
        let mut windows = Vec::new();
        let mut first: Option<Window> = None;
        let bounds = split(measured, segments);
        for segment in 0..segments {
            let seg_steps = bounds[segment + 1] - bounds[segment];
            let parts = ((seg_steps as f64 / window_steps as f64).round() as usize).max(1);
            let cuts = split(seg_steps, parts);
            let mut deficit_n_steps = 0.0;
            for w in 0..parts {
                let (a, len) = (lead_in + bounds[segment] + cuts[w], cuts[w + 1] - cuts[w]);
                let remaining = seg_steps - cuts[w];
                let catch_up = (deficit_n_steps / remaining as f64).clamp(-MAX_CATCH_UP * load, MAX_CATCH_UP * load);
                let target = load + catch_up;
                qs.at_steps(positions(a, len));
                if let Ok(o) = qs.offset_for(&run.st, target, qs_offset, stiffness) {
                    if o.unconverged_solves == 0 {
                        qs_offset = o.offset_m;
                    }
                }
                let unconverged_before = run.unconverged;
                let win = control::window_ramped(&mut run, &road, len, &layout, Some(qs_offset + bias), progress)?;
                if first.is_none() {
                    run.params = &quiet;
                }
                bias += BIAS_GAIN * (target - win.power.mean_force_n) / stiffness;
                deficit_n_steps += (load - win.power.mean_force_n) * len as f64;
                windows.push(Measured {
                    segment,
                    steps: len,
                    power: win.power.for_belt_of(tyre),
                    max_edge_force_n: run.max_edge_force_n,
                    unconverged_steps: run.unconverged - unconverged_before,
                });
                if first.is_none() {
                    first = Some(win);
                }
            }
        }
        Ok((windows, first))
    };
    let (smooth, measured_windows) = match smooth_reference {
        Some(w) => (Ok(w), textured()),
        None => control::beside(|| control::smooth_tread_dissipation_with_w(tyre, params, law), textured),
    };
    let smooth_reference = smooth?;
    let (windows, first) = measured_windows?;
    let first = first.ok_or_else(|| Error::Analysis("the road held no control window".into()))?;
    Ok(assemble(
        profile,
        &road,
        tyre,
        params,
        run,
        windows,
        first,
        smooth_reference,
        segments,
    ))
}

/// The windows' flows, each weighted by its steps.
fn weighted(windows: &[&Measured]) -> WindowPower {
    let flows: Vec<(WindowPower, f64)> = windows.iter().map(|w| (w.power, w.steps as f64)).collect();
    WindowPower::weighted_mean(&flows)
}

/// The weighted mean of a quantity over windows, by their steps.
fn weighted_by_steps(windows: &[&Measured], f: impl Fn(&Measured) -> f64) -> f64 {
    let steps: usize = windows.iter().map(|w| w.steps).sum();
    windows.iter().map(|w| f(w) * w.steps as f64).sum::<f64>() / steps.max(1) as f64
}

/// MPD and RMS of the texture between two positions of the profile, mm.
fn segment_texture(profile: &Profile, start_m: f64, end_m: f64) -> (Option<f64>, f64) {
    let n = profile.len();
    let i0 = ((start_m / profile.spacing_m).round() as usize).min(n);
    let i1 = ((end_m / profile.spacing_m).round() as usize + 1).min(n);
    let part = Profile::from_heights(profile.spacing_m, profile.heights_m[i0..i1.max(i0)].to_vec(), "segment");
    let mpd = crate::texture::mean_profile_depth(&part, &Default::default())
        .ok()
        .and_then(|m| m.mpd_mm);
    let rms = crate::texture::amplitude_metrics(&part.heights_m).map_or(0.0, |a| a.rms_mm);
    (mpd, rms)
}

/// The segments' results and the run's [`Measurement`] from its windows.
#[allow(clippy::too_many_arguments)]
fn assemble(
    profile: &Profile,
    road: &Road,
    tyre: &TyreModel,
    params: &RunParams,
    mut run: Run,
    windows: Vec<Measured>,
    first: Window,
    smooth: SmoothRoadLoss,
    segments: usize,
) -> RunResult {
    let load = tyre.spec.operating_point.load_n;
    let nt = tyre.spec.grid.nt as f64;
    let dx = road.element_length_m;
    let rrc_of = |w: &Measured| assembly::rrc_of_power(tyre, w.power.dissipation_w() - smooth.total_w());
    let all: Vec<&Measured> = windows.iter().collect();
    let mut step_at = 0usize;
    let mut out = Vec::with_capacity(segments);
    for k in 0..segments {
        let ws: Vec<&Measured> = windows.iter().filter(|w| w.segment == k).collect();
        let steps: usize = ws.iter().map(|w| w.steps).sum();
        let (start_m, end_m) = (step_at as f64 * nt * dx, (step_at + steps) as f64 * nt * dx);
        step_at += steps;
        let mean_force = weighted_by_steps(&ws, |w| w.power.mean_force_n);
        let load_error = (mean_force - load) / load;
        let grid_clear = ws.iter().all(|w| w.max_edge_force_n == 0.0);
        let solved = ws.iter().all(|w| w.unconverged_steps == 0);
        let (mpd_mm, rms_mm) = segment_texture(profile, start_m, end_m);
        out.push(RoadSegment {
            start_m,
            end_m,
            mpd_mm,
            rms_mm,
            rrc_texture: weighted_by_steps(&ws, rrc_of),
            rrc_texture_standard_error: standard_error(&ws.iter().map(|w| rrc_of(w)).collect::<Vec<_>>()),
            mean_contact_force_n: mean_force,
            load_error,
            converged: solved && grid_clear && load_error.abs() <= params.load_tolerance,
            grid_clear,
        });
    }
    // The plots' histories: the first measured window's, and the whole
    // run's force and offset, every k-th step of a long one.
    let every = run.hist.time_s.len().div_ceil(MAX_HISTORY_POINTS).max(1);
    let thin = |v: &[f64]| v.iter().step_by(every).copied().collect::<Vec<f64>>();
    let histories = RunHistories {
        time_s: thin(&run.hist.time_s),
        total_force_n: thin(&run.hist.total_force_n),
        offset_m: thin(&run.hist.offset_m),
        ..first.hist
    };
    run.hist = RunHistories::default();
    let measurement = Measurement {
        power: weighted(&all),
        smooth,
        rrc_texture_windows: all.iter().map(|w| rrc_of(w)).collect(),
        measured_steps: windows.iter().map(|w| w.steps).sum(),
        load_converged: out.iter().all(|s| s.load_error.abs() <= params.load_tolerance),
        converged: out.iter().all(|s| s.converged),
        max_edge_force_n: windows.iter().map(|w| w.max_edge_force_n).fold(0.0, f64::max),
        histories,
        node_histories: first.dumps,
        segments: out,
    };
    assembly::assemble(&run, road, params, measurement)
}
