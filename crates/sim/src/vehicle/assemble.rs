//! The half car of a model at its static balance, and the road under its two wheels.

use crate::error::ModelError;
use crate::leg::assemble::{MAX_STATIC_TYRE_DEFLECTION, ROAD_PROBES, road_table_step};
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use kangaroo_mechanics::{
    Balance, Corner, HalfCar, HalfCarParams, HalfCarPreloads, MechError, equilibrium_half_car,
};
use kangaroo_road::Road;

/// The most a conventional strut may be squeezed at rest [m]: its length at the static
/// posture (the quarter car's 0.3 m).
pub const MAX_STRUT_SQUEEZE_M: f64 = 0.3;

/// A half car at rest, with what its balance found.
#[derive(Debug, Clone)]
pub struct VehicleBuild {
    /// The vehicle's data.
    pub params: HalfCarParams,
    /// The assembled half car.
    pub car: HalfCar,
    /// The solved preloads and tyre forces.
    pub preloads: HalfCarPreloads,
    /// The static balance in the vehicle's own variants.
    pub balance: Balance,
}

impl VehicleBuild {
    /// Why the half car does not stand at its static balance, or `None` when it does: every
    /// mode of its linearisation there decays (`kangaroo_mechanics::modes`), else the legs
    /// fold under the body (as `kangaroo --vehicle half-car modes` shows).
    pub fn unstable(&self) -> Result<Option<String>, ModelError> {
        let m = kangaroo_mechanics::modes(&self.car.system).map_err(ModelError::Mechanics)?;
        Ok((!m.stable).then(|| {
            "the half car's static balance is not stable: its legs fold under the body in this variant (`kangaroo --vehicle half-car modes` says what would hold them)".to_string()
        }))
    }
}

/// The quarter-leg model of a kangaroo corner: `model` with the corner's leg `leg` and no
/// vehicle, which its muscles are fitted to and its controller is built from.
pub(crate) fn corner_model(model: &Model, leg: &kangaroo_mechanics::LegParams) -> Model {
    let mut m = model.clone();
    m.vehicle = None;
    m.leg = *leg;
    m
}

/// `e`, raised building the `axle` corner's leg alone ([`corner_model`]), said of that corner:
/// one `[pam]` serves both corners, so a key that suits one corner's geometry may not suit the
/// other's.
pub(crate) fn at_corner(e: ModelError, axle: &str) -> ModelError {
    match e {
        ModelError::Invalid {
            key,
            value,
            allowed,
        } => ModelError::Invalid {
            key,
            value,
            allowed: format!(
                "{allowed}, at the {axle} corner (its leg: [leg] with the corner's own vehicle.{axle}.leg keys over it; one [pam] serves both corners, so each corner's geometry must suit its muscles)"
            ),
        },
        e => e,
    }
}

