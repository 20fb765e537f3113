//! `kangaroo._kangaroo.Episode`: the leg a learning agent steps ([`kangaroo_sim::Episode`]),
//! behind `kangaroo.gym.LegEnv` (python/kangaroo/gym.py), which adds Gymnasium's spaces and
//! seeding. Observations and the plant's state come back as numpy arrays.

use crate::args;
use crate::errors::{bad_arg, from_model, from_run, model_error};
use crate::model::Model;
use kangaroo_sim::{EpisodeSettings, Method, ModelError, OBSERVATIONS};
use numpy::{PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PySet, PyString};

/// The leg stepped one controller sample at a time on a seeded ISO 8608 road; use
/// `kangaroo.gym.LegEnv`.
#[pyclass(module = "kangaroo._kangaroo", name = "Episode")]
pub struct Episode {
    inner: kangaroo_sim::Episode,
    /// The last observation that was a state's (kept when a step fails).
    last: [f64; OBSERVATIONS.len()],
}

/// The three numbers of an action: a float64 numpy array, or any sequence of three numbers.
fn action(py: Python<'_>, a: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let bad = |got: String| bad_arg(py, "action", got, "three numbers in [−1, 1]");
    if a.is_none()
        || a.is_instance_of::<PyString>()
        || a.is_instance_of::<PyBytes>()
        || a.is_instance_of::<PyDict>()
        || a.is_instance_of::<PySet>()
    {
        return Err(PyTypeError::new_err(format!(
            "action: expected three numbers in [−1, 1] (a numpy array or a sequence), got {}",
            a.get_type().name()?
        )));
    }
    if let Ok(arr) = a.extract::<PyReadonlyArray1<'_, f64>>() {
        let a = arr.as_array();
        return match a.as_slice() {
            Some(&[x, y, z]) => Ok([x, y, z]),
            _ if a.len() == 3 => Ok([a[0], a[1], a[2]]),
            _ => Err(bad(format!("an array of {} numbers", a.len()))),
        };
    }
    match a.extract::<Vec<f64>>() {
        Ok(v) if v.len() == 3 => Ok([v[0], v[1], v[2]]),
        Ok(v) => Err(bad(format!("{} numbers", v.len()))),
        Err(_) => Err(bad(a
            .repr()
            .map(|r| r.to_string())
            .unwrap_or_else(|_| "an object".into()))),
    }
}

