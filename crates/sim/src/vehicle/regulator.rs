//! The half car's controller modes: the centralised linear-quadratic regulator on the whole
//! half-car state (`lqr`) and that regulator with the rear wheel's road previewed from the
//! front's (`preview-lqr`, wheelbase preview).
//!
//! **Plant.** The half car of [`VehiclePlant::with_actuators`] linearised at its static balance
//! by central differences of its own right-hand side: `ẋ = A x + B u + E_z z_r + E_v w`, state
//! `x` = the independent coordinates' deviations from rest, their rates and the actuators'
//! forces (lagged by τ), `u` the force commands, `z_r`, `w` the road heights and velocities
//! under `[front, rear]`. As for the quarter leg (`linear/linearise.rs`) the state is taken
//! relative to the static solution of the road heights, `ξ = x − T z_r` with `T = −A⁻¹ E_z`,
//! so `ξ̇ = A ξ + B u + (E_v − T) w`.
//!
//! **Cost.** The expected `q_a (a_s² + (k_p θ̈)²) + q_t Σ F_t² + q_s Σ s² + r Σ u²` with the
//! weights of `[lqr]` (`acc_weight`, `tyre_load_weight`, `deflection_weight`,
//! `force_weight`), `a_s` the seat's vertical acceleration, `θ̈` the pitch acceleration scaled
//! by ISO 2631-1's seat-surface pitch factor `k_p = 0.4 m/rad` (Table 1), `F_t` each tyre's
//! dynamic load and `s` each leg's deflection. The acceleration enters flat (unweighted).
//!
//! **Sampling and preview.** Sampled exactly at `control.sample_period` with the commands held
//! ([`SampledLq::from_continuous`]), the rear road's velocity the disturbance. The rear wheel
//! meets the road the front met `L/v` earlier (wheelbase over speed), so at sample `k` the
//! rear's road velocities over the next `N = ⌊L/(v T)⌋` samples are known: the front wheel has
//! measured them. The optimal preview control of that known disturbance
//! ([`SampledLq::preview`], Tomizuka 1976; its use for the rear axle: Hać and Youn, *Optimal
//! design of active and semi-active suspensions including time delays and preview*, ASME J.
//! Vib. Acoust. 115, 1993) is `u = −K ξ − Σ_{i<N} K_i w_r,k+i`; `lqr` uses `K` alone. The
//! front road's velocity is white and unknown ahead, so it does not change the gains. The
//! preview is cut at [`MAX_PREVIEW_S`]: its gains decay like `(Φ − Γ K)ⁱ`.
//!
//! **Limits.** The commands of a kangaroo corner's muscles are clipped to the muscles' command
//! range at rest ([`crate::pam_command_range`] of its leg); a conventional corner's actuator is
//! ideal and unlimited.

use crate::error::ModelError;
use crate::model::model_file::Model;
use crate::modes::mode::Mode;
use crate::vehicle::assemble::VehicleBuild;
use crate::vehicle::plant::{MAX_VEHICLE_ACTUATORS, VehiclePlant};
use crate::vehicle::probe::{Probes, Seat, sample};
use kangaroo_control::SampledLq;
use kangaroo_mechanics::Corner;
use nalgebra::{DMatrix, DVector};

/// ISO 2631-1 (1997) Table 1: the multiplying factor of seat-surface pitch (`r_y`) in the point
/// vibration total value [m/rad].
pub const PITCH_FACTOR_M_PER_RAD: f64 = 0.4;

/// The most states a half car's regulator runs on: 2 × 8 coordinates and 6 forces, with room.
pub const MAX_VEHICLE_STATE: usize = 32;

/// The unit of forces and commands in the regulator's design [N].
const FORCE_SCALE_N: f64 = 1e3;

/// The longest preview `preview-lqr` uses [s].
pub const MAX_PREVIEW_S: f64 = 1.0;

