//! The equilibrium of one time step: contact springs, tread spring-dampers
//! and belt, solved together for all contact nodes.
//!
//! Per node i (seed eqs. 3.8-3.11, fig. 3.6): the tread element's
//! compression c = a F + b follows from F = k c + d (c − c_prev)/δt
//! (backward difference of the seed's eq. 3.10), with a = 1/(k + d/δt),
//! b = a d c_prev/δt; the belt moves by x2 = x2_known + Σ_j G1_ij F_j
//! (eq. 3.11: the step's own force through g(1)δt, the past through the
//! modal recursion); the tip x1 = x2 + c; the contact force is F = f_i(δ)
//! with the indentation δ = p − x1. All of it is one system in δ:
//!
//! ```text
//! R(δ) = δ − e + M f(δ) = 0,     M = G1 + diag(a),   e = p − x2_known − b
//! ```
//!
//! The seed minimised the squared error with MATLAB's lsqnonlin. Here R is
//! solved by a semismooth Newton method (f is piecewise smooth, zero for
//! δ ≤ 0): on the nodes in contact A, (D_A⁻¹ + M_AA) y = −R_A with
//! D = diag(f′), Δ_A = D_A⁻¹ y, and for the others Δ_I = −R_I − M_IA y;
//! with a backtracking line search on |R|². A step that does not reach
//! the tolerance is reported, never passed silently.

use nalgebra::{DMatrix, DVector};

use super::stiffness::ElementLaw;

/// The data of one step for the nodes that carry a tread element (voids
/// are left out: they carry no force).
pub struct StepProblem<'a> {
    /// Indices of the solid nodes into the full node set.
    pub nodes: &'a [usize],
    /// e_i of the module docs, m, per solid node.
    pub e_m: &'a [f64],
    /// a_i, m/N, per solid node.
    pub tread_compliance_m_per_n: &'a [f64],
    /// The contact law of each solid node's road element.
    pub laws: &'a [&'a ElementLaw],
}

/// The solution of a step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepSolution {
    pub indentation_m: Vec<f64>,
    pub force_n: Vec<f64>,
    pub iterations: usize,
    /// max |R| at the end, m.
    pub residual_m: f64,
    pub converged: bool,
}

/// Newton solver of the step equilibrium, holding G1 for all nodes.
pub struct StepSolver {
    nodes: usize,
    /// G1, row-major over all nodes, m/N.
    g1: Vec<f64>,
    /// Tolerance on max |R|, m.
    pub tolerance_m: f64,
    pub max_iterations: usize,
}

impl StepSolver {
    pub fn new(g1: Vec<f64>, nodes: usize, tolerance_m: f64) -> Self {
        assert_eq!(g1.len(), nodes * nodes);
        StepSolver {
            nodes,
            g1,
            tolerance_m,
            max_iterations: 60,
        }
    }

    fn m(&self, p: &StepProblem, r: usize, s: usize) -> f64 {
        let v = self.g1[p.nodes[r] * self.nodes + p.nodes[s]];
        if r == s {
            v + p.tread_compliance_m_per_n[r]
        } else {
            v
        }
    }

    fn residual(&self, p: &StepProblem, delta: &[f64], force: &mut [f64], slope: &mut [f64]) -> Vec<f64> {
        let n = delta.len();
        for r in 0..n {
            let (f, k) = p.laws[r].force_and_slope(delta[r]);
            force[r] = f;
            slope[r] = k;
        }
        // Only the loaded nodes couple: O(nodes × loaded) per evaluation.
        let loaded: Vec<(usize, f64)> = (0..n)
            .filter(|&s| force[s] != 0.0)
            .map(|s| (p.nodes[s], force[s]))
            .collect();
        (0..n)
            .map(|r| {
                let row = &self.g1[p.nodes[r] * self.nodes..(p.nodes[r] + 1) * self.nodes];
                let mf: f64 = loaded.iter().map(|&(j, f)| row[j] * f).sum();
                delta[r] - p.e_m[r] + mf + p.tread_compliance_m_per_n[r] * force[r]
            })
            .collect()
    }

    /// Solves a step from the starting indentations `guess_m` (per solid node).
    pub fn solve(&self, p: &StepProblem, guess_m: &[f64]) -> StepSolution {
        let n = p.nodes.len();
        let mut delta = guess_m.to_vec();
        let mut force = vec![0.0; n];
        let mut slope = vec![0.0; n];
        let mut res = self.residual(p, &delta, &mut force, &mut slope);
        let norm = |r: &[f64]| r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let sq = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
        let mut iterations = 0;
        while norm(&res) > self.tolerance_m && iterations < self.max_iterations {
            iterations += 1;
            let active: Vec<usize> = (0..n).filter(|&r| slope[r] > 0.0).collect();
            let mut step = vec![0.0; n];
            let mut y = vec![0.0; active.len()];
            if !active.is_empty() {
                let m = active.len();
                let mut a = DMatrix::<f64>::zeros(m, m);
                let mut b = DVector::<f64>::zeros(m);
                for (u, &r) in active.iter().enumerate() {
                    for (v, &s) in active.iter().enumerate() {
                        a[(u, v)] = self.m(p, r, s);
                    }
                    a[(u, u)] += 1.0 / slope[r];
                    b[u] = -res[r];
                }
                match a.lu().solve(&b) {
                    Some(sol) => y.copy_from_slice(sol.as_slice()),
                    None => break,
                }
                for (u, &r) in active.iter().enumerate() {
                    step[r] = y[u] / slope[r];
                }
            }
            for r in 0..n {
                if slope[r] == 0.0 {
                    let coupling: f64 = active.iter().zip(&y).map(|(&s, yv)| self.m(p, r, s) * yv).sum();
                    step[r] = -res[r] - coupling;
                }
            }
            // Backtracking on |R|²: the full step first, halved while it does not help.
            let base = sq(&res);
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = delta.iter().zip(&step).map(|(d, s)| d + t * s).collect();
                let mut tf = vec![0.0; n];
                let mut ts = vec![0.0; n];
                let tr = self.residual(p, &trial, &mut tf, &mut ts);
                if sq(&tr) < base || t < 1e-4 {
                    delta = trial;
                    force = tf;
                    slope = ts;
                    res = tr;
                    break;
                }
                t *= 0.5;
            }
        }
        let residual = norm(&res);
        StepSolution {
            indentation_m: delta,
            force_n: force,
            iterations,
            residual_m: residual,
            converged: residual <= self.tolerance_m,
        }
    }
}
