//! An instance's FMU state: everything of it that evolves, saved and restored whole
//! (`fmi3GetFMUState` / `fmi3SetFMUState`, `fmi2GetFMUstate` / `fmi2SetFMUstate`).
//!
//! A state holds the FMI state machine's state, the parameters, actuation and muscle dynamics
//! the host set, the inputs (road, commands, pressures), the start time and the
//! co-simulation itself, cloned ([`kangaroo_sim::CoSim`]: the leg's state vector with its
//! pressures, lags or valve-fed chambers and reservoir, the road polynomial and the jerk's
//! history, the last evaluation, the recorded outputs, the integrator's step size and
//! counters, the current time; or a half car's [`kangaroo_sim::VehicleCoSim`], the same per
//! wheel). The model text and the variables are the instance's and do not
//! change, so they are not in it. Restoring a state puts the instance back exactly where it
//! was: it goes on bit for bit as it did after the state was taken.

use crate::instance::{COMMAND_SLOTS, FmuError, Instance, ROAD_SLOTS, State, Stepper, err};
use kangaroo_sim::Actuation;

/// A saved FMU state of an [`Instance`] ([`Instance::save_state`]).
#[derive(Clone)]
pub struct FmuState {
    pub(crate) state: State,
    pub(crate) params: Vec<f64>,
    pub(crate) actuation: Actuation,
    pub(crate) dynamics: &'static str,
    pub(crate) road: [f64; ROAD_SLOTS],
    pub(crate) commands: [f64; COMMAND_SLOTS],
    pub(crate) pressures_bar: [f64; 3],
    pub(crate) start_time: f64,
    pub(crate) sim: Option<Stepper>,
}

impl FmuState {
    /// The FMI state the instance was in when this state was taken.
    pub fn fmi_state(&self) -> State {
        self.state
    }

    /// The time the instance had reached when this state was taken [s].
    pub fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, Stepper::time)
    }
}

impl Instance {
    /// The instance's current FMU state. Refused after a failure (the failed step's state
    /// cannot be continued): restore a state saved before it, or reset.
    pub fn save_state(&self) -> Result<FmuState, FmuError> {
        if self.state == State::Error {
            return err(
                "the instance failed earlier (a step or call that returned the error status): its state cannot be saved; restore a state saved before the failure or reset the instance",
            );
        }
        Ok(FmuState {
            state: self.state,
            params: self.params.clone(),
            actuation: self.actuation,
            dynamics: self.dynamics,
            road: self.road,
            commands: self.commands,
            pressures_bar: self.pressures_bar,
            start_time: self.start_time,
            sim: self.sim.clone(),
        })
    }

    /// Puts the instance back into `saved`, a state of this instance or of one of the same FMU
    /// (a failed instance too: this is how it goes on from before the failure).
    pub fn restore_state(&mut self, saved: &FmuState) -> Result<(), FmuError> {
        if saved.params.len() != self.params.len() {
            return err(format!(
                "FMUState: {} parameters, this FMU has {}; use a state of an instance of the same FMU",
                saved.params.len(),
                self.params.len()
            ));
        }
        self.state = saved.state;
        self.params.clone_from(&saved.params);
        self.actuation = saved.actuation;
        self.dynamics = saved.dynamics;
        self.road = saved.road;
        self.commands = saved.commands;
        self.pressures_bar = saved.pressures_bar;
        self.start_time = saved.start_time;
        self.sim.clone_from(&saved.sim);
        Ok(())
    }
}
