//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong when building a controller or reading a `.fis` file.
///
/// Each message names the offending field, the value found, what is allowed and how to fix it.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControlError {
    /// A parameter, variable, membership function or rule is outside what is allowed.
    #[error("{field} = {value} is invalid: allowed is {allowed}; fix: {fix}")]
    Invalid {
        /// Which field, e.g. `input 'E' MF 'NB' sigma` or `PidParams.sample_period`.
        field: String,
        /// The value found, as text.
        value: String,
        /// What is allowed.
        allowed: String,
        /// How to fix it.
        fix: String,
    },
    /// A `.fis` file could not be read.
    #[error("fis line {line}: expected {expected}, found `{found}`")]
    Fis {
        /// 1-based line number (0 when the problem is the file as a whole, e.g. a missing section).
        line: usize,
        /// What the reader expected there.
        expected: String,
        /// What it found (truncated to 60 characters).
        found: String,
    },
    /// A `.fis` line is well formed but its content is invalid (e.g. a membership function with
    /// unordered parameters, or a rule naming a missing membership function).
    #[error("fis line {line}: {source}")]
    FisContent {
        /// 1-based line number (0 when no single line is to blame).
        line: usize,
        /// What is wrong with it.
        source: Box<ControlError>,
    },
}

impl ControlError {
    /// Builds [`ControlError::Invalid`].
    pub fn invalid(
        field: impl Into<String>,
        value: impl ToString,
        allowed: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self::Invalid {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
            fix: fix.into(),
        }
    }

    /// Builds [`ControlError::FisContent`].
    pub fn fis_content(line: usize, source: ControlError) -> Self {
        Self::FisContent {
            line,
            source: Box::new(source),
        }
    }

    /// The `.fis` line number of a [`ControlError::Fis`] or [`ControlError::FisContent`].
    pub fn fis_line(&self) -> Option<usize> {
        match self {
            Self::Fis { line, .. } | Self::FisContent { line, .. } => Some(*line),
            Self::Invalid { .. } => None,
        }
    }

    /// Builds [`ControlError::Fis`], truncating `found` to 60 characters.
    pub fn fis(line: usize, expected: impl Into<String>, found: &str) -> Self {
        Self::Fis {
            line,
            expected: expected.into(),
            found: found.chars().take(60).collect(),
        }
    }
}

/// Checks that `value` is finite, returning an [`ControlError::Invalid`] naming `field` if not.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, ControlError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ControlError::invalid(
            field,
            value,
            "a finite number",
            "give a finite value",
        ))
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, ControlError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ControlError::invalid(
            field,
            value,
            "a finite number > 0",
            "give a positive value",
        ))
    }
}
