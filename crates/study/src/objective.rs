//! What a tuning minimises and what it must respect: `--objective METRIC` (the mean of a run
//! metric over the training seeds) and `--constraint METRIC<=BOUND` or `METRIC>=BOUND`, the
//! bound either absolute (`body_acc_wk_rms_mps2<=0.8`) or relative to the passive leg on the
//! same seeds (`dynamic_tyre_load_rms_n<=1.1*passive`, `suspension_deflection_rms_m<=passive`).
//!
//! Constraints enter the cost as an exact (L1) penalty on their relative violation, see
//! [`penalised`]; the best point a tuning reports is always the best *feasible* one it
//! evaluated, so the penalty weight only steers the search.

use crate::error::StudyError;
use kangaroo_analysis::{COMFORT_BAND, Metrics};
use serde::Serialize;

/// Weight of the constraint violations against the objective relative to its passive value
/// (an L1 penalty is exact, i.e. its minimiser is feasible, once the weight exceeds the
/// constraint's Lagrange multiplier; 10 is far above what trading 1 % of comfort for 1 % of
/// tyre load or travel costs on this leg).
pub const PENALTY_WEIGHT: f64 = 10.0;

/// The side of a constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// `metric <= bound`.
    AtMost,
    /// `metric >= bound`.
    AtLeast,
}

/// A constraint's bound.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "value")]
pub enum Bound {
    /// The metric's own value.
    Absolute(f64),
    /// This factor times the passive leg's value on the same seeds.
    TimesPassive(f64),
}

/// One `--constraint`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Constraint {
    /// The metric (as in `summary.json` `metrics`).
    pub metric: String,
    /// `<=` or `>=`.
    pub sense: Sense,
    /// The bound.
    pub bound: Bound,
    /// As given.
    pub text: String,
}

impl Bound {
    /// The bound's value, given the passive leg's mean of the metric.
    pub fn value(&self, passive: f64) -> f64 {
        match *self {
            Bound::Absolute(v) => v,
            Bound::TimesPassive(f) => f * passive,
        }
    }
}

impl Constraint {
    /// Parses `METRIC<=BOUND` / `METRIC>=BOUND`, BOUND a number, `passive` or `F*passive`.
    pub fn parse(text: &str, metrics: &[String]) -> Result<Self, StudyError> {
        let bad = |why: &str| StudyError::input("--constraint", text, why);
        let (metric, sense, rhs) = if let Some((m, r)) = text.split_once("<=") {
            (m, Sense::AtMost, r)
        } else if let Some((m, r)) = text.split_once(">=") {
            (m, Sense::AtLeast, r)
        } else {
            return Err(bad(
                "expected `METRIC<=BOUND` or `METRIC>=BOUND`, BOUND a number, `passive` or \
                 `F*passive`, e.g. `dynamic_tyre_load_rms_n<=1.1*passive`",
            ));
        };
        let metric = metric_name("--constraint", metric.trim(), metrics)?;
        let rhs = rhs.trim();
        let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let bound = if rhs == "passive" {
            Bound::TimesPassive(1.0)
        } else if let Some(f) = rhs
            .strip_suffix("passive")
            .and_then(|f| f.trim().strip_suffix('*'))
        {
            Bound::TimesPassive(number(f).ok_or_else(|| {
                bad("the factor before `*passive` must be a finite number, e.g. `1.1*passive`")
            })?)
        } else {
            Bound::Absolute(number(rhs).ok_or_else(|| {
                bad("BOUND must be a finite number, `passive` or `F*passive` (e.g. `1.1*passive`)")
            })?)
        };
        Ok(Self {
            metric,
            sense,
            bound,
            text: text.trim().into(),
        })
    }

    /// Relative violation of the constraint by `value` when its bound is `bound`: 0 when it
    /// holds, else the excess over `|bound|` (over 1 when the bound is 0); infinite when either
    /// is absent (NaN: a valve metric of a run without valves, or of its passive reference),
    /// so a constraint on a metric the run does not have is never met.
    pub fn violation(&self, value: f64, bound: f64) -> f64 {
        if value.is_nan() || bound.is_nan() {
            return f64::INFINITY;
        }
        let excess = match self.sense {
            Sense::AtMost => value - bound,
            Sense::AtLeast => bound - value,
        };
        let scale = if bound.abs() > 1e-12 {
            bound.abs()
        } else {
            1.0
        };
        (excess / scale).max(0.0)
    }
}

