//! Step inputs: a rise (or fall) of the road of finite length.

use serde::{Deserialize, Serialize};

use crate::bump::validate_event;
use crate::error::check_speed;
use crate::{EventShape, Road, RoadError, RoadSample};

/// A change of road level by `h` (negative: a falling step) over a length `L`, met at `t₀`.
///
/// With `u = v (t − t₀)/L`: `z = h r(u)`, `ż = h r'(u) v/L`, `z̈ = h r''(u) v²/L²`
/// ([`EventShape::rise`]); the road stays at `h` after the step. For the half cosine the peak
/// acceleration is `h π² v²/(2 L²)`, positive at the foot and negative at the top.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// Level change h [m], negative for a falling step (Table 6: ±0.1 m).
    pub height: f64,
    /// Length L of the ramp [m]. Default π/4 m: with the half cosine at 36 km/h the peak road
    /// acceleration is then `0.1 · π² · 10² / (2 (π/4)²) = 80` m/s², Table 6's ±80 m/s².
    pub length: f64,
    /// Time t₀ at which the tyre reaches the foot of the step [s] (0.5 s: at rest before).
    pub start: f64,
    /// Profile of the ramp.
    pub shape: EventShape,
}

impl Default for Step {
    fn default() -> Self {
        Step {
            height: 0.1,
            length: std::f64::consts::FRAC_PI_4,
            start: 0.5,
            shape: EventShape::Cosine,
        }
    }
}

impl Step {
    /// Checks that every field is usable (`height` may have either sign but not be zero).
    pub fn validate(&self) -> Result<(), RoadError> {
        validate_event(self.height, self.length, self.start)
    }

    /// Peak |road acceleration| at `speed` [m/s] → [m/s²]: `|h| max|r''| v²/L²`.
    pub fn peak_acceleration(&self, speed: f64) -> f64 {
        self.height.abs() * self.shape.peak_rise_curvature() * (speed / self.length).powi(2)
    }

    /// This step as met at `speed` [m/s].
    pub fn at_speed(&self, speed: f64) -> Result<StepRoad, RoadError> {
        self.validate()?;
        check_speed(speed)?;
        crate::bump::check_event_peaks("height", self.height, self.length, speed)?;
        Ok(StepRoad { step: *self, speed })
    }
}

/// A [`Step`] met at a fixed vehicle speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRoad {
    /// The step.
    pub step: Step,
    /// Vehicle speed v [m/s].
    pub speed: f64,
}

impl Road for StepRoad {
    fn sample(&self, t: f64) -> RoadSample {
        let s = &self.step;
        let rate = self.speed / s.length;
        let (r, dr, d2r) = s.shape.rise((t - s.start) * rate);
        RoadSample {
            z: s.height * r,
            vz: s.height * dr * rate,
            az: s.height * d2r * rate * rate,
        }
    }
}
