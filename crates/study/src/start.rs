//! Whether a run of a model starts from a stable static equilibrium: the leg's or a half car's.

use kangaroo_sim::{Model, ModelError, StartCheck};

/// What is wrong with `model`'s start, in one sentence, or `None`: the leg's
/// [`StartCheck::warning`], or a half car's whose legs fold under the body
/// ([`kangaroo_sim::VehicleBuild::unstable`]). An error when it does not start at all (no
/// static balance).
pub fn start_warning(model: &Model) -> Result<Option<String>, ModelError> {
    match model.vehicle {
        None => Ok(StartCheck::of(model)?.warning()),
        Some(_) => kangaroo_sim::build_vehicle(model)?.unstable(),
    }
}

/// `Ok` when `model` starts from an exact and stable static equilibrium ([`start_warning`]),
/// or when `allow` is set and it starts at all.
pub fn require_stable_start(model: &Model, allow: bool) -> Result<(), ModelError> {
    match start_warning(model)? {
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
