//! The local indentation's loss law (issue 29): the tread compound in the
//! contact spring by Lee and Radok's correspondence
//! (src/contact/indentation_law/lee_radok.rs), against the loss per cycle
//! of a linear viscoelastic solid in closed form, an exact energy identity
//! of its step, and invariants of the rolling tyre.

use std::f64::consts::{PI, TAU};

use texroll::contact::indentation_law::{IndentationLaw, LeeRadok};
use texroll::contact::viscoelastic::KelvinChain;
use texroll::contact::{ElementLaw, IndentationLoss, TreadParams};
use texroll::profile::Profile;
use texroll::rolling::{simulate, RunParams, RunResult};
use texroll::tyre::tyre_for;

/// A linear contact spring of 20 kN/m (a flat element's law under the
/// seed's rubber) reaching 5 mm.
const K_N_PER_M: f64 = 2e4;

/// The work `law` books for a force history held over steps (each element's
/// passage work, [`IndentationLaw::leaving_j`]), step by step, J, on `spring`.
fn work_per_step(law: &LeeRadok, spring: &ElementLaw, force_n: &[f64]) -> Vec<f64> {
    let mut state = vec![0.0; law.state_len()];
    force_n
        .iter()
        .map(|&f| {
            let before = law.leaving_j(&state);
            assert_eq!(law.step_j(&mut state, f, spring), 0.0);
            law.leaving_j(&state) - before
        })
        .collect()
}

/// F₀ + F₁ sin ωt at the ends of `steps` steps of `dt_s`.
fn harmonic(omega: f64, dt_s: f64, steps: usize) -> Vec<f64> {
    (1..=steps)
        .map(|n| 10.0 + 4.0 * (omega * n as f64 * dt_s).sin())
        .collect()
}

/// A passage: a half-sine pulse of `peak_n` over 6 ms, then 80 ms unloaded,
/// at steps of `dt_s`.
fn passage(peak_n: f64, dt_s: f64) -> Vec<f64> {
    let (pulse, rest) = (6e-3, 80e-3);
    let steps = ((pulse + rest) / dt_s).round() as usize;
    (1..=steps)
        .map(|n| {
            let t = n as f64 * dt_s;
            if t < pulse {
                peak_n * (PI * t / pulse).sin()
            } else {
                0.0
            }
        })
        .collect()
}

#[test]
fn the_work_per_cycle_is_the_linear_solids_loss_in_closed_form() {
    // A force amplitude F₁ at ω on a linear viscoelastic solid of complex
    // compliance J*/k loses π F₁² (−Im J*)/k per cycle (Tschoegl 1989,
    // ch. 5): in the periodic state the work per cycle is that loss.
    let dt = 2e-6;
    let spring = ElementLaw::linear(K_N_PER_M, 5e-3);
    for eta in [0.1, 0.3] {
        let chain = KelvinChain::constant_loss(1.0, eta);
        let law = LeeRadok::of_chain(&chain, dt);
        for hz in [100.0, 1000.0] {
            let omega = TAU * hz;
            // The last cycle: the units' transients e^{−t/τ} have died
            // (τ ≤ 16 ms, 0.3 s of cycles).
            let cycles = (0.3 * hz) as usize;
            let per_cycle = (TAU / omega / dt).round() as usize;
            let work = work_per_step(&law, &spring, &harmonic(omega, dt, cycles * per_cycle));
            let last: f64 = work[work.len() - per_cycle..].iter().sum();
            let (_, im) = chain.complex_compliance(omega);
            let expected = PI * 4.0f64.powi(2) * (-im) / K_N_PER_M;
            assert!(
                (last / expected - 1.0).abs() < 2e-4,
                "η = {eta}, {hz} Hz: {last} J per cycle vs {expected} J"
            );
        }
    }
}

