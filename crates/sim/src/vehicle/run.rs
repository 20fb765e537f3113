//! A passive run of the half car: sampled every `control.sample_period`, each sample feeding
//! the vehicle's metrics ([`VehicleAccumulator`]) and, where asked, a recorded row.

use crate::error::RunError;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::solver::integrator::{Integrator, Stats, StepError};
use crate::vehicle::assemble::{build_vehicle, build_vehicle_road, wheelbase_lead};
use crate::vehicle::corner_control::CornerControllers;
use crate::vehicle::plant::{MAX_VEHICLE_ACTUATORS, VehiclePlant};
use crate::vehicle::probe::{Probes, Seat, sample};
use crate::vehicle::regulator::{VehicleMode, VehicleRegulator, command_ranges};
use kangaroo_analysis::VehicleAccumulator;
use kangaroo_mechanics::HalfCarPreloads;
use serde::Serialize;

/// Largest slide of a wheel carrier on the body a run may reach before it is stopped as
/// diverged [m].
pub const MAX_VEHICLE_DISPLACEMENT_M: f64 = 0.5;

/// Most a conventional corner's wheel may rise towards the body from rest [m]: 80 % of its
/// strut's length ([`kangaroo_mechanics::STRUT_LENGTH`]), where the strut model still holds.
pub const STRUT_TRAVEL_M: f64 = 0.8 * kangaroo_mechanics::STRUT_LENGTH;

/// Largest body pitch a run may reach before it is stopped as diverged [rad] (about 29°; a
/// car's body pitches a few degrees).
pub const MAX_VEHICLE_PITCH_RAD: f64 = 0.5;

/// The metrics an active half-car run adds after the ride metrics
/// ([`VehicleAccumulator::finish`]): the actuators' force (RMS over actuators and samples, and
/// peak) [N], the share of samples with any command at or beyond an end of its range (clipped
/// there, or saturated there by its controller) [-], and the mean
/// mechanical power `Σ |f l̇|` they exchange with the legs [W].
pub const VEHICLE_ACTUATOR_METRICS: [&str; 4] = [
    "actuator_force_rms_n",
    "actuator_force_peak_n",
    ACTUATOR_CLIPPED,
    "actuator_power_mean_w",
];

/// The share of an active half-car run's samples with any actuator's command at or beyond an
/// end of its range [-].
pub const ACTUATOR_CLIPPED: &str = "actuator_clipped_fraction";

/// The metric names of a half-car run, in order: the ride metrics, then
/// [`VEHICLE_ACTUATOR_METRICS`] (which a passive run does not have).
pub fn vehicle_metric_names() -> Vec<String> {
    let ride = VehicleAccumulator::new(1e-3, [1.0, 1.0])
        .map(|m| m.finish().into_iter().map(|(k, _)| k).collect())
        .unwrap_or_default();
    [ride, VEHICLE_ACTUATOR_METRICS.map(String::from).to_vec()].concat()
}

/// One recorded instant of a half-car run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VehicleRow {
    /// Time [s].
    pub t: f64,
    /// Road height under the front and the rear tyre [m].
    pub road_z_m: [f64; 2],
    /// Body heave at the CG [m].
    pub body_z_m: f64,
    /// Body pitch, nose up [rad].
    pub pitch_rad: f64,
    /// The metrics' sample at this instant.
    pub sample: VehicleSampleRow,
    /// Each actuator's force, by actuator index (0 passive) [N].
    pub actuator_force_n: [f64; MAX_VEHICLE_ACTUATORS],
}

/// [`VehicleSample`] as recorded.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VehicleSampleRow {
    /// Vertical acceleration at the CG [m/s²].
    pub cg_acc_mps2: f64,
    /// Seat acceleration, fore-aft and vertical [m/s²].
    pub seat_acc_mps2: [f64; 2],
    /// Pitch acceleration [rad/s²].
    pub pitch_acc_radps2: f64,
    /// Tyre forces, front and rear [N].
    pub tyre_force_n: [f64; 2],
    /// Deflections, front and rear [m].
    pub deflection_m: [f64; 2],
}

