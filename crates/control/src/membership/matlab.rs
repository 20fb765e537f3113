//! A membership function in MATLAB's terms: its type name and parameter vector.

use super::MembershipFn;
use crate::error::ControlError;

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
