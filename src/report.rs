//! Stage 3: the report the user reads, shared by the CLI's `--json`, the
//! wasm façade and the page. Flat fields with units in their names, so that
//! the same object is a table row, a JSON answer and a test fixture.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::profile::{read_profile, Profile, ReadOptions, ReadReport};
use crate::rolling::{simulate, simulate_with_reference, Progress, RunParams, RunResult};
use crate::texture::unevenness::{remove_unevenness, UnevennessRemoved};
use crate::texture::{analyse_texture, Segment, TextureOptions};
use crate::tyre::{tyre_for, TyreModel, TyreSpec};

/// Everything the analysis of one file needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default)]
pub struct AnalysisRequest {
    pub read: ReadOptions,
    pub texture: TextureOptions,
    /// Points of the profile preview for plotting (min/max pairs per bucket);
    /// 0 for none.
    pub preview_points: usize,
}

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

/// Everything a rolling-resistance run of one file needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RrcRequest {
    /// How to read the file and which metrics to report with the RRC.
    pub analysis: AnalysisRequest,
    /// Tyre, operating point and grid. Its element length and column pitch
    /// are set from the tread (block length / elements per block, and the
    /// block width).
    pub tyre: TyreSpec,
    pub run: RunParams,
    /// Extend the contact grid until the undeformed tread clears the
    /// profile's highest peak (docs/model.md, "Grid margin"). Off, the grid is the
    /// smooth-road patch and `tyre.grid.contact_margin_m` only, as in the
    /// seed (margin 0).
    pub clear_texture_peaks: bool,
    /// Cut-off wavelength of the unevenness filter applied before the
    /// contact run, mm (`None`: off); default 500 mm, the upper end of
    /// megatexture (docs/model.md, "Unevenness").
    pub unevenness_cutoff_mm: Option<f64>,
    /// On an area scan, the tread's centre line in the scan's y, mm
    /// (`None`: the scan's centre; [`crate::rolling::wheel_path`]).
    pub wheel_path_mm: Option<f64>,
}

impl Default for RrcRequest {
    fn default() -> Self {
        RrcRequest {
            analysis: AnalysisRequest::default(),
            tyre: TyreSpec::default(),
            run: RunParams::default(),
            clear_texture_peaks: true,
            unevenness_cutoff_mm: Some(crate::texture::unevenness::DEFAULT_CUTOFF_MM),
            wheel_path_mm: None,
        }
    }
}

/// A profile as the contact run takes it, and what was filtered out of it.
pub type RoadTexture = (Profile, Option<UnevennessRemoved>);

// Higher peaks than the grid's largest clearance
// (`tyre::params::MAX_TEXTURE_CLEARANCE_M`) are caught by the run's edge
// check instead (`grid_clear`).
use crate::tyre::params::MAX_TEXTURE_CLEARANCE_M;

/// How far the road's mean plane is expected to rise above the smooth-road
/// plane under load control, m: on texture the elements are softer (partial
/// contact), so they must be indented further to carry the load. Measured
/// rises on the bundled samples are 0.7-1.6 mm; a run that needs more is
/// repeated once with the rise it measured (docs/model.md, "Grid margin").
pub const EXPECTED_RISE_M: f64 = 2e-3;

impl RrcRequest {
    /// The profile as the contact run takes it: refused if it cannot be
    /// road texture ([`crate::texture::plausible`]), its unevenness removed
    /// ([`crate::texture::unevenness`]) when the filter is on.
    pub fn road_texture(&self, profile: &Profile) -> Result<RoadTexture, Error> {
        // The reader's shortest profile, for profiles built in code too.
        let length_mm = profile.length_m() * 1e3;
        if profile.len() < 2 || length_mm < crate::profile::MIN_LENGTH_MM {
            return Err(crate::profile::ReadError::TooShort {
                length_mm,
                min_mm: crate::profile::MIN_LENGTH_MM,
            }
            .into());
        }
        if let Some(cutoff) = self.unevenness_cutoff_mm {
            crate::error::check_range("unevenness_cutoff_mm", cutoff, 100.0, 10_000.0)?;
        }
        crate::texture::plausible::check_for_contact(profile, self.unevenness_cutoff_mm.is_some())?;
        Ok(match self.unevenness_cutoff_mm {
            Some(cutoff) => {
                let (heights_m, removed) = remove_unevenness(&profile.heights_m, profile.spacing_m, cutoff);
                (
                    Profile {
                        heights_m,
                        ..profile.clone()
                    },
                    Some(removed),
                )
            }
            None => (profile.clone(), None),
        })
    }

