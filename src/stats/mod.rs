//! Stage: statistics across surfaces: least-squares and robust lines,
//! regressions on two variables, correlation matrices with a
//! multiple-comparison correction, the model against measurements, and the
//! band studies.

pub mod bands;
pub mod correlation;
pub mod model_check;
pub mod partial;
pub use crate::util::random;
pub mod regression;
pub mod robust;
pub mod table;

pub use regression::{linear_fit, LinearFit};
