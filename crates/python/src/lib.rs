//! The Python extension module `kangaroo._kangaroo`, wrapped by the pure-Python package
//! `kangaroo` (python/kangaroo): the model, one run, many models' runs in lanes, a road
//! profile, the leg stepped by a learning agent, comparisons, frequency responses, the reproduction and ensembles, with every
//! result as numpy arrays or the dicts the command line writes as JSON.
#![warn(missing_docs)]

mod args;
mod compare;
mod ensemble;
mod episode;
mod errors;
mod evaluate;
mod interrupt;
mod json;
mod model;
mod py_controller;
mod reproduce;
mod response;
mod road;
mod simulate;

use pyo3::prelude::*;

/// The compiled core of the `kangaroo` package; use the package, not this module.
#[pymodule]
fn _kangaroo(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    // numpy's C API is fetched on the first array made, which runs Python code: fetched here,
    // a Ctrl-C that arrives during a later call cannot fall into it (numpy panics on failure).
    let _ = numpy::PyArray1::<f64>::zeros(py, 0, false);
    m.add_class::<model::Model>()?;
    m.add_class::<episode::Episode>()?;
    m.add_function(wrap_pyfunction!(episode::lqr_gain, m)?)?;
    m.add("ModelError", py.get_type::<errors::ModelError>())?;
    m.add("RunError", py.get_type::<errors::RunError>())?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(road::road, m)?)?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    m.add_function(wrap_pyfunction!(response::response, m)?)?;
    m.add_function(wrap_pyfunction!(response::vehicle_response, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(ensemble::ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(ensemble::merge, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(args::check_path, m)?)?;
    m.add_function(wrap_pyfunction!(args::check_count, m)?)?;
    m.add("CHANNELS", kangaroo_sim::COLUMNS.to_vec())?;
    m.add("MEASUREMENTS", py_controller::MEASUREMENTS.to_vec())?;
    m.add("OBSERVATIONS", kangaroo_sim::OBSERVATIONS.to_vec())?;
    m.add(
        "MODES",
        kangaroo_sim::Mode::EVERY
            .iter()
            .map(|m| m.name())
            .collect::<Vec<_>>(),
    )?;
    m.add("STOP_CHECK_SAMPLES", kangaroo_sim::STOP_CHECK_SAMPLES)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
