//! `kangaroo.Model`: the paper's model, a model file and `set` overrides, resolved by
//! `kangaroo_sim::Model::resolve` exactly as the command line's `--model` and `--set`.
//!
//! The resolved model is shared, never changed in place: `set` makes a new one, and a run
//! takes a [`Model::snapshot`] before it releases the GIL, so that a model another thread
//! changes meanwhile leaves the run as it started (copy on write).

use crate::errors::{bad_arg, from_model};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::sync::Arc;

/// A simulation model: the embedded paper model, optionally a model file, then `set`
/// overrides, validated at each step.
#[pyclass(module = "kangaroo._kangaroo", name = "Model", from_py_object)]
#[derive(Clone)]
pub struct Model {
    /// The model file as `(name, text)`.
    pub(crate) file: Option<(String, String)>,
    /// `dotted.key=value` overrides, in order.
    pub(crate) sets: Vec<String>,
    /// The resolved model, shared by the runs that took a snapshot of it.
    pub(crate) inner: Arc<kangaroo_sim::Model>,
    /// Over the embedded half car ([`Model::half_car`]).
    pub(crate) half_car: bool,
}

impl Model {
    /// The model as it is now, for a run: its borrow ends here, so that `set` on another
    /// thread (or in a Python controller) works while the run goes on with this snapshot.
    pub(crate) fn snapshot(model: &Bound<'_, Self>) -> Self {
        model.borrow().clone()
    }

    /// An error naming `method` when the model is a half car, whose `method` is the command
    /// line's for now.
    fn quarter_leg(&self, py: Python<'_>, method: &str) -> PyResult<()> {
        if self.inner.vehicle.is_none() {
            return Ok(());
        }
        Err(crate::errors::model_error(
            py,
            format!(
                "Model.{method}() is the quarter leg's; a half car's is `kangaroo --vehicle half-car {}` on the command line",
                if method == "modes" {
                    "modes"
                } else {
                    "model --resolved"
                }
            ),
            Some("vehicle"),
            Some("a half car"),
            Some("a quarter leg (a model without [vehicle])"),
            None,
        ))
    }

    fn resolve(
        py: Python<'_>,
        file: Option<(String, String)>,
        sets: Vec<String>,
        half_car: bool,
    ) -> PyResult<Self> {
        let inner = kangaroo_sim::Model::resolve_vehicle(
            file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
            &sets,
            half_car,
        )
        .map_err(|e| from_model(py, &e))?;
        Ok(Self {
            file,
            sets,
            inner: Arc::new(inner),
            half_car,
        })
    }
}

#[pymethods]
impl Model {
    /// The paper's model (the embedded `models/paper.toml`).
    #[new]
    fn new(py: Python<'_>) -> PyResult<Self> {
        Self::resolve(py, None, Vec::new(), false)
    }

    /// The embedded half car (`models/half-car.toml`, as `--vehicle half-car`): two of the
    /// paper's legs under a body that heaves and pitches; `simulate` runs it passive.
    #[staticmethod]
    fn half_car(py: Python<'_>) -> PyResult<Self> {
        Self::resolve(py, None, Vec::new(), true)
    }

    /// Whether the model is a vehicle (a `[vehicle]` section: the half car).
    #[getter]
    fn is_vehicle(&self) -> bool {
        self.inner.vehicle.is_some()
    }

