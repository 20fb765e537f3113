//! The `bias` baseline: muscles fitted and held at their bias pressure, never commanded.

use crate::{Commands, Controller, Sensors};

/// Holds every muscle at the pressure it was fitted at, its bias, and commands nothing: the
/// hardware without a controller, valves shut, the muscles' own stiffness and friction acting.
/// The baseline an active result must beat to be worth its air. (A zero command through the
/// realisation, [`crate::ZeroCommand`], instead holds the bias *tension*, moving the pressure
/// against the muscles' friction: the plant a control law acts on, at rest.)
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Bias;

impl Controller for Bias {
    fn update(&mut self, _sensors: &Sensors) -> Commands {
        [0.0; 3]
    }

    fn holds_pressure(&self) -> bool {
        true
    }
}
