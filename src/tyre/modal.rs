//! The belt seen at the contact nodes: the plate modes evaluated on the
//! contact grid, the Green's functions they sum to, and the exact modal
//! recursion that replaces the seed's convolution.
//!
//! Green's function of node i for a unit impulse at node j (seed eq. 3.7;
//! plate modes of [`super::plate`]):
//!
//! ```text
//! g_ij(t) = Σ_{n=−N..N} Σ_{q=1..Q} e^{i k_n (x_i − x_j)} sin κ_q y_i sin κ_q y_j h_nq(t) / M
//! ```
//!
//! Pairs ±n are complex conjugates, so only n ≥ 0 is stored and the sum is
//! Σ_{n≥0} w_n Re(…), w_0 = 1, w_n = 2.
//!
//! The seed discretises the belt displacement as the convolution
//! x2(N) = δt Σ_{m≤N} F_b(m) g((N − m + 1) δt) (seed eq. 3.11, with the zero
//! sample dropped). Because every mode's g is the first component of the
//! propagated state (W, Ẇ) with W(0) = 0, Ẇ(0) = 1, the same sum is produced
//! exactly by the recursion S(N) = E (S(N−1) + δt P(N) e₂) per mode, with
//! E = e^{Aδt} ([`super::plate::mode_propagator`]) and P the modal force. Its
//! cost per step is O(nodes × modes) instead of O(nodes² × samples), and it
//! has no record length to truncate.

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::params::TyreParams;
use super::plate::{
    lateral_shape, modal_mass_kg, mode_impulse_response, mode_propagator, PlateMode,
};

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
    pub modes: Vec<PlateMode>,
    /// e^{i k_n x_r}, indexed [n][row] (n = 0..=n_max).
    row_phase: Vec<Vec<Complex64>>,
    /// sin κ_q y_c, indexed [q − 1][column].
    lateral: Vec<Vec<f64>>,
    /// Propagator e^{Aδt} of each mode, in `modes` order.
    propagator: Vec<[[Complex64; 2]; 2]>,
    n_max: usize,
    q_max: usize,
    rows: usize,
    columns: usize,
    modal_mass_kg: f64,
    /// Row pitch δx, m (rows are uniformly spaced).
    row_pitch_m: f64,
    alpha_per_s: f64,
    belt_velocity_m_per_s: f64,
    dt_s: f64,
}

/// The modal state of the belt, (W, Ẇ) per mode, scaled by δt (see module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct BeltState {
    pub modal: Vec<[Complex64; 2]>,
}

