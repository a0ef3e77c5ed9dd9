//! The slick tyre rolling steadily on a flat road, solved directly: the
//! smooth-road tread dissipation that the texture part of the rolling
//! resistance is measured against (docs/model.md, "The texture power").
//!
//! On a flat road the steady state does not change in time in the fixed
//! frame. Each node carries a constant force F, so the belt stands at
//! x2 = w_static + C (F − F_init), with C = ∫₀^∞ g dt the steady compliance
//! (the fixed point of the held-force recursion, S = E S + Γ P, is the
//! static response P/b of each mode). The tread element at row r came from
//! row r − n_t one step earlier, so the step's tread law
//! c = a F + a (d/δt) c_prev (src/contact/solver.rs) becomes, along each
//! column, c_r = a F_r + (a d/δt) c_{r−n_t}, with elements entering
//! undeformed: c = T F for a lower-triangular T,
//! T[r][r − m n_t] = a (a d/δt)^m. The contact then solves
//!
//! ```text
//! δ = p − h₀ − (w_static − C F_init) − (C + T) F,   F = f(δ)
//! ```
//!
//! the step equation with G1 + diag(a) replaced by C + T, by the same
//! Newton solver. The dampers dissipate Σ d ((c_r − c_{r−n_t})/δt)², what
//! time-stepping the same road reaches once its transients have died.
//!
//! A viscoelastic tread ([`crate::contact::viscoelastic`]) has the kernel
//! T[r][r − m n_t] = Σᵢ Jᵢ(1 − eᵢ) eᵢ^m (m ≥ 1, a on the diagonal); its
//! dissipation is summed along each element's path, its units' creep
//! stepped row by row, plus what they still hold when the element leaves.

use std::sync::Arc;

use crate::contact::{StepProblem, StepSolver, TreadLaw};
use crate::error::Error;
use crate::tyre::TyreModel;

use super::stepper::Stepper;
use super::{Road, RunParams};

/// Relative error of the total force against the load the offset search stops at.
const LOAD_TOLERANCE: f64 = 1e-9;
const MAX_SECANT_STEPS: usize = 30;

/// Steady tread-damper dissipation of the slick tyre on a flat road at the
/// load, W.
pub fn flat_road_tread_dissipation_w(tyre: &TyreModel, params: &RunParams) -> Result<f64, Error> {
    flat_road_tread_dissipation_with_w(tyre, params, params.tread.law(tyre.dt_s))
}

/// The same with the tread's law built already (a run's own,
/// [`Stepper::shared_tread_law`]).
pub fn flat_road_tread_dissipation_with_w(
    tyre: &TyreModel,
    params: &RunParams,
    law: Arc<dyn TreadLaw>,
) -> Result<f64, Error> {
    let (slick, road) = slick_flat_road(params)?;
    let st = Stepper::with_tread_law(tyre, &road, &slick, law);
    let solved = st.solved_nodes().to_vec();
    let n = solved.len();
    let half = n / tyre.grid.rows();
    let nt = tyre.spec.grid.nt;
    // The compression an element's force of m steps before leaves
    // ([`crate::contact::TreadLaw::steady_kernel_m_per_n`]).
    let tread_law = st.tread_law();
    let kernel = |m: usize| tread_law.steady_kernel_m_per_n(m);
    // T along each solved column: node u = row · half + column.
    let tread = |u: usize, v: usize| -> f64 {
        let (ru, rv) = (u / half, v / half);
        if u % half != v % half || rv > ru || (ru - rv) % nt != 0 {
            return 0.0;
        }
        kernel((ru - rv) / nt)
    };
    let mut matrix = st.solved_static_compliance();
    let belt_base_m = st.steady_belt_base_m(&matrix);
    for u in 0..n {
        for v in 0..n {
            matrix[u * n + v] += tread(u, v);
        }
    }
    let solver = StepSolver::new(matrix, n, params.tolerance_m);
    let nodes: Vec<usize> = (0..n).collect();
    let law = road.law(0, 0);
    let laws = vec![law; n];
    let no_compliance = vec![0.0; n];
    let weight = st.mirror_weight();
    let mut guess: Option<Vec<f64>> = None;
    let mut solve = |offset: f64| -> Result<(f64, Vec<f64>), Error> {
        let e: Vec<f64> = (0..n)
            .map(|u| offset + road.top(0, 0) - tyre.undeformed_height_m[solved[u]] - belt_base_m[u])
            .collect();
        let problem = StepProblem {
            nodes: &nodes,
            e_m: &e,
            tread_compliance_m_per_n: &no_compliance,
            laws: &laws,
            maps: None,
        };
        let start = guess.clone().unwrap_or_else(|| e.clone());
        let sol = solver.solve(&problem, &start);
        if !sol.converged {
            return Err(Error::Analysis(format!(
                "the steady flat-road contact did not converge (residual {:.2e} m)",
                sol.residual_m
            )));
        }
        guess = Some(sol.indentation_m.clone());
        Ok((weight * sol.force_n.iter().sum::<f64>(), sol.force_n))
    };
    let load = tyre.spec.operating_point.load_n;
    let mut stiffness = load / tyre.deflection_m.max(1e-4);
    let mut offset = tyre.deflection_m;
    let (mut total, mut force) = solve(offset)?;
    for _ in 0..MAX_SECANT_STEPS {
        if ((total - load) / load).abs() <= LOAD_TOLERANCE {
            break;
        }
        let next = offset + (load - total) / stiffness;
        let (t, f) = solve(next)?;
        let secant = (t - total) / (next - offset);
        if secant.is_finite() && secant > 0.0 {
            stiffness = secant;
        }
        (offset, total, force) = (next, t, f);
    }
    // c = T F, then the law's losses along each element's path.
    let compression: Vec<f64> = (0..n).map(|u| (0..n).map(|v| tread(u, v) * force[v]).sum()).collect();
    let power = tread_law.steady_power_w(&force, &compression, nt * half);
    Ok(weight * power)
}

/// The run's parameters with a slick tread (no voids), and a flat road of
/// 64 elements for it: the smooth-road reference's road.
pub(super) fn slick_flat_road(params: &RunParams) -> Result<(RunParams, Road), Error> {
    let mut slick = params.clone();
    slick.tread.void_elements = 0;
    slick.keep_node_histories = false;
    slick.force_map_instants = 0;
    // The smooth-road reference belongs to the smooth RRC, a rigid road's.
    slick.flexible_road = None;
    let dx = slick.tread.element_length_m();
    let flat = crate::profile::Profile::flat(dx / 4.0, 64.0 * dx);
    let road = Road::from_profile(&flat, &slick.tread, slick.contact_law)?;
    Ok((slick, road))
}
