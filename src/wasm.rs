//! The wasm-bindgen façade: JSON-shaped values in, JSON-shaped values out,
//! errors as plain messages. No computation lives here; every function is a
//! translation of one core call.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::report::{AnalysisRequest, RrcRequest};

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The browser's monotonic clock, ms (`performance.now()`, in a worker or a
/// window; `Date.now()` where neither has it).
fn now_ms() -> f64 {
    let global = js_sys::global();
    if let Some(p) = global
        .clone()
        .dyn_into::<web_sys::WorkerGlobalScope>()
        .ok()
        .and_then(|w| w.performance())
    {
        return p.now();
    }
    if let Some(p) = global.dyn_into::<web_sys::Window>().ok().and_then(|w| w.performance()) {
        return p.now();
    }
    js_sys::Date::now()
}

/// Input problems the reader recovered from, as console warnings: the page
/// shows the numbers, a developer's console says what was assumed.
fn warn_recovered(report: &crate::MetricsReport) {
    let r = &report.read;
    let mut warnings: Vec<String> = report.notes.clone();
    if r.interpolated_points() > 0 {
        warnings.push(format!(
            "{} of {} points interpolated ({} drop-outs, {} in gaps of the x column)",
            r.interpolated_points(),
            report.samples,
            r.dropout_points,
            r.gap_points
        ));
    }
    for (axis, source) in [("x", &r.x_units_source), ("z", &r.z_units_source)] {
        if source.starts_with("detected") || source.starts_with("as x") {
            warnings.push(format!("the {axis} unit was not named in the file: {source}"));
        }
    }
    for w in warnings {
        web_sys::console::warn_1(&JsValue::from_str(&format!("texroll: {w}")));
    }
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsValue::from_str(&format!("internal error: {e}")))
}

/// A request from JavaScript: its default when none is given, else the
/// value read, an error naming `what` when it cannot be.
fn from_js_or_default<T: serde::de::DeserializeOwned + Default>(value: JsValue, what: &str) -> Result<T, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(T::default());
    }
    serde_wasm_bindgen::from_value(value).map_err(|e| JsValue::from_str(&format!("{what}: {e}")))
}

fn rrc_request_from(request: JsValue) -> Result<RrcRequest, JsValue> {
    from_js_or_default(request, "request")
}

/// A run's progress passed to a JavaScript function, if one is given, which
/// may return false to cancel.
fn progress_reporter(progress: JsValue) -> impl FnMut(crate::rolling::Progress) -> bool {
    let callback = progress.dyn_into::<js_sys::Function>().ok();
    move |p: crate::rolling::Progress| match (&callback, to_js(&p)) {
        (Some(f), Ok(v)) => f
            .call1(&JsValue::NULL, &v)
            .map(|r| r.as_bool() != Some(false))
            .unwrap_or(true),
        _ => true,
    }
}

fn request_from(options: JsValue) -> Result<AnalysisRequest, JsValue> {
    from_js_or_default(options, "options")
}

/// Texture metrics of the bytes of a profile file or an area scan
/// (`texroll metrics`; an area scan's report has `areal`).
#[wasm_bindgen]
pub fn analyse(bytes: &[u8], options: JsValue) -> Result<JsValue, JsValue> {
    let request = request_from(options)?;
    let report = crate::report::analyse_any(bytes, &request).map_err(|e| JsValue::from_str(&e.to_string()))?;
    if let crate::report::FileMetrics::Line(r) = &report {
        warn_recovered(r);
    }
    to_js(&report)
}

/// Texture metrics and rolling resistance of a profile file or an area scan
/// (`texroll rrc`; an area scan's report has its `wheel_path`).
/// `progress`, if a function, is called with {revolutions, max_revolutions,
/// phase}; a `false` return cancels the run.
#[wasm_bindgen]
pub fn rrc(bytes: &[u8], request: JsValue, progress: JsValue) -> Result<JsValue, JsValue> {
    let request = rrc_request_from(request)?;
    let mut report_progress = progress_reporter(progress);
    let started = now_ms();
    let mut report = crate::report::rolling_resistance_any(bytes, &request, &mut report_progress)
        .map_err(|e| JsValue::from_str(&e.to_string()))?;
    report.result_mut().wall_time_s = (now_ms() - started) / 1e3;
    to_js(&report)
}

