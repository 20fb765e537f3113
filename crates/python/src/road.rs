//! `kangaroo.road`: a road profile as a vehicle at a fixed speed sees it, as `kangaroo road`
//! writes it, as numpy arrays.

use crate::args;
use crate::errors::bad_arg;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Most samples one profile may have (as `kangaroo road`).
const MAX_SAMPLES: f64 = 1e7;

/// The profile of `spec` at `speed_kmh` over `duration` seconds every `dt` seconds: a dict
/// of numpy arrays `t_s`, `x_m`, `z_m`, `vz_mps`, `az_mps2` (the columns of `kangaroo road`).
#[pyfunction]
#[pyo3(signature = (spec, speed_kmh, duration, seed, dt))]
pub fn road<'py>(
    py: Python<'py>,
    spec: &str,
    speed_kmh: &Bound<'py, PyAny>,
    duration: &Bound<'py, PyAny>,
    seed: Option<&Bound<'py, PyAny>>,
    dt: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let road = crate::simulate::road_spec(py, spec, seed)?;
    let speed_kmh = args::number("speed_kmh", speed_kmh)?;
    let duration = args::number("duration", duration)?;
    let dt = args::number("dt", dt)?;
    if !(speed_kmh > 0.0 && speed_kmh <= 400.0) {
        return Err(bad_arg(
            py,
            "speed_kmh",
            speed_kmh,
            "a speed in (0, 400] [km/h]",
        ));
    }
    if !(duration > 0.0 && duration <= 1e5) {
        return Err(bad_arg(py, "duration", duration, "a time in (0, 1e5] [s]"));
    }
    if !(dt > 0.0 && dt <= duration && (duration / dt).round() + 1.0 <= MAX_SAMPLES) {
        return Err(bad_arg(
            py,
            "dt",
            dt,
            &format!(
                "a positive interval no longer than duration, giving at most {MAX_SAMPLES:e} samples [s]"
            ),
        ));
    }
    let v = speed_kmh / 3.6;
    let built = road
        .build_for(v, duration)
        .map_err(|e| bad_arg(py, "road", spec, &e.to_string()))?;
    let n = (duration / dt).round() as usize;
    let (t, x, z, vz, az) = py.detach(|| {
        let mut cols: [Vec<f64>; 5] = Default::default();
        for k in 0..=n {
            let t = k as f64 * dt;
            let s = built.sample(t);
            for (c, x) in cols.iter_mut().zip([t, v * t, s.z, s.vz, s.az]) {
                c.push(x);
            }
        }
        let [t, x, z, vz, az] = cols;
        (t, x, z, vz, az)
    });
    let d = PyDict::new(py);
    for (name, col) in [
        ("t_s", t),
        ("x_m", x),
        ("z_m", z),
        ("vz_mps", vz),
        ("az_mps2", az),
    ] {
        d.set_item(name, PyArray1::from_vec(py, col))?;
    }
    Ok(d)
}
