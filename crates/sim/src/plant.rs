//! The plant: a mechanical system driven by a road and held actuator commands, as a
//! first-order ODE with the energy-balance integrals appended to its state.
//!
//! State layout: `[q_u (n), q̇_u (n), E_dissipated, W_road, W_actuator]`.

use crate::integrator::OdeSystem;
use kangaroo_mechanics::{External, MechError, System, Workspace};
use kangaroo_road::Road;

/// Number of energy integrals appended to the mechanical state.
pub const ENERGY_STATES: usize = 3;

/// A mechanical system on a road.
pub struct Plant<'a> {
    /// The equations of motion.
    pub system: &'a System,
    /// Evaluation scratch space (holds the last evaluation's forces).
    pub ws: Workspace,
    /// The road.
    pub road: &'a dyn Road,
    /// Actuator tensions held since the last sampling instant [N].
    pub actuator: [f64; 3],
    dof: usize,
}

impl<'a> Plant<'a> {
    /// A plant at rest with no actuator force.
    pub fn new(system: &'a System, road: &'a dyn Road) -> Self {
        Self {
            system,
            ws: system.workspace(),
            road,
            actuator: [0.0; 3],
            dof: system.dof(),
        }
    }

    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// State dimension.
    pub fn dim(&self) -> usize {
        2 * self.dof + ENERGY_STATES
    }

    /// The initial state: reference posture, at rest, no energy exchanged.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = self.system.reference_state();
        y.resize(self.dim(), 0.0);
        y
    }
}

impl OdeSystem for Plant<'_> {
    type Error = MechError;

    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), MechError> {
        let n = self.dof;
        let r = self.road.sample(t);
        let ext = External {
            road_z: r.z,
            road_vz: r.vz,
            actuator: &self.actuator,
        };
        let (q, rest) = y.split_at(n);
        let qd = &rest[..n];
        dy[..n].copy_from_slice(qd);
        let (_, acc) = dy.split_at_mut(n);
        self.system
            .evaluate(&mut self.ws, q, qd, &ext, &mut acc[..n])?;
        let p = self.ws.powers;
        dy[2 * n] = p.dissipation;
        dy[2 * n + 1] = p.road;
        dy[2 * n + 2] = p.actuator;
        Ok(())
    }
}
