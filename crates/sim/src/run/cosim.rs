//! Co-simulation: the leg advanced by a host between communication points the host chooses,
//! with the road and the three line commands as inputs set at each point (the plant of a
//! Functional Mock-up Unit). The host is the controller; the run loop of [`run`] is not
//! used, but the plant, the integrator, the muscles' command realisation, the divergence guard
//! and the recorded channels are the same.
//!
//! Over a step from `t₀` the road is the third-order Taylor polynomial of the inputs set at
//! `t₀`, `z(t₀ + s) = z₀ + v₀ s + a₀ s²/2 + j s³/6`, `ż = v₀ + a₀ s + j s²/2`, with the jerk `j`
//! the backward difference of the last two acceleration inputs (0 at the first step). A host
//! cannot tell a co-simulation unit the road's future; with the exact derivatives as inputs the
//! displacement error over a step of `h` is then of order `|z⁗| h⁴`, the velocity's `|z⁗| h³`.
//!
//! A co-simulation built on a road of its own ([`CoSim::on_road`]) samples that road exactly
//! within each step instead, as a run does: the stepped leg of a learning environment.
//!
//! A co-simulation is cloned whole, or saved as data ([`CoSimState`], what evolves between
//! communication points) and loaded into one built from the same model, actuation and start
//! time: either way it goes on bit for bit as the original would (an FMU's state).
//!
//! [`run`]: crate::run::driver::run

mod state;

use crate::error::{ModelError, RunError};
use crate::io::trajectory::COLUMNS;
use crate::leg::assemble::build_leg;
use crate::leg::pam_bank::{PAMS, PamBank};
use crate::leg::plant::{Plant, PlantParts};
use crate::model::model_file::Model;
use crate::run::actuation::Actuation;
use crate::run::guard::Guard;
use crate::run::recorder::Recorder;
use crate::solver::integrator::{Integrator, OdeSystem};
use kangaroo_control::Sensors;
use kangaroo_road::{Road, RoadSample};
pub use state::CoSimState;
use std::sync::Arc;

/// The road over one step: the Taylor polynomial of the inputs set at `t0` and the estimated
/// jerk.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RoadInput {
    pub(crate) t0: f64,
    pub(crate) now: RoadSample,
    pub(crate) jerk: f64,
}

impl RoadInput {
    /// The road set to `now` at `t0`, with no jerk until the next step estimates one.
    pub(crate) fn at(t0: f64, now: RoadSample) -> Self {
        Self { t0, now, jerk: 0.0 }
    }

    /// Before a step from `t`: the jerk, the backward difference of the acceleration inputs at
    /// `t` and at the last step's start `last` (0 at the first step), and `last` moved to `t`.
    pub(crate) fn start_step(&mut self, t: f64, last: &mut Option<(f64, f64)>) {
        let az = self.now.az;
        self.jerk = match *last {
            Some((t_prev, az_prev)) if t > t_prev => (az - az_prev) / (t - t_prev),
            _ => 0.0,
        };
        *last = Some((t, az));
    }
}

impl Road for RoadInput {
    fn sample(&self, t: f64) -> RoadSample {
        let s = t - self.t0;
        let RoadSample { z, vz, az } = self.now;
        let j = self.jerk;
        RoadSample {
            z: z + s * (vz + s * (0.5 * az + s * j / 6.0)),
            vz: vz + s * (az + 0.5 * s * j),
            az: az + s * j,
        }
    }
}

/// The road a co-simulation's plant runs on: its own ([`CoSim::on_road`]), else the
/// polynomial of the host's inputs.
fn road_of<'a>(given: &'a Option<Arc<dyn Road>>, inputs: &'a RoadInput) -> &'a dyn Road {
    match given {
        Some(r) => r.as_ref(),
        None => inputs,
    }
}

/// The leg between communication points.
#[derive(Clone)]
pub struct CoSim {
    rec: Recorder,
    parts: Option<PlantParts>,
    road: RoadInput,
    /// The road of [`CoSim::on_road`], sampled exactly in place of `road`'s polynomial.
    given: Option<Arc<dyn Road>>,
    /// The tyre load at the static balance [N].
    static_tyre: f64,
    integrator: Integrator,
    guard: Guard,
    y: Vec<f64>,
    dy: Vec<f64>,
    t: f64,
    actuation: Actuation,
    max_pressure: f64,
    commands: [f64; PAMS],
    row: [f64; COLUMNS.len()],
    /// The road changed since `row` was evaluated.
    stale: bool,
    /// Time and acceleration input of the last step's start, for the jerk.
    last_acc: Option<(f64, f64)>,
}

impl CoSim {
    /// The leg of `model` at its static equilibrium at time `t0` [s], on a road at rest.
    pub fn new(model: &Model, actuation: Actuation, t0: f64) -> Result<Self, ModelError> {
        Self::build(model, actuation, t0, None)
    }

