//! The data that defines a Mamdani fuzzy system, and its validation.

use crate::defuzz::Defuzz;
use crate::error::ControlError;
use crate::membership::Variable;
use crate::operators::{AggMethod, AndMethod, ImpMethod, OrMethod};
use crate::rule::Rule;
use serde::{Deserialize, Serialize};

/// Default number of points across each output universe (MATLAB's `evalfis` uses 101).
pub const DEFAULT_RESOLUTION: usize = 101;

/// Largest accepted resolution (keeps a malformed configuration from allocating gigabytes).
pub const MAX_RESOLUTION: usize = 1_000_000;

/// A complete Mamdani system: variables, rules and methods. Build an engine with
/// [`Mamdani::new`](crate::Mamdani::new), which validates it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MamdaniSpec {
    /// System name (the `.fis` `Name`).
    pub name: String,
    /// Input variables, in rule-column order.
    pub inputs: Vec<Variable>,
    /// Output variables, in rule-column order.
    pub outputs: Vec<Variable>,
    /// Rules.
    pub rules: Vec<Rule>,
    /// AND method (default min).
    pub and_method: AndMethod,
    /// OR method (default max).
    pub or_method: OrMethod,
    /// Implication (default min).
    pub imp_method: ImpMethod,
    /// Aggregation (default max).
    pub agg_method: AggMethod,
    /// Defuzzification (default centroid).
    pub defuzz: Defuzz,
    /// Points across each output universe for defuzzification (default 101, ≥ 2). Not stored in
    /// a `.fis` file.
    pub resolution: usize,
}

impl MamdaniSpec {
    /// An empty system with MATLAB's Mamdani defaults (min, max, min, max, centroid, 101 points).
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            inputs: Vec::new(),
            outputs: Vec::new(),
            rules: Vec::new(),
            and_method: AndMethod::Min,
            or_method: OrMethod::Max,
            imp_method: ImpMethod::Min,
            agg_method: AggMethod::Max,
            defuzz: Defuzz::Centroid,
            resolution: DEFAULT_RESOLUTION,
        }
    }

    /// Checks every variable, membership function and rule; the error names the first offender.
    pub fn validate(&self) -> Result<(), ControlError> {
        if self.name.contains(['\'', '\n', '\r']) {
            return Err(ControlError::invalid(
                "system name",
                format!("{:?}", self.name),
                "a name without quotes or line breaks",
                "rename the system",
            ));
        }
        for (role, vars) in [("input", &self.inputs), ("output", &self.outputs)] {
            if vars.is_empty() {
                return Err(ControlError::invalid(
                    format!("number of {role}s"),
                    0,
                    "at least 1",
                    format!("add an {role} variable"),
                ));
            }
            for v in vars {
                v.validate(role)?;
            }
        }
        if !(2..=MAX_RESOLUTION).contains(&self.resolution) {
            return Err(ControlError::invalid(
                "resolution",
                self.resolution,
                format!("2 ..= {MAX_RESOLUTION} points"),
                format!("use e.g. {DEFAULT_RESOLUTION}"),
            ));
        }
        if self.rules.is_empty() {
            return Err(ControlError::invalid(
                "number of rules",
                0,
                "at least 1",
                "add rules",
            ));
        }
        for (i, r) in self.rules.iter().enumerate() {
            self.validate_rule(i + 1, r)?;
        }
        Ok(())
    }

    /// Checks rule number `n` (1-based) against the variables.
    pub(crate) fn validate_rule(&self, n: usize, r: &Rule) -> Result<(), ControlError> {
        let sides = [
            ("antecedent", "input", &r.antecedents, &self.inputs),
            ("consequent", "output", &r.consequents, &self.outputs),
        ];
        for (side, role, idx, vars) in sides {
            if idx.len() != vars.len() {
                return Err(ControlError::invalid(
                    format!("rule {n} number of {side}s"),
                    idx.len(),
                    format!("one per {role} ({})", vars.len()),
                    format!("give exactly {} {side} indices", vars.len()),
                ));
            }
            for (&k, v) in idx.iter().zip(vars.iter()) {
                if k.unsigned_abs() as usize > v.terms.len() {
                    return Err(ControlError::invalid(
                        format!("rule {n} {side} for {role} '{}'", v.name),
                        k,
                        format!("0 or ±1 ..= ±{} (its number of MFs)", v.terms.len()),
                        "refer to an existing membership function",
                    ));
                }
            }
            if idx.iter().all(|&k| k == 0) {
                return Err(ControlError::invalid(
                    format!("rule {n} {side}s"),
                    format!("{idx:?}"),
                    "at least one non-zero index",
                    "name at least one membership function or delete the rule",
                ));
            }
        }
        if !(r.weight.is_finite() && (0.0..=1.0).contains(&r.weight)) {
            return Err(ControlError::invalid(
                format!("rule {n} weight"),
                r.weight,
                "0 ..= 1",
                "use a weight between 0 and 1",
            ));
        }
        Ok(())
    }
}
