//! The gains of the `lqr` and `lqr-observer` modes, computed from the model: the leg with its
//! muscles linearised ([`LinearPlant::of_model`]), the `[lqr]` weights as a quadratic cost on its
//! outputs and commands, the regulator from the Riccati equation and the observer from its dual.
//!
//! With `z = W^½ [a, F_t, s]` the weighted outputs (rows [`BODY_ACC`], [`TYRE_LOAD`],
//! [`DEFLECTION`] of `y = C ξ + D u`), the cost `zᵀz + r uᵀu` is `ξᵀ Q ξ + 2 ξᵀ N u + uᵀ R u`
//! with `Q = Cᵀ W C`, `N = Cᵀ W D`, `R = r I + Dᵀ W D` (Anderson and Moore 1990, §3.4).
//!
//! The observer is of the leg's mechanics alone ([`LinearPlant::of_model`] without muscles:
//! positions and rates, the line tensions as inputs), driven by the muscles' tensions as load
//! cells read them; the pressures, the rest of the regulator's state, are measured. Its process
//! noise is the road velocity, intensity `road_noise`, entering by `E`
//! and, through the tyre's damping, straight into the measured acceleration by `F`; its
//! measurement noise has intensity `σ² T_s` per sensor (white noise of standard deviation `σ`
//! per sample). The Kalman gain is `L = Kᵀ` of the dual problem
//! `(Aᵀ, C_mᵀ, E W Eᵀ, V + F_m W F_mᵀ, E W F_mᵀ)` (correlated process and measurement noise).

use crate::error::ModelError;
use crate::linearise::{BODY_ACC, DEFLECTION, LinearPlant, TYRE_LOAD};
use crate::lqr_settings::LqrSettings;
use crate::model::Model;
use kangaroo_control::{
    Care, ControlError, Lq, Lqr, LqrObserver, OBSERVER_MEASUREMENTS, ObserverMatrices,
    StateFeedback, care,
};
use nalgebra::DMatrix;

/// The measured outputs of `lqr-observer`, rows of the linearisation's outputs.
pub const MEASURED: [usize; OBSERVER_MEASUREMENTS] = [BODY_ACC, DEFLECTION];

/// The weighted outputs, rows of the linearisation's outputs.
pub const WEIGHTED: [usize; 3] = [BODY_ACC, TYRE_LOAD, DEFLECTION];

/// Rows `rows` of `m`.
fn rows(m: &DMatrix<f64>, rows: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), m.ncols(), |i, j| m[(rows[i], j)])
}

/// The regulator of `plant` for the weights of `s`.
pub fn regulator(plant: &LinearPlant, s: &LqrSettings) -> Result<Care, ControlError> {
    let w = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        s.acc_weight,
        s.tyre_load_weight,
        s.deflection_weight,
    ]));
    let c = rows(&plant.c, &WEIGHTED);
    let d = rows(&plant.d, &WEIGHTED);
    let q = c.transpose() * &w * &c;
    let n = c.transpose() * &w * &d;
    let r = DMatrix::identity(3, 3) * s.force_weight + d.transpose() * &w * &d;
    care(&Lq {
        a: &plant.a,
        b: &plant.b,
        q: &q,
        r: &r,
        n: Some(&n),
    })
}

/// The steady-state Kalman gain `L` (nx × 2) of `plant` measured by [`MEASURED`], sampled every
/// `ts` [s].
pub fn kalman_gain(
    plant: &LinearPlant,
    s: &LqrSettings,
    ts: f64,
) -> Result<DMatrix<f64>, ControlError> {
    let cm = rows(&plant.c, &MEASURED);
    let fm = rows(&plant.f, &MEASURED);
    let w = s.road_noise;
    let v = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        s.acc_noise_std.powi(2) * ts,
        s.deflection_noise_std.powi(2) * ts,
    ]));
    let q = &plant.e * plant.e.transpose() * w;
    let r = v + &fm * fm.transpose() * w;
    let n = &plant.e * fm.transpose() * w;
    let at = plant.a.transpose();
    let ct = cm.transpose();
    let dual = care(&Lq {
        a: &at,
        b: &ct,
        q: &q,
        r: &r,
        n: Some(&n),
    })?;
    Ok(dual.k.transpose())
}

