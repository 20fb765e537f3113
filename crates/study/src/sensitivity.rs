//! `kangaroo sensitivity`: how much each parameter of a model (any `--set` key) or of the road
//! (`road.KEY`, a key of the `--road` spec) moves chosen run metrics, by Morris screening
//! ([`crate::morris`]) or Sobol' indices ([`crate::sobol`]).
//!
//! Every point of the design is one model and road, run on every seed of `--seeds` in one
//! mode through [`crate::evaluate::Batch`]; its output is the mean of each metric over the
//! seeds (NaN when a run fails). Points run in parallel on the batch pool and are written to
//! `samples.csv` in point order as they complete (by `run_sensitivity`).

use crate::error::StudyError;
use crate::evaluate::{Batch, Evaluated};
use crate::morris::{MorrisDesign, MorrisIndex};
use crate::param_space::ParamSpace;
use crate::sensitivity_space::{ROAD_PREFIX, parse_space, scenario};
use crate::sobol::{SobolDesign, SobolIndices};
use kangaroo_sim::RoadTables;
use kangaroo_sim::{Mode, Model, Scenario};
use serde::Serialize;

/// The method and its design size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "method")]
pub enum Design {
    /// Morris elementary effects.
    Morris(MorrisDesign),
    /// Saltelli sampling for Sobol' indices.
    Sobol(SobolDesign),
}

/// What a study is given, as on the command line.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityArgs {
    /// `--param` values.
    pub params: Vec<String>,
    /// Metric names (as in `summary.json`'s `metrics`).
    pub metrics: Vec<String>,
    /// Road spec; its seed is replaced by each of `seeds`.
    pub road: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Simulated time of each run [s].
    pub duration: f64,
    /// Road seeds every point runs.
    pub seeds: Vec<u64>,
    /// Controller mode name.
    pub mode: String,
    /// `morris` or `sobol`.
    pub method: String,
    /// Morris trajectories r, or the Sobol' base sample N.
    pub samples: usize,
    /// Morris grid levels p.
    pub levels: usize,
    /// Seed of the design (Morris starts, Sobol' scrambling).
    pub design_seed: u64,
    /// Run points whose start is not a stable equilibrium.
    pub allow_unstable: bool,
}

/// A checked study: everything needed to run it and to resume it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityPlan {
    /// The parameters, model keys and `road.` keys in the order given.
    pub space: ParamSpace,
    /// Metric names.
    pub metrics: Vec<String>,
    /// Road spec before the road parameters and seeds.
    pub road: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Simulated time of each run [s].
    pub duration: f64,
    /// Road seeds.
    pub seeds: Vec<u64>,
    /// Mode name.
    pub mode: String,
    /// Method and design.
    pub design: Design,
    /// Run points whose start is not a stable equilibrium.
    pub allow_unstable: bool,
    /// The model file's name and text, if any.
    #[serde(skip)]
    pub model_file: Option<(String, String)>,
    /// `--set` overrides under the parameters.
    pub sets: Vec<String>,
}

/// One evaluated point: each metric's mean over the seeds, or why it has none.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult {
    /// Metric means, in the plan's metric order (NaN when failed).
    pub values: Vec<f64>,
    /// Why a run of the point failed, if one did.
    pub failed: Option<String>,
}

/// One parameter's indices for one metric.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Indices {
    /// Morris μ, μ*, σ per parameter.
    Morris(Vec<MorrisIndex>),
    /// Sobol' S1, ST per parameter.
    Sobol(SobolIndices),
}

