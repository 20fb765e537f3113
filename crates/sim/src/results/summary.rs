//! `summary.json`: statistics of every channel, the run's parameters, its events and the
//! solver's work.

use crate::leg::assemble::EquilibriumReport;
use crate::linear::start_check::StartCheck;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::results::provenance::Provenance;
use crate::run::outcome::{Events, RunOutput};
use crate::solver::integrator::Stats;
use kangaroo_analysis::ChannelStats;
use kangaroo_analysis::Metrics;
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
    /// Ride comfort (ISO 2631-1), road holding, working space and energy, from every
    /// controller sample.
    pub metrics: Metrics,
    /// Bump-stop contacts and tyre lift-off.
    pub events: Events,
    /// Solver work.
    pub solver: SolverReport,
}

impl Summary {
    /// The content of `summary.json`: computed numbers rounded for reading
    /// ([`crate::io::output::round_json`]); the model block keeps its inputs exactly, so that it
    /// loads back as the same model.
    pub fn to_json(&self) -> Result<serde_json::Value, serde_json::Error> {
        let mut json = serde_json::to_value(self)?;
        if let serde_json::Value::Object(o) = &mut json {
            o.iter_mut()
                .filter(|(k, _)| k.as_str() != "model")
                .for_each(|(_, v)| crate::io::output::round_json(v));
        }
        Ok(json)
    }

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
        for name in crate::io::trajectory::COLUMNS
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
        let mut warnings: Vec<String> = start.warning().into_iter().collect();
        warnings.extend(run_warnings(mode, scenario, out));
        warnings.extend(supply_warning(model, out));
        warnings.extend(preview_warning(model, mode, scenario));
        warnings.extend(fallback_warning(out));
        Self {
            dynamic_forces,
            provenance,
            warnings,
            start,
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

/// Deepest bump-stop penetration the stop model is made for [deg]: at the default stop
/// stiffness the paper's impulse drives θ3 1.2° past its limit (`docs/model.md`).
pub const STOP_PENETRATION_RESOLVED_DEG: f64 = 2.0;

/// Valve-fed muscles whose reservoir sagged below the muscles' highest pressure: the run rode
/// on a starved supply, and its compressor power is that of the air drawn, which the
/// compressor did not deliver.
fn supply_warning(model: &Model, out: &RunOutput) -> Option<String> {
    let m = &out.metrics;
    let min = m.get("supply_pressure_min_pa").filter(|v| v.is_finite())?;
    let max = model.pam.muscle.max_pressure;
    if min >= max {
        return None;
    }
    let supply = &model.pam.supply;
    Some(format!(
        "the supply fell to {:.2} bar (gauge), below the muscles' {:.0} bar: they drew {:.2} l/s of free air ({:.0} W of compressor power) from a compressor of {} l/s ({:.0} W), so the run rode on a starved supply; give pam.supply.delivery_lps at least {:.2} (or a larger pam.supply.volume for a short run)",
        min / 1e5,
        max / 1e5,
        m.get("air_drawn_lps").unwrap_or(f64::NAN),
        m.get("compressor_power_w").unwrap_or(f64::NAN),
        supply.delivery_lps,
        supply.compressor_power(1e-3 * supply.delivery_lps),
        m.get("air_drawn_lps").unwrap_or(f64::NAN),
    ))
}

/// An optimising controller (`mpc`) whose QPs failed on more than 1 % of its samples: their
/// commands were the last plan's, shifted, and with every QP failing the run is `zero-command`.
fn fallback_warning(out: &RunOutput) -> Option<String> {
    let f = out
        .metrics
        .get(kangaroo_analysis::QP_FALLBACK_FRACTION)
        .filter(|f| *f > 0.01)?;
    Some(format!(
        "{:.1} % of the controller's QPs failed or reached mpc.max_iterations, and their samples fell back to the last plan, shifted (qp_fallback_fraction): the run is not the MPC it names; raise mpc.max_iterations, or bring mpc.penalty and the soft bounds back towards their defaults",
        100.0 * f
    ))
}

/// A mode that looks ahead (`preview-lqr`, `mpc`) that saw nothing ahead: no look-ahead set,
/// or a reading so old that the tyre had passed all of it.
fn preview_warning(model: &Model, mode: &str, scenario: &Scenario) -> Option<String> {
    if mode != "preview-lqr" && mode != "mpc" {
        return None;
    }
    let p = &model.preview;
    let v = scenario.speed_mps();
    if !p.is_on() {
        return Some(format!(
            "{mode} ran without a look-ahead (preview.distance_m = 0): it saw no road ahead; set preview.distance_m to the sensor's reach"
        ));
    }
    let ts = model.control.sample_period;
    if p.samples(v, ts) < 2 {
        return Some(format!(
            "{mode} saw nothing ahead: preview.spacing_m = {} m is wider than preview.distance_m = {} m, so a reading holds only the height under the tyre; give a spacing of at most the distance (0: one sample's travel)",
            p.spacing_m, p.distance_m
        ));
    }
    if p.velocity_samples(v, ts) == 0 {
        return Some(format!(
            "{mode} saw nothing ahead: at {:.2} m/s the tyre covers preview.distance_m = {} m in {:.4} s, within the reading's age preview.delay_s = {} s; shorten the delay or see further",
            v,
            p.distance_m,
            p.distance_m / v,
            p.delay_s
        ));
    }
    None
}

/// What a reader of a finished run should not miss: muscles driven outside their stroke, stops
/// hit harder than their model resolves, statistics over decimated rows. (Lift-off is modelled
/// and printed with every run; it is not a warning.)
fn run_warnings(mode: &str, scenario: &Scenario, out: &RunOutput) -> Vec<String> {
    let mut w = Vec::new();
    let ev = &out.events;
    if mode != "passive" {
        for p in ev.pams.iter().filter(|p| p.outside_stroke_s > 0.0) {
            w.push(format!(
                "the {} muscle was outside its working stroke for {:.3} s (contraction {:.1} … {:.1} %), where its force law is clamped: the leg moves further than a muscle of this length can follow",
                p.name,
                p.outside_stroke_s,
                100.0 * p.contraction_range[0],
                100.0 * p.contraction_range[1]
            ));
        }
    }
    for s in ev
        .bump_stops
        .iter()
        .filter(|s| s.max_penetration_deg > STOP_PENETRATION_RESOLVED_DEG)
    {
        w.push(format!(
            "bump stop {} was penetrated {:.2}°, more than the {STOP_PENETRATION_RESOLVED_DEG}° its stiff linear model is made for: motion on the stops is only qualitative",
            s.name, s.max_penetration_deg
        ));
    }
    if scenario.record_every > 1 {
        w.push(format!(
            "channel statistics use the {} recorded rows (one per {} controller samples), not every sample: peaks between rows are missed",
            out.trajectory.len(),
            scenario.record_every
        ));
    }
    w
}