    /// A finer lateral grid: every contact column split into
    /// `columns_per_column` (1, 2 or 4: columns of 20, 10 or 5 mm over the
    /// same 160 mm), the tread's elements narrowed with them
    /// ([`crate::contact::TreadParams::split_across`]). The tyre is then built for its grid
    /// rather than taken from the bundled asset. Call it once: it splits
    /// the request's columns as they stand.
    pub fn split_columns(&mut self, columns_per_column: usize) -> Result<(), Error> {
        if !matches!(columns_per_column, 1 | 2 | 4) {
            return Err(Error::parameter(
                "columns_per_column",
                columns_per_column,
                "must be 1, 2 or 4 (contact columns of 20, 10 or 5 mm)",
            ));
        }
        self.run.tread = self.run.tread.split_across(columns_per_column);
        self.tyre.grid.columns *= columns_per_column;
        Ok(())
    }

    /// The tyre spec of a run of this request on `profile`: the element
    /// length, column pitch and smooth-road tread stiffness from the tread,
    /// and the texture clearance from the profile's highest peak plus the
    /// expected rise of the road ([`EXPECTED_RISE_M`]).
    pub fn tyre_spec(&self, profile: &Profile) -> TyreSpec {
        self.tyre_spec_clearing(std::slice::from_ref(profile), EXPECTED_RISE_M)
    }

    /// The tyre spec whose grid clears the highest peak of all `profiles`
    /// plus `rise_m` (one tyre for a set of runs, as a band study's edits).
    pub fn tyre_spec_clearing(&self, profiles: &[Profile], rise_m: f64) -> TyreSpec {
        let mut spec = self.tyre.clone();
        spec.grid.element_length_m = self.run.tread.element_length_m();
        spec.grid.column_pitch_m = self.run.tread.block_width_m;
        // The smooth-road contact with the run's own tread (the default is
        // left implicit, so the bundled model still matches).
        let k = self.run.tread.stiffness_n_per_m;
        spec.tread_stiffness_n_per_m = (k != crate::tyre::DEFAULT_TREAD_STIFFNESS_N_PER_M).then_some(k);
        if self.clear_texture_peaks {
            let peak = profiles
                .iter()
                .map(crate::rolling::road::peak_above_mean_m)
                .fold(0.0, f64::max);
            let clearance = spec.grid.texture_clearance_m.max(peak + rise_m);
            spec.grid.texture_clearance_m = clearance.min(MAX_TEXTURE_CLEARANCE_M);
        }
        spec
    }
}

/// Runs of a set of profiles on one tyre model (all cores natively, one
/// after the other in wasm, with the caller's progress and cancel), each
/// with the given smooth-road tread reference (`None`: computed beside it);
/// see [`crate::rolling::simulate_with_reference`].
pub type RunOnTyre<'a> = dyn Fn(&[Profile], &TyreModel, Option<f64>) -> Vec<Result<RunResult, Error>> + 'a;

