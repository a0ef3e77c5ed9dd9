//! A road surface's FRF fitted for the page, at the tyre's own patch.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::tyre::{tyre_for, TyreSpec};

/// A road-surface FRF as `texroll road-fit` and the page take it: the fit
/// request, and the tyre whose patch gives the dissipation band.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct RoadFitPageRequest {
    pub fit: crate::pavement::RoadFitRequest,
    pub tyre: TyreSpec,
}

/// Reads and fits a road FRF ([`crate::pavement::analyse_frf`]) with the
/// band at the tyre's own smooth-road patch length, at its speed and load,
/// and the continuum check at its element and block lengths.
pub fn road_fit(bytes: &[u8], request: &RoadFitPageRequest) -> Result<crate::pavement::RoadFitReport, Error> {
    request.tyre.validate()?;
    let tyre = tyre_for(&request.tyre)?;
    let fit = crate::pavement::RoadFitRequest {
        patch_length_m: crate::tyre::footprint::footprint(&tyre).patch_length_mm * 1e-3,
        speed_kmh: request.tyre.operating_point.speed_kmh,
        element_length_m: tyre.grid.element_length_m,
        ..request.fit
    };
    crate::pavement::analyse_frf(bytes, &fit)
}