impl From<&kangaroo_analysis::VehicleSample> for VehicleSampleRow {
    fn from(s: &kangaroo_analysis::VehicleSample) -> Self {
        Self {
            cg_acc_mps2: s.cg_acc_mps2,
            seat_acc_mps2: s.seat_acc_mps2,
            pitch_acc_radps2: s.pitch_acc_radps2,
            tyre_force_n: s.tyre_force_n,
            deflection_m: s.deflection_m,
        }
    }
}

/// What a half-car run gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleRun {
    /// The controller mode.
    #[serde(skip)]
    pub mode: VehicleMode,
    /// The metrics, in [`VehicleAccumulator::finish`]'s order.
    pub metrics: Vec<(String, f64)>,
    /// The static balance's preloads and tyre forces.
    pub preloads: HalfCarPreloads,
    /// The recorded rows (every `scenario.record_every`-th sample).
    pub rows: Vec<VehicleRow>,
    /// The channels of the actuators' forces, by actuator index (`front_foot_force_n`, …,
    /// `rear_strut_force_n`); empty when passive.
    pub actuator_channels: Vec<String>,
    /// Each bump stop's deepest penetration over the run [deg], by name (`theta1_front`, …).
    pub stop_penetration_deg: Vec<(String, f64)>,
    /// The integrator's counts.
    #[serde(skip)]
    pub stats: Stats,
}

impl VehicleRun {
    /// The metric `name`.
    pub fn metric(&self, name: &str) -> Option<f64> {
        self.metrics
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| *v)
    }
}

