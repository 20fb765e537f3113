//! `kangaroo.simulate`: one run, as `kangaroo simulate` makes it, returned as numpy arrays by
//! channel name and the `summary.json` content; the GIL is released while the run integrates.

use crate::args;
use crate::errors::{bad_arg, from_model, from_run};
use crate::interrupt::Interrupt;
use crate::model::Model;
use crate::py_controller::PyController;
use kangaroo_control::Controller;
use kangaroo_sim::COLUMNS;
use kangaroo_sim::Summary;
use kangaroo_sim::{Mode, RunError, RunOutput, Scenario, StartCheck};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::atomic::Ordering;
use std::time::Instant;

/// The road spec with `seed` applied, as `--road` and `--seed` make it.
pub fn road_spec(
    py: Python<'_>,
    road: &str,
    seed: Option<&Bound<'_, PyAny>>,
) -> PyResult<kangaroo_road::RoadSpec> {
    let seed: Option<u64> = args::optional(seed, |s| {
        args::integer("seed", s, "a whole number from 0 to 2⁶⁴ − 1")
    })?;
    let mut spec = kangaroo_road::RoadSpec::parse(road)
        .map_err(|e| bad_arg(py, "road", road, &e.to_string()))?;
    if let Some(seed) = seed
        && !spec.set_seed(seed)
    {
        return Err(bad_arg(
            py,
            "seed",
            seed,
            &format!("no seed: the road `{road}` is not random; drop seed or use an iso8608 road"),
        ));
    }
    Ok(spec)
}

/// Runs one simulation; see `kangaroo.simulate` (python/kangaroo/__init__.py) for the
/// arguments. Returns `(channels, summary)`: a dict of numpy arrays by `trajectory.csv`
/// column name, and the `summary.json` content as a dict.
#[pyfunction]
#[pyo3(signature = (model, road, speed_kmh, duration, mode, seed, record_every, controller, allow_unstable, seat = None))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    model: &Bound<'py, Model>,
    road: &str,
    speed_kmh: &Bound<'py, PyAny>,
    duration: &Bound<'py, PyAny>,
    mode: &str,
    seed: Option<&Bound<'py, PyAny>>,
    record_every: &Bound<'py, PyAny>,
    controller: Option<&Bound<'py, PyAny>>,
    allow_unstable: &Bound<'py, PyAny>,
    seat: Option<&Bound<'py, PyAny>>,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyAny>)> {
    let model_py = Model::snapshot(model);
    let model = &*model_py.inner;
    let at_least_one = "a whole number of at least 1";
    let record_every: usize = args::integer("record_every", record_every, at_least_one)?;
    if record_every == 0 {
        return Err(bad_arg(py, "record_every", 0, at_least_one));
    }
    let allow_unstable = args::flag("allow_unstable", allow_unstable)?;
    let scenario = Scenario {
        road: road_spec(py, road, seed)?,
        speed_kmh: args::number("speed_kmh", speed_kmh)?,
        duration: args::number("duration", duration)?,
        record_every,
    };
    scenario
        .validate(model.control.sample_period)
        .map_err(|e| from_model(py, &e))?;
    if model.vehicle.is_some() {
        if controller.is_some() {
            return Err(bad_arg(
                py,
                "controller",
                "given for a half car",
                "a built-in mode of the half car (passive, lqr, preview-lqr, or fuzzy, pid, skyhook, groundhook, hybrid at each corner); a Python controller drives one leg",
            ));
        }
        let vehicle_mode = Mode::parse(mode)
            .and_then(kangaroo_sim::VehicleMode::of)
            .map_err(|e| match e {
                kangaroo_sim::ModelError::Invalid { allowed, .. } => {
                    bad_arg(py, "mode", mode, &allowed)
                }
                e => from_model(py, &e),
            })?;
        return simulate_vehicle(py, &model_py, &scenario, seat, vehicle_mode, allow_unstable);
    }
    if seat.is_some() {
        return Err(bad_arg(
            py,
            "seat",
            "given for the quarter leg",
            "a half car's seat (Model.half_car()); the quarter leg has none, so leave it out",
        ));
    }
    let start = StartCheck::of(model).map_err(|e| from_model(py, &e))?;
    start
        .require(allow_unstable)
        .map_err(|e| from_model(py, &e))?;
    let (out, name, wall) = match controller {
        None => {
            let mode = Mode::parse(mode).map_err(|e| from_model(py, &e))?;
            let mut c = mode.controller(model).map_err(|e| from_model(py, &e))?;
            let (out, wall) = run(py, model, &scenario, c.as_mut(), &|| false)?;
            (out, mode.name().to_string(), wall)
        }
        Some(obj) => {
            let mut c = PyController::new(obj)?;
            let name = format!("python:{}", obj.get_type().name()?);
            let failed = c.failed();
            let result = run(py, model, &scenario, &mut c, &|| {
                failed.load(Ordering::Relaxed)
            });
            if let Some(e) = c.take_error() {
                return Err(e);
            }
            let (out, wall) = result?;
            (out, name, wall)
        }
    };
    // The input files, as `kangaroo simulate` names them: the model file and a road's file.
    let mut provenance = kangaroo_sim::Provenance::new(model, None);
    if let Some((name, _)) = &model_py.file {
        provenance = provenance.with_input(name);
    }
    if let Some(file) = scenario.road.input_file() {
        provenance = provenance.with_input(file);
    }
    let summary = Summary::new(&name, model, &scenario, &out, start, provenance, wall);
    let channels = PyDict::new(py);
    for name in COLUMNS {
        let v = out.trajectory.channel(name).unwrap_or_default();
        channels.set_item(*name, PyArray1::from_vec(py, v))?;
    }
    let json = summary.to_json().map_err(crate::errors::runtime)?;
    Ok((channels, crate::json::to_py(py, &json)?))
}

