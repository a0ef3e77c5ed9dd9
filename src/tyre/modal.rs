//! The belt seen at the contact nodes: the plate modes evaluated on the
//! contact grid, the Green's functions they sum to, and the exact modal
//! recursion that replaces the seed's convolution.
//!
//! Green's function of node i for a unit impulse at node j (seed eq. 3.7;
//! plate modes of [`super::plate`]):
//!
//! ```text
//! g_ij(t) = Σ_{n=−N..N} Σ_q e^{i k_n (x_i − x_j)} φ_q(y_i) φ_q(y_j) h_nq(t) / M
//! ```
//!
//! Pairs ±n are complex conjugates, so only n ≥ 0 is stored and the sum is
//! Σ_{n≥0} w_n Re(…), w_0 = 1, w_n = 2.
//!
//! A node stands for its tread element, δx long and one column pitch w wide:
//! its force is a pressure over that area and its displacement the area's
//! mean (a Galerkin projection on element-constant loads), so each mode
//! enters with its element mean, the point value times
//! sinc(k δx/2) sinc(κ w/2). Without it the sum over modes treats the forces
//! as points, and the dissipation they feed into the belt grows without a
//! clear limit as modes are added (docs/model.md, "Modes and record length").
//!
//! The seed discretises the belt displacement as the convolution
//! x2(N) = δt Σ_{m≤N} F_b(m) g((N − m + 1) δt) (seed eq. 3.11, with the zero
//! sample dropped). Because every mode's g is the first component of the
//! propagated state (W, Ẇ) with W(0) = 0, Ẇ(0) = 1, such a sum is produced
//! exactly by a recursion per mode, S(N) = E S(N−1) + Γ P(N), with
//! E = e^{Aδt} ([`super::plate::mode_propagator`]) and P the modal force;
//! texroll holds each force over its step (Γ = ∫₀^δt e^{Aτ}e₂ dτ, weights
//! ∫ g over each step: [`BeltModes::add_held_force`]). Its cost per step is
//! O(nodes × modes) instead of O(nodes² × samples), and it has no record
//! length to truncate.

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::sync::Arc;

use super::params::TyreParams;
use super::plate::{
    belt_modes, lateral_order, lateral_shape, modal_mass_kg, mode_impulse_response, mode_propagator, PlateMode,
};

/// Γ = ∫₀^τ e^{Aσ} e₂ dσ = A⁻¹ (e^{Aτ} − I) e₂ for A = [[0, 1], [−b, −a]]:
/// [(1 − E₁₁ − a E₀₁)/b, E₀₁] (b = ω₀² + iαku_b ≠ 0 for a belt on a foundation).
fn held_response(mode: &PlateMode, belt_velocity: f64, e: &[[Complex64; 2]; 2]) -> [Complex64; 2] {
    let (a, b) = mode.fixed_frame_coefficients(belt_velocity);
    [(Complex64::new(1.0, 0.0) - e[1][1] - a * e[0][1]) / b, e[0][1]]
}

/// The constant parts of a mode's damping integral over a step: its roots
/// λ = −a/2 ± β, b, iku_b, and ∫₀^δt e^{μτ} dτ for μ = λᵢ + λⱼ* and λⱼ*.
#[derive(Debug, Clone, Copy)]
struct StepIntegrals {
    lam: [Complex64; 2],
    b: Complex64,
    iku: Complex64,
    pair: [[Complex64; 2]; 2],
    single: [Complex64; 2],
}

impl StepIntegrals {
    fn new(mode: &PlateMode, belt_velocity: f64, dt: f64) -> Option<Self> {
        let ku = mode.k_circ_per_m * belt_velocity;
        let (a, b) = mode.fixed_frame_coefficients(belt_velocity);
        let beta = (a * a / 4.0 - b).sqrt();
        if (beta * dt).norm() < 1e-6 {
            return None;
        }
        let lam = [-a / 2.0 + beta, -a / 2.0 - beta];
        let integral = |mu: Complex64| {
            if (mu * dt).norm() < 1e-8 {
                Complex64::new(dt, 0.0) * (1.0 + mu * dt / 2.0)
            } else {
                ((mu * dt).exp() - 1.0) / mu
            }
        };
        Some(StepIntegrals {
            lam,
            b,
            iku: Complex64::new(0.0, ku),
            pair: [0, 1].map(|i| [0, 1].map(|j| integral(lam[i] + lam[j].conj()))),
            single: [0, 1].map(|j| integral(lam[j].conj())),
        })
    }
}

/// (a, b, ku) of a mode's equation Ẅ + aẆ + bW = P.
fn w_fallback(mode: &PlateMode, belt_velocity: f64) -> (Complex64, Complex64, f64) {
    let (a, b) = mode.fixed_frame_coefficients(belt_velocity);
    (a, b, mode.k_circ_per_m * belt_velocity)
}

