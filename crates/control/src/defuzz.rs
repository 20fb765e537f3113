//! Defuzzification of a sampled output fuzzy set.

use crate::error::ControlError;
use serde::{Deserialize, Serialize};

/// Defuzzification method, evaluated on the output set sampled at evenly spaced points
/// `x_j = min + j (max − min)/(n − 1)`, `j = 0 … n − 1`, as MATLAB's `evalfis` does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Defuzz {
    /// Centre of area, U* = Σ x_j μ(x_j) / Σ μ(x_j) (Eq. 13 applied to the sampled set).
    #[default]
    Centroid,
    /// Bisector of area: the first sample at which the running sum of μ reaches half the total.
    Bisector,
    /// Mean of the samples where μ is maximal.
    MeanOfMaximum,
    /// Of the samples where μ is maximal, the one smallest in absolute value (MATLAB's `som`).
    SmallestOfMaximum,
    /// Of the samples where μ is maximal, the one largest in absolute value (MATLAB's `lom`).
    LargestOfMaximum,
}

impl Defuzz {
    /// The `.fis` name (`centroid`, `bisector`, `mom`, `som`, `lom`).
    pub fn fis_name(self) -> &'static str {
        match self {
            Self::Centroid => "centroid",
            Self::Bisector => "bisector",
            Self::MeanOfMaximum => "mom",
            Self::SmallestOfMaximum => "som",
            Self::LargestOfMaximum => "lom",
        }
    }

    /// Parses a `.fis` name.
    pub fn from_fis_name(name: &str) -> Result<Self, ControlError> {
        Ok(match name {
            "centroid" => Self::Centroid,
            "bisector" => Self::Bisector,
            "mom" => Self::MeanOfMaximum,
            "som" => Self::SmallestOfMaximum,
            "lom" => Self::LargestOfMaximum,
            other => {
                return Err(ControlError::invalid(
                    "DefuzzMethod",
                    other,
                    "centroid, bisector, mom, som or lom",
                    "choose a supported method",
                ));
            }
        })
    }

    /// Crisp value of the set `mu` sampled at `xs` (same length); `None` when the set is empty
    /// (all μ = 0), so that the caller decides the no-rule-fired value.
    pub fn apply(self, xs: &[f64], mu: &[f64]) -> Option<f64> {
        let total: f64 = mu.iter().sum();
        if total <= 0.0 || !total.is_finite() {
            return None;
        }
        let pairs = xs.iter().copied().zip(mu.iter().copied());
        match self {
            Self::Centroid => Some(pairs.map(|(x, m)| x * m).sum::<f64>() / total),
            Self::Bisector => {
                let mut run = 0.0;
                for (x, m) in pairs {
                    run += m;
                    if run >= 0.5 * total {
                        return Some(x);
                    }
                }
                xs.last().copied()
            }
            Self::MeanOfMaximum => {
                let top = mu.iter().copied().fold(0.0, f64::max);
                let (sum, n) = pairs
                    .filter(|&(_, m)| m == top)
                    .fold((0.0, 0usize), |(s, n), (x, _)| (s + x, n + 1));
                Some(sum / n as f64)
            }
            Self::SmallestOfMaximum | Self::LargestOfMaximum => {
                let top = mu.iter().copied().fold(0.0, f64::max);
                let smallest = self == Self::SmallestOfMaximum;
                pairs
                    .filter(|&(_, m)| m == top)
                    .map(|(x, _)| x)
                    .reduce(|best, x| {
                        let better = if smallest {
                            x.abs() < best.abs()
                        } else {
                            x.abs() > best.abs()
                        };
                        if better { x } else { best }
                    })
            }
        }
    }
}