/// The seat `(x, z)` [m] forward of and above the CG of `model`'s half car (default 0.25
/// forward, 0.3 up), on its body.
pub(crate) fn seat_of(
    py: Python<'_>,
    model: &kangaroo_sim::Model,
    seat: Option<&Bound<'_, PyAny>>,
) -> PyResult<kangaroo_sim::Seat> {
    let Some(s) = seat.filter(|s| !s.is_none()) else {
        return Ok(kangaroo_sim::Seat::default());
    };
    let xz = args::each("seat", s, args::number)?;
    let allowed = |why: &str| format!("(x, z): the seat forward of and above the CG [m], {why}");
    match xz.as_slice() {
        &[x, z] => kangaroo_sim::Seat::on(model, Some(x), Some(z)).map_err(|e| match e {
            kangaroo_sim::ModelError::Invalid { allowed: a, .. } => {
                bad_arg(py, "seat", format!("{xz:?}"), &allowed(&a))
            }
            e => from_model(py, &e),
        }),
        _ => Err(bad_arg(
            py,
            "seat",
            format!("{xz:?}"),
            &allowed("two numbers"),
        )),
    }
}

/// A run of a half car in `mode`, as `kangaroo --vehicle half-car simulate` makes it: the
/// channels of `VEHICLE_COLUMNS` and the `VehicleSummary`; `seat` is `(x, z)` [m] from the CG
/// (default 0.25 forward, 0.3 up).
fn simulate_vehicle<'py>(
    py: Python<'py>,
    model_py: &Model,
    scenario: &Scenario,
    seat: Option<&Bound<'py, PyAny>>,
    mode: kangaroo_sim::VehicleMode,
    allow_unstable: bool,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyAny>)> {
    let model = &*model_py.inner;
    let seat = seat_of(py, model, seat)?;
    let unstable = kangaroo_sim::build_vehicle(model)
        .and_then(|b| b.unstable())
        .map_err(|e| from_model(py, &e))?;
    if let Some(why) = &unstable
        && !allow_unstable
    {
        return Err(crate::errors::model_error(
            py,
            format!("{why}; give allow_unstable=True to run it anyway"),
            Some("allow_unstable"),
            None,
            Some("a stable start, or allow_unstable=True"),
            None,
        ));
    }
    let (run, wall) = py
        .detach(|| {
            let clock = Instant::now();
            kangaroo_sim::run_vehicle(model, scenario, seat, mode)
                .map(|run| (run, clock.elapsed().as_secs_f64()))
        })
        .map_err(|e| from_run(py, &e))?;
    let mut provenance = kangaroo_sim::Provenance::new(model, None);
    if let Some((name, _)) = &model_py.file {
        provenance = provenance.with_input(name);
    }
    if let Some(file) = scenario.road.input_file() {
        provenance = provenance.with_input(file);
    }
    let summary =
        kangaroo_sim::VehicleSummary::new(model, scenario, seat, &run, provenance, wall, unstable);
    let channels = PyDict::new(py);
    for (j, name) in run.channels().iter().enumerate() {
        let v: Vec<f64> = (0..run.rows.len()).map(|i| run.row_values(i)[j]).collect();
        channels.set_item(*name, PyArray1::from_vec(py, v))?;
    }
    let json = serde_json::to_value(&summary).map_err(crate::errors::runtime)?;
    Ok((channels, crate::json::to_py(py, &json)?))
}

/// Integrates with the GIL released, stopping on Ctrl-C or when `failed` says so; returns the
/// output and the wall time of the integration [s].
fn run(
    py: Python<'_>,
    model: &kangaroo_sim::Model,
    scenario: &Scenario,
    controller: &mut dyn Controller,
    failed: &(dyn Fn() -> bool + Sync),
) -> PyResult<(RunOutput, f64)> {
    let interrupt = Interrupt::default();
    let result = py.detach(|| {
        let clock = Instant::now();
        let mut stop = || failed() || interrupt.check();
        kangaroo_sim::run_with_stop(model, scenario, controller, &mut stop)
            .map(|out| (out, clock.elapsed().as_secs_f64()))
    });
    match result {
        Ok(r) => Ok(r),
        // A signal handler's error (KeyboardInterrupt) as Python raised it; a failed Python
        // controller's error is raised by the caller.
        Err(e @ RunError::Interrupted { .. }) => {
            Err(interrupt.take().unwrap_or_else(|| from_run(py, &e)))
        }
        Err(e) => Err(from_run(py, &e)),
    }
}
