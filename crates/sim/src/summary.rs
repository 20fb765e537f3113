//! `summary.json`: statistics of every channel, the run's parameters, its events and the
//! solver's work.

use crate::integrator::Stats;
use crate::model::Model;
use crate::run::{EquilibriumReport, Events, RunOutput};
use crate::scenario::Scenario;
use kangaroo_analysis::metrics::Metrics;
use kangaroo_analysis::stats::ChannelStats;
use serde::Serialize;

/// Solver work and wall time.
#[derive(Debug, Clone, Serialize)]
pub struct SolverReport {
    /// Method name.
    pub method: String,
    /// Work counters.
    #[serde(flatten)]
    pub stats: Stats,
    /// Wall time of the integration [s].
    pub wall_time_s: f64,
}

/// Everything `summary.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The controller mode.
    pub mode: String,
    /// The scenario.
    pub scenario: Scenario,
    /// The resolved model.
    pub model: Model,
    /// The static balance the run started from.
    pub equilibrium: EquilibriumReport,
    /// Min, max, mean and RMS of every channel, by channel name (in trajectory order).
    pub channels: serde_json::Map<String, serde_json::Value>,
    /// Ride comfort (ISO 2631-1), road holding, working space and energy, from every
    /// controller sample.
    pub metrics: Metrics,
    /// Bump-stop contacts and tyre lift-off.
    pub events: Events,
    /// Solver work.
    pub solver: SolverReport,
}

impl Summary {
    /// Summarises a run.
    pub fn new(
        mode: &str,
        model: &Model,
        scenario: &Scenario,
        out: &RunOutput,
        wall_time_s: f64,
    ) -> Self {
        let mut channels = serde_json::Map::new();
        for (name, s) in out.trajectory.stats() {
            channels.insert(
                name.to_string(),
                serde_json::to_value::<ChannelStats>(s).unwrap_or_default(),
            );
        }
        Self {
            mode: mode.into(),
            scenario: scenario.clone(),
            model: model.clone(),
            equilibrium: out.equilibrium.clone(),
            channels,
            metrics: out.metrics.clone(),
            events: out.events.clone(),
            solver: SolverReport {
                method: format!("{:?}", model.solver.method).to_lowercase(),
                stats: out.stats,
                wall_time_s,
            },
        }
    }
}
