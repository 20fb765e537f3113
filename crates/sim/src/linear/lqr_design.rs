//! The gains of the `lqr` and `lqr-observer` modes, computed from the model: the leg with its
//! muscles linearised ([`LinearPlant::of_model`]), the `[lqr]` weights as a quadratic cost on its
//! outputs and commands, the regulator from the Riccati equation and the observer from its dual.
//!
//! With `z = W^½ [a, F_t, s]` the weighted outputs (rows [`BODY_ACC`], [`TYRE_LOAD`],
//! [`DEFLECTION`] of `y = C ξ + D u`), the cost `zᵀz + r uᵀu` is `ξᵀ Q ξ + 2 ξᵀ N u + uᵀ R u`
//! with `Q = Cᵀ W C`, `N = Cᵀ W D`, `R = r I + Dᵀ W D` (Anderson and Moore 1990, §3.4).
//!
//! With `lqr.acc_weighting = "wk"` the acceleration's row is the ISO 2631-1 `Wk`-weighted
//! acceleration instead: the plant is augmented with the weighting filter
//! `x_w' = A_w x_w + B_w a`, `a_w = C_w x_w + D_w a` (Anderson and Moore 1990, §6.2,
//! frequency-shaped cost), `x̃ = [ξ; x_w]`, `Ã = [A 0; B_w C_a A_w]`, `B̃ = [B; B_w D_a]`,
//! `a_w = [D_w C_a, C_w] x̃ + D_w D_a u`, and the gain splits into `K` on `ξ` and `K_w` on
//! `x_w`, the filter the controller runs on its accelerometer.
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
use crate::linear::linearise::{BODY_ACC, DEFLECTION, LinearPlant, TYRE_LOAD};
use crate::model::lqr_settings::LqrSettings;
use crate::model::model_file::Model;
use kangaroo_analysis::Weighting;
use kangaroo_control::{
    Care, ControlError, Lq, Lqr, LqrObserver, OBSERVER_MEASUREMENTS, ObserverMatrices,
    StateFeedback, WeightingFeedback, care,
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

/// A linear system `x' = A x + B u`, `y = C x + D u`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// `A`.
    pub a: DMatrix<f64>,
    /// `B`.
    pub b: DMatrix<f64>,
    /// `C`.
    pub c: DMatrix<f64>,
    /// `D`.
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// This system with the single-input, single-output `filter` on its output row `row`
    /// appended as its last output row (the other rows kept): `x_f' = A_f x_f + B_f y_r`,
    /// `z = C_f x_f + D_f y_r` with `y_r = C_r x + D_r u`, so
    /// `[x; x_f]' = [A 0; B_f C_r A_f] [x; x_f] + [B; B_f D_r] u` and
    /// `z = [D_f C_r  C_f] [x; x_f] + D_f D_r u`.
    pub fn with_output_filter(&self, row: usize, filter: &StateSpace) -> StateSpace {
        let (n, nf, ny, nu) = (
            self.a.nrows(),
            filter.a.nrows(),
            self.c.nrows(),
            self.b.ncols(),
        );
        let c_r = self.c.rows(row, 1).into_owned();
        let d_r = self.d.rows(row, 1).into_owned();
        let mut a = DMatrix::zeros(n + nf, n + nf);
        a.view_mut((0, 0), (n, n)).copy_from(&self.a);
        a.view_mut((n, 0), (nf, n)).copy_from(&(&filter.b * &c_r));
        a.view_mut((n, n), (nf, nf)).copy_from(&filter.a);
        let mut b = DMatrix::zeros(n + nf, nu);
        b.view_mut((0, 0), (n, nu)).copy_from(&self.b);
        b.view_mut((n, 0), (nf, nu)).copy_from(&(&filter.b * &d_r));
        let mut c = DMatrix::zeros(ny + 1, n + nf);
        c.view_mut((0, 0), (ny, n)).copy_from(&self.c);
        c.view_mut((ny, 0), (1, n)).copy_from(&(&filter.d * &c_r));
        c.view_mut((ny, n), (1, nf)).copy_from(&filter.c);
        let mut d = DMatrix::zeros(ny + 1, nu);
        d.view_mut((0, 0), (ny, nu)).copy_from(&self.d);
        d.view_mut((ny, 0), (1, nu)).copy_from(&(&filter.d * &d_r));
        StateSpace { a, b, c, d }
    }
}