/// Builds the half car of `model` at its static balance: both legs' preloads and tyre forces
/// solved for the body at rest level. A model without `[vehicle]` is an error naming the key;
/// a vehicle whose legs cannot carry the body (no balance, a tyre that would not press on the
/// road, or a tyre that would bottom out) is one naming the key to change.
pub fn build_vehicle(model: &Model) -> Result<VehicleBuild, ModelError> {
    let settings = model.vehicle.as_ref().ok_or_else(|| ModelError::Invalid {
        key: "vehicle".into(),
        value: "absent".into(),
        allowed: "a half vehicle: give --vehicle half-car or a model file with a [vehicle] section"
            .into(),
    })?;
    let params = settings.params(&model.leg)?;
    let (car, preloads, balance) = equilibrium_half_car(&params).map_err(|e| match e {
        MechError::Singular { .. } => ModelError::Invalid {
            key: "vehicle".into(),
            value: "its legs".into(),
            allowed: "legs that can carry the body: no preloads hold it at rest level in this geometry; check [leg] and vehicle.cg_to_front_m".into(),
        },
        e => ModelError::Mechanics(e),
    })?;
    for (axle, force, corner) in [
        ("front", preloads.tyre_forces()[0], &params.front),
        ("rear", preloads.tyre_forces()[1], &params.rear),
    ] {
        let k = match corner {
            Corner::Kangaroo(k) => k.leg.tyre.stiffness,
            Corner::Conventional(c) => c.tyre_stiffness,
        };
        if force.is_nan() || force <= 0.0 {
            return Err(ModelError::Invalid {
                key: "vehicle.cg_to_front_m".into(),
                value: settings.cg_to_front_m.to_string(),
                allowed: format!(
                    "a balance that presses the {axle} tyre on the road: it would carry {force} N; move the CG towards the {axle} axle"
                ),
            });
        }
        if force / k > MAX_STATIC_TYRE_DEFLECTION {
            // The key that gave this tyre its stiffness.
            let own_leg = |c: &crate::model::vehicle_settings::CornerSettings| {
                c.leg
                    .as_ref()
                    .and_then(|t| t.get("tyre"))
                    .and_then(|t| t.get("stiffness"))
                    .is_some()
            };
            let corner_settings = match axle {
                "front" => &settings.front,
                _ => &settings.rear,
            };
            let key = match corner {
                Corner::Conventional(_) => format!("vehicle.{axle}.tyre_stiffness"),
                Corner::Kangaroo(_) if own_leg(corner_settings) => {
                    format!("vehicle.{axle}.leg.tyre.stiffness")
                }
                Corner::Kangaroo(_) => "leg.tyre.stiffness".to_string(),
            };
            return Err(ModelError::Invalid {
                key,
                value: format!("a static force of {force:.0} N on the {axle} tyre of {k} N/m"),
                allowed: format!(
                    "a tyre stiffness of at least {:.0} N/m (a static deflection of at most {MAX_STATIC_TYRE_DEFLECTION} m), or a lighter body",
                    force / MAX_STATIC_TYRE_DEFLECTION
                ),
            });
        }
    }
    for (axle, pre, corner) in [
        ("front", &preloads.front, &params.front),
        ("rear", &preloads.rear, &params.rear),
    ] {
        if let Corner::Conventional(c) = corner {
            // The strut's static compression under its share of the body: at most its length.
            let squeeze = -pre[0] / c.stiffness;
            if squeeze > MAX_STRUT_SQUEEZE_M {
                return Err(ModelError::Invalid {
                    key: format!("vehicle.{axle}.stiffness"),
                    value: c.stiffness.to_string(),
                    allowed: format!(
                        "a strut stiff enough to carry its share: at {} N/m it is squeezed {squeeze:.3} m at rest, more than its {MAX_STRUT_SQUEEZE_M} m; give at least {:.0} N/m",
                        c.stiffness,
                        -pre[0] / MAX_STRUT_SQUEEZE_M
                    ),
                });
            }
        }
    }
    Ok(VehicleBuild {
        params,
        car,
        preloads,
        balance,
    })
}

/// The time the front wheel leads the rear on the road, wheelbase over speed [s].
pub fn wheelbase_lead(params: &HalfCarParams, scenario: &Scenario) -> f64 {
    params.wheelbase / scenario.speed_mps()
}

/// The road a half-car run drives: `scenario.road` tabulated over the run, the front wheel at
/// the road's start at t = 0 and the rear a wheelbase behind it (on the road of `t − lead`, on
/// the road's start before that). A measured profile shorter than the run is an error naming
/// the duration.
pub fn build_vehicle_road(model: &Model, scenario: &Scenario) -> Result<Box<dyn Road>, ModelError> {
    let error = |e: kangaroo_road::RoadError| ModelError::Road {
        spec: scenario.road.to_string(),
        message: e.to_string(),
    };
    let road = scenario
        .road
        .build_tabulated(
            scenario.speed_mps(),
            scenario.duration,
            road_table_step(&model.solver, model.control.sample_period),
        )
        .map_err(error)?;
    for i in 0..=ROAD_PROBES {
        let t = scenario.duration * i as f64 / ROAD_PROBES as f64;
        kangaroo_road::RoadError::check_finite(t, &road.sample(t)).map_err(error)?;
    }
    Ok(road)
}
