//! A whole reproduction: every case of section 5 on the leg in its three modes and on the
//! baseline quarter car, the swept and exact frequency responses, and the tables built from them.

use crate::animated_case::{AnimatedCase, animated_case};
use crate::baseline::Baseline;
use crate::cases::Case;
use crate::config::ReproduceConfig;
use crate::control_study::{ControlRow, ControlStudyConfig, control_study};
use crate::error::ExperimentError;
use crate::frequency_response::FrequencyResponse;
use crate::job_cache::{CacheDir, JobCache};
use crate::leg_run::reproduction_model;
use crate::linear_prediction::{LinearPrediction, linear_predictions};
use crate::pneumatics_study::{PneumaticsStudy, pneumatics_study};
use crate::reach_config::ReachConfig;
use crate::reachability::{Reachability, reachability};
use crate::reproduction_jobs::{Jobs, Runs};
use crate::table6::{Table6Out, table6};
use crate::table7::{Table7Row, table7};
use crate::trace::Trace;
use kangaroo_sim::Model;
use std::time::Instant;

/// Everything a reproduction computed.
#[derive(Debug, Clone)]
pub struct Reproduction {
    /// The configuration.
    pub config: ReproduceConfig,
    /// The model as integrated (the configured solver in place of its own).
    pub model: Model,
    /// The time-domain cases.
    pub cases: Vec<Case>,
    /// Leg runs: `[case][run][mode]`, modes in the case's `modes` order.
    pub leg: Vec<Vec<Vec<Trace>>>,
    /// Baseline runs: `[case][run]`.
    pub baseline_runs: Vec<Vec<Trace>>,
    /// The tuned baseline quarter car.
    pub baseline: Baseline,
    /// The pothole run the report animates, recorded whole (`None` without one).
    pub animated: Option<AnimatedCase>,
    /// Table 6, ours beside the paper's.
    pub table6: Vec<Table6Out>,
    /// Table 7 rows: the leg's (case × mode), then the baseline's (case, passive).
    pub table7: Vec<Table7Row>,
    /// The linearised passive leg on each random case's road spectrum.
    pub linear: Vec<LinearPrediction>,
    /// Fig. 13: swept and exact frequency responses.
    pub response: FrequencyResponse,
    /// "What control can do on this leg": every mode on class C and D at 60 and 90 km/h
    /// (empty when `config.control_seeds` is 0).
    pub control: Vec<ControlRow>,
    /// "What the valves and the air cost": the control study on valve-fed muscles and the
    /// comfort per watt (`None` when `config.control_seeds` is 0).
    pub pneumatics: Option<PneumaticsStudy>,
    /// "Can the paper's values be reached?": the sample of the paper's unknowns (`None` when
    /// `config.reach_points` is 0).
    pub reach: Option<Reachability>,
    /// Wall time of the simulations and tables [s] (files are written afterwards).
    pub wall_time_s: f64,
    /// Simulation jobs, run or reused.
    pub jobs: usize,
    /// Jobs whose results were reused from the cache of an interrupted run.
    pub resumed: usize,
    /// Jobs whose kept results were corrupt (they failed their checksum) and were run again.
    pub recomputed: usize,
    /// Seconds of computation per group of jobs, summed over threads (not deterministic: never
    /// written to a CSV).
    pub timing: Vec<(String, f64)>,
    /// Where the reproduction came from (set by the caller: the command line and the build
    /// commit are the binary's), written to `run.json` and the report.
    pub provenance: Option<kangaroo_sim::Provenance>,
}

/// Runs the reproduction of `model` with `config`.
pub fn reproduce(model: &Model, config: &ReproduceConfig) -> Result<Reproduction, ExperimentError> {
    reproduce_cached(model, config, None)
}