/// Runs `profiles` on a tyre whose grid clears all their peaks (README,
/// "Grid margin"). Runs whose texture still met the grid's edge are run
/// again, once, on a grid for the largest rise of the road they measured;
/// a run that fails that too keeps `grid_clear = false`. Grid-clear results
/// do not depend on the margin, so runs on the two grids compare.
///
/// Several profiles on one tyre share its smooth-road tread reference,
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
    if failed.is_empty() || !request.clear_texture_peaks {
        return Ok(results);
    }
    // The road rose further than expected: the largest measured rise, with
    // half a millimetre to spare.
    let rise = failed
        .iter()
        .filter_map(|&k| results[k].as_ref().ok())
        .map(|r| r.final_offset_m - tyre.deflection_m + 0.5e-3)
        .fold(EXPECTED_RISE_M + 1e-3, f64::max);
    let again: Vec<Profile> = failed.iter().map(|&k| profiles[k].clone()).collect();
    let wider = request.tyre_spec_clearing(&again, rise);
    if wider.grid.texture_clearance_m <= spec.grid.texture_clearance_m {
        return Ok(results);
    }
    let tyre = tyre_of(&wider)?;
    for (k, r) in failed.into_iter().zip(run_set(&again, &tyre)) {
        results[k] = r;
    }
    Ok(results)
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
) -> impl Fn(&[Profile], &TyreModel, Option<f64>) -> Vec<Result<RunResult, Error>> + 'a {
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

/// The texture metrics of one line of an area scan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineMetrics {
    /// Lateral position of the line, mm (the file's y).
    pub y_mm: f64,
    pub mpd_mm: Option<f64>,
    pub rms_mm: f64,
    pub rsk: Option<f64>,
    pub lma_db: Option<f64>,
    pub lme_db: Option<f64>,
}

/// Mean and sample standard deviation of a metric across lines (the
/// lines where it is defined), and their count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AcrossLines {
    pub mean: Option<f64>,
    pub stdev: Option<f64>,
    pub lines: usize,
}

impl AcrossLines {
    fn of(values: impl Iterator<Item = Option<f64>>) -> AcrossLines {
        let v: Vec<f64> = values.flatten().filter(|x| x.is_finite()).collect();
        let n = v.len();
        let mean = (n > 0).then(|| v.iter().sum::<f64>() / n as f64);
        let stdev = (n > 1).then(|| {
            let m = mean.unwrap_or(0.0);
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        });
        AcrossLines { mean, stdev, lines: n }
    }
}

/// The texture metrics of an area scan: the areal parameters of ISO
/// 25178-2, each line's 2D metrics and their mean and spread across lines
/// (ISO 13473-1 averages MPD over several profiles), and the texture
/// spectrum along the driving direction (averaged over lines, energetically)
/// and across it (averaged over the columns of points).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfaceMetricsReport {
    pub areal: crate::texture::areal::ArealParameters,
    pub mpd_mm: AcrossLines,
    pub rms_mm: AcrossLines,
    pub lma_db: AcrossLines,
    pub lme_db: AcrossLines,
    pub lines: Vec<LineMetrics>,
    pub spacing_mm: f64,
    pub line_spacing_mm: f64,
    pub length_m: f64,
    pub width_m: f64,
    pub spectrum_along: SpectrumArrays,
    pub spectrum_across: SpectrumArrays,
    pub read: crate::profile::surface::SurfaceReport,
    /// A coarser view of the height map for plotting (when the request asks
    /// for a preview): the mean of each cell of a grid of at most 600 × 120.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preview: Option<SurfacePreview>,
}

/// The height map of an area scan, averaged onto a coarser grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfacePreview {
    /// Cell centres along, m, and across, mm (the file's y).
    pub x_m: Vec<f64>,
    pub y_mm: Vec<f64>,
    /// Mean height of each cell, mm, one row per y.
    pub z_mm: Vec<Vec<f64>>,
}

