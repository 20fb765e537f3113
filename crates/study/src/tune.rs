//! Tuning: the point of a [`ParamSpace`] that minimises the mean of a run metric over the
//! training seeds, in one controller mode, subject to [`Constraint`]s, found by
//! [`nelder_mead::minimise`]; then the passive leg, the starting point and the tuned point
//! on the training and on held-out validation seeds.
//!
//! Every cost evaluation is one point × all training seeds in one [`Batch`] on the job pool
//! (the starting simplex is one batch of `n + 1` points), so the result does not depend on the
//! number of threads. A point whose runs fail (an unstable start, a diverged run) costs
//! [`FAILED_COST`]. The reported best point is the best *feasible* evaluation (all
//! constraints met on the training seeds); if none is feasible, the least violating.

use crate::error::StudyError;
use crate::evaluate::{Batch, Evaluated};
use crate::nelder_mead::{self, SearchOptions};
use crate::objective::{Constraint, penalised};
use crate::param_space::{Axis, ParamSpace};
use crate::progress::Progress;
use kangaroo_sim::RoadTables;
use kangaroo_sim::{Mode, Model, Scenario};
use serde::Serialize;

/// Cost of a point whose runs do not all complete.
pub const FAILED_COST: f64 = 1e6;

/// Metrics every table of the leg's tuning shows, beside the objective's and the
/// constraints'.
pub const SHOWN_METRICS: [&str; 3] = [
    "body_acc_wk_rms_mps2",
    "dynamic_tyre_load_rms_n",
    "suspension_deflection_rms_m",
];

/// Metrics every table of a half car's tuning shows: the seat's vibration total value and the
/// two tyres' dynamic loads.
pub const VEHICLE_SHOWN_METRICS: [&str; 3] = [
    crate::measure::VEHICLE_COMFORT_METRIC,
    "front_dynamic_tyre_load_rms_n",
    "rear_dynamic_tyre_load_rms_n",
];

/// The metrics every table of a tuning of `model` shows.
pub fn shown_metrics(model: &Model) -> [&'static str; 3] {
    match model.vehicle {
        Some(_) => VEHICLE_SHOWN_METRICS,
        None => SHOWN_METRICS,
    }
}

/// What to tune.
#[derive(Debug, Clone)]
pub struct TuneSpec<'a> {
    /// The parameters and their ranges.
    pub space: ParamSpace,
    /// The model file (name, text) the parameters are set on, if any.
    pub model_file: Option<(&'a str, &'a str)>,
    /// `--set` strings applied before the parameters.
    pub sets: Vec<String>,
    /// The mode tuned.
    pub mode: Mode,
    /// The metrics every table shows ([`shown_metrics`]).
    pub shown: [&'static str; 3],
    /// The metric minimised (mean over the training seeds).
    pub objective: String,
    /// The constraints (on means over the same seeds).
    pub constraints: Vec<Constraint>,
    /// One scenario per training seed.
    pub train: Vec<Scenario>,
    /// One scenario per validation seed.
    pub validate: Vec<Scenario>,
    /// The search's budget and simplex.
    pub options: SearchOptions,
    /// Run points whose start is not a stable equilibrium.
    pub allow_unstable: bool,
    /// Unit coordinates the search starts from; `None`: the model's own values
    /// ([`start_point`]).
    pub start: Option<Vec<f64>>,
}

impl TuneSpec<'_> {
    /// The runs of `tunings` tunings of this spec (one, or one per bound of a front), checked
    /// against the study limit ([`crate::MAX_RUNS`]): per tuning the passive leg and every
    /// point of the budget on the training seeds, then the passive leg, the start and the
    /// tuned point on both sets of seeds.
    pub fn runs(&self, tunings: usize) -> Result<u64, StudyError> {
        let (train, validate) = (self.train.len() as u64, self.validate.len() as u64);
        let max_evals = self.options.max_evals as u64;
        crate::study_size::check_runs(
            "--max-evals",
            max_evals,
            &[
                &[
                    ("bounds", tunings as u64),
                    ("(--max-evals + 1)", max_evals.saturating_add(1)),
                    ("training seeds", train),
                ],
                &[
                    ("bounds", tunings as u64),
                    ("3", 3),
                    ("(training + validation seeds)", train + validate),
                ],
            ],
            "give a smaller --max-evals (a few tens per parameter are usual), fewer seeds or \
             --pareto bounds",
        )
    }
}

