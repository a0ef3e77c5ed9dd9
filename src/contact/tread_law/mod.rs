//! The tread element's law over one time step, one law per file behind
//! [`TreadLaw`] (as rustfft keeps one algorithm per file behind `Fft`): the
//! seed's spring-damper ([`SpringDamper`], eq. 3.8) and the viscoelastic
//! Kelvin chain ([`KelvinChainLaw`], issue 11). The stepper and the steady
//! smooth-road solve call the trait and hold no branch on the law.
//!
//! Every law keeps the element's compression affine in the step's held
//! force, c = a F + b, so the contact solver takes any of them unchanged
//! (src/contact/solver.rs): `a` is [`TreadLaw::step_compliance_m_per_n`],
//! `b` what the element's own history carries ([`TreadLaw::carried_m`]).
//! A law's internal state (a chain's units' creep) travels with its element
//! through the patch, [`TreadLaw::state_len`] values a node.

mod kelvin_chain;
mod spring_damper;

pub use kelvin_chain::KelvinChainLaw;
pub use spring_damper::SpringDamper;

/// A tread element's law over one step of held force (module docs).
pub trait TreadLaw: std::fmt::Debug + Send + Sync {
    /// State values each element carries (0 for a law with none but its
    /// compression).
    fn state_len(&self) -> usize;
    /// a in c = a F + b over one step, m/N.
    fn step_compliance_m_per_n(&self) -> f64;
    /// b: the compression the element's history leaves at the step's end
    /// with no force, m, from its compression one step before and its state.
    fn carried_m(&self, previous_compression_m: f64, state: &[f64]) -> f64;
    /// A loaded element's step: the energy its losses take over the step,
    /// J, from its compression one step before to `compression_m` under the
    /// held `force_n`; its state advanced to the step's end.
    fn step_j(&self, state: &mut [f64], previous_compression_m: f64, compression_m: f64, force_n: f64) -> f64;
    /// The energy an element leaving the grid still holds, J: unloaded
    /// behind the tyre, it is dissipated there.
    fn stored_j(&self, state: &[f64]) -> f64;
    /// The compression a unit force held m steps earlier leaves now, m/N:
    /// the kernel T[r][r − m n_t] of a steady state (src/rolling/steady.rs),
    /// `a` at m = 0.
    fn steady_kernel_m_per_n(&self, m: usize) -> f64;
    /// The losses' power in a steady state, W, from each node's force and
    /// compression, the nodes of one element's path `stride` apart (each
    /// element enters undeformed at the first).
    fn steady_power_w(&self, force_n: &[f64], compression_m: &[f64], stride: usize) -> f64;
}
