//! Studies of many runs: ensembles over seeded random roads, tunings and sensitivity studies
//! over model and road keys, all on one job pool, every result independent of the number of
//! threads. The `kangaroo ensemble`, `tune` and `sensitivity` commands are thin layers over this
//! crate, and `compare` and the reproduction run on its pool.
//!
//! # Ensembles (`kangaroo ensemble`)
//!
//! N seeded random roads × controller modes × an optional grid of model parameters
//! ([`PlanArgs`], checked into a [`Plan`]: its [`RunSpec`]s, [`GridAxis`] and [`GridPoint`]s),
//! run in parallel by [`run_study`] (or [`resume_study`] after an interruption), one summary row
//! per run streamed to [`RUNS_CSV`] in run order, and the distribution of each metric ([`Stats`]:
//! mean, std, percentiles) per mode and grid point ([`DISTRIBUTION_FILES`]). A study can be
//! split into [`Shard`]s (`run index % n == i`) that run anywhere and [`merge`] into exactly the
//! files one unsharded study writes. [`RunsFile`] reads `runs.csv` back; [`blocks_of_runs`] and
//! [`summary_text`] make the console table over the seeds, with paired ratios, which `compare`
//! shares.
//!
//! ```
//! use kangaroo_study::{Plan, PlanArgs, run_study, Quiet};
//! let args = PlanArgs {
//!     count: 2,
//!     modes: "passive".into(),
//!     duration: 0.05,
//!     ..PlanArgs::default()
//! };
//! let plan = Plan::new(&args, None, &[]).unwrap();
//! let dir = std::env::temp_dir().join(format!("kangaroo-study-doc-{}", std::process::id()));
//! let done = run_study(&plan, &dir, 1, &Quiet).unwrap();
//! assert_eq!(done.runs, 2);
//! assert!(dir.join("runs.csv").exists() && dir.join("distribution.json").exists());
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```
//!
//! # Design studies
//!
//! A [`ParamSpace`] of model keys (`--param KEY=LO..HI[:log]` or `KEY=a,b,c`), its points run
//! on every road seed ([`parse_seeds`]) in every mode by [`Batch`]; no study may exceed
//! [`MAX_RUNS`] runs or [`MAX_RHS`] right-hand sides.
//!
//! - Tuning (`kangaroo tune`): [`TuneArgs`] checked into a [`TunePlan`], the objective and
//!   [`Constraint`]s minimised by Nelder–Mead within a budget ([`SearchOptions`]) in [`tune`],
//!   its [`Tuned`] result on training and held-out seeds; [`pareto`] traces the trade-off front
//!   of one tuning per bound of a swept constraint.
//! - Sensitivity (`kangaroo sensitivity`): [`SensitivityArgs`] checked into a
//!   [`SensitivityPlan`], Morris screening ([`MorrisDesign`]) or Sobol' indices on the scrambled
//!   Sobol' sequence ([`SobolDesign`], [`sobol_sequence`]), run and resumed by
//!   [`run_sensitivity`].
//!
//! # The job pool
//!
//! [`run_ordered`] and [`run_collect`] start independent jobs in a chosen order on
//! [`thread_count`] threads and hand their results back in job order; a [`Cancel`] token ends a
//! batch between jobs. [`run_block`] runs one job's runs in lanes.
//!
//! # Errors and progress
//!
//! A [`StudyError`] says whether the user's input caused it ([`StudyError::is_input`]);
//! [`check_failures`] is the one rule on a study's failed runs. [`Progress`] observes a study:
//! a [`Bar`], or [`Quiet`].
#![warn(missing_docs)]

mod batch;
mod distribution;
mod error;
mod evaluate;
mod measure;
mod merge;
mod metrics;
mod morris;
mod nelder_mead;
mod objective;
mod param_space;
mod pareto;
mod plan;
mod progress;
mod resume;
mod runner;
mod seeds;
mod sensitivity;
mod sensitivity_files;
mod sensitivity_space;
mod shard;
mod sobol;
mod start;
mod study_size;
mod summary;
mod table;
mod tune;
mod tune_args;

pub use batch::{
    BlockRun, Cancel, PoolError, RunFailure, block_size, run_block, run_block_from, run_collect,
    run_ordered, thread_count,
};
pub use distribution::{
    BoxStats, DISTRIBUTION_CSV, DISTRIBUTION_FILES, DISTRIBUTION_JSON, DISTRIBUTION_PLOTS,
    DISTRIBUTION_PNG, DISTRIBUTION_SVG, Stats, quantile,
};
pub use error::{StudyError, check_failures};
pub use evaluate::{Batch, Evaluated, MUSCLE_SATURATED};
pub use measure::{Measured, VEHICLE_COMFORT_METRIC, measure_block};
pub use merge::{Merged, merge};
pub use metrics::{RunMetrics, is_text_metric, metric_columns, model_metric_columns};
pub use morris::{MorrisDesign, MorrisIndex};
pub use nelder_mead::SearchOptions;
pub use objective::{Bound, Constraint, Sense, metric_name, metric_names, model_metric_names};
pub use param_space::{Axis, Param, ParamSpace};
pub use pareto::{FrontPoint, pareto, parse_sweep};
pub use plan::{GridAxis, GridPoint, Plan, PlanArgs, RunSpec};
pub use progress::{Bar, Progress, Quiet};
pub use runner::{StudyDone, resume_study, run_study};
pub use seeds::{MAX_SEED_RANGE, parse_seeds};
pub use sensitivity::{Design, Indices, PointResult, SensitivityArgs, SensitivityPlan};
pub use sensitivity_files::{
    INDICES_CSV, INDICES_JSON, SAMPLES_CSV, SENSITIVITY_PLAN_JSON, SensitivityDone, Span,
    run_sensitivity, spans,
};
pub use shard::Shard;
pub use sobol::{
    SOBOL_MAX_BASE_SAMPLES, SobolDesign, SobolEstimate, SobolIndex, SobolIndices, sobol_sequence,
};
pub use start::{require_stable_start, uneven_start_warning};
pub use study_size::{MAX_RHS, MAX_RUNS};
pub use summary::{
    COMPACT_METRICS, GroupValues, MetricBlock, SummaryRow, VEHICLE_COMPACT_METRICS, blocks_of_runs,
    paired_ratio, ratio_note, run_metrics, select_metrics, short_number, summary_text,
    values_of_runs,
};
pub use table::{PLAN_JSON, RUNS_CSV, RunGroup, RunsFile, TIMING_CSV};
pub use tune::{
    Evaluation, FAILED_COST, SHOWN_METRICS, TuneRow, TuneSpec, Tuned, VEHICLE_SHOWN_METRICS,
    shown_metrics, start_outside, start_point, tune,
};
pub use tune_args::{TuneArgs, TunePlan};
