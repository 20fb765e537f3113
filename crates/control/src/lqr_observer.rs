//! The linear-quadratic regulator on an observer's estimate: output feedback from the body
//! accelerometer, the suspension-deflection sensor and, on each muscle, a pressure sensor and a
//! load cell (`lqr-observer` mode).
//!
//! The observer is the steady-state Kalman filter of the leg's *mechanics* linearised with the
//! muscles' tensions as inputs, `ξ̂_m' = A ξ̂_m + B f + L (y − C ξ̂_m − D f)`,
//! `y = [body acceleration, deflection]`, `f` the three muscles' tensions minus their tensions at
//! rest as the load cells read them, `L` from the dual Riccati equation (Kalman and Bucy 1961;
//! Anderson and Moore, *Optimal Filtering*, 1979). It is discretised exactly for inputs and
//! measurements held over a sample (zero-order hold):
//!
//! `ξ̂_{k+1} = Φ ξ̂_k + Γ_f f_k + Γ_y y_k`, `Φ = e^{(A − LC) T_s}`,
//! `[Γ_f Γ_y] = ∫₀^{T_s} e^{(A − LC) s} ds [B − LD, L]`.
//!
//! The regulator's gain is for the full state, mechanics and muscle pressures; the pressures are
//! measured and the mechanical states estimated: `u_k = −K [ξ̂_k; p_k]`. Driving the observer by
//! the force the muscles apply, and not by the command, keeps everything the muscles do between
//! command and tension out of its model: saturation, the pressure lag, the contraction-dependent
//! gain and stiffness of Eq. 9, the stroke ends and the slack of a muscle that cannot push. The
//! simulator computes every matrix from the model; this type applies them and allocates nothing.

use crate::{Commands, ControlError, Controller, MAX_PLANT_STATE, Sensors, StateFeedback};

/// Number of measurements: body acceleration [m/s²] and suspension deflection [m].
pub const OBSERVER_MEASUREMENTS: usize = 2;

/// The discretised observer of the first `nm` states (the mechanics).
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverMatrices {
    /// `Φ`, nm rows of nm.
    pub phi: Vec<Vec<f64>>,
    /// `Γ_f`, nm rows of 3, per newton of muscle tension.
    pub gamma_u: Vec<[f64; 3]>,
    /// `Γ_y`, nm rows of [`OBSERVER_MEASUREMENTS`].
    pub gamma_y: Vec<[f64; OBSERVER_MEASUREMENTS]>,
}

/// The observer-based regulator.
#[derive(Debug, Clone, PartialEq)]
pub struct LqrObserver {
    feedback: StateFeedback,
    /// Number of estimated states; states `nm..nx` are measured ([`Sensors::state`]).
    nm: usize,
    phi: [[f64; MAX_PLANT_STATE]; MAX_PLANT_STATE],
    gamma_u: [[f64; 3]; MAX_PLANT_STATE],
    gamma_y: [[f64; OBSERVER_MEASUREMENTS]; MAX_PLANT_STATE],
    sample_period: f64,
    estimate: [f64; MAX_PLANT_STATE],
    /// Measurement and muscle tensions of the last sample, not yet taken into the estimate.
    pending: Option<([f64; OBSERVER_MEASUREMENTS], [f64; 3])>,
}

