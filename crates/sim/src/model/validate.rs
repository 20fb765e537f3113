//! Range and consistency checks of a resolved model, in one place. Each failure names the
//! dotted key, the value and what is allowed.

use crate::error::ModelError;
use crate::model::model_file::Model;
use crate::solver::integrator::Method;
use kangaroo_control::MAX_RESOLUTION;
use kangaroo_mechanics::LegParams;

/// Longest rod a leg may have [m] (the paper's are 0.21–0.42 m).
pub const MAX_ROD_LENGTH: f64 = 5.0;

/// Heaviest body a model may have [kg] (the paper's quarter vehicle is 450 kg).
pub const MAX_MASS: f64 = 1.0e4;

/// Longest `mpc.horizon` a model may have [samples].
pub const MAX_MPC_SAMPLES: usize = 200;

/// Stiffest tyre a model may have [N/m] (a car tyre is ≈ 2e5).
pub const MAX_TYRE_STIFFNESS: f64 = 1.0e8;

struct Check(Vec<ModelError>);

impl Check {
    fn rule(&mut self, ok: bool, key: &str, value: f64, allowed: &str) {
        if !ok || !value.is_finite() {
            self.0.push(ModelError::Invalid {
                key: key.into(),
                value: kangaroo_analysis::in_message(value),
                allowed: allowed.into(),
            });
        }
    }
    fn positive(&mut self, key: &str, v: f64, unit: &str) {
        self.rule(v > 0.0, key, v, &format!("a positive number [{unit}]"));
    }
    fn non_negative(&mut self, key: &str, v: f64, unit: &str) {
        self.rule(v >= 0.0, key, v, &format!("zero or more [{unit}]"));
    }
}

impl Model {
    /// Checks every key's range and the keys' consistency; returns the first violation.
    pub fn validate(&self) -> Result<(), ModelError> {
        let mut c = Check(Vec::new());
        check_leg(&mut c, "leg", &self.leg);
        if let Some(v) = &self.vehicle {
            for (axle, corner) in [("front", &v.front), ("rear", &v.rear)] {
                if corner.leg.as_ref().is_some_and(|t| !t.is_empty()) {
                    check_leg(
                        &mut c,
                        &format!("vehicle.{axle}.leg"),
                        &corner.leg_of(axle, &self.leg)?,
                    );
                }
            }
        }
        check_control_and_solver(&mut c, self);
        check_fuzzy(&mut c, self);
        check_pid(&mut c, self);
        check_skyhook(&mut c, self);
        check_lqr(&mut c, self);
        check_preview(&mut c, self);
        if let Some(e) = c.0.into_iter().next() {
            return Err(e);
        }
        self.pam.validate()?;
        if let Some(v) = &self.vehicle {
            v.validate()?;
        }
        if self.solver.method == Method::Rk4 {
            self.pam.check_rk4_step(self.solver.step)?;
        }
        Ok(())
    }
}

