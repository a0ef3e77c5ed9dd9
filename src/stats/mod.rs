//! Stage: statistics across surfaces (regressions; band studies and sweeps
//! to come, issue 6).

pub mod bands;
pub mod regression;
pub mod table;

pub use regression::{linear_fit, LinearFit};
