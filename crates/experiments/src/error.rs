//! What can go wrong in an experiment: its configuration or input, its model, its runs, and
//! writing or drawing its results.

use kangaroo_mechanics::MechError;
use kangaroo_sim::{ModelError, RunError};

/// An experiment's error, naming the case and how to fix the input where it can.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A configuration field is out of range.
    #[error(
        "reproduce configuration `{field}` = {value}: {}",
        kangaroo_sim::expected(allowed)
    )]
    Config {
        /// The field.
        field: String,
        /// Its value.
        value: String,
        /// What is accepted.
        allowed: String,
    },
    /// A command-line input is out of range.
    #[error("{flag} `{value}`: {}", kangaroo_sim::expected(allowed))]
    Input {
        /// The flag.
        flag: String,
        /// Its value.
        value: String,
        /// What is accepted.
        allowed: String,
    },
    /// The model could not be built.
    #[error("model: {0}")]
    Model(#[from] ModelError),
    /// The linearisation or the baseline could not be built.
    #[error("{what}: {source}")]
    Mechanics {
        /// What was being built.
        what: String,
        /// Why it failed.
        source: MechError,
    },
    /// A simulation failed.
    #[error("case `{case}`: {source}")]
    Run {
        /// The case.
        case: String,
        /// Why it failed.
        source: RunError,
    },
    /// The baseline's matching of the leg's first mode did not converge.
    #[error("baseline tuning: {0}")]
    Baseline(String),
    /// A reference data file could not be read.
    #[error("reference data {file} line {line}: {message}")]
    Reference {
        /// The file.
        file: String,
        /// The line (1-based).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A road could not be built.
    #[error("road: {0}")]
    Road(#[from] kangaroo_road::RoadError),
    /// Writing an output failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// The caller set the batch's [`kangaroo_study::Cancel`] token.
    #[error("interrupted: the batch was asked to stop before all its runs were done")]
    Interrupted,
    /// Drawing a plot failed.
    #[error("plot {name}: {message}")]
    Plot {
        /// The figure.
        name: String,
        /// Why.
        message: String,
    },
}

impl ExperimentError {
    /// A thread count `value` the system cannot start, for the reason `why`.
    pub(crate) fn threads(value: impl ToString, why: impl std::fmt::Display) -> Self {
        ExperimentError::Config {
            field: "threads".into(),
            value: value.to_string(),
            allowed: format!("a thread count the system can start ({why})"),
        }
    }

    /// `true` for errors caused by the user's input (exit code 2 on the command line): a
    /// configuration or flag out of range, a model or road that cannot be built as given;
    /// `false` for a run, a build or a file that failed (exit code 1), and for the project's
    /// own reference data (`data/paper/`), which no input of the user's can mend.
    pub fn is_input(&self) -> bool {
        match self {
            ExperimentError::Config { .. }
            | ExperimentError::Input { .. }
            | ExperimentError::Model(_)
            | ExperimentError::Road(_) => true,
            ExperimentError::Mechanics { .. }
            | ExperimentError::Run { .. }
            | ExperimentError::Baseline(_)
            | ExperimentError::Reference { .. }
            | ExperimentError::Io { .. }
            | ExperimentError::Interrupted
            | ExperimentError::Plot { .. } => false,
        }
    }

    /// `Ok` when the configuration field `field` holds a finite `v > 0`; otherwise the
    /// [`ExperimentError::Config`] that says so.
    pub fn require_positive(field: &str, v: f64) -> Result<(), ExperimentError> {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(ExperimentError::Config {
                field: field.into(),
                value: v.to_string(),
                allowed: "a finite number > 0".into(),
            })
        }
    }
}
