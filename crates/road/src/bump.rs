//! Impulse inputs: a bump (upward) or a pothole (downward) of finite length.

use serde::{Deserialize, Serialize};

use crate::error::check_speed;
use crate::{EventShape, Road, RoadError, RoadSample};

/// A bump of height `h` (negative: a pothole) and length `L` along the road, met at time `t₀`.
///
/// With `s = v (t − t₀)` and `u = s/L`: `z = h b(u)`, `ż = h b'(u) v/L`, `z̈ = h b''(u) v²/L²`
/// ([`EventShape::bump`]). For the raised cosine the peak acceleration is `h 2π² v²/L²`, reached
/// with opposite signs at the ends and at the crest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bump {
    /// Height h [m], negative for a pothole (Table 6: ±0.1 m).
    pub height: f64,
    /// Length L along the road [m]. Default π/2 m: with the raised cosine at 36 km/h the peak
    /// road acceleration is then `0.1 · 2π² · 10² / (π/2)² = 80` m/s², Table 6's ±80 m/s².
    pub length: f64,
    /// Time t₀ at which the tyre reaches the start of the bump [s] (0.5 s: at rest before).
    pub start: f64,
    /// Profile of each flank.
    pub shape: EventShape,
}

impl Default for Bump {
    fn default() -> Self {
        Bump {
            height: 0.1,
            length: std::f64::consts::FRAC_PI_2,
            start: 0.5,
            shape: EventShape::Cosine,
        }
    }
}

impl Bump {
    /// The default pothole: [`Bump::default`] with height −0.1 m.
    pub fn pothole() -> Self {
        Bump {
            height: -0.1,
            ..Bump::default()
        }
    }

    /// Checks that every field is usable (`height` may have either sign but not be zero).
    pub fn validate(&self) -> Result<(), RoadError> {
        validate_event(self.height, self.length, self.start)
    }

    /// Peak |road acceleration| at `speed` [m/s] → [m/s²]: `4 |h| max|r''| v²/L²`.
    pub fn peak_acceleration(&self, speed: f64) -> f64 {
        4.0 * self.height.abs() * self.shape.peak_rise_curvature() * (speed / self.length).powi(2)
    }

    /// This bump as met at `speed` [m/s].
    pub fn at_speed(&self, speed: f64) -> Result<BumpRoad, RoadError> {
        self.validate()?;
        check_speed(speed)?;
        check_event_peaks("height", self.height, self.length, speed)?;
        Ok(BumpRoad { bump: *self, speed })
    }
}

/// Checks the fields shared by bumps and steps.
pub(crate) fn validate_event(height: f64, length: f64, start: f64) -> Result<(), RoadError> {
    let max = crate::limits::MAX_HEIGHT;
    if !(crate::limits::within(height.abs(), 0.0, max) && height != 0.0) {
        return Err(RoadError::bad_value(
            "height",
            height,
            &format!("a non-zero number in [-{max}, {max}] (metres: 50 mm is 0.05)"),
            "m",
        ));
    }
    if !(length.is_finite() && length > 0.0) {
        return Err(RoadError::bad_value(
            "length",
            length,
            "a finite number > 0",
            "m",
        ));
    }
    if !(start.is_finite() && start >= 0.0) {
        return Err(RoadError::bad_value(
            "start",
            start,
            "a finite number >= 0",
            "s",
        ));
    }
    Ok(())
}

/// Checks that an event of `height` over `length` met at `speed` has finite rates: the unit
/// shapes' slopes stay below 4 and their curvatures below 24, bump or rise, cosine or quintic.
pub(crate) fn check_event_peaks(
    key: &str,
    height: f64,
    length: f64,
    speed: f64,
) -> Result<(), RoadError> {
    let rate = speed / length;
    let h = height.abs();
    crate::error::check_peaks(
        &format!("{key}, length"),
        format!("{key}={height:?}, length={length:?} at {speed:?} m/s"),
        &[h, 4.0 * h * rate, 24.0 * h * rate * rate],
    )
}

/// A [`Bump`] met at a fixed vehicle speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpRoad {
    /// The bump.
    pub bump: Bump,
    /// Vehicle speed v [m/s].
    pub speed: f64,
}

impl Road for BumpRoad {
    fn sample(&self, t: f64) -> RoadSample {
        let b = &self.bump;
        let rate = self.speed / b.length;
        let (r, dr, d2r) = b.shape.bump((t - b.start) * rate);
        RoadSample {
            z: b.height * r,
            vz: b.height * dr * rate,
            az: b.height * d2r * rate * rate,
        }
    }
}