/// The ISO 2631-1 weighting `w` as one single-input, single-output system: its analog
/// sections ([`Weighting::analog_sections`]) in cascade, each
/// `(b0 s² + b1 s + b2) / (s² + a1 s + a2)` in controllable form with its first state scaled
/// by the section's natural frequency `ω = √a2` (`z1' = ω z2`, `z2' = −ω z1 − a1 z2 + u`,
/// `y = (b2 − b0 a2)/ω z1 + (b1 − b0 a1) z2 + b0 u`), so that fast and slow sections have
/// states of like size.
pub fn weighting_filter(w: Weighting) -> StateSpace {
    let mut f = StateSpace {
        a: DMatrix::zeros(0, 0),
        b: DMatrix::zeros(0, 1),
        c: DMatrix::zeros(1, 0),
        d: DMatrix::identity(1, 1),
    };
    for ([b0, b1, b2], [a1, a2]) in w.analog_sections() {
        let om = a2.sqrt();
        let sa = DMatrix::from_row_slice(2, 2, &[0.0, om, -om, -a1]);
        let sb = DMatrix::from_column_slice(2, 1, &[0.0, 1.0]);
        let sc = DMatrix::from_row_slice(1, 2, &[(b2 - b0 * a2) / om, b1 - b0 * a1]);
        let sd = b0;
        // Cascade: the section's input is the output so far.
        let n = f.a.nrows();
        let mut a = DMatrix::zeros(n + 2, n + 2);
        a.view_mut((0, 0), (n, n)).copy_from(&f.a);
        a.view_mut((n, 0), (2, n)).copy_from(&(&sb * &f.c));
        a.view_mut((n, n), (2, 2)).copy_from(&sa);
        let mut b = DMatrix::zeros(n + 2, 1);
        b.view_mut((0, 0), (n, 1)).copy_from(&f.b);
        b.view_mut((n, 0), (2, 1)).copy_from(&(&sb * &f.d));
        let mut c = DMatrix::zeros(1, n + 2);
        c.view_mut((0, 0), (1, n)).copy_from(&(&f.c * sd));
        c.view_mut((0, n), (1, 2)).copy_from(&sc);
        f = StateSpace {
            a,
            b,
            c,
            d: &f.d * sd,
        };
    }
    f
}

/// A regulator's gains: `K` on the plant's state and, for a weighted cost, the weighting
/// filter with its gain `K_w`.
#[derive(Debug, Clone)]
pub struct Gains {
    /// `K` (3 × nx).
    pub k: DMatrix<f64>,
    /// The filter on the body acceleration and `K_w` (3 × its states).
    pub weighting: Option<(StateSpace, DMatrix<f64>)>,
}

/// The regulator of `plant` for the weights of `s`, with the acceleration itself in the cost
/// (whatever `s.acc_weighting`; [`gains`] honours it).
pub fn regulator(plant: &LinearPlant, s: &LqrSettings) -> Result<Care, ControlError> {
    let c = rows(&plant.c, &WEIGHTED);
    let d = rows(&plant.d, &WEIGHTED);
    weighted_care(&plant.a, &plant.b, &c, &d, s)
}

/// The Riccati solution for the weighted outputs `y = C x + D u` (rows acceleration, tyre
/// load, deflection).
fn weighted_care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    s: &LqrSettings,
) -> Result<Care, ControlError> {
    let w = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        s.acc_weight,
        s.tyre_load_weight,
        s.deflection_weight,
    ]));
    let q = c.transpose() * &w * c;
    let n = c.transpose() * &w * d;
    let r = DMatrix::identity(3, 3) * s.force_weight + d.transpose() * &w * d;
    care(&Lq {
        a,
        b,
        q: &q,
        r: &r,
        n: Some(&n),
    })
}