/// The keys of a leg `l` under `p` (`leg`, or a half car's corner's `vehicle.front.leg`):
/// rods, lines, tyre, bump stops and gravity.
fn check_leg(c: &mut Check, p: &str, l: &LegParams) {
    for (name, rod) in [
        ("metatarsal", &l.metatarsal),
        ("tibia", &l.tibia),
        ("femur", &l.femur),
        ("body", &l.body),
    ] {
        c.positive(&format!("{p}.{name}.length"), rod.length, "m");
        c.rule(
            rod.length <= MAX_ROD_LENGTH,
            &format!("{p}.{name}.length"),
            rod.length,
            &format!(
                "a rod length of at most {MAX_ROD_LENGTH} [m] (lengths are in metres: 280 mm is 0.28)"
            ),
        );
        c.positive(&format!("{p}.{name}.mass"), rod.mass, "kg");
        c.rule(
            rod.mass <= MAX_MASS,
            &format!("{p}.{name}.mass"),
            rod.mass,
            &format!("a mass of at most {MAX_MASS} [kg] (a quarter vehicle)"),
        );
        c.non_negative(&format!("{p}.{name}.inertia"), rod.inertia, "kg·m²");
        c.rule(
            rod.angle_deg.abs() <= 360.0,
            &format!("{p}.{name}.angle_deg"),
            rod.angle_deg,
            "an angle within ±360 [deg]",
        );
    }
    c.rule(
        l.ankle_ratio > 0.0 && l.ankle_ratio <= 1.0,
        &format!("{p}.ankle_ratio"),
        l.ankle_ratio,
        "a fraction of rod 1 in (0, 1] [-]",
    );
    for (name, line) in [("foot", &l.foot), ("calf", &l.calf), ("thigh", &l.thigh)] {
        c.non_negative(&format!("{p}.{name}.stiffness"), line.stiffness, "N/m");
        c.non_negative(&format!("{p}.{name}.damping"), line.damping, "N·s/m");
    }
    c.positive(&format!("{p}.tyre.mass"), l.tyre.mass, "kg");
    c.positive(&format!("{p}.tyre.stiffness"), l.tyre.stiffness, "N/m");
    c.rule(
        l.tyre.stiffness <= MAX_TYRE_STIFFNESS,
        &format!("{p}.tyre.stiffness"),
        l.tyre.stiffness,
        &format!(
            "a tyre stiffness of at most {MAX_TYRE_STIFFNESS:e} [N/m] (a stiffer tyre is a rigid wheel, and its mode is beyond any integrator step)"
        ),
    );
    c.non_negative(&format!("{p}.tyre.damping"), l.tyre.damping, "N·s/m");
    c.non_negative(
        &format!("{p}.stops.stiffness"),
        l.stops.stiffness,
        "N·m/rad",
    );
    c.non_negative(&format!("{p}.stops.damping"), l.stops.damping, "N·m·s/rad");
    c.rule(
        (1.0..=5.0).contains(&l.stops.exponent),
        &format!("{p}.stops.exponent"),
        l.stops.exponent,
        "an exponent in [1, 5] (1 is linear; Adams's contact default is 2.2; below 1 the stop is infinitely stiff at first touch)",
    );
    c.rule(
        l.stops.reference_deg > 0.0 && l.stops.reference_deg <= 10.0,
        &format!("{p}.stops.reference_deg"),
        l.stops.reference_deg,
        "a penetration in (0, 10] [deg]",
    );
    c.rule(
        l.stops.full_damping_deg > 0.0 && l.stops.full_damping_deg <= 10.0,
        &format!("{p}.stops.full_damping_deg"),
        l.stops.full_damping_deg,
        "a penetration in (0, 10] [deg]",
    );
    for (name, t, rod) in [
        ("theta1", &l.stops.theta1, &l.metatarsal),
        ("theta2", &l.stops.theta2, &l.tibia),
        ("theta3", &l.stops.theta3, &l.femur),
    ] {
        let key = format!("{p}.stops.{name}");
        c.rule(
            t.min_deg < t.max_deg,
            &format!("{key}.min_deg"),
            t.min_deg,
            &format!("less than {key}.max_deg = {} [deg]", t.max_deg),
        );
        // The limit on the wrong side of the static angle is the one named.
        let contains = format!(
            "a travel range [{}, {}] that contains the static angle {} [deg]",
            t.min_deg, t.max_deg, rod.angle_deg
        );
        c.rule(
            rod.angle_deg > t.min_deg,
            &format!("{key}.min_deg"),
            t.min_deg,
            &contains,
        );
        c.rule(
            rod.angle_deg < t.max_deg,
            &format!("{key}.max_deg"),
            t.max_deg,
            &contains,
        );
    }
    c.positive(&format!("{p}.gravity"), l.gravity, "m/s²");
}

