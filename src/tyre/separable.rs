//! The belt's compliance between contact nodes as a short sum of products
//! of a lateral and an along-track part:
//!
//! ```text
//! G_(r,c),(s,d) = Σ_q l_q(c) r_q(d) T_q(r − s)
//! ```
//!
//! This is how the plate's (and the ring's) modal sum is built: a mode is
//! a lateral shape times a wave along the circumference (seed section 3.2,
//! eq. 3.5), so grouping the sum by lateral order q leaves, per q, a kernel
//! T_q that depends on the row offset only, the belt being uniform around
//! the circumference ([`super::BeltModes`]). A product G x then costs
//! Q (R C + R² + R C) on R rows and C columns instead of (R C)², which is
//! what makes a product over a full grid of columns (an area run, each
//! column on its own texture) cheaper than the dense one once many nodes
//! are in contact. It is the same sum, reordered: equal to the dense matrix
//! to rounding (tests).

use std::ops::Range;
use std::sync::Arc;

/// G = Σ_q l_q r_qᵀ ⊗ T_q over a row-major grid of `rows` × `columns` nodes, m/N.
#[derive(Debug, Clone, PartialEq)]
pub struct SeparableCompliance {
    rows: usize,
    columns: usize,
    terms: usize,
    /// l_q(c), the response's lateral shape, [q][c].
    left: Arc<[f64]>,
    /// r_q(d), the load's lateral shape, [q][d].
    right: Arc<[f64]>,
    /// T_q(δ) for δ = r − s, stored reversed so that a row's products read
    /// it forwards: `kernel[q][rows − 1 − δ]`. (Shared: a copy of the
    /// operator for the second core is a few pointers.)
    kernel: Arc<[f64]>,
}

impl SeparableCompliance {
    /// From the lateral shapes `left` and `right` ([q][column], one slice
    /// per term) and each term's kernel `along[q][δ + rows − 1]` for the
    /// row offsets δ = −(rows − 1)..=rows − 1.
    pub fn new(rows: usize, columns: usize, left: &[Vec<f64>], right: &[Vec<f64>], along: &[Vec<f64>]) -> Self {
        assert!(left.len() == right.len() && left.len() == along.len());
        assert!(left.iter().chain(right).all(|s| s.len() == columns));
        assert!(along.iter().all(|t| t.len() == 2 * rows - 1));
        let kernel = along.iter().flat_map(|t| t.iter().rev().copied()).collect();
        SeparableCompliance {
            rows,
            columns,
            terms: left.len(),
            left: left.concat().into(),
            right: right.concat().into(),
            kernel,
        }
    }

    pub fn rows(&self) -> usize {
        self.rows
    }
    pub fn columns(&self) -> usize {
        self.columns
    }
    pub fn nodes(&self) -> usize {
        self.rows * self.columns
    }

    fn kernel_of(&self, q: usize) -> &[f64] {
        let len = 2 * self.rows - 1;
        &self.kernel[q * len..(q + 1) * len]
    }

    /// G_ij, m/N.
    pub fn entry(&self, i: usize, j: usize) -> f64 {
        let (r, c) = (i / self.columns, i % self.columns);
        let (s, d) = (j / self.columns, j % self.columns);
        (0..self.terms)
            .map(|q| {
                self.left[q * self.columns + c]
                    * self.right[q * self.columns + d]
                    * self.kernel_of(q)[self.rows - 1 + s - r]
            })
            .sum()
    }

    /// The same operator on the first half of the columns, each load on a
    /// column standing for itself and its mirror (column C − 1 − d): what
    /// a load symmetric about the centre line does, on the half that is
    /// solved ([`crate::rolling::Stepper`]).
    pub fn mirrored_half(&self) -> Self {
        // An odd grid has a column on the centre line, its own mirror.
        debug_assert!(self.columns % 2 == 0, "a mirrored half needs an even number of columns");
        let (cols, half) = (self.columns, self.columns / 2);
        let pick = |shapes: &[f64], mirror: bool| -> Arc<[f64]> {
            shapes
                .chunks_exact(cols)
                .flat_map(|s| (0..half).map(move |d| if mirror { s[d] + s[cols - 1 - d] } else { s[d] }))
                .collect()
        };
        SeparableCompliance {
            columns: half,
            left: pick(&self.left, false),
            right: pick(&self.right, true),
            ..self.clone()
        }
    }

    /// Multiply-adds of [`Self::apply`] from `from_rows` rows to `to_rows` rows.
    pub fn product_cost(&self, from_rows: usize, to_rows: usize) -> usize {
        self.terms * (from_rows * self.columns + to_rows * from_rows + to_rows * self.columns)
    }

    /// out = G x on the rows `to`, for x zero outside the rows `from`
    /// (both node vectors over the whole grid; `out` is written on `to`'s
    /// rows only). A large product's target rows are shared with a second
    /// core in turns ([`crate::parallel::fill_in_turns`]); each entry is the
    /// same sum either way.
    pub fn apply(&self, x: &[f64], from: Range<usize>, to: Range<usize>, out: &mut [f64]) {
        let cols = self.columns;
        // The load's lateral projection on each source row, per term.
        let mut along = vec![0.0; self.terms * from.len()];
        for (q, a) in along.chunks_exact_mut(from.len().max(1)).enumerate().take(self.terms) {
            let right = &self.right[q * cols..(q + 1) * cols];
            for (a, s) in a.iter_mut().zip(from.clone()) {
                *a = crate::contact::dense::dot(right, &x[s * cols..(s + 1) * cols]);
            }
        }
        let targets = &mut out[to.start * cols..to.end * cols];
        if !crate::parallel::worth_sharing(self.terms * from.len() * to.len()) {
            return self.carry(&along, from, to, targets);
        }
        let (g, along, first) = (self.clone(), Arc::new(along), to.start);
        crate::parallel::fill_in_turns(targets, cols, move |rows, out| {
            g.carry(&along, from.clone(), first + rows.start..first + rows.end, out)
        });
    }

