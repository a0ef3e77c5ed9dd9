//! Synthetic FRFs: a model's dynamic stiffness with complex noise, for the
//! fit's tests and the page's bundled example, which is generated, not
//! measured, and says so in its header.

use rustfft::num_complex::Complex64;

use super::frf::{write_stiffness_table, MeasuredFrf};
use super::model::PavementModel;

/// The bundled example's model: the report's two-mass chain with its rig
/// mass (14.5 g, section 4.4), a rubber mass and layer chosen to put the
/// peaks in the report's measured range, not a measured surface.
pub const EXAMPLE_MODEL: PavementModel = PavementModel {
    kind: super::model::ModelKind::TwoMass,
    m1_kg: 0.0145,
    m2_kg: 0.030,
    stiffness_n_per_m: 3.2e5,
    damping_ns_per_m: 30.0,
};

/// `n` log-spaced frequencies from `lo_hz` to `hi_hz`.
pub fn log_frequencies(n: usize, lo_hz: f64, hi_hz: f64) -> Vec<f64> {
    (0..n)
        .map(|i| lo_hz * (hi_hz / lo_hz).powf(i as f64 / (n - 1).max(1) as f64))
        .collect()
}

/// K of `model` at `f_hz`, each value times 1 + ε with ε complex, its
/// parts independent normal of deviation `relative` (Box-Muller on ChaCha8
/// from `seed`: the same numbers on every platform).
pub fn noisy_frf(model: &PavementModel, f_hz: &[f64], relative: f64, seed: u64) -> MeasuredFrf {
    let mut normal = crate::util::random::Normal::seeded(seed);
    let mut gauss = move || normal.sample();
    let k: Vec<Complex64> = f_hz
        .iter()
        .map(|&f| {
            let e = Complex64::new(1.0 + relative * gauss(), relative * gauss());
            model.measured_stiffness(std::f64::consts::TAU * f) * e
        })
        .collect();
    MeasuredFrf::from_stiffness(f_hz.to_vec(), &k)
}

/// The text of `www/samples/generated_rubberised_frf.csv` (`texroll synth
/// --road-frf`): [`EXAMPLE_MODEL`] at 161 log-spaced frequencies from 20 to
/// 3000 Hz with 5 % noise, seed 34.
pub fn example_frf_text() -> String {
    let m = EXAMPLE_MODEL;
    let header = format!(
        "# GENERATED example, not a measurement (texroll synth --road-frf): the two-mass model of the seed report\n\
         # (appendix C, fig. 16) with m1 = {} kg (head 4.8 + plate 7.7 + glue 2 g), m2 = {} kg, k = {:e} N/m, d = {} N s/m,\n\
         # 5 % complex noise (seed 34); meant for a 40 mm plate\n\
         # quantity: dynamic stiffness F/x, time dependence e^(i omega t)\n",
        m.m1_kg, m.m2_kg, m.stiffness_n_per_m, m.damping_ns_per_m
    );
    write_stiffness_table(&noisy_frf(&m, &log_frequencies(161, 20.0, 3000.0), 0.05, 34), &header)
}
