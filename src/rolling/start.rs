//! Where load control starts: the road offset that carries the load in the
//! quasi-static contact of the rolling tyre on the texture.
//!
//! Load control (seed section 3.5) adjusts the road's height until the mean
//! contact force over a window of whole road periods equals the load. Each
//! window is about a revolution of simulation, so a first offset that
//! misses the load costs a whole extra window. The smooth-road statics put
//! the road's mean plane where the smooth road was; on texture the tread
//! rests on the peaks, and the offset that carries the load follows from
//! the texture's bearing under the tyre. Here it is found from the steady
//! (rolling) compliance of the belt, C = ∫₀^∞ g dt
//! ([`crate::tyre::BeltModes::static_compliance`]), the tread springs and the
//! road elements' contact laws: at each of a few road positions the static
//! equilibrium
//!
//! ```text
//! δ = p − h₀ − C F − F/k,   F = f(δ)   (the step equation with G1 → C, d → 0)
//! ```
//!
//! is solved by the step solver, and the offset is moved by a secant on
//! the mean of ΣF over the positions. What it leaves out is the dynamics of
//! the belt and the tread between the positions; the dynamic windows then
//! correct the rest, starting from the tangent stiffness found here.

use crate::contact::{NewtonFactors, StepProblem, StepSolution, StepSolver};
use crate::error::Error;

use super::stepper::Stepper;
use super::Road;

/// Road positions averaged over.
const POSITIONS: usize = 16;
/// Relative error of the quasi-static mean force the secant stops at.
const TOLERANCE: f64 = 1e-3;
const MAX_SECANT_STEPS: usize = 8;
/// The coarse level of the static Newton systems' column blocks: each
/// column's load and its pitch along the rows
/// ([`StepSolver::with_coarse_rows`]). The steady compliance couples the
/// columns far more than a step's G1 does (the belt's whole deflection
/// under the load), and the blocks alone leave that to GMRES: on the
/// default area the first system at every position took more products
/// than a factorisation (docs/performance.md, "The quasi-static start
/// without factorisations, and the steps on two cores"). With this level
/// none needs one.
const COARSE_ROW_POLYNOMIALS: usize = 2;

/// The start of load control.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartOffset {
    /// Height of the road's mean plane above the tread's lowest point, m.
    pub offset_m: f64,
    /// d(mean ΣF)/d(offset) there, N/m.
    pub stiffness_n_per_m: f64,
    /// Static solves that missed the solver's tolerance (0 for a start to
    /// trust; load control falls back to the smooth-road estimate otherwise).
    pub unconverged_solves: usize,
    /// Newton systems of the static solves that were factored rather than
    /// solved by GMRES on the column blocks (a diagnostic: the coarse
    /// level should leave none on an area).
    pub factorisations: usize,
}

/// The quasi-static contact of a stepper's tyre on its road (module docs),
/// at a set of road positions (steps of the run).
pub(super) struct QuasiStatic {
    solver: StepSolver,
    /// w_static − C F_init over the solved nodes, m.
    belt_base_m: Vec<f64>,
    /// Last indentations at each position (warm starts).
    warm: Vec<Option<Vec<f64>>>,
    /// Last Newton factors at each position, where a system there had to
    /// be factored (the column blocks with their coarse level leave none
    /// on the areas measured): the secant's next offset moves the contact
    /// a little, so they precondition its first Newton systems
    /// ([`StepSolver::solve_reusing`]).
    factors: Vec<NewtonFactors>,
    steps: Vec<i64>,
    unconverged: usize,
    factorisations: usize,
}

impl QuasiStatic {
    pub(super) fn new(st: &Stepper) -> Self {
        let c = st.solved_static_compliance();
        let n = st.solved_nodes().len();
        let belt_base_m = st.steady_belt_base_m(&c);
        QuasiStatic {
            solver: StepSolver::new(c, n, 1e-10)
                .with_column_blocks(st.solved_columns())
                .with_coarse_rows(COARSE_ROW_POLYNOMIALS)
                .with_separable(st.solved_static_separable()),
            belt_base_m,
            warm: Vec::new(),
            factors: Vec::new(),
            steps: Vec::new(),
            unconverged: 0,
            factorisations: 0,
        }
    }

    /// Averages over these steps from now on (the warm starts carry over:
    /// neighbouring windows of a road have similar contact).
    pub(super) fn at_steps(&mut self, steps: Vec<i64>) {
        self.warm.resize(steps.len(), None);
        // Factors are of the old positions' contact: not carried over.
        self.factors = (0..steps.len()).map(|_| NewtonFactors::default()).collect();
        self.steps = steps;
    }

    /// `POSITIONS` steps spread over one pass of the whole road.
    fn around_the_road(&mut self, st: &Stepper, road: &Road) {
        let nt = st.tyre().spec.grid.nt as i64;
        let elements = road.elements() as i64;
        self.at_steps(
            (0..POSITIONS as i64)
                .map(|j| (j * elements / (POSITIONS as i64 * nt)).max(0))
                .collect(),
        );
    }

