//! Errors across the boundary: every library error becomes a Python exception that names the
//! key, the value and what is allowed, as the command line's messages do.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    kangaroo,
    ModelError,
    PyValueError,
    "A model, scenario or study input that cannot be used.\n\n\
     Attributes: `key` (the dotted key or argument), `value` (as given, or None), `allowed` \
     (what is accepted) and `suggestion` (the nearest valid key, or None)."
);
pyo3::create_exception!(
    kangaroo,
    RunError,
    PyRuntimeError,
    "A run that started but could not finish (divergence, loop closure, step size).\n\n\
     Attribute `t`: the simulated time of the failure [s], or None."
);

/// A [`ModelError`] with its attributes set.
pub fn model_error(
    py: Python<'_>,
    message: String,
    key: Option<&str>,
    value: Option<&str>,
    allowed: Option<&str>,
    suggestion: Option<&str>,
) -> PyErr {
    let err = ModelError::new_err(message);
    let v = err.value(py);
    // Setting an attribute on a fresh exception instance does not fail.
    let _ = v.setattr("key", key);
    let _ = v.setattr("value", value);
    let _ = v.setattr("allowed", allowed);
    let _ = v.setattr("suggestion", suggestion);
    err
}

/// A simulation-layer model error as a Python exception.
pub fn from_model(py: Python<'_>, e: &kangaroo_sim::ModelError) -> PyErr {
    use kangaroo_sim::ModelError as E;
    let msg = e.to_string();
    match e {
        E::UnknownKey {
            key,
            suggestion,
            valid,
        } => model_error(py, msg, Some(key), None, Some(valid), suggestion.as_deref()),
        E::Set { set, why } => model_error(py, msg, Some(set), None, Some(why), None),
        E::Invalid {
            key,
            value,
            allowed,
        } => model_error(py, msg, Some(key), Some(value), Some(allowed), None),
        E::Road { spec, message } => {
            model_error(py, msg, Some("road"), Some(spec), Some(message), None)
        }
        E::Toml { origin, message } => {
            model_error(py, msg, Some(origin), None, Some(message), None)
        }
        E::TooMuchWork {
            product,
            limit,
            fix,
        } => model_error(
            py,
            msg,
            Some("duration"),
            Some(product),
            Some(&format!("at most {limit}: {fix}")),
            None,
        ),
        E::UnstableStart(_) => model_error(
            py,
            msg,
            Some("allow_unstable"),
            None,
            Some("a stable start, or allow_unstable=True"),
            None,
        ),
        E::Mechanics(_) => model_error(py, msg, Some("leg"), None, None, None),
    }
}

/// A run error as a Python exception ([`RunError::Interrupted`](kangaroo_sim::RunError) is
/// handled by the caller, which knows why it stopped).
pub fn from_run(py: Python<'_>, e: &kangaroo_sim::RunError) -> PyErr {
    use kangaroo_sim::RunError as E;
    let t = match e {
        E::Model(m) => return from_model(py, m),
        E::NonFinite { .. } => return RunError::new_err(e.to_string()),
        E::Mechanics { t, .. }
        | E::Diverged { t, .. }
        | E::StepTooSmall { t, .. }
        | E::WorkLimit { t, .. }
        | E::Interrupted { t, .. } => *t,
    };
    let err = RunError::new_err(e.to_string());
    let _ = err.value(py).setattr("t", t);
    err
}

/// A study error: bad input is a [`ModelError`], a file that cannot be read or written an
/// `OSError`.
pub fn from_study(py: Python<'_>, e: &kangaroo_study::StudyError) -> PyErr {
    use kangaroo_study::StudyError as E;
    let msg = e.to_string();
    match e {
        E::Input { flag, value, why } => {
            model_error(py, msg, Some(&argument(flag)), Some(value), Some(why), None)
        }
        E::Merge { dir, why } => model_error(
            py,
            msg,
            Some("merge"),
            Some(&dir.display().to_string()),
            Some(why),
            None,
        ),
        E::Io { .. } => pyo3::exceptions::PyOSError::new_err(msg),
        E::Interrupted { .. } | E::NoneSucceeded { .. } => RunError::new_err(msg),
    }
}

/// The argument names of command-line flags: `--f-max` → `f_max`, `--a/--b` → `a/b`.
fn argument(flag: &str) -> String {
    flag.split('/')
        .map(|f| f.trim_start_matches("--").replace('-', "_"))
        .collect::<Vec<_>>()
        .join("/")
}

/// A reproduction, comparison or response error: bad input is a [`ModelError`] naming the
/// argument, a failed run a [`RunError`], a file that cannot be written an `OSError`.
pub fn from_report(py: Python<'_>, e: &kangaroo_report::ReportError) -> PyErr {
    use kangaroo_report::ReportError as E;
    let msg = e.to_string();
    match e {
        E::Model(m) => from_model(py, m),
        E::Input {
            flag,
            value,
            allowed,
        } => model_error(
            py,
            msg,
            Some(&argument(flag)),
            Some(value),
            Some(allowed),
            None,
        ),
        E::Config {
            field,
            value,
            allowed,
        } => model_error(py, msg, Some(field), Some(value), Some(allowed), None),
        E::Run { .. } | E::Baseline(_) | E::Mechanics { .. } | E::Interrupted => {
            RunError::new_err(msg)
        }
        E::Io { .. } => pyo3::exceptions::PyOSError::new_err(msg),
        E::Road(_) | E::Reference { .. } | E::Plot { .. } => PyRuntimeError::new_err(msg),
    }
}

/// A bad argument of a Python function, as a [`ModelError`].
pub fn bad_arg(py: Python<'_>, key: &str, value: impl ToString, allowed: &str) -> PyErr {
    let value = value.to_string();
    model_error(
        py,
        format!("`{key}` = {value} is not allowed: expected {allowed}"),
        Some(key),
        Some(&value),
        Some(allowed),
        None,
    )
}

/// A Rust error with no better home, as a `RuntimeError`.
pub fn runtime(e: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(e.to_string())
}
