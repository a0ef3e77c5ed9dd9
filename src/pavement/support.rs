//! The road under the contact elements as the stepper advances it: a law of
//! the road is a type behind [`RoadSupport`] that owns its elements' state
//! (it moves with the tread element over it, n_t rows a step).
//!
//! - [`RigidRoad`]: no deflection, no compliance, no energy (the seed's road).
//! - [`FlexibleSupport`]: the fitted road under each element
//!   ([`super::element::ElementRoad`], docs/model.md "Flexible road"),
//!   stepped exactly for forces held over a step, in series with the tread.

use super::element::{ElementRoad, ElementState, STATES};

/// A road law under the grid's nodes, stepped with the tyre.
pub trait RoadSupport: Send + Sync {
    /// Moves the elements on by `shift` nodes: new ones enter at rest at the
    /// leading edge, the last `shift` leave. Returns the energy the leaving
    /// ones still hold, J: they come to rest behind the tyre, so all of it
    /// is dissipated there.
    fn begin_step(&mut self, shift: usize) -> f64;
    /// Deflection (down) at the step's end that the past alone causes at
    /// `node`, m: the known part of the road's top in the step's equilibrium.
    fn history_m(&self, node: usize) -> f64;
    /// Deflection at a step's end per newton held over it, m/N: in series
    /// with the tread's step compliance.
    fn step_compliance_m_per_n(&self) -> f64;
    /// Ends the step with the contact forces held over it. Returns the
    /// forces' work on the road (F Δw exactly, for held forces) and, with
    /// `energy`, the dampers' dissipation, J.
    fn end_step(&mut self, force_n: &[f64], energy: bool) -> (f64, f64);
    /// Static compliance of one element, m/N (in series with the tread
    /// spring in the quasi-static start).
    fn static_compliance_m_per_n(&self) -> f64;
    /// Energy stored in the elements under the grid, J.
    fn stored_energy_j(&self) -> f64;
    /// Current deflection (down) at `node`, m: the road's top is p − w.
    fn deflection_m(&self, node: usize) -> f64;
}

/// The rigid road: the seed's model.
#[derive(Debug, Clone, Copy, Default)]
pub struct RigidRoad;

impl RoadSupport for RigidRoad {
    fn begin_step(&mut self, _shift: usize) -> f64 {
        0.0
    }
    fn history_m(&self, _node: usize) -> f64 {
        0.0
    }
    fn step_compliance_m_per_n(&self) -> f64 {
        0.0
    }
    fn end_step(&mut self, _force_n: &[f64], _energy: bool) -> (f64, f64) {
        (0.0, 0.0)
    }
    fn static_compliance_m_per_n(&self) -> f64 {
        0.0
    }
    fn stored_energy_j(&self) -> f64 {
        0.0
    }
    fn deflection_m(&self, _node: usize) -> f64 {
        0.0
    }
}

/// A flexible road: one fitted element under each node.
#[derive(Debug, Clone)]
pub struct FlexibleSupport {
    element: ElementRoad,
    state: Vec<ElementState>,
    deflection_m: Vec<f64>,
    /// The state and deflection each node's element had before this step
    /// (shifted with it), and the deflection the past causes at its end.
    previous_state: Vec<ElementState>,
    previous_deflection_m: Vec<f64>,
    history_m: Vec<f64>,
}

impl FlexibleSupport {
    pub fn new(element: ElementRoad, nodes: usize) -> Self {
        FlexibleSupport {
            element,
            state: vec![[0.0; STATES]; nodes],
            deflection_m: vec![0.0; nodes],
            previous_state: vec![[0.0; STATES]; nodes],
            previous_deflection_m: vec![0.0; nodes],
            history_m: vec![0.0; nodes],
        }
    }
}

impl RoadSupport for FlexibleSupport {
    fn begin_step(&mut self, shift: usize) -> f64 {
        let nodes = self.state.len();
        let kept = nodes.saturating_sub(shift);
        let p = &self.element;
        self.previous_state.fill([0.0; STATES]);
        self.previous_state[shift..].copy_from_slice(&self.state[..kept]);
        self.previous_deflection_m.fill(0.0);
        self.previous_deflection_m[shift..].copy_from_slice(&self.deflection_m[..kept]);
        for (h, s) in self.history_m.iter_mut().zip(&self.previous_state) {
            *h = p.deflection_m(&p.propagate(s));
        }
        self.state[kept..].iter().map(|s| p.stored_energy_j(s)).sum()
    }
    fn history_m(&self, node: usize) -> f64 {
        self.history_m[node]
    }
    fn step_compliance_m_per_n(&self) -> f64 {
        self.element.step_compliance_m_per_n
    }
    fn end_step(&mut self, force_n: &[f64], energy: bool) -> (f64, f64) {
        let p = &self.element;
        let (mut work_j, mut damping_j) = (0.0, 0.0);
        for (i, &f) in force_n.iter().enumerate() {
            if energy {
                damping_j += p.damping_energy_j(&self.previous_state[i], f);
            }
            self.state[i] = p.step(&self.previous_state[i], f);
            self.deflection_m[i] = p.deflection_m(&self.state[i]);
            work_j += f * (self.deflection_m[i] - self.previous_deflection_m[i]);
        }
        (work_j, damping_j)
    }
    fn static_compliance_m_per_n(&self) -> f64 {
        self.element.static_compliance_m_per_n()
    }
    fn stored_energy_j(&self) -> f64 {
        self.state.iter().map(|s| self.element.stored_energy_j(s)).sum()
    }
    fn deflection_m(&self, node: usize) -> f64 {
        self.deflection_m[node]
    }
}
