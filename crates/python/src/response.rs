//! `kangaroo.response`: the stepped-sine frequency response of systems, as `kangaroo response`
//! (`kangaroo_experiments::response`), returned as the `response.json` content.

use crate::args;
use crate::errors::{bad_arg, from_report};
use crate::interrupt::cancellable;
use crate::model::Model;
use kangaroo_experiments::{Frequencies, ResponseRequest, SweepMethod, response as sweep};
use kangaroo_report::{Axes, ResponseOutput};
use pyo3::prelude::*;

/// Sweeps `systems`; see `kangaroo.response`. Writes the CLI's files into `out` when given;
/// returns the `response.json` content.
#[pyfunction]
#[pyo3(signature = (model, systems, f_min, f_max, points, freqs, amplitude, method, threads, model_solver, linear_frequency, out))]
#[allow(clippy::too_many_arguments)]
pub fn response<'py>(
    py: Python<'py>,
    model: &Bound<'py, Model>,
    systems: String,
    f_min: &Bound<'py, PyAny>,
    f_max: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
    freqs: Option<&Bound<'py, PyAny>>,
    amplitude: &Bound<'py, PyAny>,
    method: &str,
    threads: Option<&Bound<'py, PyAny>>,
    model_solver: &Bound<'py, PyAny>,
    linear_frequency: bool,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let out = args::optional(out, |o| args::path("out", o))?;
    let (f_min, f_max) = (args::number("f_min", f_min)?, args::number("f_max", f_max)?);
    let points = args::integer("points", points, "a whole number of 0 or more")?;
    let freqs = args::optional(freqs, |f| args::each("freqs", f, args::number))?;
    let method = match method {
        "steady" => SweepMethod::Steady,
        "paper" => SweepMethod::Paper,
        other => return Err(bad_arg(py, "sweep", other, "`steady` or `paper`")),
    };
    let request = ResponseRequest {
        systems,
        frequencies: match freqs {
            Some(f) => Frequencies::Explicit(f),
            None => Frequencies::LogSpaced {
                f_min,
                f_max,
                points,
            },
        },
        amplitude_m: args::number("amplitude", amplitude)?,
        method,
        threads: args::optional(threads, |t| args::integer("threads", t, args::THREADS))?,
        progress: false,
        model_solver: args::flag("model_solver", model_solver)?,
    };
    let (model, config) = request
        .prepare(&Model::snapshot(model).inner)
        .map_err(|e| from_report(py, &e))?;
    let r = cancellable(py, &config.cancel, || sweep(&model, &config))?
        .map_err(|e| from_report(py, &e))?;
    if let Some(dir) = out {
        let axes = Axes {
            linear_frequency,
            log_y: true,
        };
        r.write(&dir, axes).map_err(|e| from_report(py, &e))?;
    }
    crate::json::to_py(py, &r.json())
}

/// The half car's bounce and pitch transmissibility; see `kangaroo.vehicle_response`. Returns
/// a dict of arrays keyed by `kangaroo_sim::VEHICLE_RESPONSE_COLUMNS`.
#[pyfunction]
#[pyo3(signature = (model, speed_kmh, f_min, f_max, points, freqs, seat))]
#[allow(clippy::too_many_arguments)]
pub fn vehicle_response<'py>(
    py: Python<'py>,
    model: &Bound<'py, Model>,
    speed_kmh: &Bound<'py, PyAny>,
    f_min: Option<&Bound<'py, PyAny>>,
    f_max: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    freqs: Option<&Bound<'py, PyAny>>,
    seat: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use numpy::PyArray1;
    let m = &*model.borrow().inner;
    if m.vehicle.is_none() {
        return Err(bad_arg(
            py,
            "model",
            "the quarter leg",
            "a half car (kangaroo.Model.half_car(), or a model with a [vehicle] section); the leg's response is kangaroo.response",
        ));
    }
    let speed = args::number("speed_kmh", speed_kmh)?;
    let grid = [("f_min", f_min), ("f_max", f_max), ("points", points)];
    let freqs = match args::optional(freqs, |f| args::each("freqs", f, args::number))? {
        Some(f) => {
            if let Some((name, _)) = grid.iter().find(|(_, v)| v.is_some_and(|v| !v.is_none())) {
                return Err(bad_arg(
                    py,
                    name,
                    "given with freqs",
                    "either freqs or the grid of f_min, f_max and points",
                ));
            }
            f
        }
        None => {
            let number = |name: &str, v: Option<&Bound<'py, PyAny>>, default: f64| {
                args::optional(v, |v| args::number(name, v)).map(|v| v.unwrap_or(default))
            };
            let (lo, hi) = (number("f_min", f_min, 0.1)?, number("f_max", f_max, 25.0)?);
            if hi > 1e4 {
                return Err(bad_arg(py, "f_max", hi, "at most 1e4 [Hz]"));
            }
            let n: usize =
                args::optional(points, |v| args::integer("points", v, "1 to 10000 points"))?
                    .unwrap_or(60);
            kangaroo_experiments::log_spaced(lo, hi, n).map_err(|e| {
                bad_arg(
                    py,
                    "points",
                    format!("f_min {lo}, f_max {hi}, points {n}"),
                    &e.to_string(),
                )
            })?
        }
    };
    if freqs.is_empty() {
        return Err(bad_arg(py, "freqs", "[]", "at least one frequency [Hz]"));
    }
    if let Some(bad) = freqs
        .iter()
        .find(|f| !(f.is_finite() && **f > 0.0 && **f <= 1e4))
    {
        return Err(bad_arg(py, "freqs", bad, "frequencies in (0, 1e4] [Hz]"));
    }
    let seat = crate::simulate::seat_of(py, m, Some(seat))?;
    if let Some(why) = kangaroo_sim::build_vehicle(m)
        .and_then(|b| b.unstable())
        .map_err(|e| crate::errors::from_model(py, &e))?
    {
        return Err(bad_arg(
            py,
            "model",
            "a half car that folds",
            &format!("a half car that stands: {why}"),
        ));
    }
    let rows = kangaroo_sim::vehicle_response(m, speed / 3.6, seat, &freqs)
        .map_err(|e| crate::errors::from_model(py, &e))?;
    let out = pyo3::types::PyDict::new(py);
    for (j, name) in kangaroo_sim::VEHICLE_RESPONSE_COLUMNS.iter().enumerate() {
        let v: Vec<f64> = rows.iter().map(|r| r.0[j]).collect();
        out.set_item(*name, PyArray1::from_vec(py, v))?;
    }
    Ok(out)
}
