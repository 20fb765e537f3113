//! Fuzzy rules as data, in the `.fis` index convention.

use crate::operators::Connective;
use serde::{Deserialize, Serialize};

/// One rule: "if inputs match the antecedents then outputs take the consequents".
///
/// Indices follow MATLAB's `.fis` convention: `k > 0` is the k-th membership function
/// (1-based), `-k` is its complement (NOT, 1 − μ), `0` is "don't care" for an antecedent and
/// "no effect" for a consequent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// One index per input.
    pub antecedents: Vec<i32>,
    /// One index per output.
    pub consequents: Vec<i32>,
    /// Rule weight in [0, 1]; the firing strength is multiplied by it.
    pub weight: f64,
    /// AND or OR between the antecedents.
    pub connective: Connective,
}

impl Rule {
    /// An AND rule of weight 1.
    pub fn and(antecedents: &[i32], consequents: &[i32]) -> Self {
        Self {
            antecedents: antecedents.to_vec(),
            consequents: consequents.to_vec(),
            weight: 1.0,
            connective: Connective::And,
        }
    }
}