impl BeltModes {
    /// Modes 0 ≤ n ≤ n_max, 1 ≤ q ≤ q_max, rolling at `speed_m_per_s`, stepped by `dt_s`.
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
        let modes = super::plate::plate_modes(tyre, n_max, q_max, speed_m_per_s);
        let belt_velocity = -speed_m_per_s;
        let row_phase = (0..=n_max)
            .map(|n| {
                let k = n as f64 / tyre.radius_m;
                grid.row_x_m
                    .iter()
                    .map(|&x| Complex64::from_polar(1.0, k * x))
                    .collect()
            })
            .collect();
        let lateral = (1..=q_max as u32)
            .map(|q| {
                grid.column_y_m
                    .iter()
                    .map(|&y| lateral_shape(tyre, q, y))
                    .collect()
            })
            .collect();
        let propagator = modes
            .iter()
            .map(|m| mode_propagator(m, tyre.damping_alpha_per_s, belt_velocity, dt_s))
            .collect();
        BeltModes {
            modes,
            row_phase,
            lateral,
            propagator,
            n_max,
            q_max,
            rows: grid.rows(),
            columns: grid.columns(),
            modal_mass_kg: modal_mass_kg(tyre),
            row_pitch_m: grid.element_length_m,
            alpha_per_s: tyre.damping_alpha_per_s,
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
        for ci in 0..cols {
            for cj in 0..cols {
                // Lateral sums per n: Σ_q c_k sin κ_q y_i sin κ_q y_j.
                let lat: Vec<Complex64> = (0..=self.n_max)
                    .map(|n| {
                        (1..=self.q_max)
                            .map(|q| {
                                coeffs[self.index(n, q)]
                                    * (self.lateral[q - 1][ci] * self.lateral[q - 1][cj])
                            })
                            .sum()
                    })
                    .collect();
                for o in 0..offsets {
                    // Row offset r_i − r_j = o − (rows − 1); x_i − x_j = −(r_i − r_j) δx.
                    let dx = -((o as f64) - (rows as f64 - 1.0)) * self.row_pitch_m;
                    let mut sum = 0.0;
                    for (n, l) in lat.iter().enumerate() {
                        let k = self.modes[self.index(n, 1)].k_circ_per_m;
                        sum += Self::weight(n) * (Complex64::from_polar(1.0, k * dx) * l).re;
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

    /// [`Self::static_compliance`] for all node pairs, m/N (row-major).
    pub fn static_compliance_matrix(&self) -> Vec<f64> {
        let (alpha, u) = (self.alpha_per_s, self.belt_velocity_m_per_s);
        self.dense_by_offset(|k| {
            let m = &self.modes[k];
            Complex64::new(m.omega_static_rad_s.powi(2), alpha * m.k_circ_per_m * u).inv()
        })
    }

    /// g_ij(t), m/(N·s): displacement at node i per unit impulse at node j.
    pub fn green(&self, i: usize, j: usize, t_s: f64) -> f64 {
        let (alpha, u) = (self.alpha_per_s, self.belt_velocity_m_per_s);
        self.pair_sum(i, j, |k| {
            mode_impulse_response(&self.modes[k], alpha, u, t_s)
        })
    }

    /// Static compliance of the rolling belt, C_ij = ∫₀^∞ g_ij dt, m/N: the
    /// steady response to a constant force, 1/(ω₀² + iαku_b) per unit modal
    /// mass (the modal equation of [`super::plate`] at d/dt = 0).
    pub fn static_compliance(&self, i: usize, j: usize) -> f64 {
        let (alpha, u) = (self.alpha_per_s, self.belt_velocity_m_per_s);
        self.pair_sum(i, j, |k| {
            let m = &self.modes[k];
            let b = Complex64::new(m.omega_static_rad_s.powi(2), alpha * m.k_circ_per_m * u);
            b.inv()
        })
    }

    /// Receptance H_ij(ω) = ∫₀^∞ g_ij(t) e^{−iωt} dt, m/N, in closed form:
    /// 1/(ω₀² − (ω + ku_b)² + iα(ω + ku_b)) per unit modal mass, the Fourier
    /// transform of the modal impulse response of [`super::plate`]. Returns
    /// the (real, imaginary) parts.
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
                let ku = sign * m.k_circ_per_m * self.belt_velocity_m_per_s;
                let w = omega_rad_s + ku;
                let denom =
                    Complex64::new(m.omega_static_rad_s.powi(2) - w * w, self.alpha_per_s * w);
                let ph = if sign > 0.0 { phase } else { phase.conj() };
                sum += ph * shape / denom;
            }
        }
        sum / self.modal_mass_kg
    }

    /// The instantaneous compliance G1_ij = δt g_ij(δt), m/N: how far node i
    /// moves within the step in which node j is loaded (seed eq. 3.11, g(1)δt).
    pub fn instantaneous_compliance(&self) -> Vec<f64> {
        let dt = self.dt_s;
        self.dense_by_offset(|k| self.propagator[k][0][1] * dt)
    }

    pub fn zero_state(&self) -> BeltState {
        BeltState {
            modal: vec![[Complex64::new(0.0, 0.0); 2]; self.modes.len()],
        }
    }

    /// Modal forces P_k = Σ_j F_j conj φ_k(j), N, for node forces F (row-major).
    pub fn project(&self, forces_n: &[f64]) -> Vec<Complex64> {
        let mut per_column = vec![Complex64::new(0.0, 0.0); self.columns];
        let mut p = vec![Complex64::new(0.0, 0.0); self.modes.len()];
        for n in 0..=self.n_max {
            per_column
                .iter_mut()
                .for_each(|v| *v = Complex64::new(0.0, 0.0));
            for (r, phase) in self.row_phase[n].iter().enumerate() {
                let conj = phase.conj();
                let row = &forces_n[r * self.columns..(r + 1) * self.columns];
                for (acc, &f) in per_column.iter_mut().zip(row) {
                    *acc += conj * f;
                }
            }
            for q in 1..=self.q_max {
                let lat = &self.lateral[q - 1];
                let mut s = Complex64::new(0.0, 0.0);
                for (x, &l) in per_column.iter().zip(lat) {
                    s += x * l;
                }
                p[self.index(n, q)] = s;
            }
        }
        p
    }

    /// Node displacements Σ_k w_n Re(φ_k(i) a_k) / M, m, of modal amplitudes a.
    pub fn evaluate(&self, amplitudes: &[Complex64], out_m: &mut [f64]) {
        let mut per_column = vec![Complex64::new(0.0, 0.0); self.columns];
        out_m.iter_mut().for_each(|v| *v = 0.0);
        for n in 0..=self.n_max {
            for (c, acc) in per_column.iter_mut().enumerate() {
                let mut s = Complex64::new(0.0, 0.0);
                for q in 1..=self.q_max {
                    s += amplitudes[self.index(n, q)] * self.lateral[q - 1][c];
                }
                *acc = s * (Self::weight(n) / self.modal_mass_kg);
            }
            for (r, phase) in self.row_phase[n].iter().enumerate() {
                let row = &mut out_m[r * self.columns..(r + 1) * self.columns];
                for (o, x) in row.iter_mut().zip(&per_column) {
                    *o += (phase * x).re;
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
            .zip(&self.propagator)
            .map(|(s, e)| {
                [
                    e[0][0] * s[0] + e[0][1] * s[1],
                    e[1][0] * s[0] + e[1][1] * s[1],
                ]
            })
            .collect();
        BeltState { modal }
    }

    /// Adds the step's own modal impulses δt P (the second term of
    /// S(N) = E S(N−1) + δt E e₂ P(N)) to a propagated state.
    pub fn add_impulse(&self, propagated: &mut BeltState, modal_force_n: &[Complex64]) {
        for ((s, e), p) in propagated
            .modal
            .iter_mut()
            .zip(&self.propagator)
            .zip(modal_force_n)
        {
            let dp = p * self.dt_s;
            s[0] += e[0][1] * dp;
            s[1] += e[1][1] * dp;
        }
    }

    /// First components of the state (the modal displacements W).
    pub fn displacement_amplitudes(state: &BeltState) -> Vec<Complex64> {
        state.modal.iter().map(|s| s[0]).collect()
    }

    /// Power dissipated by the Rayleigh damping of the belt, W, in a state:
    /// α ∫ m'' |Dw/Dt|² dA with the material velocity Dw/Dt = Ẇ + i k u_b W
    /// of each mode; by orthogonality Σ_k α M_k |Ẇ_k + i k u_b W_k|² w_n over
    /// the stored n ≥ 0 (the modal amplitudes here carry a factor 1/M).
    pub fn damping_power_w(&self, state: &BeltState) -> f64 {
        let mut p = 0.0;
        for (k, (m, s)) in self.modes.iter().zip(&state.modal).enumerate() {
            let n = k / self.q_max;
            let v = s[1] + Complex64::i() * m.k_circ_per_m * self.belt_velocity_m_per_s * s[0];
            p += Self::weight(n) * v.norm_sqr();
        }
        // Amplitudes are per unit modal mass: W_true = S / M, so
        // α M |V/M|² = α |V|² / M.
        self.alpha_per_s * p / self.modal_mass_kg
    }
}