impl SensitivityPlan {
    /// Checks `args` against the model (`model_file`, `sets`) and the road.
    pub fn new(
        args: &SensitivityArgs,
        model_file: Option<(String, String)>,
        sets: &[String],
    ) -> Result<Self, StudyError> {
        let file = model_file.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
        let base = Model::resolve(file, sets).map_err(StudyError::Model)?;
        let mode =
            Mode::parse(&args.mode).map_err(|e| StudyError::input("--mode", &args.mode, e))?;
        if base.vehicle.is_some() {
            kangaroo_sim::VehicleMode::for_model(mode, &base)?;
        }
        let space = parse_space(&args.params, file, sets, &args.road)?;
        let known = crate::metrics::model_metric_columns(&base);
        if args.metrics.is_empty() {
            return Err(StudyError::input(
                "--metric",
                "",
                "name at least one metric",
            ));
        }
        for m in &args.metrics {
            if !known.contains(m) || crate::metrics::is_text_metric(m) {
                let numeric: Vec<&str> = known
                    .iter()
                    .map(String::as_str)
                    .filter(|n| !crate::metrics::is_text_metric(n))
                    .collect();
                return Err(StudyError::input(
                    "--metric",
                    m,
                    format!("not a numeric run metric; one of {}", numeric.join(", ")),
                ));
            }
        }
        if args.seeds.is_empty() {
            return Err(StudyError::input("--seeds", "", "give at least one seed"));
        }
        let probe = scenario(
            &args.road,
            &[],
            args.seeds[0],
            args.speed_kmh,
            args.duration,
        )
        .map_err(|e| StudyError::input("--road", &args.road, e))?;
        if !probe.road.clone().set_seed(1) && args.seeds.len() > 1 {
            return Err(StudyError::input(
                "--seeds",
                format!("{:?}", args.seeds),
                "the road is not random: give one seed, or an iso8608 road",
            ));
        }
        probe
            .validate(base.control.sample_period)
            .map_err(|e| StudyError::input("--duration", args.duration, e))?;
        let k = space.dim();
        let design = match args.method.to_ascii_lowercase().as_str() {
            "morris" => Design::Morris(MorrisDesign::new(
                k,
                args.samples,
                args.levels,
                args.design_seed,
            )?),
            "sobol" => Design::Sobol(SobolDesign::new(k, args.samples, args.design_seed as u32)?),
            other => {
                return Err(StudyError::input(
                    "--method",
                    other,
                    "`morris` (screening) or `sobol` (variance indices)",
                ));
            }
        };
        let (per_sample, fix) = match design {
            Design::Morris(_) => (
                ("(parameters + 1)", k as u64 + 1),
                "give fewer trajectories (10–20 are usual), parameters or seeds",
            ),
            Design::Sobol(_) => (
                ("(parameters + 2)", k as u64 + 2),
                "give a smaller base sample (256–1024 are usual), fewer parameters or seeds",
            ),
        };
        let runs = crate::study_size::check_runs(
            "--samples",
            args.samples,
            &[&[
                ("--samples", args.samples as u64),
                per_sample,
                ("seeds", args.seeds.len() as u64),
            ]],
            fix,
        )?;
        crate::study_size::check_work(runs, &base, args.duration)?;
        Ok(Self {
            space,
            metrics: args.metrics.clone(),
            road: args.road.clone(),
            speed_kmh: args.speed_kmh,
            duration: args.duration,
            seeds: args.seeds.clone(),
            mode: args.mode.to_ascii_lowercase(),
            design,
            allow_unstable: args.allow_unstable,
            model_file,
            sets: sets.to_vec(),
        })
    }

    /// The design's points in unit coordinates.
    pub fn points(&self) -> Vec<Vec<f64>> {
        match &self.design {
            Design::Morris(d) => d.points(),
            Design::Sobol(d) => d.points(),
        }
    }

    /// Runs one point (on the calling thread): every seed, the metrics' means; the road tables
    /// from `roads` where it holds them (the seeds' roads are the same at every point unless
    /// a `road.KEY` parameter moves them).
    pub fn evaluate(&self, u: &[f64], roads: &RoadTables) -> PointResult {
        let mut r = self.evaluate_points(std::slice::from_ref(&u.to_vec()), roads);
        r.remove(0)
    }

    /// Runs several points (on the calling thread), each as [`SensitivityPlan::evaluate`]
    /// does and with the same result: neighbouring points on the same roads make one batch,
    /// so that their runs share lanes (points that move springs, dampers or masses have one
    /// structure; each lane keeps its point's parameters).
    pub fn evaluate_points(&self, us: &[Vec<f64>], roads: &RoadTables) -> Vec<PointResult> {
        type Prepared = Result<(Model, Vec<Scenario>), String>;
        let prepared: Vec<Prepared> = us.iter().map(|u| self.prepare(u)).collect();
        // Neighbouring points on the same roads, one batch; a refused point alone.
        let same_roads = |a: &Prepared, b: &Prepared| match (a, b) {
            (Ok((_, x)), Ok((_, y))) => x == y,
            _ => false,
        };
        let mut out = Vec::with_capacity(us.len());
        for group in prepared.chunk_by(same_roads) {
            match &group[0] {
                Err(why) => out.push(PointResult {
                    values: vec![f64::NAN; self.metrics.len()],
                    failed: Some(why.clone()),
                }),
                Ok((_, scenarios)) => {
                    let models: Vec<Model> = group
                        .iter()
                        .flatten()
                        .map(|(model, _)| model.clone())
                        .collect();
                    out.extend(self.run_points(&models, scenarios, roads));
                }
            }
        }
        out
    }

