//! The driver: owns the loop over controller sampling instants, holds the commands between
//! them (zero-order hold), advances the plant, records channels and watches for faults.

use crate::error::{ModelError, RunError};
use crate::integrator::{Method, SolverParams, Stats, fixed_steps};
use crate::mode::Mode;
use crate::model::Model;
use crate::pam_bank::PAMS;
use crate::run_state::{RunState, Setup, run_alone};
use crate::scenario::Scenario;
use crate::trajectory::Trajectory;
use kangaroo_analysis::metrics::{Metrics, Sample};
use kangaroo_control::Controller;
use kangaroo_mechanics::{Balance, Leg, Preloads, equilibrium_leg};
use kangaroo_road::Road;
use serde::Serialize;

/// Time step of the quintic Hermite table that stands in for costly roads (ISO 8608 harmonic
/// sums) [s]: at 0.25 ms it reproduces the exact road's body response to ~1e-13 m/s² on a class D
/// road at 60 km/h and cuts the run time by 2.5× (`kangaroo_road::Tabulated`).
pub const ROAD_TABLE_STEP: f64 = 2.5e-4;

/// The step of the road table of a run whose controller samples every `sample_period` [s],
/// integrated by `solver`: [`ROAD_TABLE_STEP`], or half of RK4's step where that is longer.
///
/// RK4 samples the road at the start, the middle and the end of each of its equal steps `h`
/// ([`fixed_steps`] of each sample period; Butcher nodes `c = 0, ½, ½, 1`), so every time it
/// asks for falls on a node of a table of step `h/2`, where the quintic is the road's own value,
/// slope and curvature: the same road as the finer table gives there, for half its cost.
/// Between nodes (adaptive steps, or `h/2` under [`ROAD_TABLE_STEP`]) the finer table keeps the
/// interpolation error at its stated bound.
pub fn road_table_step(solver: &SolverParams, sample_period: f64) -> f64 {
    match solver.method {
        Method::Rk4 => {
            let (_, h) = fixed_steps(sample_period, solver.step);
            (0.5 * h).max(ROAD_TABLE_STEP)
        }
        Method::Dopri5 => ROAD_TABLE_STEP,
    }
}

/// The road [`run`] builds for `scenario` under `model`: `scenario.road` tabulated over its
/// duration with [`road_table_step`] where it is costly to evaluate.
///
/// The road is probed at [`ROAD_PROBES`] instants spread over the run (and a table is checked
/// at every node as it is built): a road that is not finite there is an error before the run.
pub fn build_road(model: &Model, scenario: &Scenario) -> Result<Box<dyn Road>, ModelError> {
    let error = |e: kangaroo_road::RoadError| ModelError::Road {
        spec: scenario.road.to_string(),
        message: e.to_string(),
    };
    let road = scenario
        .road
        .build_tabulated(
            scenario.speed_mps(),
            scenario.duration,
            road_table_step(&model.solver, model.control.sample_period),
        )
        .map_err(error)?;
    for i in 0..=ROAD_PROBES {
        let t = scenario.duration * i as f64 / ROAD_PROBES as f64;
        kangaroo_road::RoadError::check_finite(t, &road.sample(t)).map_err(error)?;
    }
    Ok(road)
}

/// Instants at which [`build_road`] checks that a road is finite, beside its start.
pub const ROAD_PROBES: usize = 1000;

/// Contacts with one bump stop.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ContactStats {
    /// Name of the limited angle.
    pub name: String,
    /// Number of separate contacts.
    pub contacts: u64,
    /// Time spent in contact [s].
    pub time_s: f64,
    /// Deepest penetration [deg].
    pub max_penetration_deg: f64,
}

/// How one muscle fared over a run (all zero in passive mode).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PamStats {
    /// Line name (`foot`, `calf`, `thigh`).
    pub name: String,
    /// Time during which the held command was beyond what the muscle could deliver [s].
    pub saturated_time_s: f64,
    /// `saturated_time_s` as a fraction of the run [-].
    pub saturated_fraction: f64,
    /// Highest actual gauge pressure, at the sampling instants [bar].
    pub max_pressure_bar: f64,
    /// Highest delivered tension, at the sampling instants [N].
    pub max_force_n: f64,
    /// Time during which the line was shorter or longer than the muscle's working range
    /// (`pam.muscle.min_contraction` … `max_contraction`), where the force law is clamped [s].
    pub outside_stroke_s: f64,
    /// Smallest and largest geometric contraction `(l0 − l)/l0` of the line [-].
    pub contraction_range: [f64; 2],
}

