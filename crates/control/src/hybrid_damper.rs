//! Skyhook, groundhook and their hybrid blend: the semi-active/active damping laws that
//! opposes absolute velocities rather than relative ones.
//!
//! The suspension force on the body (upward positive) is
//!
//! `F = −α c_sky v_body + (1 − α) c_ground v_wheel`
//!
//! - skyhook (α = 1): a damper from the body to an inertial "sky" (Karnopp, Crosby and
//!   Harwood, *Vibration control using semi-active force generators*, J. Eng. Ind. 96, 1974);
//! - groundhook (α = 0): a damper from the wheel to the ground, which acts on the wheel as
//!   `−c_ground v_wheel` and so on the body as its reaction (Valášek, Novák, Šika and Vaculín,
//!   *Extended ground-hook*, Vehicle System Dynamics 27, 1997);
//! - hybrid (0 < α < 1): the blend of both (Ahmadian and Pare, *A quarter-car experimental
//!   analysis of alternative semiactive control methods*, J. Intell. Mater. Syst. Struct. 11,
//!   2000).
//!
//! The force is realised by the three line tensions through a fixed allocation (tension per
//! newton of body force, per line), computed by the plant side from the leg's kinematics.
//!
//! The body velocity is the measured one, or an estimate from the body accelerometer by a
//! leaky integrator `v̂_k = e^(−2π f_c T_s) (v̂_{k−1} + T_s a_k)`: an integrator above the
//! cut-off `f_c`, with no drift at DC. It lags the true velocity by about `f_c/f` radians at
//! frequency f (0.1 rad at the 1 Hz body mode for f_c = 0.1 Hz).

use crate::{Commands, ControlError, Controller, Sensors};

/// Where the body velocity comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VelocityEstimate {
    /// A velocity sensor (`Sensors::body_vel`).
    Measured,
    /// The body accelerometer through a leaky integrator with this cut-off [Hz].
    Integrated {
        /// Cut-off frequency f_c [Hz], > 0.
        cutoff_hz: f64,
    },
}

/// Parameters of [`HybridDamper`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HybridParams {
    /// Skyhook damping c_sky [N·s/m], ≥ 0.
    pub c_sky: f64,
    /// Groundhook damping c_ground [N·s/m], ≥ 0.
    pub c_ground: f64,
    /// Blend α in [0, 1]: 1 skyhook only, 0 groundhook only.
    pub blend: f64,
    /// Tension of each line (foot, calf, thigh) per newton of upward body force [N/N].
    pub allocation: [f64; 3],
    /// How the body velocity is obtained.
    pub velocity: VelocityEstimate,
    /// Sample period T_s [s], > 0.
    pub sample_period: f64,
}

/// Skyhook, groundhook or hybrid damping through the three lines.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridDamper {
    p: HybridParams,
    decay: f64,
    v_body: f64,
}

