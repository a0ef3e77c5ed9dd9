//! Stage: the contact subsystem at every potential contact node (seed
//! section 3.5, figs. 3.5-3.6): the road element's nonlinear contact spring
//! ([`stiffness`]) and its loss law ([`indentation_law`]), the tread
//! spring-damper ([`tread`]) and the equilibrium of both with the belt in
//! each time step ([`solver`], with [`krylov`] for its Newton systems).

pub mod dense;
pub mod indentation_law;
pub mod krylov;
pub mod solver;
pub mod stiffness;
pub mod tread;
pub mod tread_law;
pub mod viscoelastic;

pub use indentation_law::{ContactMap, IndentationLaw};
pub use solver::{NewtonFactors, StepProblem, StepSolution, StepSolver};
pub use stiffness::{ContactLaw, ElementLaw};
pub use tread::{IndentationLoss, TreadLoss, TreadParams};
pub use tread_law::TreadLaw;
