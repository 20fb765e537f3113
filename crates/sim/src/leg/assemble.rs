//! What every run is built from: the leg of a model at its static balance (which runs in
//! lanes, the co-simulation, the linearisation and the modes all start from) and the road of a
//! scenario, tabulated where it is costly to evaluate.

use crate::error::ModelError;
use crate::leg::pam_bank::PAMS;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::solver::integrator::{Method, SolverParams, fixed_steps};
use kangaroo_mechanics::{Balance, Leg, Preloads, equilibrium_leg};
use kangaroo_road::Road;
use serde::Serialize;

/// Time step of the quintic Hermite table that stands in for costly roads (ISO 8608 harmonic
/// sums) [s]: at 0.25 ms it reproduces the exact road's body response to ~1e-13 m/s² on a class D
/// road at 60 km/h and cuts the run time by 2.5× (`kangaroo_road::Tabulated`).
pub const ROAD_TABLE_STEP: f64 = 2.5e-4;

/// The step of the road table of a run whose controller samples every `sample_period` [s],
/// integrated by `solver`: [`ROAD_TABLE_STEP`], or half of RK4's step where that is longer.
///
/// RK4 samples the road at the start, the middle and the end of each of its equal steps `h`
/// ([`fixed_steps`] of each sample period; Butcher nodes `c = 0, ½, ½, 1`), so every time it
/// asks for falls on a node of a table of step `h/2`, where the quintic is the road's own value,
/// slope and curvature: the same road as the finer table gives there, for half its cost.
/// Between nodes (adaptive steps, or `h/2` under [`ROAD_TABLE_STEP`]) the finer table keeps the
/// interpolation error at its stated bound.
pub fn road_table_step(solver: &SolverParams, sample_period: f64) -> f64 {
    match solver.method {
        Method::Rk4 => {
            let (_, h) = fixed_steps(sample_period, solver.step);
            (0.5 * h).max(ROAD_TABLE_STEP)
        }
        Method::Dopri5 => ROAD_TABLE_STEP,
    }
}

/// The road `run` builds for `scenario` under `model`: `scenario.road` tabulated over its
/// duration with [`road_table_step`] where it is costly to evaluate.
///
/// The road is probed at [`ROAD_PROBES`] instants spread over the run (and a table is checked
/// at every node as it is built): a road that is not finite there is an error before the run.
pub fn build_road(model: &Model, scenario: &Scenario) -> Result<Box<dyn Road>, ModelError> {
    let error = |e: kangaroo_road::RoadError| ModelError::Road {
        spec: scenario.road.to_string(),
        message: e.to_string(),
    };
    // A look-ahead sensor reads the road beyond the tyre, to its reach after the run's end.
    let ahead = model.preview.lookahead_time(scenario.speed_mps());
    let road = scenario
        .road
        .build_tabulated(
            scenario.speed_mps(),
            scenario.duration + ahead,
            road_table_step(&model.solver, model.control.sample_period),
        )
        .map_err(|e| match e {
            kangaroo_road::RoadError::ProfileEnds { length_m, .. } if ahead > 0.0 => {
                let v = scenario.speed_mps();
                let reach = v * ahead;
                ModelError::Invalid {
                    key: "preview.distance_m".into(),
                    value: model.preview.distance_m.to_string(),
                    allowed: format!(
                        "a look-ahead that stays on the measured profile: it covers {length_m} m, \
                         the run drives {:.3} m and the sensor reads {reach:.3} m beyond the \
                         tyre, so {:.3} m are missing; give --duration at most {:.4} s, a \
                         shorter look-ahead, or say what lies beyond the end with \
                         `extend=hold` or `extend=repeat`",
                        v * scenario.duration,
                        v * scenario.duration + reach - length_m,
                        ((length_m - reach) / v).max(0.0),
                    ),
                }
            }
            e => error(e),
        })?;
    for i in 0..=ROAD_PROBES {
        let t = scenario.duration * i as f64 / ROAD_PROBES as f64;
        kangaroo_road::RoadError::check_finite(t, &road.sample(t)).map_err(error)?;
    }
    Ok(road)
}