/// One evaluated point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// Unit coordinates.
    pub u: Vec<f64>,
    /// The point as `--set` strings.
    pub sets: Vec<String>,
    /// Mean of the objective over the training seeds (`None`: a run failed).
    pub objective: Option<f64>,
    /// Mean of each constraint's metric.
    pub constraints: Vec<Option<f64>>,
    /// Every constraint holds.
    pub feasible: bool,
    /// The penalised cost the search saw.
    pub cost: f64,
    /// Why a run failed, if one did.
    pub failed: Option<String>,
}

/// One system (passive, start, tuned) on one set of seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TuneRow {
    /// `passive`, `start` or `tuned`.
    pub system: String,
    /// Its mode.
    pub mode: String,
    /// Means of [`TuneSpec::shown`], the objective's and the constraints' metrics (`None`: a run failed).
    pub metrics: Vec<(String, Option<f64>)>,
    /// Every constraint holds against the passive leg on these seeds.
    pub feasible: bool,
}

/// The outcome of a tuning.
#[derive(Debug, Clone, Serialize)]
pub struct Tuned {
    /// The parameters.
    pub space: ParamSpace,
    /// The mode tuned.
    pub mode: String,
    /// The metric minimised.
    pub objective: String,
    /// The constraints.
    pub constraints: Vec<Constraint>,
    /// The search settings.
    pub options: SearchOptions,
    /// The starting point (unit coordinates).
    pub start: Vec<f64>,
    /// The passive leg's means over the training seeds, by metric.
    pub passive_training: Vec<(String, f64)>,
    /// Every evaluation, in the order made.
    pub evaluations: Vec<Evaluation>,
    /// Index into `evaluations` of the best point.
    pub best: usize,
    /// Why the search stopped.
    pub stopped: String,
    /// Passive, start and tuned on the training seeds.
    pub training: Vec<TuneRow>,
    /// Passive, start and tuned on the validation seeds.
    pub validation: Vec<TuneRow>,
}

impl Tuned {
    /// The best evaluation.
    pub fn best(&self) -> &Evaluation {
        &self.evaluations[self.best]
    }
}

/// The unit coordinates of `model`'s current values of the space's keys (an array's element
/// by its index, `fuzzy.k_u.0`): a number mapped into the range (clamped to it), a choice to
/// its level; ½ where the key has no value.
pub fn start_point(space: &ParamSpace, model: &Model) -> Vec<f64> {
    let value = toml::Value::try_from(model).ok();
    space
        .params
        .iter()
        .map(|p| match (&p.axis, current(value.as_ref(), &p.key)) {
            (Axis::Range { lo, hi, log, .. }, Some(v)) => match number(v) {
                Some(x) if *log && x > 0.0 => (x.ln() - lo.ln()) / (hi.ln() - lo.ln()),
                Some(x) if !*log => (x - lo) / (hi - lo),
                _ => 0.5,
            }
            .clamp(0.0, 1.0),
            (Axis::Choice(c), Some(v)) => {
                let s = v
                    .as_str()
                    .map(str::to_string)
                    .unwrap_or_else(|| v.to_string());
                c.iter()
                    .position(|x| *x == s)
                    .map_or(0.5, |i| (i as f64 + 0.5) / c.len() as f64)
            }
            _ => 0.5,
        })
        .collect()
}

