//! Serialisable values as Python objects, through the standard `json` module: the dicts hold
//! exactly what the command line writes as JSON.

use pyo3::prelude::*;

/// `value` as the Python object `json.loads` makes of its JSON text.
pub fn to_py<'py>(py: Python<'py>, value: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(crate::errors::runtime)?;
    py.import("json")?.call_method1("loads", (text,))
}