#[pymethods]
impl Episode {
    /// Episodes of `model` on `road` at `speed_kmh` for `duration` [s], with the reward's
    /// weights; `solver_step` [s] (or None) integrates with RK4 at that step instead of the
    /// model's solver.
    #[new]
    #[pyo3(signature = (model, road, speed_kmh, duration, tyre_weight, deflection_weight, stop_margin, termination_penalty, solver_step))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        model: &Bound<'_, Model>,
        road: &str,
        speed_kmh: &Bound<'_, PyAny>,
        duration: &Bound<'_, PyAny>,
        tyre_weight: &Bound<'_, PyAny>,
        deflection_weight: &Bound<'_, PyAny>,
        stop_margin: &Bound<'_, PyAny>,
        termination_penalty: &Bound<'_, PyAny>,
        solver_step: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut m = (*Model::snapshot(model).inner).clone();
        let step = match solver_step {
            Some(h) => Some(args::number("solver_step", h)?),
            None => None,
        };
        if let Some(h) = step {
            m.solver.method = Method::Rk4;
            m.solver.step = h;
        }
        // Each reset draws the road's seed; one in the spec would be silently replaced.
        let keys = road.split_once(':').map_or("", |(_, keys)| keys);
        if keys
            .split(',')
            .any(|kv| kv.split('=').next().map(str::trim) == Some("seed"))
        {
            return Err(bad_arg(
                py,
                "road",
                road,
                "a road without seed=: each reset draws the road's seed (reset(seed=…) makes it reproducible, reset(options={\"road_seed\": n}) replays one)",
            ));
        }
        let settings = EpisodeSettings {
            road: kangaroo_road::RoadSpec::parse(road)
                .map_err(|e| bad_arg(py, "road", road, &e.to_string()))?,
            speed_kmh: args::number("speed_kmh", speed_kmh)?,
            duration_s: args::number("duration", duration)?,
            tyre_weight: args::number("tyre_weight", tyre_weight)?,
            deflection_weight: args::number("deflection_weight", deflection_weight)?,
            stop_margin: args::number("stop_margin", stop_margin)?,
            termination_penalty: args::number("termination_penalty", termination_penalty)?,
        };
        let inner = kangaroo_sim::Episode::new(&m, settings).map_err(|e| match (&e, step) {
            // solver.step comes from solver_step: the message names the argument.
            (ModelError::Invalid { key, allowed, .. }, Some(h))
                if key.starts_with("solver") || allowed.contains("solver.step") =>
            {
                let allowed = format!(
                    "{allowed}; solver_step sets solver.step, with solver.method = \"rk4\" (give a smaller solver_step, or solver_step=None to keep the model's own solver)"
                );
                model_error(
                    py,
                    format!("{e}\n(solver_step = {h} s sets solver.step with solver.method = \"rk4\": give a smaller solver_step, or solver_step=None to keep the model's own solver)"),
                    Some("solver_step"),
                    Some(&h.to_string()),
                    Some(&allowed),
                    None,
                )
            }
            _ => from_model(py, &e),
        })?;
        Ok(Self {
            inner,
            last: [0.0; OBSERVATIONS.len()],
        })
    }

    /// Starts an episode on the road of `seed`; returns the first observation.
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let seed: u64 = args::integer("seed", seed, "a whole number from 0 to 2⁶⁴ − 1")?;
        self.inner.reset(seed).map_err(|e| from_run(py, &e))?;
        self.last = self.inner.observation().map_err(|e| from_run(py, &e))?;
        Ok(PyArray1::from_slice(py, &self.last))
    }

    /// Holds `action` over one controller sample; returns `(observation, reward, terminated,
    /// truncated, why, terms)`, `why` the reason of a termination or None, `terms` the
    /// reward's unweighted terms. After a step that failed the observation is the last
    /// state's.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        f64,
        bool,
        bool,
        Option<String>,
        [f64; 3],
    )> {
        let a = self::action(py, action)?;
        let out = self.inner.step(a).map_err(|e| from_model(py, &e))?;
        match self.inner.observation() {
            Ok(obs) if obs.iter().all(|x| x.is_finite()) => self.last = obs,
            // A step that failed leaves no state to observe: the last one stands.
            Ok(_) | Err(_) if out.terminated.is_some() => {}
            Ok(obs) => {
                let bad = obs
                    .iter()
                    .copied()
                    .find(|x| !x.is_finite())
                    .unwrap_or(f64::NAN);
                return Err(from_run(
                    py,
                    &kangaroo_sim::RunError::NonFinite {
                        quantity: format!("the observation at t = {} s", self.inner.time()),
                        value: bad,
                    },
                ));
            }
            Err(e) => return Err(from_run(py, &e)),
        }
        Ok((
            PyArray1::from_slice(py, &self.last),
            out.reward,
            out.terminated.is_some(),
            out.truncated,
            out.terminated,
            out.terms,
        ))
    }

    /// The commands [N] an action gives, clipped as a step clips it.
    fn commands(&self, py: Python<'_>, action: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
        let a = self::action(py, action)?;
        self.inner.commands(a).map_err(|e| from_model(py, &e))
    }

    /// The plant's state as the `lqr` mode reads it: `(x, road_z)`, `x` the deviations of the
    /// independent coordinates from rest, their rates and the pressure deviations [bar].
    fn plant_state<'py>(&mut self, py: Python<'py>) -> PyResult<(Bound<'py, PyArray1<f64>>, f64)> {
        let s = self.inner.plant_state().map_err(|e| from_run(py, &e))?;
        Ok((PyArray1::from_slice(py, &s.x[..s.len]), s.road_z))
    }

    /// The muscles' command ranges at rest, `[[min, max]] * 3` [N] (foot, calf, thigh).
    #[getter]
    fn command_range<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let r = self.inner.command_range();
        PyArray2::from_vec2(py, r.map(|x| x.to_vec()).as_ref()).expect("rows of two")
    }

    /// Steps of an episode.
    #[getter]
    fn steps(&self) -> u64 {
        self.inner.steps()
    }

    /// Steps taken in this episode.
    #[getter]
    fn step_count(&self) -> u64 {
        self.inner.step_count()
    }

    /// Simulated time [s].
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }
}

/// `model`'s `lqr` gain: `(K, T, states)`, the commands `u = −K (x − T z_r)` [N] on the state of
/// `Episode.plant_state()`.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn lqr_gain<'py>(
    py: Python<'py>,
    model: &Bound<'py, Model>,
) -> PyResult<(
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Vec<String>,
)> {
    let m = Model::snapshot(model);
    let g = kangaroo_sim::lqr_gain(&m.inner).map_err(|e| from_model(py, &e))?;
    let rows: Vec<Vec<f64>> =
        g.k.row_iter()
            .map(|r| r.iter().copied().collect())
            .collect();
    Ok((
        PyArray2::from_vec2(py, &rows).expect("rows of one length"),
        PyArray1::from_vec(py, g.road_shift),
        g.states,
    ))
}