/// The keys whose value in `model` lies outside their `--param` range, with that value: the
/// search starts from the range's nearest end instead ([`start_point`]).
pub fn start_outside(space: &ParamSpace, model: &Model) -> Vec<(String, f64)> {
    let value = toml::Value::try_from(model).ok();
    space
        .params
        .iter()
        .filter_map(
            |p| match (&p.axis, current(value.as_ref(), &p.key).and_then(number)) {
                (Axis::Range { lo, hi, .. }, Some(x)) if x < lo.min(*hi) || x > lo.max(*hi) => {
                    Some((p.key.clone(), x))
                }
                _ => None,
            },
        )
        .collect()
}

/// The value of dotted `key` in `model` (an array's element by its index, as `--set` takes it).
fn current<'a>(model: Option<&'a toml::Value>, key: &str) -> Option<&'a toml::Value> {
    key.split('.')
        .map(str::trim)
        .try_fold(model?, |t, part| match (t, part.parse::<usize>()) {
            (toml::Value::Array(a), Ok(i)) => a.get(i),
            _ => t.get(part),
        })
}

/// A TOML number as `f64`.
fn number(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

/// Where a tuning's runs go: the pool's threads, the progress, and the road tables kept for
/// the whole tuning (every point runs the same training roads).
struct Workers<'a> {
    threads: usize,
    progress: &'a dyn Progress,
    roads: &'a RoadTables,
}

/// Means over `scenarios` of each of `names` for each of `models` in `mode`, on the pool.
fn means(
    models: &[Model],
    scenarios: &[Scenario],
    mode: Mode,
    names: &[String],
    spec: &TuneSpec,
    workers: &Workers<'_>,
) -> Result<Vec<Result<Vec<f64>, String>>, StudyError> {
    let batch = Batch {
        models,
        scenarios,
        modes: &[mode],
        allow_unstable: spec.allow_unstable,
        roads: Some(workers.roads),
    };
    let runs = batch
        .evaluate(workers.threads)
        .map_err(|e| StudyError::input("--threads", e.threads, e))?;
    runs.iter().for_each(|_| workers.progress.run_done());
    Ok((0..models.len())
        .map(|m| {
            let mut sums = vec![0.0; names.len()];
            for s in 0..scenarios.len() {
                let run = &runs[batch.index(m, s, 0)];
                if let Evaluated::Failed(why) = run {
                    return Err(why.clone());
                }
                for (sum, n) in sums.iter_mut().zip(names) {
                    *sum += run.metric(n).ok_or_else(|| format!("no metric `{n}`"))?;
                }
            }
            Ok(sums.iter().map(|s| s / scenarios.len() as f64).collect())
        })
        .collect())
}

/// The metrics a tuning reads: [`TuneSpec::shown`], then the objective's and constraints' if others.
fn read_names(spec: &TuneSpec) -> Vec<String> {
    let mut names: Vec<String> = spec.shown.iter().map(|s| s.to_string()).collect();
    for n in std::iter::once(&spec.objective).chain(spec.constraints.iter().map(|c| &c.metric)) {
        if !names.contains(n) {
            names.push(n.clone());
        }
    }
    names
}

