//! `kangaroo compare`: several systems — the leg in each controller mode and the conventional
//! quarter car — on the same road, run in parallel on the reproduction's job runner (the leg's
//! runs in blocks in lanes), with their metrics side by side and their time histories kept for
//! overlaid plots.

use crate::baseline::{Baseline, quarter_car_system, tune};
use crate::engine::run_all;
use crate::error::ReportError;
use crate::leg_run::trace_of;
use crate::quarter_car_run::{Sampling, quarter_car_run};
use crate::trace::Trace;
use kangaroo_mechanics::modes;
use kangaroo_road::{RoadKind, RoadSpec};
use kangaroo_sim::lanes::RoadTables;
use kangaroo_sim::run::{build_leg, road_table_step};
use kangaroo_sim::{Mode, Model, Scenario};
use kangaroo_study::batch::{BlockRun, Cancel, block_size, run_block};
use std::time::Instant;

/// Most rows kept per time history (the metrics always see every sample).
pub const MAX_TRACE_ROWS: usize = 20_000;

/// One compared system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum System {
    /// The kangaroo leg under a controller mode.
    Leg(Mode),
    /// The conventional quarter car tuned to the leg's first mode (`crate::baseline`).
    QuarterCar,
}

impl System {
    /// Every system: the leg in every mode the project has, then the quarter car.
    pub fn all() -> Vec<System> {
        let mut v: Vec<System> = Mode::EVERY.iter().map(|&m| System::Leg(m)).collect();
        v.push(System::QuarterCar);
        v
    }

    /// Its name on the command line and in the files.
    pub fn name(self) -> &'static str {
        match self {
            System::Leg(m) => m.name(),
            System::QuarterCar => "quarter-car",
        }
    }

    /// Parses a comma-separated list of system names (no repeats).
    pub fn parse_list(list: &str) -> Result<Vec<System>, ReportError> {
        let names: Vec<&str> = System::all().iter().map(|s| s.name()).collect();
        let bad = |why: &str| ReportError::Input {
            flag: "--systems".into(),
            value: list.into(),
            allowed: format!("{why}: a comma-separated list of {}", names.join(", ")),
        };
        let mut out = Vec::new();
        for item in list.split(',').map(str::trim) {
            let s = System::all()
                .into_iter()
                .find(|s| s.name().eq_ignore_ascii_case(item))
                .ok_or_else(|| {
                    let hint = names
                        .iter()
                        .min_by_key(|n| kangaroo_road::edit_distance(&item.to_ascii_lowercase(), n))
                        .filter(|n| {
                            kangaroo_road::edit_distance(&item.to_ascii_lowercase(), n) <= 2
                        })
                        .map(|n| format!(" (did you mean `{n}`?)"))
                        .unwrap_or_default();
                    bad(&format!("`{item}` is not a system{hint}"))
                })?;
            if out.contains(&s) {
                return Err(bad(&format!("`{item}` is given twice")));
            }
            out.push(s);
        }
        Ok(out)
    }
}

/// What to compare.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareConfig {
    /// The road, the same for every system.
    pub road: RoadSpec,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Simulated time [s].
    pub duration_s: f64,
    /// The systems, the first being the reference of the ratios.
    pub systems: Vec<System>,
    /// Worker threads (`None` or 0: one per core).
    pub threads: Option<usize>,
    /// Set it to end the comparison early ([`ReportError::Interrupted`]).
    pub cancel: Cancel,
}

impl CompareConfig {
    /// The road with its random seed replaced by `seed` (random roads only).
    pub fn with_seed(mut road: RoadSpec, seed: u64) -> RoadSpec {
        if let RoadKind::Iso8608(iso) = &mut road.kind {
            iso.seed = seed;
        }
        road
    }
}

/// The systems' runs.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// What was compared.
    pub config: CompareConfig,
    /// One run per system, in the order of `config.systems`.
    pub runs: Vec<(System, Trace)>,
    /// The quarter car, when it is one of the systems.
    pub baseline: Option<Baseline>,
    /// Wall time [s].
    pub wall_time_s: f64,
}

