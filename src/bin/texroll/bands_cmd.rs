//! `texroll bands`: the band sensitivity of a profile's texture rolling
//! resistance, its simulations run on all cores.

use std::path::PathBuf;

use clap::Args;
use texroll::profile::Profile;
use texroll::rolling::{simulate, RunParams};
use texroll::stats::bands::{band_study, seed_spread, BandStudy};
use texroll::texture::synth::surrogate;
use texroll::tyre::{tyre_for, TyreSpec};

use crate::parallel::map_on_all_cores;

#[derive(Args)]
pub struct BandsArgs {
    file: PathBuf,
    /// Vehicle speed, km/h.
    #[arg(long, default_value_t = 80.0)]
    speed_kmh: f64,
    /// Level change of a band for its sensitivity, dB (±).
    #[arg(long, default_value_t = 3.0)]
    gain_db: f64,
    /// Also run the study on this many random-phase surrogates of the
    /// profile (seeds 1..N; same spectrum) and report the spread.
    #[arg(long, default_value_t = 0)]
    seeds: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: BandsArgs) -> Result<(), String> {
    let bytes = std::fs::read(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let fail = |e: texroll::Error| format!("{}: {e}", args.file.display());
    let profile = texroll::profile::read_profile(&bytes, &Default::default()).map_err(|e| fail(e.into()))?;
    let mut spec = TyreSpec::default();
    spec.operating_point.speed_kmh = args.speed_kmh;
    let tyre = tyre_for(&spec).map_err(fail)?;
    let params = RunParams::default();
    let started = std::time::Instant::now();
    let map = |profiles: &[Profile]| {
        map_on_all_cores(profiles, |p| {
            simulate(p, &tyre, &params, &mut |_| true).map(|r| r.rrc_texture)
        })
    };
    let study = band_study(&profile, args.gain_db, &map).map_err(fail)?;
    let surrogates: Vec<BandStudy> = (1..=args.seeds)
        .map(|seed| band_study(&surrogate(&profile, seed), args.gain_db, &map).map_err(fail))
        .collect::<Result<_, _>>()?;
    let spread = (!surrogates.is_empty())
        .then(|| seed_spread(&surrogates))
        .transpose()
        .map_err(fail)?;
    let secs = started.elapsed().as_secs_f64();
    if args.json {
        let mut v = serde_json::to_value(&study).map_err(|e| e.to_string())?;
        v["wall_time_s"] = serde_json::json!(secs);
        v["surrogate_spread"] = serde_json::to_value(&spread).map_err(|e| e.to_string())?;
        println!("{}", serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?);
    } else {
        print_study(&args.file, &study, secs);
        if let Some(s) = &spread {
            println!();
            println!(
                "  over {} random-phase surrogates (same spectrum): RRC_texture {:.3e} ± {:.1e}",
                s.studies, s.mean_rrc_texture, s.std_rrc_texture
            );
            println!("    band [mm]   mean dRRC/dB   ± std");
            for k in 0..s.centre_wavelength_mm.len() {
                println!(
                    "    {:>8}   {:>+12.3e}   {:.1e}",
                    s.centre_wavelength_mm[k], s.mean_d_rrc_per_db[k], s.std_d_rrc_per_db[k]
                );
            }
        }
    }
    Ok(())
}

fn print_study(file: &std::path::Path, s: &BandStudy, secs: f64) {
    println!("texroll bands — {}", file.display());
    println!(
        "  RRC_texture {:.4e}; {} runs in {:.1} s; sensitivity by ±{} dB",
        s.rrc_texture, s.runs, secs, s.gain_db
    );
    println!();
    println!("    band [mm]  L [dB]   removed     alone       dRRC/dB      ± noise");
    for b in &s.bands {
        println!(
            "    {:>8}  {:>6.1}   {:.3e}  {:.3e}  {:>+10.3e}  {:.1e}",
            b.centre_wavelength_mm,
            b.level_db,
            b.rrc_texture_removed,
            b.rrc_texture_alone,
            b.d_rrc_per_db,
            b.d_rrc_per_db_noise
        );
    }
    println!();
    for g in &s.groups {
        println!(
            "    {:<6} ({:.2}-{:.1} mm): removed {:.3e}, alone {:.3e}",
            g.range, g.lo_mm, g.hi_mm, g.rrc_texture_removed, g.rrc_texture_alone
        );
    }
}
