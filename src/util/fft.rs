//! The FFT plans of the whole core, kept per thread: rustfft's planner
//! keeps each size's plan and twiddle factors, which for the odd sizes of
//! real profiles (Bluestein's algorithm) cost more to build than one
//! transform. An area scan filters and checks every one of its lines, and
//! a run transforms its road several times, at the same few sizes.
//!
//! The cache is bounded, since a page's worker or a Python process lives
//! on across many profiles: sizes above [`MAX_CACHED_LEN`] are planned
//! afresh, since their tables are large (a road of 20 m at 1 mm, mirrored,
//! is 40 000 points and is kept; 100 m is not, and its run takes half a
//! minute anyway), and after [`MAX_CACHED_SIZES`] sizes the planner starts
//! empty again. A Bluestein plan near the limit holds its own tables and an
//! inner power-of-two plan of twice its size, a few MB: tens of MB per
//! thread at worst.

use std::cell::RefCell;
use std::sync::Arc;

use rustfft::{Fft, FftDirection, FftPlanner};

/// Largest transform whose plan is kept, points (a 2.8 m road at 0.1 mm,
/// mirrored, is 56 000).
const MAX_CACHED_LEN: usize = 1 << 16;
/// Most sizes kept at once.
const MAX_CACHED_SIZES: usize = 16;

struct Plans {
    planner: FftPlanner<f64>,
    sizes: Vec<(usize, FftDirection)>,
}

impl Plans {
    fn new() -> Self {
        Plans {
            planner: FftPlanner::new(),
            sizes: Vec::new(),
        }
    }
}

thread_local! {
    static PLANS: RefCell<Plans> = RefCell::new(Plans::new());
}

fn plan(len: usize, direction: FftDirection) -> Arc<dyn Fft<f64>> {
    if len > MAX_CACHED_LEN {
        return FftPlanner::new().plan_fft(len, direction);
    }
    PLANS.with(|plans| {
        let mut plans = plans.borrow_mut();
        if !plans.sizes.contains(&(len, direction)) {
            if plans.sizes.len() >= MAX_CACHED_SIZES {
                *plans = Plans::new();
            }
            plans.sizes.push((len, direction));
        }
        plans.planner.plan_fft(len, direction)
    })
}

/// The forward transform of `len` points (unnormalised, e^{−2πikn/N}).
pub(crate) fn forward(len: usize) -> Arc<dyn Fft<f64>> {
    plan(len, FftDirection::Forward)
}

/// The inverse transform of `len` points (unnormalised, e^{+2πikn/N}).
pub(crate) fn inverse(len: usize) -> Arc<dyn Fft<f64>> {
    plan(len, FftDirection::Inverse)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rustfft::num_complex::Complex;

    fn transformed(fft: &dyn Fft<f64>, len: usize) -> Vec<Complex<f64>> {
        let mut buf: Vec<Complex<f64>> = (0..len).map(|i| Complex::new((i as f64 * 0.37).sin(), 0.0)).collect();
        fft.process(&mut buf);
        buf
    }

    /// A kept plan transforms bitwise as a fresh planner's does, and the
    /// cache never holds more than its bound, however many sizes pass.
    #[test]
    fn kept_plans_are_fresh_plans_and_the_cache_is_bounded() {
        for len in [1000, 1001, 28_000, MAX_CACHED_LEN + 2] {
            let fresh = FftPlanner::new().plan_fft_forward(len);
            assert_eq!(transformed(&*forward(len), len), transformed(&*fresh, len));
            assert_eq!(
                transformed(&*forward(len), len),
                transformed(&*fresh, len),
                "second use"
            );
            let kept = PLANS.with(|p| p.borrow().sizes.contains(&(len, FftDirection::Forward)));
            assert_eq!(kept, len <= MAX_CACHED_LEN, "{len} points kept: {kept}");
        }
        for len in 100..100 + 3 * MAX_CACHED_SIZES {
            inverse(len);
            PLANS.with(|p| assert!(p.borrow().sizes.len() <= MAX_CACHED_SIZES));
        }
    }
}
