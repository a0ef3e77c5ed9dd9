//! `texroll rrc`: the rolling resistance of a profile.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;

use crate::operating::{BeltArgs, OperatingArgs};
use texroll::contact::ContactLaw;
use texroll::rolling::RunResult;
use texroll::tyre::tyre_for;
use texroll::{rolling_resistance, rolling_resistance_with, RrcRequest};

#[derive(Args)]
pub struct RrcArgs {
    file: PathBuf,
    #[command(flatten)]
    operating: OperatingArgs,
    #[command(flatten)]
    belt: BeltArgs,
    #[command(flatten)]
    road: crate::read_args::RoadArgs,
    #[command(flatten)]
    model: crate::model_args::ModelArgs,
    /// The seed's grid: the smooth-road patch and the margin only, without
    /// clearing the texture peaks (elements may enter the grid in contact;
    /// the run then reports grid_clear = false).
    #[arg(long)]
    seed_grid: bool,
    /// Use the seed's fifth-power contact law instead of the tabulated one.
    #[arg(long)]
    fifth_power: bool,
    /// Exit with status 0 even when the run did not converge (the result
    /// still says `converged: false` and why, in `failure`).
    #[arg(long)]
    allow_unconverged: bool,
    /// On an area scan: the tread's centre line in the scan's y, mm
    /// (default: the scan's centre).
    #[arg(long)]
    wheel_path_mm: Option<f64>,
    /// Write the segments of a long profile as CSV to this file.
    #[arg(long)]
    segments_csv: Option<PathBuf>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Write the full run (grid, F_init, modal data, per-node histories) as JSON.
    #[arg(long)]
    dump: Option<PathBuf>,
    /// Use modal data from this file (format texroll-modal-1, README) in
    /// place of the built-in tyre; --speed-kmh and --load-n must match it.
    #[arg(long)]
    modal: Option<PathBuf>,
}