/// The controller modes a half car runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VehicleMode {
    /// No actuator force.
    Passive,
    /// The centralised regulator on the whole state.
    Lqr,
    /// The centralised regulator with the rear wheel's road previewed from the front's.
    PreviewLqr,
    /// A quarter mode at each kangaroo corner, decentralised
    /// ([`crate::vehicle::corner_control`]).
    Corners(Mode),
}

/// The quarter modes a half car runs at each corner.
pub const CORNER_MODES: [Mode; 5] = [
    Mode::Fuzzy,
    Mode::Pid,
    Mode::Skyhook,
    Mode::Groundhook,
    Mode::Hybrid,
];

impl VehicleMode {
    /// The half car's reading of a quarter [`Mode`]; any other is an error naming `--mode`.
    pub fn of(mode: Mode) -> Result<Self, ModelError> {
        match mode {
            Mode::Passive => Ok(Self::Passive),
            Mode::Lqr => Ok(Self::Lqr),
            Mode::PreviewLqr => Ok(Self::PreviewLqr),
            m if CORNER_MODES.contains(&m) => Ok(Self::Corners(m)),
            m => Err(ModelError::Invalid {
                key: "--mode".into(),
                value: m.name().into(),
                allowed: format!(
                    "a mode a half car runs: passive, lqr (the centralised regulator on the whole half-car state), preview-lqr (that regulator with the rear wheel's road previewed from the front's), or at each kangaroo corner one of {}; the leg's other modes are not built for the half car",
                    CORNER_MODES.map(|m| m.name()).join(", ")
                ),
            }),
        }
    }

    /// As [`VehicleMode::of`], for the half car of `model`: a mode at each corner needs both
    /// corners kangaroo legs (else an error naming `vehicle.<axle>.kind`).
    pub fn for_model(mode: Mode, model: &Model) -> Result<Self, ModelError> {
        let m = Self::of(mode)?;
        if let (Self::Corners(q), Some(v)) = (m, &model.vehicle) {
            for (axle, corner) in [("front", &v.front), ("rear", &v.rear)] {
                if corner.kind == crate::model::vehicle_settings::CornerKind::Conventional {
                    return Err(strut_refused(axle, q));
                }
            }
        }
        Ok(m)
    }

    /// The mode's name, as `--mode` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Passive => "passive",
            Self::Lqr => "lqr",
            Self::PreviewLqr => "preview-lqr",
            Self::Corners(m) => m.name(),
        }
    }
}

/// The error for the quarter mode `mode` at each corner of a half car whose `axle` corner is a
/// strut.
pub(crate) fn strut_refused(axle: &str, mode: Mode) -> ModelError {
    ModelError::Invalid {
        key: format!("vehicle.{axle}.kind"),
        value: "conventional".into(),
        allowed: format!(
            "kangaroo corners for --mode {}: a quarter mode commands a leg's three muscles, one corner each; a conventional corner runs under passive, lqr or preview-lqr",
            mode.name()
        ),
    }
}

/// Output rows of the linearised half car, by index.
const SEAT_ACC: usize = 0;
const PITCH_ACC: usize = 1;
const TYRE_LOAD: [usize; 2] = [2, 3];
const DEFLECTION: [usize; 2] = [4, 5];
const OUTPUTS: usize = 6;

/// The half car linearised with its actuators (module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleLinear {
    /// `A` (nx × nx).
    pub a: DMatrix<f64>,
    /// `B` (nx × m), per newton of command.
    pub b: DMatrix<f64>,
    /// `E_v − T` (nx × 2), per m/s of road velocity under `[front, rear]`.
    pub e: DMatrix<f64>,
    /// `T` (nx × 2): the static state per metre of road height.
    pub t: DMatrix<f64>,
    /// Outputs `[seat acc, pitch acc, front and rear tyre load, front and rear deflection]`
    /// over `ξ` (6 × nx), `u` (6 × m) and `w` (6 × 2).
    pub c: DMatrix<f64>,
    /// Input feedthrough.
    pub d: DMatrix<f64>,
    /// Road-velocity feedthrough.
    pub f: DMatrix<f64>,
}