impl HybridDamper {
    /// Checks the parameters; the error names the one at fault.
    pub fn new(p: HybridParams) -> Result<Self, ControlError> {
        let bad = |what: &str, v: f64, allowed: &str| {
            Err(ControlError::Invalid {
                field: format!("HybridParams.{what}"),
                value: v.to_string(),
                allowed: allowed.into(),
                fix: "set it in the model's [skyhook] section".into(),
            })
        };
        for (what, v) in [("c_sky", p.c_sky), ("c_ground", p.c_ground)] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(what, v, "a damping of zero or more [N·s/m]");
            }
        }
        if !(0.0..=1.0).contains(&p.blend) {
            return bad("blend", p.blend, "a blend in [0, 1]");
        }
        if !(p.sample_period.is_finite() && p.sample_period > 0.0) {
            return bad("sample_period", p.sample_period, "a period > 0 [s]");
        }
        if p.allocation.iter().any(|a| !a.is_finite()) {
            return bad("allocation", f64::NAN, "finite tensions per newton");
        }
        let decay = match p.velocity {
            VelocityEstimate::Measured => 0.0,
            VelocityEstimate::Integrated { cutoff_hz } => {
                if !(cutoff_hz.is_finite() && cutoff_hz > 0.0) {
                    return bad("cutoff_hz", cutoff_hz, "a cut-off > 0 [Hz]");
                }
                (-2.0 * std::f64::consts::PI * cutoff_hz * p.sample_period).exp()
            }
        };
        Ok(Self {
            p,
            decay,
            v_body: 0.0,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &HybridParams {
        &self.p
    }

    /// The upward force on the body it asks for [N], from the body and wheel velocities.
    pub fn body_force(&self, v_body: f64, v_wheel: f64) -> f64 {
        let p = &self.p;
        -p.blend * p.c_sky * v_body + (1.0 - p.blend) * p.c_ground * v_wheel
    }
}

impl Controller for HybridDamper {
    fn update(&mut self, s: &Sensors) -> Commands {
        let v_body = match self.p.velocity {
            VelocityEstimate::Measured => s.body_vel,
            VelocityEstimate::Integrated { .. } => {
                self.v_body = self.decay * (self.v_body + self.p.sample_period * s.body_acc);
                self.v_body
            }
        };
        let f = self.body_force(v_body, s.wheel_vel);
        self.p.allocation.map(|a| a * f)
    }

    fn reset(&mut self) {
        self.v_body = 0.0;
    }

    fn sample_period(&self) -> Option<f64> {
        Some(self.p.sample_period)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(velocity: VelocityEstimate) -> HybridParams {
        HybridParams {
            c_sky: 2000.0,
            c_ground: 500.0,
            blend: 0.75,
            allocation: [0.5, -1.0, 2.0],
            velocity,
            sample_period: 1e-3,
        }
    }

    #[test]
    fn the_blend_weighs_body_and_wheel_velocity() {
        let mut h = HybridDamper::new(params(VelocityEstimate::Measured)).unwrap();
        let s = Sensors {
            body_vel: 0.1,
            wheel_vel: -0.2,
            ..Sensors::default()
        };
        // F = −0.75·2000·0.1 + 0.25·500·(−0.2) = −150 − 25 = −175 N.
        let u = h.update(&s);
        assert!((u[0] + 87.5).abs() < 1e-12 && (u[1] - 175.0).abs() < 1e-12);
        assert!((u[2] + 350.0).abs() < 1e-12);
    }

    #[test]
    fn the_leaky_integrator_follows_a_sine_above_its_cut_off() {
        let f = 1.0;
        let w = 2.0 * std::f64::consts::PI * f;
        let mut h =
            HybridDamper::new(params(VelocityEstimate::Integrated { cutoff_hz: 0.05 })).unwrap();
        let mut worst: f64 = 0.0;
        for k in 0..40_000 {
            let t = k as f64 * 1e-3;
            let s = Sensors {
                body_acc: -w * (w * t).sin(),
                ..Sensors::default()
            };
            h.update(&s);
            if t > 30.0 {
                // True velocity cos(ωt); once the start transient (time constant 3.2 s) is
                // gone, the estimate lags by atan(f_c/f) ≈ 0.05 rad, an error of ≈ 0.05.
                worst = worst.max((h.v_body - (w * t).cos()).abs());
            }
        }
        assert!(worst < 0.055, "{worst}");
    }

    #[test]
    fn bad_parameters_name_themselves() {
        let mut p = params(VelocityEstimate::Measured);
        p.blend = 1.5;
        let e = HybridDamper::new(p).unwrap_err().to_string();
        assert!(e.contains("blend") && e.contains("1.5"), "{e}");
        let p = params(VelocityEstimate::Integrated { cutoff_hz: 0.0 });
        assert!(
            HybridDamper::new(p)
                .unwrap_err()
                .to_string()
                .contains("cutoff_hz")
        );
    }
}
