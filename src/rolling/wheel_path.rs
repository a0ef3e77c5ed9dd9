//! Where the tyre runs on an area scan, and which of its lines lie under
//! each tread column.
//!
//! The wheel path is the lateral position of the tread's centre line in the
//! scan's y, by default the scan's centre. Tread column c, centred at y_c
//! from the tread's centre and one column pitch wide, takes the scan lines
//! whose y lies within its width: their points together are the area under
//! each of its elements, whose bearing area the contact law is built from
//! ([`super::Road::from_column_strips`]). Averaging the lines into one
//! would smooth the texture across before the contact sees it, and a
//! line's bearing length is not the area's bearing area: a stone's flank
//! beside the line carries load the line does not show. A scan coarser
//! than the pitch has no line within some columns; those take the line
//! nearest their centre.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::profile::Surface;

/// The lines under one tread column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnStrip {
    /// Centre of the column in the scan's y, mm.
    pub y_mm: f64,
    /// Indices of the scan lines under it.
    pub lines: Vec<usize>,
}

/// The tyre's path on an area scan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelPath {
    /// The tread's centre line in the scan's y, mm.
    pub centre_mm: f64,
    pub columns: Vec<ColumnStrip>,
}

/// The strips under the columns of a tread whose column centres are
/// `column_y_m` (any origin) and pitch `pitch_m`, its centre line at
/// `centre_m` in the scan's y (`None`: the scan's centre).
pub fn wheel_path(
    surface: &Surface,
    column_y_m: &[f64],
    pitch_m: f64,
    centre_m: Option<f64>,
) -> Result<WheelPath, Error> {
    let (y0, dy, ny) = (surface.y0_m, surface.spacing_y_m, surface.ny);
    let centre = centre_m.unwrap_or(y0 + surface.width_m() / 2.0);
    if !centre.is_finite() {
        return Err(Error::parameter(
            "wheel_path_mm",
            centre * 1e3,
            "must be a finite number",
        ));
    }
    let tread_centre = column_y_m.iter().sum::<f64>() / column_y_m.len().max(1) as f64;
    let (lo, hi) = (
        centre + column_y_m.iter().cloned().fold(f64::INFINITY, f64::min) - tread_centre - pitch_m / 2.0,
        centre + column_y_m.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - tread_centre + pitch_m / 2.0,
    );
    let (scan_lo, scan_hi) = (y0 - dy / 2.0, y0 + surface.width_m() + dy / 2.0);
    if lo < scan_lo - 1e-9 || hi > scan_hi + 1e-9 {
        return Err(Error::parameter(
            "wheel_path_mm",
            format!("{:.1}", centre * 1e3),
            format!(
                "the tread spans {:.1}-{:.1} mm there, outside the scan's {:.1}-{:.1} mm: the scan must be {:.0} mm wide at least, \
                 and the path at least half that from its edges",
                lo * 1e3,
                hi * 1e3,
                scan_lo * 1e3,
                scan_hi * 1e3,
                (hi - lo) * 1e3
            ),
        ));
    }
    let columns = column_y_m
        .iter()
        .map(|&yc| {
            let y = centre + yc - tread_centre;
            let within: Vec<usize> = (0..ny)
                .filter(|&j| {
                    let yj = y0 + j as f64 * dy;
                    yj >= y - pitch_m / 2.0 && yj < y + pitch_m / 2.0
                })
                .collect();
            let lines = if within.is_empty() {
                vec![(((y - y0) / dy).round().clamp(0.0, (ny - 1) as f64)) as usize]
            } else {
                within
            };
            ColumnStrip { y_mm: y * 1e3, lines }
        })
        .collect();
    Ok(WheelPath {
        centre_mm: centre * 1e3,
        columns,
    })
}
