//! Simulation of the kangaroo leg: the model file, the leg as a plant, runs with a sampled
//! controller in every mode (alone, in lanes, or stepped by a co-simulation host), the leg
//! linearised with each mode's controller, and what a run writes.
//!
//! ```
//! use kangaroo_sim::{Model, Scenario, run};
//! let model = Model::default();
//! let scenario = Scenario { duration: 0.1, ..Scenario::default() };
//! let out = run(&model, &scenario, &mut kangaroo_control::Passive).unwrap();
//! assert_eq!(out.trajectory.len(), 101);
//! ```
//!
//! # The model and the scenario
//!
//! A [`Model`] holds every parameter of a run's plant and solver. [`Model::resolve`] merges a
//! model file and `--set key=value` overrides over the embedded paper model ([`PAPER_MODEL`]),
//! checking every key against the default's key tree and its range; values may carry a unit
//! ([`convert`], [`has_unit`]), [`set_notes`] flags plain numbers implausible in their key's
//! unit, and [`key_comments`] and [`key_unit`] read the embedded file's comments. Its sections:
//! [`SolverParams`], [`ControlSettings`], [`PamSettings`], [`FuzzySettings`], [`PidSettings`],
//! [`SkyhookSettings`], [`LqrSettings`]. A [`Scenario`] is what a run drives the model with: the
//! road, the speed, the duration and the recording.
//!
//! # The leg as a plant
//!
//! [`build_leg`] builds the leg of a model at its static balance ([`EquilibriumReport`]), and
//! [`build_road`] the road of a scenario, tabulated where it is costly ([`road_table_step`]).
//! [`PamBank`] fits the three muscles to the leg and realises the controller's commands;
//! [`Plant`] is the leg on its road as a first-order ODE ([`OdeSystem`]) with the energy
//! integrals appended, advanced by an [`Integrator`] ([`Method`]: `rk4` or `dopri5`) within
//! bounds on a run's work ([`planned_rhs`], [`MAX_RHS_PER_RUN`]). [`StartCheck`] says whether a
//! run starts from a stable static equilibrium.
//! [`LegFigure`] places the leg at a recorded instant ([`RecordedPose`]) as a [`Posture`] for
//! drawing: its rods, joints, line ends and body by the model's kinematics, and each
//! [`StopContact`].
//!
//! # Runs
//!
//! [`run`] drives the plant with a [`Controller`](kangaroo_control::Controller) sampled every
//! `control.sample_period` and held between samples, [`run_mode`] with the controller of a
//! [`Mode`]; [`run_with_stop`] lets a caller end a run every [`STOP_CHECK_SAMPLES`] samples,
//! [`run_on_road`] shares one road between runs and [`run_on_road_from`] starts away from rest
//! ([`RunStart`]). A [`RunOutput`] holds the recorded channels ([`Trajectory`], [`COLUMNS`]), the
//! integrator's [`Stats`], the [`Events`], the static balance and the metrics. [`run_lanes`]
//! makes up to [`LANES`] runs of legs of one structure in lockstep, their right-hand sides
//! evaluated as one vector, each bit for bit the run made alone; [`RoadTables`] keeps road
//! tables from one batch to the next. [`CoSim`] is the leg stepped by a host between its
//! communication points, the FMU's plant, its commands driving what [`Actuation`] says; it is
//! cloned, or saved as a [`CoSimState`] and loaded back, to go on from a saved point. An
//! [`Episode`] is the leg a learning agent steps one controller sample at a time on a seeded
//! road, with an action in `[−1, 1]³` and a reward ([`EpisodeSettings`], [`OBSERVATIONS`]).
//! [`run_vehicle`] runs the half car passive, under its centralised regulator with or without
//! wheelbase preview ([`VehicleMode`], [`VehicleRegulator`] on [`VehicleLinear`]), or under a
//! leg's mode at each corner ([`CORNER_MODES`]);
//! [`vehicle_response`] is its bounce and pitch transmissibility
//! ([`VEHICLE_RESPONSE_COLUMNS`]); [`write_vehicle_csv`] ([`VEHICLE_COLUMNS`]) and
//! [`VehicleSummary`] are what `kangaroo simulate` writes of it.
//!
//! # Controller modes and the linearised leg
//!
//! A [`Mode`] is one of passive, the paper's fuzzy controller and PID, the `bias` and
//! `zero-command` baselines, skyhook, groundhook and hybrid damping (their body force shared
//! between the lines by [`body_force_allocation`]), and the linear-quadratic regulator on the
//! full state or on an observer. [`LinearPlant`] is the leg linearised with its muscles,
//! realisation and pressure lag; [`gains`] and [`kalman_gain`] design the LQR modes on it,
//! through the ISO 2631-1 `Wk` filter ([`weighting_filter`]) for a weighted cost; [`mode_law`]
//! gives each mode's controller in linear form ([`LinearLaw`]), and [`ClosedLoop`] the loop's
//! stationary RMS values on a random road ([`RoadNoise`]) and its frequency response.
//!
//! # What a run writes
//!
//! [`Summary`] is `summary.json`, with the [`Provenance`] block of every output that states
//! results. [`write_atomic`] writes a file so that an interrupted run never leaves a truncated
//! one, [`DirLock`] holds an output directory for one process, [`number`] and [`rounded`] give
//! written numbers their 12 significant digits, and [`PlainLines`] prints progress for logs.
//! [`ModelError`] is a model or scenario that cannot be run, [`RunError`] a run that could not
//! finish.
#![warn(missing_docs)]
// Index loops read like the numerical recipes they implement.
#![allow(clippy::needless_range_loop)]