    /// The leg of `model` at its static equilibrium at time 0 on `road`, which it then follows
    /// exactly, as [`run`] does; [`CoSim::set_road`] is not for it. The outputs at time 0 are
    /// those of a run on `road`.
    ///
    /// [`run`]: crate::run::driver::run
    pub fn on_road(
        model: &Model,
        actuation: Actuation,
        road: Arc<dyn Road>,
    ) -> Result<Self, ModelError> {
        Self::build(model, actuation, 0.0, Some(road))
    }

    /// This co-simulation, at its time and state, on `road` from now on (a leg at rest put on
    /// another road: the environment's reset); its outputs are evaluated again there.
    pub fn with_road(mut self, road: Arc<dyn Road>) -> Result<Self, RunError> {
        self.given = Some(road);
        self.refresh()?;
        Ok(self)
    }

    fn build(
        model: &Model,
        actuation: Actuation,
        t0: f64,
        given: Option<Arc<dyn Road>>,
    ) -> Result<Self, ModelError> {
        model.validate()?;
        let (mut leg, equilibrium) = build_leg(model)?;
        let bank = if actuation.fits_pams() {
            Some(PamBank::fit(&model.pam, &mut leg.system)?)
        } else {
            None
        };
        let road = RoadInput {
            t0,
            now: RoadSample::default(),
            jerk: 0.0,
        };
        let (rec, parts, y) = {
            let sys = &leg.system;
            let on = road_of(&given, &road);
            let mut plant = match bank {
                Some(bank) => Plant::with_pams(sys, on, bank),
                None => Plant::new(sys, on),
            };
            let y = plant.initial_state();
            let mut dy = vec![0.0; y.len()];
            plant
                .rhs(t0, &y, &mut dy)
                .map_err(|e| ModelError::Invalid {
                    key: "leg".into(),
                    value: "the static posture".into(),
                    allowed: format!("a leg that can be evaluated at rest ({e})"),
                })?;
            (Recorder::new(&leg, &plant, model), plant.into_parts(), y)
        };
        let dim = y.len();
        let mut me = Self {
            guard: Guard::new(&leg.system),
            rec,
            parts: Some(parts),
            road,
            given,
            static_tyre: equilibrium.preloads.tyre,
            integrator: Integrator::new(model.solver, dim),
            dy: vec![0.0; dim],
            y,
            t: t0,
            actuation,
            max_pressure: model.pam.muscle.max_pressure,
            commands: [0.0; PAMS],
            row: [0.0; COLUMNS.len()],
            stale: true,
            last_acc: None,
        };
        me.refresh().map_err(|e| ModelError::Invalid {
            key: "leg".into(),
            value: "the static posture".into(),
            allowed: e.to_string(),
        })?;
        Ok(me)
    }

    /// The current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// What the command inputs mean.
    pub fn actuation(&self) -> Actuation {
        self.actuation
    }

    /// Sets the road under the tyre at the current time: displacement [m], velocity [m/s] and
    /// acceleration [m/s²]. The outputs follow (the tyre force depends on the road).
    pub fn set_road(&mut self, road: RoadSample) {
        self.road = RoadInput::at(self.t, road);
        self.stale = true;
    }

    /// Sets the three commands (foot, calf, thigh), held over the next step: tensions [N] or,
    /// with [`Actuation::PamPressure`], gauge pressures [Pa].
    pub fn set_commands(&mut self, commands: [f64; PAMS]) {
        self.commands = commands;
    }

    /// The channels of [`COLUMNS`] at the current time and inputs.
    pub fn outputs(&mut self) -> Result<&[f64; COLUMNS.len()], RunError> {
        if self.stale {
            self.refresh()?;
        }
        Ok(&self.row)
    }

    /// The bump stops' names, in the order of [`CoSim::stop_contacts`].
    pub fn stop_names(&self) -> impl Iterator<Item = &str> {
        self.rec.leg.system.stops.iter().map(|s| s.name.as_str())
    }

