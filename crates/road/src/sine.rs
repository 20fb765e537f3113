//! Sinusoidal road input, the excitation of the paper's frequency-response method.

use crate::limits::{MAX_FREQUENCY, MAX_HEIGHT, within};
use serde::{Deserialize, Serialize};

use crate::{Road, RoadError, RoadSample};

/// `z(t) = A sin(2π f t + φ)` (paper Eq. 16, with an optional phase φ).
///
/// The time profile does not depend on the vehicle speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sine {
    /// Amplitude A [m] (section 5.2: A = 1 cm).
    pub amplitude: f64,
    /// Frequency f [Hz] (section 5.2 sweeps 0.1–25 Hz).
    pub frequency: f64,
    /// Phase φ [rad] (0: the road starts at z = 0 rising).
    pub phase: f64,
}

impl Default for Sine {
    fn default() -> Self {
        Sine {
            amplitude: 0.01,
            frequency: 1.0,
            phase: 0.0,
        }
    }
}

impl Sine {
    /// Checks that every field is usable.
    pub fn validate(&self) -> Result<(), RoadError> {
        if !within(self.amplitude, 0.0, MAX_HEIGHT) {
            return Err(RoadError::bad_value(
                "amplitude",
                self.amplitude,
                &format!("a number in [0, {MAX_HEIGHT}] (metres: 10 mm is 0.01)"),
                "m",
            ));
        }
        if !(within(self.frequency, 0.0, MAX_FREQUENCY) && self.frequency > 0.0) {
            return Err(RoadError::bad_value(
                "frequency",
                self.frequency,
                &format!("a number in (0, {MAX_FREQUENCY:e}]"),
                "Hz",
            ));
        }
        if !self.phase.is_finite() {
            return Err(RoadError::bad_value(
                "phase",
                self.phase,
                "a finite number",
                "rad",
            ));
        }
        let w = std::f64::consts::TAU * self.frequency;
        let a = self.amplitude;
        crate::error::check_peaks(
            "amplitude, frequency",
            format!("amplitude={a:?}, frequency={:?}", self.frequency),
            &[a, a * w, a * w * w],
        )
    }
}

impl Road for Sine {
    fn sample(&self, t: f64) -> RoadSample {
        let w = std::f64::consts::TAU * self.frequency;
        let (s, c) = (w * t + self.phase).sin_cos();
        RoadSample {
            z: self.amplitude * s,
            vz: self.amplitude * w * c,
            az: -self.amplitude * w * w * s,
        }
    }
}
