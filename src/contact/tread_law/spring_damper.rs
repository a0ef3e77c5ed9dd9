//! The seed's tread element: a spring k and a damper d in parallel,
//! k c + d ċ = F (seed eq. 3.8), stepped by backward Euler with the force
//! held over the step: c = a F + a (d/δt) c_prev, a = 1/(k + d/δt).

use super::TreadLaw;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringDamper {
    damping_ns_per_m: f64,
    dt_s: f64,
    /// a = 1/(k + d/δt), m/N.
    compliance_m_per_n: f64,
}

impl SpringDamper {
    pub fn new(stiffness_n_per_m: f64, damping_ns_per_m: f64, dt_s: f64) -> SpringDamper {
        SpringDamper {
            damping_ns_per_m,
            dt_s,
            compliance_m_per_n: 1.0 / (stiffness_n_per_m + damping_ns_per_m / dt_s),
        }
    }
}

impl TreadLaw for SpringDamper {
    fn state_len(&self) -> usize {
        0
    }

    fn step_compliance_m_per_n(&self) -> f64 {
        self.compliance_m_per_n
    }

    fn carried_m(&self, previous_compression_m: f64, _state: &[f64]) -> f64 {
        self.compliance_m_per_n * self.damping_ns_per_m / self.dt_s * previous_compression_m
    }

    /// The damper's d ċ² δt, ċ the element's own compression rate.
    fn step_j(&self, _state: &mut [f64], previous_compression_m: f64, compression_m: f64, _force_n: f64) -> f64 {
        let rate = (compression_m - previous_compression_m) / self.dt_s;
        self.damping_ns_per_m * rate * rate * self.dt_s
    }

    fn stored_j(&self, _state: &[f64]) -> f64 {
        0.0
    }

    /// a (a d/δt)^m.
    fn steady_kernel_m_per_n(&self, m: usize) -> f64 {
        let carry = self.compliance_m_per_n * self.damping_ns_per_m / self.dt_s;
        self.compliance_m_per_n * carry.powi(m as i32)
    }

    /// Σ d ċ², ċ from each node's compression and its path's previous node.
    fn steady_power_w(&self, _force_n: &[f64], compression_m: &[f64], stride: usize) -> f64 {
        (0..compression_m.len())
            .map(|u| {
                let previous = u.checked_sub(stride).map_or(0.0, |v| compression_m[v]);
                let rate = (compression_m[u] - previous) / self.dt_s;
                self.damping_ns_per_m * rate * rate
            })
            .sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A held force F from rest: backward Euler's c_n = F/k (1 − (1 + kδt/d)^−n)
    /// in closed form, and the damper's energy Σ d ċ² δt of those steps.
    #[test]
    fn a_held_force_creeps_as_backward_euler_says() {
        let (k, d, dt, f) = (1.5e5, 5.0, 1e-4, 100.0);
        let law = SpringDamper::new(k, d, dt);
        let (mut c, mut energy) = (0.0, 0.0);
        for n in 1..=20 {
            let next = law.step_compliance_m_per_n() * f + law.carried_m(c, &[]);
            energy += law.step_j(&mut [], c, next, f);
            let closed = f / k * (1.0 - (1.0 + k * dt / d).powi(-n));
            assert!((next - closed).abs() < 1e-15, "step {n}: {next} against {closed}");
            c = next;
        }
        let mut expected = 0.0;
        let mut previous = 0.0;
        for n in 1..=20 {
            let cn = f / k * (1.0 - (1.0 + k * dt / d).powi(-n));
            expected += d * ((cn - previous) / dt).powi(2) * dt;
            previous = cn;
        }
        assert!((energy - expected).abs() < 1e-12 * expected);
        assert_eq!(law.steady_kernel_m_per_n(0), law.step_compliance_m_per_n());
    }
}
