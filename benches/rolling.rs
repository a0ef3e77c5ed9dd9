//! Benchmarks of the tyre and contact stages (`cargo bench --bench rolling`);
//! the figures are in the README.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use texroll::profile::Profile;
use texroll::rolling::{simulate, RunParams};
use texroll::tyre::{asset, build_tyre, TyreSpec};

/// A 2.8 m profile at 0.2 mm (the seed's measured length and spacing) with a
/// macrotexture of six sines, 3-50 mm, RMS about 0.6 mm: deterministic and
/// free of files.
fn profile_2_8m() -> Profile {
    let mut p = Profile::flat(2e-4, 2.8);
    let waves = [
        (0.050, 0.45e-3, 0.3),
        (0.025, 0.35e-3, 1.1),
        (0.0125, 0.3e-3, 2.0),
        (0.008, 0.2e-3, 0.7),
        (0.005, 0.12e-3, 2.9),
        (0.003, 0.06e-3, 1.7),
    ];
    for (i, z) in p.heights_m.iter_mut().enumerate() {
        let x = i as f64 * 2e-4;
        *z = waves
            .iter()
            .map(|(l, a, ph)| a * (std::f64::consts::TAU * x / l + ph).sin())
            .sum();
    }
    p
}

fn rolling(c: &mut Criterion) {
    let mut group = c.benchmark_group("tyre");
    group.sample_size(20);
    group.bench_function(
        "build the default tyre model (plate, smooth-road contact, 464 nodes)",
        |b| b.iter(|| build_tyre(black_box(&TyreSpec::default())).unwrap()),
    );
    group.bench_function("decode the bundled default tyre asset", |b| {
        b.iter(|| asset::decode(black_box(asset::DEFAULT_TYRE_ASSET)).unwrap())
    });
    group.finish();
    let tyre = asset::decode(asset::DEFAULT_TYRE_ASSET).unwrap();
    let profile = profile_2_8m();
    let mut group = c.benchmark_group("rolling");
    group.sample_size(10);
    group.bench_function("RRC of a 2.8 m profile at 80 km/h, n_t = 1 (default)", |b| {
        b.iter(|| simulate(black_box(&profile), &tyre, &RunParams::default(), &mut |_| true).unwrap())
    });
    group.finish();
}

criterion_group!(benches, rolling);
criterion_main!(benches);
