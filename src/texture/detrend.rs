//! Least-squares straight line through equally spaced samples: the slope
//! suppression of ISO 13473-1:2019 §7.7 and the detrending of the amplitude
//! metrics and the spectrum (ISO 13473-4 §9.2, slope and offset suppression).

/// The least-squares line of `z` over the sample index: (mean of z, slope
/// per sample); the line passes through the mean at the middle index.
pub(crate) fn line_fit(z: &[f64]) -> (f64, f64) {
    let n = z.len() as f64;
    let mean_i = (n - 1.0) / 2.0;
    let mean_z = z.iter().sum::<f64>() / n;
    let (mut sxz, mut sxx) = (0.0, 0.0);
    for (i, v) in z.iter().enumerate() {
        let d = i as f64 - mean_i;
        sxz += d * (v - mean_z);
        sxx += d * d;
    }
    (mean_z, if sxx > 0.0 { sxz / sxx } else { 0.0 })
}

/// Residual of `z` about its least-squares line over the sample index.
pub(crate) fn remove_line(z: &[f64]) -> Vec<f64> {
    if z.len() < 2 {
        return z.iter().map(|_| 0.0).collect();
    }
    let mean_i = (z.len() as f64 - 1.0) / 2.0;
    let (mean_z, slope) = line_fit(z);
    z.iter()
        .enumerate()
        .map(|(i, v)| v - mean_z - slope * (i as f64 - mean_i))
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_line_leaves_nothing() {
        let z: Vec<f64> = (0..11).map(|i| 2.0 + 0.3 * i as f64).collect();
        assert!(super::remove_line(&z).iter().all(|r| r.abs() < 1e-12));
    }
}