    /// A model file (TOML, or JSON as `kangaroo model --format json` and `summary.json`
    /// write it) on top of the paper's model, as `--model path`; it sets only the keys it
    /// changes.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        // The same OSError subclass (FileNotFoundError, PermissionError…), naming the file.
        let text = kangaroo_sim::read_text(&path).map_err(|e| {
            std::io::Error::new(e.kind(), format!("reading {}: {e}", path.display()))
        })?;
        Self::resolve(
            py,
            Some((path.display().to_string(), text)),
            Vec::new(),
            false,
        )
    }

    /// The same as `Model.from_file(path)`, kept under its older name (it reads JSON model
    /// files too, not only TOML).
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        Self::from_file(py, path)
    }

    /// Sets one key, as `--set key=value` does (same keys, validation and did-you-mean);
    /// returns the model, so calls chain. On error the model is unchanged. A run already
    /// under way (on another thread) keeps the model it started with.
    fn set<'py>(
        mut slf: PyRefMut<'py, Self>,
        key: &str,
        value: &Bound<'py, PyAny>,
    ) -> PyResult<PyRefMut<'py, Self>> {
        let py = slf.py();
        let mut sets = slf.sets.clone();
        let set = format!("{key}={}", toml_literal(key, value)?);
        for note in kangaroo_sim::set_notes(std::slice::from_ref(&set)) {
            PyErr::warn(
                py,
                &py.get_type::<pyo3::exceptions::PyUserWarning>(),
                &std::ffi::CString::new(note.trim_start_matches("note: ")).unwrap_or_default(),
                1,
            )?;
        }
        sets.push(set);
        let next = Self::resolve(py, slf.file.clone(), sets, slf.half_car)?;
        *slf = next;
        Ok(slf)
    }

    /// The `set` overrides given so far, as `dotted.key=value` strings.
    #[getter]
    fn sets(&self) -> Vec<String> {
        self.sets.clone()
    }

    /// The resolved model as a dict, with the solved static balance under `equilibrium`
    /// (what `kangaroo model --resolved --format json` prints).
    fn resolved<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.quarter_leg(py, "resolved")?;
        let (_, eq) = kangaroo_sim::build_leg(&self.inner).map_err(|e| from_model(py, &e))?;
        let mut value = serde_json::to_value(&*self.inner).map_err(crate::errors::runtime)?;
        value["equilibrium"] = serde_json::to_value(&eq).map_err(crate::errors::runtime)?;
        crate::json::to_py(py, &value)
    }

    /// The resolved model as TOML text (loads back with `Model.from_file`).
    fn to_toml(&self) -> String {
        self.inner.to_toml()
    }

    /// Linearised modes at the static equilibrium (`kangaroo modes`): a dict with `coords`
    /// (names of the independent coordinates), numpy arrays `frequency_hz`, `damping_ratio`,
    /// `undamped_hz` (one per mode, by ascending undamped frequency), `shapes` (modes ×
    /// coordinates, largest entry ±1), `eigenvalues` (complex, of the state matrix), the
    /// reduced `mass`, `stiffness` and `damping` matrices, and `stable`.
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.quarter_leg(py, "modes")?;
        let (leg, _) = kangaroo_sim::build_leg(&self.inner).map_err(|e| from_model(py, &e))?;
        let m = kangaroo_mechanics::modes(&leg.system)
            .map_err(|e| from_model(py, &kangaroo_sim::ModelError::Mechanics(e)))?;
        let d = PyDict::new(py);
        let col = |f: fn(&kangaroo_mechanics::VibrationMode) -> f64| {
            PyArray1::from_vec(py, m.modes.iter().map(f).collect())
        };
        d.set_item("coords", m.coords.clone())?;
        d.set_item("frequency_hz", col(|v| v.frequency_hz))?;
        d.set_item("damping_ratio", col(|v| v.damping_ratio))?;
        d.set_item("undamped_hz", col(|v| v.undamped_hz))?;
        let shapes: Vec<Vec<f64>> = m.modes.iter().map(|v| v.shape.clone()).collect();
        d.set_item("shapes", matrix(py, &shapes)?)?;
        let eig = py.import("numpy")?.call_method1(
            "array",
            (m.eigenvalues
                .iter()
                .map(|&(re, im)| num_complex(py, re, im))
                .collect::<PyResult<Vec<_>>>()?,),
        )?;
        d.set_item("eigenvalues", eig)?;
        d.set_item("mass", matrix(py, &m.mass)?)?;
        d.set_item("stiffness", matrix(py, &m.stiffness)?)?;
        d.set_item("damping", matrix(py, &m.damping)?)?;
        d.set_item("stable", m.stable)?;
        Ok(d)
    }

    /// How an upward force on the body is shared between the three muscle lines, as the
    /// skyhook, groundhook and hybrid modes share theirs (`kangaroo_sim::body_force_allocation`):
    /// a dict with `lines` (`["foot", "calf", "thigh"]`, the order of a controller's commands)
    /// and two numpy arrays, one entry per line, at the static posture at rest:
    ///
    /// - `leverage` g [N/N]: the upward force on the body height `z_body` that one newton of
    ///   tension on the line gives (by virtual work `−∂l/∂z_body`, the loop closed: a line
    ///   that shortens as the body rises pulls it up). Tension is positive, a line pulls. In
    ///   the paper's leg the foot's is positive, the calf's and thigh's negative.
    /// - `tension_per_newton` a [N/N]: the tension of each line per newton of upward body
    ///   force, `a = g / Σ g²`, the least-squares tensions that give it (`g · a = 1`): a body
    ///   force F upward (F > 0) is the tensions `F a`, which pull the body up by `F`. A
    ///   controller's command `F a` asks for that body force, as a change around the bias
    ///   tension.
    ///
    /// A variant without a body height coordinate, or a leg whose lines cannot move the body,
    /// is a `ModelError`.
    fn allocation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let leverage = kangaroo_sim::line_leverage(&self.inner).map_err(|e| from_model(py, &e))?;
        let tension =
            kangaroo_sim::body_force_allocation(&self.inner).map_err(|e| from_model(py, &e))?;
        let d = PyDict::new(py);
        d.set_item("lines", ["foot", "calf", "thigh"])?;
        d.set_item("leverage", PyArray1::from_slice(py, &leverage))?;
        d.set_item("tension_per_newton", PyArray1::from_slice(py, &tension))?;
        Ok(d)
    }

    /// A model from the file and overrides that made it (what pickling keeps).
    #[staticmethod]
    #[pyo3(signature = (file, sets, half_car = false))]
    fn _from_parts(
        py: Python<'_>,
        file: Option<(String, String)>,
        sets: Vec<String>,
        half_car: bool,
    ) -> PyResult<Self> {
        Self::resolve(py, file, sets, half_car)
    }

    /// Pickling (a model sent to Dask workers or to `multiprocessing`): the model file's
    /// name and text and the overrides, resolved again on loading.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let me = slf.borrow();
        let args = (me.file.clone(), me.sets.clone(), me.half_car)
            .into_pyobject(py)?
            .into_any();
        Ok((slf.get_type().getattr("_from_parts")?, args))
    }

    fn __repr__(&self) -> String {
        match (&self.file, self.sets.is_empty(), self.half_car) {
            (None, true, false) => "kangaroo.Model()  # the paper's model".into(),
            (None, true, true) => "kangaroo.Model.half_car()  # the embedded half car".into(),
            (file, _, half_car) => format!(
                "kangaroo.Model(file={:?}, sets={:?}{})",
                file.as_ref().map(|f| f.0.as_str()),
                self.sets,
                if half_car { ", half_car=True" } else { "" }
            ),
        }
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

/// Rows of equal length as a 2-D array (an empty one has shape (0, 0)).
fn matrix<'py>(py: Python<'py>, rows: &[Vec<f64>]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    if rows.is_empty() {
        return Ok(PyArray2::zeros(py, [0, 0], false));
    }
    PyArray2::from_vec2(py, rows).map_err(crate::errors::runtime)
}

