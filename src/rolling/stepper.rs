//! One time step of the rolling tyre (seed section 3.5, figs. 3.8-3.9 and
//! appendix B, solve_contact_problem.m): the tread and the road move on by
//! n_t elements, the belt's past forces are propagated, the equilibrium of
//! the step is solved, and the step's forces are added to the belt.
//!
//! Heights are upward in the fixed frame, from the lowest point of the
//! undeformed tread: node i's undeformed tip is at s_i = R − √(R² − x_i²),
//! the belt displacement x2 = w_static + Δw (smooth-road deformation plus
//! the dynamic part Δw = Σ g * (F − F_init), seed eq. 3.11), the tip
//! x1 = s + x2 + c with c the tread compression, and the road under the node
//! at p = offset + top of its element. Contact when δ = p − x1 > 0.

use crate::contact::{ElementLaw, StepProblem, StepSolver, TreadLaw, TreadParams};
use crate::pavement::element::{ElementRoad, ElementState};
use crate::tyre::{Belt, BeltState, TyreModel};

use super::{Road, RunParams};

/// What one step produced.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    pub iterations: usize,
    pub residual_m: f64,
    pub converged: bool,
    pub total_force_n: f64,
    /// Energy the belt's damping took out during the step, J (when asked).
    pub belt_damping_j: f64,
    /// Energy the tread dampers took out during the step, J: Σ d ċ² δt with
    /// ċ each element's own compression rate; for a viscoelastic tread its
    /// units' dashpots, plus what the elements leaving the grid still hold.
    pub tread_damping_j: f64,
    /// Contact force on the grid's edge rows, N: the n_t rows that entered
    /// this step and the n_t rows that leave with the next. Nonzero means
    /// elements enter or leave the grid in contact, compressed in one step
    /// from nothing or released at once: the grid is too short for the
    /// texture (docs/model.md, "Grid margin").
    pub edge_force_n: f64,
    /// A flexible road's share (zero on a rigid road), J: the contact
    /// forces' work on the road elements (held forces: F Δw exactly), their
    /// dampers' dissipation, and the energy still stored in the elements
    /// that left the grid with this step (they come to rest behind the
    /// tyre, so all of it is dissipated there).
    pub road_work_j: f64,
    pub road_damping_j: f64,
    pub road_exported_j: f64,
}

/// The state of the simulation between steps.
pub struct Stepper<'a> {
    tyre: &'a TyreModel,
    road: &'a Road,
    tread: TreadParams,
    solver: StepSolver,
    nodes: usize,
    columns: usize,
    nt: usize,
    /// Steps taken.
    pub step: i64,
    /// Height of the road's mean plane above the tread's lowest point, m.
    pub offset_m: f64,
    belt: BeltState,
    /// Tread compression of the element at each node, m.
    pub compression_m: Vec<f64>,
    /// Indentation of each node (warm start of the next step), m.
    indentation_m: Vec<f64>,
    /// The same one step earlier, m.
    previous_indentation_m: Vec<f64>,
    pub force_n: Vec<f64>,
    /// Tip height x1 and belt height x2 of each node, m.
    pub tip_m: Vec<f64>,
    pub belt_m: Vec<f64>,
    /// Compression each node's element had in the previous step (its own
    /// history, shifted with it), m.
    pub previous_compression_m: Vec<f64>,
    g1_f_init: Vec<f64>,
    /// The nodes the equilibrium is solved on, in row-major order: all of
    /// them, or the first half of the columns when the problem is symmetric.
    /// The solver's matrix (G1, or its mirror sum) is over these only, so
    /// the belt update and the Newton steps read a quarter of the full
    /// matrix from memory, contiguously.
    solved: Vec<usize>,
    /// The belt model the steps advance: the tyre's, or its symmetric half
    /// (symmetric lateral modes) when the problem is symmetric.
    model: Belt,
    /// Mirror partner of each node across the centre line, when the whole
    /// problem is symmetric (see [`Stepper::new`]).
    mirror: Option<Vec<usize>>,
    /// A flexible road's dynamics under one element (issue 14); none: rigid.
    pavement: Option<ElementRoad>,
    /// The state of the road element at each node (it moves with the tread
    /// element over it, n_t rows a step).
    road_state: Vec<ElementState>,
    /// Its deflection (down, m): the road's top is p − w.
    pub road_deflection_m: Vec<f64>,
    /// The tread element's law over one step, built once, and each node's
    /// element state ([`TreadLaw::state_len`] values a node, node-major; it
    /// moves with the element, n_t rows a step).
    law: Box<dyn TreadLaw>,
    law_state: Vec<f64>,
}