/// Runs the tuning on `threads` threads (0: one per core).
pub fn tune(spec: &TuneSpec, threads: usize, progress: &dyn Progress) -> Result<Tuned, StudyError> {
    let names = read_names(spec);
    let at = |n: &str| names.iter().position(|x| x == n).unwrap_or(0);
    let (obj, cons): (usize, Vec<usize>) = (
        at(&spec.objective),
        spec.constraints.iter().map(|c| at(&c.metric)).collect(),
    );
    let base = Model::resolve(spec.model_file, &spec.sets)
        .map_err(|e| StudyError::input("--model/--set", "", e))?;
    let roads = RoadTables::default();
    let workers = Workers {
        threads,
        progress,
        roads: &roads,
    };
    let passive = |scenarios: &[Scenario]| -> Result<Vec<f64>, StudyError> {
        means(
            std::slice::from_ref(&base),
            scenarios,
            Mode::Passive,
            &names,
            spec,
            &workers,
        )?
        .remove(0)
        .map_err(|why| {
            StudyError::input(
                "--model/--set",
                "passive",
                format!("the passive leg does not run: {why}"),
            )
        })
    };
    let passive_train = passive(&spec.train)?;
    let bounds: Vec<f64> = spec
        .constraints
        .iter()
        .zip(&cons)
        .map(|(c, &i)| c.bound.value(passive_train[i]))
        .collect();
    let reference = passive_train[obj];
    let mut evaluations: Vec<Evaluation> = Vec::new();
    let start = match &spec.start {
        Some(u) if u.len() == spec.space.params.len() => u.clone(),
        Some(u) => {
            return Err(StudyError::input(
                "start",
                format!("{u:?}"),
                format!(
                    "expected {} unit coordinates, one per --param",
                    spec.space.params.len()
                ),
            ));
        }
        None => start_point(&spec.space, &base),
    };
    let minimum = nelder_mead::minimise(&start, &spec.options, |points| {
        let models: Vec<Result<Model, StudyError>> = points
            .iter()
            .map(|u| spec.space.model(spec.model_file, &spec.sets, u))
            .collect();
        let ok: Vec<Model> = models
            .iter()
            .filter_map(|m| m.as_ref().ok().cloned())
            .collect();
        let mut got = means(&ok, &spec.train, spec.mode, &names, spec, &workers)
            .unwrap_or_else(|e| vec![Err(e.to_string()); ok.len()])
            .into_iter();
        points
            .iter()
            .zip(&models)
            .map(|(u, m)| {
                let r = match m {
                    Ok(_) => got.next().unwrap_or_else(|| Err("not run".into())),
                    Err(e) => Err(e.to_string()),
                };
                let e = evaluation(u, r, spec, obj, &cons, &bounds, reference);
                let cost = e.cost;
                evaluations.push(e);
                cost
            })
            .collect()
    })
    .map_err(|e| StudyError::input("--param", "", format!("the search failed: {e}")))?;
    // A point that ran but has no value of the objective: a metric these runs do not have.
    let ran = || evaluations.iter().filter(|e| e.objective.is_some());
    if ran().next().is_some() && ran().all(|e| e.objective.is_some_and(f64::is_nan)) {
        return Err(StudyError::input(
            "--objective",
            &spec.objective,
            "no evaluated point has a value of this metric: it is absent in these runs (the \
             valve metrics need pam.dynamics = \"valve\")",
        ));
    }
    let best = best_index(&evaluations).ok_or_else(|| {
        StudyError::input(
            "--max-evals",
            spec.options.max_evals,
            "no point was evaluated",
        )
    })?;
    let points = [start.clone(), evaluations[best].u.clone()];
    let tables = [&spec.train, &spec.validate]
        .map(|scenarios| table(spec, &names, &cons, &points, scenarios, &workers));
    let [training, validation] = tables;
    Ok(Tuned {
        space: spec.space.clone(),
        mode: spec.mode.name().into(),
        objective: spec.objective.clone(),
        constraints: spec.constraints.clone(),
        options: spec.options,
        start,
        passive_training: names.iter().cloned().zip(passive_train).collect(),
        evaluations,
        best,
        stopped: minimum.stopped,
        training: training?,
        validation: validation?,
    })
}

/// The evaluation of the point `u` from its means `r`.
fn evaluation(
    u: &[f64],
    r: Result<Vec<f64>, String>,
    spec: &TuneSpec,
    obj: usize,
    cons: &[usize],
    bounds: &[f64],
    reference: f64,
) -> Evaluation {
    let sets = spec.space.sets(u);
    match r {
        Ok(m) => {
            let violations: Vec<f64> = spec
                .constraints
                .iter()
                .zip(cons.iter().zip(bounds))
                .map(|(c, (&i, &b))| c.violation(m[i], b))
                .collect();
            Evaluation {
                u: u.to_vec(),
                sets,
                objective: Some(m[obj]),
                constraints: cons.iter().map(|&i| Some(m[i])).collect(),
                feasible: violations.iter().all(|v| *v == 0.0),
                cost: penalised(m[obj], reference, &violations),
                failed: None,
            }
        }
        Err(why) => Evaluation {
            u: u.to_vec(),
            sets,
            objective: None,
            constraints: vec![None; cons.len()],
            feasible: false,
            cost: FAILED_COST,
            failed: Some(why),
        },
    }
}

