//! Linguistic variables and their named terms.

use super::MembershipFn;
use crate::error::ControlError;
use serde::{Deserialize, Serialize};

/// A named membership function (a linguistic value such as `NB`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Term {
    /// Name, e.g. `NB`.
    pub name: String,
    /// Shape.
    pub mf: MembershipFn,
}

/// A linguistic variable: a name, a universe [min, max] and its terms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Name, e.g. `E`.
    pub name: String,
    /// Universe of discourse [min, max] (min < max).
    pub range: [f64; 2],
    /// Linguistic values; rules refer to them by 1-based index.
    pub terms: Vec<Term>,
}

impl Variable {
    /// Checks the name, range and every term; `role` is `input` or `output`.
    pub fn validate(&self, role: &str) -> Result<(), ControlError> {
        check_name(&format!("{role} name"), &self.name)?;
        let field = format!("{role} '{}' range", self.name);
        let [lo, hi] = self.range;
        if !(lo < hi && (hi - lo).is_finite()) {
            return Err(ControlError::invalid(
                field,
                format!("[{lo} {hi}]"),
                "finite min < max with a finite width",
                "give the universe as [min max] with min < max",
            ));
        }
        if self.terms.is_empty() {
            return Err(ControlError::invalid(
                format!("{role} '{}' number of MFs", self.name),
                0,
                "at least 1",
                "add membership functions",
            ));
        }
        for t in &self.terms {
            check_name(&format!("{role} '{}' MF name", self.name), &t.name)?;
            t.mf.validate(&format!("{role} '{}' MF '{}'", self.name, t.name))?;
        }
        Ok(())
    }
}

/// Names must be non-empty and fit in a quoted `.fis` field.
fn check_name(field: &str, name: &str) -> Result<(), ControlError> {
    if name.is_empty() || name.contains(['\'', '\n', '\r']) {
        Err(ControlError::invalid(
            field,
            format!("{name:?}"),
            "a non-empty name without quotes or line breaks",
            "rename it",
        ))
    } else {
        Ok(())
    }
}
