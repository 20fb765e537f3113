//! First-order pressure dynamics of a muscle fed by a proportional valve.

use serde::{Deserialize, Serialize};

use crate::ActuatorError;

/// First-order lag from commanded to actual gauge pressure: `dp/dt = (p_cmd − p)/τ`.
///
/// The paper applies its force commands directly (ideal pressure). The default τ = 0.03 s is
/// an order-of-magnitude estimate for a DMSP-20 on a proportional pressure valve: the muscle
/// holds about 0.08 l (20 mm bore × 250 mm) and more as it bulges; filling it to 6 bar gauge
/// takes about 0.5 l of free air, which a valve of the order of 1000 l/min delivers in
/// about 30 ms, and such valves respond in a few tens of milliseconds. That puts the
/// pressure pole near 5 Hz, inside the band the controllers work in (1–10 Hz), so the lag is
/// not negligible. τ = 0 is the paper's ideal, instant pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PressureLag {
    /// Time constant τ of the valve and muscle volume \[s\] (not in the paper: 0.03). 0 = instant.
    pub time_constant: f64,
}

impl Default for PressureLag {
    fn default() -> Self {
        Self {
            time_constant: 0.03,
        }
    }
}

impl PressureLag {
    /// The paper's ideal valve: the pressure follows the command instantly.
    pub fn instant() -> Self {
        Self { time_constant: 0.0 }
    }

    /// Checks the time constant; the error names the field, value, range and a fix.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        ActuatorError::check(
            "time_constant",
            self.time_constant,
            "s",
            (0.0, 10.0),
            true,
            "use 0.03 s for a DMSP-20 on a proportional valve, or 0 for an ideal valve",
        )
    }

    /// Whether the pressure is algebraic (τ = 0) rather than a state.
    pub fn is_instant(&self) -> bool {
        self.time_constant <= 0.0
    }

    /// `dp/dt = (p_cmd − p)/τ` [Pa/s], for an ODE integrator that carries p as a state.
    ///
    /// With τ = 0 the pressure is not a state: this returns 0 and the caller sets `p = p_cmd`
    /// (as [`step`](Self::step) does).
    pub fn derivative(&self, pressure: f64, command: f64) -> f64 {
        if self.is_instant() {
            0.0
        } else {
            (command - pressure) / self.time_constant
        }
    }

    /// Exact step of the lag over `dt` \[s\] with the command held:
    /// `p(t + dt) = p_cmd + (p(t) − p_cmd) e^(−dt/τ)`.
    ///
    /// A pressure that starts in `[0, p_max]` stays there for a command in it. `dt ≤ 0`
    /// leaves the pressure unchanged, a NaN `dt` gives NaN; τ = 0 returns the command.
    pub fn step(&self, pressure: f64, command: f64, dt: f64) -> f64 {
        if self.is_instant() {
            command
        } else if dt > 0.0 {
            command + (pressure - command) * (-dt / self.time_constant).exp()
        } else if dt.is_nan() {
            dt
        } else {
            pressure
        }
    }
}