pub fn run(args: RrcArgs) -> Result<(), String> {
    let bytes = std::fs::read(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let fail = |e: texroll::Error| format!("{}: {e}", args.file.display());
    let mut request = RrcRequest::default();
    args.road.apply(&mut request)?;
    request.tyre.operating_point = args.operating.point();
    args.belt.apply(&mut request.tyre)?;
    request.clear_texture_peaks = !args.seed_grid;
    if args.modal.is_some()
        && (args.model.get("columns-per-column").is_some_and(|v| v != 1.0) || args.model.get("max-lat-order").is_some())
    {
        return Err(
            "--columns-per-column and --max-lat-order refine the built-in tyre; a --modal file brings its own grid and modes"
                .into(),
        );
    }
    // A --modal file is its own tyre: the flags that build one would be carried and not run.
    let builds_a_tyre = ["columns", "max-circ-order", "texture-clearance-mm"]
        .iter()
        .find(|f| args.model.get(f).is_some())
        .map(|f| f.to_string())
        .or_else(|| args.belt.construction.values.first().map(|(p, _)| p.flag.to_string()))
        .or_else(|| args.belt.tyre_file.as_ref().map(|_| "tyre-file".to_string()));
    if let (Some(_), Some(flag)) = (&args.modal, builds_a_tyre) {
        return Err(format!(
            "--{flag} builds the tyre; a --modal file brings its own tyre, grid and modes"
        ));
    }
    if args.modal.is_some() && args.belt.belt_damping_ratio.is_some() {
        return Err(
            "--belt-damping-ratio damps the built-in belt's modes; a --modal file's modes carry their own damping"
                .into(),
        );
    }
    let mut request = args.model.apply(&request)?;
    let params = &mut request.run;
    if args.fifth_power {
        params.contact_law = ContactLaw::FifthPower;
    }
    params.keep_node_histories = args.dump.is_some();
    request.wheel_path_mm = args.wheel_path_mm;
    if texroll::report::is_area_scan(&bytes) {
        return run_area_scan(&args, &request, &bytes);
    }
    let started = Instant::now();
    let modal_model = match &args.modal {
        Some(path) => {
            let raw = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let file = texroll::tyre::fe::read_modal_file(&raw).map_err(|e| format!("{}: {e}", path.display()))?;
            let model =
                texroll::tyre::fe::model_from_file(&file, request.tyre.grid.nt, request.run.tread.stiffness_n_per_m)
                    .map_err(|e| format!("{}: {e}", path.display()))?;
            Some(model)
        }
        None => None,
    };
    let report = match &modal_model {
        Some(model) => rolling_resistance_with(&bytes, &request, model, &mut |_| true),
        None => rolling_resistance(&bytes, &request, &mut |_| true),
    }
    .map_err(fail)?;
    let (metrics, mut result) = (report.metrics, report.result);
    result.wall_time_s = started.elapsed().as_secs_f64();
    if let Some(path) = &args.dump {
        // The tyre of the run: the modal file's, or the one the pipeline
        // built for this profile (the same spec, hence the same model).
        let tyre = match modal_model {
            Some(m) => m,
            None => {
                let profile =
                    texroll::profile::read_profile(&bytes, &request.analysis.read).map_err(|e| fail(e.into()))?;
                // The grid the run used (a retry may have widened it).
                let mut spec = request.tyre_spec(&profile);
                spec.grid.texture_clearance_m = result.texture_clearance_m;
                tyre_for(&spec).map_err(fail)?
            }
        };
        let spec = tyre.spec.clone();
        let dump = serde_json::json!({
            "tyre": spec,
            "run": request.run,
            "grid": tyre.grid,
            "time_step_s": tyre.dt_s,
            "f_init_n": tyre.f_init_n,
            "belt_static_m": tyre.belt_static_m,
            "undeformed_height_m": tyre.undeformed_height_m,
            "instantaneous_compliance_m_per_n": tyre.belt.instantaneous_compliance(),
            "modes": tyre.belt.plate().map(|b| b.modes.iter().map(|m| serde_json::json!({
                "n": m.n, "q": m.q, "omega_static_rad_s": m.omega_static_rad_s,
                "omega_rotating_rad_s": m.omega_rotating_rad_s
            })).collect::<Vec<_>>()),
            "result": result,
        });
        std::fs::write(path, serde_json::to_vec(&dump).map_err(|e| e.to_string())?)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    if let Some(path) = &args.segments_csv {
        write_segments_csv(path, &result)?;
    }
    if args.json {
        let report = texroll::RrcReport { metrics, result };
        let value = report.to_json().map_err(|e| e.to_string())?;
        println!("{}", serde_json::to_string_pretty(&value).map_err(|e| e.to_string())?);
        exit_status(&args, &report.result)
    } else {
        print_result(&args.file, &result, metrics.rms_mm, metrics.mpd_mm);
        exit_status(&args, &result)
    }
}

/// A run that did not converge fails the command, unless allowed.
fn exit_status(args: &RrcArgs, result: &RunResult) -> Result<(), String> {
    match &result.failure {
        Some(why) if !args.allow_unconverged => Err(format!(
            "{}: the run did not converge, its RRC is no result: {why} (--allow-unconverged to exit 0)",
            args.file.display()
        )),
        _ => Ok(()),
    }
}

/// `texroll rrc` of an area scan: each tread column on its own strip.
fn run_area_scan(args: &RrcArgs, request: &RrcRequest, bytes: &[u8]) -> Result<(), String> {
    if args.modal.is_some() || args.dump.is_some() {
        return Err(format!(
            "{}: --modal and --dump take profiles; an area scan runs on the built-in tyre",
            args.file.display()
        ));
    }
    let started = Instant::now();
    let report = texroll::report::rolling_resistance_surface(bytes, request, &mut |_| true)
        .map_err(|e| format!("{}: {e}", args.file.display()))?;
    let mut result = report.result;
    result.wall_time_s = started.elapsed().as_secs_f64();
    if let Some(path) = &args.segments_csv {
        write_segments_csv(path, &result)?;
    }
    if args.json {
        let mut value = serde_json::to_value(&result).map_err(|e| e.to_string())?;
        if let Some(obj) = value.as_object_mut() {
            obj.insert(
                "metrics".into(),
                serde_json::to_value(&report.metrics).map_err(|e| e.to_string())?,
            );
            obj.insert(
                "wheel_path".into(),
                serde_json::to_value(&report.wheel_path).map_err(|e| e.to_string())?,
            );
        }
        println!("{}", serde_json::to_string_pretty(&value).map_err(|e| e.to_string())?);
    } else {
        print_result(
            &args.file,
            &result,
            report.metrics.rms_mm.mean.unwrap_or(f64::NAN),
            report.metrics.mpd_mm.mean,
        );
        println!(
            "  area scan: {} lines {:.2} mm apart; wheel path at y = {:.1} mm, lines per column {}",
            report.metrics.lines.len(),
            report.metrics.line_spacing_mm,
            report.wheel_path.centre_mm,
            report
                .wheel_path
                .columns
                .iter()
                .map(|c| c.lines.len().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    exit_status(args, &result)
}

/// The columns of the segment table and CSV.
const SEGMENT_HEADER: [&str; 9] = [
    "start_m",
    "end_m",
    "mpd_mm",
    "rms_mm",
    "rrc_texture",
    "rrc_texture_standard_error",
    "mean_contact_force_n",
    "load_error",
    "converged",
];

fn segment_row(s: &texroll::rolling::result::RoadSegment) -> Vec<String> {
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x}"));
    // A segment that did not converge has no RRC to report.
    let rrc = |v: Option<f64>| if s.converged { opt(v) } else { String::new() };
    vec![
        format!("{}", s.start_m),
        format!("{}", s.end_m),
        opt(s.mpd_mm),
        format!("{}", s.rms_mm),
        rrc(Some(s.rrc_texture)),
        rrc(s.rrc_texture_standard_error),
        format!("{}", s.mean_contact_force_n),
        format!("{}", s.load_error),
        s.converged.to_string(),
    ]
}

fn write_segments_csv(path: &std::path::Path, r: &RunResult) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut w = csv::Writer::from_writer(file);
    w.write_record(SEGMENT_HEADER).map_err(|e| e.to_string())?;
    for s in &r.segments {
        w.write_record(segment_row(s)).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

fn print_segments(r: &RunResult) {
    if r.segments.is_empty() {
        return;
    }
    println!();
    println!(
        "  along the road, {} segments (rolled once; RRC_texture above is their length-weighted mean):",
        r.segments.len()
    );
    println!("    start [m]  end [m]  MPD [mm]  RMS [mm]  RRC_texture  ± s.e.     load error  converged");
    for s in &r.segments {
        println!(
            "    {:>9.2}  {:>7.2}  {:>8}  {:>8.3}  {:>11}  {:>9}  {:>+9.2} %  {}",
            s.start_m,
            s.end_m,
            s.mpd_mm.map_or("—".into(), |v| format!("{v:.3}")),
            s.rms_mm,
            if s.converged {
                format!("{:.4e}", s.rrc_texture)
            } else {
                "—".into()
            },
            s.rrc_texture_standard_error
                .filter(|_| s.converged)
                .map_or("—".into(), |v| format!("{v:.1e}")),
            100.0 * s.load_error,
            s.converged
        );
    }
}

fn print_result(file: &std::path::Path, r: &RunResult, rms_mm: f64, mpd_mm: Option<f64>) {
    println!("texroll rrc — {}", file.display());
    println!(
        "  RMS {:.3} mm, MPD {} mm; {} km/h, {} N, δt = {:.4} ms (n_t = {}), {} contact nodes",
        rms_mm,
        mpd_mm.map_or("—".into(), |v| format!("{v:.3}")),
        r.speed_kmh,
        r.load_n,
        r.time_step_s * 1e3,
        r.nt,
        r.contact_nodes
    );
    println!();
    if r.failure.is_some() {
        println!("  NOT A RESULT: the run did not converge (below); the numbers are for diagnosis only");
    }
    println!("  RRC total    {:.5}", r.rrc_total);
    match r.rrc_texture_standard_error {
        Some(se) => println!(
            "  RRC texture  {:.5} ± {:.5}   (P_dis = {:.2} W; mean of {} windows ± its standard error)",
            r.rrc_texture,
            se,
            r.power_w,
            r.rrc_texture_windows.len()
        ),
        None => println!("  RRC texture  {:.5}   (P_dis = {:.2} W)", r.rrc_texture, r.power_w),
    }
    let source = if r.rrc_smooth_from_file {
        "the tyre file's rolling-resistance moment"
    } else {
        "parameter"
    };
    println!("  RRC smooth   {:.5}   ({source})", r.rrc_smooth);
    println!();
    println!(
        "  mean contact force {:.1} N ({:+.2} % of the load), {:.2} revolutions ({:.2} measured)",
        r.mean_contact_force_n,
        100.0 * (r.mean_contact_force_n - r.load_n) / r.load_n,
        r.revolutions,
        r.measured_revolutions
    );
    println!(
        "  solver: {} unconverged steps, max residual {:.2e} m, {:.2} Newton iterations per step; converged: {}",
        r.unconverged_steps, r.max_residual_m, r.mean_iterations, r.converged
    );
    let e = &r.energy;
    println!(
        "  belt: input {:.3} W = damping {:.3} W + stored {:.3} W ({:+.2} %); tread dampers {:.3} W (smooth road {:.3} W)",
        e.belt_input_w,
        e.belt_damping_w,
        e.belt_storage_change_w,
        100.0 * e.belt_relative_error,
        e.tread_damping_w,
        e.tread_smooth_road_w
    );
    if e.indentation_damping_w != 0.0 {
        println!(
            "  local indentation: {:.3} W (smooth road {:.3} W)",
            e.indentation_damping_w, e.indentation_smooth_road_w
        );
    }
    if e.road.input_w != 0.0 || e.indentation_damping_w != 0.0 {
        println!(
            "  power parts: belt {:.3} W + tread elements {:.3} W + local indentation {:.3} W + road {:.3} W = {:.3} W",
            e.belt_damping_w,
            e.tread_damping_w - e.tread_smooth_road_w,
            e.indentation_damping_w - e.indentation_smooth_road_w,
            r.road_power_w,
            r.power_w
        );
    }
    if e.road.input_w != 0.0 {
        println!(
            "  road: input {:.3} W = damping {:.3} W + carried out {:.3} W + stored {:.3} W ({:+.2e})",
            e.road.input_w, e.road.damping_w, e.road.exported_w, e.road.storage_change_w, e.road.relative_error
        );
        if e.road.relative_error.abs() > 1e-6 {
            println!(
                "  WARNING: the road's energy balance is off by more than 1e-6: its damping integral lost precision"
            );
        }
    }
    if let Some(c) = &r.road_continuum {
        println!(
            "  road under this run's force maps, local against a half-space of the plate's stiffness: mean deflection {:.4} against {:.4} mm ({:.2}×), texture-scale spread {:.4} against {:.4} mm ({:.2}×)",
            c.local_mean_m * 1e3,
            c.half_space_mean_m * 1e3,
            c.mean_ratio,
            c.local_spread_m * 1e3,
            c.half_space_spread_m * 1e3,
            c.spread_ratio
        );
    }
    println!(
        "  seed eq. 3.13 (Σ F ẋ1 at fixed nodes): {:.3} W",
        r.seed_fixed_node_power_w
    );
    if let Some(u) = &r.unevenness {
        println!(
            "  unevenness filter (λ > {} mm): removed RMS {:.3} mm, peak-to-valley {:.3} mm (RMS {:.3} → {:.3} mm)",
            u.cutoff_mm, u.removed_rms_mm, u.removed_peak_to_valley_mm, u.rms_before_mm, u.rms_after_mm
        );
    }
    print_segments(r);
    if let Some(why) = &r.failure {
        println!("  NOT CONVERGED: {why}");
    }
    println!("  wall time {:.2} s", r.wall_time_s);
}
