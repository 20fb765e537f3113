//! The experiments of the kangaroo leg, computed: `kangaroo reproduce` (every table and figure
//! of the paper's section 5 with the project's model, beside the paper's values, and a
//! conventional quarter-car baseline), `kangaroo compare`, `kangaroo response` and the LQR
//! frontier of `kangaroo frontier`. Their results are data; `kangaroo-report` renders them
//! (files, tables, figures, the report), and nothing here draws.
//!
//! ```no_run
//! use kangaroo_experiments::{ReproduceConfig, reproduce};
//! let model = kangaroo_sim::Model::default();
//! let rep = reproduce(&model, &ReproduceConfig::quick()).unwrap();
//! assert_eq!(rep.leg.len(), rep.cases.len());
//! ```
//!
//! # The reproduction
//!
//! [`reproduce`] ([`reproduce_cached`]: resumable, its finished simulations kept in a
//! [`CacheDir`]) runs the time-domain cases of section 5 ([`cases`], settings in
//! [`ReproduceConfig`]) on the leg in its three modes ([`leg_run`]) and on the quarter car tuned
//! to the leg's first mode ([`tune`], [`quarter_car_run`]), and sweeps the frequency responses of
//! Fig. 13 ([`SweepEngine`]: the paper's procedure, [`SweepRun`], or from the periodic steady
//! state; settings in [`SweepConfig`]) beside the exact linearised ones ([`LinearResponse`],
//! [`FrequencyResponse`]). From the runs come Tables 6 and 7 beside the paper's values
//! ([`table6`], [`table7`]; the paper's own in [`paper_table7`]), the linearised leg on each
//! road's spectrum ([`linear_predictions`]) and the paper's statements about its figures against
//! ours ([`claims`]), and the pothole run its report animates, recorded whole
//! ([`animated_case`]). Three studies run beside it: what control can do on this leg
//! ([`control_study`]), what it does on valve-fed muscles and what each watt of compressor
//! power buys ([`pneumatics_study`]), and whether the paper's values can be reached within its
//! unknowns ([`reachability`], each Table 7 cell's band and verdict by [`cells`]).
//!
//! # Compare, response, frontier
//!
//! [`compare`] runs several [`System`]s (the leg in any mode, the quarter car) on one road, on
//! every seed of a random road; [`response`] sweeps any systems ([`ResponseRequest`] checks what
//! a user asks for); [`frontier`] is the LQR frontier of comfort against road holding on the
//! linearised leg for a road's noise ([`road_noise`]), every mode's point beside it.
//!
//! # One scheduler
//!
//! Every batch (the reproduction's simulations, a comparison's runs, a sweep's frequencies) is
//! planned as runs grouped into blocks that run together in lanes, each bit for bit the run
//! made alone; the blocks run on the study layer's job pool, heaviest first, each run's result
//! kept as soon as its block is done (`--resume`) and the results collated back in run order:
//! they never depend on the thread count. [`ExperimentError`] says what failed, and
//! [`ExperimentError::is_input`] whether the input is to blame.
#![warn(missing_docs)]

mod animated_case;
mod baseline;
mod cases;
mod claims;
mod compare;
mod config;
mod control_study;
mod error;
mod exact;
mod frequency_response;
mod frontier;
mod job_cache;
mod job_pool;
mod leg_run;
mod linear_prediction;
mod paper;
mod pneumatics_study;
mod preview_sweep;
mod quarter_car_run;
mod reach_config;
mod reach_unknowns;
mod reachability;
mod reachability_table;
mod reproduction;
mod reproduction_jobs;
mod response_sweep;
mod scheduler;
mod steady_state;
mod sweep;
mod sweep_config;
mod sweep_engine;
mod system;
mod table6;
mod table7;
mod trace;
mod vehicle_study;

pub use animated_case::{ANIMATED_MODE, ANIMATED_RUN, AnimatedCase, animated_case};
pub use baseline::{Baseline, ModeMatch, quarter_car_system, tune, tune_to_leg};
pub use cases::{Case, cases};
pub use claims::{ClaimCheck, claims};
pub use compare::{CompareConfig, Comparison, compare};
pub use config::ReproduceConfig;
pub use control_study::{
    BODY_ACC_RMS, CONTROL_CASES, CONTROL_FIRST_SEED, CONTROL_METRICS, ControlRow,
    ControlStudyConfig, PREVIEW_DISTANCES, PREVIEW_MODES, TUNED, WK_RMS, control_study,
    tuned_models,
};
pub use error::ExperimentError;
pub use exact::{LinearResponse, Transmissibility};
pub use frequency_response::FrequencyResponse;
pub use frontier::{
    Frontier, FrontierPoint, FrontierPreview, SystemPoint, frontier, frontier_with_preview,
    road_noise,
};
pub use job_cache::CacheDir;
pub use leg_run::{leg_run, reproduction_model};
pub use linear_prediction::{LinearPrediction, linear_predictions};
pub use paper::{PaperClaim, PaperTable7Row, paper_table7};
pub use pneumatics_study::{
    BudgetRow, LQR_FORCE_WEIGHT_SCALES, PID_GAIN_SCALES, PneumaticsStudy, WATT_BUDGETS, WATT_CASE,
    WATT_METRICS, WATT_POWER, WattPoint, best_within, budget_delivery_lps, pneumatics_study,
    valve_model,
};
pub use preview_sweep::{PreviewSweep, PreviewSweepRow, TYRE_LOAD_BOUND, preview_sweep};
pub use quarter_car_run::{Sampling, quarter_car_run};
pub use reach_config::ReachConfig;
pub use reach_unknowns::{Scope, Unknown, random_road_spec};
pub use reachability::{ReachCase, ReachPoint, Reachability, STATS, reachability};
pub use reachability_table::{Calibration, Cell, Mover, STAT_NAMES, Verdict, calibration, cells};
pub use reproduction::{Reproduction, control_config, reach_config, reproduce, reproduce_cached};
pub use response_sweep::{
    Frequencies, Response, ResponseConfig, ResponseRequest, SystemResponse, log_spaced, response,
};
pub use sweep::{SweepPoint, SweepRun, slowest_time_constant};
pub use sweep_config::{FrequencyGrid, SweepConfig, SweepMethod};
pub use sweep_engine::{SweepEngine, SweptModel};
pub use system::System;
pub use table6::{Table6Out, table6, table6_options};
pub use table7::{BASELINE, LEG, Table7Row, table7};
pub use trace::{JOINTS, Trace, joint_changes};
pub use vehicle_study::{
    CORNER_VARIANTS, ModeRow, PreviewCost, QUARTER_METRICS, SYSTEMS, System as VehicleSystem,
    SystemResult, VariantVerdict, VehicleStudy, VehicleStudyConfig, corners_label,
    matched_conventional, variant_label, vehicle_study, verdict, with_corner_variant,
};
