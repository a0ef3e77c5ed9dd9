//! The run of a request: profiles on a tyre whose grid clears their peaks
//! (the retry on a wider grid written once), the tyre cache a study keeps,
//! and the report of one file.

use serde::{Deserialize, Serialize};

use super::metrics::{metrics_report, MetricsReport};
use super::request::{RoadTexture, RrcRequest, EXPECTED_RISE_M};
use crate::error::Error;
use crate::profile::{read_profile, Profile};
use crate::rolling::{simulate, simulate_with_reference, Progress, RunResult};
use crate::tyre::{tyre_for, TyreModel, TyreSpec};

/// Runs of a set of profiles on one tyre model (all cores natively, one
/// after the other in wasm, with the caller's progress and cancel), each
/// with the given smooth-road reference (`None`: computed beside it);
/// see [`crate::rolling::simulate_with_reference`].
pub type RunOnTyre<'a> =
    dyn Fn(&[Profile], &TyreModel, Option<crate::rolling::SmoothRoadLoss>) -> Vec<Result<RunResult, Error>> + 'a;

/// Runs `profiles` on a tyre whose grid clears all their peaks (README,
/// "Grid margin"). Runs whose texture still met the grid's edge are run
/// again, once, on a grid for the largest rise of the road they measured;
/// a run that fails that too keeps `grid_clear = false`. Grid-clear results
/// do not depend on the margin, so runs on the two grids compare.
///
/// Several profiles on one tyre share its smooth-road reference,
/// which depends on the tyre and the tread only: computed once here, not
/// beside each run. A single run keeps computing it beside itself (on the
/// second core natively).
pub fn run_clearing(
    request: &RrcRequest,
    profiles: &[Profile],
    run_on: &RunOnTyre,
) -> Result<Vec<Result<RunResult, Error>>, Error> {
    run_clearing_cached(request, profiles, run_on, None)
}

/// Tyre models kept between runs, keyed by their whole spec, so that a
/// caller running many profiles at one operating point (the Python
/// package's `Model`, a Spark task) builds each grid's tyre once. A model
/// is a function of its spec only ([`tyre_for`]), so a run on a kept model
/// is the run on a new one, to the bit. At most [`TyreCache::CAPACITY`]
/// models are kept (each holds its Green's functions), the oldest dropped
/// first.
#[derive(Debug, Default)]
pub struct TyreCache {
    models: std::sync::Mutex<std::collections::VecDeque<std::sync::Arc<TyreModel>>>,
    built: std::sync::atomic::AtomicUsize,
}

impl TyreCache {
    pub const CAPACITY: usize = 4;

    /// The model of `spec`: a kept one, or a new one built and kept.
    pub fn tyre(&self, spec: &TyreSpec) -> Result<std::sync::Arc<TyreModel>, Error> {
        // Models keep their spec resolved (a tyre file's tyre in it).
        let spec = &spec.resolved()?;
        let lock = || self.models.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if let Some(model) = lock().iter().find(|m| m.spec == *spec) {
            return Ok(model.clone());
        }
        let model = std::sync::Arc::new(tyre_for(spec)?);
        let mut models = lock();
        // Another thread may have built the same spec meanwhile: keep one.
        if let Some(kept) = models.iter().find(|m| m.spec == *spec) {
            return Ok(kept.clone());
        }
        self.built.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        if models.len() == Self::CAPACITY {
            models.pop_front();
        }
        models.push_back(model.clone());
        Ok(model)
    }

    /// How many models this cache has built and kept.
    pub fn built(&self) -> usize {
        self.built.load(std::sync::atomic::Ordering::Relaxed)
    }
}

/// [`run_clearing`] taking its tyres from `cache` (none: built afresh).
pub fn run_clearing_cached(
    request: &RrcRequest,
    profiles: &[Profile],
    run_on: &RunOnTyre,
    cache: Option<&TyreCache>,
) -> Result<Vec<Result<RunResult, Error>>, Error> {
    let prepared: Vec<Result<RoadTexture, Error>> = profiles.iter().map(|p| request.road_texture(p)).collect();
    let usable: Vec<usize> = (0..profiles.len()).filter(|&k| prepared[k].is_ok()).collect();
    let roads: Vec<Profile> = usable
        .iter()
        .filter_map(|&k| prepared[k].as_ref().ok().map(|(p, _)| p.clone()))
        .collect();
    let mut runs = if roads.is_empty() {
        Vec::new()
    } else {
        run_clearing_roads(request, &roads, run_on, cache)?
    }
    .into_iter();
    Ok(prepared
        .into_iter()
        .map(|prep| {
            let (_, removed) = prep?;
            let mut run = runs
                .next()
                .unwrap_or_else(|| Err(Error::Analysis("the run of this profile returned nothing".into())))?;
            run.unevenness = removed;
            Ok(run)
        })
        .collect())
}

