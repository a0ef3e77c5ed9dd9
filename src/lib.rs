//! texroll: road texture metrics and texture-induced rolling resistance.
//!
//! The pipeline, one module a stage: [`profile`] (bytes → profile) →
//! [`texture`] (profile → ISO 13473 metrics) → [`report`] (what the CLI and
//! the page show). The wasm façade (`wasm`) and the CLI (`src/bin/texroll.rs`)
//! only translate to and from these stages.

pub mod contact;
pub mod error;
pub mod profile;
pub mod report;
pub mod rolling;
pub mod texture;
pub mod tyre;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::Error;
pub use report::{analyse_file, AnalysisRequest, MetricsReport};
