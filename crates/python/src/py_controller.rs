//! A controller written in Python: an object with `update(t, measurements) -> [f_foot,
//! f_calf, f_thigh]`, called once per controller sample. Its commands are held (zero-order
//! hold) and realised by the muscles exactly as a built-in active mode's (`PamBank`), through
//! the [`Controller`] trait.

use kangaroo_control::{Commands, Controller, Sensors};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The names of the measurements handed to `update`, as in `Sensors` (SI units): the body's
/// and wheel's motion, each muscle's actual gauge pressure (the commanded one under
/// `pam.dynamics = "ideal"`, the lagged one under `lag`, the chamber's under `valve`) and the
/// supply's gauge pressure (the reservoir's under `valve`, its set pressure otherwise).
///
/// With a look-ahead sensor (`[preview]`, `preview.distance_m` > 0) three more:
/// `preview_heights_m` (a list of the road heights ahead of the tyre), `preview_start_m` (how
/// far ahead the first one is: 0, or −v·delay for a delayed reading) and `preview_spacing_m`.
pub const MEASUREMENTS: [&str; 9] = kangaroo_sim::MEASUREMENTS;

/// The Python object behind the [`Controller`] trait. The first error its `update` raises (or
/// a return value that is not three finite numbers) is kept, the commands fall to zero, and
/// [`PyController::failed`] raises the flag that asks the run to stop.
pub struct PyController {
    object: Py<PyAny>,
    error: Option<PyErr>,
    failed: Arc<AtomicBool>,
}

impl PyController {
    /// Wraps `object`, which must have a callable `update`.
    pub fn new(object: &Bound<'_, PyAny>) -> PyResult<Self> {
        let update = object.getattr("update").map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "controller {}: expected an object with a method update(t, measurements) -> [f_foot, f_calf, f_thigh]",
                object.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        if !update.is_callable() {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "controller.update is not callable",
            ));
        }
        Ok(Self {
            object: object.clone().unbind(),
            error: None,
            failed: Arc::default(),
        })
    }

    /// Raised once `update` has failed: the run should stop.
    pub fn failed(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.failed)
    }

    /// The error `update` raised, if any.
    pub fn take_error(&mut self) -> Option<PyErr> {
        self.error.take()
    }

    fn call(&self, py: Python<'_>, s: &Sensors) -> PyResult<Commands> {
        let m = PyDict::new(py);
        for (k, v) in MEASUREMENTS.iter().zip(kangaroo_sim::measurements(s)) {
            m.set_item(k, v)?;
        }
        if !s.preview.is_empty() {
            m.set_item("preview_heights_m", s.preview.heights.to_vec())?;
            m.set_item("preview_start_m", s.preview.start)?;
            m.set_item("preview_spacing_m", s.preview.spacing)?;
        }
        let out = self.object.bind(py).call_method1("update", (s.t, m))?;
        let f: Vec<f64> = out.extract().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "controller.update at t = {} s returned {}: expected three forces [f_foot, f_calf, f_thigh] in N",
                s.t,
                out.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        match f.as_slice() {
            [a, b, c] if f.iter().all(|x| x.is_finite()) => Ok([*a, *b, *c]),
            _ => Err(crate::errors::bad_arg(
                py,
                "controller.update",
                format!("{f:?} at t = {} s", s.t),
                "three finite forces [f_foot, f_calf, f_thigh] in N",
            )),
        }
    }
}

impl Controller for PyController {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        if self.error.is_some() {
            return [0.0; 3];
        }
        match Python::attach(|py| self.call(py, sensors)) {
            Ok(c) => c,
            Err(e) => {
                self.error = Some(e);
                self.failed.store(true, Ordering::Relaxed);
                [0.0; 3]
            }
        }
    }
}
