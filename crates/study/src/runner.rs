//! Running a study: the shard's runs in parallel on a pool of `threads`, in chunks whose
//! results are written in run order as each chunk completes, so memory stays flat however
//! many runs there are and an interrupted study leaves only `.partial` files.

use crate::distribution;
use crate::error::StudyError;
use crate::metrics::RunMetrics;
use crate::plan::{Plan, RunSpec};
use crate::progress::Progress;
use crate::table::{self, RUNS, Status, TIMING, TIMING_HEADER};
use rayon::prelude::*;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Runs per chunk, per thread: a chunk is the unit written to disk in order.
const CHUNK_PER_THREAD: usize = 32;

/// What a study did.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyDone {
    /// Runs made (this shard's).
    pub runs: u64,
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

/// Runs `plan` (its shard) on `threads` threads (0: one per core), writing `runs.csv`,
/// `timing.csv`, `plan.json` and the distributions into `dir`.
pub fn run_study(
    plan: &Plan,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
) -> Result<StudyDone, StudyError> {
    let start = Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| StudyError::input("--threads", threads, e))?;
    fs::create_dir_all(dir).map_err(StudyError::writing(dir))?;
    let runs_path = dir.join(RUNS);
    let timing_path = dir.join(TIMING);
    let (runs_tmp, timing_tmp) = (table::partial(&runs_path), table::partial(&timing_path));
    let create = |p: &Path| {
        fs::File::create(p)
            .map(BufWriter::new)
            .map_err(StudyError::writing(p))
    };
    let (mut runs_w, mut timing_w) = (create(&runs_tmp)?, create(&timing_tmp)?);
    writeln!(runs_w, "{}", table::runs_header(plan)).map_err(StudyError::writing(&runs_tmp))?;
    writeln!(timing_w, "{TIMING_HEADER}").map_err(StudyError::writing(&timing_tmp))?;
    let chunk = CHUNK_PER_THREAD * pool.current_num_threads();
    let mut done = StudyDone {
        runs: 0,
        failed: 0,
        wall_time_s: 0.0,
        rhs_evaluations: 0,
        dir: dir.to_path_buf(),
    };
    let mut specs = plan.runs().peekable();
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
    }
    progress.finish();
    for (mut w, tmp, path) in [
        (runs_w, runs_tmp, runs_path),
        (timing_w, timing_tmp, timing_path),
    ] {
        w.flush().map_err(StudyError::writing(&tmp))?;
        drop(w);
        fs::rename(&tmp, &path).map_err(StudyError::writing(&path))?;
    }
    table::write_plan(dir, &plan.record())?;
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
            Ok(out) => (
                Status::Ok,
                Some(RunMetrics::of(&out)),
                out.stats.rhs_evaluations,
            ),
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
