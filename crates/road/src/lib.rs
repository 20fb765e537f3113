//! Road excitations for the quarter-vehicle models: the vertical displacement of the road
//! under the tyre and its first two time derivatives, at a given vehicle speed.
#![warn(missing_docs)]

/// The road under the tyre at one instant: displacement and its exact time derivatives.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RoadSample {
    /// Vertical displacement [m].
    pub z: f64,
    /// Vertical velocity dz/dt [m/s].
    pub vz: f64,
    /// Vertical acceleration d²z/dt² [m/s²].
    pub az: f64,
}

/// A road profile as seen in time by a vehicle moving at a fixed speed.
pub trait Road: Send + Sync {
    /// The road under the tyre at time `t` [s].
    fn sample(&self, t: f64) -> RoadSample;
}
