//! A viscoelastic tread element: a generalized Kelvin chain, the Prony
//! series of the creep compliance, in place of the seed's Kelvin-Voigt
//! spring-damper (issue 11, the tread's loss law).
//!
//! The seed's element (eq. 3.8), k = 1.5e5 N/m with d = 5 N·s/m, has the loss
//! factor ωd/k: 0.02 at 100 Hz and 0.2 at 1 kHz. A tread compound loses
//! roughly alike over the whole range instead. Its creep compliance is a
//! Prony series (Tschoegl, The Phenomenological Theory of Linear Viscoelastic
//! Behavior, 1989, ch. 3-4):
//!
//! ```text
//! J(t) = J₀ + Σᵢ Jᵢ (1 − e^{−t/τᵢ}),     J*(ω) = J₀ + Σᵢ Jᵢ / (1 + iωτᵢ)
//! ```
//!
//! a spring J₀ in series with Kelvin units (spring 1/Jᵢ parallel to a
//! dashpot τᵢ/Jᵢ). Its loss factor is tan δ = −Im J*/Re J*. Under a force
//! held over a step, as every force in texroll is (the belt's too), each
//! unit's creep xᵢ obeys τᵢ ẋᵢ = Jᵢ F − xᵢ, so exactly
//!
//! ```text
//! xᵢ(δt) = eᵢ xᵢ(0) + Jᵢ (1 − eᵢ) F,   eᵢ = e^{−δt/τᵢ},   c = J₀ F + Σᵢ xᵢ
//! ```
//!
//! and its dashpot dissipates (τᵢ/Jᵢ) ∫ ẋᵢ² dt = (xᵢ(0) − Jᵢ F)² (1 − eᵢ²) / (2Jᵢ).
//! The compression is affine in the step's force, c = a F + b, as the seed's
//! element is, so the contact solver takes it unchanged.
//!
//! No published tan δ curve of a tread compound could be cited here, so the
//! chain is fitted to a constant loss factor η with the seed's stiffness,
//! k*(ω) = k (1 + iη), over a band ([`KelvinChain::constant_loss`]): a
//! sensitivity to the loss law, with η as its one parameter. A constant
//! complex modulus is not causal (Kramers-Kronig), so the causal chain
//! matches it only approximately; [`KelvinChain::loss_factor`] says how well.

/// The band the chain is fitted over, Hz: from well below the patch's
/// passage (v / l ≈ 270 Hz at 80 km/h) to above the 5 kHz Nyquist frequency
/// of the default step.
pub const FIT_BAND_HZ: (f64, f64) = (10.0, 10_000.0);
/// Kelvin units per decade of retardation time over the band.
const UNITS_PER_DECADE: usize = 2;
/// Fitting frequencies per decade.
const POINTS_PER_DECADE: usize = 8;

/// One Kelvin unit: its compliance Jᵢ (m/N) and retardation time τᵢ (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KelvinUnit {
    pub compliance_m_per_n: f64,
    pub retardation_s: f64,
}

/// A tread element's creep compliance as a Prony series.
#[derive(Debug, Clone, PartialEq)]
pub struct KelvinChain {
    /// The instantaneous compliance J₀, m/N.
    pub instant_compliance_m_per_n: f64,
    pub units: Vec<KelvinUnit>,
}

