//! The tread compound's loss in the local indentation: the contact spring
//! made viscoelastic by the correspondence of Lee and Radok (J. Appl. Mech.
//! 27, 1960, 438-444).
//!
//! The contact law of a road element is proportional to the rubber's shear
//! modulus: F = μ Φ(δ), since every punch stiffness k(r, h) = 8μr[…] of
//! [`crate::contact::stiffness`] is (incompressible rubber, ν = ½, so μ is
//! its one modulus). For such a law Lee and Radok show that on a linear
//! viscoelastic solid, while the contact area does not shrink, the elastic
//! solution holds with 1/μ replaced by the creep compliance's hereditary
//! integral:
//!
//! ```text
//! Φ(δ(t)) = ∫₀ᵗ J(t − τ) dF(τ),   so   f(δ(t)) = ψ(t) = ∫₀ᵗ j(t − τ) dF(τ)
//! ```
//!
//! with f = μ_ref Φ the element's tabulated law and j = J/J_ref the creep
//! compliance in units of the table's. ψ is a pseudo-force: the force the
//! elastic table would need for the indentation the rubber has now. The
//! compound is the tread's ([`crate::contact::viscoelastic`]): a Kelvin
//! chain fitted to a constant loss factor η over 10 Hz-10 kHz, |j*| = 1 at
//! 316 Hz, so the table's μ is the modulus at 316 Hz. Under a force held
//! over a step, exactly (the chain's own step):
//!
//! ```text
//! ψ = α F + β,   α = j₀ + Σ jᵢ (1 − eᵢ),   β = Σ eᵢ xᵢ,   xᵢ ← eᵢ xᵢ + jᵢ (1 − eᵢ) F
//! ```
//!
//! so the contact force of the step is F = (f(δ) − β)/α where f(δ) > β and
//! zero below ([`super::ContactMap`]): a stone that meets a dent the rubber
//! has not yet recovered touches it only beyond the dent's depth f⁻¹(β).
//!
//! Its energy: there is no exact split of a nonlinear law's work into what
//! its units store and what they lose, but every element enters the grid at
//! rest and, unloaded behind the tyre, creeps back to rest without work. So
//! by the first law the net work the contact force does on its indentation
//! over the passage is what its rubber lost, and that is booked when it
//! leaves the grid ([`IndentationLaw::leaving_j`]). Within a step the force
//! is held: the creep's work F Δδ is exact, and the instantaneous spring's
//! jump at the step's start, from F_prev to F at the units' creep, is taken
//! along the law by the trapezoid (exact on a linear law, where the passage's
//! work equals the chain's dashpot dissipation in closed form).
//!
//! What is assumed: Lee and Radok's solution holds while the contact area
//! grows. Where it shrinks (Ting, J. Appl. Mech. 33, 1966, 845-854) the
//! same hereditary law is kept, an approximation of this option. The
//! memory is the rubber's, so it travels with the tread element (over the
//! same road element for the whole passage: there is no slip).

use super::{ContactMap, IndentationLaw};
use crate::contact::stiffness::ElementLaw;
use crate::contact::viscoelastic::{ChainStep, KelvinChain};

#[derive(Debug, Clone, PartialEq)]
pub struct LeeRadok {
    /// The compound's creep compliance in units of the table's, stepped.
    step: ChainStep,
}

impl LeeRadok {
    /// The compound of constant loss factor `loss_factor` over
    /// [`crate::contact::viscoelastic::FIT_BAND_HZ`], for steps of `dt_s`.
    pub fn constant_loss(loss_factor: f64, dt_s: f64) -> LeeRadok {
        LeeRadok::of_chain(&KelvinChain::constant_loss(1.0, loss_factor), dt_s)
    }

    /// A compound whose creep compliance, in units of the contact table's
    /// compliance (a chain of stiffness 1), is `chain`.
    pub fn of_chain(chain: &KelvinChain, dt_s: f64) -> LeeRadok {
        LeeRadok { step: chain.step(dt_s) }
    }

    fn units(&self) -> usize {
        self.step.units()
    }
}

impl IndentationLaw for LeeRadok {
    /// Each unit's creep xᵢ (N of pseudo-force), then the passage's work so
    /// far (J) and the force of the last step (N).
    fn state_len(&self) -> usize {
        self.units() + 2
    }

    fn map(&self, state: &[f64]) -> ContactMap {
        ContactMap {
            gain: 1.0 / self.step.compliance_m_per_n,
            offset_n: self.step.carried_m(&state[..self.units()]),
        }
    }

    /// Books nothing: the step's work joins the passage's (module docs).
    fn step_j(&self, state: &mut [f64], force_n: f64, law: &ElementLaw) -> f64 {
        let (creep, rest) = state.split_at_mut(self.units());
        let previous_force_n = rest[1];
        let held_n: f64 = creep.iter().sum();
        // The indentation the pseudo-force ψ gives, m (none for ψ ≤ 0).
        let dent = |pseudo_n: f64| law.indentation_for(pseudo_n);
        let instant = self.step.instant_compliance();
        let before_m = dent(instant * previous_force_n + held_n);
        let jumped_m = dent(instant * force_n + held_n);
        let end_m = dent(self.step.compliance_m_per_n * force_n + self.step.carried_m(creep));
        rest[0] += 0.5 * (previous_force_n + force_n) * (jumped_m - before_m) + force_n * (end_m - jumped_m);
        rest[1] = force_n;
        self.step.advance(creep, force_n);
        0.0
    }

    /// The passage's net work: unloaded behind the tyre the element comes to
    /// rest without work, so all of it was lost.
    fn leaving_j(&self, state: &[f64]) -> f64 {
        state[self.units()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_loss_factor_leaves_nearly_the_elastic_map() {
        let law = LeeRadok::constant_loss(0.02, 1e-4);
        let map = law.map(&vec![0.0; law.state_len()]);
        assert_eq!(map.offset_n, 0.0);
        // |j*| = 1 at 316 Hz; j₀ is the compliance at the highest rates.
        assert!(map.gain > 1.0 && map.gain < 1.2, "{map:?}");
    }
}
