//! Smooth unit shapes for discrete road events (bumps, potholes, steps).
//!
//! Every shape is a unit rise `r(u)` from `r(0) = 0` to `r(1) = 1` with `r'(0) = r'(1) = 0`
//! and a bounded second derivative, so the road acceleration stays finite (the paper's Table 6
//! gives ±80 m/s² for the impulse and step inputs at 36 km/h).

use serde::{Deserialize, Serialize};

/// The profile of a rise.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EventShape {
    /// Half cosine `r = (1 − cos πu)/2`: C¹, its curvature jumps to `±π²/2` at the ends.
    /// Doubled into a bump it is the raised cosine `(1 − cos 2πu)/2` (the usual bump input).
    #[default]
    Cosine,
    /// Quintic smoothstep `r = 10u³ − 15u⁴ + 6u⁵`: C², curvature zero at both ends,
    /// peak `|r''| = 10/√3`.
    Quintic,
}

impl EventShape {
    /// Every shape, for help texts.
    pub const ALL: [EventShape; 2] = [EventShape::Cosine, EventShape::Quintic];

    /// The shape's name in road specs.
    pub fn name(self) -> &'static str {
        match self {
            EventShape::Cosine => "cosine",
            EventShape::Quintic => "quintic",
        }
    }

    /// The shape named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// `(r, dr/du, d²r/du²)` of the unit rise at `u`, clamped to `r = 0` before 0 and 1 after 1.
    pub fn rise(self, u: f64) -> (f64, f64, f64) {
        if u <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if u >= 1.0 {
            return (1.0, 0.0, 0.0);
        }
        self.rise_unclamped(u)
    }

    /// The rise polynomial or cosine itself, for `u` in `[0, 1]`.
    fn rise_unclamped(self, u: f64) -> (f64, f64, f64) {
        match self {
            EventShape::Cosine => {
                let pi = std::f64::consts::PI;
                let (s, c) = (pi * u).sin_cos();
                (0.5 * (1.0 - c), 0.5 * pi * s, 0.5 * pi * pi * c)
            }
            EventShape::Quintic => {
                let u2 = u * u;
                (
                    u2 * u * (10.0 - 15.0 * u + 6.0 * u2),
                    30.0 * u2 * (1.0 - u) * (1.0 - u),
                    60.0 * u * (1.0 - u) * (1.0 - 2.0 * u),
                )
            }
        }
    }

    /// `(b, db/du, d²b/du²)` of the unit bump `b(u) = r(2u)` for `u ≤ ½`, `r(2 − 2u)` after:
    /// zero outside `[0, 1]`, peak 1 at `u = ½`.
    pub fn bump(self, u: f64) -> (f64, f64, f64) {
        if u <= 0.0 || u >= 1.0 {
            return (0.0, 0.0, 0.0);
        }
        if u <= 0.5 {
            let (r, dr, d2r) = self.rise_unclamped(2.0 * u);
            (r, 2.0 * dr, 4.0 * d2r)
        } else {
            let (r, dr, d2r) = self.rise_unclamped(2.0 - 2.0 * u);
            (r, -2.0 * dr, 4.0 * d2r)
        }
    }

    /// The peak `|d²r/du²|` of the unit rise.
    pub fn peak_rise_curvature(self) -> f64 {
        match self {
            EventShape::Cosine => std::f64::consts::PI.powi(2) / 2.0,
            EventShape::Quintic => 10.0 / 3f64.sqrt(),
        }
    }
}
