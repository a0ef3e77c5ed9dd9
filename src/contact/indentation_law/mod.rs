//! The local indentation's loss law: how the tread rubber under each
//! element, indented by the road element's stones ([`super::stiffness`]),
//! loses energy (issue 29). One law per file behind [`IndentationLaw`], as
//! [`super::tread_law`] keeps the element's: the seed's elastic contact
//! spring ([`Elastic`], MODEL.md 3.2) and the tread compound's viscoelastic
//! indentation ([`LeeRadok`]).
//!
//! A law changes the contact force of a step from the elastic law's f(δ) to
//! F = (f(δ) − β)/α where f(δ) > β, else 0 ([`ContactMap`]): α and β come
//! from the element's own loading history, which travels with it through
//! the patch ([`IndentationLaw::state_len`] values a node). So the contact
//! solver keeps one monotone law per node (src/contact/solver.rs).

mod elastic;
mod lee_radok;

pub use elastic::Elastic;
pub use lee_radok::LeeRadok;

use super::stiffness::ElementLaw;

/// The contact force of one node over one step from the elastic law's
/// force f at its indentation: F = (f − β)/α where f > β, else 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMap {
    /// 1/α: the step's share of the elastic force, −.
    pub gain: f64,
    /// β: the elastic force the element's past creep already holds, N.
    pub offset_n: f64,
}

impl ContactMap {
    /// The map of an elastic contact: F = f.
    pub const ELASTIC: ContactMap = ContactMap {
        gain: 1.0,
        offset_n: 0.0,
    };

    /// (F, dF/dδ) from the elastic law's (f, df/dδ): zero until f passes β,
    /// where the stone meets the dent the rubber has not yet recovered.
    pub fn force_and_slope(&self, (f, k): (f64, f64)) -> (f64, f64) {
        if f > self.offset_n {
            ((f - self.offset_n) * self.gain, k * self.gain)
        } else {
            (0.0, 0.0)
        }
    }

    /// The elastic law's force f at which the contact carries `force_n`.
    pub fn elastic_force_n(&self, force_n: f64) -> f64 {
        force_n / self.gain + self.offset_n
    }
}

/// A loss law of the local indentation over one step of held force.
pub trait IndentationLaw: std::fmt::Debug + Send + Sync {
    /// State values each element carries (0 for the elastic spring).
    fn state_len(&self) -> usize;
    /// The step's contact map of an element whose state is `state`.
    fn map(&self, state: &[f64]) -> ContactMap;
    /// A solid element's step under the held `force_n` (zero out of
    /// contact) on its road element's `law`: the losses it books over the
    /// step, J; its state advanced to the step's end.
    fn step_j(&self, state: &mut [f64], force_n: f64, law: &ElementLaw) -> f64;
    /// The losses an element leaving the grid adds, J: what it lost over its
    /// passage and not yet booked, and what it still holds (unloaded behind
    /// the tyre, it is dissipated there).
    fn leaving_j(&self, state: &[f64]) -> f64;
}