/// The `[control]` and `[solver]` keys: the sample period, the sensors and the steps.
fn check_control_and_solver(c: &mut Check, model: &Model) {
    let s = &model.solver;
    let ts = model.control.sample_period;
    c.positive("control.sample_period", ts, "s");
    let so = &model.control.sensors;
    for (key, v, unit) in [
        ("body_acc_std", so.body_acc_std, "m/s²"),
        ("body_vel_std", so.body_vel_std, "m/s"),
        ("body_z_std", so.body_z_std, "m"),
        ("deflection_std", so.deflection_std, "m"),
    ] {
        c.non_negative(&format!("control.sensors.{key}"), v, unit);
    }
    c.rule(
        so.delay_samples <= kangaroo_control::MAX_DELAY_SAMPLES,
        "control.sensors.delay_samples",
        so.delay_samples as f64,
        &format!(
            "0 … {} whole samples [-]",
            kangaroo_control::MAX_DELAY_SAMPLES
        ),
    );
    c.rule(
        s.step >= crate::solver::work_limits::MIN_STEP && s.step <= ts,
        "solver.step",
        s.step,
        &format!(
            "a step in [{:e}, control.sample_period = {ts}] [s]",
            crate::solver::work_limits::MIN_STEP
        ),
    );
    if s.method == Method::Dopri5 {
        c.positive("solver.rtol", s.rtol, "-");
        c.positive("solver.atol", s.atol, "state units");
        c.positive("solver.max_step", s.max_step, "s");
        c.rule(
            s.min_step >= crate::solver::work_limits::MIN_ADAPTIVE_STEP && s.min_step < s.max_step,
            "solver.min_step",
            s.min_step,
            &format!(
                "a step in [{:e}, solver.max_step = {}) [s]",
                crate::solver::work_limits::MIN_ADAPTIVE_STEP,
                s.max_step
            ),
        );
    }
}

/// The `[fuzzy]` keys.
fn check_fuzzy(c: &mut Check, model: &Model) {
    let f = &model.fuzzy;
    c.positive("fuzzy.k_e", f.k_e, "s²/m");
    c.positive("fuzzy.k_ec", f.k_ec, "s³/m");
    for (i, k) in f.k_u.iter().enumerate() {
        c.rule(
            *k != 0.0,
            &format!("fuzzy.k_u[{i}]"),
            *k,
            "a non-zero factor, its sign the line's sign convention [N]",
        );
    }
    c.non_negative(
        "fuzzy.ec_filter_time_constant",
        f.ec_filter_time_constant,
        "s",
    );
    c.rule(
        true,
        "fuzzy.desired_body_acc",
        f.desired_body_acc,
        "a finite number [m/s²]",
    );
    c.rule(
        (2..=MAX_RESOLUTION).contains(&f.resolution),
        "fuzzy.resolution",
        f.resolution as f64,
        &format!("a whole number of points in [2, {MAX_RESOLUTION}] [-]"),
    );
}

/// The `[pid]` keys.
fn check_pid(c: &mut Check, model: &Model) {
    let p = &model.pid;
    for (name, g) in [("foot", &p.foot), ("calf", &p.calf), ("thigh", &p.thigh)] {
        for (k, v) in [("kp", g.kp), ("ki", g.ki), ("kd", g.kd)] {
            c.rule(true, &format!("pid.{name}.{k}"), v, "a finite gain");
        }
    }
    c.non_negative(
        "pid.derivative_filter_time_constant",
        p.derivative_filter_time_constant,
        "s",
    );
    c.non_negative("pid.back_calculation_gain", p.back_calculation_gain, "1/s");
    for (i, [lo, hi]) in p.output_limits.iter().enumerate() {
        c.rule(
            lo < hi,
            &format!("pid.output_limits[{i}]"),
            *lo,
            &format!("a lower limit below the upper limit {hi} [N]"),
        );
    }
    c.rule(
        true,
        "pid.desired_body_acc",
        p.desired_body_acc,
        "a finite number [m/s²]",
    );
}

/// The `[skyhook]` keys.
fn check_skyhook(c: &mut Check, model: &Model) {
    let k = &model.skyhook;
    c.non_negative("skyhook.c_sky", k.c_sky, "N·s/m");
    c.non_negative("skyhook.c_ground", k.c_ground, "N·s/m");
    c.rule(
        (0.0..=1.0).contains(&k.blend),
        "skyhook.blend",
        k.blend,
        "a blend in [0, 1] (1 skyhook, 0 groundhook) [-]",
    );
    c.positive("skyhook.cutoff_hz", k.cutoff_hz, "Hz");
}

