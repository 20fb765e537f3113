//! Each mode's controller in linear form ([`LinearLaw`]), for the linearised plant: what the
//! frontier and the invariant-point test close the loop with.
//!
//! - `passive`, `bias`: no command (on the leg without and with muscles).
//! - `skyhook`, `groundhook`, `hybrid`: `u = g (−α c_sky v̂ + (1 − α) c_ground v_w)` with the
//!   allocation `g`; the accelerometer's leaky integrator `v̂_k = e^(−ω_c T_s)(v̂_{k−1} + T_s a_k)`
//!   is, for `ω_c T_s ≪ 1`, the continuous `v̂' = −ω_c v̂ + a`.
//! - `pid`: per line `u = K_p e + K_i ∫e + K_d s/(T s + 1) e`, `e = −a`, with `T = T_f + T_s`
//!   (the backward-Euler derivative of [`kangaroo_control::Pid`] lags by a sample more than
//!   its filter); the limits and the anti-windup do not act in the linear range. The integral
//!   of `−a` from rest is `−v_b`, the body velocity, which the law reads as such: an integrator
//!   state of its own would add an eigenvalue at 0 (`∫e + v_b` is constant, whatever the road),
//!   which no road excites but which makes the loop look unstable and its covariance unbounded.
//! - `lqr`: `u = −K ξ`; `lqr-observer`: `u = −K [ξ̂_m; p]` with the pressures `p` measured and
//!   the mechanical states from the continuous Kalman observer of the mechanics
//!   `ξ̂_m' = (A_m − L C_m) ξ̂_m + (B_m − L D_m) f + L y_m`, driven by the muscles' tensions `f`
//!   (outputs of the plant; the mode runs its exact discretisation). With the cost on the
//!   `Wk`-weighted acceleration both add the weighting filter `x_w' = A_w x_w + B_w a` on the
//!   measured acceleration and its feedback `−K_w x_w`.
//! - `fuzzy`: none (the Mamdani surface is not linear).

use crate::error::ModelError;
use crate::linear::closed_loop::LinearLaw;
use crate::linear::linearise::{
    BODY_ACC, BODY_VEL, LinearPlant, MUSCLE_TENSION, OUTPUTS, WHEEL_VEL,
};
use crate::linear::lqr_design::{Gains, MEASURED, StateSpace, gains, kalman_gain, observed_plant};
use crate::model::model_file::Model;
use crate::model::skyhook_settings::VelocitySource;
use crate::modes::mode::Mode;
use kangaroo_control::{ControlError, PidGains};
use nalgebra::DMatrix;

/// Skyhook-family gains: `c_sky`, `c_ground` [N·s/m], blend α, allocation `g` [N/N], and the
/// leaky integrator's cut-off [Hz] (`None`: a velocity sensor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkyhookGains {
    /// Skyhook damping [N·s/m].
    pub c_sky: f64,
    /// Groundhook damping [N·s/m].
    pub c_ground: f64,
    /// Blend α [-].
    pub blend: f64,
    /// Tension per newton of body force, per line [N/N].
    pub allocation: [f64; 3],
    /// Cut-off of the accelerometer's integrator [Hz], or `None` for a measured velocity.
    pub cutoff_hz: Option<f64>,
}

/// The skyhook family on a plant of `nx` states.
pub fn skyhook_law(nx: usize, s: &SkyhookGains) -> LinearLaw {
    let nm = nx + OUTPUTS.len();
    let g = DMatrix::from_column_slice(3, 1, &s.allocation);
    let sky = -s.blend * s.c_sky;
    let mut d = DMatrix::zeros(3, nm);
    d.columns_mut(nx + WHEEL_VEL, 1)
        .copy_from(&(&g * ((1.0 - s.blend) * s.c_ground)));
    match s.cutoff_hz {
        None => {
            d.columns_mut(nx + BODY_VEL, 1).copy_from(&(&g * sky));
            LinearLaw::static_gain(d)
        }
        Some(fc) => {
            let mut b = DMatrix::zeros(1, nm);
            b[(0, nx + BODY_ACC)] = 1.0;
            LinearLaw {
                a: DMatrix::from_element(1, 1, -std::f64::consts::TAU * fc),
                b,
                c: &g * sky,
                d,
            }
        }
    }
}

/// One PID per line on `e = −a`, derivative filtered with time constant `tau` > 0 [s]; the
/// integral of `e` from rest is read as `−v_b`.
pub fn pid_law(nx: usize, gains: &[PidGains; 3], tau: f64) -> LinearLaw {
    let nm = nx + OUTPUTS.len();
    let (acc, vel) = (nx + BODY_ACC, nx + BODY_VEL);
    let mut b = DMatrix::zeros(1, nm);
    b[(0, acc)] = -1.0 / tau;
    let mut c = DMatrix::zeros(3, 1);
    let mut d = DMatrix::zeros(3, nm);
    for (i, g) in gains.iter().enumerate() {
        c[(i, 0)] = -g.kd / tau;
        d[(i, acc)] = -(g.kp + g.kd / tau);
        d[(i, vel)] = -g.ki;
    }
    LinearLaw {
        a: DMatrix::from_element(1, 1, -1.0 / tau),
        b,
        c,
        d,
    }
}

/// Full-state feedback `u = −K ξ`.
pub fn lqr_law(k: &DMatrix<f64>) -> LinearLaw {
    let nx = k.ncols();
    let mut d = DMatrix::zeros(3, nx + OUTPUTS.len());
    d.columns_mut(0, nx).copy_from(&(-k));
    LinearLaw::static_gain(d)
}