/// The mean of each cell of a grid of at most `max_x` × `max_y` over the scan.
pub fn surface_preview(surface: &crate::profile::Surface, max_x: usize, max_y: usize) -> SurfacePreview {
    let (bx, by) = (surface.nx.div_ceil(max_x).max(1), surface.ny.div_ceil(max_y).max(1));
    let (cx, cy) = (surface.nx.div_ceil(bx), surface.ny.div_ceil(by));
    let z_mm = (0..cy)
        .map(|j| {
            (0..cx)
                .map(|i| {
                    let (mut sum, mut count) = (0.0, 0usize);
                    for y in j * by..((j + 1) * by).min(surface.ny) {
                        for x in i * bx..((i + 1) * bx).min(surface.nx) {
                            sum += surface.heights_m[y * surface.nx + x];
                            count += 1;
                        }
                    }
                    sum / count.max(1) as f64 * 1e3
                })
                .collect()
        })
        .collect();
    let centre = |k: usize, b: usize, n: usize| (k * b) as f64 + ((b.min(n - k * b)) as f64 - 1.0) / 2.0;
    SurfacePreview {
        x_m: (0..cx)
            .map(|i| centre(i, bx, surface.nx) * surface.spacing_x_m)
            .collect(),
        y_mm: (0..cy)
            .map(|j| (surface.y0_m + centre(j, by, surface.ny) * surface.spacing_y_m) * 1e3)
            .collect(),
        z_mm,
    }
}

/// The energetic mean of several spectra, band by band (bands missing from
/// a spectrum are left out of its mean).
fn mean_spectrum(spectra: &[crate::texture::Spectrum]) -> SpectrumArrays {
    let Some(first) = spectra.first() else {
        return SpectrumArrays {
            centre_wavelength_mm: Vec::new(),
            level_db: Vec::new(),
        };
    };
    let level_db = first
        .bands
        .iter()
        .enumerate()
        .map(|(k, _)| {
            let p: Vec<f64> = spectra
                .iter()
                .filter_map(|s| s.bands.get(k))
                .map(|b| 10f64.powf(b.level_db / 10.0))
                .collect();
            10.0 * (p.iter().sum::<f64>() / p.len().max(1) as f64).log10()
        })
        .collect();
    SpectrumArrays {
        centre_wavelength_mm: first.bands.iter().map(|b| b.centre_wavelength_mm).collect(),
        level_db,
    }
}

/// The texture metrics of a surface already read.
pub fn surface_metrics_report(
    surface: &crate::profile::Surface,
    request: &AnalysisRequest,
) -> Result<SurfaceMetricsReport, Error> {
    // The lines are independent: on all cores, the first bad line (in
    // order) reported as a sequential pass would, the rest not started.
    let rows: Vec<usize> = (0..surface.ny).collect();
    let analysed = crate::parallel::try_map_on_all_cores(&rows, |&iy| {
        let p = Profile::from_heights(surface.spacing_x_m, surface.line(iy).to_vec(), "line");
        let at = |e: Error| Error::Analysis(format!("{} {e}", scan_line_name(surface, iy)));
        crate::texture::plausible::check_texture(&p).map_err(at)?;
        analyse_texture(&p, &request.texture).map_err(at)
    })?;
    let mut lines = Vec::with_capacity(surface.ny);
    let mut spectra = Vec::with_capacity(surface.ny);
    for (iy, m) in analysed.into_iter().enumerate() {
        lines.push(LineMetrics {
            y_mm: (surface.y0_m + iy as f64 * surface.spacing_y_m) * 1e3,
            mpd_mm: m.mpd.mpd_mm,
            rms_mm: m.amplitude.map_or(0.0, |a| a.rms_mm),
            rsk: m.amplitude.map(|a| a.rsk),
            lma_db: m.spectrum.lma_db,
            lme_db: m.spectrum.lme_db,
        });
        spectra.push(m.spectrum);
    }
    let points: Vec<usize> = (0..surface.nx).collect();
    let across: Vec<crate::texture::Spectrum> = crate::parallel::map_on_all_cores(&points, |&ix| {
        let column: Vec<f64> = (0..surface.ny)
            .map(|iy| surface.heights_m[iy * surface.nx + ix])
            .collect();
        crate::texture::texture_spectrum(&column, surface.spacing_y_m)
    });
    Ok(SurfaceMetricsReport {
        areal: crate::texture::areal::areal_parameters(surface),
        mpd_mm: AcrossLines::of(lines.iter().map(|l| l.mpd_mm)),
        rms_mm: AcrossLines::of(lines.iter().map(|l| Some(l.rms_mm))),
        lma_db: AcrossLines::of(lines.iter().map(|l| l.lma_db)),
        lme_db: AcrossLines::of(lines.iter().map(|l| l.lme_db)),
        lines,
        spacing_mm: surface.spacing_x_m * 1e3,
        line_spacing_mm: surface.spacing_y_m * 1e3,
        length_m: surface.length_m(),
        width_m: surface.width_m(),
        spectrum_along: mean_spectrum(&spectra),
        spectrum_across: mean_spectrum(&across),
        read: surface.report.clone(),
        preview: (request.preview_points > 0).then(|| surface_preview(surface, 600, 120)),
    })
}

