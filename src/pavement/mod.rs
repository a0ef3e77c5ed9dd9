//! The road's own dynamics (issue 14): a flexible surface measured with a
//! shaker, fitted to the report's model, and carried into the contact run.
//!
//! The stages, one module each: [`frf`] reads a measured frequency response
//! → [`fit`] fits [`model`]'s one- or two-mass model to it →
//! [`dissipation`] gives the power the road takes per unit force and its
//! band mean over the patch's frequencies → [`element`] steps the fitted
//! road under each contact element of the run → [`continuum`] says where a
//! local (per-element) road stands against an elastic half-space.

pub mod analysis;
pub mod continuum;
pub mod dissipation;
pub mod element;
pub mod example;
pub mod fit;
pub mod frf;
pub mod model;
pub mod support;

pub use analysis::{analyse_frf, flexible_road_from_json, RoadFitReport, RoadFitRequest};
pub use fit::{fit_frf, FitOptions, FitReport};
pub use frf::{read_frf, FrfReading, MeasuredFrf, Quantity};
pub use model::{ModelKind, PavementModel};
pub use support::{FlexibleSupport, RigidRoad, RoadSupport};

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// A flexible road as the contact run takes it: a fitted model of a shaker
/// measurement and the plate it was measured through.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlexibleRoad {
    /// The model as measured through the plate (m1 included; the run drops
    /// it: the rig does not ride on the road under a tyre).
    pub model: PavementModel,
    /// The plate's loaded area, m²: a local layer's stiffness, damping and
    /// mass per area are the plate's over it.
    pub plate_area_m2: f64,
}

impl FlexibleRoad {
    pub fn validate(&self) -> Result<(), Error> {
        use crate::request::check;
        check("run.flexible_road.plate_area_m2", self.plate_area_m2)?;
        let m = &self.model;
        check("run.flexible_road.model.stiffness_n_per_m", m.stiffness_n_per_m)?;
        check("run.flexible_road.model.damping_ns_per_m", m.damping_ns_per_m)?;
        check("run.flexible_road.model.m1_kg", m.m1_kg)?;
        if m.kind == ModelKind::TwoMass {
            check("run.flexible_road.model.m2_kg", m.m2_kg)?;
        }
        Ok(())
    }

    /// The plate's radius, m, and the half-space modulus E* = k_static/(2a)
    /// that gives the plate its measured static stiffness ([`continuum`]).
    pub fn plate_radius_m(&self) -> f64 {
        (self.plate_area_m2 / std::f64::consts::PI).sqrt()
    }
    pub fn half_space_modulus_pa(&self) -> f64 {
        self.model.road_static_stiffness_n_per_m() / (2.0 * self.plate_radius_m())
    }

    /// The local road against the half-space on a run's force maps.
    pub fn continuum_on_run(
        &self,
        grid: &crate::tyre::ContactGrid,
        maps: &[Vec<f64>],
    ) -> Option<continuum::ContinuumRun> {
        let area = grid.element_length_m * grid.column_pitch_m;
        let compliance = self.plate_area_m2 / (area * self.model.road_static_stiffness_n_per_m());
        continuum::continuum_on_maps(
            maps,
            &grid.row_x_m,
            &grid.column_y_m,
            (grid.element_length_m / 2.0, grid.column_pitch_m / 2.0),
            compliance,
            self.half_space_modulus_pa(),
        )
    }

    /// The road under `nodes` elements of `element_area_m2` each, stepped by `dt_s`.
    pub fn support(&self, element_area_m2: f64, dt_s: f64, nodes: usize) -> FlexibleSupport {
        FlexibleSupport::new(self.element_road(element_area_m2, dt_s), nodes)
    }

    /// The road under one element of `element_area_m2`, stepped by `dt_s`.
    pub fn element_road(&self, element_area_m2: f64, dt_s: f64) -> element::ElementRoad {
        element::element_road(&self.model, self.plate_area_m2, element_area_m2, dt_s)
    }
}