/// The gains of `plant` for the weights of `s`, on the plant augmented with the weighting
/// filter when the cost is on the weighted acceleration.
pub fn gains(plant: &LinearPlant, s: &LqrSettings) -> Result<Gains, ControlError> {
    let Some(weighting) = s.acc_weighting.weighting() else {
        return Ok(Gains {
            k: regulator(plant, s)?.k,
            weighting: None,
        });
    };
    let f = weighting_filter(weighting);
    let (nx, nw) = (plant.nx(), f.a.nrows());
    // The weighted outputs with the acceleration (their first) through the filter.
    let weighted = StateSpace {
        a: plant.a.clone(),
        b: plant.b.clone(),
        c: rows(&plant.c, &WEIGHTED),
        d: rows(&plant.d, &WEIGHTED),
    }
    .with_output_filter(0, &f);
    let last = WEIGHTED.len();
    let (cw, dw) = (
        rows(&weighted.c, &[last, 1, 2]),
        rows(&weighted.d, &[last, 1, 2]),
    );
    let k = weighted_care(&weighted.a, &weighted.b, &cw, &dw, s)?.k;
    Ok(Gains {
        k: k.columns(0, nx).into_owned(),
        weighting: Some((f, k.columns(nx, nw).into_owned())),
    })
}

/// The filter's feedback as the controllers run it: `Φ = e^{A_w T_s}`, `Γ = ∫₀^{T_s} e^{A_w τ} dτ B_w`.
pub fn weighting_feedback(
    f: &StateSpace,
    k_w: &DMatrix<f64>,
    ts: f64,
) -> Result<WeightingFeedback, ControlError> {
    let (phi, gamma) = zero_order_hold(&f.a, &f.b, ts);
    WeightingFeedback::new(&row_vecs(&phi), gamma.as_slice(), &row_vecs(k_w))
}

/// `Φ = e^{A T}` and `Γ = ∫₀^T e^{A τ} dτ B` of `x' = A x + B u` with `u` held over `ts`, both
/// from one exponential, `exp([A B; 0 0] T) = [Φ Γ; 0 I]` (Van Loan 1978).
fn zero_order_hold(a: &DMatrix<f64>, b: &DMatrix<f64>, ts: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    let mut big = DMatrix::zeros(n + m, n + m);
    big.view_mut((0, 0), (n, n)).copy_from(a);
    big.view_mut((0, n), (n, m)).copy_from(b);
    let ex = (big * ts).exp();
    (
        ex.view((0, 0), (n, n)).into_owned(),
        ex.view((0, n), (n, m)).into_owned(),
    )
}

