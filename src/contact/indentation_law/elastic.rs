//! The seed's contact spring: the road element's force-indentation law
//! with no loss of its own (seed section 3.2, MODEL.md 3.2).

use super::{ContactMap, IndentationLaw};
use crate::contact::stiffness::ElementLaw;

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Elastic;

impl IndentationLaw for Elastic {
    fn state_len(&self) -> usize {
        0
    }

    fn map(&self, _state: &[f64]) -> ContactMap {
        ContactMap::ELASTIC
    }

    fn step_j(&self, _state: &mut [f64], _force_n: f64, _law: &ElementLaw) -> f64 {
        0.0
    }

    fn leaving_j(&self, _state: &[f64]) -> f64 {
        0.0
    }
}
