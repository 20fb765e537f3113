//! `kangaroo.evaluate`: many models (e.g. the points of a parameter sweep) on the seeds of one
//! road in every mode given, as a design study runs them (`kangaroo_study::evaluate::Batch`:
//! in lanes, the runs of models of one structure sharing them, each run bit for bit the run
//! made alone), their metrics back as numpy arrays indexed `[model, seed, mode]`. Nothing is
//! recorded.

use crate::errors::{bad_arg, from_model};
use crate::interrupt::cancellable;
use crate::model::Model;
use crate::simulate::road_spec;
use kangaroo_sim::lanes::RoadTables;
use kangaroo_sim::{Mode, Scenario};
use kangaroo_study::batch::Cancel;
use kangaroo_study::evaluate::{Batch, Evaluated};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Models handed to one batch between two checks for Ctrl-C.
const MODELS_PER_CHECK: usize = 16;

/// Runs every model on every seed in every mode; see `kangaroo.evaluate`
/// (python/kangaroo/__init__.py). Returns a dict: `metrics` (name → flat array in
/// `[model, seed, mode]` order, NaN where a run failed or has no such metric), `shape`, `modes`
/// (their names),
/// `failed` (`(model, seed, mode, why)` tuples), `rhs_evaluations` (flat array) and
/// `wall_time_s`.
#[pyfunction]
#[pyo3(signature = (models, road, seeds, speed_kmh, duration, modes, threads, allow_unstable))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate<'py>(
    py: Python<'py>,
    models: Vec<Model>,
    road: &str,
    seeds: Vec<u64>,
    speed_kmh: f64,
    duration: f64,
    modes: Vec<String>,
    threads: usize,
    allow_unstable: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if models.is_empty() {
        return Err(bad_arg(py, "models", "[]", "at least one kangaroo.Model"));
    }
    if seeds.is_empty() {
        return Err(bad_arg(py, "seeds", "[]", "at least one road seed"));
    }
    if modes.is_empty() {
        return Err(bad_arg(py, "modes", "[]", "at least one mode name"));
    }
    let modes = modes
        .iter()
        .map(|m| Mode::parse(m).map_err(|e| from_model(py, &e)))
        .collect::<PyResult<Vec<Mode>>>()?;
    if seeds.len() > 1 && !road_spec(py, road, None)?.set_seed(1) {
        return Err(bad_arg(
            py,
            "seeds",
            format!("{seeds:?}"),
            &format!("one seed: the road `{road}` is not random (or use an iso8608 road)"),
        ));
    }
    let random = road_spec(py, road, None)?.set_seed(1);
    let scenarios = seeds
        .iter()
        .map(|&s| {
            Ok(Scenario {
                road: road_spec(py, road, random.then_some(s))?,
                speed_kmh,
                duration,
                record_every: Scenario::RECORD_START_ONLY,
            })
        })
        .collect::<PyResult<Vec<Scenario>>>()?;
    let inner: Vec<kangaroo_sim::Model> = models.into_iter().map(|m| m.inner).collect();
    for (i, m) in inner.iter().enumerate() {
        scenarios[0]
            .validate(m.control.sample_period)
            .map_err(|e| bad_arg(py, "duration", duration, &format!("model {i}: {e}")))?;
    }
    let start = std::time::Instant::now();
    let cancel = Cancel::new();
    // Every model runs the same seeds' roads: each tabulated once (up to `RoadTables`'s bound).
    let roads = RoadTables::default();
    let runs = cancellable(py, &cancel, || {
        let mut runs = Vec::new();
        for chunk in inner.chunks(MODELS_PER_CHECK) {
            if cancel.is_cancelled() {
                break;
            }
            let batch = Batch {
                models: chunk,
                scenarios: &scenarios,
                modes: &modes,
                allow_unstable,
                roads: Some(&roads),
            };
            runs.extend(batch.evaluate(threads)?);
        }
        Ok::<_, kangaroo_study::batch::PoolError>(runs)
    })?
    .map_err(|e| bad_arg(py, "threads", e.threads, &e.why))?;
    let wall = start.elapsed().as_secs_f64();
    let shape = (inner.len(), seeds.len(), modes.len());
    // The metric names of the first model's runs (known before any run, so there even when
    // every run failed), then any other run's.
    let stops = kangaroo_sim::run::stop_names(&inner[0]);
    let mut names: Vec<String> = kangaroo_study::RunMetrics::column_names(&stops)
        .into_iter()
        .filter(|n| !kangaroo_study::metrics::is_text(n))
        .collect();
    for r in &runs {
        if let Evaluated::Ok { metrics, .. } = r {
            for (n, _) in &metrics.values {
                if !names.contains(n) {
                    names.push(n.clone());
                }
            }
        }
    }
    let out = PyDict::new(py);
    let metrics = PyDict::new(py);
    for name in &names {
        let v: Vec<f64> = runs
            .iter()
            .map(|r| r.metric(name).unwrap_or(f64::NAN))
            .collect();
        metrics.set_item(name, PyArray1::from_vec(py, v))?;
    }
    let failed = PyList::empty(py);
    let mut rhs = Vec::with_capacity(runs.len());
    for (k, r) in runs.iter().enumerate() {
        let (m, s, o) = (k / (shape.1 * shape.2), k / shape.2 % shape.1, k % shape.2);
        match r {
            Evaluated::Ok {
                rhs_evaluations, ..
            } => rhs.push(*rhs_evaluations),
            Evaluated::Failed(why) => {
                rhs.push(0);
                failed.append((m, seeds[s], modes[o].name(), why.as_str()))?;
            }
        }
    }
    out.set_item("metrics", metrics)?;
    out.set_item("shape", shape)?;
    out.set_item("modes", modes.iter().map(|m| m.name()).collect::<Vec<_>>())?;
    out.set_item("failed", failed)?;
    out.set_item("rhs_evaluations", PyArray1::from_vec(py, rhs))?;
    out.set_item("wall_time_s", wall)?;
    Ok(out)
}
