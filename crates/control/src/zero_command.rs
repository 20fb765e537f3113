//! The `zero-command` baseline: every command zero, realised as every active mode's commands
//! are.

use crate::{Commands, Controller, Sensors};

/// Commands zero on every line, and lets the realisation act on it as it acts on any active
/// mode's command: each muscle's pressure moves at every sample so that it delivers its bias
/// tension exactly, its Coulomb friction compensated (`kangaroo_actuators`' `Pam::realise`).
/// This is the plant a control law acts on, at rest: what a Python controller, or the FMU's
/// `pam_force` actuation, commanding zeros gives. It differs from [`crate::Bias`], whose
/// muscles hold their pressure and so let their friction act.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ZeroCommand;

impl Controller for ZeroCommand {
    fn update(&mut self, _sensors: &Sensors) -> Commands {
        [0.0; 3]
    }
}
