//! The `bias` baseline: muscles fitted and held at their bias pressure, never commanded.

use crate::{Commands, Controller, Sensors};

/// Commands zero change of tension on every line while the muscles stay pressurised at their
/// bias: the plant that every active mode controls, with the muscles' own stiffness and
/// friction but no control. The fair baseline for an active result.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Bias;

impl Controller for Bias {
    fn update(&mut self, _sensors: &Sensors) -> Commands {
        [0.0; 3]
    }
}
