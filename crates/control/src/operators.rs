//! Fuzzy operators of a Mamdani system and their `.fis` names.

use crate::error::ControlError;
use serde::{Deserialize, Serialize};

/// Declares a `.fis`-named operator enum with `fis_name`, `from_fis_name` and `apply`.
macro_rules! fis_operator {
    ($(#[$doc:meta])* $name:ident, $key:literal, |$a:ident, $b:ident|,
     $($(#[$vdoc:meta])* $variant:ident = $fis:literal => $body:expr),+ $(,)?) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
        pub enum $name {
            $($(#[$vdoc])* $variant),+
        }

        impl $name {
            /// The name used in a `.fis` file.
            pub fn fis_name(self) -> &'static str {
                match self { $(Self::$variant => $fis),+ }
            }

            /// Parses the name used in a `.fis` file.
            pub fn from_fis_name(s: &str) -> Result<Self, ControlError> {
                match s {
                    $($fis => Ok(Self::$variant),)+
                    other => Err(ControlError::invalid(
                        $key,
                        other,
                        [$($fis),+].join(", "),
                        "choose a supported method",
                    )),
                }
            }

            /// Combines two degrees of membership.
            #[inline]
            pub fn apply(self, $a: f64, $b: f64) -> f64 {
                match self { $(Self::$variant => $body),+ }
            }
        }
    };
}

fis_operator!(
    /// Fuzzy AND (t-norm) between antecedents.
    AndMethod, "AndMethod", |a, b|,
    /// min(a, b) (the paper's "Mamdani min-max").
    Min = "min" => a.min(b),
    /// a · b.
    Prod = "prod" => a * b,
);

fis_operator!(
    /// Fuzzy OR (s-norm) between antecedents.
    OrMethod, "OrMethod", |a, b|,
    /// max(a, b).
    Max = "max" => a.max(b),
    /// Probabilistic OR, a + b − a b.
    ProbOr = "probor" => a + b - a * b,
);

fis_operator!(
    /// Implication: how a rule's firing strength w shapes its consequent set μ.
    ImpMethod, "ImpMethod", |a, b|,
    /// min(w, μ) (clipping, the paper's choice).
    Min = "min" => a.min(b),
    /// w · μ (scaling).
    Prod = "prod" => a * b,
);

fis_operator!(
    /// Aggregation of the implied sets of all rules for one output.
    AggMethod, "AggMethod", |a, b|,
    /// max (the paper's choice).
    Max = "max" => a.max(b),
    /// Plain sum (may exceed 1, as in MATLAB).
    Sum = "sum" => a + b,
    /// Probabilistic OR.
    ProbOr = "probor" => a + b - a * b,
);

/// How a rule combines its antecedents (`.fis` code 1 = AND, 2 = OR).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Connective {
    /// All antecedents (AND method).
    #[default]
    And,
    /// Any antecedent (OR method).
    Or,
}

impl Connective {
    /// The `.fis` code (1 or 2).
    pub fn fis_code(self) -> u8 {
        match self {
            Self::And => 1,
            Self::Or => 2,
        }
    }
}
