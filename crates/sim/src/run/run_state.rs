//! One run between its controller samples: everything the driver does at a sampling instant
//! (controller, command realisation, divergence guard, events, metrics, recording), so that the
//! scalar loop (`run`) and the lane batch (`run_lanes`) share it and only differ
//! in how the plant is advanced between two samples.

use crate::error::{ModelError, RunError};
use crate::io::trajectory::Trajectory;
use crate::leg::assemble::{EquilibriumReport, build_leg};
use crate::leg::pam_bank::PamBank;
use crate::leg::plant::Plant;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::run::guard::Guard;
use crate::run::outcome::{Events, RunOutput};
use crate::run::preview_sensor::PreviewSensor;
use crate::run::recorder::Recorder;
use crate::solver::integrator::{Integrator, OdeSystem, SolverParams, Stats};
use kangaroo_analysis::{MetricsAccumulator, Sample};
use kangaroo_control::Controller;
use kangaroo_mechanics::{Leg, MechError};
use kangaroo_road::Road;

/// Controller samples between two questions of `run_with_stop`'s `stop` (0.1 s of simulated
/// time at the paper's 1 ms period).
pub const STOP_CHECK_SAMPLES: u64 = 100;

/// The leg of a run at its static balance, with the muscles fitted if the controller is active.
pub(crate) struct Setup {
    pub(crate) leg: Leg,
    pub(crate) equilibrium: EquilibriumReport,
    pub(crate) bank: Option<PamBank>,
}

impl Setup {
    /// Validates `model` and `scenario` and builds the leg `controller` drives.
    pub(crate) fn new(
        model: &Model,
        scenario: &Scenario,
        controller: &dyn Controller,
    ) -> Result<Self, RunError> {
        model.validate()?;
        scenario.validate(model.control.sample_period)?;
        crate::solver::work::check_run(
            &model.solver,
            model.control.sample_period,
            scenario.duration,
            "--duration",
        )?;
        let (mut leg, mut equilibrium) = build_leg(model)?;
        let bank = if controller.is_active() {
            let bank = PamBank::fit(&model.pam, &mut leg.system)?;
            equilibrium.pam_static_tension_n = bank.static_force;
            Some(bank)
        } else {
            None
        };
        Ok(Self {
            leg,
            equilibrium,
            bank,
        })
    }
}

/// A run in progress: its plant, controller and everything recorded so far.
pub(crate) struct RunState<'a> {
    pub(crate) plant: Plant<'a>,
    /// The state, `plant.dim()` numbers.
    pub(crate) y: Vec<f64>,
    pub(crate) dy: Vec<f64>,
    controller: &'a mut dyn Controller,
    stop: &'a mut dyn FnMut() -> bool,
    done: &'a mut dyn FnMut(f64, &Sample) -> bool,
    rec: Recorder,
    preview: Option<PreviewSensor>,
    /// Whether the last controller update's commands were its fallback plan.
    fell_back: Option<bool>,
    events: Events,
    metrics: MetricsAccumulator,
    traj: Trajectory,
    guard: Guard,
    equilibrium: EquilibriumReport,
    record_every: usize,
    ts: f64,
    /// Controller samples of the whole run.
    pub(crate) samples: u64,
    /// Time of the last sample [s].
    pub(crate) t: f64,
    /// Samples run.
    ran: u64,
}