impl LqrObserver {
    /// The regulator `feedback` on the observer `m` of its first `m.phi.len()` states, the
    /// others measured, sampled every `sample_period` [s]. The measured states must not move
    /// with the road (a zero road shift), as the road height is not measured.
    pub fn new(
        feedback: StateFeedback,
        m: &ObserverMatrices,
        sample_period: f64,
    ) -> Result<Self, ControlError> {
        crate::error::positive("LqrObserver.sample_period", sample_period)?;
        let nx = feedback.nx();
        let nm = m.phi.len();
        let fits = nm <= nx
            && m.phi.iter().all(|r| r.len() == nm)
            && m.gamma_u.len() == nm
            && m.gamma_y.len() == nm;
        if !fits {
            return Err(ControlError::invalid(
                "ObserverMatrices",
                format!(
                    "Φ {} rows, Γ_u {}, Γ_y {}",
                    m.phi.len(),
                    m.gamma_u.len(),
                    m.gamma_y.len()
                ),
                format!("as many rows each as Φ has columns, at most the gain's {nx} states"),
                "build the observer from the same leg as the gain",
            ));
        }
        if let Some(t) = feedback.shift()[nm..nx].iter().find(|t| t.abs() > 1e-9) {
            return Err(ControlError::invalid(
                "StateFeedback road shift of the measured states",
                t,
                "0 (the road height is not measured)",
                "estimate every state that moves with the road",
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
            nm,
            phi: [[0.0; MAX_PLANT_STATE]; MAX_PLANT_STATE],
            gamma_u: [[0.0; 3]; MAX_PLANT_STATE],
            gamma_y: [[0.0; OBSERVER_MEASUREMENTS]; MAX_PLANT_STATE],
            sample_period,
            estimate: [0.0; MAX_PLANT_STATE],
            pending: None,
        };
        for i in 0..nm {
            c.phi[i][..nm].copy_from_slice(&m.phi[i]);
            c.gamma_u[i] = m.gamma_u[i];
            c.gamma_y[i] = m.gamma_y[i];
        }
        Ok(c)
    }

    /// The current estimate of the observed states (nm entries).
    pub fn estimate(&self) -> &[f64] {
        &self.estimate[..self.nm]
    }

    /// Moves the estimate on by one sample with measurement `y` and muscle tensions `f`.
    fn propagate(&mut self, y: [f64; OBSERVER_MEASUREMENTS], f: [f64; 3]) {
        let nm = self.nm;
        let mut next = [0.0; MAX_PLANT_STATE];
        for (i, slot) in next.iter_mut().enumerate().take(nm) {
            let free: f64 = (0..nm).map(|j| self.phi[i][j] * self.estimate[j]).sum();
            let force: f64 = (0..3).map(|j| self.gamma_u[i][j] * f[j]).sum();
            let meas: f64 = (0..OBSERVER_MEASUREMENTS)
                .map(|j| self.gamma_y[i][j] * y[j])
                .sum();
            *slot = free + force + meas;
        }
        self.estimate = next;
    }
}

impl Controller for LqrObserver {
    fn update(&mut self, s: &Sensors) -> Commands {
        if let Some((y, f)) = self.pending.take() {
            self.propagate(y, f);
        }
        let (nm, nx) = (self.nm, self.feedback.nx());
        let mut xi = self.estimate;
        let measured = nx.min(s.state.len.max(nm));
        xi[nm..measured].copy_from_slice(&s.state.x[nm..measured]);
        self.pending = Some(([s.body_acc, s.suspension_deflection], s.muscle_tension));
        self.feedback.sample(&xi, s.body_acc)
    }

    fn reset(&mut self) {
        self.estimate = [0.0; MAX_PLANT_STATE];
        self.pending = None;
        self.feedback.reset();
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.sample_period)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PlantState;

    /// One estimated state that decays by half each sample, driven by the measured acceleration
    /// and the foot muscle's tension, and one measured state.
    fn scalar() -> LqrObserver {
        let k =
            StateFeedback::new(&[vec![2.0, 10.0], vec![0.0; 2], vec![0.0; 2]], &[0.0; 2]).unwrap();
        let m = ObserverMatrices {
            phi: vec![vec![0.5]],
            gamma_u: vec![[0.1, 0.0, 0.0]],
            gamma_y: vec![[1.0, 0.0]],
        };
        LqrObserver::new(k, &m, 1e-3).unwrap()
    }

    #[test]
    fn the_estimate_moves_on_with_the_measurement_and_the_applied_tension() {
        let mut c = scalar();
        let mut state = PlantState {
            len: 2,
            ..PlantState::default()
        };
        state.x[1] = 0.5;
        let s = Sensors {
            body_acc: 1.0,
            muscle_tension: [-3.0, 0.0, 0.0],
            state,
            ..Sensors::default()
        };
        // The measured second state: −10 · 0.5.
        assert_eq!(c.update(&s), [-5.0, 0.0, 0.0]);
        // ξ̂ = 0.5·0 + 0.1·(−3) + 1·1 = 0.7, the measured state now 0.
        let u = c.update(&Sensors::default());
        assert!((c.estimate()[0] - 0.7).abs() < 1e-15);
        assert!((u[0] + 1.4).abs() < 1e-15, "{u:?}");
        // ξ̂ = 0.5·0.7 = 0.35.
        let u2 = c.update(&Sensors::default());
        assert!((u2[0] + 0.7).abs() < 1e-14, "{u2:?}");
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

    #[test]
    fn a_measured_state_that_moves_with_the_road_is_refused() {
        let k =
            StateFeedback::new(&[vec![1.0, 1.0], vec![0.0; 2], vec![0.0; 2]], &[1.0, 1.0]).unwrap();
        let m = ObserverMatrices {
            phi: vec![vec![0.5]],
            gamma_u: vec![[0.0; 3]],
            gamma_y: vec![[0.0; 2]],
        };
        let e = LqrObserver::new(k, &m, 1e-3).unwrap_err().to_string();
        assert!(e.contains("road shift"), "{e}");
    }
}