/// A road surface's measured FRF fitted, with its dissipation band at the
/// tyre's patch (`texroll road-fit`); `request` is {fit, tyre}.
#[wasm_bindgen]
pub fn road_fit(bytes: &[u8], request: JsValue) -> Result<JsValue, JsValue> {
    let request: crate::report::RoadFitPageRequest = from_js_or_default(request, "request")?;
    let report = crate::report::road_fit(bytes, &request).map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&report)
}

/// A measurement campaign (`texroll campaign`): the table's bytes, the
/// profile files dropped with it as an object {file name: Uint8Array}
/// (a row's profile cell is looked up by its file name), the request
/// {rrc, model, options}, and `progress(done, total)`, which may return
/// false to cancel.
#[wasm_bindgen]
pub fn campaign(table: &[u8], files: JsValue, request: JsValue, progress: JsValue) -> Result<JsValue, JsValue> {
    let request: crate::campaign::CampaignRequest = from_js_or_default(request, "request")?;
    let dropped = dropped_files(files);
    let load = |spec: &str| crate::campaign::dropped_file(&dropped, spec);
    let report = crate::campaign::run_campaign(table, &load, &request, &mut count_progress(progress))
        .map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&report)
}

/// Profiles dropped with a campaign table, {file name: Uint8Array}.
fn dropped_files(files: JsValue) -> Vec<(String, Vec<u8>)> {
    let mut dropped = Vec::new();
    if let Ok(object) = files.dyn_into::<js_sys::Object>() {
        for entry in js_sys::Object::entries(&object).iter() {
            let pair: js_sys::Array = entry.into();
            let name = pair.get(0).as_string().unwrap_or_default();
            dropped.push((name, js_sys::Uint8Array::new(&pair.get(1)).to_vec()));
        }
    }
    dropped
}

/// `progress(done, total)` of JavaScript as the core's callback; it may
/// return false to cancel.
fn count_progress(progress: JsValue) -> impl FnMut(usize, usize) -> bool {
    let callback = progress.dyn_into::<js_sys::Function>().ok();
    move |done: usize, total: usize| match &callback {
        Some(f) => f
            .call2(
                &JsValue::NULL,
                &JsValue::from(done as f64),
                &JsValue::from(total as f64),
            )
            .map(|r| r.as_bool() != Some(false))
            .unwrap_or(true),
        None => true,
    }
}

/// One part of a campaign's rows for a pool of workers (rows `shard`,
/// `shard + shards`, …), as [`campaign`] computes them: a list of [row,
/// {values, error}] for [`campaign_assemble`].
#[wasm_bindgen]
pub fn campaign_part(
    table: &[u8],
    files: JsValue,
    request: JsValue,
    shard: usize,
    shards: usize,
    progress: JsValue,
) -> Result<JsValue, JsValue> {
    let request: crate::campaign::CampaignRequest = from_js_or_default(request, "request")?;
    let dropped = dropped_files(files);
    let load = |spec: &str| crate::campaign::dropped_file(&dropped, spec);
    let rows = crate::campaign::compute_rows_part(table, &load, &request, shard, shards, &mut count_progress(progress))
        .map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&rows)
}

/// The campaign report from every part's rows ([`campaign_part`]).
#[wasm_bindgen]
pub fn campaign_assemble(table: &[u8], parts: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    let parts: Vec<(usize, crate::campaign::RowResult)> =
        serde_wasm_bindgen::from_value(parts).map_err(|e| JsValue::from_str(&format!("parts: {e}")))?;
    let options: crate::campaign::analysis::CampaignOptions = from_js_or_default(options, "options")?;
    let report =
        crate::campaign::assemble_parts(table, parts, &options).map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&report)
}

/// A campaign's analysis again on its columns, with other options
/// (`texroll campaign --x --y --control --correct-to --exclude`), without
/// computing its surfaces again: `input` is {names, categories, columns} as
/// the campaign report has them.
#[wasm_bindgen]
pub fn campaign_reanalyse(input: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    #[derive(serde::Deserialize)]
    struct Input {
        names: Vec<String>,
        categories: Vec<Option<String>>,
        columns: Vec<crate::campaign::table::Column>,
    }
    let i: Input = serde_wasm_bindgen::from_value(input).map_err(|e| JsValue::from_str(&format!("input: {e}")))?;
    let options: crate::campaign::analysis::CampaignOptions =
        serde_wasm_bindgen::from_value(options).map_err(|e| JsValue::from_str(&format!("options: {e}")))?;
    let analysis = crate::campaign::analysis::analyse_columns(&i.names, &i.categories, &i.columns, &options)
        .map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&analysis)
}

