//! The native command-line façade of texroll: parses arguments, calls the
//! core, prints a table or JSON. No computation lives here.

mod bands_cmd;
mod batch_cmd;
mod campaign_cmd;
mod lateral_cmd;
mod model_args;
mod operating;
mod read_args;
mod regress_cmd;
mod road_fit_cmd;
mod rrc_cmd;
mod savings_cmd;
mod sweep_cmd;
mod synth_cmd;
mod tyre_cmd;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use read_args::ReadArgs;
use texroll::profile::LengthUnit;
use texroll::texture::EnvelopeOptions;
use texroll::{analyse_file, AnalysisRequest, MetricsReport};

#[derive(Parser)]
#[command(
    name = "texroll",
    version,
    about = "Road texture metrics and texture rolling resistance"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Texture metrics of a profile file (ISO 13473-1, -2, -4).
    Metrics {
        file: PathBuf,
        #[command(flatten)]
        read: ReadArgs,
        /// Spike criterion constant α of ISO 13473-1:2019 §7.5.
        #[arg(long, default_value_t = 3.0)]
        spike_alpha: f64,
        /// Envelope the profile (von Meier et al.) before the metrics.
        #[arg(long)]
        envelope: bool,
        /// Curvature limit of the envelope, 1/m.
        #[arg(long, default_value_t = EnvelopeOptions::default().max_curvature_per_m)]
        envelope_curvature_per_m: f64,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Build the reduced tyre model: natural frequencies, contact grid,
    /// Green's functions; optionally write it as a binary asset.
    Tyre(tyre_cmd::TyreArgs),
    /// Rolling resistance of a profile: texture part from the contact
    /// model plus the smooth-road part.
    Rrc(Box<rrc_cmd::RrcArgs>),
    /// What choosing a surface in place of a reference saves: work at the
    /// wheel, fuel, CO2 and money for a road's traffic over its life.
    Savings(Box<savings_cmd::SavingsArgs>),
    /// Metrics and rolling resistance of many surfaces, one CSV row each.
    Batch(batch_cmd::BatchArgs),
    /// Band sensitivity: RRC_texture with each 1/3-octave band removed,
    /// alone, and raised or lowered by a few dB.
    Bands(bands_cmd::BandsArgs),
    /// Regression of RRC on a texture metric across a table of surfaces.
    Regress(regress_cmd::RegressArgs),
    /// RRC against speed and load, the tyre model rebuilt for each.
    Sweep(sweep_cmd::SweepArgs),
    /// Synthetic profiles: a sine, or a random-phase surrogate of a profile.
    Synth(synth_cmd::SynthArgs),
    /// How a texture varies across the tyre: height distribution, lateral
    /// correlation length and the spread of the tops, of transverse
    /// profiles or of an area scan's lines across.
    Lateral(lateral_cmd::LateralArgs),
    /// Fit a road surface's measured FRF (shaker and impedance head) to
    /// the report's one- or two-mass model, for `rrc --road`.
    RoadFit(road_fit_cmd::RoadFitArgs),
    /// A measurement campaign: a table of surfaces, their profiles and
    /// measured columns, computed and regressed as the report's chapter 7.
    Campaign(Box<campaign_cmd::CampaignArgs>),
    /// The parameter table: every model parameter's flag, request field,
    /// unit, range, default and source (docs/parameters.md is its
    /// `--markdown`).
    Params {
        /// Print docs/parameters.md.
        #[arg(long, conflicts_with = "json")]
        markdown: bool,
        /// Print the table as JSON.
        #[arg(long, conflicts_with = "js")]
        json: bool,
        /// Print www/parameters.js, the page's copy of the table.
        #[arg(long)]
        js: bool,
    },
}

fn unit_name(u: LengthUnit) -> &'static str {
    match u {
        LengthUnit::Mm => "mm",
        LengthUnit::M => "m",
        LengthUnit::Um => "µm",
    }
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |v| format!("{v:.digits$}"))
}