    /// The model and the scenarios (one per seed) of the point at `u`.
    /// [`crate::uneven_start_warning`] of the study's first run.
    pub fn start_warning(&self) -> Option<String> {
        let (model, scenarios) = self.prepare(self.points().first()?).ok()?;
        crate::uneven_start_warning(&model, scenarios.first()?)
    }

    fn prepare(&self, u: &[f64]) -> Result<(Model, Vec<Scenario>), String> {
        let (road_sets, model_sets): (Vec<String>, Vec<String>) = self
            .space
            .sets(u)
            .into_iter()
            .partition(|s| s.starts_with(ROAD_PREFIX));
        let mut sets = self.sets.clone();
        sets.extend(model_sets);
        let file = self
            .model_file
            .as_ref()
            .map(|(n, t)| (n.as_str(), t.as_str()));
        let model = Model::resolve(file, &sets).map_err(|e| e.to_string())?;
        let scenarios = self
            .seeds
            .iter()
            .map(|&s| scenario(&self.road, &road_sets, s, self.speed_kmh, self.duration))
            .collect::<Result<Vec<Scenario>, String>>()?;
        Ok((model, scenarios))
    }

    /// Each of `models` on every one of `scenarios` in the plan's mode, in one batch: each
    /// point's metrics' means over the seeds, or why it failed.
    fn run_points(
        &self,
        models: &[Model],
        scenarios: &[Scenario],
        roads: &RoadTables,
    ) -> Vec<PointResult> {
        let fail = |why: String| PointResult {
            values: vec![f64::NAN; self.metrics.len()],
            failed: Some(why),
        };
        if scenarios.is_empty() {
            return models
                .iter()
                .map(|_| fail("no road seed to run: give --seeds".into()))
                .collect();
        }
        let mode = Mode::parse(&self.mode).expect("checked by new");
        let batch = Batch {
            models,
            scenarios,
            modes: &[mode],
            allow_unstable: self.allow_unstable,
            roads: Some(roads),
        };
        let runs = match batch.evaluate(1) {
            Ok(r) => r,
            Err(e) => return models.iter().map(|_| fail(e.to_string())).collect(),
        };
        runs.chunks(scenarios.len())
            .map(|runs| {
                if let Some(why) = runs.iter().find_map(|r| match r {
                    Evaluated::Failed(why) => Some(why.clone()),
                    Evaluated::Ok { .. } => None,
                }) {
                    return fail(why);
                }
                let values = self
                    .metrics
                    .iter()
                    .map(|m| {
                        runs.iter()
                            .map(|r| r.metric(m).unwrap_or(f64::NAN))
                            .sum::<f64>()
                            / runs.len() as f64
                    })
                    .collect();
                PointResult {
                    values,
                    failed: None,
                }
            })
            .collect()
    }

    /// The indices of metric `m` (index into the plan's metrics) from every point's result.
    pub fn indices(&self, points: &[Vec<f64>], results: &[PointResult], m: usize) -> Indices {
        let y: Vec<f64> = results.iter().map(|r| r.values[m]).collect();
        match &self.design {
            Design::Morris(d) => Indices::Morris(d.indices(points, &y)),
            Design::Sobol(d) => Indices::Sobol(d.indices(&y)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points run together are each the point run alone: points on other roads (a `road.`
    /// parameter), of another structure (the stop law), whose runs fail (bumps the leg
    /// cannot take), and points that share a batch.
    #[test]
    fn points_run_together_are_each_the_point_run_alone() {
        let args = SensitivityArgs {
            params: vec![
                "leg.calf.stiffness=15000..30000".into(),
                "leg.stops.law=linear,impact".into(),
                "road.height=0.05..0.6".into(),
            ],
            metrics: vec!["body_acc_wk_rms_mps2".into(), "body_acc_rms_mps2".into()],
            road: "bump:height=0.1".into(),
            speed_kmh: 60.0,
            duration: 1.5,
            seeds: vec![1],
            mode: "passive".into(),
            method: "morris".into(),
            samples: 3,
            levels: 4,
            design_seed: 5,
            allow_unstable: false,
        };
        let sets = vec!["solver.step=0.001".to_string()];
        let plan = SensitivityPlan::new(&args, None, &sets).unwrap();
        let points = plan.points();
        let roads = RoadTables::default();
        let together = plan.evaluate_points(&points, &roads);
        let alone: Vec<PointResult> = points.iter().map(|u| plan.evaluate(u, &roads)).collect();
        assert_eq!(format!("{together:?}"), format!("{alone:?}"));
        let failed = together.iter().filter(|r| r.failed.is_some()).count();
        assert!(
            failed > 0 && failed < points.len(),
            "{failed} of {} failed",
            points.len()
        );
    }
}
