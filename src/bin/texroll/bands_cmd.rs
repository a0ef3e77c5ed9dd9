//! `texroll bands`: the band sensitivity of a profile's texture rolling
//! resistance, its simulations run on all cores.

use std::path::PathBuf;

use clap::Args;

use crate::operating::{BeltArgs, OperatingArgs};
use texroll::profile::Profile;
use texroll::profile::Surface;
use texroll::rolling::simulate_with_reference;
use texroll::stats::bands::{
    band_study, band_study_surface, seed_spread, texture_rrc, texture_rrc_clearing, BandStudy,
};
use texroll::texture::category::{synthesize, Category};
use texroll::texture::synth::surrogate;
use texroll::tyre::TyreModel;
use texroll::RrcRequest;

use texroll::parallel::map_on_all_cores;

#[derive(Args)]
pub struct BandsArgs {
    /// The profile file or area scan (or give --category).
    #[arg(required_unless_present = "category")]
    file: Option<PathBuf>,
    /// Study a synthesized surface category instead of a file (seed 1;
    /// with --seeds N, also seeds 2..=N+1, each a new chip arrangement).
    #[arg(long, conflicts_with = "file")]
    category: Option<String>,
    #[command(flatten)]
    operating: OperatingArgs,
    #[command(flatten)]
    belt: BeltArgs,
    #[command(flatten)]
    road: crate::read_args::RoadArgs,
    #[command(flatten)]
    model: crate::model_args::ModelArgs,
    /// Level change of a band for its sensitivity, dB (±).
    #[arg(long, default_value_t = 3.0)]
    gain_db: f64,
    /// Also run the study on N more profiles and report the spread: for a
    /// file, random-phase surrogates (seeds 1..=N, same spectrum); for a
    /// category, new chip arrangements (seeds 2..=N+1).
    #[arg(long, default_value_t = 0)]
    seeds: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: BandsArgs) -> Result<(), String> {
    let mut request = RrcRequest::default();
    args.road.apply(&mut request)?;
    request.tyre.operating_point = args.operating.point();
    args.belt.apply(&mut request.tyre)?;
    let request = args.model.apply(&request)?;
    if let Some(file) = &args.file {
        let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
        if texroll::report::is_area_scan(&bytes) {
            return run_surface_study(&args, file, &bytes, &request);
        }
    }
    let (name, profile, others) = study_profiles(&args)?;
    let fail = |e: texroll::Error| format!("{name}: {e}");
    let started = std::time::Instant::now();
    let run_on = |profiles: &[Profile], tyre: &TyreModel, reference: Option<texroll::rolling::SmoothRoadLoss>| {
        map_on_all_cores(profiles, |p| {
            simulate_with_reference(p, tyre, &request.run, reference, &mut |_| true)
        })
    };
    let map = |profiles: &[Profile]| texture_rrc_clearing(&request, profiles, &run_on);
    let study = band_study(&profile, args.gain_db, &map).map_err(fail)?;
    let surrogates: Vec<BandStudy> = (1..=args.seeds)
        .map(|seed| band_study(&others(seed)?, args.gain_db, &map).map_err(fail))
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
        print_study(&name, &study, secs);
        if let Some(s) = &spread {
            println!();
            println!(
                "  over {} {}: RRC_texture {:.3e} ± {:.1e}",
                s.studies,
                if args.category.is_some() {
                    "other seeds of the category (new chip arrangements)"
                } else {
                    "random-phase surrogates (same spectrum)"
                },
                s.mean_rrc_texture,
                s.std_rrc_texture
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

/// The band study of an area scan: each band edited on every line, each
/// edited scan run with a road of its own under every column
/// ([`texroll::report::run_surface`]), all starting on one grid that clears
/// the peaks of every edited scan, so that the runs differ by their texture
/// alone (a run whose texture still meets the grid's edge is repeated on a
/// wider grid of its own).
fn run_surface_study(
    args: &BandsArgs,
    file: &std::path::Path,
    bytes: &[u8],
    request: &RrcRequest,
) -> Result<(), String> {
    let name = file.display().to_string();
    let fail = |e: texroll::Error| format!("{name}: {e}");
    if args.seeds > 0 {
        return Err(format!(
            "{name}: --seeds makes surrogates of profiles; an area scan has none"
        ));
    }
    let surface =
        texroll::profile::read_surface(bytes, &args.road.read.options()).map_err(|e| format!("{name}: {e}"))?;
    let started = std::time::Instant::now();
    let map = |surfaces: &[Surface]| -> Vec<Result<f64, texroll::Error>> {
        // The clearance of all edited scans, one line at a time (a grid's
        // clearance is its highest peak plus the rise, so the largest of the
        // lines' is all of theirs), without holding their lines at once.
        let mut shared = request.clone();
        for s in surfaces {
            for iy in 0..s.ny {
                let line = Profile::from_heights(s.spacing_x_m, s.line(iy).to_vec(), "line");
                let road = match request.road_texture(&line) {
                    Ok((road, _)) => road,
                    Err(e) => return surfaces.iter().map(|_| Err(e.clone())).collect(),
                };
                let clearance = request
                    .tyre_spec_clearing(std::slice::from_ref(&road), texroll::report::EXPECTED_RISE_M)
                    .grid
                    .texture_clearance_m;
                let grid = &mut shared.tyre.grid;
                grid.texture_clearance_m = grid.texture_clearance_m.max(clearance);
            }
        }
        map_on_all_cores(surfaces, |s| {
            texture_rrc(texroll::report::run_surface(s, &shared, &mut |_| true).map(|(r, _)| r))
        })
    };
    let study = band_study_surface(&surface, args.gain_db, &map).map_err(fail)?;
    let secs = started.elapsed().as_secs_f64();
    if args.json {
        let mut v = serde_json::to_value(&study).map_err(|e| e.to_string())?;
        v["wall_time_s"] = serde_json::json!(secs);
        println!("{}", serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?);
    } else {
        print_study(&format!("{name} (area scan, {} lines)", surface.ny), &study, secs);
    }
    Ok(())
}

/// The profile to study, its name, and how to make the `seed`-th other
/// profile of the spread (a surrogate of a file, another seed of a category).
type Others = Box<dyn Fn(u64) -> Result<Profile, String>>;

fn study_profiles(args: &BandsArgs) -> Result<(String, Profile, Others), String> {
    if let Some(name) = &args.category {
        let recipe = Category::parse(name).map_err(|e| e.to_string())?.recipe();
        let make = move |seed: u64| synthesize(&recipe, seed, 2.8, 2e-4).map_err(|e| e.to_string());
        let profile = make(1)?;
        return Ok((
            format!("{} (synthesized, seed 1)", recipe.category.name()),
            profile,
            Box::new(move |k| make(k + 1)),
        ));
    }
    let file = args.file.clone().ok_or("give a profile FILE or --category NAME")?;
    let bytes = std::fs::read(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    let profile = texroll::profile::read_profile(&bytes, &args.road.read.options())
        .map_err(|e| format!("{}: {e}", file.display()))?;
    let original = profile.clone();
    Ok((
        file.display().to_string(),
        profile,
        Box::new(move |seed| Ok(surrogate(&original, seed))),
    ))
}

fn print_study(name: &str, s: &BandStudy, secs: f64) {
    println!("texroll bands — {name}");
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