impl<'a> Stepper<'a> {
    pub fn new(tyre: &'a TyreModel, road: &'a Road, params: &RunParams) -> Self {
        let nodes = tyre.grid.nodes();
        let cols = tyre.grid.columns();
        // The columns lie symmetric about the belt's centre line, the belt's
        // modes are symmetric or antisymmetric about it, F_init is symmetric
        // and the road is extruded across the tread; with an unstaggered
        // pattern the solution is symmetric, so only half the columns are
        // solved, each coupled to the other half through its mirror:
        // M_ij = G1_ij + G1_i,mirror(j).
        // Only the built-in plate is symmetric by construction; modal data
        // from a file is solved in full.
        let symmetric = params.tread.column_stagger_elements == 0
            && cols % 2 == 0
            && matches!(tyre.belt, Belt::Plate(_))
            && road.is_mirror_symmetric(cols);
        // Symmetric loads excite only the belt's symmetric lateral modes.
        let model = match (&tyre.belt, symmetric) {
            (Belt::Plate(b), true) => Belt::Plate(b.symmetric_lateral_only()),
            (belt, _) => belt.clone(),
        };
        let g1 = model.instantaneous_compliance();
        let mirror: Option<Vec<usize>> =
            symmetric.then(|| (0..nodes).map(|i| (i / cols) * cols + (cols - 1 - i % cols)).collect());
        let half = if symmetric { cols / 2 } else { cols };
        let solved: Vec<usize> = (0..nodes).filter(|i| i % cols < half).collect();
        let solver_g1 = over_solved(&g1, nodes, &solved, mirror.as_deref());
        let g1_f_init = (0..nodes)
            .map(|i| (0..nodes).map(|j| g1[i * nodes + j] * tyre.f_init_n[j]).sum())
            .collect();
        let k = params.tread.stiffness_n_per_m;
        // Start from the smooth-road state: belt deformed, tread compressed
        // by F_init / k, the road's mean plane at the static deflection.
        let compression: Vec<f64> = tyre.f_init_n.iter().map(|f| f / k).collect();
        // A flexible road: the plate's fitted model scaled to one element's
        // area (column pitch × element length), the rig's mass dropped.
        let pavement = params.flexible_road.as_ref().map(|r| {
            let element_area_m2 = tyre.grid.column_pitch_m * tyre.grid.element_length_m;
            r.element_road(element_area_m2, tyre.dt_s)
        });
        let law = params.tread.law(tyre.dt_s);
        let units = law.state_len();
        Stepper {
            tyre,
            road,
            tread: params.tread,
            solver: StepSolver::new(solver_g1, solved.len(), params.tolerance_m).with_column_blocks(half),
            nodes,
            columns: tyre.grid.columns(),
            nt: tyre.spec.grid.nt,
            step: 0,
            offset_m: tyre.deflection_m,
            belt: model.zero_state(),
            previous_compression_m: compression.clone(),
            compression_m: compression,
            indentation_m: vec![0.0; nodes],
            previous_indentation_m: vec![0.0; nodes],
            force_n: tyre.f_init_n.clone(),
            tip_m: vec![0.0; nodes],
            belt_m: tyre.belt_static_m.clone(),
            g1_f_init,
            solved,
            model,
            mirror,
            pavement,
            road_state: vec![[0.0; crate::pavement::element::STATES]; nodes],
            road_deflection_m: vec![0.0; nodes],
            law,
            law_state: vec![0.0; nodes * units],
        }
    }

    /// The road elements' static compliance, m/N (0 on a rigid road): in
    /// series with the tread spring in the quasi-static start.
    pub fn road_static_compliance_m_per_n(&self) -> f64 {
        self.pavement.as_ref().map_or(0.0, |p| p.static_compliance_m_per_n())
    }

