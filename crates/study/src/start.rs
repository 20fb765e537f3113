//! Whether a run of a model starts from a stable static equilibrium: the leg's or a half car's.

use kangaroo_sim::{Model, ModelError, StartCheck};

/// `Ok` when `model` starts from an exact and stable static equilibrium, or when `allow` is
/// set and it starts at all: the leg's [`StartCheck`], or a half car's balance and its modes
/// there ([`kangaroo_sim::VehicleBuild::unstable`]).
pub fn require_stable_start(model: &Model, allow: bool) -> Result<(), ModelError> {
    if model.vehicle.is_none() {
        return StartCheck::of(model)?.require(allow);
    }
    match kangaroo_sim::build_vehicle(model)?.unstable()? {
        Some(why) if !allow => Err(ModelError::UnstableStart(format!(
            "{why}; pass --allow-unstable to run it anyway"
        ))),
        _ => Ok(()),
    }
}

/// For a study of a half car, the warning that its first run's road does not start level
/// ([`kangaroo_sim::vehicle_start_warning`]: the car meets a step at t = 0), with a note that
/// the other seeds' roads start at their own heights; `None` for the leg, whose body is held on
/// its guide, or a road that starts level.
pub fn uneven_start_warning(model: &Model, scenario: &kangaroo_sim::Scenario) -> Option<String> {
    model.vehicle.as_ref()?;
    let w = kangaroo_sim::vehicle_start_warning(model, scenario).ok()??;
    Some(format!(
        "{w}; the study's first road, each seed's at its own height"
    ))
}