/// Runs the half car of `model` over `scenario` in `mode`, the front wheel at the road's start
/// and the rear a wheelbase behind. An active mode's metrics end with the actuators' force
/// (RMS and peak), the share of samples with a command clipped to its range, and the mean
/// mechanical power `Σ |f l̇|` the actuators exchange with the legs.
pub fn run_vehicle(
    model: &Model,
    scenario: &Scenario,
    seat: Seat,
    mode: VehicleMode,
) -> Result<VehicleRun, RunError> {
    scenario.validate(model.control.sample_period)?;
    if let Some(rhs) = crate::solver::work::planned_rhs(
        &model.solver,
        model.control.sample_period,
        scenario.duration,
    ) && rhs > crate::solver::work_limits::MAX_RHS_PER_RUN as f64
    {
        return Err(crate::error::ModelError::Invalid {
            key: "--duration".into(),
            value: scenario.duration.to_string(),
            allowed: format!(
                "a run of at most {} right-hand sides: this one plans {rhs:.3e}; shorten it or lengthen solver.step",
                crate::solver::work_limits::MAX_RHS_PER_RUN
            ),
        }
        .into());
    }
    let build = build_vehicle(model)?;
    let road = build_vehicle_road(model, scenario)?;
    let lead = wheelbase_lead(&build.params, scenario);
    let car = &build.car;
    let mut plant = VehiclePlant::new(car, road.as_ref(), lead);
    if mode != VehicleMode::Passive {
        let tau = model.pam.lag().time_constant;
        check_lag(model, tau)?;
        plant = plant.with_actuators(tau);
    }
    let control = match mode {
        VehicleMode::Passive => None,
        VehicleMode::Corners(m) => Some(VehicleControl::Corners(
            CornerControllers::new(model, &build, m)?,
            command_ranges(model, &build)?,
        )),
        m => Some(VehicleControl::Regulator(VehicleRegulator::design(
            model, &build, &mut plant, m, seat,
        )?)),
    };
    let mut actuation = control.map(|c| Actuators::new(car, c, plant.actuators()));
    let n = plant.dof();
    let mut y = plant.initial_state();
    let mut dy = vec![0.0; y.len()];
    let mut int = Integrator::new(model.solver, y.len());
    let period = model.control.sample_period;
    let samples = (scenario.duration / period).round() as u64;
    let static_tyre = build.preloads.tyre_forces();
    let mut metrics = VehicleAccumulator::new(period, static_tyre).map_err(|e| {
        crate::error::ModelError::Invalid {
            key: "control.sample_period".into(),
            value: period.to_string(),
            allowed: e.to_string(),
        }
    })?;
    let probes = Probes::of(car, seat);
    let mut stop_depth = vec![0.0_f64; car.system.stops.len()];
    let mech = |t: f64, sample: u64, source| RunError::Mechanics { t, sample, source };
    let mut rows = Vec::new();
    let mut k: u64 = 0;
    loop {
        let t = k as f64 * period;
        plant.rhs_at(t, &y, &mut dy).map_err(|e| mech(t, k, e))?;
        let s = sample(&plant, &probes);
        check_state(car, &y, n, t, k)?;
        metrics.push(&s);
        for (deepest, st) in stop_depth.iter_mut().zip(&plant.ws.stops) {
            *deepest = deepest.max(st.penetration);
        }
        if let Some(act) = &mut actuation {
            act.sample(&mut plant, &y, t);
        }
        if k.is_multiple_of(scenario.record_every.max(1) as u64) {
            let (road_z, _) = plant.roads(t);
            rows.push(VehicleRow {
                t,
                road_z_m: road_z,
                body_z_m: y[0],
                pitch_rad: y[1],
                sample: VehicleSampleRow::from(&s),
                actuator_force_n: plant.forces(&y),
            });
        }
        if k == samples {
            break;
        }
        int.advance(&mut plant, t, t + period, &mut y)
            .map_err(|e| match e {
                StepError::Rhs(e) => mech(t, k, e),
                StepError::StepTooSmall { t, h } => RunError::StepTooSmall { t, h },
                StepError::WorkLimit { t, rhs } => RunError::WorkLimit { t, rhs },
            })?;
        k += 1;
    }
    let mut metrics = metrics.finish();
    if let Some(act) = &actuation {
        metrics.extend(act.finish(samples + 1));
    }
    let actuator_channels = actuator_channels(car, plant.actuators());
    Ok(VehicleRun {
        mode,
        actuator_channels,
        stop_penetration_deg: car
            .system
            .stops
            .iter()
            .zip(&stop_depth)
            .map(|(st, d)| (st.name.clone(), d.to_degrees()))
            .collect(),
        metrics,
        preloads: build.preloads,
        rows,
        stats: int.stats,
    })
}

impl VehiclePlant<'_> {
    /// Evaluates at `(t, y)` so that the workspace holds that instant's forces and
    /// accelerations.
    fn rhs_at(
        &mut self,
        t: f64,
        y: &[f64],
        dy: &mut [f64],
    ) -> Result<(), kangaroo_mechanics::MechError> {
        crate::solver::integrator::OdeSystem::rhs(self, t, y, dy)
    }
}

/// What commands a half car's actuators.
enum VehicleControl {
    /// The centralised regulator.
    Regulator(VehicleRegulator),
    /// A quarter mode at each corner, with the actuators' ranges.
    Corners(CornerControllers, [[f64; 2]; MAX_VEHICLE_ACTUATORS]),
}

/// The shortest actuator lag a run integrates, in fixed steps: RK4 is stable on a lag of
/// `τ` for steps up to 2.78 τ, so a lag of three steps or more is resolved.
pub const MIN_LAG_STEPS: f64 = 3.0;

