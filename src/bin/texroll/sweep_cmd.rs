//! `texroll sweep`: RRC of a surface against speed and load, the tyre model
//! rebuilt for each operating point (the bundled one where it applies).

use std::path::PathBuf;

use clap::Args;
use texroll::{rolling_resistance, RrcRequest};

use crate::parallel::map_on_all_cores;

#[derive(Args)]
pub struct SweepArgs {
    file: PathBuf,
    /// Speeds, km/h, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [20.0, 40.0, 60.0, 80.0, 100.0, 120.0])]
    speeds_kmh: Vec<f64>,
    /// Loads, N, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [4100.0])]
    loads_n: Vec<f64>,
    /// Print one JSON array instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: SweepArgs) -> Result<(), String> {
    let bytes = std::fs::read(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let points: Vec<(f64, f64)> = args
        .loads_n
        .iter()
        .flat_map(|&l| args.speeds_kmh.iter().map(move |&v| (v, l)))
        .collect();
    let results = map_on_all_cores(&points, |&(speed, load)| {
        let mut request = RrcRequest::default();
        request.tyre.operating_point.speed_kmh = speed;
        request.tyre.operating_point.load_n = load;
        let r = rolling_resistance(&bytes, &request, &mut |_| true).map_err(|e| e.to_string());
        eprintln!("texroll sweep: {speed} km/h, {load} N done");
        r
    });
    let rows: Vec<serde_json::Value> = points
        .iter()
        .zip(results)
        .map(|(&(v, l), r)| match r {
            Ok(rep) => serde_json::json!({
                "speed_kmh": v, "load_n": l, "rrc_total": rep.result.rrc_total,
                "rrc_texture": rep.result.rrc_texture, "power_w": rep.result.power_w,
                "converged": rep.result.converged, "time_step_s": rep.result.time_step_s,
            }),
            Err(e) => serde_json::json!({ "speed_kmh": v, "load_n": l, "error": e }),
        })
        .collect();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!("texroll sweep — {}", args.file.display());
    println!("   speed [km/h]  load [N]   RRC_texture   power [W]   converged");
    for r in &rows {
        match r.get("error") {
            Some(e) => println!("   {:>12}  {:>8}   error: {}", r["speed_kmh"], r["load_n"], e),
            None => println!(
                "   {:>12}  {:>8}   {:>11.4e}   {:>9.2}   {}",
                r["speed_kmh"],
                r["load_n"],
                r["rrc_texture"].as_f64().unwrap_or(f64::NAN),
                r["power_w"].as_f64().unwrap_or(f64::NAN),
                r["converged"]
            ),
        }
    }
    Ok(())
}
