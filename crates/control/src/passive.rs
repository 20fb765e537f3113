//! The passive mode: no PAM force command.

use crate::{Commands, Controller, Sensors};

/// Always commands zero force on all three lines (the paper's passive mode).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Passive;

impl Controller for Passive {
    fn update(&mut self, _sensors: &Sensors) -> Commands {
        [0.0; 3]
    }

    fn is_active(&self) -> bool {
        false
    }
}