/// [`run_clearing`] of profiles already prepared as road texture.
fn run_clearing_roads(
    request: &RrcRequest,
    profiles: &[Profile],
    run_on: &RunOnTyre,
    cache: Option<&TyreCache>,
) -> Result<Vec<Result<RunResult, Error>>, Error> {
    let tyre_of = |spec: &TyreSpec| match cache {
        Some(c) => c.tyre(spec),
        None => tyre_for(spec).map(std::sync::Arc::new),
    };
    let run_set = |ps: &[Profile], tyre: &TyreModel| -> Vec<Result<RunResult, Error>> {
        if ps.len() < 2 {
            return run_on(ps, tyre, None);
        }
        match crate::rolling::control::smooth_tread_dissipation_w(tyre, &request.run) {
            Ok(w) => run_on(ps, tyre, Some(w)),
            Err(e) => ps.iter().map(|_| Err(e.clone())).collect(),
        }
    };
    let spec = request.tyre_spec_clearing(profiles, EXPECTED_RISE_M);
    let tyre = tyre_of(&spec)?;
    let mut results = run_set(profiles, &tyre);
    let failed: Vec<usize> = (0..results.len())
        .filter(|&k| matches!(&results[k], Ok(r) if !r.grid_clear))
        .collect();
    if failed.is_empty() {
        return Ok(results);
    }
    let again: Vec<Profile> = failed.iter().map(|&k| profiles[k].clone()).collect();
    let edge_met = failed.iter().filter_map(|&k| results[k].as_ref().ok());
    let Some(wider) = request.wider_spec(&again, &spec, tyre.deflection_m, edge_met) else {
        return Ok(results);
    };
    let tyre = tyre_of(&wider)?;
    for (k, r) in failed.into_iter().zip(run_set(&again, &tyre)) {
        results[k] = r;
    }
    Ok(results)
}

/// A run of a list's profile, by its index in the list.
pub type IndexedRun = (usize, Result<RunResult, Error>);

/// The runs of `profiles[k]` for each `k` of `indices` only, on the tyre
/// and with the smooth-road reference that [`run_clearing`] of the whole
/// list gives them, so that a list split across workers (the page's pool)
/// runs each profile as the whole list would, to the bit. What this does
/// not do is the whole list's second pass: a run whose texture met the
/// grid's edge comes back as it is, and the caller runs the whole list
/// instead (its wider grid depends on every such run).
pub fn run_clearing_part(
    request: &RrcRequest,
    profiles: &[Profile],
    indices: &[usize],
    run_on: &RunOnTyre,
) -> Result<Vec<IndexedRun>, Error> {
    let prepared: Vec<Result<RoadTexture, Error>> = profiles.iter().map(|p| request.road_texture(p)).collect();
    let roads: Vec<Profile> = prepared
        .iter()
        .filter_map(|r| r.as_ref().ok().map(|(p, _)| p.clone()))
        .collect();
    if roads.is_empty() {
        // Every profile failed its preparation: each index gets its own error.
        let error_of = |k: usize| match &prepared[k] {
            Err(e) => e.clone(),
            Ok(_) => Error::Analysis("a prepared road was not kept".into()),
        };
        return Ok(indices.iter().map(|&k| (k, Err(error_of(k)))).collect());
    }
    let spec = request.tyre_spec_clearing(&roads, EXPECTED_RISE_M);
    let tyre = tyre_for(&spec)?;
    // As run_clearing_roads: a reference for the smooth road when the whole list has two or more.
    let reference = if roads.len() >= 2 {
        Some(crate::rolling::control::smooth_tread_dissipation_w(
            &tyre,
            &request.run,
        )?)
    } else {
        None
    };
    Ok(indices
        .iter()
        .map(|&k| {
            let run = prepared[k].clone().and_then(|(road, removed)| {
                let mut run = run_on(std::slice::from_ref(&road), &tyre, reference)
                    .pop()
                    .unwrap_or_else(|| Err(Error::Analysis("the run of this profile returned nothing".into())))?;
                run.unevenness = removed;
                Ok(run)
            });
            (k, run)
        })
        .collect())
}