/// Whether the bytes hold an area scan (a point list x, y, z or a height
/// matrix) rather than a profile.
#[wasm_bindgen]
pub fn is_area_scan(bytes: &[u8]) -> bool {
    crate::report::is_area_scan(bytes)
}

/// The line of an area scan nearest to `y_mm` as the text of a profile
/// file: the scan's 2D counterpart, for the comparison.
#[wasm_bindgen]
pub fn surface_line(bytes: &[u8], options: JsValue, y_mm: f64) -> Result<String, JsValue> {
    let request = request_from(options)?;
    let surface = crate::profile::read_surface(bytes, &request.read).map_err(|e| JsValue::from_str(&e.to_string()))?;
    Ok(crate::report::surface_line_file(&surface, y_mm / 1e3).0)
}

/// The summary of the tyre model for an operating point (`texroll tyre`).
#[wasm_bindgen]
pub fn tyre_summary(spec: JsValue) -> Result<JsValue, JsValue> {
    let spec: crate::tyre::TyreSpec = from_js_or_default(spec, "tyre")?;
    let model = crate::tyre::tyre_for(&spec).map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&crate::tyre::summary::summarise(&model))
}

/// A study's run callback for the page: each profile run in turn, with
/// `progress({run, runs})` before each (a `false` return cancels). `runs`
/// is the number this worker runs, `done` counts them across calls.
fn page_run_on<'a>(
    request: &'a crate::RrcRequest,
    callback: &'a Option<js_sys::Function>,
    runs: usize,
    done: &'a std::cell::Cell<usize>,
) -> impl Fn(
    &[crate::profile::Profile],
    &crate::tyre::TyreModel,
    Option<crate::rolling::SmoothRoadLoss>,
) -> Vec<Result<crate::rolling::RunResult, crate::Error>>
       + 'a {
    move |profiles, tyre, reference| {
        let mut out = Vec::with_capacity(profiles.len());
        for p in profiles {
            done.set(done.get() + 1);
            if let Some(f) = callback {
                let info = js_sys::Object::new();
                let _ = js_sys::Reflect::set(&info, &"run".into(), &JsValue::from(done.get() as u32));
                let _ = js_sys::Reflect::set(&info, &"runs".into(), &JsValue::from(runs.max(done.get()) as u32));
                if f.call1(&JsValue::NULL, &info)
                    .map(|r| r.as_bool() == Some(false))
                    .unwrap_or(false)
                {
                    out.push(Err(crate::Error::Cancelled));
                    continue;
                }
            }
            out.push(crate::rolling::simulate_with_reference(
                p,
                tyre,
                &request.run,
                reference,
                &mut |_| true,
            ));
        }
        out
    }
}

/// The band sensitivity of a profile (`texroll bands`), one run after the
/// other; `progress`, if a function, gets {run, runs} and may return false
/// to cancel.
#[wasm_bindgen]
pub fn band_study(bytes: &[u8], request: JsValue, gain_db: f64, progress: JsValue) -> Result<JsValue, JsValue> {
    let request = rrc_request_from(request)?;
    let err = |e: crate::Error| JsValue::from_str(&e.to_string());
    let profile = crate::profile::read_profile(bytes, &request.analysis.read).map_err(|e| err(e.into()))?;
    let callback = progress.dyn_into::<js_sys::Function>().ok();
    let done = std::cell::Cell::new(0);
    let runs = std::cell::Cell::new(0);
    let map = |profiles: &[crate::profile::Profile]| {
        runs.set(profiles.len());
        let run_on = page_run_on(&request, &callback, runs.get(), &done);
        crate::stats::bands::texture_rrc_clearing(&request, profiles, &run_on)
    };
    let study = crate::stats::bands::band_study(&profile, gain_db, &map).map_err(err)?;
    to_js(&study)
}