/// ∫ Re[(Ṡ + iku S) Ṡ*] over a step by Simpson's rule on 64 intervals, for
/// the (rare) critically damped mode where the closed form degenerates.
fn simpson_mode_power(s: &[Complex64; 2], p: &Complex64, (a, b, ku): (Complex64, Complex64, f64), dt: f64) -> f64 {
    let parts = 64;
    let h = dt / parts as f64;
    let (mut x, mut v) = (s[0], s[1]);
    let power = |x: Complex64, v: Complex64| ((v + Complex64::new(0.0, ku) * x) * v.conj()).re;
    let mut sum = power(x, v);
    for k in 1..=parts {
        // Classical Runge-Kutta on ẍ = p − a ẋ − b x.
        let f = |x: Complex64, v: Complex64| (v, p - a * v - b * x);
        let (k1x, k1v) = f(x, v);
        let (k2x, k2v) = f(x + k1x * (h / 2.0), v + k1v * (h / 2.0));
        let (k3x, k3v) = f(x + k2x * (h / 2.0), v + k2v * (h / 2.0));
        let (k4x, k4v) = f(x + k3x * h, v + k3v * h);
        x += (k1x + 2.0 * k2x + 2.0 * k3x + k4x) * (h / 6.0);
        v += (k1v + 2.0 * k2v + 2.0 * k3v + k4v) * (h / 6.0);
        let w = if k == parts {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += w * power(x, v);
    }
    sum * h / 3.0
}

/// Positions of the potential contact nodes, row-major: node = row · columns + column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactGrid {
    /// Along-track position of each row in the fixed frame, m; row 0 is the
    /// leading edge (largest x), rows step by −δx. The tread moves from row r
    /// to row r + n_t each time step.
    pub row_x_m: Vec<f64>,
    /// Lateral position of each column from the belt edge, m.
    pub column_y_m: Vec<f64>,
    /// Element length δx, m.
    pub element_length_m: f64,
    /// Column pitch, m.
    pub column_pitch_m: f64,
}

impl ContactGrid {
    pub fn rows(&self) -> usize {
        self.row_x_m.len()
    }
    pub fn columns(&self) -> usize {
        self.column_y_m.len()
    }
    pub fn nodes(&self) -> usize {
        self.rows() * self.columns()
    }
    pub fn node(&self, row: usize, column: usize) -> usize {
        row * self.columns() + column
    }
    /// (x, y) of node i, m.
    pub fn position(&self, i: usize) -> (f64, f64) {
        let c = self.columns();
        (self.row_x_m[i / c], self.column_y_m[i % c])
    }
}

/// The modal model of the rolling belt on a contact grid.
#[derive(Debug, Clone)]
pub struct BeltModes {
    pub modes: Arc<[PlateMode]>,
    /// e^{i k_n x_r}, indexed [n][row] (n = 0..=n_max).
    row_phase: Arc<[Vec<Complex64>]>,
    /// The element mean of e^{ikx} relative to its centre value, sinc(kδx/2), per n.
    row_mean: Arc<[f64]>,
    /// The lateral shape φ_q(y_c) of the j-th lateral mode (cos κ_q y on the
    /// sidewalls, sin κ_q y pinned: [`super::plate::lateral_shape`]) times
    /// its column mean, indexed [j − 1][column].
    lateral: Arc<[Vec<f64>]>,
    /// Propagator e^{Aδt} of each mode, in `modes` order.
    propagator: Arc<[[[Complex64; 2]; 2]]>,
    /// Response Γ = ∫₀^δt e^{Aτ} e₂ dτ of each mode's state to a unit modal
    /// force held over the step.
    hold: Arc<[[Complex64; 2]]>,
    /// Loads are symmetric about the centre line and only the symmetric modes are
    /// kept ([`BeltModes::symmetric_lateral_only`]): projections and evaluations
    /// use half the columns.
    mirrored: bool,
    /// Per-mode constants of the closed-form damping integral (None for a
    /// critically damped mode).
    step_integrals: Arc<[Option<StepIntegrals>]>,

    n_max: usize,
    q_max: usize,
    rows: usize,
    columns: usize,
    modal_mass_kg: f64,
    /// Row pitch δx, m (rows are uniformly spaced).
    row_pitch_m: f64,
    belt_velocity_m_per_s: f64,
    dt_s: f64,
}

/// The modal state of the belt, (W, Ẇ) per mode, scaled by δt (see module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct BeltState {
    pub modal: Vec<[Complex64; 2]>,
}

