//! Errors that cross the public API. Every message names the line, field or
//! parameter at fault, so that the CLI and the page can show it verbatim.

use thiserror::Error;

/// Anything that can go wrong between bytes in and numbers out.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The input file could not be turned into a profile.
    #[error("{0}")]
    Read(#[from] crate::profile::ReadError),
    /// A parameter is outside its documented range.
    #[error("parameter `{name}` = {value}: {reason}")]
    Parameter {
        name: &'static str,
        value: String,
        reason: String,
    },
    /// The profile was read but is unusable for the requested analysis.
    #[error("{0}")]
    Analysis(String),
    /// The caller cancelled a long computation.
    #[error("cancelled")]
    Cancelled,
}

impl Error {
    pub(crate) fn parameter(name: &'static str, value: impl ToString, reason: impl Into<String>) -> Self {
        Error::Parameter {
            name,
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Checks that a parameter is finite and inside `[lo, hi]`; the range is the
/// documented limit of the parameter (README, "Limits").
pub(crate) fn check_range(name: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64, Error> {
    if !value.is_finite() {
        return Err(Error::parameter(name, value, "must be a finite number"));
    }
    if value < lo || value > hi {
        return Err(Error::parameter(name, value, format!("must lie between {lo} and {hi}")));
    }
    Ok(value)
}
