//! Ctrl-C during a run: every [`kangaroo_sim::run::STOP_CHECK_SAMPLES`] controller samples the
//! run, which holds no GIL, takes it for a moment to let Python run its signal handlers; a
//! raised `KeyboardInterrupt` (or any error a handler raises) stops the run and is re-raised
//! when the run returns.

use pyo3::prelude::*;
use std::sync::Mutex;

/// The first error a signal handler raised during a run.
#[derive(Default)]
pub struct Interrupt {
    raised: Mutex<Option<PyErr>>,
}

impl Interrupt {
    /// Runs Python's pending signal handlers; `true` when one raised (the run should stop).
    pub fn check(&self) -> bool {
        Python::attach(|py| match py.check_signals() {
            Ok(()) => false,
            Err(e) => {
                if let Ok(mut r) = self.raised.lock() {
                    r.get_or_insert(e);
                }
                true
            }
        })
    }

    /// The error a signal handler raised, if any.
    pub fn take(&self) -> Option<PyErr> {
        self.raised.lock().ok().and_then(|mut r| r.take())
    }
}
