//! The tyre rolling on a smooth flat road: its steady contact forces F_init
//! and deflection, from the rolling belt's static compliance and the tread
//! springs in series.
//!
//! The seed took F_init from an FE analysis of the tyre pressed on a flat
//! road (seed section 3.5, "imported from the FEM analysis"). Here the same
//! state follows from the reduced model: node i is in contact when the gap
//!
//! ```text
//! gap_i = h₀(x_i) + w_i + F_i / k_l − d ≥ 0,   F_i ≥ 0,   gap_i F_i = 0,
//! w = C F,   Σ F_i = N
//! ```
//!
//! vanishes, with h₀(x) = R − √(R² − x²) the height of the undeformed tread
//! surface above its lowest point, w the inward belt displacement, C the
//! steady compliance of the rolling belt ([`super::modal::BeltModes::static_compliance`],
//! which includes the convected damping, so the patch is slightly
//! asymmetric), k_l the tread element stiffness and d the tyre deflection.
//! This is the linear complementarity problem of a frictionless contact
//! (Kalker, Three-dimensional elastic bodies in rolling contact, 1990, ch. 2),
//! solved by a primal-dual active-set method with d an unknown fixed by the
//! load.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The steady smooth-road state of the rolling tyre on a candidate grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticContact {
    /// Contact force of each candidate node, N (row-major).
    pub force_n: Vec<f64>,
    /// Inward belt displacement of each node, m.
    pub belt_displacement_m: Vec<f64>,
    /// Tyre deflection d (road indentation of the undeformed tyre), m.
    pub deflection_m: f64,
    /// Active-set iterations used.
    pub iterations: usize,
}

const MAX_ITERATIONS: usize = 100;

/// Solves the flat-road contact for the compliance `c` (nodes × nodes,
/// row-major), undeformed heights `h0_m`, tread stiffness per node
/// `k_tread_n_per_m` and the load.
pub fn solve_flat_contact(c: &[f64], h0_m: &[f64], k_tread_n_per_m: f64, load_n: f64) -> Result<StaticContact, Error> {
    let n = h0_m.len();
    // Start from the nodes under the lowest point of the tyre.
    let h_min = h0_m.iter().cloned().fold(f64::INFINITY, f64::min);
    let mut active: Vec<bool> = h0_m.iter().map(|&h| h <= h_min + 1e-4).collect();
    let mut force = vec![0.0; n];
    for iteration in 1..=MAX_ITERATIONS {
        let idx: Vec<usize> = (0..n).filter(|&i| active[i]).collect();
        let m = idx.len();
        // [C_AA + I/k, −1; 1ᵀ, 0] [F_A; d] = [−h0_A; N]
        let mut a = DMatrix::<f64>::zeros(m + 1, m + 1);
        let mut b = DVector::<f64>::zeros(m + 1);
        for (r, &i) in idx.iter().enumerate() {
            for (s, &j) in idx.iter().enumerate() {
                a[(r, s)] = c[i * n + j];
            }
            a[(r, r)] += 1.0 / k_tread_n_per_m;
            a[(r, m)] = -1.0;
            a[(m, r)] = 1.0;
            b[r] = -h0_m[i];
        }
        b[m] = load_n;
        let x = a
            .lu()
            .solve(&b)
            .ok_or_else(|| Error::Analysis("static contact: singular compliance matrix".into()))?;
        force.iter_mut().for_each(|f| *f = 0.0);
        for (r, &i) in idx.iter().enumerate() {
            force[i] = x[r];
        }
        let deflection = x[m];
        // Primal-dual active set (Hintermüller, Ito and Kunisch, SIAM J. Optim.
        // 13, 2002): a node is in contact next if its force, or its
        // penetration scaled by the tread stiffness, is positive.
        let w = belt_displacement(c, &force);
        let next: Vec<bool> = (0..n)
            .map(|i| {
                let gap = h0_m[i] + w[i] + force[i] / k_tread_n_per_m - deflection;
                force[i] - k_tread_n_per_m * gap > 1e-9 * load_n
            })
            .collect();
        let changed = next != active;
        active = next;
        if !changed {
            let belt = belt_displacement(c, &force);
            return Ok(StaticContact {
                force_n: force,
                belt_displacement_m: belt,
                deflection_m: deflection,
                iterations: iteration,
            });
        }
    }
    Err(Error::Analysis(format!(
        "static contact: the active set did not settle in {MAX_ITERATIONS} iterations"
    )))
}

fn belt_displacement(c: &[f64], force: &[f64]) -> Vec<f64> {
    let n = force.len();
    (0..n).map(|i| (0..n).map(|j| c[i * n + j] * force[j]).sum()).collect()
}
