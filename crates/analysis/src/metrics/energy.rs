//! Energy: the energy dissipated by the suspension dampers, the net work of the muscles and an
//! estimate of the compressed air they use, each in total and per second of run.
//!
//! Powers are sampled at every controller instant and integrated by the trapezoidal rule.
//! The air estimate takes the free-air content of the muscles (`Σ p_abs V / p_atm`, isothermal,
//! supplied by the caller) and counts every increase as air drawn from the supply; a decrease
//! is air vented to the atmosphere, which is lost. The muscles' initial filling is not counted.

/// The energy accumulator.
#[derive(Debug, Clone, Default)]
pub struct Energy {
    last: Option<[f64; 3]>,
    damper_j: f64,
    muscle_j: f64,
    air_l: f64,
    time_s: f64,
    dt: f64,
}

impl Energy {
    /// An accumulator for samples `dt_s` apart [s].
    pub fn new(dt_s: f64) -> Self {
        Self {
            dt: dt_s,
            ..Self::default()
        }
    }

    /// Takes the power dissipated by the dampers [W], the power the muscles deliver to the
    /// leg [W] and the free-air content of the muscles [l] at one instant.
    pub fn push(&mut self, damper_w: f64, muscle_w: f64, air_l: f64) {
        if let Some([d, m, a]) = self.last {
            self.damper_j += 0.5 * (d + damper_w) * self.dt;
            self.muscle_j += 0.5 * (m + muscle_w) * self.dt;
            self.air_l += (air_l - a).max(0.0);
            self.time_s += self.dt;
        }
        self.last = Some([damper_w, muscle_w, air_l]);
    }

    /// The metrics so far, appended to `out`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let per_s = |x: f64| {
            if self.time_s > 0.0 {
                x / self.time_s
            } else {
                0.0
            }
        };
        for (name, v) in [
            ("damper_energy_j", self.damper_j),
            ("damper_power_w", per_s(self.damper_j)),
            ("muscle_work_j", self.muscle_j),
            ("muscle_power_w", per_s(self.muscle_j)),
            ("air_free_l", self.air_l),
            ("air_free_lps", per_s(self.air_l)),
        ] {
            out.push((name.into(), v));
        }
    }
}