/// `u = −K [ξ̂_m; ξ_p]` for a plant of `nx` states: the first `nm` states estimated by the
/// continuous observer with gain `l` (nm × 2) of `observed` (the mechanics, driven by the
/// muscle tensions), the others (the pressures) measured.
pub fn observer_law(
    nx: usize,
    observed: &LinearPlant,
    k: &DMatrix<f64>,
    l: &DMatrix<f64>,
) -> LinearLaw {
    let nm = observed.nx();
    let no = OUTPUTS.len();
    let rows =
        |m: &DMatrix<f64>| DMatrix::from_fn(MEASURED.len(), m.ncols(), |i, j| m[(MEASURED[i], j)]);
    let (cm, dm) = (rows(&observed.c), rows(&observed.d));
    let mut b = DMatrix::zeros(nm, nx + no);
    for (j, &row) in MEASURED.iter().enumerate() {
        b.columns_mut(nx + row, 1).copy_from(&l.column(j));
    }
    b.columns_mut(nx + MUSCLE_TENSION, 3)
        .copy_from(&(&observed.b - l * &dm));
    let mut d = DMatrix::zeros(3, nx + no);
    d.columns_mut(nm, nx - nm)
        .copy_from(&(-k.columns(nm, nx - nm)));
    LinearLaw {
        a: &observed.a - l * &cm,
        b,
        c: -k.columns(0, nm),
        d,
    }
}

/// `law` with the weighting filter `f` on the measured body acceleration of a plant of `nx`
/// states appended to its states, and `−K_w x_w` added to its command.
pub fn with_weighting(law: LinearLaw, nx: usize, f: &StateSpace, k_w: &DMatrix<f64>) -> LinearLaw {
    let (nc, nw, nm) = (law.a.nrows(), f.a.nrows(), nx + OUTPUTS.len());
    let mut a = DMatrix::zeros(nc + nw, nc + nw);
    a.view_mut((0, 0), (nc, nc)).copy_from(&law.a);
    a.view_mut((nc, nc), (nw, nw)).copy_from(&f.a);
    let mut b = DMatrix::zeros(nc + nw, nm);
    b.view_mut((0, 0), (nc, nm)).copy_from(&law.b);
    b.view_mut((nc, nx + BODY_ACC), (nw, 1)).copy_from(&f.b);
    let mut c = DMatrix::zeros(3, nc + nw);
    c.view_mut((0, 0), (3, nc)).copy_from(&law.c);
    c.view_mut((0, nc), (3, nw)).copy_from(&(-k_w));
    LinearLaw { a, b, c, d: law.d }
}

/// `law` with the weighting of `g`, if any.
fn weighted(law: LinearLaw, nx: usize, g: &Gains) -> LinearLaw {
    match &g.weighting {
        Some((f, k_w)) => with_weighting(law, nx, f, k_w),
        None => law,
    }
}

fn bad(e: ControlError) -> ModelError {
    ModelError::Invalid {
        key: "lqr".into(),
        value: String::new(),
        allowed: e.to_string(),
    }
}

/// `mode`'s linearised plant and linear law on the leg of `model`; `None` for a mode without a
/// linear form (`fuzzy`; `preview-lqr` and `mpc`, whose road ahead is no state of the
/// continuous loop and, for `mpc`, whose constraints are not linear).
pub fn mode_law(model: &Model, mode: Mode) -> Result<Option<(LinearPlant, LinearLaw)>, ModelError> {
    if matches!(mode, Mode::Fuzzy | Mode::PreviewLqr | Mode::Mpc) {
        return Ok(None);
    }
    let plant = LinearPlant::of_model(model, mode != Mode::Passive)?;
    let nx = plant.nx();
    let ts = model.control.sample_period;
    let sky = |blend: f64| -> Result<LinearLaw, ModelError> {
        let s = &model.skyhook;
        Ok(skyhook_law(
            nx,
            &SkyhookGains {
                c_sky: s.c_sky,
                c_ground: s.c_ground,
                blend,
                allocation: crate::modes::allocation::body_force_allocation(model)?,
                cutoff_hz: (s.velocity == VelocitySource::Integrated).then_some(s.cutoff_hz),
            },
        ))
    };
    let law = match mode {
        Mode::Passive
        | Mode::Bias
        | Mode::ZeroCommand
        | Mode::Fuzzy
        | Mode::PreviewLqr
        | Mode::Mpc => LinearLaw::none(nx),
        Mode::Skyhook => sky(1.0)?,
        Mode::Groundhook => sky(0.0)?,
        Mode::Hybrid => sky(model.skyhook.blend)?,
        Mode::Pid => {
            let p = &model.pid;
            pid_law(
                nx,
                &[p.foot, p.calf, p.thigh],
                p.derivative_filter_time_constant + ts,
            )
        }
        Mode::Lqr => {
            let g = gains(&plant, &model.lqr).map_err(bad)?;
            weighted(lqr_law(&g.k), nx, &g)
        }
        Mode::LqrObserver => {
            let mech = observed_plant(model, &plant)?;
            let g = gains(&plant, &model.lqr).map_err(bad)?;
            let l = kalman_gain(&mech, &model.lqr, ts).map_err(bad)?;
            weighted(observer_law(nx, &mech, &g.k, &l), nx, &g)
        }
    };
    Ok(Some((plant, law)))
}