/// The observer of `plant` with gain `l`, discretised for inputs held over `ts` [s] (module
/// [`kangaroo_control::LqrObserver`]); its inputs are `plant`'s commands.
pub fn observer_matrices(plant: &LinearPlant, l: &DMatrix<f64>, ts: f64) -> ObserverMatrices {
    let nx = plant.nx();
    let cm = rows(&plant.c, &MEASURED);
    let dm = rows(&plant.d, &MEASURED);
    let ao = &plant.a - l * &cm;
    let bu = &plant.b - l * &dm;
    let m = OBSERVER_MEASUREMENTS;
    let dim = nx + 3 + m;
    let mut big = DMatrix::zeros(dim, dim);
    big.view_mut((0, 0), (nx, nx)).copy_from(&ao);
    big.view_mut((0, nx), (nx, 3)).copy_from(&bu);
    big.view_mut((0, nx + 3), (nx, m)).copy_from(l);
    let ex = (big * ts).exp();
    ObserverMatrices {
        phi: (0..nx)
            .map(|i| (0..nx).map(|j| ex[(i, j)]).collect())
            .collect(),
        gamma_u: (0..nx)
            .map(|i| std::array::from_fn(|j| ex[(i, nx + j)]))
            .collect(),
        gamma_y: (0..nx)
            .map(|i| std::array::from_fn(|j| ex[(i, nx + 3 + j)]))
            .collect(),
    }
}

/// `K` and `T` as the controllers take them.
pub fn state_feedback(
    plant: &LinearPlant,
    k: &DMatrix<f64>,
) -> Result<StateFeedback, ControlError> {
    let gain: Vec<Vec<f64>> = (0..3).map(|i| k.row(i).iter().copied().collect()).collect();
    StateFeedback::new(&gain, plant.road_shift.as_slice())
}

fn bad(e: ControlError, model: &Model) -> ModelError {
    ModelError::Invalid {
        key: "lqr".into(),
        value: format!("{:?}", model.lqr),
        allowed: e.to_string(),
    }
}

/// The `lqr` mode's controller.
pub fn lqr_controller(model: &Model) -> Result<Lqr, ModelError> {
    let plant = LinearPlant::of_model(model, true)?;
    let k = regulator(&plant, &model.lqr).map_err(|e| bad(e, model))?.k;
    let f = state_feedback(&plant, &k).map_err(|e| bad(e, model))?;
    Lqr::new(f, model.control.sample_period).map_err(|e| bad(e, model))
}

/// The plant the `lqr-observer` mode observes: the leg's mechanics with the line tensions as
/// inputs, its states the first of the leg with muscles (checked by name).
pub fn observed_plant(model: &Model, full: &LinearPlant) -> Result<LinearPlant, ModelError> {
    let mech = LinearPlant::of_model(model, false)?;
    if full.states.get(..mech.nx()) != Some(&mech.states[..]) {
        return Err(ModelError::Invalid {
            key: "variant".into(),
            value: format!("{:?}", full.states),
            allowed: format!(
                "a leg whose states with muscles begin with those without: {:?}",
                mech.states
            ),
        });
    }
    Ok(mech)
}

/// The `lqr-observer` mode's controller.
pub fn lqr_observer_controller(model: &Model) -> Result<LqrObserver, ModelError> {
    let ts = model.control.sample_period;
    let plant = LinearPlant::of_model(model, true)?;
    let mech = observed_plant(model, &plant)?;
    let k = regulator(&plant, &model.lqr).map_err(|e| bad(e, model))?.k;
    let l = kalman_gain(&mech, &model.lqr, ts).map_err(|e| bad(e, model))?;
    let f = state_feedback(&plant, &k).map_err(|e| bad(e, model))?;
    LqrObserver::new(f, &observer_matrices(&mech, &l, ts), ts).map_err(|e| bad(e, model))
}
