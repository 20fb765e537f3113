//! Membership functions (MATLAB's Mamdani set, one file per family) and linguistic variables.

mod bell;
mod gaussian;
mod linear;
mod matlab;
mod sigmoid;
mod spline;
mod variable;

pub use matlab::MATLAB_SHAPES;
pub use variable::{Term, Variable};

use crate::error::{ControlError, finite};
use serde::{Deserialize, Serialize};

/// A membership function, with MATLAB's names and parameter order (`matlab.rs`); the formulas
/// are in the files named after each family: `linear.rs`, `gaussian.rs`, `bell.rs`,
/// `sigmoid.rs`, `spline.rs`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum MembershipFn {
    /// `gaussmf [sigma c]`: μ(x) = exp(−(x − c)² / (2σ²)), σ > 0.
    Gaussian {
        /// Standard deviation σ (> 0), in the variable's unit.
        sigma: f64,
        /// Centre c.
        c: f64,
    },
    /// `gauss2mf [sigma1 c1 sigma2 c2]`: left Gaussian flank below c₁, right one above c₂.
    Gaussian2 {
        /// σ₁ (> 0) of the left flank.
        sigma1: f64,
        /// Centre c₁ of the left flank.
        c1: f64,
        /// σ₂ (> 0) of the right flank.
        sigma2: f64,
        /// Centre c₂ of the right flank.
        c2: f64,
    },
    /// `trimf [a b c]`: 0 at a, 1 at b, 0 at c (a ≤ b ≤ c, a < c); a = b or b = c gives a shoulder.
    Triangular {
        /// Left foot.
        a: f64,
        /// Peak.
        b: f64,
        /// Right foot.
        c: f64,
    },
    /// `trapmf [a b c d]`: rises on [a, b], 1 on [b, c], falls on [c, d] (a ≤ b ≤ c ≤ d, a < d).
    Trapezoidal {
        /// Left foot.
        a: f64,
        /// Left shoulder.
        b: f64,
        /// Right shoulder.
        c: f64,
        /// Right foot.
        d: f64,
    },
    /// `gbellmf [a b c]`: μ(x) = 1 / (1 + |(x − c)/a|^(2b)), a ≠ 0.
    Bell {
        /// Half width a (≠ 0): μ = ½ at c ± a.
        a: f64,
        /// Slope exponent b.
        b: f64,
        /// Centre c.
        c: f64,
    },
    /// `sigmf [a c]`: μ(x) = 1 / (1 + exp(−a (x − c))).
    Sigmoid {
        /// Slope a (sign gives the opening side).
        a: f64,
        /// Crossover c (μ = ½).
        c: f64,
    },
    /// `dsigmf [a1 c1 a2 c2]`: |sigmf(a₁, c₁) − sigmf(a₂, c₂)|.
    SigmoidDifference {
        /// Slope of the first sigmoid.
        a1: f64,
        /// Crossover of the first sigmoid.
        c1: f64,
        /// Slope of the second sigmoid.
        a2: f64,
        /// Crossover of the second sigmoid.
        c2: f64,
    },
    /// `psigmf [a1 c1 a2 c2]`: sigmf(a₁, c₁) · sigmf(a₂, c₂).
    SigmoidProduct {
        /// Slope of the first sigmoid.
        a1: f64,
        /// Crossover of the first sigmoid.
        c1: f64,
        /// Slope of the second sigmoid.
        a2: f64,
        /// Crossover of the second sigmoid.
        c2: f64,
    },
    /// `smf [a b]`: quadratic S-curve from 0 at a to 1 at b (a step at (a + b)/2 if a ≥ b).
    S {
        /// Foot.
        a: f64,
        /// Shoulder.
        b: f64,
    },
    /// `zmf [a b]`: quadratic Z-curve from 1 at a to 0 at b (a step at (a + b)/2 if a ≥ b).
    Z {
        /// Shoulder.
        a: f64,
        /// Foot.
        b: f64,
    },
    /// `pimf [a b c d]`: smf(a, b) · zmf(c, d).
    Pi {
        /// Left foot.
        a: f64,
        /// Left shoulder.
        b: f64,
        /// Right shoulder.
        c: f64,
        /// Right foot.
        d: f64,
    },
}

impl MembershipFn {
    /// Degree of membership of `x`, in [0, 1].
    pub fn eval(&self, x: f64) -> f64 {
        match *self {
            Self::Gaussian { sigma, c } => gaussian::gaussmf(x, sigma, c),
            Self::Gaussian2 {
                sigma1,
                c1,
                sigma2,
                c2,
            } => gaussian::gauss2mf(x, sigma1, c1, sigma2, c2),
            Self::Triangular { a, b, c } => linear::trimf(x, a, b, c),
            Self::Trapezoidal { a, b, c, d } => linear::trapmf(x, a, b, c, d),
            Self::Bell { a, b, c } => bell::gbellmf(x, a, b, c),
            Self::Sigmoid { a, c } => sigmoid::sigmf(x, a, c),
            Self::SigmoidDifference { a1, c1, a2, c2 } => sigmoid::dsigmf(x, a1, c1, a2, c2),
            Self::SigmoidProduct { a1, c1, a2, c2 } => sigmoid::psigmf(x, a1, c1, a2, c2),
            Self::S { a, b } => spline::smf(x, a, b),
            Self::Z { a, b } => spline::zmf(x, a, b),
            Self::Pi { a, b, c, d } => spline::pimf(x, a, b, c, d),
        }
    }

    /// Checks the parameters; `field` names the function in the error (e.g. `input 'E' MF 'NB'`).
    pub fn validate(&self, field: &str) -> Result<(), ControlError> {
        let (p, n) = self.params();
        for (i, v) in p[..n].iter().enumerate() {
            finite(&format!("{field} parameter {}", i + 1), *v)?;
        }
        let ordered = |ok: bool, allowed: &str| {
            if ok {
                Ok(())
            } else {
                Err(ControlError::invalid(
                    format!("{field} {}", self.matlab_name()),
                    format!("{:?}", &p[..n]),
                    allowed,
                    "reorder or widen the parameters",
                ))
            }
        };
        match *self {
            Self::Gaussian { sigma, .. } => ordered(sigma > 0.0, "sigma > 0"),
            Self::Gaussian2 { sigma1, sigma2, .. } => {
                ordered(sigma1 > 0.0 && sigma2 > 0.0, "sigma1 > 0 and sigma2 > 0")
            }
            Self::Triangular { a, b, c } => ordered(a <= b && b <= c && a < c, "a ≤ b ≤ c, a < c"),
            Self::Trapezoidal { a, b, c, d } => {
                ordered(a <= b && b <= c && c <= d && a < d, "a ≤ b ≤ c ≤ d, a < d")
            }
            Self::Bell { a, .. } => ordered(a != 0.0, "a ≠ 0"),
            _ => Ok(()),
        }
    }
}
