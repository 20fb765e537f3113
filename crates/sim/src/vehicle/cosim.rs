//! Co-simulation of the half car: advanced by a host between communication points the host
//! chooses, with each wheel's road and each actuator's force command as inputs set at each
//! point (the plant of the half car's Functional Mock-up Unit). The host is the controller.
//! The plant, the integrator, the divergence check and the recorded channels are those of
//! [`crate::run_vehicle`].
//!
//! Each wheel's road over a step is the third-order Taylor polynomial of its own inputs, with
//! the jerk from the last two acceleration inputs, as the leg's co-simulation extrapolates its
//! one road ([`crate::CoSim`]): the front and the rear are two inputs, so the host may give
//! any two roads (the rear the front's a wheelbase later, or not).
//!
//! Each actuated line (a kangaroo corner's three muscle lines, a strut's line) carries a force
//! that follows its held command through the muscles' lag `pam.pressure_time_constant`, the
//! command clipped to the corner's muscles' range at rest, as under the half car's own
//! controllers (`docs/model.md`, "the half car's actuators"); all commands 0 is the passive
//! half car.

use crate::error::{ModelError, RunError};
use crate::model::model_file::Model;
use crate::run::cosim::RoadInput;
use crate::solver::integrator::{Integrator, OdeSystem, Stats};
use crate::vehicle::assemble::{VehicleBuild, build_vehicle};
use crate::vehicle::output::VEHICLE_COLUMNS;
use crate::vehicle::plant::{MAX_VEHICLE_ACTUATORS, VehiclePlant, vehicle_actuators};
use crate::vehicle::probe::{Probes, Seat, sample};
use crate::vehicle::regulator::command_ranges;
use crate::vehicle::run::{
    VehicleRow, VehicleSampleRow, actuator_channels, check_lag, check_state,
};
use kangaroo_road::RoadSample;
use serde::{Deserialize, Serialize};

/// The half car between communication points.
#[derive(Clone)]
pub struct VehicleCoSim {
    build: VehicleBuild,
    seat: Seat,
    lag_s: f64,
    ranges: [[f64; 2]; MAX_VEHICLE_ACTUATORS],
    actuators: usize,
    roads: [RoadInput; 2],
    last_acc: [Option<(f64, f64)>; 2],
    commands: [f64; MAX_VEHICLE_ACTUATORS],
    integrator: Integrator,
    y: Vec<f64>,
    dy: Vec<f64>,
    t: f64,
    /// [`VehicleCoSim::channels`] at `t`.
    row: Vec<f64>,
    /// Each bump stop in contact at `t`.
    contacts: Vec<bool>,
    /// An input changed since `row` was evaluated.
    stale: bool,
    channels: Vec<String>,
    /// The longest stretch a step integrates before it checks the state
    /// (`control.sample_period`, as a run checks it at every sample) [s].
    check_every: f64,
}

/// What of a [`VehicleCoSim`] evolves ([`VehicleCoSim::state`], [`VehicleCoSim::set_state`]).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct VehicleCoSimState {
    t: f64,
    y: Vec<f64>,
    dy: Vec<f64>,
    /// Per wheel: the inputs' time, z, vz, az and the jerk.
    roads: [[f64; 5]; 2],
    last_acc: [Option<(f64, f64)>; 2],
    commands: [f64; MAX_VEHICLE_ACTUATORS],
    row: Vec<f64>,
    contacts: Vec<bool>,
    stale: bool,
    step_size: f64,
    stats: Stats,
}

impl VehicleCoSimState {
    /// The time the state was saved at [s].
    pub fn time(&self) -> f64 {
        self.t
    }
}