/// The numeric run metrics of `model`'s runs, the leg's or a half car's, in column order.
pub fn model_metric_names(model: &kangaroo_sim::Model) -> Vec<String> {
    crate::metrics::model_metric_columns(model)
        .into_iter()
        .filter(|n| n != COMFORT_BAND)
        .collect()
}

/// The numeric run metrics of a leg with the bump stops `stops`, in column order.
pub fn metric_names(stops: &[String]) -> Vec<String> {
    Metrics::column_names(stops)
        .into_iter()
        .filter(|n| n != COMFORT_BAND)
        .collect()
}

/// `given` if it is one of `metrics`, else an error for `flag` that lists them and suggests
/// the nearest.
pub fn metric_name(flag: &str, given: &str, metrics: &[String]) -> Result<String, StudyError> {
    if metrics.iter().any(|m| m == given) {
        return Ok(given.into());
    }
    let hint = metrics
        .iter()
        .map(|m| (kangaroo_road::edit_distance(given, m), m))
        .filter(|(d, m)| *d <= 3 || m.starts_with(given))
        .min_by_key(|(d, _)| *d)
        .map(|(_, m)| format!(" (did you mean `{m}`?)"))
        .unwrap_or_default();
    Err(StudyError::input(
        flag,
        given,
        format!("unknown metric{hint}; metrics: {}", metrics.join(", ")),
    ))
}

/// The cost a tuning minimises: the objective over its reference value (the passive leg's,
/// so that costs are near 1) plus [`PENALTY_WEIGHT`] times the sum of the relative
/// violations (Nocedal & Wright, *Numerical Optimization*, 2nd ed., §17.2, the ℓ1 penalty).
pub fn penalised(objective: f64, reference: f64, violations: &[f64]) -> f64 {
    let scale = if reference.abs() > 1e-12 {
        reference.abs()
    } else {
        1.0
    };
    objective / scale + PENALTY_WEIGHT * violations.iter().sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Vec<String> {
        metric_names(&[])
    }

    #[test]
    fn constraints_read_absolute_and_passive_bounds() {
        let c = Constraint::parse("dynamic_tyre_load_rms_n<=1.1*passive", &names()).unwrap();
        assert_eq!(c.bound, Bound::TimesPassive(1.1));
        assert_eq!(c.sense, Sense::AtMost);
        assert!((c.bound.value(200.0) - 220.0).abs() < 1e-9);
        let c = Constraint::parse("suspension_deflection_rms_m <= passive", &names()).unwrap();
        assert_eq!(c.bound, Bound::TimesPassive(1.0));
        let c = Constraint::parse("body_acc_wk_rms_mps2>=0.8", &names()).unwrap();
        assert_eq!((c.sense, c.bound), (Sense::AtLeast, Bound::Absolute(0.8)));
        assert_eq!(c.violation(0.9, 0.8), 0.0);
        assert_eq!(c.violation(f64::NAN, 0.8), f64::INFINITY);
        assert_eq!(c.violation(0.9, f64::NAN), f64::INFINITY);
        assert!((c.violation(0.6, 0.8) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn bad_constraints_and_metrics_say_what_is_accepted() {
        for (text, says) in [
            ("body_acc_wk_rms_mps2<0.8", "expected `METRIC<=BOUND`"),
            ("body_acc_wk_rms_mps2<=x*passive", "factor"),
            ("body_acc_wk_rms_mps2<=fast", "finite number"),
            (
                "body_acc_wk_rms<=0.8",
                "did you mean `body_acc_wk_rms_mps2`",
            ),
        ] {
            let e = Constraint::parse(text, &names()).unwrap_err().to_string();
            assert!(
                e.contains("--constraint") && e.contains(says),
                "{text}: {e}"
            );
        }
        let e = metric_name("--objective", "nonsense", &names()).unwrap_err();
        assert!(e.to_string().contains("dynamic_tyre_load_rms_n"), "{e}");
    }

    #[test]
    fn the_penalty_is_zero_when_feasible_and_grows_with_the_violation() {
        assert_eq!(penalised(2.0, 4.0, &[0.0, 0.0]), 0.5);
        assert!(penalised(2.0, 4.0, &[0.1]) > penalised(2.0, 4.0, &[0.05]));
    }
}