impl VehicleLinear {
    /// Linearises `plant` (at rest on its road's start, commands zero) with the seat `seat`.
    pub fn of(plant: &mut VehiclePlant<'_>, seat: Seat) -> Result<Self, ModelError> {
        let probes = Probes::of(plant.car, seat);
        let nx = plant.dim();
        let m = plant.actuators();
        let y0 = plant.initial_state();
        let static_tyre = {
            let mut dy = vec![0.0; nx];
            plant
                .rhs_with([0.0; 2], [0.0; 2], &y0, &mut dy)
                .map_err(ModelError::Mechanics)?;
            sample(plant, &probes).tyre_force_n
        };
        // Inputs of the difference: x (nx), u (m), z_r (2), w (2).
        let ni = nx + m + 4;
        let forces = nx - plant.force_states()..nx + m;
        let mut jac = DMatrix::zeros(nx + OUTPUTS, ni);
        let mut eval = |v: &DVector<f64>| -> Result<DVector<f64>, ModelError> {
            let mut y = y0.clone();
            for (j, yj) in y.iter_mut().enumerate() {
                *yj += v[j];
            }
            plant.commands[..m].copy_from_slice(&v.as_slice()[nx..nx + m]);
            let z = [v[nx + m], v[nx + m + 1]];
            let w = [v[nx + m + 2], v[nx + m + 3]];
            let mut dy = vec![0.0; nx];
            plant
                .rhs_with(z, w, &y, &mut dy)
                .map_err(ModelError::Mechanics)?;
            let s = sample(plant, &probes);
            let mut out = DVector::zeros(nx + OUTPUTS);
            out.rows_mut(0, nx).copy_from_slice(&dy);
            out[nx + SEAT_ACC] = s.seat_acc_mps2[1];
            out[nx + PITCH_ACC] = s.pitch_acc_radps2;
            for a in 0..2 {
                out[nx + TYRE_LOAD[a]] = s.tyre_force_n[a] - static_tyre[a];
                out[nx + DEFLECTION[a]] = s.deflection_m[a];
            }
            Ok(out)
        };
        for j in 0..ni {
            // Metres, radians and their rates: 1e-6; newtons: 1e-2.
            let h = if forces.contains(&j) { 1e-2 } else { 1e-6 };
            let mut v = DVector::zeros(ni);
            v[j] = h;
            let up = eval(&v)?;
            v[j] = -h;
            let down = eval(&v)?;
            jac.set_column(j, &((up - down) / (2.0 * h)));
        }
        plant.commands = [0.0; MAX_VEHICLE_ACTUATORS];
        let a = jac.view((0, 0), (nx, nx)).into_owned();
        let b = jac.view((0, nx), (nx, m)).into_owned();
        let ez = jac.view((0, nx + m), (nx, 2)).into_owned();
        let ev = jac.view((0, nx + m + 2), (nx, 2)).into_owned();
        let c = jac.view((nx, 0), (OUTPUTS, nx)).into_owned();
        let d = jac.view((nx, nx), (OUTPUTS, m)).into_owned();
        let f = jac.view((nx, nx + m + 2), (OUTPUTS, 2)).into_owned();
        let t = -a
            .clone()
            .lu()
            .solve(&ez)
            .ok_or_else(|| ModelError::Invalid {
                key: "vehicle".into(),
                value: "its linearisation".into(),
                allowed: "a half car with a static solution for every road height (a regular state matrix); this one's is singular".into(),
            })?;
        Ok(Self {
            e: &ev - &t,
            a,
            b,
            t,
            c,
            d,
            f,
        })
    }

    /// State dimension.
    pub fn nx(&self) -> usize {
        self.a.nrows()
    }
}