impl VehicleCoSim {
    /// The half car of `model` at its static balance at time `t0` [s], both roads at rest,
    /// every command 0, the seat at the model's default ([`Seat::on`]).
    pub fn new(model: &Model, t0: f64) -> Result<Self, ModelError> {
        model.validate()?;
        let build = build_vehicle(model)?;
        let lag_s = model.pam.lag().time_constant;
        check_lag(model, lag_s).map_err(|e| match e {
            RunError::Model(m) => m,
            other => ModelError::Invalid {
                key: "pam.pressure_time_constant".into(),
                value: lag_s.to_string(),
                allowed: other.to_string(),
            },
        })?;
        let ranges = command_ranges(model, &build)?;
        let seat = Seat::on(model, None, None)?;
        let actuators = vehicle_actuators(&build.car);
        let mut channels: Vec<String> = VEHICLE_COLUMNS.iter().map(|c| c.to_string()).collect();
        channels.extend(actuator_channels(&build.car, actuators));
        let roads = [RoadInput::at(t0, RoadSample::default()); 2];
        let (y, dim) = {
            let plant = VehiclePlant::new(&build.car, &roads[0], 0.0)
                .with_rear_road(&roads[1])
                .with_actuators(lag_s);
            let y = plant.initial_state();
            let dim = y.len();
            (y, dim)
        };
        let mut me = Self {
            integrator: Integrator::new(model.solver, dim),
            contacts: vec![false; build.car.system.stops.len()],
            row: vec![0.0; channels.len()],
            dy: vec![0.0; dim],
            build,
            seat,
            lag_s,
            ranges,
            actuators,
            roads,
            last_acc: [None; 2],
            commands: [0.0; MAX_VEHICLE_ACTUATORS],
            y,
            t: t0,
            stale: true,
            channels,
            check_every: model.control.sample_period,
        };
        me.refresh().map_err(|e| ModelError::Invalid {
            key: "vehicle".into(),
            value: "the static balance".into(),
            allowed: format!("a half car that can be evaluated at rest ({e})"),
        })?;
        Ok(me)
    }

    /// The current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The number of actuators, the commands [`VehicleCoSim::set_commands`] takes.
    pub fn actuators(&self) -> usize {
        self.actuators
    }

    /// The output channels, in the order of [`VehicleCoSim::outputs`]: [`VEHICLE_COLUMNS`],
    /// then each actuator's force (`front_foot_force_n`, …, `rear_strut_force_n`).
    pub fn channels(&self) -> &[String] {
        &self.channels
    }

    /// The bump stops' names (`theta1_front`, …), in the order of
    /// [`VehicleCoSim::stop_contacts`].
    pub fn stop_names(&self) -> impl Iterator<Item = &str> {
        self.build.car.system.stops.iter().map(|s| s.name.as_str())
    }

    /// Each actuator's command range [min, max] [N]: a kangaroo corner's muscles' range at
    /// rest, a strut's unlimited.
    pub fn command_range(&self) -> &[[f64; 2]] {
        &self.ranges[..self.actuators]
    }

    /// Sets the road under the front (`wheel` 0) or the rear tyre (1) at the current time:
    /// displacement [m], velocity [m/s] and acceleration [m/s²].
    pub fn set_road(&mut self, wheel: usize, road: RoadSample) {
        self.roads[wheel.min(1)] = RoadInput::at(self.t, road);
        self.stale = true;
    }

    /// Sets the actuators' force commands [N], held over the next step (each clipped to its
    /// [`VehicleCoSim::command_range`]); beyond [`VehicleCoSim::actuators`] they are ignored.
    pub fn set_commands(&mut self, commands: &[f64]) {
        for (i, c) in commands.iter().take(self.actuators).enumerate() {
            let [lo, hi] = self.ranges[i];
            self.commands[i] = c.clamp(lo, hi);
        }
    }

    /// The channels of [`VehicleCoSim::channels`] at the current time and inputs.
    pub fn outputs(&mut self) -> Result<&[f64], RunError> {
        if self.stale {
            self.refresh()?;
        }
        Ok(&self.row)
    }

    /// Whether each bump stop is in contact at the current time.
    pub fn stop_contacts(&mut self) -> Result<&[bool], RunError> {
        if self.stale {
            self.refresh()?;
        }
        Ok(&self.contacts)
    }