    /// Energy stored in the road elements under the grid, J.
    pub fn road_stored_energy_j(&self) -> f64 {
        self.pavement
            .as_ref()
            .map_or(0.0, |p| self.road_state.iter().map(|s| p.stored_energy_j(s)).sum())
    }

    pub fn nodes(&self) -> usize {
        self.nodes
    }
    pub fn tyre(&self) -> &TyreModel {
        self.tyre
    }
    pub fn tread(&self) -> &TreadParams {
        &self.tread
    }
    /// The tread element's law the steps advance.
    pub fn tread_law(&self) -> &dyn TreadLaw {
        self.law.as_ref()
    }
    /// The nodes the equilibrium is solved on (row-major node indices).
    pub fn solved_nodes(&self) -> &[usize] {
        &self.solved
    }
    /// The steady compliance C = ∫₀^∞ g dt over the solved nodes, m/N, with
    /// each column's mirror added when the problem is symmetric (as the
    /// step's G1 is).
    pub fn solved_static_compliance(&self) -> Vec<f64> {
        let c = self.model.static_compliance_matrix();
        over_solved(&c, self.nodes, &self.solved, self.mirror.as_deref())
    }

    /// The belt height a steady state adds nothing to, per solved node, m:
    /// w_static − C F_init, for `c` = [`Self::solved_static_compliance`], so
    /// that a steady force F puts the belt at that plus C F.
    pub fn steady_belt_base_m(&self, c: &[f64]) -> Vec<f64> {
        let n = self.solved.len();
        (0..n)
            .map(|u| {
                let c_f_init: f64 = (0..n).map(|v| c[u * n + v] * self.tyre.f_init_n[self.solved[v]]).sum();
                self.tyre.belt_static_m[self.solved[u]] - c_f_init
            })
            .collect()
    }

    /// How many nodes each solved node's force stands for: 2 when the
    /// solved half mirrors the other, else 1.
    pub fn mirror_weight(&self) -> f64 {
        if self.mirror.is_some() {
            2.0
        } else {
            1.0
        }
    }
    pub fn belt_state(&self) -> &BeltState {
        &self.belt
    }
    pub fn belt_modes(&self) -> &Belt {
        &self.model
    }

    /// Material index of the tread element (and road element) at `row` after `step` steps.
    pub fn material_index(&self, row: usize, step: i64) -> i64 {
        step * self.nt as i64 - row as i64
    }

    pub fn is_solid(&self, node: usize, step: i64) -> bool {
        let (row, col) = (node / self.columns, node % self.columns);
        self.tread.stiffness_n_per_m > 0.0 && self.tread.is_solid(self.material_index(row, step), col, self.columns)
    }

    /// The solid ones of the solved nodes after `step` steps (as indices
    /// into `solved`, the solver's matrix), with e_u = `e_of(u, node, p)` of
    /// each (p the road's height under it at `offset_m`) and the contact law
    /// of its road element: the data of a [`StepProblem`].
    pub(super) fn solid_nodes_at(
        &self,
        step: i64,
        offset_m: f64,
        e_of: impl Fn(usize, usize, f64) -> f64,
    ) -> (Vec<usize>, Vec<f64>, Vec<&'a ElementLaw>) {
        let cols = self.columns;
        let solid: Vec<usize> = (0..self.solved.len())
            .filter(|&u| self.is_solid(self.solved[u], step))
            .collect();
        let (mut e, mut laws) = (Vec::with_capacity(solid.len()), Vec::with_capacity(solid.len()));
        for &u in &solid {
            let i = self.solved[u];
            let element = self.road.element(self.material_index(i / cols, step));
            e.push(e_of(u, i, offset_m + self.road.top(element, i % cols)));
            laws.push(self.road.law(element, i % cols));
        }
        (solid, e, laws)
    }

