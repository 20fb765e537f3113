//! Membership functions and linguistic variables (MATLAB `gaussmf`, `trimf`, `trapmf`).

use crate::error::{ControlError, finite};
use serde::{Deserialize, Serialize};

/// A membership function, with MATLAB's parameter conventions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum MembershipFn {
    /// `gaussmf [sigma c]`: μ(x) = exp(−(x − c)² / (2σ²)).
    Gaussian {
        /// Standard deviation σ (> 0), in the variable's unit.
        sigma: f64,
        /// Centre c.
        c: f64,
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
}

impl MembershipFn {
    /// Degree of membership of `x`, in [0, 1].
    pub fn eval(&self, x: f64) -> f64 {
        match *self {
            Self::Gaussian { sigma, c } => {
                let z = (x - c) / sigma;
                (-0.5 * z * z).exp()
            }
            Self::Triangular { a, b, c } => {
                if x == b {
                    1.0
                } else if x <= a || x >= c {
                    0.0
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Self::Trapezoidal { a, b, c, d } => {
                let rise = if x >= b {
                    1.0
                } else if x < a {
                    0.0
                } else {
                    (x - a) / (b - a)
                };
                let fall = if x <= c {
                    1.0
                } else if x > d {
                    0.0
                } else {
                    (d - x) / (d - c)
                };
                rise.min(fall)
            }
        }
    }

    /// MATLAB's name for this shape (`gaussmf`, `trimf`, `trapmf`).
    pub fn matlab_name(&self) -> &'static str {
        match self {
            Self::Gaussian { .. } => "gaussmf",
            Self::Triangular { .. } => "trimf",
            Self::Trapezoidal { .. } => "trapmf",
        }
    }

    /// The parameters in MATLAB order; only the first `n` entries of the returned array are used.
    pub fn params(&self) -> ([f64; 4], usize) {
        match *self {
            Self::Gaussian { sigma, c } => ([sigma, c, 0.0, 0.0], 2),
            Self::Triangular { a, b, c } => ([a, b, c, 0.0], 3),
            Self::Trapezoidal { a, b, c, d } => ([a, b, c, d], 4),
        }
    }

    /// Builds a membership function from MATLAB's type name and parameter vector.
    pub fn from_matlab(kind: &str, p: &[f64]) -> Result<Self, ControlError> {
        let want = |n: usize| -> Result<(), ControlError> {
            if p.len() == n {
                Ok(())
            } else {
                Err(ControlError::invalid(
                    format!("{kind} parameter count"),
                    p.len(),
                    format!("{n} parameters"),
                    format!("write {kind} with {n} numbers in brackets"),
                ))
            }
        };
        let mf = match kind {
            "gaussmf" => {
                want(2)?;
                Self::Gaussian {
                    sigma: p[0],
                    c: p[1],
                }
            }
            "trimf" => {
                want(3)?;
                Self::Triangular {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                }
            }
            "trapmf" => {
                want(4)?;
                Self::Trapezoidal {
                    a: p[0],
                    b: p[1],
                    c: p[2],
                    d: p[3],
                }
            }
            other => {
                return Err(ControlError::invalid(
                    "membership function type",
                    other,
                    "gaussmf, trimf or trapmf",
                    "use one of the supported shapes",
                ));
            }
        };
        Ok(mf)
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
            Self::Triangular { a, b, c } => ordered(a <= b && b <= c && a < c, "a ≤ b ≤ c, a < c"),
            Self::Trapezoidal { a, b, c, d } => {
                ordered(a <= b && b <= c && c <= d && a < d, "a ≤ b ≤ c ≤ d, a < d")
            }
        }
    }
}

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
