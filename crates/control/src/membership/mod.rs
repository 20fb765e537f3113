//! Membership functions (MATLAB's Mamdani set, one file per family) and linguistic variables.

mod bell;
mod gaussian;
mod linear;
mod sigmoid;
mod spline;
mod variable;

pub use variable::{Term, Variable};

use crate::error::{ControlError, finite};
use serde::{Deserialize, Serialize};

/// A membership function, with MATLAB's names and parameter order (formulas in the files named
/// after each family: `linear.rs`, `gaussian.rs`, `bell.rs`, `sigmoid.rs`, `spline.rs`).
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

/// Every supported MATLAB type name with its number of parameters.
pub const MATLAB_SHAPES: [(&str, usize); 11] = [
    ("trimf", 3),
    ("trapmf", 4),
    ("gaussmf", 2),
    ("gauss2mf", 4),
    ("gbellmf", 3),
    ("sigmf", 2),
    ("dsigmf", 4),
    ("psigmf", 4),
    ("smf", 2),
    ("zmf", 2),
    ("pimf", 4),
];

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

    /// MATLAB's name for this shape (`trimf`, `gbellmf`, …).
    pub fn matlab_name(&self) -> &'static str {
        match self {
            Self::Triangular { .. } => "trimf",
            Self::Trapezoidal { .. } => "trapmf",
            Self::Gaussian { .. } => "gaussmf",
            Self::Gaussian2 { .. } => "gauss2mf",
            Self::Bell { .. } => "gbellmf",
            Self::Sigmoid { .. } => "sigmf",
            Self::SigmoidDifference { .. } => "dsigmf",
            Self::SigmoidProduct { .. } => "psigmf",
            Self::S { .. } => "smf",
            Self::Z { .. } => "zmf",
            Self::Pi { .. } => "pimf",
        }
    }

    /// The parameters in MATLAB order; only the first `n` entries of the returned array are used.
    pub fn params(&self) -> ([f64; 4], usize) {
        match *self {
            Self::Gaussian { sigma: p, c: q }
            | Self::Sigmoid { a: p, c: q }
            | Self::S { a: p, b: q }
            | Self::Z { a: p, b: q } => ([p, q, 0.0, 0.0], 2),
            Self::Triangular { a, b, c } | Self::Bell { a, b, c } => ([a, b, c, 0.0], 3),
            Self::Trapezoidal { a, b, c, d } | Self::Pi { a, b, c, d } => ([a, b, c, d], 4),
            Self::Gaussian2 {
                sigma1: a,
                c1: b,
                sigma2: c,
                c2: d,
            }
            | Self::SigmoidDifference {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            }
            | Self::SigmoidProduct {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            } => ([a, b, c, d], 4),
        }
    }

    /// Builds a membership function from MATLAB's type name and parameter vector. Trailing zeros
    /// beyond the shape's parameter count are accepted and dropped: old MATLAB versions pad every
    /// parameter vector of a file to the same length (e.g. `'trimf',[-10 0 10 0]`).
    pub fn from_matlab(kind: &str, p: &[f64]) -> Result<Self, ControlError> {
        let names = || MATLAB_SHAPES.map(|(k, _)| k).join(", ");
        let Some(&(_, n)) = MATLAB_SHAPES.iter().find(|(k, _)| *k == kind) else {
            return Err(ControlError::invalid(
                "membership function type",
                kind,
                names(),
                "use one of MATLAB's Mamdani shapes",
            ));
        };
        if p.len() < n || p[n..].iter().any(|&x| x != 0.0) {
            return Err(ControlError::invalid(
                format!("{kind} parameter count"),
                format!("{} ({p:?})", p.len()),
                format!("{n} parameters (extra trailing zeros are ignored)"),
                format!("write {kind} with {n} numbers in brackets"),
            ));
        }
        let (a, b) = (p[0], p[1]);
        let c = p.get(2).copied().unwrap_or(0.0);
        let d = p.get(3).copied().unwrap_or(0.0);
        Ok(match kind {
            "trimf" => Self::Triangular { a, b, c },
            "trapmf" => Self::Trapezoidal { a, b, c, d },
            "gaussmf" => Self::Gaussian { sigma: a, c: b },
            "gauss2mf" => Self::Gaussian2 {
                sigma1: a,
                c1: b,
                sigma2: c,
                c2: d,
            },
            "gbellmf" => Self::Bell { a, b, c },
            "sigmf" => Self::Sigmoid { a, c: b },
            "dsigmf" => Self::SigmoidDifference {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            },
            "psigmf" => Self::SigmoidProduct {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            },
            "smf" => Self::S { a, b },
            "zmf" => Self::Z { a, b },
            _ => Self::Pi { a, b, c, d },
        })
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Every shape goes through MATLAB's name and parameter vector and back unchanged.
    #[test]
    fn every_shape_round_trips_through_its_matlab_form() {
        for (kind, n) in MATLAB_SHAPES {
            let p: Vec<f64> = (0..n).map(|i| 0.5 + i as f64).collect();
            let mf = MembershipFn::from_matlab(kind, &p).unwrap();
            assert_eq!(mf.matlab_name(), kind);
            let (q, m) = mf.params();
            assert_eq!(&q[..m], &p[..]);
            assert!(mf.validate(kind).is_ok(), "{kind}");
            for x in [-1e9, -1.0, 0.0, 0.7, 1.5, 2.5, 3.5, 1e9] {
                let mu = mf.eval(x);
                assert!((0.0..=1.0).contains(&mu), "{kind}({x}) = {mu}");
            }
            let mut padded = p.clone();
            padded.push(0.0);
            assert_eq!(MembershipFn::from_matlab(kind, &padded), Ok(mf));
            padded.push(1.0);
            assert!(MembershipFn::from_matlab(kind, &padded).is_err());
            assert!(MembershipFn::from_matlab(kind, &p[..n - 1]).is_err());
        }
        assert!(MembershipFn::from_matlab("foomf", &[1.0, 2.0]).is_err());
    }
}