    /// Whether each bump stop is in contact at the current time.
    pub fn stop_contacts(&self) -> impl Iterator<Item = bool> + '_ {
        let ws = self.parts.as_ref().expect("parts are put back").workspace();
        ws.stops.iter().map(|s| s.penetration > 0.0)
    }

    /// What a controller's sensors read at the current time, as a run hands them to its
    /// controller at a sampling instant (the plant's state for `lqr` among them).
    pub fn sensors(&mut self) -> Result<Sensors<'static>, RunError> {
        if self.stale {
            self.refresh()?;
        }
        let parts = self.parts.take().expect("parts are put back");
        let road = road_of(&self.given, &self.road);
        let plant = Plant::from_parts(&self.rec.leg.system, road, parts);
        let sensors = self.rec.sensors(&plant, self.t);
        self.parts = Some(plant.into_parts());
        Ok(sensors)
    }

    /// The tyre load at the static balance [N].
    pub fn static_tyre_load(&self) -> f64 {
        self.static_tyre
    }

    /// The commands [min, max] each muscle can deliver at rest at its static length [N]
    /// ([`PamBank::command_range`]); none without muscles.
    pub fn command_range(&self) -> Option<[[f64; 2]; PAMS]> {
        let parts = self.parts.as_ref().expect("parts are put back");
        parts.pams.as_ref().map(PamBank::command_range)
    }

    /// Advances from the current time by `h` [s], landing exactly on `time() + h`, with the
    /// commands held and the road extrapolated from its inputs.
    pub fn step(&mut self, h: f64) -> Result<(), RunError> {
        check_communication_step(&mut self.integrator, h)?;
        let (t, t_next) = (self.t, self.t + h);
        self.road.start_step(t, &mut self.last_acc);
        let parts = self.parts.take().expect("parts are put back");
        let road = road_of(&self.given, &self.road);
        let mut plant = Plant::from_parts(&self.rec.leg.system, road, parts);
        let result = advance(
            &mut plant,
            &mut self.integrator,
            &self.guard,
            Held {
                actuation: self.actuation,
                commands: self.commands,
                max_pressure: self.max_pressure,
            },
            (t, t_next),
            &mut self.y,
            &mut self.dy,
        );
        if result.is_ok() {
            self.row = self.rec.row(&plant, t_next, &self.y);
            self.t = t_next;
            self.stale = false;
        }
        self.parts = Some(plant.into_parts());
        result
    }

    /// Evaluates the plant at the current time and state and records its outputs.
    fn refresh(&mut self) -> Result<(), RunError> {
        let parts = self.parts.take().expect("parts are put back");
        let road = road_of(&self.given, &self.road);
        let mut plant = Plant::from_parts(&self.rec.leg.system, road, parts);
        let t = self.t;
        let r = plant.rhs(t, &self.y, &mut self.dy);
        if r.is_ok() {
            self.row = self.rec.row(&plant, t, &self.y);
            self.stale = false;
        }
        self.parts = Some(plant.into_parts());
        r.map_err(|source| RunError::Mechanics {
            t,
            sample: 0,
            source,
        })
    }
}

/// The commands held over one step.
struct Held {
    actuation: Actuation,
    commands: [f64; PAMS],
    max_pressure: f64,
}

/// One step of [`CoSim::step`]: realise the commands, integrate, check, evaluate at the end.
fn advance(
    plant: &mut Plant<'_>,
    integrator: &mut Integrator,
    guard: &Guard,
    held: Held,
    (t, t_next): (f64, f64),
    y: &mut [f64],
    dy: &mut [f64],
) -> Result<(), RunError> {
    match (held.actuation, plant.pams.as_mut()) {
        (Actuation::PamForce, Some(bank)) => {
            plant.commands = held.commands;
            bank.command(&held.commands, &plant.ws);
        }
        (Actuation::PamPressure, Some(bank)) => {
            plant.commands = [0.0; PAMS];
            bank.pressure_cmd = held.commands.map(|p| p.clamp(0.0, held.max_pressure));
        }
        _ => plant.commands = held.commands,
    }
    integrator
        .advance(plant, t, t_next, y)
        .map_err(|e| e.into_run_error(t, 0))?;
    let sys = plant.system;
    let n = plant.dof();
    if let Some((i, value, why)) = guard.check(&y[..2 * n]) {
        let (name, rate) = if i < n { (i, "") } else { (i - n, "_rate") };
        return Err(RunError::Diverged {
            t: t_next,
            sample: 0,
            coord: format!("{}{rate}", sys.coords[sys.independent()[name]].name),
            value,
            why,
        });
    }
    plant
        .rhs(t_next, y, dy)
        .map_err(|source| RunError::Mechanics {
            t: t_next,
            sample: 0,
            source,
        })
}

/// A communication step `h` [s] a co-simulation may take with `integrator`: finite, positive
/// and within the work limit of one run; the adaptive method's count of right-hand sides is
/// then bounded per communication step (its counters start again).
pub(crate) fn check_communication_step(
    integrator: &mut Integrator,
    h: f64,
) -> Result<(), RunError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(ModelError::Invalid {
            key: "communicationStepSize".into(),
            value: kangaroo_analysis::in_message(h),
            allowed: "a finite step > 0 [s]".into(),
        }
        .into());
    }
    let solver = integrator.params();
    crate::solver::work::check_run(&solver, h, h, "communicationStepSize")?;
    integrator.stats = Default::default();
    Ok(())
}
