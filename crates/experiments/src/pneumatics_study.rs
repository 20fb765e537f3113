//! "What ride this leg buys per watt": every controller of the control study on valve-fed
//! muscles (`pam.dynamics = "valve"`, the default valves and supply), and the comfort each
//! compressor-power budget buys.
//!
//! The comfort per watt comes from two families of controllers on valve-fed muscles, on class
//! C at 60 km/h ([`WATT_CASE`]) over the control study's held-out seeds:
//! - `lqr` with its force weight `lqr.force_weight` scaled by [`LQR_FORCE_WEIGHT_SCALES`]: a
//!   heavier weight on the commands asks the muscles for less, and so for less air;
//! - `pid` with every gain of the three lines scaled by [`PID_GAIN_SCALES`];
//!
//! beside `passive` (no muscles, no air) and `bias` (the muscles held at their bias pressure:
//! their valves still draw air as the muscles' volumes change). The compressor of these runs
//! delivers what the largest budget pays for ([`budget_delivery_lps`]), so that a point within a
//! budget is fed by a compressor of that budget. At each budget of [`WATT_BUDGETS`] the best
//! point is the one of lowest Wk a_w whose `compressor_power_w` is within it.

use crate::control_study::{ControlRow, ControlStudyConfig, control_study, evaluate, mean, metric};
use crate::error::ExperimentError;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Method, Mode, Model, PamDynamics, RoadTables, Scenario};
use kangaroo_study::{Batch, Evaluated};

/// The compressor-power budgets per corner [W].
pub const WATT_BUDGETS: [f64; 4] = [50.0, 100.0, 200.0, 500.0];

/// The road of the comfort per watt: (ISO 8608 class, speed [km/h]).
pub const WATT_CASE: (char, f64) = ('C', 60.0);

/// The scales of `lqr.force_weight` of the `lqr` family.
pub const LQR_FORCE_WEIGHT_SCALES: [f64; 8] = [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 1e4];

/// The scales of every PID gain of the `pid` family.
pub const PID_GAIN_SCALES: [f64; 7] = [1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625];

/// The metrics of a point of the comfort per watt: (name, column heading).
pub const WATT_METRICS: [(&str, &str); 7] = [
    ("body_acc_wk_rms_mps2", "Wk a_w [m/s²]"),
    ("dynamic_tyre_load_rms_n", "dyn. tyre load RMS [N]"),
    ("suspension_deflection_rms_m", "deflection RMS [m]"),
    ("compressor_power_w", "compressor [W]"),
    ("air_drawn_lps", "air drawn [l/s free]"),
    ("valve_saturated_fraction", "valves saturated [-]"),
    ("supply_pressure_min_pa", "supply min [Pa]"),
];

/// Index in [`WATT_METRICS`] of the compressor power.
pub const WATT_POWER: usize = 3;

/// One controller of a family on the road of [`WATT_CASE`].
#[derive(Debug, Clone, PartialEq)]
pub struct WattPoint {
    /// The mode.
    pub mode: Mode,
    /// The scale of its knob (1 for `passive` and `bias`).
    pub scale: f64,
    /// Mean of each [`WATT_METRICS`] entry over the completed runs (NaN if none).
    pub means: Vec<f64>,
    /// Runs that did not complete.
    pub failed: usize,
}

/// The best point within one budget.
#[derive(Debug, Clone, PartialEq)]
pub struct BudgetRow {
    /// The budget [W].
    pub budget_w: f64,
    /// Index in [`PneumaticsStudy::points`] of the point of lowest Wk within it, if any.
    pub best: Option<usize>,
}

/// Everything the study computed.
#[derive(Debug, Clone, PartialEq)]
pub struct PneumaticsStudy {
    /// Every mode of the control study on valve-fed muscles with the model's supply.
    pub valve: Vec<ControlRow>,
    /// The points of the comfort per watt: `passive`, `bias`, then the `lqr` and `pid`
    /// families.
    pub points: Vec<WattPoint>,
    /// The best point at each budget of [`WATT_BUDGETS`].
    pub budgets: Vec<BudgetRow>,
    /// The compressor delivery of the comfort-per-watt runs [l/s of free air].
    pub watt_delivery_lps: f64,
    /// The set pressure of the model's own supply, which the valve-fed control study runs on,
    /// gauge [Pa].
    pub supply_pressure_pa: f64,
    /// The delivery of the model's own compressor [l/s of free air].
    pub supply_delivery_lps: f64,
    /// The shaft power of the model's own compressor at full delivery [W].
    pub supply_power_w: f64,
}

/// `model` with valve-fed muscles, its fixed RK4 step shortened where the valves need it
/// ([`kangaroo_sim::PamSettings::largest_rk4_step`]) to the longest that divides the
/// controller's sample period (the reproduction's 1 ms becomes 0.5 ms on the default valves).
pub fn valve_model(model: &Model) -> Model {
    let mut m = model.clone();
    m.pam.dynamics = PamDynamics::Valve;
    if let (Method::Rk4, Some(largest)) = (m.solver.method, m.pam.largest_rk4_step())
        && m.solver.step > largest
    {
        let period = m.control.sample_period;
        m.solver.step = period / (period / largest).ceil();
    }
    m
}

/// The delivery of a compressor whose shaft power at the supply pressure of `model` is the
/// largest budget of [`WATT_BUDGETS`] [l/s].
pub fn budget_delivery_lps(model: &Model) -> f64 {
    let supply = &model.pam.supply;
    let budget = WATT_BUDGETS.iter().copied().fold(0.0, f64::max);
    // compressor_power is linear in the free air: W per (l/s).
    budget / supply.compressor_power(1e-3)
}