fn print_table(file: &std::path::Path, r: &MetricsReport) {
    println!("texroll metrics — {}", file.display());
    println!(
        "  read: {} ({} delimited{}), {} rows",
        r.read.format,
        r.read.delimiter,
        if r.read.decimal_comma { ", decimal comma" } else { "" },
        r.read.rows
    );
    println!(
        "  units: x in {} ({}), z in {} ({})",
        unit_name(r.read.x_units),
        r.read.x_units_source,
        unit_name(r.read.z_units),
        r.read.z_units_source
    );
    println!(
        "  grid: {} samples at {:.4} mm, {:.3} m; {} points interpolated ({} drop-outs, {} in gaps){}",
        r.samples,
        r.spacing_mm,
        r.length_m,
        r.interpolated_points,
        r.read.dropout_points,
        r.read.gap_points,
        if r.read.resampled { ", resampled" } else { "" }
    );
    if r.enveloped {
        println!("  profile enveloped before the metrics");
    }
    for note in &r.notes {
        println!("  note: {note}");
    }
    println!();
    println!(
        "  MPD   {:>9} mm   (±{} mm, {} of {} segments valid, spike α = {}, {} spike points)",
        fmt_opt(r.mpd_mm, 3),
        fmt_opt(r.mpd_stdev_mm, 3),
        r.valid_segments,
        r.total_segments,
        r.spike_alpha,
        r.spike_points
    );
    println!("  ETD   {:>9} mm", fmt_opt(r.etd_mm, 3));
    println!("  RMS   {:>9.3} mm", r.rms_mm);
    println!("  Ra    {:>9.3} mm", r.ra_mm);
    println!("  Rsk   {:>9}", fmt_opt(r.rsk, 3));
    println!("  Rku   {:>9}", fmt_opt(r.rku, 3));
    println!("  Lmi   {:>9} dB re 1 µm", fmt_opt(r.lmi_db, 1));
    println!("  Lma   {:>9} dB re 1 µm", fmt_opt(r.lma_db, 1));
    println!("  Lme   {:>9} dB re 1 µm", fmt_opt(r.lme_db, 1));
    println!();
    println!("  1/3-octave texture spectrum (ISO 13473-4):");
    for (l, d) in r.spectrum.centre_wavelength_mm.iter().zip(&r.spectrum.level_db) {
        println!("    {l:>7} mm  {d:>6.1} dB");
    }
}

