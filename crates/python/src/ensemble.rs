//! `kangaroo.ensemble` and `kangaroo.merge`: a study (or one shard of it) written to a
//! directory exactly as `kangaroo ensemble` writes it, and the merge of shard directories.

use crate::errors::from_study;
use crate::interrupt::cancellable;
use crate::model::Model;
use kangaroo_study::batch::Cancel;
use kangaroo_study::{Plan, PlanArgs, Progress, merge as merge_shards, resume_study, run_study};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// No progress shown; the study stops when the token is set (Ctrl-C).
struct Stoppable<'a>(&'a Cancel);

impl Progress for Stoppable<'_> {
    fn run_done(&self) {}

    fn cancelled(&self) -> bool {
        self.0.is_cancelled()
    }
}

/// Runs a study into `out`; see `kangaroo.ensemble` for the arguments. Returns a dict of what
/// it did (`runs`, `resumed`, `failed`, `wall_time_s`, `rhs_evaluations`, `dir`).
#[pyfunction]
#[pyo3(signature = (model, out, road, count, seed_start, modes, grid, speed_kmh, duration, shard, threads, resume, allow_unstable))]
#[allow(clippy::too_many_arguments)]
pub fn ensemble<'py>(
    py: Python<'py>,
    model: &Model,
    out: PathBuf,
    road: String,
    count: u64,
    seed_start: u64,
    modes: String,
    grid: Vec<String>,
    speed_kmh: f64,
    duration: f64,
    shard: Option<String>,
    threads: usize,
    resume: bool,
    allow_unstable: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let args = PlanArgs {
        road,
        count,
        seed_start,
        modes,
        grid,
        speed_kmh,
        duration,
        shard,
    };
    let file = model.file.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
    let plan = Plan::new(&args, file, &model.sets).map_err(|e| from_study(py, &e))?;
    plan.require_stable_starts(allow_unstable)
        .map_err(|e| from_study(py, &e))?;
    let study = if resume { resume_study } else { run_study };
    let cancel = Cancel::new();
    let done = cancellable(py, &cancel, || {
        study(&plan, &out, threads, &Stoppable(&cancel))
    })?
    .map_err(|e| from_study(py, &e))?;
    let d = PyDict::new(py);
    d.set_item("runs", done.runs)?;
    d.set_item("resumed", done.resumed)?;
    d.set_item("failed", done.failed)?;
    d.set_item("wall_time_s", done.wall_time_s)?;
    d.set_item("rhs_evaluations", done.rhs_evaluations)?;
    d.set_item("dir", done.dir)?;
    Ok(d)
}

/// Merges shard directories into `out`, as `kangaroo ensemble --merge`; returns the number
/// of runs merged.
#[pyfunction]
pub fn merge(py: Python<'_>, dirs: Vec<PathBuf>, out: PathBuf) -> PyResult<u64> {
    let m = py
        .detach(|| merge_shards(&dirs, &out))
        .map_err(|e| from_study(py, &e))?;
    Ok(m.runs)
}
