//! A table of surfaces for regressions (issue 6): CSV rows of name, profile
//! file, measured RRC (optional) and category (optional); the texture
//! metrics of each profile; regressions of an RRC on a metric with
//! categories excluded; the inter-correlation of band levels.

use serde::{Deserialize, Serialize};

use super::regression::{linear_fit, LinearFit};
use crate::error::Error;
use crate::report::MetricsReport;

/// One row of the surface table, as read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfaceRow {
    pub name: String,
    pub profile: String,
    pub measured_rrc: Option<f64>,
    pub category: Option<String>,
}

/// Reads the table: a header naming `name`, `profile`, and optionally
/// `measured_rrc` and `category` (any order, case-insensitive).
pub fn read_surface_table(text: &str) -> Result<Vec<SurfaceRow>, Error> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| Error::Analysis(format!("surface table: {e}")))?
        .clone();
    let col = |name: &str| header.iter().position(|h| h.eq_ignore_ascii_case(name));
    let (name, profile) = match (col("name"), col("profile")) {
        (Some(n), Some(p)) => (n, p),
        _ => {
            return Err(Error::Analysis(
                "surface table: the header must name `name` and `profile`".into(),
            ))
        }
    };
    let (measured, category) = (col("measured_rrc"), col("category"));
    let mut rows = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let line = k + 2;
        let r = record.map_err(|e| Error::Analysis(format!("surface table, line {line}: {e}")))?;
        let field = |i: usize| r.get(i).unwrap_or("").to_string();
        let measured_rrc = match measured.map(field).filter(|s| !s.is_empty()) {
            Some(s) => Some(
                s.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite() && *v >= 0.0)
                    .ok_or_else(|| {
                        Error::Analysis(format!(
                            "surface table, line {line}: measured_rrc `{s}` is not a non-negative number"
                        ))
                    })?,
            ),
            None => None,
        };
        if field(name).is_empty() || field(profile).is_empty() {
            return Err(Error::Analysis(format!(
                "surface table, line {line}: `name` and `profile` must not be empty"
            )));
        }
        rows.push(SurfaceRow {
            name: field(name),
            profile: field(profile),
            measured_rrc,
            category: category.map(field).filter(|s| !s.is_empty()),
        });
    }
    if rows.is_empty() {
        return Err(Error::Analysis("surface table: no rows".into()));
    }
    Ok(rows)
}

/// A metric of a surface by name: `rms_mm`, `mpd_mm`, `ra_mm`, `rsk`, `lma_db`,
/// `lme_db`, `lmi_db`, or `band:<nominal mm>` for one band level.
pub fn metric_value(m: &MetricsReport, metric: &str) -> Result<Option<f64>, Error> {
    Ok(match metric {
        "rms_mm" => Some(m.rms_mm),
        "ra_mm" => Some(m.ra_mm),
        "rsk" => m.rsk,
        "mpd_mm" => m.mpd_mm,
        "lmi_db" => m.lmi_db,
        "lma_db" => m.lma_db,
        "lme_db" => m.lme_db,
        other => match other.strip_prefix("band:").and_then(|b| b.parse::<f64>().ok()) {
            Some(band) => m
                .spectrum
                .centre_wavelength_mm
                .iter()
                .position(|c| (c - band).abs() < 1e-9)
                .map(|i| m.spectrum.level_db[i]),
            None => {
                return Err(Error::parameter(
                    "metric",
                    other,
                    "one of rms_mm, ra_mm, rsk, mpd_mm, lmi_db, lma_db, lme_db, band:<mm>",
                ))
            }
        },
    })
}

/// The regression of `y` on `x` over the surfaces whose category is not excluded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Regression {
    pub x: String,
    pub y: String,
    pub excluded_categories: Vec<String>,
    pub surfaces_used: Vec<String>,
    pub fit: LinearFit,
}

pub fn regress(
    names: &[String],
    categories: &[Option<String>],
    x: &[Option<f64>],
    y: &[Option<f64>],
    exclude: &[String],
    labels: (&str, &str),
) -> Result<Regression, Error> {
    let keep: Vec<usize> = (0..names.len())
        .filter(|&i| {
            let excluded = categories[i]
                .as_ref()
                .is_some_and(|c| exclude.iter().any(|e| e.eq_ignore_ascii_case(c)));
            !excluded && x[i].is_some_and(f64::is_finite) && y[i].is_some_and(f64::is_finite)
        })
        .collect();
    let xs: Vec<f64> = keep.iter().map(|&i| x[i].unwrap_or(f64::NAN)).collect();
    let ys: Vec<f64> = keep.iter().map(|&i| y[i].unwrap_or(f64::NAN)).collect();
    Ok(Regression {
        x: labels.0.into(),
        y: labels.1.into(),
        excluded_categories: exclude.to_vec(),
        surfaces_used: keep.iter().map(|&i| names[i].clone()).collect(),
        fit: linear_fit(&xs, &ys)?,
    })
}

/// Pearson correlation of the band levels across surfaces: bands present
/// in every surface, matrix[i][j] = r(L_i, L_j).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BandCorrelation {
    pub bands_mm: Vec<f64>,
    pub matrix: Vec<Vec<f64>>,
}

pub fn band_correlation(metrics: &[&MetricsReport]) -> BandCorrelation {
    let common: Vec<f64> = metrics
        .first()
        .map(|m| m.spectrum.centre_wavelength_mm.clone())
        .unwrap_or_default()
        .into_iter()
        .filter(|b| {
            metrics
                .iter()
                .all(|m| m.spectrum.centre_wavelength_mm.iter().any(|c| (c - b).abs() < 1e-9))
        })
        .collect();
    let level = |m: &MetricsReport, b: f64| {
        let i = m
            .spectrum
            .centre_wavelength_mm
            .iter()
            .position(|c| (c - b).abs() < 1e-9)
            .unwrap_or(0);
        m.spectrum.level_db[i]
    };
    let series: Vec<Vec<f64>> = common
        .iter()
        .map(|&b| metrics.iter().map(|m| level(m, b)).collect())
        .collect();
    let pearson = |a: &[f64], b: &[f64]| {
        let n = a.len() as f64;
        let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
        let sab: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
        let saa: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
        let sbb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
        if saa > 0.0 && sbb > 0.0 {
            sab / (saa * sbb).sqrt()
        } else {
            f64::NAN
        }
    };
    let matrix = series
        .iter()
        .map(|a| series.iter().map(|b| pearson(a, b)).collect())
        .collect();
    BandCorrelation {
        bands_mm: common,
        matrix,
    }
}