/// Instants at which [`build_road`] checks that a road is finite, beside its start.
pub const ROAD_PROBES: usize = 1000;

/// The static balance a run starts from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumReport {
    /// Solved static line tensions and tyre force [N]: spring preload plus muscle tension.
    pub preloads: Preloads,
    /// Static tension of each muscle (foot, calf, thigh), taken off its line's spring preload
    /// [N] (0 in passive mode).
    pub pam_static_tension_n: [f64; PAMS],
    /// Static tyre compression [m].
    pub tyre_deflection_m: f64,
    /// Remaining generalized force per independent coordinate [N or N·m].
    pub residual: Vec<(String, f64)>,
}

/// Largest static tyre compression a model may have [m]: a passenger-car tyre's section height
/// is about 0.1–0.15 m, so a static deflection beyond 0.1 m puts the rim on the road (the paper's
/// model, with the tyre of `docs/model.md`, has 0.025 m).
pub const MAX_STATIC_TYRE_DEFLECTION: f64 = 0.1;

/// Builds the leg of `model` at its static equilibrium.
///
/// A balance that no tyre could carry is refused: a tyre force that is not a compression (the
/// wheel would hang in the air at rest) or a static tyre deflection beyond
/// [`MAX_STATIC_TYRE_DEFLECTION`].
pub fn build_leg(model: &Model) -> Result<(Leg, EquilibriumReport), ModelError> {
    if model.vehicle.is_some() {
        return Err(ModelError::Invalid {
            key: "vehicle".into(),
            value: "a half car".into(),
            allowed: "the quarter leg here: this runs one leg, and the half car (a [vehicle] section or --vehicle half-car) runs in `kangaroo simulate` (and Python's `simulate`), `response` (Python's `vehicle_response`), `modes`, `ensemble`, `tune`, `sensitivity`, `fmu` and `vehicle-study`; leave out [vehicle] to run the leg".into(),
        });
    }
    let (leg, balance) = equilibrium_leg(&model.leg, model.variant, model.preload)?;
    let report = report(&leg, &balance, model);
    let (force, k) = (report.preloads.tyre, model.leg.tyre.stiffness);
    if force.is_nan() || force <= 0.0 {
        return Err(ModelError::Invalid {
            key: "leg".into(),
            value: format!("static tyre force {force} N"),
            allowed: "a leg whose static balance presses the tyre on the road (a positive tyre force); check the masses and leg.gravity".into(),
        });
    }
    if report.tyre_deflection_m > MAX_STATIC_TYRE_DEFLECTION {
        return Err(ModelError::Invalid {
            key: "leg.tyre.stiffness".into(),
            value: k.to_string(),
            allowed: format!(
                "a stiffness of at least {:.0} N/m: with {k} N/m the static tyre deflection under {force:.0} N is {:.4} m, more than {MAX_STATIC_TYRE_DEFLECTION} m (a tyre's section height; the rim would be on the road)",
                force / MAX_STATIC_TYRE_DEFLECTION,
                report.tyre_deflection_m
            ),
        });
    }
    Ok((leg.clone(), report))
}

/// The names of the bump stops of the leg of `model` (none if the leg cannot be built).
pub fn stop_names(model: &Model) -> Vec<String> {
    build_leg(model)
        .map(|(leg, _)| leg.system.stops.iter().map(|s| s.name.clone()).collect())
        .unwrap_or_default()
}

fn report(leg: &Leg, b: &Balance, model: &Model) -> EquilibriumReport {
    let names = leg
        .system
        .independent()
        .iter()
        .map(|&k| leg.system.coords[k].name.clone());
    EquilibriumReport {
        preloads: Preloads::from_slice(&b.x),
        pam_static_tension_n: [0.0; PAMS],
        tyre_deflection_m: b.x[3] / model.leg.tyre.stiffness,
        residual: names.zip(b.residual.iter().copied()).collect(),
    }
}