impl<'a> RunState<'a> {
    /// The run of `setup` on `road` at its first sample: evaluated, recorded, the metrics fed.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        setup: &'a mut Setup,
        model: &Model,
        scenario: &Scenario,
        road: &'a dyn Road,
        controller: &'a mut dyn Controller,
        stop: &'a mut dyn FnMut() -> bool,
        offset: &[f64],
        done: &'a mut dyn FnMut(f64, &Sample) -> bool,
    ) -> Result<Self, RunError> {
        let Setup {
            leg,
            equilibrium,
            bank,
        } = setup;
        let sys = &leg.system;
        let mut plant = match bank.take() {
            Some(bank) => Plant::with_pams(sys, road, bank),
            None => Plant::new(sys, road),
        };
        let n = plant.dof();
        let mut y = plant.initial_state();
        if !(offset.is_empty() || offset.len() == 2 * n) {
            return Err(RunError::from(ModelError::Invalid {
                key: "start offset".into(),
                value: format!("{} numbers", offset.len()),
                allowed: format!("{} (the leg's coordinates, then their rates)", 2 * n),
            }));
        }
        let mut dy = vec![0.0; y.len()];
        let ts = model.control.sample_period;
        let samples = (scenario.duration / ts).round() as u64;
        let mut traj = Trajectory::with_capacity((samples as usize) / scenario.record_every + 1);
        let guard = Guard::new(sys);
        let t = 0.0;
        plant.rhs(t, &y, &mut dy).map_err(mechanics(t, 0))?;
        let rec = Recorder::new(leg, &plant, model);
        let preview = PreviewSensor::new(
            &model.preview,
            road,
            scenario.speed_mps(),
            ts,
            model.control.sensors.seed,
        )?;
        let events = rec.empty_events();
        let mut metrics = MetricsAccumulator::new(&rec.metrics_setup(
            equilibrium.preloads.tyre,
            ts,
            scenario.speed_kmh,
        ))
        .map_err(|e| ModelError::Invalid {
            key: "control.sample_period".into(),
            value: ts.to_string(),
            allowed: e.to_string(),
        })?;
        // The recorder has taken its references at rest; a run that starts elsewhere moves now.
        if !offset.is_empty() {
            y.iter_mut().zip(offset).for_each(|(y, d)| *y += d);
            plant.rhs(t, &y, &mut dy).map_err(mechanics(t, 0))?;
        }
        let (sample, touching) = rec.metric_sample(&plant);
        metrics.push(&sample, touching);
        traj.push(&rec.row(&plant, t, &y));
        Ok(Self {
            plant,
            y,
            dy,
            controller,
            stop,
            done,
            rec,
            preview,
            fell_back: None,
            events,
            metrics,
            traj,
            guard,
            equilibrium: equilibrium.clone(),
            record_every: scenario.record_every,
            ts,
            samples,
            t,
            ran: samples,
        })
    }

    /// The start of sample `k`: asks `stop`, updates the controller and realises its commands.
    pub(crate) fn begin_sample(&mut self, k: u64) -> Result<(), RunError> {
        if k.is_multiple_of(STOP_CHECK_SAMPLES) && (self.stop)() {
            return Err(RunError::Interrupted {
                t: self.t,
                sample: k,
            });
        }
        let plant = &mut self.plant;
        let mut sensors = self.rec.sensors(plant, self.t);
        if let Some(p) = &mut self.preview {
            sensors.preview = p.read(plant.road, self.t);
        }
        plant.commands = self.controller.update(&sensors);
        self.fell_back = self.controller.fell_back();
        // A command out of scale fails the run here, whether or not its row is recorded,
        // as its channel's statistics would at the end (`require_finite`).
        if let Some((line, &c)) = crate::model::pam_settings::PAM_LINES
            .iter()
            .zip(&plant.commands)
            .find(|(_, c)| !square_is_finite(**c))
        {
            return Err(RunError::NonFinite {
                quantity: format!("command of the {line} line at t = {:.6} s", self.t),
                value: c,
            });
        }
        if let Some(bank) = plant.pams.as_mut()
            && !self.controller.holds_pressure()
        {
            let r = bank.command(&plant.commands, &plant.ws);
            self.controller
                .observe_delivered(&r.map(|r| r.delivered - r.bias));
            self.rec.saturation(&r, self.ts, &mut self.events);
        }
        Ok(())
    }

    /// [`RunState::begin_sample`], and whether the plant's last evaluation (`dy`, at the
    /// sample's start) is still the right-hand side there: `true` when the update left the
    /// mechanics' input as it was ([`Plant::mechanics_input`]; the pressure rates of the new
    /// command are then written into `dy`). The first stage of the sample's first step is
    /// then `dy`, bit for bit what evaluating it again would give: the loop closure starts at
    /// the posture it solved, which meets its tolerance without a correction.
    pub(crate) fn begin_sample_reusing(&mut self, k: u64) -> Result<bool, RunError> {
        let input = self.plant.mechanics_input();
        self.begin_sample(k)?;
        let same = self.plant.mechanics_input() == input;
        if same {
            self.plant.pressures(&self.y, &mut self.dy);
            self.plant.air_rates(&self.y, &mut self.dy);
        }
        Ok(same)
    }

    /// The end time of sample `k` [s].
    pub(crate) fn sample_end(&self, k: u64) -> f64 {
        (k + 1) as f64 * self.ts
    }

    /// After the plant was advanced to the end of sample `k`: the divergence guard.
    pub(crate) fn advanced(&mut self, k: u64) -> Result<(), RunError> {
        self.t = self.sample_end(k);
        let n = self.plant.dof();
        if let Some((i, value, why)) = self.guard.check(&self.y[..2 * n]) {
            let sys = self.plant.system;
            let (name, rate) = if i < n { (i, "") } else { (i - n, "_rate") };
            let coord = format!("{}{rate}", sys.coords[sys.independent()[name]].name);
            return Err(RunError::Diverged {
                t: self.t,
                sample: k + 1,
                coord,
                value,
                why,
            });
        }
        Ok(())
    }

    /// Evaluates the plant at the end of sample `k` (the scalar path; the lanes evaluate
    /// their plants together and hand each its workspace).
    pub(crate) fn evaluate(&mut self, k: u64) -> Result<(), RunError> {
        let t = self.t;
        self.plant
            .rhs(t, &self.y, &mut self.dy)
            .map_err(mechanics(t, k + 1))
    }

    /// After the evaluation at the end of sample `k`: events, metrics and recording; `true`
    /// when the run is over (its last sample, or its `done` said so).
    pub(crate) fn end_sample(&mut self, k: u64) -> bool {
        let plant = &self.plant;
        self.rec.events(plant, self.ts, &mut self.events);
        let (mut sample, touching) = self.rec.metric_sample(plant);
        sample.fell_back = self.fell_back;
        self.metrics.push(&sample, touching);
        if ((k + 1) as usize).is_multiple_of(self.record_every) {
            self.traj.push(&self.rec.row(plant, self.t, &self.y));
        }
        if (self.done)(self.t, &sample) {
            self.ran = k + 1;
            return true;
        }
        k + 1 == self.samples
    }

    /// What the run produced, with the integrator's counters `stats`; every run ends here,
    /// alone or in lanes. A result that is not a finite number (a metric, or the minimum,
    /// maximum, mean or RMS of a recorded channel, which `summary.json` would hold as `null`)
    /// fails the run with [`RunError::NonFinite`], as the divergence guard fails a state that
    /// is not; a metric that may be absent ([`kangaroo_analysis::Metrics::may_be_absent`]) may
    /// be NaN.
    pub(crate) fn finish(self, stats: Stats) -> Result<RunOutput, RunError> {
        let mut events = self.events;
        let duration = self.ran as f64 * self.ts;
        for p in &mut events.pams {
            p.saturated_fraction = if duration > 0.0 {
                p.saturated_time_s / duration
            } else {
                0.0
            };
        }
        let out = RunOutput {
            trajectory: self.traj,
            stats,
            events,
            equilibrium: self.equilibrium,
            metrics: self.metrics.finish(),
        };
        require_finite(&out)?;
        Ok(out)
    }
}

