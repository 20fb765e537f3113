//! Errors of the mechanics layer.

/// What can go wrong building or evaluating a multibody system.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MechError {
    /// The system description is inconsistent.
    #[error("invalid multibody system: {0}")]
    Invalid(String),
    /// A model parameter is outside its allowed range.
    #[error("`{key}` = {value} is out of range: {allowed}")]
    Parameter {
        /// Dotted key of the parameter.
        key: String,
        /// The rejected value.
        value: f64,
        /// What is allowed, with the unit.
        allowed: String,
    },
    /// The loop-closure equations could not be solved: the linkage cannot reach the posture
    /// (e.g. a rod pulled straight or through a singular configuration).
    #[error("loop closure failed: residual {residual:.3e} m after {iterations} Newton iterations")]
    LoopClosure {
        /// Remaining constraint violation [m].
        residual: f64,
        /// Iterations spent.
        iterations: usize,
    },
    /// The mass matrix (or the loop-closure Jacobian) is singular at the current posture.
    #[error("singular {what} matrix at the current posture")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
}
