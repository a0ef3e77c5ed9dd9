//! Zero-phase second-order Butterworth low-pass filter.
//!
//! ISO 13473-1:2019 Annex D asks for a second-order Butterworth low-pass
//! filter on the resampled profile before MSD; like captif-slp (the reference
//! implementation whose results `../shared/data/README.md` quotes) it is run
//! forwards and backwards (zero phase). Coefficients: the bilinear transform
//! with frequency pre-warping, K = tan(π Δx / λc) (e.g. Oppenheim & Schafer,
//! *Discrete-Time Signal Processing*, §7.1), as `scipy.signal.butter` does.

/// One biquad section, normalised so that a0 = 1.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Butterworth low-pass of cut-off wavelength `cutoff` at sample spacing
    /// `spacing` (same unit).
    pub(crate) fn butterworth_lowpass(cutoff: f64, spacing: f64) -> Biquad {
        let k = (std::f64::consts::PI * spacing / cutoff).tan();
        let s2 = std::f64::consts::SQRT_2;
        let norm = 1.0 / (1.0 + s2 * k + k * k);
        let b0 = k * k * norm;
        Biquad {
            b: [b0, 2.0 * b0, b0],
            a: [2.0 * (k * k - 1.0) * norm, (1.0 - s2 * k + k * k) * norm],
        }
    }

    /// |H|² at wavelength `lambda`: for the bilinear Butterworth,
    /// 1 / (1 + (tan(πΔx/λ) / tan(πΔx/λc))⁴).
    #[cfg(test)]
    pub(crate) fn power_gain(cutoff: f64, spacing: f64, lambda: f64) -> f64 {
        use std::f64::consts::PI;
        let r = (PI * spacing / lambda).tan() / (PI * spacing / cutoff).tan();
        1.0 / (1.0 + r.powi(4))
    }

    /// State of the transposed direct form II for a step of height 1 in
    /// steady state (scipy's `lfilter_zi`, solved in closed form for order 2).
    fn steady_state(&self) -> [f64; 2] {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let z0 = (b1 - a1 * b0 + b2 - a2 * b0) / (1.0 + a1 + a2);
        [z0, b2 - a2 * b0 - a2 * z0]
    }

    fn run(&self, x: &mut [f64], initial: f64) {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let zi = self.steady_state();
        let (mut z0, mut z1) = (zi[0] * initial, zi[1] * initial);
        for v in x.iter_mut() {
            let xin = *v;
            let y = b0 * xin + z0;
            z0 = b1 * xin - a1 * y + z1;
            z1 = b2 * xin - a2 * y;
            *v = y;
        }
    }

    /// Forward-backward filtering with odd extension of 3 × (2·order − 1 + 2)
    /// = 9 samples at each end and steady-state initial conditions, the
    /// defaults of `scipy.signal.sosfiltfilt` (Gustafsson's start-up problem
    /// handled the standard way).
    pub(crate) fn filtfilt(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        let pad = 9.min(n.saturating_sub(1));
        if n < 2 {
            return x.to_vec();
        }
        let mut ext = Vec::with_capacity(n + 2 * pad);
        for i in (1..=pad).rev() {
            ext.push(2.0 * x[0] - x[i]);
        }
        ext.extend_from_slice(x);
        for i in 1..=pad {
            ext.push(2.0 * x[n - 1] - x[n - 1 - i]);
        }
        let first = ext[0];
        self.run(&mut ext, first);
        ext.reverse();
        let first = ext[0];
        self.run(&mut ext, first);
        ext.reverse();
        ext[pad..pad + n].to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dc_passes_unchanged() {
        let f = Biquad::butterworth_lowpass(2.4, 0.5);
        let y = f.filtfilt(&[3.0; 50]);
        assert!(y.iter().all(|v| (v - 3.0).abs() < 1e-12));
    }

    #[test]
    fn sine_gain_matches_the_transfer_function() {
        // A 10 mm sine at 0.5 mm: the zero-phase gain is |H|².
        let (dx, lam) = (0.5, 10.0);
        let x: Vec<f64> = (0..2000)
            .map(|i| (2.0 * std::f64::consts::PI * i as f64 * dx / lam).sin())
            .collect();
        let y = Biquad::butterworth_lowpass(2.4, dx).filtfilt(&x);
        let g = Biquad::power_gain(2.4, dx, lam);
        for i in 200..1800 {
            assert!((y[i] - g * x[i]).abs() < 1e-9, "sample {i}");
        }
    }
}