/// How an error names a line of an area scan: its number and its y.
fn scan_line_name(surface: &crate::profile::Surface, iy: usize) -> String {
    format!(
        "scan line {} (y = {:.2} mm):",
        iy + 1,
        (surface.y0_m + iy as f64 * surface.spacing_y_m) * 1e3
    )
}

/// Reads an area scan and computes its metrics (`texroll metrics` of a 3D file).
pub fn analyse_surface_file(bytes: &[u8], request: &AnalysisRequest) -> Result<SurfaceMetricsReport, Error> {
    let surface = crate::profile::read_surface(bytes, &request.read)?;
    surface_metrics_report(&surface, request)
}

/// Whether bytes hold an area scan (a point list x, y, z or a height
/// matrix) rather than a profile.
pub fn is_area_scan(bytes: &[u8]) -> bool {
    crate::profile::shape_of(bytes) != crate::profile::Shape::Line
}

/// The texture metrics and the rolling resistance of an area scan, and the
/// path the tyre took on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfaceRrcReport {
    pub metrics: SurfaceMetricsReport,
    pub result: RunResult,
    pub wheel_path: crate::rolling::wheel_path::WheelPath,
}

/// The rolling resistance of an area scan: each line checked as road
/// texture and its unevenness removed as a profile's, a tyre whose grid
/// clears the scan's peaks, each tread column on its own strip of the scan
/// along the wheel path ([`crate::rolling::wheel_path`]), and the run
/// ([`crate::rolling::simulate_road`]), once more on a wider grid if the
/// texture met the grid's edge (as [`run_clearing`]).
pub fn run_surface(
    surface: &crate::profile::Surface,
    request: &RrcRequest,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<(RunResult, crate::rolling::wheel_path::WheelPath), Error> {
    let dx = surface.spacing_x_m;
    let mut prepared = surface.clone();
    let mut removed = Vec::with_capacity(surface.ny);
    let rows: Vec<usize> = (0..surface.ny).collect();
    let roads = crate::parallel::try_map_on_all_cores(&rows, |&iy| {
        let line = Profile::from_heights(dx, surface.line(iy).to_vec(), "line");
        request
            .road_texture(&line)
            .map_err(|e| Error::Analysis(format!("{} {e}", scan_line_name(surface, iy))))
    })?;
    for (iy, (road_line, r)) in roads.into_iter().enumerate() {
        prepared.heights_m[iy * surface.nx..(iy + 1) * surface.nx].copy_from_slice(&road_line.heights_m);
        removed.push(r);
    }
    let lines: Vec<Profile> = (0..prepared.ny)
        .map(|iy| Profile::from_heights(dx, prepared.line(iy).to_vec(), "line"))
        .collect();
    let mut run_on = |spec: &TyreSpec| -> Result<(RunResult, crate::rolling::wheel_path::WheelPath, f64), Error> {
        let tyre = tyre_for(spec)?;
        let path = crate::rolling::wheel_path::wheel_path(
            &prepared,
            &tyre.grid.column_y_m,
            tyre.grid.column_pitch_m,
            request.wheel_path_mm.map(|mm| mm / 1e3),
        )?;
        let strips: Vec<Vec<&[f64]>> = path
            .columns
            .iter()
            .map(|c| c.lines.iter().map(|&l| prepared.line(l)).collect())
            .collect();
        let road = crate::rolling::Road::from_column_strips(&strips, dx, &request.run.tread, request.run.contact_law)?;
        let centre = path.columns.len() / 2;
        let centre_line = &lines[path.columns[centre].lines[0]];
        let mut result = crate::rolling::simulate_road(centre_line, road, &tyre, &request.run, None, &mut *progress)?;
        result.unevenness = removed[path.columns[centre].lines[0]].clone();
        Ok((result, path, tyre.deflection_m))
    };
    let spec = request.tyre_spec_clearing(&lines, EXPECTED_RISE_M);
    let (result, path, deflection) = run_on(&spec)?;
    if result.grid_clear || !request.clear_texture_peaks {
        return Ok((result, path));
    }
    let rise = (result.final_offset_m - deflection + 0.5e-3).max(EXPECTED_RISE_M + 1e-3);
    let wider = request.tyre_spec_clearing(&lines, rise);
    if wider.grid.texture_clearance_m <= spec.grid.texture_clearance_m {
        return Ok((result, path));
    }
    let (result, path, _) = run_on(&wider)?;
    Ok((result, path))
}

/// Reads an area scan, computes its metrics and its rolling resistance:
/// `texroll rrc` of a 3D file.
pub fn rolling_resistance_surface(
    bytes: &[u8],
    request: &RrcRequest,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<SurfaceRrcReport, Error> {
    let surface = crate::profile::read_surface(bytes, &request.analysis.read)?;
    let metrics = surface_metrics_report(&surface, &request.analysis)?;
    let (result, wheel_path) = run_surface(&surface, request, progress)?;
    Ok(SurfaceRrcReport {
        metrics,
        result,
        wheel_path,
    })
}

/// The line of an area scan nearest to `y_m` (the file's y) as a profile
/// file, and its y, m: the scan's 2D counterpart along a wheel path.
pub fn surface_line_file(surface: &crate::profile::Surface, y_m: f64) -> (String, f64) {
    let iy = (((y_m - surface.y0_m) / surface.spacing_y_m).round().max(0.0) as usize).min(surface.ny - 1);
    let y = surface.y0_m + iy as f64 * surface.spacing_y_m;
    let line = Profile::from_heights(surface.spacing_x_m, surface.line(iy).to_vec(), "scan line");
    let origin = format!("line {iy} of an area scan, at y = {:.3} mm", y * 1e3);
    (crate::texture::synth::to_csv(&line, &origin), y)
}

/// A road-surface FRF as `texroll road-fit` and the page take it: the fit
/// request, and the tyre whose patch gives the dissipation band.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct RoadFitPageRequest {
    pub fit: crate::pavement::RoadFitRequest,
    pub tyre: TyreSpec,
}

/// Reads and fits a road FRF ([`crate::pavement::analyse_frf`]) with the
/// band at the tyre's own smooth-road patch length, at its speed and load,
/// and the continuum check at its element and block lengths.
pub fn road_fit(bytes: &[u8], request: &RoadFitPageRequest) -> Result<crate::pavement::RoadFitReport, Error> {
    request.tyre.validate()?;
    let tyre = tyre_for(&request.tyre)?;
    let fit = crate::pavement::RoadFitRequest {
        patch_length_m: crate::tyre::footprint::footprint(&tyre).patch_length_mm * 1e-3,
        speed_kmh: request.tyre.operating_point.speed_kmh,
        element_length_m: tyre.grid.element_length_m,
        ..request.fit
    };
    crate::pavement::analyse_frf(bytes, &fit)
}