/// As [`reproduce`], keeping each job's result in `cache` as soon as it finishes and, when
/// resuming, reusing those of an interrupted run with the same model and configuration: the
/// reproduction is the same, bit for bit, as an uninterrupted one.
pub fn reproduce_cached(
    model: &Model,
    config: &ReproduceConfig,
    cache: Option<&CacheDir>,
) -> Result<Reproduction, ExperimentError> {
    let start = Instant::now();
    config.validate()?;
    let model = reproduction_model(model, config);
    model.validate()?;
    let cache = cache
        .map(|c| JobCache::open(c, &model, config))
        .transpose()?;
    let jobs = Jobs::new(&model, config)?;
    let done = jobs.run(cache.as_ref(), config)?;
    let runs = jobs.collate(done.results);
    let tables = tables(&model, config, &jobs, &runs)?;
    let mut timing = runs.timing;
    let (control, pneumatics, reach) = studies(&model, config, &mut timing)?;
    let animated = animated_case(&model, &jobs.cases)?;
    let jobs_run = jobs.len();
    let Jobs {
        cases, baseline, ..
    } = jobs;
    Ok(Reproduction {
        config: config.clone(),
        model,
        cases,
        leg: runs.leg,
        baseline_runs: runs.baseline_runs,
        baseline,
        animated,
        table6: tables.table6,
        table7: tables.table7,
        linear: tables.linear,
        response: runs.response,
        control,
        pneumatics,
        reach,
        wall_time_s: start.elapsed().as_secs_f64(),
        jobs: jobs_run,
        resumed: done.resumed,
        recomputed: done.recomputed,
        timing,
        provenance: None,
    })
}

/// The tables built from the runs.
struct Tables {
    table6: Vec<Table6Out>,
    table7: Vec<Table7Row>,
    linear: Vec<LinearPrediction>,
}

/// Table 6 (of the roads alone), Table 7 and the linear predictions from `runs` of `jobs`.
fn tables(
    model: &Model,
    config: &ReproduceConfig,
    jobs: &Jobs<'_>,
    runs: &Runs,
) -> Result<Tables, ExperimentError> {
    let table6 = table6(config)?;
    let s = &model.leg.stops;
    let limits = [s.theta1, s.theta2, s.theta3].map(|t| [t.min_deg, t.max_deg]);
    let table7 = table7(&jobs.cases, &runs.leg, &runs.baseline_runs, &limits)?;
    let linear = linear_predictions(&jobs.cases, jobs.leg_exact());
    Ok(Tables {
        table6,
        table7,
        linear,
    })
}

/// The studies a reproduction makes.
type Studies = (
    Vec<ControlRow>,
    Option<PneumaticsStudy>,
    Option<Reachability>,
);

/// The control study, the pneumatics study and the reachability sample, each left out when
/// configured so, their seconds added to `timing`.
fn studies(
    model: &Model,
    config: &ReproduceConfig,
    timing: &mut Vec<(String, f64)>,
) -> Result<Studies, ExperimentError> {
    // Not kept for --resume: the study's runs record nothing and take seconds.
    let control_start = Instant::now();
    let control = if config.control_seeds == 0 {
        Vec::new()
    } else {
        control_study(model, &control_config(config))?
    };
    timing.push((
        "control study".into(),
        control_start.elapsed().as_secs_f64(),
    ));
    let pneumatics_start = Instant::now();
    let pneumatics = if config.control_seeds == 0 {
        None
    } else {
        Some(pneumatics_study(model, &control_config(config))?)
    };
    timing.push((
        "pneumatics study".into(),
        pneumatics_start.elapsed().as_secs_f64(),
    ));
    // Not kept for --resume either: nothing is recorded, and the sample is redrawn the same.
    let reach_start = Instant::now();
    let reach = if config.reach_points == 0 {
        None
    } else {
        Some(reachability(model, &reach_config(config))?)
    };
    timing.push((
        "reachability sample".into(),
        reach_start.elapsed().as_secs_f64(),
    ));
    Ok((control, pneumatics, reach))
}

/// The control study's settings within a reproduction: the reproduction's first band reading.
pub fn control_config(config: &ReproduceConfig) -> ControlStudyConfig {
    ControlStudyConfig {
        seeds: config.control_seeds,
        duration_s: config.control_duration_s,
        band: config.bands[0].name().into(),
        threads: config.threads.unwrap_or(0),
    }
}

/// The reachability study's settings within a reproduction: its records and first seed.
pub fn reach_config(config: &ReproduceConfig) -> ReachConfig {
    ReachConfig {
        points: config.reach_points,
        first_seed: config.seed,
        event_record_s: config.event_duration_s,
        random_record_s: config.random_duration_s,
        threads: config.threads.unwrap_or(0),
    }
}