/// Discrete events of a run, sampled at every controller instant.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Events {
    /// Bump-stop contacts, per stop.
    pub bump_stops: Vec<ContactStats>,
    /// Muscle saturation and peaks, per muscle (foot, calf, thigh).
    pub pams: Vec<PamStats>,
    /// Tyre lift-offs (force reaching zero).
    pub lift_offs: u64,
    /// Total time with the tyre off the ground, summed over the lift-offs [s] (a duration, not
    /// the instant of a lift-off).
    pub airborne_time_s: f64,
}

/// The static balance a run starts from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumReport {
    /// Solved static line tensions and tyre force [N]: spring preload plus muscle tension.
    pub preloads: Preloads,
    /// Static tension of each muscle (foot, calf, thigh), taken off its line's spring preload
    /// [N] (0 in passive mode).
    pub pam_static_tension_n: [f64; PAMS],
    /// Static tyre compression [m].
    pub tyre_deflection_m: f64,
    /// Remaining generalized force per independent coordinate [N or N·m].
    pub residual: Vec<(String, f64)>,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// Recorded channels.
    pub trajectory: Trajectory,
    /// Integrator work.
    pub stats: Stats,
    /// Events.
    pub events: Events,
    /// The static balance.
    pub equilibrium: EquilibriumReport,
    /// Ride comfort, road holding, working space and energy, from every controller sample
    /// (whatever `record_every`).
    pub metrics: Metrics,
}

/// Largest static tyre compression a model may have [m]: a passenger-car tyre's section height
/// is about 0.1–0.15 m, so a static deflection beyond 0.1 m puts the rim on the road (the paper's
/// model, with the tyre of `docs/model.md`, has 0.025 m).
pub const MAX_STATIC_TYRE_DEFLECTION: f64 = 0.1;

/// Builds the leg of `model` at its static equilibrium.
///
/// A balance that no tyre could carry is refused: a tyre force that is not a compression (the
/// wheel would hang in the air at rest) or a static tyre deflection beyond
/// [`MAX_STATIC_TYRE_DEFLECTION`].
pub fn build_leg(model: &Model) -> Result<(Leg, EquilibriumReport), ModelError> {
    let (leg, balance) = equilibrium_leg(&model.leg, model.variant, model.preload)?;
    let report = report(&leg, &balance, model);
    let (force, k) = (report.preloads.tyre, model.leg.tyre.stiffness);
    if force.is_nan() || force <= 0.0 {
        return Err(ModelError::Invalid {
            key: "leg".into(),
            value: format!("static tyre force {force} N"),
            allowed: "a leg whose static balance presses the tyre on the road (a positive tyre force); check the masses and leg.gravity".into(),
        });
    }
    if report.tyre_deflection_m > MAX_STATIC_TYRE_DEFLECTION {
        return Err(ModelError::Invalid {
            key: "leg.tyre.stiffness".into(),
            value: k.to_string(),
            allowed: format!(
                "a stiffness of at least {:.0} N/m: with {k} N/m the static tyre deflection under {force:.0} N is {:.4} m, more than {MAX_STATIC_TYRE_DEFLECTION} m (a tyre's section height; the rim would be on the road)",
                force / MAX_STATIC_TYRE_DEFLECTION,
                report.tyre_deflection_m
            ),
        });
    }
    Ok((leg.clone(), report))
}

/// The names of the bump stops of the leg of `model` (none if the leg cannot be built).
pub fn stop_names(model: &Model) -> Vec<String> {
    build_leg(model)
        .map(|(leg, _)| leg.system.stops.iter().map(|s| s.name.clone()).collect())
        .unwrap_or_default()
}

fn report(leg: &Leg, b: &Balance, model: &Model) -> EquilibriumReport {
    let names = leg
        .system
        .independent()
        .iter()
        .map(|&k| leg.system.coords[k].name.clone());
    EquilibriumReport {
        preloads: Preloads::from_slice(&b.x),
        pam_static_tension_n: [0.0; PAMS],
        tyre_deflection_m: b.x[3] / model.leg.tyre.stiffness,
        residual: names.zip(b.residual.iter().copied()).collect(),
    }
}

