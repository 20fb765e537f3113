//! The paper's PID controller (section 4.3, Eqs. 14, 15, Table 3): one PID per PAM line.

use crate::error::{ControlError, finite};
use crate::pid::{AntiWindup, Pid, PidGains};
use crate::{Commands, Controller, Sensors};
use serde::{Deserialize, Serialize};

/// Parameters of [`PaperPid`]; `Default` is the paper's Table 3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PidParams {
    /// Gains for F_p11 (foot), F_p22 (calf), F_p33 (thigh) (Table 3: K_p 120, 10, 150;
    /// K_i 3000, 1600, 5800; K_d 6, 15, 4). Units: N per m/s², N per m/s, N per m/s³.
    pub gains: [PidGains; 3],
    /// Sample period T_s [s] (default 1 ms).
    pub sample_period: f64,
    /// Derivative filter time constant T_f [s] (default 0.01 s, i.e. N = 100 rad/s as in
    /// Simulink's PID block; the paper gives none).
    pub derivative_filter_time_constant: f64,
    /// Output limits [min, max] per line [N] (default ±750, ±200, ±850 N: the physical output
    /// universes the paper gives its fuzzy controller, so both controllers have the same authority).
    pub output_limits: [[f64; 2]; 3],
    /// Anti-windup scheme (default clamping).
    pub anti_windup: AntiWindup,
    /// Desired body acceleration r [m/s²] (paper: 0).
    pub desired_body_acc: f64,
}

impl Default for PidParams {
    fn default() -> Self {
        let g = |kp, ki, kd| PidGains { kp, ki, kd };
        Self {
            gains: [
                g(120.0, 3000.0, 6.0),
                g(10.0, 1600.0, 15.0),
                g(150.0, 5800.0, 4.0),
            ],
            sample_period: 1e-3,
            derivative_filter_time_constant: 0.01,
            output_limits: [[-750.0, 750.0], [-200.0, 200.0], [-850.0, 850.0]],
            anti_windup: AntiWindup::Clamping,
            desired_body_acc: 0.0,
        }
    }
}

/// Three PID channels on the body-acceleration error `e = r − a_b` (Eq. 14, r = 0), each giving
/// one PAM line force (Eq. 15).
#[derive(Debug, Clone)]
pub struct PaperPid {
    channels: [Pid; 3],
    params: PidParams,
}

impl PaperPid {
    /// Builds the controller; errors name the line and field.
    pub fn new(params: PidParams) -> Result<Self, ControlError> {
        finite("PidParams.desired_body_acc", params.desired_body_acc)?;
        let make = |i: usize| {
            Pid::new(
                params.gains[i],
                params.sample_period,
                params.derivative_filter_time_constant,
                params.output_limits[i],
                params.anti_windup,
            )
            .map_err(|e| prefix(e, i))
        };
        Ok(Self {
            channels: [make(0)?, make(1)?, make(2)?],
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PidParams {
        &self.params
    }

    /// The channel of line `i` (0 foot, 1 calf, 2 thigh).
    pub fn channel(&self, i: usize) -> Option<&Pid> {
        self.channels.get(i)
    }
}

/// Names the line in an error from channel `i`.
fn prefix(e: ControlError, i: usize) -> ControlError {
    match e {
        ControlError::Invalid {
            field,
            value,
            allowed,
            fix,
        } => {
            let line = ["foot", "calf", "thigh"][i];
            let field = format!("PidParams {line} line (index {i}): {field}");
            ControlError::Invalid {
                field,
                value,
                allowed,
                fix,
            }
        }
        other => other,
    }
}

impl Controller for PaperPid {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        let e = self.params.desired_body_acc - sensors.body_acc;
        [0, 1, 2].map(|i| self.channels[i].step(e))
    }

    fn observe_delivered(&mut self, delivered: &Commands) {
        for (c, &f) in self.channels.iter_mut().zip(delivered) {
            c.observe_delivered(f);
        }
    }

    fn reset(&mut self) {
        self.channels.iter_mut().for_each(Pid::reset);
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.params.sample_period)
    }
}