/// The `[preview]` and `[preview_lqr]` keys.
fn check_preview(c: &mut Check, model: &Model) {
    let p = &model.preview;
    c.rule(
        p.distance_m >= 0.0 && p.distance_m <= 50.0,
        "preview.distance_m",
        p.distance_m,
        "a look-ahead distance in [0, 50] [m] (0 = no preview)",
    );
    c.non_negative(
        "preview.spacing_m",
        p.spacing_m,
        "m (0 = the travel in one sample)",
    );
    c.non_negative("preview.height_noise_m", p.height_noise_m, "m");
    c.non_negative("preview.delay_s", p.delay_s, "s");
    let problems = model
        .preview_lqr
        .problems("preview_lqr")
        .into_iter()
        .chain(model.mpc.weights.problems("mpc.weights"));
    for (key, v, allowed) in problems {
        c.rule(false, &key, v, allowed);
    }
    let m = &model.mpc;
    c.rule(
        (1..=MAX_MPC_SAMPLES).contains(&m.horizon),
        "mpc.horizon",
        m.horizon as f64,
        &format!(
            "a horizon of 1 to {MAX_MPC_SAMPLES} samples (one dense QP per sample: 200 moves take ~0.1 s each)"
        ),
    );
    let blocks = m
        .move_blocks
        .iter()
        .try_fold(0usize, |a, &b| a.checked_add(b));
    if !m.move_blocks.is_empty() && (blocks != Some(m.horizon) || m.move_blocks.contains(&0)) {
        c.0.push(ModelError::Invalid {
            key: "mpc.move_blocks".into(),
            value: format!("{:?}", m.move_blocks),
            allowed: format!(
                "blocks of at least one sample each summing to mpc.horizon = {}, or [] for a move per sample (e.g. --set 'mpc.move_blocks=[]')",
                m.horizon
            ),
        });
    }
    c.rule(
        m.soft_every >= 1,
        "mpc.soft_every",
        m.soft_every as f64,
        "1 or more (check the soft bounds at every k-th step)",
    );
    c.rule(
        m.deflection_min_m < 0.0,
        "mpc.deflection_min_m",
        m.deflection_min_m,
        "a negative lower end: the rest posture inside the travel [m]",
    );
    c.rule(
        m.deflection_max_m > 0.0,
        "mpc.deflection_max_m",
        m.deflection_max_m,
        "a positive upper end: the rest posture inside the travel [m]",
    );
    c.rule(
        (0.0..=1e6).contains(&m.penalty),
        "mpc.penalty",
        m.penalty,
        "a price in [0, 1e6] times the cost's weight (beyond, the QP is too badly scaled to solve) [-]",
    );
    for (key, v) in [
        ("mpc.deflection_min_m", m.deflection_min_m),
        ("mpc.deflection_max_m", m.deflection_max_m),
    ] {
        c.rule(
            v.abs() <= 1.0,
            key,
            v,
            "a travel within ±1 m (a wider bound is no bound; the QP cannot scale it) [m]",
        );
    }
    c.rule(
        m.tolerance > 0.0 && m.tolerance < 1.0,
        "mpc.tolerance",
        m.tolerance,
        "a relative tolerance in (0, 1)",
    );
    c.rule(
        m.max_iterations >= 1,
        "mpc.max_iterations",
        m.max_iterations as f64,
        "1 or more QP iterations per sample",
    );
}

/// The `[lqr]` keys: each weight and intensity, and a cost on at least one output.
fn check_lqr(c: &mut Check, model: &Model) {
    for (key, v, zero_ok, unit) in model.lqr.checks() {
        if zero_ok {
            c.non_negative(key, v, unit);
        } else {
            c.positive(key, v, unit);
        }
    }
    c.rule(
        model.lqr.acc_weight + model.lqr.tyre_load_weight + model.lqr.deflection_weight > 0.0,
        "lqr.acc_weight",
        model.lqr.acc_weight,
        "a weight > 0 on at least one of body acceleration, tyre load and deflection",
    );
}
