//! `texroll lateral`: how a texture varies across the tyre (src/texture/lateral.rs),
//! of transverse profiles (a line laser's pairs of lines) or of an area
//! scan's lines across.

use std::path::PathBuf;

use clap::Args;
use texroll::profile::transverse::read_transverse;
use texroll::texture::lateral::{lateral_stats, lateral_stats_below, LongWaves};

use crate::read_args::ReadArgs;

#[derive(Args)]
pub struct LateralArgs {
    /// Transverse profiles (pairs of lines: a timestamp and the positions,
    /// then the timestamp and the heights, mm), or an area scan.
    file: PathBuf,
    #[command(flatten)]
    read: ReadArgs,
    /// Width of the window a top is the highest point of, mm: about a
    /// stone's size finds one top per stone.
    #[arg(long, default_value_t = 10.0)]
    top_window_mm: f64,
    /// Take the waves longer than this across, mm, out of each line first
    /// (the zero-phase Butterworth of the unevenness filter): 50 keeps ISO
    /// 13473-1's macrotexture. 1-1000 mm; none by default.
    #[arg(long)]
    cutoff_mm: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: LateralArgs) -> Result<(), String> {
    let named = |e: String| format!("{}: {e}", args.file.display());
    if !(args.top_window_mm > 0.0 && args.top_window_mm <= 100.0) {
        return Err(format!(
            "--top-window-mm {}: must lie above 0 and at most 100 mm",
            args.top_window_mm
        ));
    }
    let bytes = std::fs::read(&args.file).map_err(|e| named(e.to_string()))?;
    let text = String::from_utf8_lossy(&bytes);
    let (what, spacing_m, lines) = match read_transverse(&text) {
        Ok(t) => ("transverse profiles", t.spacing_m, t.lines),
        Err(transverse) => {
            let s = texroll::profile::read_surface(&bytes, &args.read.options()).map_err(|e| {
                named(format!(
                    "neither transverse profiles ({transverse}) nor an area scan ({e})"
                ))
            })?;
            let across = (0..s.nx).map(|ix| s.across(ix)).collect();
            ("an area scan's lines across", s.spacing_y_m, across)
        }
    };
    if let Some(c) = args.cutoff_mm {
        if !(1.0..=1000.0).contains(&c) {
            return Err(format!("--cutoff-mm {c}: must lie within 1-1000 mm"));
        }
    }
    let window_m = args.top_window_mm / 1e3;
    let (stats, long_waves) = match args.cutoff_mm {
        None => (lateral_stats(&lines, spacing_m, window_m), None),
        Some(c) => match lateral_stats_below(&lines, spacing_m, window_m, c / 1e3) {
            Some((s, w)) => (Some(s), Some(w)),
            None => (None, None),
        },
    };
    let stats = stats.ok_or_else(|| named("no line of 3 points or more with texture".into()))?;
    if args.json {
        let mut v = serde_json::to_value(stats).map_err(|e| e.to_string())?;
        v["spacing_mm"] = (spacing_m * 1e3).into();
        v["of"] = what.into();
        if let Some(w) = long_waves {
            v["long_waves"] = serde_json::to_value(w).map_err(|e| e.to_string())?;
        }
        println!("{v}");
        return Ok(());
    }
    println!(
        "{}: {} {what}, {:.4} mm apart across",
        args.file.display(),
        stats.lines,
        spacing_m * 1e3
    );
    println!(
        "RMS {:.3} mm, skewness {:.2}, kurtosis {:.2}",
        stats.rms_mm, stats.skewness, stats.kurtosis
    );
    match stats.correlation_length_mm {
        Some(l) => println!("lateral correlation length (1/e) {l:.2} mm"),
        None => println!("lateral correlation length: above half the line"),
    }
    println!(
        "tops ({} mm windows): {}, their heights' spread {:.3} mm",
        args.top_window_mm, stats.tops, stats.tops_spread_mm
    );
    if let Some(w) = long_waves {
        print_long_waves(&w);
    }
    Ok(())
}

fn print_long_waves(w: &LongWaves) {
    println!(
        "taken out first: the waves longer than {} mm across, RMS {:.3} mm, {:.0} % of the variance",
        w.cutoff_mm,
        w.rms_mm,
        100.0 * w.variance_share
    );
    if let (Some(common), Some(kept)) = (w.common_shape_share, w.kept_common_shape_share) {
        println!(
            "  of which one shape common to every line: {:.0} % (of the waves kept: {:.0} %)",
            100.0 * common,
            100.0 * kept
        );
    }
}