fn num_complex<'py>(py: Python<'py>, re: f64, im: f64) -> PyResult<Bound<'py, PyAny>> {
    py.import("builtins")?.getattr("complex")?.call1((re, im))
}

/// A Python value as the TOML literal `--set` reads: bool, int, float, str, or a list or
/// tuple of them.
fn toml_literal(key: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    let py = v.py();
    if v.is_instance_of::<PyBool>() {
        return Ok(if v.extract::<bool>()? {
            "true"
        } else {
            "false"
        }
        .into());
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(v.str()?.to_string());
    }
    if v.is_instance_of::<PyFloat>() {
        let x: f64 = v.extract()?;
        return Ok(if x.is_nan() {
            "nan".into()
        } else if x.is_infinite() {
            if x > 0.0 { "inf" } else { "-inf" }.into()
        } else {
            format!("{x:?}")
        });
    }
    if v.is_instance_of::<PyString>() {
        let s: String = v.extract()?;
        // A number with a unit (`"3bar"`) is read as `--set` reads it, converted to the key's unit.
        if kangaroo_sim::has_unit(&s) {
            return Ok(s);
        }
        return serde_json::to_string(&s).map_err(crate::errors::runtime);
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<String> = v
            .try_iter()?
            .map(|x| toml_literal(key, &x?))
            .collect::<PyResult<_>>()?;
        return Ok(format!("[{}]", items.join(", ")));
    }
    if let Ok(x) = v.extract::<f64>() {
        // numpy scalars and other numbers.
        return toml_literal(key, &PyFloat::new(py, x).into_any());
    }
    Err(bad_arg(
        py,
        key,
        v.repr()?.to_string(),
        "a bool, int, float, str, or a list of them",
    ))
}