impl KelvinChain {
    /// The chain of loss factor η over [`FIT_BAND_HZ`] with |k*| = k at the
    /// band's geometric centre: the compliances J₀, Jᵢ ≥ 0 (a passive
    /// element) minimising the relative error of tan δ at log-spaced ω, with
    /// one heavily weighted row for the scale, and retardation times 1/(2πf)
    /// log-spaced over the band (nonnegative least squares, Lawson and
    /// Hanson 1974).
    pub fn constant_loss(stiffness_n_per_m: f64, loss_factor: f64) -> KelvinChain {
        let (lo, hi) = FIT_BAND_HZ;
        let decades = (hi / lo).log10();
        let log_spaced = |per_decade: usize| -> Vec<f64> {
            let n = (decades * per_decade as f64).round() as usize;
            (0..=n).map(|j| lo * 10f64.powf(j as f64 / per_decade as f64)).collect()
        };
        let taus: Vec<f64> = log_spaced(UNITS_PER_DECADE)
            .iter()
            .map(|f| 1.0 / (std::f64::consts::TAU * f))
            .collect();
        let omegas: Vec<f64> = log_spaced(POINTS_PER_DECADE)
            .iter()
            .map(|f| std::f64::consts::TAU * f)
            .collect();
        // Unknowns in units of 1/k: x₀ = k J₀, xᵢ = k Jᵢ. A loss factor η
        // is −Im J* = η Re J*, a homogeneous row per ω, scaled by 1/η so that
        // its residual is the relative error of tan δ (Re J* ≈ 1/k). One
        // heavily weighted row fixes the scale: |k*| = k at the band's
        // geometric centre.
        let columns = taus.len() + 1;
        let row_at = |w: f64, re_weight: f64, im_weight: f64| -> Vec<f64> {
            std::iter::once(re_weight)
                .chain(taus.iter().map(|&tau| {
                    let wt = w * tau;
                    (re_weight - im_weight * wt) / (1.0 + wt * wt)
                }))
                .collect()
        };
        let mut rows: Vec<(Vec<f64>, f64)> = omegas
            .iter()
            .map(|&w| (row_at(w, 1.0, 1.0 / loss_factor), 0.0))
            .collect();
        let centre = std::f64::consts::TAU * (lo * hi).sqrt();
        let scale_weight = 100.0;
        rows.push((
            row_at(centre, scale_weight, 0.0),
            scale_weight / (1.0 + loss_factor * loss_factor).sqrt(),
        ));
        let x = nonnegative_least_squares(&rows, columns);
        KelvinChain {
            instant_compliance_m_per_n: x[0] / stiffness_n_per_m,
            units: taus
                .iter()
                .zip(&x[1..])
                .filter(|(_, &j)| j > 0.0)
                .map(|(&tau, &j)| KelvinUnit {
                    compliance_m_per_n: j / stiffness_n_per_m,
                    retardation_s: tau,
                })
                .collect(),
        }
    }

    /// J*(ω), m/N, as (Re, Im).
    pub fn complex_compliance(&self, omega_rad_s: f64) -> (f64, f64) {
        self.units
            .iter()
            .fold((self.instant_compliance_m_per_n, 0.0), |(re, im), u| {
                let wt = omega_rad_s * u.retardation_s;
                let d = 1.0 + wt * wt;
                (re + u.compliance_m_per_n / d, im - u.compliance_m_per_n * wt / d)
            })
    }

    /// tan δ = −Im J*/Re J* at ω.
    pub fn loss_factor(&self, omega_rad_s: f64) -> f64 {
        let (re, im) = self.complex_compliance(omega_rad_s);
        -im / re
    }

    /// |k*(ω)| = 1/|J*(ω)|, N/m.
    pub fn dynamic_stiffness_n_per_m(&self, omega_rad_s: f64) -> f64 {
        let (re, im) = self.complex_compliance(omega_rad_s);
        1.0 / re.hypot(im)
    }

    /// The creep compliance J(t), m/N: the compression under a unit force
    /// applied at t = 0.
    pub fn creep_compliance(&self, t_s: f64) -> f64 {
        self.instant_compliance_m_per_n
            + self
                .units
                .iter()
                .map(|u| u.compliance_m_per_n * (1.0 - (-t_s / u.retardation_s).exp()))
                .sum::<f64>()
    }

    /// The chain discretised for a time step of `dt_s` with held forces.
    pub fn step(&self, dt_s: f64) -> ChainStep {
        let decay: Vec<f64> = self.units.iter().map(|u| (-dt_s / u.retardation_s).exp()).collect();
        let gain: Vec<f64> = self
            .units
            .iter()
            .zip(&decay)
            .map(|(u, e)| u.compliance_m_per_n * (1.0 - e))
            .collect();
        ChainStep {
            compliance_m_per_n: self.instant_compliance_m_per_n + gain.iter().sum::<f64>(),
            unit_compliance_m_per_n: self.units.iter().map(|u| u.compliance_m_per_n).collect(),
            decay,
            gain,
        }
    }
}

/// A Kelvin chain over one step of held force (module docs): c = a F + b
/// with b = Σ eᵢ xᵢ(0).
#[derive(Debug, Clone, PartialEq)]
pub struct ChainStep {
    /// a = J₀ + Σ Jᵢ (1 − eᵢ), m/N.
    pub compliance_m_per_n: f64,
    /// eᵢ = e^{−δt/τᵢ}.
    pub decay: Vec<f64>,
    /// Jᵢ (1 − eᵢ), m/N.
    pub gain: Vec<f64>,
    unit_compliance_m_per_n: Vec<f64>,
}

impl ChainStep {
    pub fn units(&self) -> usize {
        self.decay.len()
    }

    /// J₀: the compliance of a force change at once, m/N.
    pub fn instant_compliance(&self) -> f64 {
        self.compliance_m_per_n - self.gain.iter().sum::<f64>()
    }

