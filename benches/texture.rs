//! Benchmarks of the texture stage (`cargo bench --bench texture`); the
//! figures are in the README.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use texroll::profile::{read_profile, ReadOptions};
use texroll::texture::{mean_profile_depth, texture_spectrum, MpdOptions};
use texroll::{analyse_file, AnalysisRequest};

const CAPTIF: &[u8] = include_bytes!("../../shared/data/captif_slp_chipseal_station1.dat");

fn texture(c: &mut Criterion) {
    let profile = read_profile(CAPTIF, &ReadOptions::default()).unwrap();
    c.bench_function("read CAPTIF file (1.25 MB, 51k rows)", |b| {
        b.iter(|| read_profile(black_box(CAPTIF), &ReadOptions::default()).unwrap())
    });
    c.bench_function("MPD of 48k samples", |b| {
        b.iter(|| mean_profile_depth(black_box(&profile), &MpdOptions::default()).unwrap())
    });
    c.bench_function("1/3-octave spectrum of 48k samples", |b| {
        b.iter(|| texture_spectrum(black_box(&profile.heights_m), profile.spacing_m))
    });
    c.bench_function("texroll metrics end to end", |b| {
        b.iter(|| analyse_file(black_box(CAPTIF), &AnalysisRequest::default()).unwrap())
    });
}

criterion_group!(benches, texture);
criterion_main!(benches);
