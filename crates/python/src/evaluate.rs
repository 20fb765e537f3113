//! `kangaroo.evaluate`: many models (e.g. the points of a parameter sweep) on the seeds of one
//! road in every mode given, as a design study runs them (`kangaroo_study::Batch`:
//! in lanes, the runs of models of one structure sharing them, each run bit for bit the run
//! made alone), their metrics back as numpy arrays indexed `[model, seed, mode]`. Nothing is
//! recorded.

use crate::args;
use crate::errors::{bad_arg, from_model};
use crate::interrupt::cancellable;
use crate::model::Model;
use kangaroo_road::RoadSpec;
use kangaroo_sim::RoadTables;
use kangaroo_sim::{Mode, Scenario};
use kangaroo_study::{Batch, Cancel, Evaluated};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Runs every model on every seed in every mode; see `kangaroo.evaluate`
/// (python/kangaroo/__init__.py). `seeds` `None` runs the road as given. Returns a dict:
/// `metrics` (name → flat array in `[model, seed, mode]` order, NaN where a run failed or has
/// no such metric), `shape`, `seeds` (the seed of each scenario, `None` for a road that is not
/// random), `modes` (their names), `failed` (`(model, seed, mode, why)` index tuples),
/// `rhs_evaluations` (flat array, 0 for a failed run) and `wall_time_s`.
#[pyfunction]
#[pyo3(signature = (models, road, seeds, speed_kmh, duration, modes, threads, allow_unstable))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate<'py>(
    py: Python<'py>,
    models: Vec<Model>,
    road: &str,
    seeds: Option<&Bound<'py, PyAny>>,
    speed_kmh: &Bound<'py, PyAny>,
    duration: &Bound<'py, PyAny>,
    modes: Vec<String>,
    threads: &Bound<'py, PyAny>,
    allow_unstable: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    if models.is_empty() {
        return Err(bad_arg(py, "models", "[]", "at least one kangaroo.Model"));
    }
    if modes.is_empty() {
        return Err(bad_arg(py, "modes", "[]", "at least one mode name"));
    }
    let threads: usize = args::integer("threads", threads, "0 (one per core) or more")?;
    let allow_unstable = args::flag("allow_unstable", allow_unstable)?;
    let (speed_kmh, duration) = (
        args::number("speed_kmh", speed_kmh)?,
        args::number("duration", duration)?,
    );
    let whole = "whole numbers from 0 to 2⁶⁴ − 1";
    let seeds = args::optional(seeds, |s| {
        args::each("seeds", s, |name, x| args::integer::<u64>(name, x, whole))
    })?;
    let modes = modes
        .iter()
        .map(|m| {
            Mode::parse(m).map_err(|e| match e {
                kangaroo_sim::ModelError::Invalid { value, allowed, .. } => {
                    bad_arg(py, "modes", format!("{value:?}"), &allowed)
                }
                other => from_model(py, &other),
            })
        })
        .collect::<PyResult<Vec<Mode>>>()?;
    let spec = RoadSpec::parse(road).map_err(|e| bad_arg(py, "road", road, &e.to_string()))?;
    let random = spec.seed().is_some();
    let roads: Vec<(RoadSpec, Option<u64>)> = match seeds {
        None => vec![(spec.clone(), spec.seed())],
        Some(seeds) if seeds.is_empty() => {
            return Err(bad_arg(
                py,
                "seeds",
                "[]",
                "at least one road seed, or None",
            ));
        }
        Some(_) if !random => {
            return Err(bad_arg(
                py,
                "seeds",
                "a list",
                &format!("None: the road `{road}` is not random (or use an iso8608 road)"),
            ));
        }
        Some(seeds) => seeds
            .into_iter()
            .map(|seed| {
                let mut r = spec.clone();
                r.set_seed(seed);
                (r, Some(seed))
            })
            .collect(),
    };
    let scenarios: Vec<Scenario> = roads
        .iter()
        .map(|(road, _)| Scenario {
            road: road.clone(),
            speed_kmh,
            duration,
            record_every: Scenario::RECORD_START_ONLY,
        })
        .collect();
    let inner: Vec<kangaroo_sim::Model> = models
        .into_iter()
        .map(|m| std::sync::Arc::unwrap_or_clone(m.inner))
        .collect();
    for (i, m) in inner.iter().enumerate() {
        scenarios[0]
            .validate(m.control.sample_period)
            .map_err(|e| from_model(py, &e))?;
        if m.vehicle.is_some() {
            for &mode in &modes {
                kangaroo_sim::VehicleMode::for_model(mode, m).map_err(|e| {
                    bad_arg(
                        py,
                        "modes",
                        mode.name(),
                        &format!("for the half car at index {i}: {e}"),
                    )
                })?;
            }
        }
    }
    let start = std::time::Instant::now();
    let cancel = Cancel::new();
    // Every model runs the same seeds' roads: each tabulated once (up to `RoadTables`'s bound).
    let tables = RoadTables::default();
    let batch = Batch {
        models: &inner,
        scenarios: &scenarios,
        modes: &modes,
        allow_unstable,
        roads: Some(&tables),
    };
    let runs = cancellable(py, &cancel, || batch.evaluate_until(threads, &cancel))?
        .map_err(|e| bad_arg(py, "threads", e.threads, &e.why))?
        .ok_or_else(|| crate::errors::runtime("the batch was stopped before its end"))?;
    let wall = start.elapsed().as_secs_f64();
    let shape = (inner.len(), scenarios.len(), modes.len());
    // The metric names of the first model's runs (known before any run, so there even when
    // every run failed), then any other run's.
    let mut names = kangaroo_study::model_metric_names(&inner[0]);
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
                failed.append((m, s, o, why.as_str()))?;
            }
        }
    }
    out.set_item("metrics", metrics)?;
    out.set_item("shape", shape)?;
    out.set_item("seeds", roads.iter().map(|r| r.1).collect::<Vec<_>>())?;
    out.set_item("modes", modes.iter().map(|m| m.name()).collect::<Vec<_>>())?;
    out.set_item("failed", failed)?;
    out.set_item("rhs_evaluations", PyArray1::from_vec(py, rhs))?;
    out.set_item("wall_time_s", wall)?;
    Ok(out)
}