#[test]
fn on_a_linear_law_a_passages_work_is_the_chains_dashpot_dissipation() {
    // The booked loss is the net work over the passage; on a linear law the
    // chain's dashpots dissipate (xᵢ − jᵢF)²(1 − eᵢ²)/(2jᵢ) a step in closed
    // form, independently of any work: the two agree, with what the units
    // still hold at the end (the instantaneous spring is unloaded).
    let dt = 1e-5;
    let chain = KelvinChain::constant_loss(1.0, 0.2);
    let law = LeeRadok::of_chain(&chain, dt);
    let forces = passage(12.0, dt);
    let work: f64 = work_per_step(&law, &ElementLaw::linear(K_N_PER_M, 5e-3), &forces)
        .iter()
        .sum();
    let step = chain.step(dt);
    let mut creep = vec![0.0; step.units()];
    let mut dissipated = 0.0;
    for &f in &forces {
        dissipated += step.dissipation_j(&creep, f) / K_N_PER_M;
        step.advance(&mut creep, f);
    }
    let held = step.stored_j(&creep) / K_N_PER_M;
    assert!(
        ((work - dissipated - held) / work).abs() < 1e-10,
        "work {work} J, dissipated {dissipated} J, held {held} J"
    );
    assert!(
        held < 0.05 * work,
        "the passage ends nearly at rest: {held} J of {work} J"
    );
}

#[test]
fn on_the_chip_seals_own_laws_a_passages_loss_is_positive_and_converges_with_the_step() {
    // The tabulated laws are nonlinear (their bearing area grows with the
    // indentation): no closed form, but a passage from rest to rest must
    // lose energy, and the held-force work must converge as δt shrinks.
    let profile = texroll::profile::read_profile(
        include_bytes!("../www/samples/captif_chipseal_station1.dat"),
        &Default::default(),
    )
    .unwrap();
    let tread = TreadParams::default();
    let road = texroll::rolling::Road::from_profile(&profile, &tread, Default::default()).unwrap();
    let loss = |law: &ElementLaw, dt: f64| -> f64 {
        work_per_step(&LeeRadok::constant_loss(0.2, dt), law, &passage(10.0, dt))
            .iter()
            .sum()
    };
    for element in (0..road.elements()).step_by(road.elements() / 12) {
        let law = road.law(element, 0);
        let (coarse, fine, finer) = (loss(law, 1e-4), loss(law, 5e-5), loss(law, 2.5e-5));
        assert!(finer > 0.0, "element {element}: a passage gained {finer} J");
        assert!(
            (finer - fine).abs() < 0.6 * (fine - coarse).abs() + 1e-6 * finer,
            "element {element}: {coarse}, {fine}, {finer} J"
        );
        assert!(
            (fine - finer).abs() < 0.02 * finer,
            "element {element}: {fine} vs {finer} J"
        );
    }
}

#[test]
fn a_released_dent_recovers_by_creep_and_a_stone_touches_it_only_beyond_its_depth() {
    // After a held load the units hold creep; with the load gone the dent
    // the rubber has not recovered is f⁻¹(β) deep, and the contact force is
    // zero until the stone passes it (Lee and Radok's pseudo-force).
    let dt = 1e-5;
    let law = LeeRadok::constant_loss(0.2, dt);
    let spring = ElementLaw::linear(K_N_PER_M, 5e-3);
    let mut state = vec![0.0; law.state_len()];
    for _ in 0..200 {
        law.step_j(&mut state, 10.0, &spring);
    }
    let map = law.map(&state);
    assert!(map.offset_n > 0.0);
    let dent_m = map.offset_n / K_N_PER_M;
    let below = map.force_and_slope(spring.force_and_slope(0.9 * dent_m));
    let beyond = map.force_and_slope(spring.force_and_slope(1.1 * dent_m));
    assert_eq!(below, (0.0, 0.0));
    let elastic = spring.force_and_slope(1.1 * dent_m);
    assert!(beyond.0 > 0.0 && beyond.1 > 0.0);
    assert!((beyond.0 - (elastic.0 - map.offset_n) * map.gain).abs() < 1e-12 * beyond.0);
    assert_eq!(beyond.1, elastic.1 * map.gain);
    // Unloaded, the dent shrinks step by step.
    let mut depth = dent_m;
    for _ in 0..50 {
        law.step_j(&mut state, 0.0, &spring);
        let now = law.map(&state).offset_n / K_N_PER_M;
        assert!(now < depth);
        depth = now;
    }
}

