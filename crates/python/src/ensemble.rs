//! `kangaroo.ensemble` and `kangaroo.merge`: a study (or one shard of it) written to a
//! directory exactly as `kangaroo ensemble` writes it, and the merge of shard directories.

use crate::args;
use crate::errors::from_study;
use crate::interrupt::cancellable;
use crate::model::Model;
use kangaroo_study::{
    Cancel, Plan, PlanArgs, Progress, merge as merge_shards, resume_study, run_study,
};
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
    model: &Bound<'py, Model>,
    out: &Bound<'py, PyAny>,
    road: String,
    count: &Bound<'py, PyAny>,
    seed_start: &Bound<'py, PyAny>,
    modes: String,
    grid: Vec<String>,
    speed_kmh: &Bound<'py, PyAny>,
    duration: &Bound<'py, PyAny>,
    shard: Option<String>,
    threads: &Bound<'py, PyAny>,
    resume: &Bound<'py, PyAny>,
    allow_unstable: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let out = args::path("out", out)?;
    let whole = "a whole number from 0 to 2⁶⁴ − 1";
    let threads = args::integer("threads", threads, args::THREADS)?;
    let resume = args::flag("resume", resume)?;
    let allow_unstable = args::flag("allow_unstable", allow_unstable)?;
    let plan_args = PlanArgs {
        road,
        count: args::integer("count", count, whole)?,
        seed_start: args::integer("seed_start", seed_start, whole)?,
        modes,
        grid,
        speed_kmh: args::number("speed_kmh", speed_kmh)?,
        duration: args::number("duration", duration)?,
        shard,
    };
    let model = Model::snapshot(model);
    let mut file = model.file.clone();
    if model.half_car {
        // Each grid point is resolved anew from the file and the overrides: as the half car.
        file = Some(kangaroo_sim::half_car_file(
            file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
        ));
    }
    let file = file.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
    let plan = Plan::new(&plan_args, file, &model.sets).map_err(|e| from_study(py, &e))?;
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
pub fn merge<'py>(
    py: Python<'py>,
    dirs: &Bound<'py, PyAny>,
    out: &Bound<'py, PyAny>,
) -> PyResult<u64> {
    let dirs: Vec<PathBuf> = args::each("dirs", dirs, args::path)?;
    let out = args::path("out", out)?;
    let m = py
        .detach(|| merge_shards(&dirs, &out))
        .map_err(|e| from_study(py, &e))?;
    Ok(m.runs)
}
