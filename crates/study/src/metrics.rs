//! The metrics of a run, as `runs.csv` columns. They are the run's own
//! ([`kangaroo_sim::RunOutput::metrics`], accumulated at every controller sample inside the
//! run loop, so a study keeps no trajectory): ride comfort after ISO 2631-1, unweighted body
//! motion, road holding, working space and energy. `comfort_band` is text and has no
//! distribution.

use crate::plan::Plan;
pub use kangaroo_analysis::Metrics as RunMetrics;
use kangaroo_analysis::{COMFORT_BAND, Metrics};
use kangaroo_sim::Model;

/// The metric columns of `plan`'s runs, in order (those of its first grid point's model).
pub fn metric_columns(plan: &Plan) -> Vec<String> {
    match plan.points.first() {
        Some(p) => model_metric_columns(&p.model),
        None => Metrics::column_names(&[]),
    }
}

/// The metric columns of a run of `model`, in order: the leg's, with its bump stops, or a half
/// car's ([`kangaroo_sim::vehicle_metric_names`]: the ride metrics, then the actuators', which
/// a passive run leaves empty); then `comfort_band`.
pub fn model_metric_columns(model: &Model) -> Vec<String> {
    if model.vehicle.is_none() {
        return Metrics::column_names(&kangaroo_sim::stop_names(model));
    }
    let mut names = kangaroo_sim::vehicle_metric_names();
    names.push(COMFORT_BAND.into());
    names
}

/// Whether a metric column holds text rather than numbers (no distribution is computed).
pub fn is_text_metric(name: &str) -> bool {
    name == COMFORT_BAND
}
