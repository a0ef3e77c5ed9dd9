//! Areal texture parameters of an area scan, ISO 25178-2:2021 §4.1 (height
//! parameters): Sq, Sa, Ssk, Sku, Sp, Sv, Sz, on the scale-limited surface
//! after the F-operator. The F-operator here is the least-squares plane
//! (form removal, ISO 25178-2 §3.1.4, as ISO 13473-4 removes the slope of a
//! profile); no S- or L-filter beyond the scan's own sampling and extent.
//!
//! On the N points z_k of the levelled surface:
//! Sq = √(Σz²/N), Sa = Σ|z|/N, Ssk = Σz³/(N Sq³), Sku = Σz⁴/(N Sq⁴),
//! Sp = max z, Sv = |min z| (ISO 25178-2 defines Sv as the absolute value
//! of the lowest height), Sz = Sp + Sv.

use serde::{Deserialize, Serialize};

use crate::profile::Surface;

/// The height parameters of ISO 25178-2, mm (Ssk and Sku dimensionless;
/// `None` for a flat surface, whose Ssk and Sku are undefined).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArealParameters {
    pub sq_mm: f64,
    pub sa_mm: f64,
    pub ssk: Option<f64>,
    pub sku: Option<f64>,
    pub sp_mm: f64,
    pub sv_mm: f64,
    pub sz_mm: f64,
}

/// The residual of the heights about their least-squares plane
/// z = a + b i + c j over the grid indices (i along x, j across).
pub fn levelled(surface: &Surface) -> Vec<f64> {
    let (nx, ny) = (surface.nx, surface.ny);
    let z = &surface.heights_m;
    let n = (nx * ny) as f64;
    let (mi, mj) = ((nx as f64 - 1.0) / 2.0, (ny as f64 - 1.0) / 2.0);
    let mean = z.iter().sum::<f64>() / n;
    // On a full rectangular grid the index columns are orthogonal, so the
    // plane's slopes are separate one-dimensional fits.
    let (mut szi, mut sii, mut szj, mut sjj) = (0.0, 0.0, 0.0, 0.0);
    for j in 0..ny {
        for i in 0..nx {
            let (di, dj) = (i as f64 - mi, j as f64 - mj);
            let d = z[j * nx + i] - mean;
            szi += di * d;
            sii += di * di;
            szj += dj * d;
            sjj += dj * dj;
        }
    }
    let b = if sii > 0.0 { szi / sii } else { 0.0 };
    let c = if sjj > 0.0 { szj / sjj } else { 0.0 };
    (0..ny)
        .flat_map(|j| (0..nx).map(move |i| (i, j)))
        .map(|(i, j)| z[j * nx + i] - mean - b * (i as f64 - mi) - c * (j as f64 - mj))
        .collect()
}

/// The height parameters of a surface (module docs).
pub fn areal_parameters(surface: &Surface) -> ArealParameters {
    let z = levelled(surface);
    let n = z.len() as f64;
    let moment = |p: i32| z.iter().map(|v| v.powi(p)).sum::<f64>() / n;
    let sq = moment(2).sqrt();
    let sp = z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let sv = -z.iter().cloned().fold(f64::INFINITY, f64::min);
    // Below 1 nm the surface is flat to the last digits of any scanner.
    let shaped = sq > 1e-9;
    ArealParameters {
        sq_mm: sq * 1e3,
        sa_mm: z.iter().map(|v| v.abs()).sum::<f64>() / n * 1e3,
        ssk: shaped.then(|| moment(3) / sq.powi(3)),
        sku: shaped.then(|| moment(4) / sq.powi(4)),
        sp_mm: sp * 1e3,
        sv_mm: sv * 1e3,
        sz_mm: (sp + sv) * 1e3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// z = A sin(kx x) sin(ky y) over whole periods, sampled so that the
    /// peaks ±A are grid points.
    fn egg_box(a_m: f64, tilt: (f64, f64)) -> Surface {
        let (nx, ny, per_x, per_y) = (400, 80, 40, 16);
        let line: Vec<f64> = vec![0.0; nx];
        let mut s = Surface::extruded(0.25e-3, &line, ny, 1e-3);
        for j in 0..ny {
            for i in 0..nx {
                let z = a_m * (TAU * i as f64 / per_x as f64).sin() * (TAU * j as f64 / per_y as f64).sin();
                s.heights_m[j * nx + i] = z + tilt.0 * i as f64 + tilt.1 * j as f64 + 0.3;
            }
        }
        s
    }

    #[test]
    fn the_egg_box_has_its_closed_form_parameters() {
        // Mean of sin²·sin² over whole periods is 1/4: Sq = A/2; mean
        // |sin|·|sin| is (2/π)²: Sa = 4A/π²; Ssk = 0; mean sin⁴ sin⁴ =
        // (3/8)²: Sku = (9/64)/(1/16) = 9/4; Sp = Sv = A at the peaks.
        let a = 1.5e-3;
        for tilt in [(0.0, 0.0), (2e-6, -5e-6)] {
            let p = areal_parameters(&egg_box(a, tilt));
            let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * y.abs().max(1e-12);
            assert!(close(p.sq_mm, 0.75, 1e-9), "Sq {}", p.sq_mm);
            assert!(close(p.sku.unwrap(), 2.25, 1e-9), "Sku {:?}", p.sku);
            assert!(p.ssk.unwrap().abs() < 1e-9, "Ssk {:?}", p.ssk);
            assert!(close(p.sp_mm, 1.5, 1e-9) && close(p.sv_mm, 1.5, 1e-9) && close(p.sz_mm, 3.0, 1e-9));
            // Sa on samples: the mean of |sin| over 40 samples a period is
            // (1/20) cot(π/40), not 2/π exactly.
            let mean_abs = |n: usize| (std::f64::consts::PI / (2.0 * n as f64)).tan().recip() / n as f64;
            let sa = a * 1e3 * mean_abs(20) * mean_abs(8);
            assert!(close(p.sa_mm, sa, 1e-9), "Sa {} vs {sa}", p.sa_mm);
            // … which tends to 4A/π² (1.3 % off at 16 samples a period across).
            assert!(close(p.sa_mm, 4.0 * 1.5 / std::f64::consts::PI.powi(2), 0.02));
        }
    }

    #[test]
    fn a_flat_surface_has_no_skewness_or_kurtosis() {
        let s = Surface::extruded(1e-3, &[0.0; 200], 3, 1e-3);
        let p = areal_parameters(&s);
        assert!(p.ssk.is_none() && p.sku.is_none() && p.sq_mm == 0.0);
    }
}
