//! The runs of a design study (`tune`, `sensitivity`, `reproduce`'s reachability sample and
//! control study): every model (a point of a parameter space) on every scenario (a road seed)
//! in every mode, on the batch pool, in lanes, their metrics back in a fixed order. Nothing is
//! recorded: the metrics accumulate inside each run.

use crate::batch::{self, BlockRun, Cancel, PoolError, RunFailure};
use crate::measure::{Measured, measure_block};
use crate::metrics::RunMetrics;
use kangaroo_sim::{LANES, RoadTables};
use kangaroo_sim::{Mode, Model, Scenario};
use std::ops::ControlFlow;

/// The cross product of models, scenarios and modes to run.
#[derive(Debug, Clone, Copy)]
pub struct Batch<'a> {
    /// The models, e.g. one per sample of a parameter space.
    pub models: &'a [Model],
    /// The scenarios every model runs, e.g. one per road seed.
    pub scenarios: &'a [Scenario],
    /// The modes every model runs each scenario in.
    pub modes: &'a [Mode],
    /// Run models whose start is not an exact, stable equilibrium
    /// ([`crate::require_stable_start`]); when
    /// `false` their runs are [`Evaluated::Failed`] without being simulated.
    pub allow_unstable: bool,
    /// Road tables kept between batches (e.g. a tuning's training roads, which every point
    /// runs); `None`: each job builds its own.
    pub roads: Option<&'a RoadTables>,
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
    ///
    /// A job is a block of consecutive (model, scenario) pairs in [`Batch::index`] order, in
    /// every mode, run in lanes ([`batch::run_block`]; each run bit for bit the run made
    /// alone, the runs of one road on one table): the runs of several models share lanes
    /// where their systems have one structure (e.g. points of a design study that move
    /// springs, dampers or masses). Blocks of [`LANES`] pairs, smaller where that leaves a
    /// thread idle.
    pub fn evaluate(&self, threads: usize) -> Result<Vec<Evaluated>, PoolError> {
        let never = Cancel::new();
        Ok(self
            .evaluate_until(threads, &never)?
            .expect("a batch nobody cancels runs to its end"))
    }

    /// As [`Batch::evaluate`], starting no further job once `cancel` is set: `None` if it was
    /// set before the last job was done (the jobs in flight finish, their results dropped).
    pub fn evaluate_until(
        &self,
        threads: usize,
        cancel: &Cancel,
    ) -> Result<Option<Vec<Evaluated>>, PoolError> {
        let starts: Vec<Option<String>> = if self.allow_unstable {
            vec![None; self.models.len()]
        } else {
            batch::run_collect(self.models.len(), None, threads, |i| {
                start_problem(&self.models[i])
            })?
        };
        let pairs = self.models.len() * self.scenarios.len();
        let block = self.block(threads);
        let jobs = pairs.div_ceil(block);
        let mut runs = Vec::with_capacity(self.len());
        let mut done = 0;
        batch::run_ordered(
            jobs,
            None,
            threads,
            |j| {
                let mut out: Vec<Option<Evaluated>> = Vec::new();
                let mut runs = Vec::new();
                let mut at = Vec::new();
                for pair in j * block..((j + 1) * block).min(pairs) {
                    let (point, s) = (pair / self.scenarios.len(), pair % self.scenarios.len());
                    for &mode in self.modes {
                        if let Some(why) = &starts[point] {
                            out.push(Some(Evaluated::Failed(why.clone())));
                            continue;
                        }
                        at.push(out.len());
                        out.push(None);
                        runs.push(BlockRun {
                            model: &self.models[point],
                            scenario: &self.scenarios[s],
                            mode,
                        });
                    }
                }
                for (k, r) in at.into_iter().zip(measure_block(&runs, self.roads)) {
                    out[k] = Some(evaluated(r));
                }
                out.into_iter()
                    .map(|r| r.expect("every run evaluated or refused"))
                    .collect::<Vec<_>>()
            },
            |_, block| {
                runs.extend(block);
                done += 1;
                if cancel.is_cancelled() {
                    ControlFlow::Break(())
                } else {
                    ControlFlow::Continue(())
                }
            },
        )?;
        Ok((done == jobs).then_some(runs))
    }

    /// (Model, scenario) pairs per job: [`LANES`], or fewer when there are fewer pairs than
    /// lanes on every thread (e.g. one tuning point on four seeds and two threads: two blocks
    /// of two), and, while the jobs are few (under four per thread), when more blocks spread
    /// them evenly over the threads (one model on twelve seeds and two threads: four blocks of
    /// three, not three of four, one thread's work twice the other's).
    fn block(&self, threads: usize) -> usize {
        let threads = batch::thread_count(threads);
        let pairs = self.models.len() * self.scenarios.len();
        let block = pairs.div_ceil(threads).clamp(1, LANES);
        let jobs = |b: usize| pairs.div_ceil(b);
        if jobs(block) >= 4 * threads {
            return block;
        }
        (1..=block)
            .rev()
            .find(|&b| jobs(b).is_multiple_of(threads))
            .unwrap_or(block)
    }
}