/// The texture metrics and the rolling resistance of one file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RrcReport {
    pub metrics: MetricsReport,
    pub result: RunResult,
}

impl RrcReport {
    /// The JSON of `texroll rrc --json` (and of the Python package's
    /// `rrc`): the run's fields without the per-node histories of
    /// `--dump`, the metrics under `metrics`, and their headline keys
    /// (`mpd_mm`, `rms_mm`, `lma_db`, …) at the top level too.
    pub fn to_json(&self) -> Result<serde_json::Value, Error> {
        let json = |e: serde_json::Error| Error::Analysis(format!("internal error: {e}"));
        let mut value = serde_json::to_value(&self.result).map_err(json)?;
        let metrics = serde_json::to_value(&self.metrics).map_err(json)?;
        if let Some(obj) = value.as_object_mut() {
            obj.remove("node_histories");
            for key in [
                "mpd_mm", "etd_mm", "rms_mm", "ra_mm", "rsk", "rku", "lmi_db", "lma_db", "lme_db",
            ] {
                obj.insert(key.into(), metrics[key].clone());
            }
            obj.insert("metrics".into(), metrics);
        }
        Ok(value)
    }
}

/// Reads a profile file, computes its metrics, builds (or takes the bundled)
/// tyre model for the request's operating point and runs the contact
/// simulation: the whole of `texroll rrc` and of the page's computation.
/// `progress` is called now and then; returning false cancels.
pub fn rolling_resistance(
    bytes: &[u8],
    request: &RrcRequest,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RrcReport, Error> {
    let profile = read_profile(bytes, &request.analysis.read)?;
    let metrics = metrics_report(&profile, &request.analysis)?;
    let result = run_profile(&profile, request, progress)?;
    Ok(RrcReport { metrics, result })
}

/// The rolling-resistance run of one profile as the pipeline does it: on a
/// tyre whose grid clears the profile's peaks ([`run_clearing`]).
pub fn run_profile(
    profile: &Profile,
    request: &RrcRequest,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RunResult, Error> {
    run_profile_cached(profile, request, None, progress)
}

/// [`run_profile`] taking its tyre from `cache` (none: built afresh).
pub fn run_profile_cached(
    profile: &Profile,
    request: &RrcRequest,
    cache: Option<&TyreCache>,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RunResult, Error> {
    run_clearing_cached(
        request,
        std::slice::from_ref(profile),
        &one_after_another(request, progress),
        cache,
    )?
    .remove(0)
}

/// A [`RunOnTyre`] that runs the profiles one after the other on this
/// thread, all reporting to `progress`.
pub fn one_after_another<'a>(
    request: &'a RrcRequest,
    progress: &'a mut dyn FnMut(Progress) -> bool,
) -> impl Fn(&[Profile], &TyreModel, Option<crate::rolling::SmoothRoadLoss>) -> Vec<Result<RunResult, Error>> + 'a {
    let progress = std::cell::RefCell::new(progress);
    move |profiles, tyre, reference| {
        let mut progress = progress.borrow_mut();
        profiles
            .iter()
            .map(|p| simulate_with_reference(p, tyre, &request.run, reference, &mut **progress))
            .collect()
    }
}

/// [`rolling_resistance`] with a given tyre model (modal data from a file).
/// The request's speed and load must be the model's.
pub fn rolling_resistance_with(
    bytes: &[u8],
    request: &RrcRequest,
    tyre: &TyreModel,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<RrcReport, Error> {
    let (want, have) = (&request.tyre.operating_point, &tyre.spec.operating_point);
    if (want.speed_kmh - have.speed_kmh).abs() > 1e-9 || (want.load_n - have.load_n).abs() > 1e-9 {
        return Err(Error::parameter(
            "speed_kmh/load_n",
            format!("{} km/h, {} N", want.speed_kmh, want.load_n),
            format!(
                "the tyre model belongs to {} km/h and {} N; its Green's functions do not hold at another operating point",
                have.speed_kmh, have.load_n
            ),
        ));
    }
    let profile = read_profile(bytes, &request.analysis.read)?;
    let metrics = metrics_report(&profile, &request.analysis)?;
    let (road, removed) = request.road_texture(&profile)?;
    let mut result = simulate(&road, tyre, &request.run, progress)?;
    result.unevenness = removed;
    Ok(RrcReport { metrics, result })
}
