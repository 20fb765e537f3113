//! `summary.json`: statistics of every channel, the run's parameters, its events and the
//! solver's work.

use crate::integrator::Stats;
use crate::model::Model;
use crate::provenance::Provenance;
use crate::run::{EquilibriumReport, Events, RunOutput};
use crate::scenario::Scenario;
use crate::start_check::StartCheck;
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
    /// Where this output came from.
    pub provenance: Provenance,
    /// Everything about the run a reader should not miss (an unstable start, a measured road
    /// that ran out, …); empty when there is nothing.
    pub warnings: Vec<String>,
    /// Whether the run started from a stable static equilibrium.
    pub start: StartCheck,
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
    /// The dynamic part of every force channel (`*_force_n`): its statistics after the
    /// static value at the start (the preload, the bias tension, the static tyre load) is taken
    /// off, by channel name.
    pub dynamic_forces: serde_json::Map<String, serde_json::Value>,
    /// Bump-stop contacts and tyre lift-off.
    pub events: Events,
    /// Solver work.
    pub solver: SolverReport,
}

impl Summary {
    /// Summarises a run that started as `start` says.
    pub fn new(
        mode: &str,
        model: &Model,
        scenario: &Scenario,
        out: &RunOutput,
        start: StartCheck,
        provenance: Provenance,
        wall_time_s: f64,
    ) -> Self {
        let mut channels = serde_json::Map::new();
        for (name, s) in out.trajectory.stats() {
            channels.insert(
                name.to_string(),
                serde_json::to_value::<ChannelStats>(s).unwrap_or_default(),
            );
        }
        let mut dynamic_forces = serde_json::Map::new();
        for name in crate::trajectory::COLUMNS
            .iter()
            .filter(|c| c.ends_with("_force_n"))
        {
            let Some(x) = out.trajectory.channel(name) else {
                continue;
            };
            let start = x.first().copied().unwrap_or(0.0);
            let dynamic: Vec<f64> = x.iter().map(|v| v - start).collect();
            if let Some(s) = ChannelStats::of(&dynamic) {
                dynamic_forces.insert(
                    name.to_string(),
                    serde_json::to_value(s).unwrap_or_default(),
                );
            }
        }
        Self {
            dynamic_forces,
            provenance,
            warnings: start.warning().into_iter().collect(),
            start,
            mode: mode.into(),
            scenario: scenario.clone(),
            model: model.clone(),
            equilibrium: out.equilibrium.clone(),
            channels,
            events: out.events.clone(),
            solver: SolverReport {
                method: format!("{:?}", model.solver.method).to_lowercase(),
                stats: out.stats,
                wall_time_s,
            },
        }
    }
}