/// The best feasible evaluation by objective, else the one of least cost.
pub fn best_index(evaluations: &[Evaluation]) -> Option<usize> {
    let by = |f: &dyn Fn(&Evaluation) -> Option<f64>| {
        evaluations
            .iter()
            .enumerate()
            .filter_map(|(i, e)| f(e).map(|v| (i, v)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    };
    by(&|e| e.objective.filter(|_| e.feasible)).or_else(|| by(&|e| Some(e.cost)))
}

/// Passive, start and tuned on `scenarios`.
fn table(
    spec: &TuneSpec,
    names: &[String],
    cons: &[usize],
    points: &[Vec<f64>; 2],
    scenarios: &[Scenario],
    workers: &Workers<'_>,
) -> Result<Vec<TuneRow>, StudyError> {
    let base = Model::resolve(spec.model_file, &spec.sets)
        .map_err(|e| StudyError::input("--model/--set", "", e))?;
    let mut rows = Vec::new();
    let passive = means(
        std::slice::from_ref(&base),
        scenarios,
        Mode::Passive,
        names,
        spec,
        workers,
    )?
    .remove(0);
    let models: Vec<Model> = points
        .iter()
        .map(|u| spec.space.model(spec.model_file, &spec.sets, u))
        .collect::<Result<_, _>>()?;
    let tuned = means(&models, scenarios, spec.mode, names, spec, workers)?;
    let reference = passive.as_ref().ok().cloned();
    for (system, mode, r) in [("passive", Mode::Passive, passive.clone())]
        .into_iter()
        .chain(
            ["start", "tuned"]
                .into_iter()
                .zip(tuned)
                .map(|(s, r)| (s, spec.mode, r)),
        )
    {
        let feasible = match (&r, &reference) {
            (Ok(m), Some(p)) => spec
                .constraints
                .iter()
                .zip(cons)
                .all(|(c, &i)| c.violation(m[i], c.bound.value(p[i])) == 0.0),
            _ => false,
        };
        rows.push(TuneRow {
            system: system.into(),
            mode: mode.name().into(),
            metrics: names
                .iter()
                .enumerate()
                .map(|(i, n)| (n.clone(), r.as_ref().ok().map(|m| m[i])))
                .collect(),
            feasible,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_is_the_models_values_array_elements_included() {
        let space = ParamSpace::parse(
            &[
                "fuzzy.k_u.1=-700..-5".into(),
                "fuzzy.k_e=0.03..3:log".into(),
                "pid.foot.kp=0..240".into(),
            ],
            None,
            &[],
        )
        .unwrap();
        let model = Model::default();
        let u = start_point(&space, &model);
        let lin = |x: f64, lo: f64, hi: f64| (x - lo) / (hi - lo);
        assert!(
            (u[0] - lin(model.fuzzy.k_u[1], -700.0, -5.0)).abs() < 1e-12,
            "{u:?}"
        );
        let log = (model.fuzzy.k_e / 0.03).ln() / 100f64.ln();
        assert!((u[1] - log).abs() < 1e-12, "{u:?}");
        assert!((u[2] - 0.5).abs() < 1e-12, "{u:?}");
        // pid.foot.kp = 120 lies inside 0..240, k_u.1 = -66.7 inside -700..-5; a range of the
        // wrong sign is named.
        assert!(start_outside(&space, &model).is_empty());
        let wrong = ParamSpace::parse(&["fuzzy.k_u.1=5..700".into()], None, &[]).unwrap();
        assert_eq!(
            start_outside(&wrong, &model),
            vec![("fuzzy.k_u.1".to_string(), model.fuzzy.k_u[1])]
        );
    }
}
