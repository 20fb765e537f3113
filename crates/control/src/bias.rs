//! The `bias` baseline: muscles fitted and held at their bias pressure, never commanded.

use crate::{Commands, Controller, Sensors};

/// Holds every muscle at the pressure it was fitted at, its bias, and commands nothing: the
/// plant that every active mode controls, with the muscles' own stiffness and friction but no
/// control. The fair baseline for an active result. (A zero command through the `bias`
/// realisation would instead hold the bias *tension*, moving the pressure against friction.)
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
