//! Running a study: the shard's runs in parallel on a pool of `threads`, taken in order from
//! one queue in blocks of [`LANES`] roads in every mode (run in lanes, `kangaroo_sim::lanes`),
//! their rows written in run order and flushed as each block completes, so memory stays flat
//! however many runs there are, a finished run is on disk within about one block's time, and an interrupted study leaves only complete files under their final names (the
//! streamed tables are `.partial` until the last run), from which it can resume. The output
//! directory is locked ([`DirLock`]) for the study's lifetime.

use crate::batch::{self, BlockRun, RunFailure};
use crate::distribution;
use crate::error::StudyError;
use crate::measure::measure_block;
use crate::metrics::RunMetrics;
use crate::plan::{Plan, RunSpec};
use crate::progress::Progress;
use crate::resume::{self, Tables};
use crate::table::{self, RUNS_CSV, Status, TIMING_CSV};
use kangaroo_sim::DirLock;
use kangaroo_sim::LANES;
use std::fs;
use std::io::Write;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a study did.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyDone {
    /// Runs in `runs.csv` (this shard's), resumed ones included.
    pub runs: u64,
    /// Runs kept from an interrupted study rather than run again.
    pub resumed: u64,
    /// Runs that did not complete (empty metrics in `runs.csv`).
    pub failed: u64,
    /// When some runs failed: how many, and the first failure ([`crate::check_failures`]).
    pub failures: Option<String>,
    /// Wall time of the whole study [s].
    pub wall_time_s: f64,
    /// Right-hand-side evaluations over all runs.
    pub rhs_evaluations: u64,
    /// The output directory.
    pub dir: PathBuf,
}

/// The outcome of one run.
struct Outcome {
    status: Status,
    metrics: Option<RunMetrics>,
    /// Why the run failed, if it did.
    failure: Option<String>,
    wall_time_s: f64,
    rhs_evaluations: u64,
}

/// Runs `plan` (its shard) on `threads` threads (0: one per core), writing `plan.json`,
/// `runs.csv`, `timing.csv` and the distributions into `dir`, and removing the outputs of any
/// earlier study there. A study none of whose runs succeeded writes its files and is
/// [`StudyError::NoneSucceeded`]; one with some failed runs says so in
/// [`StudyDone::failures`].
pub fn run_study(
    plan: &Plan,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
) -> Result<StudyDone, StudyError> {
    run(plan, dir, threads, progress, false)
}

/// As [`run_study`], but keeps the complete rows that an interrupted run of the same plan left
/// in `dir` and runs only the rest: the files are the same bytes as those of an uninterrupted
/// study (`timing.csv` aside, which holds wall times). A directory without a study is run
/// from the start; one holding another study (another `plan.json`) is an input error.
pub fn resume_study(
    plan: &Plan,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
) -> Result<StudyDone, StudyError> {
    run(plan, dir, threads, progress, true)
}

