//! What a tuning is given, as on the command line (`kangaroo tune`'s flags), and the checks
//! that turn it into a [`TuneSpec`] and, for a trade-off front, its bounds: one set of rules
//! for every caller, as [`crate::SensitivityPlan::new`] is for a sensitivity study. Every
//! error names the flag at fault.

use crate::error::StudyError;
use crate::nelder_mead::SearchOptions;
use crate::objective::{Constraint, metric_name, model_metric_names};
use crate::param_space::ParamSpace;
use crate::pareto::parse_sweep;
use crate::seeds::parse_seeds;
use crate::tune::{TuneSpec, start_outside};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario};

/// A tuning's flags as given, before validation.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneArgs {
    /// Controller mode tuned (`--mode`).
    pub mode: String,
    /// Parameters, each `dotted.key=LO..HI`, `=LO..HI:log` or `=a,b,c` (`--param`).
    pub params: Vec<String>,
    /// The metric minimised, the mean over the training seeds (`--objective`).
    pub objective: String,
    /// Constraints, each `METRIC<=BOUND` or `METRIC>=BOUND` (`--constraint`).
    pub constraints: Vec<String>,
    /// A trade-off front, `METRIC<=B1,B2,...`: one tuning per bound (`--pareto`).
    pub pareto: Option<String>,
    /// Random road, whose seed is replaced by each training and validation seed (`--road`).
    pub road: String,
    /// Vehicle speed [km/h] (`--speed`).
    pub speed_kmh: f64,
    /// Simulated time of each run [s] (`--duration`).
    pub duration: f64,
    /// Training seeds, `A..B` (inclusive) or `a,b,c` (`--train-seeds`).
    pub train_seeds: String,
    /// Held-out validation seeds, none of them a training seed (`--validate-seeds`).
    pub validate_seeds: String,
    /// Most points evaluated, 1 or more (`--max-evals`).
    pub max_evals: i64,
    /// Run points whose start is not a stable equilibrium (`--allow-unstable`).
    pub allow_unstable: bool,
}

/// A checked tuning: its spec and, with `pareto`, the bounds of the front.
#[derive(Debug, Clone)]
pub struct TunePlan<'a> {
    /// What to tune (with a front, each bound replaces the constraints on its metric).
    pub spec: TuneSpec<'a>,
    /// With `pareto`: one constraint per bound, in the order given.
    pub sweep: Option<Vec<Constraint>>,
    /// Runs of all the tunings, within the study limit ([`TuneSpec::runs`]).
    pub runs: u64,
}

