//! `kangaroo.response`: the stepped-sine frequency response of systems, as `kangaroo response`
//! (`kangaroo_report::response`), returned as the `response.json` content.

use crate::errors::{bad_arg, from_report};
use crate::interrupt::cancellable;
use crate::model::Model;
use kangaroo_report::figures::draw::Axes;
use kangaroo_report::{Frequencies, ResponseRequest, SweepMethod, response as sweep};
use pyo3::prelude::*;
use std::path::PathBuf;

/// Sweeps `systems`; see `kangaroo.response`. Writes the CLI's files into `out` when given;
/// returns the `response.json` content.
#[pyfunction]
#[pyo3(signature = (model, systems, f_min, f_max, points, freqs, amplitude, method, threads, model_solver, linear_frequency, out))]
#[allow(clippy::too_many_arguments)]
pub fn response<'py>(
    py: Python<'py>,
    model: &Model,
    systems: String,
    f_min: f64,
    f_max: f64,
    points: usize,
    freqs: Option<Vec<f64>>,
    amplitude: f64,
    method: &str,
    threads: Option<usize>,
    model_solver: bool,
    linear_frequency: bool,
    out: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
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
        amplitude_m: amplitude,
        method,
        threads,
        progress: false,
        model_solver,
    };
    let (model, config) = request
        .prepare(&model.inner)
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