    /// Moves on by one step and solves it; with `energy`, also integrates
    /// the belt's damping over the step (in closed form, per mode).
    pub fn advance(&mut self, energy: bool) -> StepReport {
        let step = self.step + 1;
        let nt = self.nt;
        let cols = self.columns;
        // 1. Tread elements and their indentation move n_t rows; new,
        //    undeformed elements enter at the leading edge (seed fig. 3.9).
        let shift = nt * cols;
        let mut prev_c = vec![0.0; self.nodes];
        let kept = self.nodes.saturating_sub(shift);
        prev_c[shift..].copy_from_slice(&self.compression_m[..kept]);
        // Warm start: each element's indentation extrapolated along its own
        // path (linearly from its last two steps; it changes smoothly as
        // the element crosses the patch), so the first Newton iteration
        // already has the step's contact set. None for elements just entered.
        let guess: Vec<Option<f64>> = (0..self.nodes)
            .map(|i| match (i.checked_sub(shift), i.checked_sub(2 * shift)) {
                (Some(j), Some(k)) => Some(2.0 * self.indentation_m[j] - self.previous_indentation_m[k]),
                (Some(j), None) => Some(self.indentation_m[j]),
                _ => None,
            })
            .collect();
        // The road elements move with them; new ones enter at rest, and the
        // energy the leaving ones still hold is dissipated behind the tyre.
        let road_nodes = if self.pavement.is_some() { self.nodes } else { 0 };
        let mut prev_road = vec![[0.0; crate::pavement::element::STATES]; road_nodes];
        let mut prev_w = vec![0.0; road_nodes];
        let mut road_history = vec![0.0; road_nodes];
        let mut road_exported_j = 0.0;
        if let Some(p) = &self.pavement {
            prev_road[shift..].copy_from_slice(&self.road_state[..kept]);
            prev_w[shift..].copy_from_slice(&self.road_deflection_m[..kept]);
            road_exported_j = self.road_state[kept..].iter().map(|s| p.stored_energy_j(s)).sum();
            for (h, st) in road_history.iter_mut().zip(&prev_road) {
                *h = p.deflection_m(&p.propagate(st));
            }
        }
        let road_compliance = self.pavement.as_ref().map_or(0.0, |p| p.step_compliance_m_per_n);
        // 2. The belt displacement the past forces cause now.
        let belt = &self.model;
        let mut propagated = belt.propagate(&self.belt);
        let mut history = vec![0.0; self.nodes];
        belt.evaluate(&propagated, &mut history);
        // 3. The step's equilibrium on the solid nodes.
        // Each element's compression is affine in its force, c = a F + b
        // ([`crate::contact::tread_law`]).
        let law = self.law.as_ref();
        let units = law.state_len();
        let mut prev_state = vec![0.0; self.nodes * units];
        prev_state[shift * units..].copy_from_slice(&self.law_state[..kept * units]);
        let a = law.step_compliance_m_per_n();
        let carried: Vec<f64> = (0..self.nodes)
            .map(|i| law.carried_m(prev_c[i], &prev_state[i * units..(i + 1) * units]))
            .collect();
        let (solid, e, laws) = self.solid_nodes_at(step, self.offset_m, |_, i, p| {
            let b = carried[i];
            let known_belt = self.tyre.belt_static_m[i] + history[i] - self.g1_f_init[i];
            let road = road_history.get(i).copied().unwrap_or(0.0);
            p - road - self.tyre.undeformed_height_m[i] - known_belt - b
        });
        // The road element's step compliance in series with the tread's.
        let compliance = vec![a + road_compliance; solid.len()];
        // An element just entered starts from its free gap (no force).
        let guess_solid: Vec<f64> = solid
            .iter()
            .zip(&e)
            .map(|(&u, &gap)| guess[self.solved[u]].unwrap_or(gap))
            .collect();
        let problem = StepProblem {
            nodes: &solid,
            e_m: &e,
            tread_compliance_m_per_n: &compliance,
            laws: &laws,
        };
        let sol = self.solver.solve(&problem, &guess_solid);
        // 4. Forces, compressions, belt and tip of every node.
        let mut force = vec![0.0; self.nodes];
        let mut indentation = vec![0.0; self.nodes];
        let mut compression = vec![0.0; self.nodes];
        for (r, &u) in solid.iter().enumerate() {
            let i = self.solved[u];
            let targets = [Some(i), self.mirror.as_ref().map(|m| m[i])];
            for j in targets.into_iter().flatten() {
                force[j] = sol.force_n[r];
                indentation[j] = sol.indentation_m[r];
                compression[j] = a * sol.force_n[r] + carried[j];
            }
        }
        let (mut road_work_j, mut road_damping_j) = (0.0, 0.0);
        if let Some(p) = &self.pavement {
            for i in 0..self.nodes {
                if energy {
                    road_damping_j += p.damping_energy_j(&prev_road[i], force[i]);
                }
                self.road_state[i] = p.step(&prev_road[i], force[i]);
                self.road_deflection_m[i] = p.deflection_m(&self.road_state[i]);
                road_work_j += force[i] * (self.road_deflection_m[i] - prev_w[i]);
            }
        }
        let fb: Vec<f64> = force.iter().zip(&self.tyre.f_init_n).map(|(f, f0)| f - f0).collect();
        let modal_force = belt.project(&fb);
        let belt_damping_j = if energy {
            belt.damping_energy_over_step(&self.belt, &modal_force).unwrap_or(0.0)
        } else {
            0.0
        };
        belt.add_held_force(&mut propagated, &modal_force);
        // What the elements leaving the grid with this step still hold is
        // dissipated behind the tyre (a chain's units creep back unloaded),
        // as a flexible road's leaving elements' is.
        let mut tread_damping_j: f64 = self.law_state[kept * units..]
            .chunks(units.max(1))
            .map(|x| law.stored_j(x))
            .sum();
        for i in 0..self.nodes {
            let x = &mut prev_state[i * units..(i + 1) * units];
            if self.is_solid(i, step) {
                tread_damping_j += law.step_j(x, prev_c[i], compression[i], force[i]);
            } else {
                x.fill(0.0);
            }
        }
        self.law_state = prev_state;
        // Δw = history + G1 (F − F_init): the same as evaluating the new
        // state, for a dense product instead of a modal synthesis; over the
        // solved half (then mirrored) when the problem is symmetric.
        let mut dynamic = vec![0.0; self.nodes];
        // Rows without a force change add nothing (the unloaded margin);
        // the solved nodes of the loaded rows are one contiguous range.
        let half = self.solved.len() / self.tyre.grid.rows();
        let loaded = crate::tyre::loaded_rows(&fb, cols);
        let span = loaded.start * half..loaded.end * half;
        let fb_solved: Vec<f64> = self.solved[span.clone()].iter().map(|&j| fb[j]).collect();
        for (u, &i) in self.solved.iter().enumerate() {
            let row = &self.solver.matrix_row(u)[span.clone()];
            let product = crate::contact::dense::dot(row, &fb_solved);
            dynamic[i] = history[i] + product;
            if let Some(m) = &self.mirror {
                dynamic[m[i]] = history[m[i]] + product;
            }
        }
        for i in 0..self.nodes {
            self.belt_m[i] = self.tyre.belt_static_m[i] + dynamic[i];
            self.tip_m[i] = self.tyre.undeformed_height_m[i] + self.belt_m[i] + compression[i];
        }
        self.belt = propagated;
        self.previous_compression_m = prev_c;
        self.compression_m = compression;
        self.previous_indentation_m = std::mem::replace(&mut self.indentation_m, indentation);
        self.force_n = force;
        self.step = step;
        let edge = (nt * cols).min(self.nodes);
        let edge_force_n =
            self.force_n[..edge].iter().sum::<f64>() + self.force_n[self.nodes - edge..].iter().sum::<f64>();
        StepReport {
            iterations: sol.iterations,
            residual_m: sol.residual_m,
            converged: sol.converged,
            total_force_n: self.force_n.iter().sum(),
            belt_damping_j,
            tread_damping_j,
            edge_force_n,
            road_work_j,
            road_damping_j,
            road_exported_j,
        }
    }
}

/// A nodes × nodes matrix (row-major) restricted to the solved nodes, with
/// each column's mirror added when the problem is symmetric: what a force
/// on a solved node and on its mirror together do at each solved node.
fn over_solved(full: &[f64], nodes: usize, solved: &[usize], mirror: Option<&[usize]>) -> Vec<f64> {
    solved
        .iter()
        .flat_map(|&i| {
            solved.iter().map(move |&j| {
                let direct = full[i * nodes + j];
                mirror.map_or(direct, |m| direct + full[i * nodes + m[j]])
            })
        })
        .collect()
}
