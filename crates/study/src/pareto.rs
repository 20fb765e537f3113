//! A tuning's trade-off front: the same [`tune`] repeated with the bound of one constraint
//! swept (`kangaroo tune --pareto "dynamic_tyre_load_rms_n<=0.9*passive,1.1*passive,1.3*passive"`),
//! so that each point of the front is the best objective the search found with that metric held
//! to that bound on the training seeds, and its values on the held-out validation seeds.
//!
//! The swept constraint replaces any `--constraint` on the same metric; the others hold at
//! every point. Each tuning after the first starts from the previous one's best point (a
//! neighbouring bound's optimum is a better start than the model's values, and the front is
//! then traced continuously); the bounds are run in the order given, so the result is
//! deterministic and independent of the number of threads, like one tuning.

use crate::error::StudyError;
use crate::objective::Constraint;
use crate::progress::Progress;
use crate::tune::{TuneSpec, Tuned, tune};
use serde::Serialize;

/// One point of the front: the bound and the tuning made under it.
#[derive(Debug, Clone, Serialize)]
pub struct FrontPoint {
    /// The swept constraint at this point.
    pub constraint: Constraint,
    /// The tuning under it.
    pub tuned: Tuned,
}

/// Parses `METRIC<=B1,B2,…` (or `>=`), each `B` a bound as in `--constraint` (a number,
/// `passive` or `F*passive`), into one constraint per bound; at least two bounds.
pub fn parse_sweep(text: &str, metrics: &[String]) -> Result<Vec<Constraint>, StudyError> {
    let bad = |why: String| StudyError::input("--pareto", text, why);
    let (metric, op, list) = match (text.split_once("<="), text.split_once(">=")) {
        (Some((m, l)), _) => (m, "<=", l),
        (None, Some((m, l))) => (m, ">=", l),
        _ => {
            return Err(bad(
                "expected `METRIC<=B1,B2,...` (or `>=`), each B a number, `passive` or \
                 `F*passive`, e.g. `dynamic_tyre_load_rms_n<=0.9*passive,1.1*passive,1.3*passive`"
                    .into(),
            ));
        }
    };
    let metric = crate::objective::metric_name("--pareto", metric.trim(), metrics)?;
    let bounds: Vec<&str> = list.split(',').map(str::trim).collect();
    if let Some(i) = bounds.iter().position(|b| b.is_empty()) {
        return Err(bad(format!(
            "bound {} is empty: give the bounds separated by single commas, e.g. \
             `dynamic_tyre_load_rms_n<=0.9*passive,1.1*passive,1.3*passive`",
            i + 1
        )));
    }
    if bounds.len() < 2 {
        return Err(bad("give at least two bounds, separated by commas, e.g. \
             `dynamic_tyre_load_rms_n<=0.9*passive,1.1*passive,1.3*passive`"
            .into()));
    }
    let parsed = bounds
        .iter()
        .map(|b| {
            Constraint::parse(&format!("{metric}{op}{b}"), metrics).map_err(|e| match e {
                StudyError::Input { why, .. } => bad(format!("bound `{b}`: {why}")),
                other => other,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(i) = (1..parsed.len()).find(|&i| parsed[..i].contains(&parsed[i])) {
        return Err(bad(format!("the bound `{}` is given twice", bounds[i])));
    }
    Ok(parsed)
}

/// Runs one tuning per constraint of `sweep` (all on the same metric), in order, each from
/// the previous one's best point.
pub fn pareto(
    spec: &TuneSpec,
    sweep: &[Constraint],
    threads: usize,
    progress: &dyn Progress,
) -> Result<Vec<FrontPoint>, StudyError> {
    let mut start = spec.start.clone();
    let mut front = Vec::with_capacity(sweep.len());
    for constraint in sweep {
        let mut at = spec.clone();
        at.constraints.retain(|c| c.metric != constraint.metric);
        at.constraints.push(constraint.clone());
        at.start = start.take();
        let tuned = tune(&at, threads, progress)?;
        start = Some(tuned.best().u.clone());
        front.push(FrontPoint {
            constraint: constraint.clone(),
            tuned,
        });
    }
    Ok(front)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objective::{Bound, Sense};

    fn names() -> Vec<String> {
        ["dynamic_tyre_load_rms_n", "body_acc_wk_rms_mps2"]
            .map(String::from)
            .to_vec()
    }

    #[test]
    fn a_sweep_is_one_constraint_per_bound() {
        let c = parse_sweep(
            "dynamic_tyre_load_rms_n<=0.9*passive, passive,300",
            &names(),
        )
        .unwrap();
        assert_eq!(c.len(), 3);
        assert!(c.iter().all(|c| c.metric == "dynamic_tyre_load_rms_n"));
        assert!(c.iter().all(|c| c.sense == Sense::AtMost));
        assert_eq!(c[0].bound, Bound::TimesPassive(0.9));
        assert_eq!(c[1].bound, Bound::TimesPassive(1.0));
        assert_eq!(c[2].bound, Bound::Absolute(300.0));
    }

    #[test]
    fn bad_sweeps_name_the_flag_and_the_fix() {
        for (text, says) in [
            (
                "dynamic_tyre_load_rms_n<1.1",
                "expected `METRIC<=B1,B2,...`",
            ),
            (
                "dynamic_tyre_load_rms_n<=1.1*passive",
                "at least two bounds",
            ),
            ("dynamic_tyre_load_rms_n<=1.1*passive,", "bound 2 is empty"),
            ("dynamic_tyre_load_rms_n<=1,,2", "bound 2 is empty"),
            ("dynamic_tyre_load_rms_n<=1,x*passive", "bound `x*passive`"),
            ("dynamic_tyre_load_rms_n<=1,1", "given twice"),
            (
                "dynamic_tyre_load_rms<=1,2",
                "did you mean `dynamic_tyre_load_rms_n`",
            ),
        ] {
            let e = parse_sweep(text, &names()).unwrap_err().to_string();
            assert!(e.starts_with("--pareto `"), "{text}: {e}");
            assert!(e.contains(says), "{text}: {e}");
        }
    }
}
