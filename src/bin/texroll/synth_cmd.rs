//! `texroll synth`: synthetic profiles (a surface category built of chips, a
//! sine, or a random-phase surrogate of a measured profile) written as
//! two-column files the reader takes.

use std::path::PathBuf;

use clap::Args;
use texroll::texture::category::{synthesize, Category};
use texroll::texture::synth::{iso8608_gd_n0_m3, iso8608_unevenness, sine_profile, surrogate, to_csv};

#[derive(Args)]
pub struct SynthArgs {
    /// A surface category built of chippings: ISO, SMA, DAC, TLA, PAC, DPAC
    /// or DRESSING (docs/validation.md, "Synthesized surface categories").
    #[arg(long, conflicts_with_all = ["sine", "surrogate_of"])]
    category: Option<String>,
    /// A sine: WAVELENGTH_MM,AMPLITUDE_MM.
    #[arg(long, value_delimiter = ',', conflicts_with = "surrogate_of")]
    sine: Option<Vec<f64>>,
    /// A random-phase surrogate of this profile file (same spectrum).
    #[arg(long)]
    surrogate_of: Option<PathBuf>,
    /// Seed of a category's chips or of a surrogate's phases.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Length of a category or a sine, m (a sine is rounded down to whole periods).
    #[arg(long, default_value_t = 2.8)]
    length_m: f64,
    /// Sample spacing of a category or a sine, mm.
    #[arg(long, default_value_t = 0.2)]
    spacing_mm: f64,
    /// Add road unevenness of this ISO 8608 class (A, B, C or D) to the
    /// profile: metre-scale waves such as a real long profile carries.
    #[arg(long)]
    unevenness_class: Option<char>,
    /// Output file.
    #[arg(long)]
    out: PathBuf,
}

pub fn run(args: SynthArgs) -> Result<(), String> {
    let (mut profile, mut origin) = match (&args.category, &args.sine, &args.surrogate_of) {
        (Some(name), _, _) => {
            let category = Category::parse(name).map_err(|e| e.to_string())?;
            let recipe = category.recipe();
            let p = synthesize(&recipe, args.seed, args.length_m, args.spacing_mm / 1e3).map_err(|e| e.to_string())?;
            let origin = format!(
                "category {}, chips {}/{} mm, seed {} ({})",
                category.name(),
                recipe.chip_min_mm,
                recipe.chip_max_mm,
                args.seed,
                recipe.source
            );
            (p, origin)
        }
        (None, sine, surrogate_of) => sine_or_surrogate(&args, sine, surrogate_of)?,
    };
    if let Some(class) = args.unevenness_class {
        let gd = iso8608_gd_n0_m3(class).map_err(|e| e.to_string())?;
        let wave = iso8608_unevenness(gd, profile.len(), profile.spacing_m, args.seed);
        profile.heights_m.iter_mut().zip(&wave).for_each(|(z, w)| *z += w);
        origin += &format!(
            ", plus ISO 8608 class {} unevenness (Gd(n0) = {gd:e} m³, seed {})",
            class.to_ascii_uppercase(),
            args.seed
        );
    }
    std::fs::write(&args.out, to_csv(&profile, &origin)).map_err(|e| format!("{}: {e}", args.out.display()))
}

fn sine_or_surrogate(
    args: &SynthArgs,
    sine: &Option<Vec<f64>>,
    surrogate_of: &Option<PathBuf>,
) -> Result<(texroll::profile::Profile, String), String> {
    Ok(match (sine, surrogate_of) {
        (Some(s), None) if s.len() == 2 => (
            sine_profile(s[0] / 1e3, s[1] / 1e3, args.length_m, args.spacing_mm / 1e3).map_err(|e| e.to_string())?,
            format!("sine, wavelength {} mm, amplitude {} mm", s[0], s[1]),
        ),
        (None, Some(path)) => {
            let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let p = texroll::profile::read_profile(&bytes, &Default::default())
                .map_err(|e| format!("{}: {e}", path.display()))?;
            (
                surrogate(&p, args.seed),
                format!("random-phase surrogate of {}, seed {}", path.display(), args.seed),
            )
        }
        _ => {
            return Err(
                "give --category NAME, --sine WAVELENGTH_MM,AMPLITUDE_MM (two numbers) or --surrogate-of FILE".into(),
            )
        }
    })
}
