//! One FMU instance, whatever the FMI version: the model from `resources/model.toml`, the
//! parameters and inputs the host set, the co-simulation stepper and the FMI state machine.
//! Every failure is an [`FmuError`] whose message names the variable; the C layers turn it
//! into the FMI error status and a logged message.

use crate::model_file::MODEL_FILE;
use crate::token::instantiation_token;
use crate::variables::{DYNAMICS, Variables, variables};
use kangaroo_actuators::BAR;
use kangaroo_road::RoadSample;
use kangaroo_sim::Model;
use kangaroo_sim::{Actuation, CoSim, RunError, VehicleCoSim};
use std::path::Path;

/// What an instance steps: the leg's co-simulation or a half car's.
#[derive(Clone)]
pub(crate) enum Stepper {
    /// The leg ([`CoSim`]); both boxed, their sizes far apart.
    Leg(Box<CoSim>),
    /// A half car ([`VehicleCoSim`]).
    Vehicle(Box<VehicleCoSim>),
}

impl Stepper {
    /// The current time [s].
    pub(crate) fn time(&self) -> f64 {
        match self {
            Stepper::Leg(s) => s.time(),
            Stepper::Vehicle(s) => s.time(),
        }
    }

    /// Advances by `h` [s].
    pub(crate) fn step(&mut self, h: f64) -> Result<(), RunError> {
        match self {
            Stepper::Leg(s) => s.step(h),
            Stepper::Vehicle(s) => s.step(h),
        }
    }

    /// Output channel `c` at the current time and inputs.
    pub(crate) fn output(&mut self, c: usize) -> Result<f64, RunError> {
        match self {
            Stepper::Leg(s) => Ok(s.outputs()?[c]),
            Stepper::Vehicle(s) => Ok(s.outputs()?[c]),
        }
    }

    /// Whether bump stop `i` is in contact at the current time.
    pub(crate) fn stop_contact(&mut self, i: usize) -> Result<bool, RunError> {
        match self {
            Stepper::Leg(s) => Ok(s.stop_contacts().nth(i).unwrap_or(false)),
            Stepper::Vehicle(s) => Ok(s.stop_contacts()?.get(i).copied().unwrap_or(false)),
        }
    }

    /// The road inputs `road` (the leg's first three, a half car's six) set at the current
    /// time.
    pub(crate) fn set_roads(&mut self, road: &[f64; ROAD_SLOTS]) {
        let sample = |i: usize| RoadSample {
            z: road[i],
            vz: road[i + 1],
            az: road[i + 2],
        };
        match self {
            Stepper::Leg(s) => s.set_road(sample(0)),
            Stepper::Vehicle(s) => {
                s.set_road(0, sample(0));
                s.set_road(1, sample(3));
            }
        }
    }
}

/// Road inputs an instance holds: a half car's six (the leg uses the first three).
pub(crate) const ROAD_SLOTS: usize = 6;
/// Command inputs an instance holds: a half car's six actuators (the leg uses three).
pub(crate) const COMMAND_SLOTS: usize = kangaroo_sim::MAX_VEHICLE_ACTUATORS;

/// Where an instance is in the FMI state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum State {
    /// Instantiated, parameters may be set.
    Instantiated,
    /// In initialisation mode, parameters may still be set.
    Initialization,
    /// Stepping.
    Step,
    /// Terminated.
    Terminated,
    /// A call failed; only reset, free and the FMU-state calls are allowed (setting a state
    /// saved before the failure goes on from there).
    Error,
}

/// A failed call, with a message naming the variable, the value and what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuError(pub String);

impl std::fmt::Display for FmuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

pub(crate) fn err<T>(message: impl Into<String>) -> Result<T, FmuError> {
    Err(FmuError(message.into()))
}