impl BeltModes {
    /// Modes 0 ≤ n ≤ n_max and the first q_max lateral modes
    /// ([`super::plate::lateral_order`]), rolling at `speed_m_per_s`,
    /// stepped by `dt_s`.
    pub fn new(
        tyre: &TyreParams,
        grid: &ContactGrid,
        n_max: usize,
        q_max: usize,
        speed_m_per_s: f64,
        dt_s: f64,
    ) -> Self {
        debug_assert!(
            grid.row_x_m
                .windows(2)
                .all(|w| ((w[0] - w[1]) - grid.element_length_m).abs() < 1e-9),
            "contact rows must be spaced by the element length"
        );
        let modes = belt_modes(tyre, n_max, q_max, speed_m_per_s);
        let belt_velocity = -speed_m_per_s;
        // Each node stands for its element (δx along, one column pitch
        // across): forces act as pressure over it, and its displacement is
        // the element's mean. The mode's mean over the element is its value
        // at the centre times sinc(kδx/2) sinc(κw/2).
        let sinc = |u: f64| if u.abs() < 1e-8 { 1.0 } else { u.sin() / u };
        // A ring's mode moves tangential mass too (M_n = M/share): scaling
        // its shape by √share, in both the projection and the evaluation,
        // puts 1/M_n into every pair sum and energy without a mass per mode.
        let row_mean: Vec<f64> = (0..=n_max)
            .map(|n| {
                let share = modes.get(n * q_max).map_or(1.0, |m| m.radial_share);
                sinc(n as f64 / tyre.radius_m * grid.element_length_m / 2.0) * share.sqrt()
            })
            .collect();
        let row_phase = (0..=n_max)
            .map(|n| {
                let k = n as f64 / tyre.radius_m;
                let mean = row_mean[n];
                grid.row_x_m
                    .iter()
                    .map(|&x| Complex64::from_polar(mean, k * x))
                    .collect()
            })
            .collect();
        let lateral = (1..=q_max)
            .map(|j| {
                let q = lateral_order(tyre.belt_edges, j);
                let kappa = q as f64 * std::f64::consts::PI / tyre.belt_width_m;
                let mean = sinc(kappa * grid.column_pitch_m / 2.0);
                grid.column_y_m
                    .iter()
                    .map(|&y| mean * lateral_shape(tyre, q, y))
                    .collect()
            })
            .collect();
        let propagator: Vec<_> = modes.iter().map(|m| mode_propagator(m, belt_velocity, dt_s)).collect();

        let hold = modes
            .iter()
            .zip(&propagator)
            .map(|(m, e)| held_response(m, belt_velocity, e))
            .collect();
        let step_integrals = modes
            .iter()
            .map(|m| StepIntegrals::new(m, belt_velocity, dt_s))
            .collect();

        BeltModes {
            modes: modes.into(),
            row_phase,
            row_mean: row_mean.into(),
            lateral,
            propagator: propagator.into(),
            hold,
            step_integrals,
            mirrored: false,
            n_max,
            q_max,
            rows: grid.rows(),
            columns: grid.columns(),
            modal_mass_kg: modal_mass_kg(tyre),
            row_pitch_m: grid.element_length_m,
            belt_velocity_m_per_s: belt_velocity,
            dt_s,
        }
    }

