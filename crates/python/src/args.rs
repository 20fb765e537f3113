//! The arguments of the package's functions, read from Python by one rule for each kind, so
//! that no function converts silently: a flag is a `bool` (not a str or an int), a whole
//! number an `int` (not a float or a bool), a number an `int` or a `float` (not a bool or a
//! str), and a path a non-empty `str` or `os.PathLike`. numpy's scalars count as the Python
//! type they stand for. A value of the wrong type is a `TypeError`, one of the right type out of
//! range a [`ModelError`](crate::errors::ModelError); both name the argument, its value and
//! what to give.

use crate::errors::bad_arg;
use pyo3::exceptions::{PyOverflowError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyString};
use std::path::PathBuf;

/// What a `threads` argument takes.
pub const THREADS: &str = "a number of threads: a whole number of 0 or more";

/// The type name and `repr` of `v`, as the messages show them.
fn describe(v: &Bound<'_, PyAny>) -> (String, String) {
    let ty = v
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "object".into());
    let repr = v
        .repr()
        .map(|r| r.to_string())
        .unwrap_or_else(|_| "?".into());
    (ty, repr)
}

/// Whether `v` is a Python `bool` or a numpy `bool_`.
fn is_bool(v: &Bound<'_, PyAny>) -> bool {
    if v.is_instance_of::<PyBool>() {
        return true;
    }
    let ty = v.get_type();
    let module = ty.module().map(|m| m.to_string()).unwrap_or_default();
    let name = ty.name().map(|n| n.to_string()).unwrap_or_default();
    module == "numpy" && (name == "bool_" || name == "bool")
}

/// The `TypeError` of an argument `name` whose value `v` is not a `what`: `fix` says what to
/// give instead.
fn wrong_type(name: &str, v: &Bound<'_, PyAny>, what: &str, fix: &str) -> PyErr {
    let (ty, repr) = describe(v);
    PyTypeError::new_err(format!("`{name}` = {repr} is a {ty}, not {what}: {fix}"))
}

/// A flag: `True` or `False` (or a numpy bool), nothing that merely has a truth value.
pub fn flag(name: &str, v: &Bound<'_, PyAny>) -> PyResult<bool> {
    if is_bool(v) {
        return v.is_truthy();
    }
    Err(wrong_type(name, v, "a bool", "give True or False"))
}

/// A number: an `int` or a `float` (or a numpy number), not a bool or a str.
pub fn number(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    let fix = "give a number (an int or a float)";
    if is_bool(v) || v.is_instance_of::<PyString>() {
        return Err(wrong_type(name, v, "a number", fix));
    }
    v.extract::<f64>()
        .map_err(|_| wrong_type(name, v, "a number", fix))
}

/// A whole number: an `int` (or a numpy integer), not a float (even 2.0) or a bool; one out
/// of the range of `T` is refused with `allowed`, what the argument takes.
pub fn integer<T: TryFrom<i128>>(name: &str, v: &Bound<'_, PyAny>, allowed: &str) -> PyResult<T> {
    let py = v.py();
    let fix = "only whole numbers are allowed; give an int (e.g. round(x) of a float x)";
    if is_bool(v) {
        return Err(wrong_type(name, v, "an integer", fix));
    }
    let out_of_range = || bad_arg(py, name, describe(v).1, allowed);
    match v.extract::<i128>() {
        Ok(x) => T::try_from(x).map_err(|_| out_of_range()),
        Err(e) if e.is_instance_of::<PyOverflowError>(py) => Err(out_of_range()),
        Err(_) => Err(wrong_type(name, v, "an integer", fix)),
    }
}

/// Each item of the sequence `v` read by `item` (named `name` in its messages).
pub fn each<'py, T>(
    name: &str,
    v: &Bound<'py, PyAny>,
    item: impl Fn(&str, &Bound<'py, PyAny>) -> PyResult<T>,
) -> PyResult<Vec<T>> {
    if v.is_instance_of::<PyString>() {
        return Err(wrong_type(
            name,
            v,
            "a sequence of values",
            "give a list, e.g. [1, 2, 3]",
        ));
    }
    v.try_iter()
        .map_err(|_| wrong_type(name, v, "a sequence", "give a list, e.g. [1, 2, 3]"))?
        .map(|x| item(name, &x?))
        .collect()
}

/// A path: a `str` or `os.PathLike`, not empty. An empty path would silently mean the current
/// directory (a study or report written among whatever is there); `"."` says so explicitly.
pub fn path(name: &str, v: &Bound<'_, PyAny>) -> PyResult<PathBuf> {
    let p: PathBuf = v.extract().map_err(|_| {
        wrong_type(
            name,
            v,
            "a path",
            "give a str or os.PathLike (e.g. pathlib.Path)",
        )
    })?;
    if p.as_os_str().is_empty() {
        return Err(bad_arg(
            v.py(),
            name,
            "''",
            "a directory path, e.g. \"study\" (an empty path would be the current directory: give \".\" for that)",
        ));
    }
    Ok(p)
}

/// `None` as `None`, any other value read by `read`.
pub fn optional<'py, T>(
    v: Option<&Bound<'py, PyAny>>,
    read: impl FnOnce(&Bound<'py, PyAny>) -> PyResult<T>,
) -> PyResult<Option<T>> {
    v.filter(|v| !v.is_none()).map(read).transpose()
}

/// A path read by [`path`], for the package's pure-Python parts (`kangaroo.dask`) that write
/// into one: the same check as every function of the extension.
#[pyfunction]
#[pyo3(name = "_path")]
pub fn check_path(name: &str, value: &Bound<'_, PyAny>) -> PyResult<PathBuf> {
    path(name, value)
}

/// A whole number of at least `min`, read by [`integer`], for the package's pure-Python parts.
#[pyfunction]
#[pyo3(name = "_count")]
pub fn check_count(name: &str, value: &Bound<'_, PyAny>, min: u64) -> PyResult<u64> {
    let allowed = format!("a whole number of at least {min}");
    let n: u64 = integer(name, value, &allowed)?;
    if n < min {
        return Err(bad_arg(value.py(), name, n, &allowed));
    }
    Ok(n)
}
