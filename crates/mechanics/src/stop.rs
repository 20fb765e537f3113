//! Joint-travel limits as stiff one-sided bump stops (the paper's Table 5).

/// A bump stop on a body's absolute angle.
///
/// Outside `[min, max]` a restoring torque `τ = −k p − c φ̇` acts, with `p` the penetration
/// (signed, outward); the torque never pulls the body further out (a stop only pushes).
#[derive(Debug, Clone, PartialEq)]
pub struct AngleStop {
    /// Name used in reports (`hip`, `knee`, `ankle`).
    pub name: String,
    /// Body whose absolute angle is limited.
    pub body: usize,
    /// Lower angle limit [rad].
    pub min: f64,
    /// Upper angle limit [rad].
    pub max: f64,
    /// Contact stiffness [N·m/rad].
    pub stiffness: f64,
    /// Contact damping [N·m·s/rad].
    pub damping: f64,
}

/// A stop's state after an evaluation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StopState {
    /// Penetration past the limit [rad] (zero when free).
    pub penetration: f64,
    /// Torque applied to the body [N·m].
    pub torque: f64,
}

impl AngleStop {
    /// Force law at angle `phi` and rate `omega`.
    pub fn state(&self, phi: f64, omega: f64) -> StopState {
        let (p, sign) = if phi > self.max {
            (phi - self.max, -1.0)
        } else if phi < self.min {
            (self.min - phi, 1.0)
        } else {
            return StopState::default();
        };
        // Restoring magnitude, never negative (no pulling).
        let mag = (self.stiffness * p - sign * self.damping * omega).max(0.0);
        StopState {
            penetration: p,
            torque: sign * mag,
        }
    }

    /// Elastic energy stored in the stop [J].
    pub fn potential(&self, state: &StopState) -> f64 {
        0.5 * self.stiffness * state.penetration * state.penetration
    }
}