    /// b = Σ eᵢ xᵢ: the compression the units' past creep leaves at the
    /// step's end with no force, m.
    pub fn carried_m(&self, creep_m: &[f64]) -> f64 {
        self.decay.iter().zip(creep_m).map(|(e, x)| e * x).sum()
    }

    /// The units' creep at the step's end under the held force, m.
    pub fn advance(&self, creep_m: &mut [f64], force_n: f64) {
        for ((x, e), g) in creep_m.iter_mut().zip(&self.decay).zip(&self.gain) {
            *x = e * *x + g * force_n;
        }
    }

    /// Energy stored in the units' springs, Σ xᵢ²/(2Jᵢ), J: what an element
    /// leaving the grid still holds. Unloaded behind the tyre, it creeps
    /// back to rest and its dashpots dissipate all of it there.
    pub fn stored_j(&self, creep_m: &[f64]) -> f64 {
        creep_m
            .iter()
            .zip(&self.unit_compliance_m_per_n)
            .map(|(x, j)| x * x / (2.0 * j))
            .sum()
    }

    /// Energy the units' dashpots dissipate over the step from creep
    /// `creep_m` under the held force, J (module docs).
    pub fn dissipation_j(&self, creep_m: &[f64], force_n: f64) -> f64 {
        creep_m
            .iter()
            .zip(&self.decay)
            .zip(&self.unit_compliance_m_per_n)
            .map(|((x, e), j)| {
                let gap = x - j * force_n;
                gap * gap * (1.0 - e * e) / (2.0 * j)
            })
            .sum()
    }
}

/// min ‖A x − b‖² subject to x ≥ 0, A given by rows: the active-set method
/// of Lawson and Hanson (Solving Least Squares Problems, 1974, ch. 23,
/// algorithm NNLS), each unconstrained subproblem solved by SVD.
fn nonnegative_least_squares(rows: &[(Vec<f64>, f64)], columns: usize) -> Vec<f64> {
    use nalgebra::{DMatrix, DVector};
    let a = DMatrix::from_fn(rows.len(), columns, |i, j| rows[i].0[j]);
    let b = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
    let tol = 1e-12 * a.norm() * b.norm().max(1e-300);
    let mut x = DVector::zeros(columns);
    let mut passive = vec![false; columns];
    // The least-squares solution on the passive set, zero elsewhere.
    let solve_on = |passive: &[bool]| -> DVector<f64> {
        let cols: Vec<usize> = (0..columns).filter(|&j| passive[j]).collect();
        let sub = DMatrix::from_fn(a.nrows(), cols.len(), |i, k| a[(i, cols[k])]);
        let s = sub
            .svd(true, true)
            .solve(&b, 1e-15)
            .unwrap_or_else(|_| DVector::zeros(cols.len()));
        let mut full = DVector::zeros(columns);
        for (k, &j) in cols.iter().enumerate() {
            full[j] = s[k];
        }
        full
    };
    for _ in 0..3 * columns {
        let w = a.transpose() * (&b - &a * &x);
        let Some(t) = (0..columns)
            .filter(|&j| !passive[j] && w[j] > tol)
            .max_by(|&i, &j| w[i].total_cmp(&w[j]))
        else {
            break;
        };
        passive[t] = true;
        for _ in 0..3 * columns {
            let s = solve_on(&passive);
            if (0..columns).all(|j| !passive[j] || s[j] > 0.0) {
                x = s;
                break;
            }
            // Step back to the boundary of x ≥ 0, and free what reaches it.
            let alpha = (0..columns)
                .filter(|&j| passive[j] && s[j] <= 0.0)
                .map(|j| x[j] / (x[j] - s[j]))
                .fold(f64::INFINITY, f64::min);
            x += (s - &x) * alpha;
            for j in 0..columns {
                if passive[j] && x[j] <= 1e-15 {
                    passive[j] = false;
                    x[j] = 0.0;
                }
            }
        }
    }
    x.iter().copied().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nonnegative_least_squares_meets_a_known_optimum() {
        // min (x₀ − 1)² + (x₁ + 2)² + (x₀ + x₁ − 1)²: unconstrained optimum
        // has x₁ < 0; with x₁ = 0 the optimum is x₀ = 1.
        let rows = vec![(vec![1.0, 0.0], 1.0), (vec![0.0, 1.0], -2.0), (vec![1.0, 1.0], 1.0)];
        let x = nonnegative_least_squares(&rows, 2);
        assert!((x[0] - 1.0).abs() < 1e-12 && x[1] == 0.0, "{x:?}");
    }
}
