//! Controllers for the three PAM lines of the kangaroo leg.
#![warn(missing_docs)]

/// What a controller can measure at a sampling instant. All SI units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sensors {
    /// Time [s].
    pub t: f64,
    /// Body vertical acceleration [m/s²].
    pub body_acc: f64,
    /// Body vertical velocity [m/s].
    pub body_vel: f64,
    /// Body vertical displacement from static equilibrium [m].
    pub body_z: f64,
    /// Suspension deflection (body minus wheel displacement) [m].
    pub suspension_deflection: f64,
}

/// Force commands for the three PAM lines (foot, calf, thigh) [N], tension positive.
pub type Commands = [f64; 3];

/// A sampled-data controller: called once per sample period; its output is held (ZOH).
pub trait Controller: Send {
    /// Computes the three line-force commands from the sensors at one sampling instant.
    fn update(&mut self, sensors: &Sensors) -> Commands;
}
