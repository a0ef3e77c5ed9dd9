//! Ordinary least-squares line y = a + b x, with the statistics the seed's
//! measurement report quotes for it (M+P report ch. 5: slope, intercept, R²,
//! the t statistic of the slope with n − 2 degrees of freedom).

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// A fitted line and its statistics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearFit {
    pub n: usize,
    pub slope: f64,
    pub intercept: f64,
    pub r_squared: f64,
    /// Standard error of the slope, √(s² / Sxx) with s² = SSE / (n − 2);
    /// `None` for n = 2.
    pub slope_std_error: Option<f64>,
    /// t = slope / its standard error (n − 2 degrees of freedom).
    pub t_slope: Option<f64>,
}

/// Fits y = a + b x by least squares (centred sums, so large offsets keep
/// their precision).
pub fn linear_fit(x: &[f64], y: &[f64]) -> Result<LinearFit, Error> {
    if x.len() != y.len() {
        return Err(Error::Analysis(format!(
            "linear fit: {} x values and {} y values",
            x.len(),
            y.len()
        )));
    }
    let pairs: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .map(|(a, b)| (*a, *b))
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .collect();
    let n = pairs.len();
    if n < 2 {
        return Err(Error::Analysis(format!(
            "linear fit: needs at least 2 points with numbers, got {n}"
        )));
    }
    let mx = pairs.iter().map(|p| p.0).sum::<f64>() / n as f64;
    let my = pairs.iter().map(|p| p.1).sum::<f64>() / n as f64;
    let sxx: f64 = pairs.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let syy: f64 = pairs.iter().map(|p| (p.1 - my).powi(2)).sum();
    let sxy: f64 = pairs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx == 0.0 {
        return Err(Error::Analysis("linear fit: all x values are equal".into()));
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let sse = (syy - slope * sxy).max(0.0);
    let r_squared = if syy > 0.0 { 1.0 - sse / syy } else { 1.0 };
    let (slope_std_error, t_slope) = if n > 2 {
        let se = (sse / (n - 2) as f64 / sxx).sqrt();
        (Some(se), (se > 0.0).then(|| slope / se))
    } else {
        (None, None)
    };
    Ok(LinearFit {
        n,
        slope,
        intercept,
        r_squared,
        slope_std_error,
        t_slope,
    })
}