/// The rows of `m`, as the controllers take their matrices.
fn row_vecs(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// `K`, `T` and the weighting filter as the controllers take them.
fn feedback(plant: &LinearPlant, g: &Gains, ts: f64) -> Result<StateFeedback, ControlError> {
    let f = state_feedback(plant, &g.k)?;
    Ok(match &g.weighting {
        Some((filter, k_w)) => f.with_weighting(weighting_feedback(filter, k_w, ts)?),
        None => f,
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
    // The commands and the measurements, both held over the sample.
    let mut inputs = DMatrix::zeros(nx, 3 + OBSERVER_MEASUREMENTS);
    inputs.columns_mut(0, 3).copy_from(&bu);
    inputs.columns_mut(3, OBSERVER_MEASUREMENTS).copy_from(l);
    let (phi, gamma) = zero_order_hold(&ao, &inputs, ts);
    ObserverMatrices {
        phi: row_vecs(&phi),
        gamma_u: (0..nx)
            .map(|i| std::array::from_fn(|j| gamma[(i, j)]))
            .collect(),
        gamma_y: (0..nx)
            .map(|i| std::array::from_fn(|j| gamma[(i, 3 + j)]))
            .collect(),
    }
}

/// `K` and `T` as the controllers take them.
pub fn state_feedback(
    plant: &LinearPlant,
    k: &DMatrix<f64>,
) -> Result<StateFeedback, ControlError> {
    StateFeedback::new(&row_vecs(k), plant.road_shift.as_slice())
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
    let ts = model.control.sample_period;
    let plant = LinearPlant::of_model(model, true)?;
    let g = gains(&plant, &model.lqr).map_err(|e| bad(e, model))?;
    let f = feedback(&plant, &g, ts).map_err(|e| bad(e, model))?;
    Lqr::new(f, ts).map_err(|e| bad(e, model))
}

/// The `lqr` mode's regulator as matrices on the plant's state ([`kangaroo_control::PlantState`]),
/// for a controller written elsewhere: the commands are `u = −K (x − T z_r)` [N].
#[derive(Debug, Clone)]
pub struct LqrGain {
    /// `K` (3 × nx) [N per state unit].
    pub k: DMatrix<f64>,
    /// `T` (nx) [state unit per m of road].
    pub road_shift: Vec<f64>,
    /// The states' names, in order (`z_body`, `z_body_rate`, `foot_pressure_bar`, ...).
    pub states: Vec<String>,
}

/// The `lqr` mode's gain of `model`, for a cost on the acceleration itself: with
/// `lqr.acc_weighting = "wk"` the regulator also feeds back the states of a weighting filter it
/// runs on its accelerometer, which a gain on the plant's state alone does not hold, so that is
/// refused.
pub fn lqr_gain(model: &Model) -> Result<LqrGain, ModelError> {
    if model.lqr.acc_weighting.weighting().is_some() {
        return Err(ModelError::Invalid {
            key: "lqr.acc_weighting".into(),
            value: "wk".into(),
            allowed: "\"flat\": a gain on the plant's state alone (with \"wk\" the regulator also feeds back its weighting filter's states)".into(),
        });
    }
    let plant = LinearPlant::of_model(model, true)?;
    let g = gains(&plant, &model.lqr).map_err(|e| bad(e, model))?;
    Ok(LqrGain {
        k: g.k,
        road_shift: plant.road_shift.iter().copied().collect(),
        states: plant.states.clone(),
    })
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
    let g = gains(&plant, &model.lqr).map_err(|e| bad(e, model))?;
    let l = kalman_gain(&mech, &model.lqr, ts).map_err(|e| bad(e, model))?;
    let f = feedback(&plant, &g, ts).map_err(|e| bad(e, model))?;
    LqrObserver::new(f, &observer_matrices(&mech, &l, ts), ts).map_err(|e| bad(e, model))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    #[test]
    fn the_weighting_filter_is_the_iso_weighting() {
        for w in Weighting::ALL {
            let f = weighting_filter(w);
            assert_eq!(f.a.nrows(), 2 * w.analog_sections().len());
            for f_hz in [0.1, 0.5, 1.0, 2.37, 4.0, 8.0, 12.5, 31.5, 80.0, 200.0] {
                let s = Complex::new(0.0, std::f64::consts::TAU * f_hz);
                let n = f.a.nrows();
                let m = DMatrix::<Complex<f64>>::identity(n, n) * s - f.a.map(Complex::from);
                let x = m.lu().solve(&f.b.map(Complex::from)).unwrap();
                let h = (f.c.map(Complex::from) * x)[(0, 0)] + Complex::from(f.d[(0, 0)]);
                let want = w.magnitude(f_hz);
                assert!(
                    (h.norm() - want).abs() < 1e-12 * want.max(1e-3),
                    "{} at {f_hz} Hz: {} vs {want}",
                    w.name(),
                    h.norm()
                );
            }
        }
    }
}
