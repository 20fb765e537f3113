//! The linear-quadratic regulator on an observer's estimate: output feedback from the body
//! accelerometer and the suspension-deflection sensor (`lqr-observer` mode).
//!
//! The observer is the steady-state Kalman filter of the linearised plant,
//! `ξ̂' = A ξ̂ + B u + L (y − C ξ̂ − D u)`, `y = [body acceleration, deflection]`, with `L` from
//! the dual Riccati equation (Kalman and Bucy 1961; Anderson and Moore, *Optimal Filtering*,
//! 1979). It is discretised exactly for inputs held over a sample (zero-order hold):
//!
//! `ξ̂_{k+1} = Φ ξ̂_k + Γ_u u_k + Γ_y y_k`, `Φ = e^{(A − LC) T_s}`,
//! `[Γ_u Γ_y] = ∫₀^{T_s} e^{(A − LC) s} ds [B − LD, L]`.
//!
//! At sample k the command is `u_k = −K ξ̂_k`; the estimate then moves on with the measurement
//! `y_k` and the command the muscles actually delivered ([`Controller::observe_delivered`]), so
//! that a saturated muscle does not mislead the observer. The simulator computes every matrix
//! from the model; this type applies them and allocates nothing.

use crate::{Commands, ControlError, Controller, MAX_PLANT_STATE, Sensors, StateFeedback};

/// Number of measurements: body acceleration [m/s²] and suspension deflection [m].
pub const OBSERVER_MEASUREMENTS: usize = 2;

/// The discretised observer.
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverMatrices {
    /// `Φ`, nx rows of nx.
    pub phi: Vec<Vec<f64>>,
    /// `Γ_u`, nx rows of 3.
    pub gamma_u: Vec<[f64; 3]>,
    /// `Γ_y`, nx rows of [`OBSERVER_MEASUREMENTS`].
    pub gamma_y: Vec<[f64; OBSERVER_MEASUREMENTS]>,
}

/// The observer-based regulator.
#[derive(Debug, Clone, PartialEq)]
pub struct LqrObserver {
    feedback: StateFeedback,
    phi: [[f64; MAX_PLANT_STATE]; MAX_PLANT_STATE],
    gamma_u: [[f64; 3]; MAX_PLANT_STATE],
    gamma_y: [[f64; OBSERVER_MEASUREMENTS]; MAX_PLANT_STATE],
    sample_period: f64,
    estimate: [f64; MAX_PLANT_STATE],
    /// Measurement and command of the last sample, not yet taken into the estimate.
    pending: Option<([f64; OBSERVER_MEASUREMENTS], Commands)>,
}

impl LqrObserver {
    /// The regulator `feedback` on the observer `m`, sampled every `sample_period` [s].
    pub fn new(
        feedback: StateFeedback,
        m: &ObserverMatrices,
        sample_period: f64,
    ) -> Result<Self, ControlError> {
        crate::error::positive("LqrObserver.sample_period", sample_period)?;
        let nx = feedback.nx();
        let fits = m.phi.len() == nx
            && m.phi.iter().all(|r| r.len() == nx)
            && m.gamma_u.len() == nx
            && m.gamma_y.len() == nx;
        if !fits {
            return Err(ControlError::invalid(
                "ObserverMatrices",
                format!(
                    "Φ {} rows, Γ_u {}, Γ_y {}",
                    m.phi.len(),
                    m.gamma_u.len(),
                    m.gamma_y.len()
                ),
                format!("{nx} rows each, as the gain has states"),
                "build the observer from the same linearisation as the gain",
            ));
        }
        let all = m
            .phi
            .iter()
            .flatten()
            .chain(m.gamma_u.iter().flatten())
            .chain(m.gamma_y.iter().flatten());
        if let Some(v) = all.copied().find(|v: &f64| !v.is_finite()) {
            return Err(ControlError::invalid(
                "ObserverMatrices",
                v,
                "finite entries",
                "check the [lqr] noise intensities",
            ));
        }
        let mut c = Self {
            feedback,
            phi: [[0.0; MAX_PLANT_STATE]; MAX_PLANT_STATE],
            gamma_u: [[0.0; 3]; MAX_PLANT_STATE],
            gamma_y: [[0.0; OBSERVER_MEASUREMENTS]; MAX_PLANT_STATE],
            sample_period,
            estimate: [0.0; MAX_PLANT_STATE],
            pending: None,
        };
        for i in 0..nx {
            c.phi[i][..nx].copy_from_slice(&m.phi[i]);
            c.gamma_u[i] = m.gamma_u[i];
            c.gamma_y[i] = m.gamma_y[i];
        }
        Ok(c)
    }