/// One FMU instance.
pub struct Instance {
    /// The resolved model text of `resources/model.toml`.
    pub(crate) text: String,
    /// The variables of its model.
    pub vars: Variables,
    /// Current value of each model-key parameter.
    pub(crate) params: Vec<f64>,
    pub(crate) actuation: Actuation,
    /// The `pam.dynamics` level the host set (the model file's until it sets one).
    pub(crate) dynamics: &'static str,
    /// The model file's `pam.dynamics` level.
    pub(crate) file_dynamics: &'static str,
    pub(crate) road: [f64; ROAD_SLOTS],
    pub(crate) commands: [f64; COMMAND_SLOTS],
    pub(crate) pressures_bar: [f64; 3],
    /// The bias pressure, the pressure inputs' start [bar].
    pub(crate) bias_bar: f64,
    pub(crate) start_time: f64,
    pub(crate) sim: Option<Stepper>,
    /// The FMI state.
    pub state: State,
}

impl Instance {
    /// Reads `resources/model.toml` from `resources` and checks `token` against it.
    pub fn new(resources: &Path, token: &str) -> Result<Self, FmuError> {
        let path = resources.join(MODEL_FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            FmuError(format!(
                "resources: cannot read {} ({e}); the FMU's resources folder must hold the model file kangaroo fmu wrote",
                path.display()
            ))
        })?;
        let expected = instantiation_token(&text);
        if token != expected {
            return err(format!(
                "instantiationToken: {token:?} does not match the FMU's resources/{MODEL_FILE} (expected {expected:?}); use the modelDescription.xml of the same FMU"
            ));
        }
        let model = Model::resolve(Some((MODEL_FILE, &text)), &[])
            .map_err(|e| FmuError(format!("resources/{MODEL_FILE}: {e}")))?;
        let vars =
            variables(&model).map_err(|e| FmuError(format!("resources/{MODEL_FILE}: {e}")))?;
        let params = vars.parameters.iter().map(|(_, v)| *v).collect();
        let bias = model.pam.bias_pressure / BAR;
        let dynamics = model.pam.dynamics.name();
        Ok(Self {
            text,
            vars,
            params,
            actuation: Actuation::PamForce,
            dynamics,
            file_dynamics: dynamics,
            road: [0.0; ROAD_SLOTS],
            commands: [0.0; COMMAND_SLOTS],
            pressures_bar: [bias; 3],
            bias_bar: bias,
            start_time: 0.0,
            sim: None,
            state: State::Instantiated,
        })
    }

    /// Back to the state after instantiation, every variable at its start value.
    pub fn reset(&mut self) {
        let fresh = self.vars.parameters.iter().map(|(_, v)| *v).collect();
        self.params = fresh;
        self.actuation = Actuation::PamForce;
        self.dynamics = self.file_dynamics;
        self.road = [0.0; ROAD_SLOTS];
        self.commands = [0.0; COMMAND_SLOTS];
        self.pressures_bar = [self.bias_bar; 3];
        self.sim = None;
        self.state = State::Instantiated;
    }

    /// The time the instance has reached [s].
    pub fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, Stepper::time)
    }

    /// The start time of the experiment [s] (0 until set).
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Sets the start time [s] before initialisation (FMI 2.0's `fmi2SetupExperiment`).
    pub fn setup(&mut self, start_time: f64) -> Result<(), FmuError> {
        self.expect(&[State::Instantiated], "set up the experiment")?;
        if !start_time.is_finite() {
            return err(format!("startTime = {start_time}: must be finite"));
        }
        self.start_time = start_time;
        Ok(())
    }

    /// Enters initialisation mode at `start_time` [s].
    pub fn enter_initialization(&mut self, start_time: f64) -> Result<(), FmuError> {
        self.expect(&[State::Instantiated], "enter initialization mode")?;
        if !start_time.is_finite() {
            return err(format!("startTime = {start_time}: must be finite"));
        }
        self.start_time = start_time;
        self.state = State::Initialization;
        Ok(())
    }

    /// Leaves initialisation mode: builds the leg or the half car at its static equilibrium,
    /// checking the parameters' values together (an error names the key at fault; the
    /// instance stays in initialisation mode for the host to set it again).
    pub fn exit_initialization(&mut self) -> Result<(), FmuError> {
        self.expect(&[State::Initialization], "exit initialization mode")?;
        self.sim()?;
        self.state = State::Step;
        Ok(())
    }

    /// Terminates the simulation.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        self.expect(&[State::Step, State::Initialization], "terminate")?;
        self.state = State::Terminated;
        Ok(())
    }

    fn expect(&self, allowed: &[State], what: &str) -> Result<(), FmuError> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            err(format!(
                "cannot {what} in state {:?} (allowed in {allowed:?})",
                self.state
            ))
        }
    }

    /// The model with the parameters the host set.
    pub(crate) fn model(&self) -> Result<Model, FmuError> {
        self.model_with(&self.params, self.dynamics)
    }

    /// The model with the parameter values `params` (one per model-key parameter) and the
    /// muscle dynamics `dynamics`.
    pub(crate) fn model_with(&self, params: &[f64], dynamics: &str) -> Result<Model, FmuError> {
        let mut sets: Vec<String> = self
            .vars
            .parameters
            .iter()
            .zip(params)
            .filter(|((_, default), value)| default.to_bits() != value.to_bits())
            .map(|((key, _), value)| format!("{key}={value:?}"))
            .collect();
        if dynamics != self.file_dynamics {
            sets.push(format!("{DYNAMICS}=\"{dynamics}\""));
        }
        Model::resolve(Some((MODEL_FILE, &self.text)), &sets).map_err(|e| FmuError(e.to_string()))
    }

    /// The instantiation token of the instance's model file.
    pub(crate) fn token(&self) -> String {
        instantiation_token(&self.text)
    }

    /// The stepper, built from the parameters on first use.
    pub(crate) fn sim(&mut self) -> Result<&mut Stepper, FmuError> {
        if self.sim.is_none() {
            let model = self.model()?;
            let mut sim = self.stepper(&model)?;
            sim.set_roads(&self.road);
            self.sim = Some(sim);
            self.push_commands();
        }
        Ok(self.sim.as_mut().expect("just built"))
    }

    /// A stepper of `model` at the start time: the leg's or the half car's, commands 0.
    pub(crate) fn stepper(&self, model: &Model) -> Result<Stepper, FmuError> {
        let leg = model.vehicle.is_none();
        Ok(match leg {
            true => Stepper::Leg(Box::new(
                CoSim::new(model, self.actuation, self.start_time)
                    .map_err(|e| FmuError(e.to_string()))?,
            )),
            false => Stepper::Vehicle(Box::new(
                VehicleCoSim::new(model, self.start_time).map_err(|e| FmuError(e.to_string()))?,
            )),
        })
    }

    /// Hands the command inputs to the stepper, if built: the leg's in its units (N, or Pa
    /// for pressures), a half car's forces [N].
    pub(crate) fn push_commands(&mut self) {
        let held = self.held_commands();
        match &mut self.sim {
            Some(Stepper::Leg(s)) => s.set_commands(held),
            Some(Stepper::Vehicle(s)) => s.set_commands(&self.commands),
            None => {}
        }
    }

    /// The leg's commands in its stepper's units: N, or Pa for pressures.
    pub(crate) fn held_commands(&self) -> [f64; 3] {
        match self.actuation {
            Actuation::PamPressure => self.pressures_bar.map(|p| p * BAR),
            _ => [self.commands[0], self.commands[1], self.commands[2]],
        }
    }

    /// Whether parameters may be set now.
    pub(crate) fn settable_parameter(&self, vr: u32) -> Result<(), FmuError> {
        if matches!(self.state, State::Instantiated | State::Initialization) {
            Ok(())
        } else {
            err(format!(
                "{}: a parameter (variability fixed) can be set only before initialization ends (state {:?})",
                self.vars.name(vr),
                self.state
            ))
        }
    }

    /// Advances from `t` [s] by `h` [s].
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        self.expect(&[State::Step], "do a step")?;
        let sim = self.sim()?;
        let now = sim.time();
        // Written so that a NaN communication point is refused too.
        let follows = (t - now).abs() <= 1e-9 * now.abs().max(1.0);
        if !follows {
            return err(format!(
                "currentCommunicationPoint = {t}: the FMU is at t = {now} s; steps must follow each other"
            ));
        }
        sim.step(h).map_err(|e| FmuError(e.to_string()))
    }
}