/// The regulator of a half car: `u = −K ξ − Σ K_i w_r,k+i`, clipped to each actuator's range.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleRegulator {
    /// The mode.
    pub mode: VehicleMode,
    /// `K` (m × nx).
    pub k: DMatrix<f64>,
    /// `T` (nx × 2), the static state per metre of road height under `[front, rear]`.
    pub t: DMatrix<f64>,
    /// `K_0 … K_{N−1}` (m each) on the rear road's velocity 0 … N−1 samples ahead; empty
    /// under `lqr`.
    pub preview: Vec<DVector<f64>>,
    /// Expected cost per sample of the rear road, white of unit variance, unpreviewed.
    pub blind_cost: f64,
    /// The same with the preview in use (`blind_cost` under `lqr`).
    pub previewed_cost: f64,
    /// Each actuator's command range [min, max] [N].
    pub range: [[f64; 2]; MAX_VEHICLE_ACTUATORS],
    /// Sample period [s].
    pub period: f64,
}

impl VehicleRegulator {
    /// Designs the regulator of `mode` (`lqr` or `preview-lqr`) for the half car of `build` in
    /// `model`, its front wheel `lead_s` ahead of the rear.
    pub fn design(
        model: &Model,
        build: &VehicleBuild,
        plant: &mut VehiclePlant<'_>,
        mode: VehicleMode,
        seat: Seat,
    ) -> Result<Self, ModelError> {
        let lin = VehicleLinear::of(plant, seat)?;
        let (nx, m) = (lin.nx(), plant.actuators());
        if nx > MAX_VEHICLE_STATE {
            return Err(ModelError::Invalid {
                key: "vehicle".into(),
                value: format!("a half car of {nx} states"),
                allowed: format!("at most {MAX_VEHICLE_STATE} states for its regulator"),
            });
        }
        let s = &model.lqr;
        // z = Cz [ξ; u; w_r], each row scaled by the square root of its weight.
        let mut cz = DMatrix::zeros(OUTPUTS, nx + m + 1);
        let scale = [
            s.acc_weight.sqrt(),
            s.acc_weight.sqrt() * PITCH_FACTOR_M_PER_RAD,
            s.tyre_load_weight.sqrt(),
            s.tyre_load_weight.sqrt(),
            s.deflection_weight.sqrt(),
            s.deflection_weight.sqrt(),
        ];
        for (r, k) in scale.iter().enumerate() {
            cz.view_mut((r, 0), (1, nx)).copy_from(&(lin.c.row(r) * *k));
            cz.view_mut((r, nx), (1, m)).copy_from(&(lin.d.row(r) * *k));
            cz[(r, nx + m)] = lin.f[(r, 1)] * k;
        }
        let mut weight = cz.transpose() * &cz;
        for i in 0..m {
            weight[(nx + i, nx + i)] += s.force_weight;
        }
        let period = model.control.sample_period;
        // Forces and commands in kN for the design, so that the matrices stay within a few
        // decades of each other (as the quarter leg's pressures in bar): x = S x̃, u = S_u ũ.
        let mut scale = DVector::from_element(nx + m + 1, 1.0);
        for j in nx - plant.force_states()..nx + m {
            scale[j] = FORCE_SCALE_N;
        }
        let sx = DMatrix::from_diagonal(&scale.rows(0, nx).into_owned());
        let su = DMatrix::from_diagonal(&scale.rows(nx, m).into_owned());
        let sx_inv = DMatrix::from_diagonal(&scale.rows(0, nx).map(|v| 1.0 / v));
        let all = DMatrix::from_diagonal(&scale);
        let a = &sx_inv * &lin.a * &sx;
        let b = &sx_inv * &lin.b * &su;
        let e_rear = &sx_inv * lin.e.columns(1, 1);
        let weight = &all * weight * &all;
        let lq = SampledLq::from_continuous(&a, &b, &e_rear, &weight, period)
            .map_err(|e| design_error(model, e))?;
        let lead = plant.lead_s;
        let samples = match mode {
            VehicleMode::PreviewLqr => ((lead.min(MAX_PREVIEW_S) / period) + 1e-9).floor() as usize,
            _ => 0,
        };
        let gains = lq.preview(samples).map_err(|e| design_error(model, e))?;
        let range = command_ranges(model, build)?;
        // Back to newtons: u = S_u ũ = −S_u K̃ S⁻¹ x, and S_u K̃_i on each previewed velocity.
        let k = &su * &gains.regulator.k * &sx_inv;
        let preview = gains.preview.iter().map(|g| &su * g).collect();
        Ok(Self {
            mode,
            k,
            t: lin.t,
            previewed_cost: gains.cost_per_sample(samples),
            blind_cost: gains.blind_cost,
            preview,
            range,
            period,
        })
    }