    /// The current state estimate (nx entries).
    pub fn estimate(&self) -> &[f64] {
        &self.estimate[..self.feedback.nx()]
    }

    /// Moves the estimate on by one sample with measurement `y` and command `u`.
    fn propagate(&mut self, y: [f64; OBSERVER_MEASUREMENTS], u: Commands) {
        let nx = self.feedback.nx();
        let mut next = [0.0; MAX_PLANT_STATE];
        for (i, slot) in next.iter_mut().enumerate().take(nx) {
            let free: f64 = (0..nx).map(|j| self.phi[i][j] * self.estimate[j]).sum();
            let cmd: f64 = (0..3).map(|j| self.gamma_u[i][j] * u[j]).sum();
            let meas: f64 = (0..OBSERVER_MEASUREMENTS)
                .map(|j| self.gamma_y[i][j] * y[j])
                .sum();
            *slot = free + cmd + meas;
        }
        self.estimate = next;
    }
}

impl Controller for LqrObserver {
    fn update(&mut self, s: &Sensors) -> Commands {
        if let Some((y, u)) = self.pending.take() {
            self.propagate(y, u);
        }
        let u = self.feedback.commands(&self.estimate);
        self.pending = Some(([s.body_acc, s.suspension_deflection], u));
        u
    }

    fn observe_delivered(&mut self, delivered: &Commands) {
        if let Some((y, _)) = self.pending.take() {
            self.propagate(y, *delivered);
        }
    }

    fn reset(&mut self) {
        self.estimate = [0.0; MAX_PLANT_STATE];
        self.pending = None;
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One state that decays by half each sample and is driven by the measured acceleration.
    fn scalar() -> LqrObserver {
        let k = StateFeedback::new(&[vec![2.0], vec![0.0], vec![0.0]], &[0.0]).unwrap();
        let m = ObserverMatrices {
            phi: vec![vec![0.5]],
            gamma_u: vec![[0.1, 0.0, 0.0]],
            gamma_y: vec![[1.0, 0.0]],
        };
        LqrObserver::new(k, &m, 1e-3).unwrap()
    }

    #[test]
    fn the_estimate_moves_on_with_the_measurement_and_the_delivered_command() {
        let mut c = scalar();
        let s = Sensors {
            body_acc: 1.0,
            ..Sensors::default()
        };
        assert_eq!(c.update(&s), [0.0; 3]);
        // Delivered −3 N instead of the commanded 0: ξ̂ = 0.5·0 + 0.1·(−3) + 1·1 = 0.7.
        c.observe_delivered(&[-3.0, 0.0, 0.0]);
        assert!((c.estimate()[0] - 0.7).abs() < 1e-15);
        let u = c.update(&Sensors::default());
        assert!((u[0] + 1.4).abs() < 1e-15, "{u:?}");
        // Without a report of what was delivered, the command itself is used.
        let u2 = c.update(&Sensors::default());
        // ξ̂ = 0.5·0.7 + 0.1·(−1.4) = 0.21.
        assert!((u2[0] + 0.42).abs() < 1e-14, "{u2:?}");
        c.reset();
        assert_eq!(c.estimate(), &[0.0]);
    }

    #[test]
    fn matrices_that_do_not_fit_the_gain_are_refused() {
        let k = StateFeedback::new(&[vec![2.0], vec![0.0], vec![0.0]], &[0.0]).unwrap();
        let m = ObserverMatrices {
            phi: vec![vec![0.5, 0.0]],
            gamma_u: vec![[0.0; 3]],
            gamma_y: vec![[0.0; 2]],
        };
        let e = LqrObserver::new(k, &m, 1e-3).unwrap_err().to_string();
        assert!(e.contains("ObserverMatrices"), "{e}");
    }
}