    /// The projections `along` ([q][source row]) carried along the rows
    /// by each term's kernel and spread back across by its left shape, on
    /// the rows `to` (`out` holds exactly those rows).
    fn carry(&self, along: &[f64], from: Range<usize>, to: Range<usize>, out: &mut [f64]) {
        let cols = self.columns;
        let from_len = from.len();
        for (r, row) in to.zip(out.chunks_exact_mut(cols)) {
            row.fill(0.0);
            let start = self.rows - 1 - r + from.start;
            for q in 0..self.terms {
                let kernel = &self.kernel_of(q)[start..start + from_len];
                let v = crate::contact::dense::dot(kernel, &along[q * from_len..(q + 1) * from_len]);
                for (o, l) in row.iter_mut().zip(&self.left[q * cols..(q + 1) * cols]) {
                    *o += l * v;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three terms on a 5 × 4 grid with unrelated shapes and kernels.
    fn example() -> SeparableCompliance {
        let (rows, cols) = (5, 4);
        let shape = |q: usize, k: f64| (0..cols).map(|c| ((q * cols + c) as f64 * k).sin()).collect::<Vec<_>>();
        let left: Vec<_> = (0..3).map(|q| shape(q, 0.7)).collect();
        let right: Vec<_> = (0..3).map(|q| shape(q, 1.3)).collect();
        let along: Vec<_> = (0..3)
            .map(|q| (0..2 * rows - 1).map(|o| 1.0 / (1.0 + (o + q) as f64)).collect())
            .collect();
        SeparableCompliance::new(rows, cols, &left, &right, &along)
    }

    /// The product is the dense matrix's on every pair of row ranges, and
    /// leaves the rows outside its target untouched.
    #[test]
    fn apply_is_the_dense_product() {
        let g = example();
        let n = g.nodes();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos()).collect();
        for (from, to) in [(0..5, 0..5), (1..3, 0..5), (2..5, 1..2), (0..1, 4..5)] {
            let mut xs = vec![0.0; n];
            xs[from.start * 4..from.end * 4].copy_from_slice(&x[from.start * 4..from.end * 4]);
            let mut out = vec![7.0; n];
            g.apply(&xs, from.clone(), to.clone(), &mut out);
            for (i, o) in out.iter().enumerate() {
                let expected = if to.contains(&(i / 4)) {
                    (0..n).map(|j| g.entry(i, j) * xs[j]).sum()
                } else {
                    7.0
                };
                assert!((o - expected).abs() < 1e-12, "{from:?} {to:?} node {i}");
            }
        }
    }

    /// A product large enough to be shared with a second core is the same,
    /// to the bit, as the one computed on one core: over the whole grid,
    /// and from and to rows that start inside it.
    #[test]
    fn a_split_product_is_the_whole_one() {
        let (rows, cols, terms) = (50, 6, 10);
        let shape = |q: usize, k: f64| (0..cols).map(|c| ((q * cols + c) as f64 * k).sin()).collect::<Vec<_>>();
        let left: Vec<_> = (0..terms).map(|q| shape(q, 0.7)).collect();
        let right: Vec<_> = (0..terms).map(|q| shape(q, 1.3)).collect();
        let along: Vec<_> = (0..terms)
            .map(|q| (0..2 * rows - 1).map(|o| 1.0 / (1.0 + (o + q) as f64)).collect())
            .collect();
        let g = SeparableCompliance::new(rows, cols, &left, &right, &along);
        let x: Vec<f64> = (0..g.nodes()).map(|i| (i as f64 * 0.37).cos()).collect();
        for (from, to) in [(0..rows, 0..rows), (2..rows, 3..rows - 3)] {
            assert!(terms * from.len() * to.len() >= crate::parallel::SHARE_MULTIPLY_ADDS);
            let product = || {
                let mut out = vec![0.0; g.nodes()];
                g.apply(&x, from.clone(), to.clone(), &mut out);
                out
            };
            let alone = product();
            if let Some(split) = crate::parallel::with_second_core_for_test(product) {
                assert_eq!(split, alone, "from rows {from:?} to rows {to:?}");
            }
        }
    }

    /// The mirrored half couples as the full operator does under a load
    /// symmetric about the centre line.
    #[test]
    fn mirrored_half_is_the_symmetric_load() {
        let g = example();
        let h = g.mirrored_half();
        for i in 0..h.nodes() {
            let (r, c) = (i / 2, i % 2);
            for j in 0..h.nodes() {
                let (s, d) = (j / 2, j % 2);
                let full = g.entry(r * 4 + c, s * 4 + d) + g.entry(r * 4 + c, s * 4 + 3 - d);
                assert!((h.entry(i, j) - full).abs() < 1e-14);
            }
        }
    }
}