    /// Mean total contact force over the positions at `offset_m`, N. The
    /// positions are independent static problems, solved on all cores
    /// ([`crate::parallel`]) and summed in their order, so the result is
    /// that of solving them one after another.
    fn mean_force(&mut self, st: &Stepper, offset_m: f64) -> f64 {
        let jobs: Vec<(i64, Option<Vec<f64>>, std::sync::Mutex<NewtonFactors>)> = self
            .steps
            .iter()
            .copied()
            .zip(self.warm.drain(..))
            .zip(self.factors.drain(..))
            .map(|((s, w), f)| (s, w, std::sync::Mutex::new(f)))
            .collect();
        let solutions = crate::parallel::map_on_all_cores(&jobs, |(step, warm, factors)| {
            // Each job is one position's and taken once: the lock is never
            // contended, and poisoned only by a panic that ends the map.
            let mut factors = factors.lock().unwrap_or_else(|p| p.into_inner());
            self.solve_at(st, *step, offset_m, warm.as_deref(), &mut factors)
        });
        self.factors = jobs
            .into_iter()
            .map(|(_, _, f)| f.into_inner().unwrap_or_else(|p| p.into_inner()))
            .collect();
        let mut total = 0.0;
        for sol in solutions {
            self.unconverged += usize::from(!sol.converged);
            self.factorisations += sol.factorisations;
            total += st.mirror_weight() * sol.force_n.iter().sum::<f64>();
            self.warm.push(Some(sol.indentation_m));
        }
        total / self.steps.len().max(1) as f64
    }

    /// The static contact at the road position of `step`, the road's mean
    /// plane at `offset_m`, from the indentations `warm` of an earlier
    /// solve there if any.
    fn solve_at(
        &self,
        st: &Stepper,
        step: i64,
        offset_m: f64,
        warm: Option<&[f64]>,
        factors: &mut NewtonFactors,
    ) -> StepSolution {
        let tyre = st.tyre();
        let k = st.tread().stiffness_n_per_m;
        let (solid, e, laws) = st.solid_nodes_at(step, offset_m, |u, i, p| {
            p - tyre.undeformed_height_m[i] - self.belt_base_m[u]
        });
        // A flexible road's static compliance in series with the tread.
        let compliance = vec![1.0 / k + st.road_static_compliance_m_per_n(); solid.len()];
        let guess = match warm {
            Some(g) if g.len() == solid.len() => g.to_vec(),
            _ => self.smooth_road_guess(st, &solid, &e, &compliance),
        };
        let problem = StepProblem {
            nodes: &solid,
            e_m: &e,
            tread_compliance_m_per_n: &compliance,
            laws: &laws,
            maps: None,
        };
        self.solver.solve_reusing(&problem, &guess, factors)
    }

    /// A first guess at a position's indentations: those the smooth-road
    /// forces leave on this road, δ = e − (C + a) F_init over the solid
    /// nodes (the step equation of the module docs with F = F_init). The
    /// free gaps δ = e lack the belt's deflection under the whole load;
    /// from here Newton has only the texture's local contact to find (on
    /// the generated macrotexture 7 iterations a position in the first
    /// secant step, against 9 from the free gaps). The solution is the same
    /// to the solver's tolerance.
    fn smooth_road_guess(&self, st: &Stepper, solid: &[usize], e: &[f64], compliance: &[f64]) -> Vec<f64> {
        let f_init = &st.tyre().f_init_n;
        let force: Vec<f64> = solid.iter().map(|&v| f_init[st.solved_nodes()[v]]).collect();
        solid
            .iter()
            .enumerate()
            .map(|(r, &u)| {
                let belt = crate::contact::dense::gather_dot(self.solver.matrix_row(u), solid, &force);
                e[r] - belt - compliance[r] * force[r]
            })
            .collect()
    }

    /// The offset at which the mean force over the positions equals
    /// `target_n`, by a secant from `first_offset_m` with `stiffness` as
    /// its first slope.
    pub(super) fn offset_for(
        &mut self,
        st: &Stepper,
        target_n: f64,
        first_offset_m: f64,
        stiffness_n_per_m: f64,
    ) -> Result<StartOffset, Error> {
        let (before, factored_before) = (self.unconverged, self.factorisations);
        let mut stiffness = stiffness_n_per_m;
        let (mut o0, mut f0) = (first_offset_m, self.mean_force(st, first_offset_m));
        for _ in 0..MAX_SECANT_STEPS {
            if ((f0 - target_n) / target_n).abs() <= TOLERANCE {
                break;
            }
            let o1 = o0 + (target_n - f0) / stiffness;
            let f1 = self.mean_force(st, o1);
            let secant = (f1 - f0) / (o1 - o0);
            if secant.is_finite() && secant > 0.0 {
                stiffness = secant.clamp(0.2 * stiffness, 5.0 * stiffness);
            }
            (o0, f0) = (o1, f1);
        }
        if !o0.is_finite() {
            return Err(Error::Analysis(
                "the quasi-static start of load control found no finite road offset".into(),
            ));
        }
        Ok(StartOffset {
            offset_m: o0,
            stiffness_n_per_m: stiffness,
            unconverged_solves: self.unconverged - before,
            factorisations: self.factorisations - factored_before,
        })
    }
}

/// The offset at which the quasi-static mean force equals the load, found
/// by a secant from `first_offset_m` with the smooth-road stiffness
/// load / deflection as its first slope.
pub fn quasi_static_start(st: &Stepper, road: &Road, first_offset_m: f64) -> Result<StartOffset, Error> {
    let tyre = st.tyre();
    let load = tyre.spec.operating_point.load_n;
    let mut qs = QuasiStatic::new(st);
    qs.around_the_road(st, road);
    qs.offset_for(st, load, first_offset_m, load / tyre.deflection_m.max(1e-4))
}
