//! `texroll sweep`: RRC of a surface against speed and load, the tyre model
//! rebuilt for each operating point (the bundled one where it applies).

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use clap::Args;
use texroll::{rolling_resistance, RrcRequest};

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
    let out = Mutex::new(vec![None; points.len()]);
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..std::thread::available_parallelism().map_or(1, |n| n.get()) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= points.len() {
                    break;
                }
                let mut request = RrcRequest::default();
                request.tyre.operating_point.speed_kmh = points[k].0;
                request.tyre.operating_point.load_n = points[k].1;
                let r = rolling_resistance(&bytes, &request, &mut |_| true).map_err(|e| e.to_string());
                eprintln!("texroll sweep: {} km/h, {} N done", points[k].0, points[k].1);
                out.lock().expect("no worker panicked")[k] = Some(r);
            });
        }
    });
    let results: Vec<_> = out.into_inner().map_err(|e| e.to_string())?;
    let rows: Vec<serde_json::Value> = points
        .iter()
        .zip(results)
        .map(|(&(v, l), r)| match r.unwrap_or_else(|| Err("not run".into())) {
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
