//! Sine sweep (chirp): a sine whose frequency moves from `f_start` to `f_end` over `duration`.

use crate::limits::{MAX_FREQUENCY, MAX_HEIGHT, within};
use serde::{Deserialize, Serialize};

use crate::{Road, RoadError, RoadSample};

/// How the instantaneous frequency moves from `f_start` to `f_end`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SweepLaw {
    /// `f(t) = f₀ + (f₁ − f₀) t/T`.
    Linear,
    /// `f(t) = f₀ (f₁/f₀)^(t/T)`: equal time per octave.
    #[default]
    Log,
}

/// `z(t) = A sin φ(t)` with phase `φ(t) = 2π ∫₀ᵗ f(τ) dτ`:
/// linear `φ = 2π (f₀ t + (f₁ − f₀) t²/(2T))`,
/// logarithmic `φ = 2π f₀ T (k^(t/T) − 1)/ln k`, `k = f₁/f₀`.
/// Velocity and acceleration are `A φ' cos φ` and `A (φ'' cos φ − φ'² sin φ)`, exact.
///
/// The formula is evaluated for every `t`; the sweep is meant to be sampled on `[0, T]`.
/// The time profile does not depend on the vehicle speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// Amplitude A [m] (section 5.2: 1 cm).
    pub amplitude: f64,
    /// Start frequency f₀ [Hz] (section 5.2: 0.1 Hz).
    pub f_start: f64,
    /// End frequency f₁ [Hz] (section 5.2: 25 Hz).
    pub f_end: f64,
    /// Sweep duration T [s].
    pub duration: f64,
    /// Frequency law.
    pub law: SweepLaw,
}

impl Default for Sweep {
    fn default() -> Self {
        Sweep {
            amplitude: 0.01,
            f_start: 0.1,
            f_end: 25.0,
            duration: 60.0,
            law: SweepLaw::Log,
        }
    }
}

impl Sweep {
    /// Checks that every field is usable.
    pub fn validate(&self) -> Result<(), RoadError> {
        let pos = |key: &str, v: f64, hi: f64, unit: &str| {
            if within(v, 0.0, hi) && v > 0.0 {
                Ok(())
            } else {
                Err(RoadError::bad_value(
                    key,
                    v,
                    &format!("a number in (0, {hi:e}]"),
                    unit,
                ))
            }
        };
        if !within(self.amplitude, 0.0, MAX_HEIGHT) {
            return Err(RoadError::bad_value(
                "amplitude",
                self.amplitude,
                &format!("a number in [0, {MAX_HEIGHT}] (metres: 10 mm is 0.01)"),
                "m",
            ));
        }
        pos("f_start", self.f_start, MAX_FREQUENCY, "Hz")?;
        pos("f_end", self.f_end, MAX_FREQUENCY, "Hz")?;
        pos("duration", self.duration, f64::MAX, "s")?;
        self.check_until(self.duration)
    }

    /// Checks that the phase and the rates stay finite numbers up to `t_end` [s] (beyond
    /// `duration` the frequency keeps moving by the same law).
    pub(crate) fn check_until(&self, t_end: f64) -> Result<(), RoadError> {
        let t_end = t_end.max(self.duration);
        let (p0, dp0, d2p0) = self.phase(0.0);
        let (p1, dp1, d2p1) = self.phase(t_end);
        let dp = dp0.abs().max(dp1.abs());
        let d2p = d2p0.abs().max(d2p1.abs());
        let a = self.amplitude;
        crate::error::check_peaks(
            "amplitude, f_start, f_end, duration",
            format!(
                "amplitude={a:?}, f_start={:?}, f_end={:?}, duration={:?} over {t_end:?} s",
                self.f_start, self.f_end, self.duration
            ),
            &[a, a * dp, a * (d2p + dp * dp), p0, p1],
        )
    }

    /// Phase φ and its first two time derivatives at `t`.
    fn phase(&self, t: f64) -> (f64, f64, f64) {
        let tau = std::f64::consts::TAU;
        let (f0, f1, big_t) = (self.f_start, self.f_end, self.duration);
        match self.law {
            SweepLaw::Linear => {
                let rate = (f1 - f0) / big_t;
                (
                    tau * (f0 * t + 0.5 * rate * t * t),
                    tau * (f0 + rate * t),
                    tau * rate,
                )
            }
            SweepLaw::Log => {
                let ln_k = (f1 / f0).ln();
                if ln_k.abs() < 1e-12 {
                    return (tau * f0 * t, tau * f0, 0.0);
                }
                let growth = (ln_k * t / big_t).exp();
                let f = f0 * growth;
                (
                    tau * f0 * big_t * (growth - 1.0) / ln_k,
                    tau * f,
                    tau * f * ln_k / big_t,
                )
            }
        }
    }

    /// Instantaneous frequency `φ'/2π` at `t` [Hz].
    pub fn frequency_at(&self, t: f64) -> f64 {
        self.phase(t).1 / std::f64::consts::TAU
    }
}

impl Road for Sweep {
    fn sample(&self, t: f64) -> RoadSample {
        let (p, dp, d2p) = self.phase(t);
        let (s, c) = p.sin_cos();
        let a = self.amplitude;
        RoadSample {
            z: a * s,
            vz: a * dp * c,
            az: a * (d2p * c - dp * dp * s),
        }
    }
}