/// An actuator lag the run can integrate and its regulator can be designed for: 0 (instant)
/// or at least [`MIN_LAG_STEPS`] of `solver.step` (`rk4`'s step, `dopri5`'s first).
pub(crate) fn check_lag(model: &Model, tau: f64) -> Result<(), RunError> {
    let step = model.solver.step;
    let least = MIN_LAG_STEPS * step;
    if tau > 0.0 && tau < least * (1.0 - 1e-9) {
        return Err(crate::error::ModelError::Invalid {
            key: "pam.pressure_time_constant".into(),
            value: tau.to_string(),
            allowed: format!(
                "0 (instant actuators) or at least {} s on a half car under control: {MIN_LAG_STEPS} steps of solver.step = {step} s, so that the integrator resolves the actuators' lag",
                crate::io::output::number(least)
            ),
        }
        .into());
    }
    Ok(())
}

/// An active run's controller at its samples, and what its actuators did.
struct Actuators {
    control: VehicleControl,
    /// The line of each actuator.
    lines: [usize; MAX_VEHICLE_ACTUATORS],
    /// Actuators.
    m: usize,
    /// The reference coordinates.
    reference: Vec<f64>,
    /// The state's deviation from rest.
    x: Vec<f64>,
    /// Road heights under the rear wheel at the next samples, and their velocities.
    heights: Vec<f64>,
    ahead: Vec<f64>,
    force_sq: f64,
    force_peak: f64,
    power: f64,
    clipped: u64,
}

impl Actuators {
    fn new(car: &kangaroo_mechanics::HalfCar, control: VehicleControl, m: usize) -> Self {
        let mut lines = [0; MAX_VEHICLE_ACTUATORS];
        for (k, l) in car.system.lines.iter().enumerate() {
            if let Some(a) = l.actuator {
                lines[a] = k;
            }
        }
        let (n, nx) = match &control {
            VehicleControl::Regulator(r) => (r.preview_samples(), r.k.ncols()),
            VehicleControl::Corners(..) => (0, 0),
        };
        Self {
            control,
            lines,
            m,
            reference: car.system.reference_state(),
            x: vec![0.0; nx],
            heights: vec![0.0; n + 1],
            ahead: vec![0.0; n],
            force_sq: 0.0,
            force_peak: 0.0,
            power: 0.0,
            clipped: 0,
        }
    }

    /// At the sample at `t`, the plant evaluated at `y`: accounts for the actuators' forces and
    /// sets the next commands.
    fn sample(&mut self, plant: &mut VehiclePlant<'_>, y: &[f64], t: f64) {
        let m = self.m;
        let f = plant.forces(y);
        let mut power = 0.0;
        for i in 0..m {
            self.force_sq += f[i] * f[i];
            self.force_peak = self.force_peak.max(f[i].abs());
            power += (f[i] * plant.ws.lines[self.lines[i]].rate).abs();
        }
        self.power += power;
        let clipped = match &mut self.control {
            VehicleControl::Regulator(reg) => {
                let n = self.reference.len();
                for (j, v) in self.x.iter_mut().enumerate() {
                    *v = if j < n {
                        y[j] - self.reference[j]
                    } else {
                        y[j]
                    };
                }
                // The rear wheel's road over the next samples: what the front wheel has passed.
                let period = reg.period;
                for (j, h) in self.heights.iter_mut().enumerate() {
                    *h = plant.rear_road(t + j as f64 * period).0;
                }
                for (i, w) in self.ahead.iter_mut().enumerate() {
                    *w = (self.heights[i + 1] - self.heights[i]) / period;
                }
                let (road_z, _) = plant.roads(t);
                reg.commands(&self.x, road_z, &self.ahead, &mut plant.commands)
            }
            VehicleControl::Corners(c, range) => {
                c.commands(plant.car, &plant.ws, t, &f, range, &mut plant.commands)
            }
        };
        if clipped {
            self.clipped += 1;
        }
    }

    /// The actuators' metrics over `samples` samples.
    fn finish(&self, samples: u64) -> Vec<(String, f64)> {
        let s = samples.max(1) as f64;
        let m = self.m.max(1) as f64;
        let values = [
            (self.force_sq / (s * m)).sqrt(),
            self.force_peak,
            self.clipped as f64 / s,
            self.power / s,
        ];
        VEHICLE_ACTUATOR_METRICS
            .iter()
            .zip(values)
            .map(|(k, v)| (k.to_string(), v))
            .collect()
    }
}