/// Runs `scenario` on `model` in `mode`, with the mode's controller built from the model.
pub fn run_mode(model: &Model, scenario: &Scenario, mode: Mode) -> Result<RunOutput, RunError> {
    let mut controller = mode.controller(model)?;
    run(model, scenario, controller.as_mut())
}

/// Controller samples between two questions of [`run_with_stop`]'s `stop` (0.1 s of simulated
/// time at the paper's 1 ms period).
pub const STOP_CHECK_SAMPLES: u64 = 100;

/// Runs `scenario` on `model` under `controller`.
///
/// An active controller ([`Controller::is_active`]) has its commands realised by the muscles
/// of `model.pam` ([`PamBank`]); a passive one leaves the lines without muscle force.
pub fn run(
    model: &Model,
    scenario: &Scenario,
    controller: &mut dyn Controller,
) -> Result<RunOutput, RunError> {
    run_with_stop(model, scenario, controller, &mut || false)
}

/// As [`run`], asking `stop` every [`STOP_CHECK_SAMPLES`] controller samples whether to end
/// the run early (a user's interrupt, a controller that failed in a host language): `true`
/// ends it with [`RunError::Interrupted`].
pub fn run_with_stop(
    model: &Model,
    scenario: &Scenario,
    controller: &mut dyn Controller,
    stop: &mut dyn FnMut() -> bool,
) -> Result<RunOutput, RunError> {
    model.validate()?;
    scenario.validate(model.control.sample_period)?;
    let road = build_road(model, scenario)?;
    run_on_road_with_stop(model, scenario, road.as_ref(), controller, stop)
}

/// As [`run`], on `road` already built from `scenario.road` (as [`run`] builds it:
/// [`build_road`]), so that runs of one road in several
/// modes can share it. The results are those of [`run`] when `road` is built that way.
pub fn run_on_road(
    model: &Model,
    scenario: &Scenario,
    road: &dyn Road,
    controller: &mut dyn Controller,
) -> Result<RunOutput, RunError> {
    run_on_road_with_stop(model, scenario, road, controller, &mut || false)
}

/// Where a run starts, and when it may end before its duration (a frequency sweep started in
/// its periodic steady state and stopped once it has converged).
pub struct RunStart<'a> {
    /// Offset from rest of the independent coordinates, then of their rates (2 × dof
    /// numbers), or empty: the run starts at rest.
    pub offset: &'a [f64],
    /// Asked after every controller sample with its time [s] and metric sample: `true` ends
    /// the run there, normally, its outputs covering the samples so far.
    pub done: &'a mut dyn FnMut(f64, &Sample) -> bool,
}

/// [`run_on_road`] from `start`.
pub fn run_on_road_from(
    model: &Model,
    scenario: &Scenario,
    road: &dyn Road,
    controller: &mut dyn Controller,
    start: RunStart<'_>,
) -> Result<RunOutput, RunError> {
    run_loop(model, scenario, road, controller, &mut || false, start)
}

/// [`run_on_road`] with the `stop` of [`run_with_stop`].
fn run_on_road_with_stop(
    model: &Model,
    scenario: &Scenario,
    road: &dyn Road,
    controller: &mut dyn Controller,
    stop: &mut dyn FnMut() -> bool,
) -> Result<RunOutput, RunError> {
    let start = RunStart {
        offset: &[],
        done: &mut |_, _| false,
    };
    run_loop(model, scenario, road, controller, stop, start)
}

/// The driver loop of every leg run.
fn run_loop(
    model: &Model,
    scenario: &Scenario,
    road: &dyn Road,
    controller: &mut dyn Controller,
    stop: &mut dyn FnMut() -> bool,
    start: RunStart<'_>,
) -> Result<RunOutput, RunError> {
    let mut setup = Setup::new(model, scenario, controller)?;
    let RunStart { offset, done } = start;
    let mut run = RunState::new(
        &mut setup, model, scenario, road, controller, stop, offset, done,
    )?;
    let stats = run_alone(model.solver, &mut run)?;
    run.finish(stats)
}