fn slick(indentation: IndentationLoss) -> RunParams {
    RunParams {
        tread: TreadParams {
            void_elements: 0,
            indentation,
            ..Default::default()
        },
        ..Default::default()
    }
}

fn run_on(profile: &Profile, params: &RunParams) -> RunResult {
    let tyre = tyre_for(&texroll::RrcRequest::default().tyre_spec(profile)).unwrap();
    let r = simulate(profile, &tyre, params, &mut |_| true).unwrap();
    assert!(r.converged && r.failure.is_none(), "{:?}", r.failure);
    r
}

#[test]
fn on_a_flat_road_the_indentation_loss_is_the_smooth_roads_and_costs_no_texture_energy() {
    // A slick tyre on a flat road is its own smooth-road reference: whatever
    // its indentation loses belongs to the smooth RRC, and the texture part
    // is zero to the reference's interpolation to the load.
    let flat = Profile::flat(2e-4, 2.0);
    let r = run_on(&flat, &slick(IndentationLoss::ConstantLoss { loss_factor: 0.2 }));
    let e = &r.energy;
    assert!(e.indentation_smooth_road_w > 10.0, "{e:?}");
    // The run meets its load to load control's tolerance, the reference
    // exactly: the loss goes about as the load's 1.5th power.
    let load_error = ((r.mean_contact_force_n - r.load_n) / r.load_n).abs();
    let bound = (2.0 * load_error + 1e-3) * e.indentation_smooth_road_w;
    assert!(
        (e.indentation_damping_w - e.indentation_smooth_road_w).abs() < bound,
        "{e:?}"
    );
    assert!(r.power_w.abs() < bound, "texture power {} W", r.power_w);
    // The belt is fed next to nothing in steady rolling: its balance, in W.
    let rest = e.belt_input_w - e.belt_damping_w - e.belt_storage_change_w;
    assert!(rest.abs() < 1e-9 * e.indentation_damping_w, "{e:?}");
}

#[test]
fn texture_costs_more_through_a_lossier_indentation_and_the_belt_balance_still_closes() {
    let profile = texroll::profile::read_profile(
        include_bytes!("../www/samples/captif_chipseal_station1.dat"),
        &Default::default(),
    )
    .unwrap();
    let params = |indentation| RunParams {
        tread: TreadParams {
            indentation,
            ..Default::default()
        },
        ..Default::default()
    };
    let elastic = run_on(&profile, &params(IndentationLoss::Elastic));
    assert_eq!(elastic.energy.indentation_damping_w, 0.0);
    let mut last = 0.0;
    let mut smooth = vec![];
    for eta in [0.05, 0.1, 0.2] {
        let r = run_on(&profile, &params(IndentationLoss::ConstantLoss { loss_factor: eta }));
        let e = &r.energy;
        let share = e.indentation_damping_w - e.indentation_smooth_road_w;
        assert!(share > last, "η = {eta}: the indentation's texture share {share} W");
        last = share;
        assert!(
            e.belt_relative_error.abs() < 1e-9,
            "η = {eta}: {}",
            e.belt_relative_error
        );
        assert_eq!(e.texture_parts.indentation_w, share);
        smooth.push(e.indentation_smooth_road_w);
    }
    // A constant loss factor loses about in proportion to η while η is
    // small (−Im J* ≈ η |J*|): on the flat road, 0.05 → 0.1 → 0.2.
    for pair in smooth.windows(2) {
        let ratio = pair[1] / pair[0];
        assert!((1.7..2.1).contains(&ratio), "{smooth:?}");
    }
    assert!(last > 0.1 * elastic.power_w, "{last} W against {} W", elastic.power_w);
}
