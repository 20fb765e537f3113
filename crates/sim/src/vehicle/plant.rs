//! The half car on its road as a first-order ODE, `y = [q_u, q̇_u, f]`: the front tyre on the
//! road of `t`, the rear on the road of `t − lead` (a wheelbase behind; on the road's start
//! until it gets there, so that both tyres start on the same height), and, with actuators
//! ([`VehiclePlant::with_actuators`]), each actuated line's force `f`.
//!
//! An actuator pulls on its line in parallel with the line's spring and damper. Its force
//! follows the held command through the first-order lag `ḟ = (u − f)/τ` (τ the muscles'
//! `pam.pressure_time_constant`, the lag of the valve and the muscle volume), or is the
//! command itself when τ = 0 (no force states then). A passive plant has no actuator states
//! and no actuator force.

use crate::solver::integrator::OdeSystem;
use kangaroo_mechanics::{External, HalfCar, MAX_TYRES, MechError, Workspace};
use kangaroo_road::Road;

/// The most actuated lines a half car has: three muscles at each of two kangaroo corners.
pub const MAX_VEHICLE_ACTUATORS: usize = 6;

/// A half car on a road.
pub struct VehiclePlant<'a> {
    /// The half car.
    pub car: &'a HalfCar,
    /// Evaluation scratch space (holds the last evaluation's forces and accelerations).
    pub ws: Workspace,
    /// The road under both wheels.
    pub road: &'a dyn Road,
    /// How far ahead in time the front wheel drives [s].
    pub lead_s: f64,
    /// The rear tyre's own road ([`VehiclePlant::with_rear_road`]), instead of the front's a
    /// wheelbase behind.
    pub rear: Option<&'a dyn Road>,
    /// The force commands held since the last sample, by actuator index [N].
    pub commands: [f64; MAX_VEHICLE_ACTUATORS],
    /// Actuated lines (0: passive).
    actuators: usize,
    /// The actuators' lag τ [s] (0: the force is the command).
    lag_s: f64,
    dof: usize,
}

impl<'a> VehiclePlant<'a> {
    /// The passive plant of `car` on `road`, the rear wheel `lead_s` behind the front.
    pub fn new(car: &'a HalfCar, road: &'a dyn Road, lead_s: f64) -> Self {
        Self {
            car,
            ws: car.system.workspace(),
            road,
            lead_s,
            rear: None,
            commands: [0.0; MAX_VEHICLE_ACTUATORS],
            actuators: 0,
            lag_s: 0.0,
            dof: car.system.dof(),
        }
    }

    /// The plant with the rear tyre on `rear` at the same time as the front on its road: two
    /// roads of their own (a co-simulation's inputs, one per wheel).
    pub fn with_rear_road(mut self, rear: &'a dyn Road) -> Self {
        self.rear = Some(rear);
        self
    }

    /// The plant with a force actuator on every actuated line of `car`, lagged by `lag_s`.
    pub fn with_actuators(mut self, lag_s: f64) -> Self {
        self.actuators = vehicle_actuators(self.car);
        self.lag_s = lag_s;
        self
    }

    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Actuated lines (0: passive).
    pub fn actuators(&self) -> usize {
        self.actuators
    }

    /// Number of actuator force states: one per actuator when lagged, else none.
    pub fn force_states(&self) -> usize {
        if self.lag_s > 0.0 { self.actuators } else { 0 }
    }

    /// State dimension.
    pub fn dim(&self) -> usize {
        2 * self.dof + self.force_states()
    }

    /// The state at rest in the reference posture, every actuator force 0.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = self.car.system.reference_state();
        y.resize(self.dim(), 0.0);
        y
    }

    /// The road under `[front, rear]` at `t`: heights [m] and velocities [m/s].
    pub fn roads(&self, t: f64) -> ([f64; MAX_TYRES], [f64; MAX_TYRES]) {
        let f = self.road.sample(t);
        let (rz, rvz) = self.rear_road(t);
        ([f.z, rz], [f.vz, rvz])
    }

    /// The road under the rear tyre at `t`: what the front met `lead_s` earlier, and the road's
    /// start, still, before the rear gets there.
    pub fn rear_road(&self, t: f64) -> (f64, f64) {
        if let Some(rear) = self.rear {
            let r = rear.sample(t);
            return (r.z, r.vz);
        }
        let s = t - self.lead_s;
        if s < 0.0 {
            (self.road.sample(0.0).z, 0.0)
        } else {
            let r = self.road.sample(s);
            (r.z, r.vz)
        }
    }

    /// Each actuator's force at state `y` [N]: its lag state, or the held command.
    pub fn forces(&self, y: &[f64]) -> [f64; MAX_VEHICLE_ACTUATORS] {
        let mut f = [0.0; MAX_VEHICLE_ACTUATORS];
        if self.force_states() > 0 {
            let k = 2 * self.dof;
            f[..self.actuators].copy_from_slice(&y[k..k + self.actuators]);
        } else {
            f[..self.actuators].copy_from_slice(&self.commands[..self.actuators]);
        }
        f
    }
}

/// The number of actuated lines of `car`.
pub fn vehicle_actuators(car: &HalfCar) -> usize {
    car.system
        .lines
        .iter()
        .filter(|l| l.actuator.is_some())
        .count()
}

impl VehiclePlant<'_> {
    /// The right-hand side at state `y` with the road `road_z`, `road_vz` under
    /// `[front, rear]`; the workspace then holds that instant's forces and accelerations.
    pub fn rhs_with(
        &mut self,
        road_z: [f64; MAX_TYRES],
        road_vz: [f64; MAX_TYRES],
        y: &[f64],
        dy: &mut [f64],
    ) -> Result<(), MechError> {
        let n = self.dof;
        let forces = self.forces(y);
        let ext = External {
            road_z,
            road_vz,
            actuator: &forces,
        };
        let (q, rest) = y.split_at(n);
        let qd = &rest[..n];
        dy[..n].copy_from_slice(qd);
        let m = self.force_states();
        if m > 0 {
            let tau = self.lag_s;
            for i in 0..m {
                dy[2 * n + i] = (self.commands[i] - y[2 * n + i]) / tau;
            }
        }
        let acc = &mut dy[n..2 * n];
        self.car.system.evaluate(&mut self.ws, q, qd, &ext, acc)
    }
}

impl OdeSystem for VehiclePlant<'_> {
    type Error = MechError;

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), MechError> {
        let (road_z, road_vz) = self.roads(t);
        self.rhs_with(road_z, road_vz, y, dy)
    }
}