    /// Number of previewed samples.
    pub fn preview_samples(&self) -> usize {
        self.preview.len()
    }

    /// The commands at state deviation `x` (from rest, before the road shift) with the road
    /// heights `road_z` under `[front, rear]` and the rear road's velocities `ahead` (one per
    /// previewed sample), into `out`; returns whether any command was clipped.
    pub fn commands(
        &self,
        x: &[f64],
        road_z: [f64; 2],
        ahead: &[f64],
        out: &mut [f64; MAX_VEHICLE_ACTUATORS],
    ) -> bool {
        let (m, nx) = (self.k.nrows(), self.k.ncols());
        let mut xi = [0.0; MAX_VEHICLE_STATE];
        for (j, v) in xi.iter_mut().enumerate().take(nx) {
            *v = x[j] - self.t[(j, 0)] * road_z[0] - self.t[(j, 1)] * road_z[1];
        }
        let mut clipped = false;
        for (i, o) in out.iter_mut().enumerate().take(m) {
            let mut u = 0.0;
            for (j, v) in xi.iter().enumerate().take(nx) {
                u -= self.k[(i, j)] * v;
            }
            for (g, w) in self.preview.iter().zip(ahead) {
                u -= g[i] * w;
            }
            let [lo, hi] = self.range[i];
            let c = u.clamp(lo, hi);
            clipped |= c != u;
            *o = c;
        }
        clipped
    }
}

/// Each actuator's command range [min, max] [N]: a kangaroo corner's muscles' at rest
/// ([`crate::pam_command_range`] of the model with that corner's leg), unlimited on a strut.
pub fn command_ranges(
    model: &Model,
    build: &VehicleBuild,
) -> Result<[[f64; 2]; MAX_VEHICLE_ACTUATORS], ModelError> {
    let mut range = [[f64::NEG_INFINITY, f64::INFINITY]; MAX_VEHICLE_ACTUATORS];
    for ((corner, index), axle) in [&build.params.front, &build.params.rear]
        .into_iter()
        .zip(&build.car.corners)
        .zip(["front", "rear"])
    {
        if let Corner::Kangaroo(k) = corner {
            let leg_model = crate::vehicle::assemble::corner_model(model, &k.leg);
            let r = crate::modes::mode::pam_command_range(&leg_model)
                .map_err(|e| crate::vehicle::assemble::at_corner(e, axle))?;
            let first = build.car.system.lines[index.first_line]
                .actuator
                .unwrap_or(0);
            range[first..first + 3].copy_from_slice(&r);
        }
    }
    Ok(range)
}

/// The regulator of `mode` for the half car of `model` at `speed_mps` with the seat `seat`:
/// what a run of it uses, built alone (to read its gains and its linear costs).
pub fn vehicle_regulator(
    model: &Model,
    speed_mps: f64,
    seat: Seat,
    mode: VehicleMode,
) -> Result<VehicleRegulator, ModelError> {
    let build = crate::vehicle::assemble::build_vehicle(model)?;
    let road = kangaroo_road::Flat;
    let lead = build.params.wheelbase / speed_mps;
    let mut plant =
        VehiclePlant::new(&build.car, &road, lead).with_actuators(model.pam.lag().time_constant);
    VehicleRegulator::design(model, &build, &mut plant, mode, seat)
}

fn design_error(model: &Model, e: kangaroo_control::ControlError) -> ModelError {
    ModelError::Invalid {
        key: "lqr.force_weight".into(),
        value: model.lqr.force_weight.to_string(),
        allowed: format!(
            "weights the regulator can be designed for: lqr.force_weight within a few decades of the default 2.07e-9 beside lqr.acc_weight, lqr.tyre_load_weight and lqr.deflection_weight (the design failed: {e})"
        ),
    }
}