/// `true` when `x` and its square are finite numbers (|x| ≤ √f64::MAX ≈ 1.3e154), as a
/// channel's RMS needs.
fn square_is_finite(x: f64) -> bool {
    (x * x).is_finite()
}

/// [`RunError::NonFinite`] for the first metric or channel statistic of `out` that is not a
/// finite number.
fn require_finite(out: &RunOutput) -> Result<(), RunError> {
    let fail = |quantity: String, value: f64| Err(RunError::NonFinite { quantity, value });
    let absent = |name: &str, v: f64| v.is_nan() && kangaroo_analysis::Metrics::may_be_absent(name);
    if let Some((name, v)) = out
        .metrics
        .values
        .iter()
        .find(|(name, v)| !v.is_finite() && !absent(name, *v))
    {
        return fail(format!("metric `{name}`"), *v);
    }
    for (name, s) in out.trajectory.stats() {
        for (stat, v) in [
            ("min", s.min),
            ("max", s.max),
            ("mean", s.mean),
            ("rms", s.rms),
        ] {
            if !v.is_finite() {
                return fail(format!("statistic `{stat}` of channel `{name}`"), v);
            }
        }
    }
    Ok(())
}

/// A mechanics error at time `t` of sample `k`.
pub(crate) fn mechanics(t: f64, k: u64) -> impl Fn(MechError) -> RunError {
    move |source| RunError::Mechanics {
        t,
        sample: k,
        source,
    }
}

/// The scalar loop of every run made alone: each sample's work, the plant advanced by the
/// `solver` in between; the integrator's counters.
pub(crate) fn run_alone(solver: SolverParams, run: &mut RunState<'_>) -> Result<Stats, RunError> {
    let mut integrator = Integrator::new(solver, run.y.len());
    for k in 0..run.samples {
        let reuse = run.begin_sample_reusing(k)?;
        let (t, t_next) = (run.t, run.sample_end(k));
        integrator
            .advance_from(
                &mut run.plant,
                t,
                t_next,
                &mut run.y,
                reuse.then_some(&run.dy[..]),
            )
            .map_err(|e| e.into_run_error(t, k))?;
        run.advanced(k)?;
        run.evaluate(k)?;
        if run.end_sample(k) {
            break;
        }
    }
    Ok(integrator.stats)
}
