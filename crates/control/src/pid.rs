//! A discrete PID channel (Eq. 15) with filtered derivative and anti-windup.

use crate::error::{ControlError, finite, positive};
use serde::{Deserialize, Serialize};

/// PID gains of one channel (Eq. 15).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidGains {
    /// Proportional gain K_p [N per unit error].
    pub kp: f64,
    /// Integral gain K_i [N per unit error per s].
    pub ki: f64,
    /// Derivative gain K_d [N s per unit error].
    pub kd: f64,
}

/// How the integrator is kept from winding up while the output saturates (the paper's Simulink
/// model shows no saturation; these only matter when the limits are reached).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum AntiWindup {
    /// No protection: the integrator integrates the error regardless of saturation.
    None,
    /// Conditional integration: the integrator step is skipped when the output would be beyond a
    /// limit and the error drives it further beyond (default).
    #[default]
    Clamping,
    /// Back-calculation: `I += T_s (K_i e + K_b (u_applied − u_unsaturated))` using the previous
    /// sample's mismatch, where `u_applied` is the delivered force if the simulator reported it
    /// (see [`Pid::observe_delivered`]) and the saturated command otherwise.
    BackCalculation {
        /// Tracking gain K_b [1/s] (≥ 0); a common choice is about K_i / K_p.
        gain: f64,
    },
}

/// One discrete PID channel, called once per sample period T_s:
///
/// - `P_k = K_p e_k`
/// - `D_k = (T_f D_{k−1} + K_d (e_k − e_{k−1})) / (T_f + T_s)`: backward-Euler discretisation
///   of `K_d s / (T_f s + 1)`; `D_0 = 0` (no derivative kick at the first sample);
/// - `I_k = I_{k−1} + K_i T_s e_k` (backward Euler), subject to [`AntiWindup`];
/// - `u_k = clamp(P_k + I_k + D_k, min, max)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Pid {
    gains: PidGains,
    ts: f64,
    tf: f64,
    limits: [f64; 2],
    anti_windup: AntiWindup,
    integral: f64,
    deriv: f64,
    prev_e: Option<f64>,
    last_unsat: f64,
    last_applied: f64,
}

impl Pid {
    /// Builds a channel. `sample_period` T_s > 0 [s], `derivative_filter` T_f ≥ 0 [s]
    /// (0 = plain backward difference), `limits` [min, max] with min < max (±∞ allowed).
    pub fn new(
        gains: PidGains,
        sample_period: f64,
        derivative_filter: f64,
        limits: [f64; 2],
        anti_windup: AntiWindup,
    ) -> Result<Self, ControlError> {
        finite("PID kp", gains.kp)?;
        finite("PID ki", gains.ki)?;
        finite("PID kd", gains.kd)?;
        positive("PID sample_period", sample_period)?;
        if !(derivative_filter.is_finite() && derivative_filter >= 0.0) {
            let f = "PID derivative_filter_time_constant";
            return Err(ControlError::invalid(
                f,
                derivative_filter,
                "finite ≥ 0 s",
                "use e.g. 0.01",
            ));
        }
        if limits[0].is_nan() || limits[1].is_nan() || limits[0] >= limits[1] {
            let v = format!("[{} {}]", limits[0], limits[1]);
            return Err(ControlError::invalid(
                "PID output_limits",
                v,
                "min < max",
                "swap or widen",
            ));
        }
        if let AntiWindup::BackCalculation { gain } = anti_windup
            && !(gain.is_finite() && gain >= 0.0)
        {
            let f = "PID anti_windup back-calculation gain";
            return Err(ControlError::invalid(
                f,
                gain,
                "finite ≥ 0 [1/s]",
                "use e.g. ki / kp",
            ));
        }
        let mut pid = Self {
            gains,
            ts: sample_period,
            tf: derivative_filter,
            limits,
            anti_windup,
            integral: 0.0,
            deriv: 0.0,
            prev_e: None,
            last_unsat: 0.0,
            last_applied: 0.0,
        };
        pid.reset();
        Ok(pid)
    }

    /// One sample: error in, saturated command out. A non-finite error gives 0 clamped to the
    /// limits and leaves the state unchanged.
    pub fn step(&mut self, e: f64) -> f64 {
        let [lo, hi] = self.limits;
        if !e.is_finite() {
            return 0.0_f64.clamp(lo, hi);
        }
        let PidGains { kp, ki, kd } = self.gains;
        let p = kp * e;
        if let Some(prev) = self.prev_e {
            self.deriv = (self.tf * self.deriv + kd * (e - prev)) / (self.tf + self.ts);
        }
        let d = self.deriv;
        let di = ki * self.ts * e;
        match self.anti_windup {
            AntiWindup::None => self.integral += di,
            AntiWindup::Clamping => {
                let u = p + self.integral + di + d;
                let deeper = (u > hi && di > 0.0) || (u < lo && di < 0.0);
                if !deeper {
                    self.integral += di;
                }
            }
            AntiWindup::BackCalculation { gain } => {
                let track = self.last_applied - self.last_unsat;
                self.integral += di + self.ts * gain * track;
            }
        }
        let unsat = p + self.integral + d;
        let u = unsat.clamp(lo, hi);
        self.prev_e = Some(e);
        self.last_unsat = unsat;
        self.last_applied = u;
        u
    }

    /// Reports the force actually delivered for the last command (used by back-calculation).
    pub fn observe_delivered(&mut self, delivered: f64) {
        if delivered.is_finite() {
            self.last_applied = delivered;
        }
    }

    /// Current integrator state I_k.
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// Clears the state (integrator, derivative filter, previous error).
    pub fn reset(&mut self) {
        self.integral = 0.0;
        self.deriv = 0.0;
        self.prev_e = None;
        self.last_unsat = 0.0;
        self.last_applied = 0.0;
    }
}
