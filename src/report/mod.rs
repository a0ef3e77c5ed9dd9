//! Stage 3: the report the user reads, shared by the CLI's `--json`, the
//! wasm façade and the page. Flat fields with units in their names, so that
//! the same object is a table row, a JSON answer and a test fixture.
//!
//! One module a job: [`any`] (a file of either shape, the one entry of
//! the wasm façade), [`request`] (what a run is asked), [`metrics`] (the
//! texture report), [`run`] (the run, its grid retry and caches),
//! [`surface`] (area scans through the same pipeline), [`road_fit`].

pub mod any;
pub mod metrics;
pub mod request;
pub mod road_fit;
pub mod run;
pub mod surface;

pub use any::*;
pub use metrics::*;
pub use request::*;
pub use road_fit::*;
pub use run::*;
pub use surface::*;