fn print_surface_table(file: &std::path::Path, r: &texroll::report::SurfaceMetricsReport) {
    println!("texroll metrics — {} (area scan)", file.display());
    println!(
        "  read: {} ({} delimited{}), {} rows; x, y in {} ({}), z in {} ({})",
        r.read.format,
        r.read.delimiter,
        if r.read.decimal_comma { ", decimal comma" } else { "" },
        r.read.rows,
        unit_name(r.read.x_units),
        r.read.x_units_source,
        unit_name(r.read.z_units),
        r.read.z_units_source
    );
    println!(
        "  grid: {} lines {:.3} mm apart ({:.1} mm across), {:.4} mm along ({:.3} m); {} points interpolated, {} empty lines",
        r.lines.len(),
        r.line_spacing_mm,
        r.width_m * 1e3,
        r.spacing_mm,
        r.length_m,
        r.read.dropout_points,
        r.read.empty_lines
    );
    println!();
    let a = &r.areal;
    println!("  ISO 25178-2 (levelled by the least-squares plane):");
    println!(
        "    Sq {:.3} mm  Sa {:.3} mm  Ssk {}  Sku {}  Sp {:.3} mm  Sv {:.3} mm  Sz {:.3} mm",
        a.sq_mm,
        a.sa_mm,
        fmt_opt(a.ssk, 3),
        fmt_opt(a.sku, 3),
        a.sp_mm,
        a.sv_mm,
        a.sz_mm
    );
    println!();
    println!(
        "  across the {} lines (mean ± sample standard deviation):",
        r.lines.len()
    );
    for (name, unit, m, digits) in [
        ("MPD", "mm", &r.mpd_mm, 3),
        ("RMS", "mm", &r.rms_mm, 3),
        ("Lma", "dB", &r.lma_db, 1),
        ("Lme", "dB", &r.lme_db, 1),
    ] {
        println!(
            "    {name}  {} ± {} {unit}  ({} lines)",
            fmt_opt(m.mean, digits),
            fmt_opt(m.stdev, digits),
            m.lines
        );
    }
    println!();
    println!("  1/3-octave texture spectrum along (mean over lines) and across:");
    for (k, l) in r.spectrum_along.centre_wavelength_mm.iter().enumerate() {
        let across = r
            .spectrum_across
            .centre_wavelength_mm
            .iter()
            .position(|c| c == l)
            .map(|j| r.spectrum_across.level_db[j])
            .filter(|db| *db > -290.0); // the spectrum's floor: no texture there
        println!(
            "    {l:>7} mm  {:>6.1} dB  {:>6} dB",
            r.spectrum_along.level_db[k],
            fmt_opt(across, 1)
        );
    }
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Metrics {
            file,
            read,
            spike_alpha,
            envelope,
            envelope_curvature_per_m,
            json,
        } => {
            let bytes = std::fs::read(&file).map_err(|e| format!("{}: {e}", file.display()))?;
            let mut request = AnalysisRequest {
                read: read.options(),
                ..AnalysisRequest::default()
            };
            request.texture.mpd.spike_alpha = spike_alpha;
            request.texture.envelope = envelope.then_some(EnvelopeOptions {
                max_curvature_per_m: envelope_curvature_per_m,
            });
            if texroll::report::is_area_scan(&bytes) {
                let report = texroll::report::analyse_surface_file(&bytes, &request)
                    .map_err(|e| format!("{}: {e}", file.display()))?;
                if json {
                    println!("{}", serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?);
                } else {
                    print_surface_table(&file, &report);
                }
                return Ok(());
            }
            let report = analyse_file(&bytes, &request).map_err(|e| format!("{}: {e}", file.display()))?;
            if json {
                println!("{}", serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?);
            } else {
                print_table(&file, &report);
            }
            Ok(())
        }
        Command::Tyre(args) => tyre_cmd::run(args),
        Command::Rrc(args) => rrc_cmd::run(*args),
        Command::Savings(args) => savings_cmd::run(*args),
        Command::Batch(args) => batch_cmd::run(args),
        Command::Bands(args) => bands_cmd::run(args),
        Command::Regress(args) => regress_cmd::run(args),
        Command::Sweep(args) => sweep_cmd::run(args),
        Command::Synth(args) => synth_cmd::run(args),
        Command::Lateral(args) => lateral_cmd::run(args),
        Command::RoadFit(args) => road_fit_cmd::run(args),
        Command::Campaign(args) => campaign_cmd::run(*args),
        Command::Params { markdown, json, js } => {
            if js {
                print!("{}", texroll::request::javascript());
                Ok(())
            } else if json {
                let text = serde_json::to_string_pretty(texroll::request::PARAMETERS).map_err(|e| e.to_string());
                text.map(|t| println!("{t}"))
            } else if markdown {
                print!("{}", texroll::request::markdown());
                Ok(())
            } else {
                for p in texroll::request::PARAMETERS {
                    // A flexible road's rows have no flag: they come in road-fit's file.
                    let flag = if p.flag.is_empty() {
                        "(--road FIT.json)".to_string()
                    } else {
                        format!("--{}", p.flag)
                    };
                    println!("{flag:<28} {:<36} {}", p.field, p.flag_unit);
                }
                Ok(())
            }
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("texroll: {message}");
            ExitCode::FAILURE
        }
    }
}
