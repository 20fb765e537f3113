//! Running a study: the shard's runs in parallel on a pool of `threads`, in chunks whose
//! results are written in run order as each chunk completes, so memory stays flat however
//! many runs there are and an interrupted study leaves only complete files under their final
//! names (the streamed tables are `.partial` until the last run), from which it can resume.

use crate::distribution;
use crate::error::StudyError;
use crate::metrics::RunMetrics;
use crate::plan::{Plan, RunSpec};
use crate::progress::Progress;
use crate::resume::{self, Tables};
use crate::table::{self, RUNS, Status, TIMING};
use rayon::prelude::*;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Runs per chunk, per thread: a chunk is the unit written to disk in order.
const CHUNK_PER_THREAD: usize = 32;

/// What a study did.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyDone {
    /// Runs in `runs.csv` (this shard's), resumed ones included.
    pub runs: u64,
    /// Runs kept from an interrupted study rather than run again.
    pub resumed: u64,
    /// Runs that did not complete (empty metrics in `runs.csv`).
    pub failed: u64,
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
    wall_time_s: f64,
    rhs_evaluations: u64,
}

/// Runs `plan` (its shard) on `threads` threads (0: one per core), writing `plan.json`,
/// `runs.csv`, `timing.csv` and the distributions into `dir`, and removing the outputs of any
/// earlier study there.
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
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| StudyError::input("--threads", threads, e))?;
    fs::create_dir_all(dir).map_err(StudyError::writing(dir))?;
    let Tables {
        runs: (runs_tmp, mut runs_w),
        timing: (timing_tmp, mut timing_w),
        kept,
    } = resume::open(plan, dir, resume)?;
    let chunk = CHUNK_PER_THREAD * pool.current_num_threads();
    let mut done = StudyDone {
        runs: kept.rows,
        resumed: kept.rows,
        failed: kept.failed,
        wall_time_s: 0.0,
        rhs_evaluations: kept.rhs_evaluations,
        dir: dir.to_path_buf(),
    };
    for _ in 0..kept.rows {
        progress.run_done();
    }
    let mut specs = plan.runs().skip(kept.rows as usize).peekable();
    let mut batch: Vec<RunSpec> = Vec::with_capacity(chunk);
    while specs.peek().is_some() {
        batch.clear();
        batch.extend(specs.by_ref().take(chunk));
        let outcomes: Vec<Outcome> = pool.install(|| {
            batch
                .par_iter()
                .map(|spec| {
                    let o = execute(plan, spec);
                    progress.run_done();
                    o
                })
                .collect()
        });
        for (spec, o) in batch.iter().zip(&outcomes) {
            let row = table::runs_row(plan, spec, o.status, o.metrics.as_ref());
            writeln!(runs_w, "{row}").map_err(StudyError::writing(&runs_tmp))?;
            writeln!(
                timing_w,
                "{},{},{}",
                spec.index, o.wall_time_s, o.rhs_evaluations
            )
            .map_err(StudyError::writing(&timing_tmp))?;
            done.runs += 1;
            done.failed += u64::from(o.status != Status::Ok);
            done.rhs_evaluations += o.rhs_evaluations;
        }
        // Whole chunks reach the disk, for a resume to keep.
        runs_w.flush().map_err(StudyError::writing(&runs_tmp))?;
        timing_w.flush().map_err(StudyError::writing(&timing_tmp))?;
    }
    progress.finish();
    for (w, tmp) in [(runs_w, &runs_tmp), (timing_w, &timing_tmp)] {
        w.into_inner()
            .map_err(|e| StudyError::writing(tmp)(e.into_error()))?
            .sync_all()
            .map_err(StudyError::writing(tmp))?;
    }
    fs::rename(&runs_tmp, dir.join(RUNS)).map_err(StudyError::writing(&runs_tmp))?;
    fs::rename(&timing_tmp, dir.join(TIMING)).map_err(StudyError::writing(&timing_tmp))?;
    distribution::write(dir)?;
    done.wall_time_s = start.elapsed().as_secs_f64();
    Ok(done)
}

/// One run: its controller, the simulation, the metrics; the trajectory is dropped here.
fn execute(plan: &Plan, spec: &RunSpec) -> Outcome {
    let start = Instant::now();
    let model = &plan.points[spec.point].model;
    let scenario = plan.scenario(spec.seed);
    let (status, metrics, rhs) = match spec.mode.controller(model) {
        Err(_) => (Status::Controller, None, 0),
        Ok(mut ctl) => match kangaroo_sim::run(model, &scenario, ctl.as_mut()) {
            Ok(out) => (Status::Ok, Some(out.metrics), out.stats.rhs_evaluations),
            Err(_) => (Status::Failed, None, 0),
        },
    };
    Outcome {
        status,
        metrics,
        wall_time_s: start.elapsed().as_secs_f64(),
        rhs_evaluations: rhs,
    }
}