impl<'a> TunePlan<'a> {
    /// Checks `args` against the model of the model file `(name, text)` and the `--set`
    /// overrides `sets`, in the order of the flags' checks of `kangaroo tune`. `note` is told
    /// what is accepted but should be known, as it is found: a key whose value in the model
    /// lies outside its range (the search starts from the range's nearest end), a front that
    /// bounds the objective itself or replaces a constraint.
    pub fn new(
        args: &TuneArgs,
        model_file: Option<(&'a str, &'a str)>,
        sets: &[String],
        note: &mut dyn FnMut(String),
    ) -> Result<Self, StudyError> {
        let model = Model::resolve(model_file, sets)?;
        let mode = Mode::parse(&args.mode)?;
        if model.vehicle.is_some() {
            kangaroo_sim::VehicleMode::for_model(mode, &model)?;
        }
        let space = ParamSpace::parse(&args.params, model_file, sets)?;
        for (key, x) in start_outside(&space, &model) {
            note(format!(
                "note: the model's {key} = {x} lies outside its --param range: the search \
                 starts from the range's nearest end"
            ));
        }
        let names = model_metric_names(&model);
        let objective = metric_name("--objective", &args.objective, &names)?;
        let constraints = args
            .constraints
            .iter()
            .map(|c| Constraint::parse(c, &names))
            .collect::<Result<Vec<_>, _>>()?;
        let sweep = args
            .pareto
            .as_deref()
            .map(|p| parse_sweep(p, &names))
            .transpose()?;
        if let Some(sweep) = &sweep {
            let metric = &sweep[0].metric;
            if *metric == objective {
                note(format!(
                    "note: --pareto bounds the objective {objective} itself: a bound above its \
                     unbounded minimum does not change the result"
                ));
            }
            for c in constraints.iter().filter(|c| c.metric == *metric) {
                note(format!(
                    "note: --constraint \"{}\" is replaced by each bound of --pareto (on the same metric)",
                    c.text
                ));
            }
        }
        if args.max_evals < 1 {
            return Err(StudyError::input(
                "--max-evals",
                args.max_evals,
                "give at least 1 (each point runs every training seed)",
            ));
        }
        let train = parse_seeds("--train-seeds", &args.train_seeds)?;
        let validate = parse_seeds("--validate-seeds", &args.validate_seeds)?;
        if let Some(s) = train.iter().find(|s| validate.contains(s)) {
            return Err(StudyError::input(
                "--validate-seeds",
                &args.validate_seeds,
                format!(
                    "seed {s} is also a training seed (--train-seeds `{}`); held-out seeds must differ",
                    args.train_seeds
                ),
            ));
        }
        // Training and validation seeds are different roads only on a random road.
        let road =
            RoadSpec::parse(&args.road).map_err(|e| StudyError::input("--road", &args.road, e))?;
        if road.seed().is_none() {
            return Err(StudyError::input(
                "--road",
                &args.road,
                format!(
                    "a `{}` road is not random, so its training and validation seeds would be the same road; give an iso8608 road",
                    road.kind_name()
                ),
            ));
        }
        let scenarios = |seeds: &[u64]| -> Result<Vec<Scenario>, StudyError> {
            seeds
                .iter()
                .map(|&seed| {
                    let mut road = road.clone();
                    road.set_seed(seed);
                    let s = Scenario {
                        road,
                        speed_kmh: args.speed_kmh,
                        duration: args.duration,
                        record_every: Scenario::RECORD_START_ONLY,
                    };
                    s.validate(model.control.sample_period)?;
                    Ok(s)
                })
                .collect()
        };
        let spec = TuneSpec {
            space,
            model_file,
            sets: sets.to_vec(),
            mode,
            shown: crate::tune::shown_metrics(&model),
            objective,
            constraints,
            train: scenarios(&train)?,
            validate: scenarios(&validate)?,
            options: SearchOptions {
                max_evals: args.max_evals as usize,
                ..SearchOptions::default()
            },
            allow_unstable: args.allow_unstable,
            start: None,
        };
        let runs = spec.runs(sweep.as_ref().map_or(1, Vec::len))?;
        Ok(Self { spec, sweep, runs })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args() -> TuneArgs {
        TuneArgs {
            mode: "skyhook".into(),
            params: vec!["skyhook.c_sky=1..2".into()],
            objective: "body_acc_wk_rms_mps2".into(),
            constraints: vec!["suspension_deflection_rms_m<=passive".into()],
            pareto: Some("suspension_deflection_rms_m<=0.01,0.02".into()),
            road: "iso8608:class=C".into(),
            speed_kmh: 60.0,
            duration: 0.5,
            train_seeds: "1..2".into(),
            validate_seeds: "3".into(),
            max_evals: 4,
            allow_unstable: false,
        }
    }

    #[test]
    fn a_tuning_is_checked_flag_by_flag_with_its_notes() {
        let mut notes = Vec::new();
        let plan = TunePlan::new(&args(), None, &[], &mut |n| notes.push(n)).unwrap();
        assert_eq!((plan.spec.train.len(), plan.spec.validate.len()), (2, 1));
        assert_eq!(plan.sweep.as_ref().map(Vec::len), Some(2));
        // Per bound: (4 + 1) × 2 training runs and 3 × 3 final ones.
        assert_eq!(plan.runs, 2 * (5 * 2 + 3 * 3));
        assert_eq!(notes.len(), 2, "{notes:?}");
        assert!(notes[0].contains("outside its --param range") && notes[1].contains("replaced"));
        for (change, flag, says) in [
            (
                (|a: &mut TuneArgs| a.max_evals = 0) as fn(&mut TuneArgs),
                "--max-evals",
                "at least 1",
            ),
            (
                |a| a.validate_seeds = "2..3".into(),
                "--validate-seeds",
                "also a training seed",
            ),
            (
                |a| a.train_seeds = "2,2".into(),
                "--train-seeds",
                "given twice",
            ),
            (|a| a.road = "bump".into(), "--road", "not random"),
            (
                |a| a.mode = "skyhok".into(),
                "--mode",
                "did you mean `skyhook`",
            ),
            (|a| a.duration = -1.0, "--duration", "not allowed"),
        ] {
            let mut a = args();
            change(&mut a);
            let e = TunePlan::new(&a, None, &[], &mut |_| {}).unwrap_err();
            assert!(e.is_input(), "{e}");
            let e = e.to_string();
            assert!(e.contains(flag) && e.contains(says), "{e}");
        }
    }
}