/// Runs every system of `config` on its road with `model`, in parallel.
pub fn compare(model: &Model, config: &CompareConfig) -> Result<Comparison, ReportError> {
    let start = Instant::now();
    model.validate()?;
    ReportError::require_systems(&config.systems)?;
    let ts = model.control.sample_period;
    let samples = (config.duration_s / ts).round() as usize;
    let record_every = samples.div_ceil(MAX_TRACE_ROWS).max(1);
    let scenario = Scenario {
        road: config.road.clone(),
        speed_kmh: config.speed_kmh,
        duration: config.duration_s,
        record_every,
    };
    scenario.validate(ts)?;
    let baseline = if config.systems.contains(&System::QuarterCar) {
        let (leg, _) = build_leg(model)?;
        let lin = modes(&leg.system).map_err(|source| ReportError::Mechanics {
            what: "leg modes".into(),
            source,
        })?;
        Some(tune(model, &lin)?)
    } else {
        None
    };
    let label = format!("compare {}", config.road);
    // The leg's runs in blocks, each block in lanes on one road table (bit for bit the runs
    // made alone: `kangaroo_study::batch::run_block`); blocks shrink so that no thread is left
    // idle; the quarter car alone.
    let legs: Vec<usize> = (0..config.systems.len())
        .filter(|&i| matches!(config.systems[i], System::Leg(_)))
        .collect();
    let block = block_size(legs.len(), config.threads.unwrap_or(0));
    let mut jobs: Vec<Vec<usize>> = legs.chunks(block).map(<[usize]>::to_vec).collect();
    jobs.extend(
        (0..config.systems.len())
            .filter(|i| !legs.contains(i))
            .map(|i| vec![i]),
    );
    let tables = RoadTables::default();
    let work = |j: usize| -> Result<(Vec<Trace>, f64), ReportError> {
        let t0 = Instant::now();
        let of = &jobs[j];
        let mode = |i: usize| match config.systems[i] {
            System::Leg(mode) => Some(mode),
            System::QuarterCar => None,
        };
        if mode(of[0]).is_some() {
            let runs: Vec<BlockRun<'_>> = of
                .iter()
                .filter_map(|&i| mode(i))
                .map(|mode| BlockRun {
                    model,
                    scenario: &scenario,
                    mode,
                })
                .collect();
            let traces = run_block(&runs, Some(&tables))
                .into_iter()
                .zip(&runs)
                .map(|(out, r)| {
                    out.map(|o| trace_of(&o)).map_err(|e| ReportError::Run {
                        case: format!("{label}, {} mode", r.mode.name()),
                        source: e.into(),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?;
            return Ok((traces, t0.elapsed().as_secs_f64()));
        }
        let trace = match &baseline {
            Some(b) => {
                let qc = quarter_car_system(&b.params)?;
                let road = config.road.build_tabulated(
                    config.speed_kmh / 3.6,
                    config.duration_s,
                    road_table_step(&model.solver, ts),
                )?;
                let sampling = Sampling {
                    period_s: ts,
                    record_every,
                    solver: model.solver,
                };
                quarter_car_run(&qc, road.as_ref(), config.duration_s, &sampling, &label)?
            }
            None => {
                return Err(ReportError::Baseline(
                    "the quarter car was not tuned".into(),
                ));
            }
        };
        Ok((vec![trace], t0.elapsed().as_secs_f64()))
    };
    // The leg costs about ten times the quarter car per simulated second, a block of runs in
    // lanes about one run per lane pair.
    let cost = |j: usize| match config.systems[jobs[j][0]] {
        System::Leg(_) => jobs[j].len().div_ceil(2) as f64,
        System::QuarterCar => 0.1,
    };
    let done = run_all(
        jobs.len(),
        cost,
        work,
        config.threads,
        false,
        &config.cancel,
    )?;
    // Back in the order of `config.systems`.
    let mut traces: Vec<Option<Trace>> = vec![None; config.systems.len()];
    for (of, (t, _)) in jobs.iter().zip(done) {
        for (&i, t) in of.iter().zip(t) {
            traces[i] = Some(t);
        }
    }
    Ok(Comparison {
        config: config.clone(),
        runs: config
            .systems
            .iter()
            .copied()
            .zip(
                traces
                    .into_iter()
                    .map(|t| t.expect("every system has a run")),
            )
            .collect(),
        baseline,
        wall_time_s: start.elapsed().as_secs_f64(),
    })
}