fn run(
    plan: &Plan,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
    resume: bool,
) -> Result<StudyDone, StudyError> {
    let start = Instant::now();
    fs::create_dir_all(dir).map_err(StudyError::writing(dir))?;
    let _lock = DirLock::acquire(dir).map_err(|e| StudyError::input("--out", dir.display(), e))?;
    let Tables {
        runs: (runs_tmp, mut runs_w),
        timing: (timing_tmp, mut timing_w),
        kept,
    } = resume::open(plan, dir, resume)?;
    let mut done = StudyDone {
        runs: kept.rows,
        resumed: kept.rows,
        failed: kept.failed,
        failures: None,
        wall_time_s: 0.0,
        rhs_evaluations: kept.rhs_evaluations,
        dir: dir.to_path_buf(),
    };
    for _ in 0..kept.rows {
        progress.run_done();
    }
    // Runs start in order and their outcomes come back in order, each row written and
    // flushed as soon as it and every run before it are done: a finished run reaches the disk
    // within about one run's time, and the reorder buffer holds about one outcome per worker.
    // A job is a block of LANES consecutive roads in every mode, run in lanes; a half car,
    // which runs no lanes, one road in every mode, so that short studies use every thread.
    let spec_of = |k: usize| plan.shard_run(kept.rows + k as u64);
    let remaining = (plan.shard_runs() - kept.rows) as usize;
    let half_car = plan.points.iter().any(|p| p.model.vehicle.is_some());
    let block = if half_car { 1 } else { LANES } * plan.modes.len();
    let runs_of = |j: usize| j * block..((j + 1) * block).min(remaining);
    let mut written: Result<(), StudyError> = Ok(());
    // The first failure in run order; one among the kept rows is known only by its status.
    let mut first_failure = (kept.failed > 0).then(|| {
        format!(
            "a run kept from the interrupted study (its status is in {})",
            RUNS_CSV
        )
    });
    let mut cancelled = false;
    batch::run_ordered(
        remaining.div_ceil(block),
        None,
        threads,
        |j| execute(plan, &runs_of(j).map(spec_of).collect::<Vec<_>>()),
        |j, outcomes| {
            for (k, o) in runs_of(j).zip(outcomes) {
                let spec = &spec_of(k);
                progress.run_done();
                let row = table::runs_row(plan, spec, o.status, o.metrics.as_ref());
                written = writeln!(runs_w, "{row}")
                    .and_then(|()| runs_w.flush())
                    .map_err(StudyError::writing(&runs_tmp))
                    .and_then(|()| {
                        writeln!(
                            timing_w,
                            "{},{},{}",
                            spec.index,
                            kangaroo_sim::number(o.wall_time_s),
                            o.rhs_evaluations
                        )
                        .and_then(|()| timing_w.flush())
                        .map_err(StudyError::writing(&timing_tmp))
                    });
                done.runs += 1;
                done.failed += u64::from(o.status != Status::Ok);
                if first_failure.is_none()
                    && let Some(why) = &o.failure
                {
                    first_failure = Some(format!(
                        "run {} (seed {}, {}): {why}",
                        spec.index,
                        spec.seed,
                        spec.mode.name()
                    ));
                }
                done.rhs_evaluations += o.rhs_evaluations;
                // On a write error hand out no more work: the runs in flight are dropped.
                if written.is_err() {
                    return ControlFlow::Break(());
                }
            }
            // On a request to stop hand out no more work either.
            cancelled = progress.cancelled();
            if cancelled {
                return ControlFlow::Break(());
            }
            ControlFlow::Continue(())
        },
    )
    .map_err(|e| StudyError::input("--threads", threads, e))?;
    written?;
    if cancelled && done.runs < plan.shard_runs() {
        // The streamed tables stay `.partial`, the state a resume starts from.
        return Err(StudyError::Interrupted {
            runs: done.runs,
            dir: dir.to_path_buf(),
        });
    }
    progress.finish();
    for (w, tmp) in [(runs_w, &runs_tmp), (timing_w, &timing_tmp)] {
        w.into_inner()
            .map_err(|e| StudyError::writing(tmp)(e.into_error()))?
            .sync_all()
            .map_err(StudyError::writing(tmp))?;
    }
    fs::rename(&runs_tmp, dir.join(RUNS_CSV)).map_err(StudyError::writing(&runs_tmp))?;
    fs::rename(&timing_tmp, dir.join(TIMING_CSV)).map_err(StudyError::writing(&timing_tmp))?;
    distribution::write(dir)?;
    done.wall_time_s = start.elapsed().as_secs_f64();
    done.failures = crate::error::check_failures("run", done.failed, done.runs, first_failure)?;
    Ok(done)
}

/// Runs `specs` ([`measure_block`]: the leg's in lanes): their controllers, the simulations,
/// the metrics; the trajectories are dropped there. Each run's wall time is its share of the block's.
fn execute(plan: &Plan, specs: &[RunSpec]) -> Vec<Outcome> {
    let start = Instant::now();
    let scenarios: Vec<_> = specs.iter().map(|s| plan.scenario(s.seed)).collect();
    let runs: Vec<_> = specs
        .iter()
        .zip(&scenarios)
        .map(|(s, scenario)| BlockRun {
            model: &plan.points[s.point].model,
            scenario,
            mode: s.mode,
        })
        .collect();
    let results = measure_block(&runs, None);
    let wall = start.elapsed().as_secs_f64() / specs.len().max(1) as f64;
    results
        .into_iter()
        .map(|r| {
            let (status, metrics, rhs, failure) = match r {
                Ok(out) => (Status::Ok, Some(out.metrics), out.rhs_evaluations, None),
                Err(e @ RunFailure::Controller(_)) => (Status::Controller, None, 0, Some(e)),
                Err(e @ RunFailure::Run(_)) => (Status::Failed, None, 0, Some(e)),
            };
            Outcome {
                status,
                metrics,
                failure: failure.map(|e| e.to_string()),
                wall_time_s: wall,
                rhs_evaluations: rhs,
            }
        })
        .collect()
}