/// The channel of each of the first `actuators` actuators of `car`, by actuator:
/// `{axle}_{line}_force_n` (`front_foot_force_n`, `rear_strut_force_n`).
pub(crate) fn actuator_channels(
    car: &kangaroo_mechanics::HalfCar,
    actuators: usize,
) -> Vec<String> {
    let mut names = vec![String::new(); actuators];
    for l in &car.system.lines {
        if let Some(a) = l.actuator.filter(|a| *a < actuators) {
            // Line names are `{line}_{axle}`.
            let (line, axle) = l.name.rsplit_once('_').unwrap_or((&l.name, ""));
            names[a] = format!("{axle}_{line}_force_n");
        }
    }
    names
}

/// A state that is not finite, a wheel carrier that has slid further on the body than a
/// suspension can (or closed its strut past [`STRUT_TRAVEL_M`]), a body that has risen or fallen further than the quarter leg's may
/// ([`crate::run::guard::MAX_DISPLACEMENT`]) or pitched past [`MAX_VEHICLE_PITCH_RAD`], a
/// leg's rod turned more than half a turn, or a rate past [`crate::run::guard::MAX_RATE`],
/// stops the run.
pub(crate) fn check_state(
    car: &kangaroo_mechanics::HalfCar,
    y: &[f64],
    n: usize,
    t: f64,
    sample: u64,
) -> Result<(), RunError> {
    use crate::run::guard::{MAX_DISPLACEMENT, MAX_RATE, MAX_ROTATION};
    let indep = car.system.independent();
    for (i, &v) in y.iter().enumerate().take(2 * n) {
        let (k, rate) = (indep[i % n], i >= n);
        let c = &car.system.coords[k];
        let name = if rate {
            format!("{}_rate", c.name)
        } else {
            c.name.clone()
        };
        let (limit, unit) = match (c.name.as_str(), c.kind) {
            _ if rate => (MAX_RATE, "per second"),
            ("z_body", _) => (MAX_DISPLACEMENT, "m"),
            ("pitch", _) => (MAX_VEHICLE_PITCH_RAD, "rad"),
            (_, kangaroo_mechanics::CoordKind::Length) => (MAX_VEHICLE_DISPLACEMENT_M, "m"),
            (_, kangaroo_mechanics::CoordKind::Angle) => (MAX_ROTATION, "rad"),
        };
        let from = if rate { 0.0 } else { c.reference };
        let far = (v - from).abs() > limit;
        // A strut's wheel carrier closing on its body point (the strut at zero length, its
        // force's direction lost): a real strut is on its bump stop long before.
        let strut_closed = !rate
            && (v - from) > STRUT_TRAVEL_M
            && car
                .corners
                .iter()
                .zip(["front", "rear"])
                .any(|(corner, axle)| corner.rods.is_none() && c.name == format!("z_wheel_{axle}"));
        if strut_closed {
            return Err(RunError::Diverged {
                t,
                sample,
                coord: name,
                value: v,
                why: format!(
                    "closed the strut by more than {STRUT_TRAVEL_M} m of its {} m: a strut that far from rest is on its bump stop, which the conventional corner does not model (a road too rough for it, or a force command that drives it there)",
                    kangaroo_mechanics::STRUT_LENGTH
                ),
            });
        }
        if !v.is_finite() || far {
            return Err(RunError::Diverged {
                t,
                sample,
                coord: name,
                value: v,
                why: if far {
                    format!(
                        "moved more than {limit} {unit} from rest: the half car has left its equilibrium (a road too rough for its legs, or a controller that drives it away)"
                    )
                } else {
                    "is not finite".into()
                },
            });
        }
    }
    Ok(())
}
