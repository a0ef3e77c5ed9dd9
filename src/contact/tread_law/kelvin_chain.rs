//! The viscoelastic tread element: a generalized Kelvin chain fitted to a
//! constant loss factor ([`crate::contact::viscoelastic`], Tschoegl 1989),
//! stepped exactly under held forces, its dashpots' dissipation in closed
//! form. Each element carries its units' creep through the patch.

use super::TreadLaw;
use crate::contact::viscoelastic::{ChainStep, KelvinChain};

#[derive(Debug, Clone, PartialEq)]
pub struct KelvinChainLaw {
    step: ChainStep,
    dt_s: f64,
}

impl KelvinChainLaw {
    /// The chain discretised for steps of `dt_s`.
    pub fn new(chain: &KelvinChain, dt_s: f64) -> KelvinChainLaw {
        KelvinChainLaw {
            step: chain.step(dt_s),
            dt_s,
        }
    }
}

impl TreadLaw for KelvinChainLaw {
    fn state_len(&self) -> usize {
        self.step.units()
    }

    fn step_compliance_m_per_n(&self) -> f64 {
        self.step.compliance_m_per_n
    }

    /// b = Σ eᵢ xᵢ: the units' creep decays; the compression before adds
    /// nothing of its own.
    fn carried_m(&self, _previous_compression_m: f64, state: &[f64]) -> f64 {
        self.step.carried_m(state)
    }

    fn step_j(&self, state: &mut [f64], _previous_compression_m: f64, _compression_m: f64, force_n: f64) -> f64 {
        let energy = self.step.dissipation_j(state, force_n);
        self.step.advance(state, force_n);
        energy
    }

    fn stored_j(&self, state: &[f64]) -> f64 {
        self.step.stored_j(state)
    }

    /// a at m = 0, then Σ Jᵢ(1 − eᵢ) eᵢ^m.
    fn steady_kernel_m_per_n(&self, m: usize) -> f64 {
        if m == 0 {
            return self.step.compliance_m_per_n;
        }
        self.step
            .gain
            .iter()
            .zip(&self.step.decay)
            .map(|(g, e)| g * e.powi(m as i32))
            .sum()
    }

    /// Each element's units crept from zero at entry, step by step, and
    /// what they hold when it leaves the grid is dissipated behind it.
    fn steady_power_w(&self, force_n: &[f64], _compression_m: &[f64], stride: usize) -> f64 {
        let n = force_n.len();
        let mut energy = 0.0;
        for start in 0..stride.min(n) {
            let mut creep = vec![0.0; self.step.units()];
            for u in (start..n).step_by(stride) {
                energy += self.step.dissipation_j(&creep, force_n[u]);
                self.step.advance(&mut creep, force_n[u]);
            }
            energy += self.step.stored_j(&creep);
        }
        energy / self.dt_s
    }
}
