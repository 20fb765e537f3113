//! The paper's fuzzy controller (section 4.2, Eqs. 10–13, Table 2).

use crate::error::ControlError;
use crate::fis::to_fis;
use crate::fuzzy::{FuzzyController, FuzzyScaling};
use crate::mamdani::Mamdani;
use crate::membership::{MembershipFn, Term, Variable};
use crate::paper_table::{Linguistic, TABLE2};
use crate::rule::Rule;
use crate::spec::{DEFAULT_RESOLUTION, MamdaniSpec};
use crate::{Commands, Controller, Sensors};
use serde::{Deserialize, Serialize};
use std::ops::{Deref, DerefMut};

/// Standard deviation of the input Gaussians on the quantised universe: neighbouring sets, one
/// unit apart, cross at μ = 0.5, i.e. σ = 0.5 / √(2 ln 2) ≈ 0.4247 (Fig. 6 is not reproduced in
/// the paper's text, so the sets are evenly spaced).
pub fn paper_input_sigma() -> f64 {
    0.5 / (2.0 * std::f64::consts::LN_2).sqrt()
}

/// Parameters of [`PaperFuzzy`]; `Default` is the paper's controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PaperFuzzyParams {
    /// Scaling factors (Eq. 12) and EC processing.
    #[serde(flatten)]
    pub scaling: FuzzyScaling,
    /// Points across each output universe for the centroid (default 101, as MATLAB).
    pub resolution: usize,
}

impl Default for PaperFuzzyParams {
    fn default() -> Self {
        Self {
            scaling: FuzzyScaling::default(),
            resolution: DEFAULT_RESOLUTION,
        }
    }
}

/// The paper's fuzzy system on the quantised universes {−3 … 3} (Eq. 10):
///
/// - inputs `E`, `EC`: seven Gaussian sets NB … PB (Eq. 11) centred at −3 … 3, σ from
///   [`paper_input_sigma`];
/// - outputs `F_p1`, `F_p2`, `F_p3` (foot, calf, thigh): seven triangles with peaks at −3 … 3 and
///   feet at the neighbouring peaks, NB and PB being shoulders at the ends of the universe;
/// - 49 rules, one per (E, EC) cell of [`TABLE2`], each with three consequents;
/// - Mamdani min–max with centroid defuzzification (Eq. 13).
pub fn paper_spec(resolution: usize) -> Result<MamdaniSpec, ControlError> {
    let sigma = paper_input_sigma();
    let terms = |gauss: bool| -> Vec<Term> {
        Linguistic::ALL
            .iter()
            .map(|l| {
                let c = l.level();
                let mf = if gauss {
                    MembershipFn::Gaussian { sigma, c }
                } else {
                    MembershipFn::Triangular {
                        a: (c - 1.0).max(-3.0),
                        b: c,
                        c: (c + 1.0).min(3.0),
                    }
                };
                Term {
                    name: l.label().into(),
                    mf,
                }
            })
            .collect()
    };
    let var = |name: &str, gauss| Variable {
        name: name.into(),
        range: [-3.0, 3.0],
        terms: terms(gauss),
    };
    let mut spec = MamdaniSpec::new("kangaroo_paper_fuzzy");
    spec.inputs = vec![var("E", true), var("EC", true)];
    spec.outputs = vec![var("F_p1", false), var("F_p2", false), var("F_p3", false)];
    spec.resolution = resolution;
    for (ie, group) in TABLE2.iter().enumerate() {
        for iec in 0..7 {
            let cons = group.map(|row| row[iec].fis_index());
            spec.rules
                .push(Rule::and(&[ie as i32 + 1, iec as i32 + 1], &cons));
        }
    }
    spec.validate()?;
    Ok(spec)
}

/// The paper's fuzzy system as MATLAB `.fis` text.
pub fn paper_fis() -> String {
    // The default resolution is valid, so the spec always builds.
    paper_spec(DEFAULT_RESOLUTION)
        .map(|s| to_fis(&s))
        .unwrap_or_default()
}

/// The paper's fuzzy controller: [`FuzzyController`] on [`paper_spec`] with the scaling factors
/// of Eq. 12. Dereferences to the [`FuzzyController`] for surfaces and stateless evaluation.
#[derive(Debug, Clone)]
pub struct PaperFuzzy {
    inner: FuzzyController,
}

impl PaperFuzzy {
    /// Builds the controller; errors name the offending parameter.
    pub fn new(params: PaperFuzzyParams) -> Result<Self, ControlError> {
        let engine = Mamdani::new(paper_spec(params.resolution)?)?;
        Ok(Self {
            inner: FuzzyController::new(engine, params.scaling)?,
        })
    }

    /// This controller's fuzzy system as `.fis` text.
    pub fn fis_text(&self) -> String {
        to_fis(self.inner.engine().spec())
    }
}

impl Deref for PaperFuzzy {
    type Target = FuzzyController;
    fn deref(&self) -> &FuzzyController {
        &self.inner
    }
}

impl DerefMut for PaperFuzzy {
    fn deref_mut(&mut self) -> &mut FuzzyController {
        &mut self.inner
    }
}

impl Controller for PaperFuzzy {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        self.inner.update(sensors)
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
    fn sample_period(&self) -> Option<f64> {
        self.inner.sample_period()
    }
}