    /// Advances from the current time by `h` [s], landing exactly on `time() + h`, with the
    /// commands held and each wheel's road extrapolated from its inputs. A half car that
    /// leaves its equilibrium is an error, as in a run.
    pub fn step(&mut self, h: f64) -> Result<(), RunError> {
        crate::run::cosim::check_communication_step(&mut self.integrator, h)?;
        let (t, t_next) = (self.t, self.t + h);
        for (road, last) in self.roads.iter_mut().zip(&mut self.last_acc) {
            road.start_step(t, last);
        }
        let mut plant = VehiclePlant::new(&self.build.car, &self.roads[0], 0.0)
            .with_rear_road(&self.roads[1])
            .with_actuators(self.lag_s);
        plant.commands = self.commands;
        let mut y = self.y.clone();
        // A long step is integrated a sample period at a time, the state checked after each
        // as a run checks it, so that a strut closed or a car run away within it is caught
        // there (a step of one sample period is one stretch).
        let stretches = (h / self.check_every - 1e-9).ceil().max(1.0);
        let mut from = t;
        for k in 1..=stretches as u64 {
            let to = match k == stretches as u64 {
                true => t_next,
                false => t + h * k as f64 / stretches,
            };
            self.integrator
                .advance(&mut plant, from, to, &mut y)
                .map_err(|e| e.into_run_error(from, 0))?;
            check_state(&self.build.car, &y, plant.dof(), to, 0)?;
            from = to;
        }
        self.y = y;
        self.t = t_next;
        self.refresh()
    }

    /// Evaluates the half car at the current time, state and inputs, and records its outputs.
    fn refresh(&mut self) -> Result<(), RunError> {
        let mut plant = VehiclePlant::new(&self.build.car, &self.roads[0], 0.0)
            .with_rear_road(&self.roads[1])
            .with_actuators(self.lag_s);
        plant.commands = self.commands;
        let t = self.t;
        plant
            .rhs(t, &self.y, &mut self.dy)
            .map_err(|source| RunError::Mechanics {
                t,
                sample: 0,
                source,
            })?;
        let probes = Probes::of(&self.build.car, self.seat);
        let s = sample(&plant, &probes);
        let (road_z, _) = plant.roads(t);
        let row = VehicleRow {
            t,
            road_z_m: road_z,
            body_z_m: self.y[0],
            pitch_rad: self.y[1],
            sample: VehicleSampleRow::from(&s),
            actuator_force_n: plant.forces(&self.y),
        };
        let values = row.values();
        self.row[..values.len()].copy_from_slice(&values);
        self.row[values.len()..].copy_from_slice(&row.actuator_force_n[..self.actuators]);
        for (c, st) in self.contacts.iter_mut().zip(&plant.ws.stops) {
            *c = st.penetration > 0.0;
        }
        self.stale = false;
        Ok(())
    }

    /// What of the co-simulation evolves ([`VehicleCoSimState`]).
    pub fn state(&self) -> VehicleCoSimState {
        let road = |r: &RoadInput| [r.t0, r.now.z, r.now.vz, r.now.az, r.jerk];
        VehicleCoSimState {
            t: self.t,
            y: self.y.clone(),
            dy: self.dy.clone(),
            roads: [road(&self.roads[0]), road(&self.roads[1])],
            last_acc: self.last_acc,
            commands: self.commands,
            row: self.row.clone(),
            contacts: self.contacts.clone(),
            stale: self.stale,
            step_size: self.integrator.step_size(),
            stats: self.integrator.stats,
        }
    }

    /// Puts the co-simulation in `state`, saved by [`VehicleCoSim::state`] from one of the same
    /// model and start time; a state of another shape is refused, naming the part that
    /// differs, and leaves the co-simulation as it was.
    pub fn set_state(&mut self, state: VehicleCoSimState) -> Result<(), ModelError> {
        let lengths = [
            ("y", state.y.len(), self.y.len()),
            ("dy", state.dy.len(), self.dy.len()),
            ("row", state.row.len(), self.row.len()),
            ("contacts", state.contacts.len(), self.contacts.len()),
        ];
        for (what, saved, here) in lengths {
            if saved != here {
                return Err(ModelError::Invalid {
                    key: format!("state.{what}"),
                    value: format!("{saved} values"),
                    allowed: format!(
                        "{here} values, as this co-simulation has (load a state saved from a co-simulation of the same half car and start time)"
                    ),
                });
            }
        }
        let road = |r: [f64; 5]| RoadInput {
            t0: r[0],
            now: RoadSample {
                z: r[1],
                vz: r[2],
                az: r[3],
            },
            jerk: r[4],
        };
        self.t = state.t;
        self.y = state.y;
        self.dy = state.dy;
        self.roads = state.roads.map(road);
        self.last_acc = state.last_acc;
        self.commands = state.commands;
        self.row = state.row;
        self.contacts = state.contacts;
        self.stale = state.stale;
        self.integrator.set_step_size(state.step_size);
        self.integrator.stats = state.stats;
        Ok(())
    }
}
