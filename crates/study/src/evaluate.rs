//! The runs of a design study (`tune`, `sensitivity`): every model (a point of a parameter
//! space) on every scenario (a road seed) in every mode, on the batch pool, their metrics back
//! in a fixed order. Nothing is recorded: the metrics accumulate inside each run.

use crate::batch::{self, PoolError};
use crate::metrics::RunMetrics;
use kangaroo_sim::{Mode, Model, Scenario, StartCheck};

/// The cross product of models, scenarios and modes to run.
#[derive(Debug, Clone, Copy)]
pub struct Batch<'a> {
    /// The models, e.g. one per sample of a parameter space.
    pub models: &'a [Model],
    /// The scenarios every model runs, e.g. one per road seed.
    pub scenarios: &'a [Scenario],
    /// The modes every model runs each scenario in.
    pub modes: &'a [Mode],
    /// Run models whose start is not an exact, stable equilibrium ([`StartCheck`]); when
    /// `false` their runs are [`Evaluated::Failed`] without being simulated.
    pub allow_unstable: bool,
}

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq)]
pub enum Evaluated {
    /// The run completed.
    Ok {
        /// Its metrics.
        metrics: RunMetrics,
        /// Right-hand-side evaluations it took.
        rhs_evaluations: u64,
    },
    /// The run did not complete, or was not started; why, in one sentence.
    Failed(String),
}

impl Evaluated {
    /// The metric `name`, if the run completed and has it.
    pub fn metric(&self, name: &str) -> Option<f64> {
        match self {
            Evaluated::Ok { metrics, .. } => metrics.get(name),
            Evaluated::Failed(_) => None,
        }
    }
}

impl Batch<'_> {
    /// Runs in the batch.
    pub fn len(&self) -> usize {
        self.models.len() * self.scenarios.len() * self.modes.len()
    }

    /// `true` when the batch has no runs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Position of (model, scenario, mode) in [`Batch::evaluate`]'s result: the mode varies
    /// fastest, then the scenario, then the model.
    pub fn index(&self, model: usize, scenario: usize, mode: usize) -> usize {
        (model * self.scenarios.len() + scenario) * self.modes.len() + mode
    }

    /// Runs the batch on `threads` threads (0: one per core). The result is in
    /// [`Batch::index`] order and does not depend on the number of threads.
    pub fn evaluate(&self, threads: usize) -> Result<Vec<Evaluated>, PoolError> {
        let starts: Vec<Option<String>> = if self.allow_unstable {
            vec![None; self.models.len()]
        } else {
            batch::run_collect(self.models.len(), None, threads, |i| {
                start_problem(&self.models[i])
            })?
        };
        let per_model = self.scenarios.len() * self.modes.len();
        batch::run_collect(self.len(), None, threads, |k| {
            let point = k / per_model.max(1);
            if let Some(why) = &starts[point] {
                return Evaluated::Failed(why.clone());
            }
            let scenario = &self.scenarios[(k / self.modes.len()) % self.scenarios.len()];
            run_one(
                &self.models[point],
                scenario,
                self.modes[k % self.modes.len()],
            )
        })
    }
}

/// Why `model`'s start is refused, if it is.
fn start_problem(model: &Model) -> Option<String> {
    match StartCheck::of(model) {
        Err(e) => Some(e.to_string()),
        Ok(c) => c.warning(),
    }
}

/// The metric every evaluated run has beside its run metrics: the fraction of controller
/// samples at which a muscle's command was clamped, mean over the three muscles [-] (0 for
/// the passive leg).
pub const MUSCLE_SATURATED: &str = "muscle_saturated_fraction";

/// One run to its metrics and [`MUSCLE_SATURATED`].
fn run_one(model: &Model, scenario: &Scenario, mode: Mode) -> Evaluated {
    let mut ctl = match mode.controller(model) {
        Ok(c) => c,
        Err(e) => return Evaluated::Failed(e.to_string()),
    };
    match kangaroo_sim::run(model, scenario, ctl.as_mut()) {
        Ok(out) => {
            let mut metrics = out.metrics;
            let pams = &out.events.pams;
            let saturated = pams.iter().map(|p| p.saturated_fraction).sum::<f64>();
            metrics.values.push((
                MUSCLE_SATURATED.into(),
                saturated / pams.len().max(1) as f64,
            ));
            Evaluated::Ok {
                metrics,
                rhs_evaluations: out.stats.rhs_evaluations,
            }
        }
        Err(e) => Evaluated::Failed(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kangaroo_road::RoadSpec;

    fn scenario(seed: u64) -> Scenario {
        Scenario {
            road: RoadSpec::parse(&format!("iso8608:class=C,seed={seed}")).unwrap(),
            speed_kmh: 60.0,
            duration: 0.3,
            record_every: Scenario::RECORD_START_ONLY,
        }
    }

    #[test]
    fn order_is_model_then_scenario_then_mode_and_matches_single_runs() {
        let soft = Model::resolve(None, &["leg.foot.stiffness=25000".into()]).unwrap();
        let models = [Model::resolve(None, &[]).unwrap(), soft];
        let scenarios = [scenario(1), scenario(2)];
        let modes = [Mode::Passive, Mode::Pid];
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &modes,
            allow_unstable: false,
        };
        let got = batch.evaluate(2).unwrap();
        assert_eq!(got.len(), 8);
        for (m, model) in models.iter().enumerate() {
            for (s, sc) in scenarios.iter().enumerate() {
                for (k, &mode) in modes.iter().enumerate() {
                    let alone = run_one(model, sc, mode);
                    assert_eq!(got[batch.index(m, s, k)], alone);
                }
            }
        }
        let a = got[0].metric("body_acc_wk_rms_mps2").unwrap();
        let b = got[batch.index(1, 0, 0)]
            .metric("body_acc_wk_rms_mps2")
            .unwrap();
        assert!(a > 0.0 && b > 0.0 && a != b);
    }

    #[test]
    fn an_unstable_start_fails_without_running() {
        let bad = Model::resolve(None, &["variant.body=vertical_pitch".into()]).unwrap();
        let models = [bad];
        let scenarios = [scenario(1)];
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &[Mode::Passive],
            allow_unstable: false,
        };
        let got = batch.evaluate(1).unwrap();
        assert!(
            matches!(&got[0], Evaluated::Failed(why) if !why.is_empty()),
            "{got:?}"
        );
    }
}
