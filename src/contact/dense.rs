//! Dense kernels the contact stages share.

/// Σ a_i b_i in four interleaved partial sums: independent additions the
/// compiler can vectorise, where one running sum is a chain of dependent
/// ones (memory-bound products over long matrix rows run about twice as fast).
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a4, b4) = (a[..n].chunks_exact(4), b[..n].chunks_exact(4));
    let tail: f64 = a4.remainder().iter().zip(b4.remainder()).map(|(a, b)| a * b).sum();
    let mut acc = [0.0; 4];
    for (x, y) in a4.zip(b4) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Σ_k a[index_k] v_k: a row of a matrix read at some of its columns (the
/// loaded nodes of a step), in four interleaved partial sums as [`dot`].
pub fn gather_dot(a: &[f64], index: &[usize], v: &[f64]) -> f64 {
    let n = index.len().min(v.len());
    let (i4, v4) = (index[..n].chunks_exact(4), v[..n].chunks_exact(4));
    let tail: f64 = i4.remainder().iter().zip(v4.remainder()).map(|(&i, v)| a[i] * v).sum();
    let mut acc = [0.0; 4];
    for (i, y) in i4.zip(v4) {
        for k in 0..4 {
            acc[k] += a[i[k]] * y[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both kernels are the plain sums (to rounding), for every length
    /// modulo 4, and a gather at the identity index is the dot product.
    #[test]
    fn kernels_are_the_sums() {
        for n in 0..11 {
            let a: Vec<f64> = (0..2 * n + 1).map(|i| (i as f64 * 0.7).sin()).collect();
            let b: Vec<f64> = (0..n).map(|i| 1.0 + (i as f64).cos()).collect();
            let plain: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            assert!((dot(&a, &b) - plain).abs() < 1e-14);
            let index: Vec<usize> = (0..n).map(|k| 2 * k + 1).collect();
            let gathered: f64 = index.iter().zip(&b).map(|(&i, y)| a[i] * y).sum();
            assert!((gather_dot(&a, &index, &b) - gathered).abs() < 1e-14);
            let identity: Vec<usize> = (0..n).collect();
            assert_eq!(gather_dot(&a, &identity, &b), dot(&a, &b));
        }
    }
}