/// Why `model`'s start is refused, if it is.
fn start_problem(model: &Model) -> Option<String> {
    match crate::start::start_warning(model) {
        Err(e) => Some(e.to_string()),
        Ok(w) => w,
    }
}

/// The metric every evaluated run has beside its run metrics: the fraction of controller
/// samples at which a muscle's command was clamped, mean over the three muscles [-] (0 for
/// the passive leg).
pub const MUSCLE_SATURATED: &str = "muscle_saturated_fraction";

/// One run's metrics, with [`MUSCLE_SATURATED`].
fn evaluated(run: Result<Measured, RunFailure>) -> Evaluated {
    match run {
        Ok(out) => {
            let mut metrics = out.metrics;
            metrics
                .values
                .push((MUSCLE_SATURATED.into(), out.saturated_fraction));
            Evaluated::Ok {
                metrics,
                rhs_evaluations: out.rhs_evaluations,
            }
        }
        Err(e) => Evaluated::Failed(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kangaroo_road::RoadSpec;

    fn scenario(road: &str, duration: f64) -> Scenario {
        Scenario {
            road: RoadSpec::parse(road).unwrap(),
            speed_kmh: 60.0,
            duration,
            record_every: Scenario::RECORD_START_ONLY,
        }
    }

    fn model(sets: &[&str]) -> Model {
        let sets: Vec<String> = std::iter::once("solver.step=0.001")
            .chain(sets.iter().copied())
            .map(String::from)
            .collect();
        Model::resolve(None, &sets).unwrap()
    }

    /// The run made alone by the scalar loop, as a design study reports it.
    fn alone(model: &Model, scenario: &Scenario, mode: Mode) -> Evaluated {
        match mode.controller(model) {
            Err(e) => Evaluated::Failed(e.to_string()),
            Ok(mut c) => {
                let run = kangaroo_sim::run(model, scenario, c.as_mut());
                evaluated(run.map(crate::measure::measured).map_err(RunFailure::Run))
            }
        }
    }

    /// Every run of `batch` evaluated on `threads` threads is its run made alone, bit for bit.
    fn check(batch: &Batch<'_>, threads: usize) -> Vec<Evaluated> {
        let got = batch.evaluate(threads).unwrap();
        assert_eq!(got.len(), batch.len());
        for (m, model) in batch.models.iter().enumerate() {
            for (s, sc) in batch.scenarios.iter().enumerate() {
                for (k, &mode) in batch.modes.iter().enumerate() {
                    let lane = &got[batch.index(m, s, k)];
                    let expected = match start_problem(model) {
                        Some(why) if !batch.allow_unstable => Evaluated::Failed(why),
                        _ => alone(model, sc, mode),
                    };
                    // Debug output prints every bit of every metric (NaN and -0.0 included).
                    assert_eq!(
                        format!("{lane:?}"),
                        format!("{expected:?}"),
                        "model {m}, {mode:?} on {}",
                        sc.road
                    );
                }
            }
        }
        got
    }

    #[test]
    fn runs_in_lanes_are_the_scalar_runs_over_modes_failures_and_unstable_starts() {
        let models = [
            model(&[]),
            model(&["leg.foot.stiffness=25000", "leg.stops.law=impact"]),
            model(&["variant.body=vertical_pitch"]),
        ];
        // Four random roads and a bump that throws the impact-law leg beyond what it can take
        // (its run fails), all of one length: blocks of four (model, road) pairs, which take
        // in runs of two models.
        let mut scenarios: Vec<Scenario> = (1..=4)
            .map(|seed| scenario(&format!("iso8608:class=D,seed={seed}"), 1.5))
            .collect();
        scenarios.push(scenario("bump:height=0.6", 1.5));
        let modes = [Mode::Passive, Mode::Fuzzy, Mode::Pid];
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &modes,
            allow_unstable: false,
            roads: None,
        };
        assert_eq!(batch.block(1), 4);
        let got = check(&batch, 1);
        let failed = |r: &&Evaluated| matches!(r, Evaluated::Failed(_));
        let unstable = batch.index(2, 0, 0);
        assert!(failed(&&got[unstable]), "{:?}", got[unstable]);
        assert!(
            failed(&&got[batch.index(1, 4, 0)]),
            "the bump does not fail the impact-law leg: {:?}",
            got[batch.index(1, 4, 0)]
        );
        let ok = got.iter().filter(|r| !failed(r)).count();
        assert!(ok > got.len() / 2, "{ok} of {} runs completed", got.len());
        let a = got[0].metric("body_acc_wk_rms_mps2").unwrap();
        let b = got[batch.index(1, 0, 0)]
            .metric("body_acc_wk_rms_mps2")
            .unwrap();
        assert!(a > 0.0 && b > 0.0 && a != b);
        // The unstable model run anyway, when allowed.
        let allowed = Batch {
            models: &models[2..],
            scenarios: &scenarios[..1],
            modes: &modes[..1],
            allow_unstable: true,
            roads: None,
        };
        assert!(!failed(&&check(&allowed, 1)[0]));
    }

    /// Points that move springs, dampers and masses (one structure) on one road in one mode:
    /// blocks of four points in lanes, each run its point's run made alone.
    #[test]
    fn points_of_other_parameters_share_lanes_and_are_their_scalar_runs() {
        let models: Vec<Model> = (0..6)
            .map(|k| {
                model(&[
                    &format!("leg.calf.stiffness={}", 15000 + 3000 * k),
                    &format!("leg.thigh.damping={}", 200 + 100 * k),
                    &format!("leg.body.mass={}", 300 + 20 * k),
                ])
            })
            .collect();
        let scenarios = [scenario("iso8608:class=D,seed=3", 0.5)];
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &[Mode::Passive],
            allow_unstable: false,
            roads: None,
        };
        assert_eq!(batch.block(1), 4);
        let got = check(&batch, 1);
        assert!(
            got.iter().all(|r| matches!(r, Evaluated::Ok { .. })),
            "{got:?}"
        );
        let acc: Vec<f64> = got
            .iter()
            .map(|r| r.metric("body_acc_rms_mps2").unwrap())
            .collect();
        assert!(acc.windows(2).all(|w| w[0] != w[1]), "{acc:?}");
        assert_eq!(format!("{got:?}"), format!("{:?}", check(&batch, 2)));
    }

    /// A cancelled batch starts no further job and says so; an uncancelled one runs to its end.
    #[test]
    fn a_cancelled_batch_stops_between_jobs() {
        let models = [model(&[])];
        let scenarios: Vec<Scenario> = (1..=8)
            .map(|seed| scenario(&format!("iso8608:class=C,seed={seed}"), 0.2))
            .collect();
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &[Mode::Passive],
            allow_unstable: true,
            roads: None,
        };
        let cancel = Cancel::new();
        cancel.cancel();
        assert_eq!(batch.evaluate_until(1, &cancel).unwrap(), None);
        let all = batch.evaluate_until(1, &Cancel::new()).unwrap().unwrap();
        assert_eq!(
            format!("{all:?}"),
            format!("{:?}", batch.evaluate(1).unwrap())
        );
    }

    #[test]
    fn one_model_on_two_threads_runs_in_pairs_and_on_kept_road_tables_the_same_bits() {
        let models = [model(&[])];
        let scenarios: Vec<Scenario> = (1..=4)
            .map(|seed| scenario(&format!("iso8608:class=C,seed={seed}"), 0.5))
            .collect();
        let tables = RoadTables::default();
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &[Mode::Pid],
            allow_unstable: false,
            roads: Some(&tables),
        };
        assert_eq!(batch.block(2), 2);
        assert_eq!(batch.block(1), 4);
        let two = check(&batch, 2);
        assert_eq!(tables.len(), 4, "one table per road kept");
        // Again, every road from the kept tables.
        let kept = check(&batch, 1);
        assert_eq!(format!("{two:?}"), format!("{kept:?}"));
        assert_eq!(tables.len(), 4);
    }

    /// Blocks of at most `LANES` (model, scenario) pairs, smaller where that leaves a thread
    /// idle or, while the jobs are few, where that shares them out evenly over the threads.
    #[test]
    fn blocks_spread_the_jobs_evenly_over_the_threads() {
        let scenarios = vec![Scenario::default(); 12];
        let models = vec![Model::default(); 40];
        let of = |m: usize, n: usize| Batch {
            models: &models[..m],
            scenarios: &scenarios[..n],
            modes: &[Mode::Passive],
            allow_unstable: true,
            roads: None,
        };
        // One model, twelve seeds: four blocks of three on two threads (three of four would
        // give one thread twice the other's work); three of four on one or three threads.
        assert_eq!(of(1, 12).block(2), 3);
        assert_eq!(of(1, 12).block(1), 4);
        assert_eq!(of(1, 12).block(3), 4);
        // One tuning point on four seeds and two threads: two blocks of two.
        assert_eq!(of(1, 4).block(2), 2);
        // Many jobs: blocks of four, across models (40 points on one seed: ten blocks of
        // four points, not forty runs alone).
        assert_eq!(of(40, 7).block(2), 4);
        assert_eq!(of(3, 5).block(1), 4);
        assert_eq!(of(40, 1).block(2), 4);
        assert_eq!(of(10, 3).block(2), 4);
        for threads in 1..=4 {
            for n in 1..=12 {
                assert!(
                    (1..=LANES).contains(&of(1, n).block(threads)),
                    "{threads} {n}"
                );
            }
        }
    }
}
