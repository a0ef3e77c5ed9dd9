//! One entry per job for a file of either shape, a profile or an area
//! scan: the reader tells which ([`crate::profile::shape_of`]), and the
//! file goes through its path of the one pipeline. The wasm façade and the
//! page's worker call these, so neither branches on the shape.

use serde::Serialize;

use crate::error::Error;
use crate::rolling::{Progress, RunResult};

use super::metrics::{analyse_file, MetricsReport};
use super::request::{AnalysisRequest, RrcRequest};
use super::run::{rolling_resistance, RrcReport};
use super::surface::{
    analyse_surface_file, is_area_scan, rolling_resistance_surface, SurfaceMetricsReport, SurfaceRrcReport,
};

/// The metrics of a file: a profile's or an area scan's (`areal` set), as
/// the same JSON as each report alone.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum FileMetrics {
    Line(Box<MetricsReport>),
    Area(Box<SurfaceMetricsReport>),
}

/// The metrics and rolling resistance of a file, either shape.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum FileRrc {
    Line(Box<RrcReport>),
    Area(Box<SurfaceRrcReport>),
}

impl FileRrc {
    /// The run's result, whichever shape the file had.
    pub fn result_mut(&mut self) -> &mut RunResult {
        match self {
            FileRrc::Line(r) => &mut r.result,
            FileRrc::Area(r) => &mut r.result,
        }
    }
}

/// `texroll metrics` of a file of either shape.
pub fn analyse_any(bytes: &[u8], request: &AnalysisRequest) -> Result<FileMetrics, Error> {
    Ok(if is_area_scan(bytes) {
        FileMetrics::Area(Box::new(analyse_surface_file(bytes, request)?))
    } else {
        FileMetrics::Line(Box::new(analyse_file(bytes, request)?))
    })
}

/// `texroll rrc` of a file of either shape.
pub fn rolling_resistance_any(
    bytes: &[u8],
    request: &RrcRequest,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<FileRrc, Error> {
    Ok(if is_area_scan(bytes) {
        FileRrc::Area(Box::new(rolling_resistance_surface(bytes, request, progress)?))
    } else {
        FileRrc::Line(Box::new(rolling_resistance(bytes, request, progress)?))
    })
}