    pub fn nodes(&self) -> usize {
        self.rows * self.columns
    }
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }
    pub fn n_max(&self) -> usize {
        self.n_max
    }
    pub fn q_max(&self) -> usize {
        self.q_max
    }

    fn weight(n: usize) -> f64 {
        if n == 0 {
            1.0
        } else {
            2.0
        }
    }

    fn index(&self, n: usize, q: usize) -> usize {
        n * self.q_max + (q - 1)
    }

    /// Node-to-node sum Σ_k w_n Re(φ_k(i) conj φ_k(j) c_k) / M for per-mode
    /// complex coefficients c_k (`modes` order).
    fn pair_sum(&self, i: usize, j: usize, coeff: impl Fn(usize) -> Complex64) -> f64 {
        let (ri, ci) = (i / self.columns, i % self.columns);
        let (rj, cj) = (j / self.columns, j % self.columns);
        let mut sum = 0.0;
        for n in 0..=self.n_max {
            let phase = self.row_phase[n][ri] * self.row_phase[n][rj].conj();
            let mut lat = Complex64::new(0.0, 0.0);
            for q in 1..=self.q_max {
                let shape = self.lateral[q - 1][ci] * self.lateral[q - 1][cj];
                lat += coeff(self.index(n, q)) * shape;
            }
            sum += Self::weight(n) * (phase * lat).re;
        }
        sum / self.modal_mass_kg
    }

    /// The same sum as [`Self::pair_sum`] for every row offset and column
    /// pair at once, using that the belt is uniform around the circumference
    /// (g_ij depends on x_i − x_j only). Returns a dense nodes × nodes matrix.
    fn dense_by_offset(&self, coeff: impl Fn(usize) -> Complex64) -> Vec<f64> {
        let (rows, cols) = (self.rows, self.columns);
        let offsets = 2 * rows - 1;
        let mut table = vec![0.0; offsets * cols * cols];
        let coeffs: Vec<Complex64> = (0..self.modes.len()).map(coeff).collect();
        let along = self.offset_phases();
        for ci in 0..cols {
            for cj in 0..cols {
                // Lateral sums per n: Σ_q c_k φ_q(y_i) φ_q(y_j).
                let lat: Vec<Complex64> = (0..=self.n_max)
                    .map(|n| {
                        (1..=self.q_max)
                            .map(|q| coeffs[self.index(n, q)] * (self.lateral[q - 1][ci] * self.lateral[q - 1][cj]))
                            .sum()
                    })
                    .collect();
                for (o, phases) in along.iter().enumerate() {
                    let mut sum = 0.0;
                    for (n, (l, phase)) in lat.iter().zip(phases).enumerate() {
                        sum += Self::weight(n) * (phase * l).re;
                    }
                    table[(o * cols + ci) * cols + cj] = sum / self.modal_mass_kg;
                }
            }
        }
        let nodes = self.nodes();
        let mut dense = vec![0.0; nodes * nodes];
        for i in 0..nodes {
            for j in 0..nodes {
                let o = (i / cols) + rows - 1 - (j / cols);
                dense[i * nodes + j] = table[(o * cols + i % cols) * cols + j % cols];
            }
        }
        dense
    }

    /// The same sum as [`Self::dense_by_offset`], grouped by lateral order:
    /// per q the kernel T_q(δ) = Σ_n w_n Re(c_nq sinc_n² e^{ik_n(x_i − x_j)}) / M
    /// of the row offset δ, with the lateral shape on both sides.
    fn separable_by_offset(&self, coeff: impl Fn(usize) -> Complex64) -> super::SeparableCompliance {
        let coeffs: Vec<Complex64> = (0..self.modes.len()).map(coeff).collect();
        let phases = self.offset_phases();
        let along: Vec<Vec<f64>> = (1..=self.q_max)
            .map(|q| {
                phases
                    .iter()
                    .map(|phase| {
                        let sum: f64 = phase
                            .iter()
                            .enumerate()
                            .map(|(n, p)| Self::weight(n) * (p * coeffs[self.index(n, q)]).re)
                            .sum();
                        sum / self.modal_mass_kg
                    })
                    .collect()
            })
            .collect();
        super::SeparableCompliance::new(self.rows, self.columns, &self.lateral, &self.lateral, &along)
    }

    /// The along-track factor sinc_n² e^{ik_n Δx} of each row offset o
    /// (r_i − r_j = o − (rows − 1), so x_i − x_j = −(r_i − r_j) δx) and
    /// order n, [o][n]: what every column pair and lateral order share.
    fn offset_phases(&self) -> Vec<Vec<Complex64>> {
        let rows = self.rows;
        (0..2 * rows - 1)
            .map(|o| {
                let dx = -((o as f64) - (rows as f64 - 1.0)) * self.row_pitch_m;
                (0..=self.n_max)
                    .map(|n| {
                        let k = self.modes[self.index(n, 1)].k_circ_per_m;
                        Complex64::from_polar(self.row_mean[n] * self.row_mean[n], k * dx)
                    })
                    .collect()
            })
            .collect()
    }

    /// [`Self::instantaneous_compliance`] as a separable operator.
    pub fn instantaneous_separable(&self) -> super::SeparableCompliance {
        self.separable_by_offset(|k| self.hold[k][0])
    }

    /// [`Self::static_compliance`] for all node pairs, m/N (row-major).
    pub fn static_compliance_matrix(&self) -> Vec<f64> {
        self.dense_by_offset(|k| self.static_coefficient(k))
    }

    /// [`Self::static_compliance_matrix`] as a separable operator.
    pub fn static_separable(&self) -> super::SeparableCompliance {
        self.separable_by_offset(|k| self.static_coefficient(k))
    }

    /// Mode k's steady response per unit modal mass, 1/(ω₀² + iαku_b).
    fn static_coefficient(&self, k: usize) -> Complex64 {
        let m = &self.modes[k];
        Complex64::new(
            m.omega_static_rad_s.powi(2),
            m.damping_per_s * m.k_circ_per_m * self.belt_velocity_m_per_s,
        )
        .inv()
    }

    /// g_ij(t), m/(N·s): displacement at node i per unit impulse at node j.
    pub fn green(&self, i: usize, j: usize, t_s: f64) -> f64 {
        let u = self.belt_velocity_m_per_s;
        self.pair_sum(i, j, |k| mode_impulse_response(&self.modes[k], u, t_s))
    }

    /// Static compliance of the rolling belt, C_ij = ∫₀^∞ g_ij dt, m/N: the
    /// steady response to a constant force, 1/(ω₀² + iαku_b) per unit modal
    /// mass (the modal equation of [`super::plate`] at d/dt = 0).
    pub fn static_compliance(&self, i: usize, j: usize) -> f64 {
        self.pair_sum(i, j, |k| self.static_coefficient(k))
    }

    /// Receptance H_ij(ω) = ∫₀^∞ g_ij(t) e^{−iωt} dt, m/N, in closed form:
    /// each mode's Ẅ + aẆ + bW = δ(t) transforms to 1/(b + iωa − ω²) per
    /// unit modal mass, (a, b) its fixed-frame coefficients
    /// ([`PlateMode::fixed_frame_coefficients`]; on the plate
    /// 1/(ω_L² − (ω + ku_b)² + iα(ω + ku_b)), ω_L² = ω₀² + k²u_b²).
    pub fn receptance(&self, i: usize, j: usize, omega_rad_s: f64) -> Complex64 {
        // Σ over ±n of a real g gives H(ω) = Σ_{n≥0} w_n [½(φφ* H_n + conj-pair)],
        // so sum both members of each pair explicitly.
        let (ri, ci) = (i / self.columns, i % self.columns);
        let (rj, cj) = (j / self.columns, j % self.columns);
        let mut sum = Complex64::new(0.0, 0.0);
        for (k, m) in self.modes.iter().enumerate() {
            let n = k / self.q_max;
            let q = k % self.q_max;
            let shape = self.lateral[q][ci] * self.lateral[q][cj];
            let phase = self.row_phase[n][ri] * self.row_phase[n][rj].conj();
            for sign in [1.0, -1.0] {
                if n == 0 && sign < 0.0 {
                    continue;
                }
                // The −n member is the conjugate wave: k → −k.
                let (a, b) = m.fixed_frame_coefficients(sign * self.belt_velocity_m_per_s);
                let denom = b + Complex64::i() * omega_rad_s * a - omega_rad_s * omega_rad_s;
                let ph = if sign > 0.0 { phase } else { phase.conj() };
                sum += ph * shape / denom;
            }
        }
        sum / self.modal_mass_kg
    }

    /// The instantaneous compliance G1_ij = ∫₀^δt g_ij dτ, m/N: how far node
    /// i moves within the step in which node j is loaded. The seed's eq. 3.11
    /// takes g(δt)δt, the rectangle rule of the same integral; see
    /// [`Self::add_held_force`] for why the exact integral is used here.
    pub fn instantaneous_compliance(&self) -> Vec<f64> {
        self.dense_by_offset(|k| self.hold[k][0])
    }

    pub fn zero_state(&self) -> BeltState {
        BeltState {
            modal: vec![[Complex64::new(0.0, 0.0); 2]; self.modes.len()],
        }
    }

    /// Modal forces P_k = Σ_j F_j conj φ_k(j), N, for node forces F (row-major).
    /// On an area run the orders n are shared with a second core in turns
    /// ([`crate::parallel::fill_in_turns`]); each P_k is the same sum
    /// either way.
    pub fn project(&self, forces_n: &[f64]) -> Vec<Complex64> {
        // Only the rows that carry a force change contribute; on a grid that
        // clears the texture, the margin rows are mostly unloaded.
        let loaded = super::loaded_rows(forces_n, self.columns);
        let orders = self.n_max + 1;
        let mut p = vec![Complex64::new(0.0, 0.0); orders * self.q_max];
        if p.is_empty() {
            return p;
        }
        if !crate::parallel::worth_sharing(orders * loaded.len() * self.used_columns()) {
            self.project_orders(forces_n, loaded, 0..orders, &mut p);
        } else {
            let (modes, forces) = (self.clone(), forces_n.to_vec());
            crate::parallel::fill_in_turns(&mut p, self.q_max, move |orders, out| {
                modes.project_orders(&forces, loaded.clone(), orders, out)
            });
        }
        p
    }

    /// The modal forces of the orders n in `orders` (every lateral mode of
    /// each, in `modes` order, into `out`), from the forces on the rows
    /// `loaded`.
    fn project_orders(&self, forces_n: &[f64], loaded: Range<usize>, orders: Range<usize>, out: &mut [Complex64]) {
        // A mirrored model sees symmetric forces: half the columns, twice.
        let cols = self.used_columns();
        let twice = if self.mirrored { 2.0 } else { 1.0 };
        // Real and imaginary parts of Σ_r conj(e^{ik x_r}) F_rc apart, so
        // the column loops are plain multiply-adds the compiler vectorises.
        let (mut re, mut im) = (vec![0.0; cols], vec![0.0; cols]);
        for (n, p) in orders.zip(out.chunks_exact_mut(self.q_max)) {
            re.fill(0.0);
            im.fill(0.0);
            for (r, phase) in self.row_phase[n].iter().enumerate().take(loaded.end).skip(loaded.start) {
                let (c, s) = (phase.re, -phase.im);
                let row = &forces_n[r * self.columns..r * self.columns + cols];
                for ((a, b), &f) in re.iter_mut().zip(im.iter_mut()).zip(row) {
                    *a += c * f;
                    *b += s * f;
                }
            }
            for (lat, p) in self.lateral[..self.q_max].iter().zip(p.iter_mut()) {
                let mut s = Complex64::new(0.0, 0.0);
                for ((a, b), &l) in re.iter().zip(&im).zip(lat) {
                    s += Complex64::new(a * l, b * l);
                }
                *p = s * twice;
            }
        }
    }

    /// Columns a projection or an evaluation works on: a mirrored model's
    /// first half (its loads are symmetric), else all.
    fn used_columns(&self) -> usize {
        if self.mirrored {
            self.columns / 2
        } else {
            self.columns
        }
    }

    /// Node displacements Σ_k w_n Re(φ_k(i) a_k) / M, m, of modal amplitudes a.
    /// On an area run the rows are shared with a second core in turns;
    /// each displacement is the same sum either way.
    pub fn evaluate(&self, amplitudes: &[Complex64], out_m: &mut [f64]) {
        let (cols, used) = (self.columns, self.used_columns());
        let across = self.across(amplitudes);
        if !crate::parallel::worth_sharing((self.n_max + 1) * self.rows * used) {
            self.evaluate_rows(&across, 0..self.rows, out_m);
        } else {
            let (modes, across) = (self.clone(), Arc::new(across));
            crate::parallel::fill_in_turns(out_m, cols, move |rows, out| modes.evaluate_rows(&across, rows, out));
        }
        // A mirrored model's loads are symmetric: its first half of the
        // columns, copied to their mirrors.
        if self.mirrored {
            for r in 0..self.rows {
                for c in 0..used {
                    out_m[r * cols + cols - 1 - c] = out_m[r * cols + c];
                }
            }
        }
    }

    /// Each order's lateral sums Σ_q a_nq φ_q(y_c) w_n / M on the used
    /// columns, real and imaginary parts apart ([n][column]), so the row
    /// loops of [`Self::evaluate_rows`] are plain multiply-adds the
    /// compiler vectorises.
    fn across(&self, amplitudes: &[Complex64]) -> (Vec<f64>, Vec<f64>) {
        let used = self.used_columns();
        let (mut xr, mut xi) = (vec![0.0; (self.n_max + 1) * used], vec![0.0; (self.n_max + 1) * used]);
        for n in 0..=self.n_max {
            for c in 0..used {
                let mut s = Complex64::new(0.0, 0.0);
                for q in 1..=self.q_max {
                    s += amplitudes[self.index(n, q)] * self.lateral[q - 1][c];
                }
                let x = s * (Self::weight(n) / self.modal_mass_kg);
                (xr[n * used + c], xi[n * used + c]) = (x.re, x.im);
            }
        }
        (xr, xi)
    }

    /// The displacements of the rows `rows` (`out_m` holds exactly those
    /// rows) from the lateral sums of [`Self::across`], the orders added in
    /// turn.
    fn evaluate_rows(&self, (xr, xi): &(Vec<f64>, Vec<f64>), rows: Range<usize>, out_m: &mut [f64]) {
        let (cols, used) = (self.columns, self.used_columns());
        out_m.fill(0.0);
        for n in 0..=self.n_max {
            let (xr, xi) = (&xr[n * used..(n + 1) * used], &xi[n * used..(n + 1) * used]);
            for (phase, row) in self.row_phase[n][rows.clone()].iter().zip(out_m.chunks_exact_mut(cols)) {
                for ((o, a), b) in row[..used].iter_mut().zip(xr).zip(xi) {
                    *o += phase.re * a - phase.im * b;
                }
            }
        }
    }

    /// The state one step ahead with no force in the new step: E S. Its first
    /// components are the belt displacement the past forces cause now.
    pub fn propagate(&self, state: &BeltState) -> BeltState {
        let modal = state
            .modal
            .iter()
            .zip(self.propagator.iter())
            .map(|(s, e)| [e[0][0] * s[0] + e[0][1] * s[1], e[1][0] * s[0] + e[1][1] * s[1]])
            .collect();
        BeltState { modal }
    }

    /// Adds the step's own modal impulses δt P (the second term of
    /// S(N) = E S(N−1) + δt E e₂ P(N)) to a propagated state.
    pub fn add_impulse(&self, propagated: &mut BeltState, modal_force_n: &[Complex64]) {
        for ((s, e), p) in propagated
            .modal
            .iter_mut()
            .zip(self.propagator.iter())
            .zip(modal_force_n)
        {
            let dp = p * self.dt_s;
            s[0] += e[0][1] * dp;
            s[1] += e[1][1] * dp;
        }
    }

    /// Adds the response to the step's modal forces P held constant over the
    /// step: S(N) = E S(N−1) + Γ P(N). This is the seed's convolution
    /// (eq. 3.11) with each force acting over its own step rather than as an
    /// impulse at its end, i.e. with weights ∫ g over each step in place of
    /// g(m δt) δt. The two agree as δt → 0; the held force keeps the energy
    /// balance: an impulse per step pumps ½ F·G1·F per step into the modes
    /// above the step's Nyquist frequency even for a constant force, which
    /// does no work in continuous time and none here.
    pub fn add_held_force(&self, propagated: &mut BeltState, modal_force_n: &[Complex64]) {
        for ((s, g), p) in propagated.modal.iter_mut().zip(self.hold.iter()).zip(modal_force_n) {
            s[0] += g[0] * p;
            s[1] += g[1] * p;
        }
    }

    /// Energy the belt's damping takes out of the fixed-frame balance over a
    /// step from `start` under held modal forces P, J: the integral of
    /// [`Self::fixed_frame_damping_power_w`] over the step, in closed form.
    /// Within a step each mode's state is z(τ) = z_p + c₁v₁e^{λ₁τ} + c₂v₂e^{λ₂τ}
    /// (z_p = (P/b, 0) the held force's static response, λ = −a/2 ± β,
    /// v = (1, λ)), so the power is a sum of exponentials e^{(λᵢ + λⱼ*)τ} and
    /// e^{λⱼ*τ}, each integrated exactly. On an area run's second core the
    /// upper half of the modes is integrated there; the modes' energies are
    /// added in order here, so the sum is the same either way.
    pub fn damping_energy_over_step(&self, start: &BeltState, modal_force_n: &[Complex64]) -> f64 {
        let count = self.modes.len();
        let energies = if !crate::parallel::worth_sharing(count * MULTIPLY_ADDS_PER_MODE_ENERGY) {
            self.mode_energies(&start.modal, modal_force_n, 0..count)
        } else {
            let middle = count / 2;
            let upper = {
                let (modes, states, forces) = (
                    self.clone(),
                    start.modal[middle..].to_vec(),
                    modal_force_n[middle..].to_vec(),
                );
                move || modes.mode_energies(&states, &forces, middle..count)
            };
            let (mut lower, rest) =
                crate::parallel::join(|| self.mode_energies(&start.modal, modal_force_n, 0..middle), upper);
            lower.extend(rest);
            lower
        };
        energies.iter().fold(0.0, |sum, e| sum + e)
    }

    /// The damping energy over the step of each mode of `modes`, J, from its
    /// start state and held force (`states` and `forces` from the first of
    /// `modes` on).
    fn mode_energies(&self, states: &[[Complex64; 2]], forces: &[Complex64], modes: Range<usize>) -> Vec<f64> {
        modes
            .zip(states.iter().zip(forces))
            .map(|(k, (s, p))| {
                let n = k / self.q_max;
                let Some(w) = &self.step_integrals[k] else {
                    let mode = &self.modes[k];
                    return Self::weight(n) * mode.damping_per_s / self.modal_mass_kg
                        * simpson_mode_power(s, p, w_fallback(mode, self.belt_velocity_m_per_s), self.dt_s);
                };
                let zp = *p / w.b;
                let (d0, d1) = (s[0] - zp, s[1]);
                let c2 = (d1 - w.lam[0] * d0) / (w.lam[1] - w.lam[0]);
                let c = [d0 - c2, c2];
                let big_a = [c[0] * (w.lam[0] + w.iku), c[1] * (w.lam[1] + w.iku)];
                let big_b = [c[0] * w.lam[0], c[1] * w.lam[1]];
                let mut acc = Complex64::new(0.0, 0.0);
                for (a_i, pair_i) in big_a.iter().zip(&w.pair) {
                    for (b_j, integral) in big_b.iter().zip(pair_i) {
                        acc += a_i * b_j.conj() * integral;
                    }
                }
                for (b_j, integral) in big_b.iter().zip(&w.single) {
                    acc += w.iku * zp * b_j.conj() * integral;
                }
                Self::weight(n) * self.modes[k].damping_per_s * acc.re / self.modal_mass_kg
            })
            .collect()
    }

    /// First components of the state (the modal displacements W).
    pub fn displacement_amplitudes(state: &BeltState) -> Vec<Complex64> {
        state.modal.iter().map(|s| s[0]).collect()
    }

    /// The damping term of the belt's energy balance in the fixed frame, W.
    /// For each mode, Re[(Ẅ + (α + 2iγku_b)Ẇ + (ω₀² + iαku_b)W − P/M) Ẇ*] = 0
    /// (module docs of [`super::plate`]; γ = 1 there, γ_n on the ring of
    /// [`super::ring`]) splits into d/dt ½(|Ẇ|² + ω₀²|W|²), the gyroscopic
    /// term (no work, whatever γ) and α Re[(Ẇ + iku_b W) Ẇ*]: the Rayleigh
    /// force on the material velocity times the fixed-frame velocity. Summed
    /// over the modes with the modal mass (amplitudes here carry M), this is
    /// what the belt dissipates of the power Σ F_b ẋ2 fed in at fixed nodes.
    pub fn fixed_frame_damping_power_w(&self, state: &BeltState) -> f64 {
        let mut p = 0.0;
        for (k, (m, s)) in self.modes.iter().zip(&state.modal).enumerate() {
            let n = k / self.q_max;
            let ku = m.k_circ_per_m * self.belt_velocity_m_per_s;
            let material = s[1] + Complex64::i() * ku * s[0];
            p += Self::weight(n) * m.damping_per_s * (material * s[1].conj()).re;
        }
        p / self.modal_mass_kg
    }

    /// The fixed-frame energy of the belt's dynamic part, J:
    /// Σ_k ½ (|Ẇ|² + ω₀²|W|²) M, whose rate is the power fed in minus
    /// [`Self::fixed_frame_damping_power_w`].
    pub fn fixed_frame_energy_j(&self, state: &BeltState) -> f64 {
        let mut e = 0.0;
        for (k, (m, s)) in self.modes.iter().zip(&state.modal).enumerate() {
            let n = k / self.q_max;
            e += Self::weight(n) * 0.5 * (s[1].norm_sqr() + m.omega_static_rad_s.powi(2) * s[0].norm_sqr());
        }
        e / self.modal_mass_kg
    }

    /// The belt restricted to the lateral modes symmetric about the centre
    /// line (every other lateral mode, the first included:
    /// [`PlateMode::symmetric`]). Loads symmetric about it excite none of the
    /// others, so for them this model moves exactly as the full one, at half
    /// the cost. Requires columns placed symmetrically (as the contact grid is).
    pub fn symmetric_lateral_only(&self) -> BeltModes {
        let keep: Vec<usize> = (0..self.modes.len()).filter(|&k| self.modes[k].symmetric).collect();
        fn pick<T: Copy>(v: &[T], keep: &[usize]) -> Vec<T> {
            keep.iter().map(|&k| v[k]).collect()
        }
        BeltModes {
            modes: keep.iter().map(|&k| self.modes[k]).collect(),
            row_phase: self.row_phase.clone(),
            row_mean: self.row_mean.clone(),
            lateral: (0..self.q_max)
                .filter(|q| q % 2 == 0)
                .map(|q| self.lateral[q].clone())
                .collect(),
            propagator: pick(&self.propagator, &keep).into(),
            hold: pick(&self.hold, &keep).into(),
            step_integrals: pick(&self.step_integrals, &keep).into(),
            n_max: self.n_max,
            q_max: self.q_max.div_ceil(2),
            mirrored: self.columns % 2 == 0,
            ..self.clone()
        }
    }

    /// The same Green's functions as first-order modes in the fixed frame,
    /// g_ij(t) = Σ_k 2 Re(r_k,i l_k,j e^{λ_k t}) (the `"complex"` form of
    /// [`super::fe`]): each stored (n, q) gives its two roots λ = −a/2 ± β
    /// with r = φ(i) and l = ±w_n φ*(j) / (2M(λ₁ − λ₂)), from
    /// h = (e^{λ₁t} − e^{λ₂t})/(λ₁ − λ₂). A critically damped mode has no
    /// such split and is refused.
    #[allow(clippy::type_complexity)]
    pub fn first_order_form(&self) -> Result<(Vec<Complex64>, Vec<Vec<Complex64>>, Vec<Vec<Complex64>>), String> {
        let nodes = self.nodes();
        let (mut lambda, mut right, mut left) = (Vec::new(), Vec::new(), Vec::new());
        for (k, m) in self.modes.iter().enumerate() {
            let (n, q) = (k / self.q_max, k % self.q_max);
            let (a, b) = m.fixed_frame_coefficients(self.belt_velocity_m_per_s);
            let beta = (a * a / 4.0 - b).sqrt();
            if beta.norm() < 1e-9 * b.norm().sqrt() {
                return Err(format!("mode n = {}, q = {} is critically damped", m.n, m.q));
            }
            let roots = [-a / 2.0 + beta, -a / 2.0 - beta];
            let scale = Self::weight(n) / (2.0 * self.modal_mass_kg * (roots[0] - roots[1]));
            let shape: Vec<Complex64> = (0..nodes)
                .map(|i| self.row_phase[n][i / self.columns] * self.lateral[q][i % self.columns])
                .collect();
            for (root, sign) in roots.into_iter().zip([1.0, -1.0]) {
                lambda.push(root);
                right.push(shape.clone());
                left.push(shape.iter().map(|s| s.conj() * scale * sign).collect());
            }
        }
        Ok((lambda, right, left))
    }
}