mod error;
mod io;
mod leg;
mod linear;
mod model;
mod modes;
mod results;
mod run;
mod solver;
mod vehicle;

pub use error::{ModelError, RunError, expected};
pub use io::output::{
    DirLock, check_writable, number, round_json, rounded, write_atomic, write_atomic_via_path,
};
pub use io::progress::{PLAIN_LINE_INTERVAL, PlainLines};
pub use io::trajectory::{COLUMNS, Trajectory, column};
pub use kangaroo_analysis::read_text;
pub use leg::assemble::{
    EquilibriumReport, MAX_STATIC_TYRE_DEFLECTION, ROAD_PROBES, ROAD_TABLE_STEP, build_leg,
    build_road, road_table_step, stop_names,
};
pub use leg::pam_bank::PamBank;
pub use leg::plant::{Plant, PlantParts};
pub use leg::posture::{LegFigure, POSTURE_TOLERANCE, Posture, RecordedPose, StopContact};
pub use linear::closed_loop::{ClosedLoop, LinearLaw, RoadNoise};
pub use linear::linearise::{BODY_ACC, DEFLECTION, LinearPlant, Linearisable, OUTPUTS, TYRE_LOAD};
pub use linear::lqr_design::{
    Gains, LqrGain, MEASURED, StateSpace, gains, kalman_gain, lqr_gain, regulator, weighting_filter,
};
pub use linear::mpc_design::{mpc_controller, mpc_problem};
pub use linear::preview_design::{
    preview_design, preview_gains, preview_lqr_controller, sampled_feedback,
};
pub use linear::sampled_design::{SampledDesign, sampled_design};
pub use linear::sampled_loop::{MAX_RESPONSE_SAMPLES, SampledRoad, sampled_rms};
pub use linear::start_check::{RESIDUAL_TOLERANCE, StartCheck};
pub use model::comments::{corner_leg_key, key_comments, key_unit};
pub use model::controller_settings::{AntiWindupKind, FuzzySettings, PidSettings};
pub use model::lqr_settings::{AccWeighting, LqrSettings};
pub use model::model_file::{ControlSettings, Model, half_car_file, nearest, set_notes};
pub use model::mpc_settings::MpcSettings;
pub use model::pam_settings::{PamDynamics, PamLineParams, PamSettings, RealisationKind};
pub use model::paper::PAPER_MODEL;
pub use model::preview_settings::{LqWeights, MAX_PREVIEW_SAMPLES, PreviewSettings};
pub use model::scenario::Scenario;
pub use model::skyhook_settings::{SkyhookSettings, VelocitySource};
pub use model::units::{convert, has_unit};
pub use model::vehicle_settings::{CornerKind, CornerSettings, HALF_CAR_MODEL, VehicleSettings};
pub use modes::allocation::{body_force_allocation, line_leverage};
pub use modes::linear_law::{
    SkyhookGains, lqr_law, mode_law, observer_law, pid_law, skyhook_law, with_weighting,
};
pub use modes::mode::{Mode, ZeroAtRest, fuzzy_controller, pam_command_range, pid_controller};
pub use results::provenance::{InputFile, Provenance};
pub use results::summary::{SolverReport, Summary};
pub use run::actuation::Actuation;
pub use run::cosim::{CoSim, CoSimState};
pub use run::driver::{RunStart, run, run_mode, run_on_road, run_on_road_from, run_with_stop};
pub use run::episode::{
    Episode, EpisodeSettings, MEASUREMENTS, OBSERVATIONS, StepOutcome, measurements,
};
pub use run::lanes::{LANES, LaneRun, RoadTables, run_lanes, run_lanes_with};
pub use run::outcome::{ContactStats, Events, PamStats, RunOutput};
pub use run::run_state::STOP_CHECK_SAMPLES;
pub use solver::integrator::{
    Integrator, Method, OdeSystem, SolverParams, Stats, StepError, fixed_steps,
};
pub use solver::work::planned_rhs;
pub use solver::work_limits::MAX_RHS_PER_RUN;
pub use vehicle::assemble::{VehicleBuild, build_vehicle, build_vehicle_road, wheelbase_lead};
pub use vehicle::cosim::{VehicleCoSim, VehicleCoSimState};
pub use vehicle::output::{
    START_HEIGHT_M, VEHICLE_COLUMNS, VEHICLE_COMFORT_METRIC, VehicleSummary, uneven_start,
    vehicle_start_warning, write_vehicle_csv,
};
pub use vehicle::plant::{MAX_VEHICLE_ACTUATORS, VehiclePlant};
pub use vehicle::probe::Seat;
pub use vehicle::regulator::{
    CORNER_MODES, MAX_PREVIEW_S, PITCH_FACTOR_M_PER_RAD, VehicleLinear, VehicleMode,
    VehicleRegulator, command_ranges, vehicle_regulator,
};
pub use vehicle::response::{
    VEHICLE_RESPONSE_COLUMNS, VehicleResponseRow, vehicle_response, write_vehicle_response_csv,
};
pub use vehicle::run::{
    ACTUATOR_CLIPPED, MAX_VEHICLE_DISPLACEMENT_M, MAX_VEHICLE_PITCH_RAD, MIN_LAG_STEPS,
    VEHICLE_ACTUATOR_METRICS, VehicleRow, VehicleRun, VehicleSampleRow, run_vehicle,
    vehicle_metric_names,
};
