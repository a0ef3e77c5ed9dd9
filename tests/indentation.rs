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

/// The law driven by a force F₀ + F₁ sin ωt held over steps of `dt_s`, for
/// `cycles` cycles: per step its force, indentation and accounted loss (J).
fn drive(law: &LeeRadok, omega: f64, dt_s: f64, cycles: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let spring = ElementLaw::linear(K_N_PER_M, 5e-3);
    let mut state = vec![0.0; law.state_len()];
    let steps = (cycles as f64 * TAU / omega / dt_s).round() as usize;
    let (mut force, mut indentation, mut loss) = (vec![], vec![], vec![]);
    for n in 1..=steps {
        let f = 10.0 + 4.0 * (omega * n as f64 * dt_s).sin();
        let map = law.map(&state);
        // The step's contact: F = (k δ − β)/α, so δ = (α F + β)/k.
        indentation.push(map.elastic_force_n(f) / K_N_PER_M);
        loss.push(law.step_j(&mut state, f, &spring));
        force.push(f);
    }
    (force, indentation, loss)
}

#[test]
fn the_loss_per_cycle_is_the_linear_solids_closed_form() {
    // A force amplitude F₁ at ω on a linear viscoelastic solid of complex
    // compliance J*/k loses π F₁² (−Im J*)/k per cycle (Tschoegl 1989,
    // ch. 5). The chain's own J* is the normalised chain's, for every η and
    // across the band.
    let dt = 2e-6;
    for eta in [0.1, 0.3] {
        let chain = KelvinChain::constant_loss(1.0, eta);
        let law = LeeRadok::of_chain(&chain, dt);
        for hz in [100.0, 1000.0] {
            let omega = TAU * hz;
            // The last cycle: the units' transients e^{−t/τ} have died
            // (τ ≤ 16 ms, 0.3 s of cycles).
            let cycles = (0.3 * hz) as usize;
            let (_, _, loss) = drive(&law, omega, dt, cycles);
            let per_cycle = loss.len() / cycles;
            let last: f64 = loss[loss.len() - per_cycle..].iter().sum();
            let (_, im) = chain.complex_compliance(omega);
            let expected = PI * 4.0f64.powi(2) * (-im) / K_N_PER_M;
            assert!(
                (last / expected - 1.0).abs() < 2e-3,
                "η = {eta}, {hz} Hz: {last} J per cycle vs {expected} J"
            );
        }
    }
}

#[test]
fn the_work_done_on_the_indentation_is_its_loss_plus_its_stored_energy() {
    // Over each step the force is held, so the work is the instantaneous
    // spring's (the force ramps along it at the step's jump, a trapezoid)
    // plus F Δxᵢ on each unit; on a linear law that is the accounted loss
    // plus the change of Σ xᵢ²/(2 jᵢ k) and of the spring's F² j₀/(2k),
    // to round-off, over a whole transient from rest.
    let dt = 1e-5;
    let chain = KelvinChain::constant_loss(1.0, 0.2);
    let law = LeeRadok::of_chain(&chain, dt);
    let (force, indentation, loss) = drive(&law, TAU * 300.0, dt, 5);
    let j0 = chain.instant_compliance_m_per_n;
    let (mut work, mut before_f, mut before_d) = (0.0, 0.0, 0.0);
    for (&f, &d) in force.iter().zip(&indentation) {
        // The jump along the instantaneous spring, then the units' creep
        // under the held force.
        let jump = j0 * (f - before_f) / K_N_PER_M;
        work += 0.5 * (f + before_f) * jump + f * (d - before_d - jump);
        before_f = f;
        before_d = d;
    }
    // What is stored at the end: the instantaneous spring's and the units'.
    let f_end = *force.last().unwrap();
    let creep_total_n = indentation.last().unwrap() * K_N_PER_M - j0 * f_end;
    assert!(creep_total_n > 0.0);
    let accounted: f64 = loss.iter().sum();
    // stored_j prices the units by the compliance of the last step (1/k here).
    let mut state = vec![0.0; law.state_len()];
    for &f in &force {
        law.step_j(&mut state, f, &ElementLaw::linear(K_N_PER_M, 5e-3));
    }
    let stored = law.stored_j(&state) + j0 * f_end * f_end / (2.0 * K_N_PER_M);
    assert!(
        ((work - accounted - stored) / work).abs() < 1e-10,
        "work {work} J, loss {accounted} J, stored {stored} J"
    );
    assert!(
        accounted > 0.05 * work,
        "a loss factor of 0.2 loses {accounted} J of {work} J"
    );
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
    assert!(beyond.0 > 0.0 && beyond.1 > 0.0);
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
    assert!(
        ((e.indentation_damping_w - e.indentation_smooth_road_w) / e.indentation_smooth_road_w).abs() < 2e-3,
        "{e:?}"
    );
    assert!(
        r.power_w.abs() < 2e-3 * e.indentation_smooth_road_w,
        "texture power {} W",
        r.power_w
    );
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
        let parts = e.belt_damping_w + e.tread_damping_w - e.tread_smooth_road_w + share + r.road_power_w;
        assert!((parts - r.power_w).abs() < 1e-9 * r.power_w.abs());
    }
    // The elastic belt and tread shares stay of the same size: the new loss
    // is a share of its own, not a change of the others.
    assert!(last > 0.1 * elastic.power_w, "{last} W against {} W", elastic.power_w);
}
