//! The quarter leg's controller modes on the half car, decentralised: each kangaroo corner
//! under its own instance of the mode, built from the model with that corner's leg, sensing
//! its own corner.
//!
//! A corner's sensors are the quarter leg's ([`Sensors`]), read at the corner: the body's
//! point above the axle at the wheel centres' height (its vertical acceleration, velocity and
//! displacement from rest), the wheel centre's vertical velocity, the suspension deflection
//! `body − wheel` (the quarter's sign: negative in compression) and the corner's three
//! actuator forces as its muscles' tensions. The commands drive the corner's actuators
//! ([`crate::vehicle::plant`]) as the regulator's do, clipped to the muscles' range; the
//! delivered commands go back to the controller (a PID's back-calculation). A mode that needs
//! the quarter leg's own state (the LQR modes, MPC) is the centralised regulator's job.

use crate::error::ModelError;
use crate::model::model_file::Model;
use crate::modes::mode::Mode;
use crate::vehicle::assemble::VehicleBuild;
use crate::vehicle::plant::MAX_VEHICLE_ACTUATORS;
use kangaroo_control::{Commands, Controller, Sensors};
use kangaroo_mechanics::{Axle, Corner, HalfCar, Joint, PointRef, Workspace};

/// Each corner's controller and where it senses.
pub struct CornerControllers {
    controllers: Vec<Box<dyn Controller>>,
    corners: [CornerProbe; 2],
}

/// Where a corner's sensors are.
#[derive(Debug, Clone, Copy)]
struct CornerProbe {
    /// The body's point above the axle, at the wheel centres' height.
    body: PointRef,
    /// Its height at rest [m].
    body_rest: f64,
    /// The wheel centre.
    wheel: PointRef,
    /// Its height at rest [m].
    wheel_rest: f64,
    /// The corner's first actuator.
    first_actuator: usize,
}

impl CornerControllers {
    /// One controller of `mode` per corner of the half car of `build`; both corners must be
    /// kangaroo legs.
    pub fn new(model: &Model, build: &VehicleBuild, mode: Mode) -> Result<Self, ModelError> {
        let car: &HalfCar = &build.car;
        let mut controllers = Vec::with_capacity(2);
        for (axle, corner) in Axle::BOTH
            .iter()
            .zip([&build.params.front, &build.params.rear])
        {
            let Corner::Kangaroo(k) = corner else {
                return Err(crate::vehicle::regulator::strut_refused(axle.name(), mode));
            };
            let leg_model = crate::vehicle::assemble::corner_model(model, &k.leg);
            controllers.push(
                mode.controller(&leg_model)
                    .map_err(|e| crate::vehicle::assemble::at_corner(e, axle.name()))?,
            );
        }
        let s = &car.system;
        let rest = {
            let mut ws = s.workspace();
            let q = s.reference_state();
            let mut qdd = vec![0.0; q.len()];
            let zero = vec![0.0; q.len()];
            s.evaluate(
                &mut ws,
                &q,
                &zero,
                &kangaroo_mechanics::External::PASSIVE,
                &mut qdd,
            )
            .map_err(ModelError::Mechanics)?;
            ws
        };
        let corners = [0, 1].map(|i| {
            let c = car.corners[i];
            let at = match s.bodies[c.wheel].joint {
                Joint::Prismatic { at, .. } => at,
                _ => [0.0; 2],
            };
            // The carrier hangs from the body directly, or from a fore-aft slider on it.
            let at = match s.bodies[c.wheel].parent {
                Some(p) if p != car.body => match s.bodies[p].joint {
                    Joint::Prismatic { at, .. } => at,
                    _ => at,
                },
                _ => at,
            };
            let body = PointRef::on(car.body, at);
            let wheel = PointRef::on(c.wheel, [0.0; 2]);
            CornerProbe {
                body,
                body_rest: s.point(&rest, &body).p[1],
                wheel,
                wheel_rest: s.point(&rest, &wheel).p[1],
                first_actuator: s.lines[c.first_line].actuator.unwrap_or(0),
            }
        });
        Ok(Self {
            controllers,
            corners,
        })
    }

    /// At the sample at `t`, the half car evaluated into `ws` with the actuator forces
    /// `forces`: each corner's commands into `out`, clipped to `range`; returns whether any
    /// was at or beyond an end of it.
    pub fn commands(
        &mut self,
        car: &HalfCar,
        ws: &Workspace,
        t: f64,
        forces: &[f64; MAX_VEHICLE_ACTUATORS],
        range: &[[f64; 2]; MAX_VEHICLE_ACTUATORS],
        out: &mut [f64; MAX_VEHICLE_ACTUATORS],
    ) -> bool {
        let s = &car.system;
        let n = s.coords.len();
        let mut clipped = false;
        for (c, probe) in self.controllers.iter_mut().zip(&self.corners) {
            let motion = |p: &PointRef| {
                let kin = s.point(ws, p);
                let (mut v, mut a) = (0.0, kin.bias[1]);
                for k in 0..n {
                    v += kin.j[1][k] * ws.qd[k];
                    a += kin.j[1][k] * ws.qdd[k];
                }
                (kin.p[1], v, a)
            };
            let (zb, vb, ab) = motion(&probe.body);
            let (zw, vw, _) = motion(&probe.wheel);
            let (body_z, wheel_z) = (zb - probe.body_rest, zw - probe.wheel_rest);
            let a0 = probe.first_actuator;
            let sensors = Sensors {
                t,
                body_acc: ab,
                body_vel: vb,
                body_z,
                suspension_deflection: body_z - wheel_z,
                wheel_vel: vw,
                muscle_tension: [forces[a0], forces[a0 + 1], forces[a0 + 2]],
                ..Sensors::default()
            };
            let u = c.update(&sensors);
            let mut delivered: Commands = [0.0; 3];
            for i in 0..3 {
                let [lo, hi] = range[a0 + i];
                delivered[i] = u[i].clamp(lo, hi);
                // At or beyond an end: clipped here, or saturated by a controller that limits
                // its own output to the same range (PID's `limits_from_pam`).
                clipped |= u[i] <= lo || u[i] >= hi;
                out[a0 + i] = delivered[i];
            }
            c.observe_delivered(&delivered);
        }
        clipped
    }
}