/// Part `shard` of `shards` of a band study's runs (the page's pool runs
/// the parts side by side): {runs, values: [[k, RRC_texture], …]} for the
/// runs k ≡ shard (mod shards), each as the whole study runs it, or
/// {runs, values: null} when a run's texture met the grid's edge (the
/// study then needs its wider-grid pass: run it whole with `band_study`).
#[wasm_bindgen]
pub fn band_study_part(
    bytes: &[u8],
    request: JsValue,
    gain_db: f64,
    shard: usize,
    shards: usize,
    progress: JsValue,
) -> Result<JsValue, JsValue> {
    let request = rrc_request_from(request)?;
    let err = |e: crate::Error| JsValue::from_str(&e.to_string());
    if shards == 0 || shard >= shards {
        return Err(JsValue::from_str(&format!(
            "shard {shard} of {shards}: the shard must be below the number of shards"
        )));
    }
    let profile = crate::profile::read_profile(bytes, &request.analysis.read).map_err(|e| err(e.into()))?;
    let callback = progress.dyn_into::<js_sys::Function>().ok();
    let done = std::cell::Cell::new(0);
    let part = std::cell::RefCell::new(None);
    let total = std::cell::Cell::new(0);
    let map = |jobs: &[crate::profile::Profile]| -> Vec<Result<f64, crate::Error>> {
        total.set(jobs.len());
        let indices: Vec<usize> = (shard..jobs.len()).step_by(shards).collect();
        let run_on = page_run_on(&request, &callback, indices.len(), &done);
        let result = crate::stats::bands::texture_rrc_part(&request, jobs, &indices, &run_on);
        let failed = result.as_ref().err().cloned();
        *part.borrow_mut() = Some(result);
        // The study is put together from every part (band_study_assemble): here it only gives the jobs.
        jobs.iter().map(|_| failed.clone().map_or(Ok(0.0), Err)).collect()
    };
    crate::stats::bands::band_study(&profile, gain_db, &map).map_err(err)?;
    let values = part
        .into_inner()
        .ok_or_else(|| JsValue::from_str("the study made no runs"))?
        .map_err(err)?;
    #[derive(serde::Serialize)]
    struct Part {
        runs: usize,
        values: Option<Vec<(usize, f64)>>,
    }
    to_js(&Part {
        runs: total.get(),
        values,
    })
}

/// The band study put together from the RRC_texture of each of its runs
/// (`values`, in the study's order: the parts of `band_study_part`).
#[wasm_bindgen]
pub fn band_study_assemble(bytes: &[u8], request: JsValue, gain_db: f64, values: &[f64]) -> Result<JsValue, JsValue> {
    let request = rrc_request_from(request)?;
    let err = |e: crate::Error| JsValue::from_str(&e.to_string());
    let profile = crate::profile::read_profile(bytes, &request.analysis.read).map_err(|e| err(e.into()))?;
    let study = crate::stats::bands::band_study_from_runs(&profile, gain_db, values).map_err(err)?;
    to_js(&study)
}

/// Inter-correlation of the band levels of several metric reports (the
/// comparison's surfaces).
#[wasm_bindgen]
pub fn band_correlation(reports: JsValue) -> Result<JsValue, JsValue> {
    let reports: Vec<crate::MetricsReport> =
        serde_wasm_bindgen::from_value(reports).map_err(|e| JsValue::from_str(&format!("reports: {e}")))?;
    let refs: Vec<&crate::MetricsReport> = reports.iter().collect();
    to_js(&crate::stats::table::band_correlation(&refs))
}

/// What choosing a surface in place of a reference saves
/// (`crate::savings`), from a savings request, as `texroll savings --json`
/// gives it under "savings".
#[wasm_bindgen]
pub fn savings(request: JsValue) -> Result<JsValue, JsValue> {
    let request: crate::savings::SavingsRequest =
        serde_wasm_bindgen::from_value(request).map_err(|e| JsValue::from_str(&format!("savings request: {e}")))?;
    to_js(&crate::savings::savings(&request).map_err(|e| JsValue::from_str(&e.to_string()))?)
}

/// Least-squares line through (x, y) with R² and the t of the slope.
#[wasm_bindgen]
pub fn linear_fit(x: &[f64], y: &[f64]) -> Result<JsValue, JsValue> {
    let fit = crate::stats::linear_fit(x, y).map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&fit)
}

/// A synthesized surface category as the text of a profile file
/// (`texroll synth --category`), for the page's one-click choices.
#[wasm_bindgen]
pub fn synth_category(name: &str, seed: u32, length_m: f64, spacing_mm: f64) -> Result<String, JsValue> {
    let category = crate::texture::category::Category::parse(name).map_err(|e| JsValue::from_str(&e.to_string()))?;
    crate::texture::category::category_file(category, u64::from(seed), length_m, spacing_mm / 1e3)
        .map_err(|e| JsValue::from_str(&e.to_string()))
}

/// The crate version, shown in the page footer.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