/// About the complex multiply-adds of one mode's closed-form damping
/// energy, as real ones: eight products of the pair and single sums and
/// the constants.
const MULTIPLY_ADDS_PER_MODE_ENERGY: usize = 40;

/// The plate (on its sidewalls or pinned) as a belt law: its own damping
/// law, integrated in closed form, and modes symmetric or antisymmetric
/// about the centre line by construction.
impl super::Belt for BeltModes {
    fn nodes(&self) -> usize {
        BeltModes::nodes(self)
    }
    fn dt_s(&self) -> f64 {
        BeltModes::dt_s(self)
    }
    fn modes_kept(&self) -> usize {
        // n = 0 is real: its ± pair is one mode per lateral order.
        self.modes.len() * 2 - self.q_max()
    }
    fn instantaneous_compliance(&self) -> Vec<f64> {
        BeltModes::instantaneous_compliance(self)
    }
    fn instantaneous_separable(&self) -> Option<super::SeparableCompliance> {
        Some(BeltModes::instantaneous_separable(self))
    }
    fn static_separable(&self) -> Option<super::SeparableCompliance> {
        Some(BeltModes::static_separable(self))
    }
    fn green(&self, i: usize, j: usize, t_s: f64) -> f64 {
        BeltModes::green(self, i, j, t_s)
    }
    fn static_compliance(&self, i: usize, j: usize) -> f64 {
        BeltModes::static_compliance(self, i, j)
    }
    fn static_compliance_matrix(&self) -> Vec<f64> {
        BeltModes::static_compliance_matrix(self)
    }
    fn zero_state(&self) -> BeltState {
        BeltModes::zero_state(self)
    }
    fn propagate(&self, state: &BeltState) -> BeltState {
        BeltModes::propagate(self, state)
    }
    fn evaluate(&self, state: &BeltState, out_m: &mut [f64]) {
        BeltModes::evaluate(self, &Self::displacement_amplitudes(state), out_m)
    }
    fn project(&self, forces_n: &[f64]) -> Vec<Complex64> {
        BeltModes::project(self, forces_n)
    }
    fn add_held_force(&self, state: &mut BeltState, modal_force_n: &[Complex64]) {
        BeltModes::add_held_force(self, state, modal_force_n)
    }
    fn damping_energy_over_step(&self, start: &BeltState, modal_force_n: &[Complex64]) -> Option<f64> {
        Some(BeltModes::damping_energy_over_step(self, start, modal_force_n))
    }
    fn fixed_frame_energy_j(&self, state: &BeltState) -> Option<f64> {
        Some(BeltModes::fixed_frame_energy_j(self, state))
    }
    fn accounts_damping(&self) -> bool {
        true
    }
    fn slowest_mode_decay_per_s(&self) -> Option<f64> {
        Some(self.modes.iter().map(|m| m.damping_per_s).fold(f64::INFINITY, f64::min))
    }
    fn green_decay(&self, node: usize, max_time_s: f64) -> super::summary::GreenDecay {
        super::summary::green_decay(self, node, max_time_s)
    }
    fn symmetric_half(&self) -> Option<std::sync::Arc<dyn super::Belt>> {
        Some(std::sync::Arc::new(self.symmetric_lateral_only()))
    }
    fn plate(&self) -> Option<&BeltModes> {
        Some(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tyre::Belt;

    /// A step's belt work on two cores (the projection, the evaluation and
    /// the damping energy, each split) gives the numbers of one core, to
    /// the bit, on the default tyre, whose sizes pass every split's bar.
    #[test]
    fn a_belt_step_on_two_cores_is_the_step_on_one_to_the_bit() {
        let tyre = crate::tyre::tyre_for(&crate::tyre::TyreSpec::default()).unwrap();
        let belt = tyre.belt.plate().expect("the default belt is modal");
        let nodes = belt.nodes();
        let forces: Vec<f64> = (0..nodes).map(|i| 40.0 * (i as f64 * 0.37).cos()).collect();
        let loaded = super::super::loaded_rows(&forces, belt.columns);
        assert!((belt.n_max + 1) * loaded.len() * belt.used_columns() >= crate::parallel::SHARE_MULTIPLY_ADDS);
        assert!((belt.n_max + 1) * belt.rows * belt.used_columns() >= crate::parallel::SHARE_MULTIPLY_ADDS);
        assert!(belt.modes.len() * MULTIPLY_ADDS_PER_MODE_ENERGY >= crate::parallel::SHARE_MULTIPLY_ADDS);
        let step = || {
            let p = Belt::project(belt, &forces);
            let mut state = belt.zero_state();
            belt.add_held_force(&mut state, &p);
            let state = belt.propagate(&state);
            let mut out = vec![0.0; nodes];
            Belt::evaluate(belt, &state, &mut out);
            let energy = belt.damping_energy_over_step(&state, &p);
            (p, out, energy.to_bits())
        };
        let alone = step();
        assert!(alone.2 != 0, "a loaded belt dissipates");
        if let Some(split) = crate::parallel::with_second_core_for_test(step) {
            assert_eq!((&split.0, &split.1, split.2), (&alone.0, &alone.1, alone.2));
        }
    }
}