/// A family of the comfort per watt: its modes, and its models with the scale of their knob.
type Family = (Vec<Mode>, Vec<(f64, Model)>);

/// Runs the study on `model` (its pneumatics replaced by valve-fed muscles).
pub fn pneumatics_study(
    model: &Model,
    config: &ControlStudyConfig,
) -> Result<PneumaticsStudy, ExperimentError> {
    let valve = valve_model(model);
    let rows = control_study(&valve, config)?;
    let mut fed = valve.clone();
    fed.pam.supply.delivery_lps = budget_delivery_lps(&valve);
    let (class, speed_kmh) = WATT_CASE;
    let scenarios = (0..config.seeds)
        .map(|k| {
            let seed = crate::control_study::CONTROL_FIRST_SEED + k;
            let spec = format!("iso8608:class={class},band={},seed={seed}", config.band);
            Ok(Scenario {
                road: RoadSpec::parse(&spec).map_err(|e| ExperimentError::Config {
                    field: "comfort per watt road".into(),
                    value: spec.clone(),
                    allowed: e.to_string(),
                })?,
                speed_kmh,
                duration: config.duration_s,
                record_every: Scenario::RECORD_START_ONLY,
            })
        })
        .collect::<Result<Vec<_>, ExperimentError>>()?;
    let roads = RoadTables::default();
    let mut points = Vec::new();
    let families: [Family; 3] = [
        (vec![Mode::Passive, Mode::Bias], vec![(1.0, fed.clone())]),
        (
            vec![Mode::Lqr],
            LQR_FORCE_WEIGHT_SCALES
                .iter()
                .map(|&s| {
                    let mut m = fed.clone();
                    m.lqr.force_weight *= s;
                    (s, m)
                })
                .collect(),
        ),
        (
            vec![Mode::Pid],
            PID_GAIN_SCALES
                .iter()
                .map(|&s| {
                    let mut m = fed.clone();
                    for g in [&mut m.pid.foot, &mut m.pid.calf, &mut m.pid.thigh] {
                        (g.kp, g.ki, g.kd) = (g.kp * s, g.ki * s, g.kd * s);
                    }
                    (s, m)
                })
                .collect(),
        ),
    ];
    for (modes, models) in families {
        let (scales, models): (Vec<f64>, Vec<Model>) = models.into_iter().unzip();
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &modes,
            allow_unstable: false,
            roads: Some(&roads),
        };
        let runs = evaluate(&batch, config.threads)?;
        for (i, &scale) in scales.iter().enumerate() {
            for (k, &mode) in modes.iter().enumerate() {
                let of: Vec<&Evaluated> = (0..scenarios.len())
                    .map(|s| &runs[batch.index(i, s, k)])
                    .collect();
                points.push(WattPoint {
                    mode,
                    scale,
                    means: WATT_METRICS
                        .iter()
                        .map(|(name, _)| mean(of.iter().filter_map(|r| metric(r, name))))
                        .collect(),
                    failed: of
                        .iter()
                        .filter(|r| matches!(r, Evaluated::Failed(_)))
                        .count(),
                });
            }
        }
    }
    let budgets = best_within(&points);
    Ok(PneumaticsStudy {
        valve: rows,
        points,
        budgets,
        watt_delivery_lps: fed.pam.supply.delivery_lps,
        supply_pressure_pa: valve.pam.supply.pressure,
        supply_delivery_lps: valve.pam.supply.delivery_lps,
        supply_power_w: valve
            .pam
            .supply
            .compressor_power(1e-3 * valve.pam.supply.delivery_lps),
    })
}

/// The point of lowest Wk a_w within each budget of [`WATT_BUDGETS`] (a point is within it
/// when its mean compressor power is at most the budget).
pub fn best_within(points: &[WattPoint]) -> Vec<BudgetRow> {
    WATT_BUDGETS
        .iter()
        .map(|&budget_w| BudgetRow {
            budget_w,
            best: points
                .iter()
                .enumerate()
                .filter(|(_, p)| p.failed == 0 && p.means[WATT_POWER] <= budget_w)
                .filter(|(_, p)| p.means[0].is_finite())
                .min_by(|a, b| a.1.means[0].total_cmp(&b.1.means[0]))
                .map(|(i, _)| i),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(mode: Mode, wk: f64, power: f64) -> WattPoint {
        let mut means = vec![f64::NAN; WATT_METRICS.len()];
        means[0] = wk;
        means[WATT_POWER] = power;
        WattPoint {
            mode,
            scale: 1.0,
            means,
            failed: 0,
        }
    }

    #[test]
    fn each_budget_takes_the_lowest_wk_within_it() {
        let points = [
            point(Mode::Passive, 1.0, 0.0),
            point(Mode::Lqr, 0.7, 450.0),
            point(Mode::Lqr, 0.8, 150.0),
            point(Mode::Pid, 0.9, 60.0),
            point(Mode::Pid, 0.5, 900.0),
        ];
        let best: Vec<Option<usize>> = best_within(&points).iter().map(|b| b.best).collect();
        assert_eq!(best, [Some(0), Some(3), Some(2), Some(1)]);
    }

    #[test]
    fn the_budget_compressor_costs_the_largest_budget() {
        let m = Model::default();
        let q = budget_delivery_lps(&m);
        let w = m.pam.supply.compressor_power(1e-3 * q);
        assert!((w - 500.0).abs() < 1e-9, "{w}");
    }
}
