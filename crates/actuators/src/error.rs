//! Errors of the actuator layer.

/// An actuator parameter that cannot describe a working muscle or valve.
///
/// Every variant names the offending field, its value and unit, the allowed range and what to do
/// about it, so a configuration file can be fixed from the message alone.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActuatorError {
    /// A parameter is outside the range the model is valid for (or is not a finite number).
    #[error(
        "actuator parameter `{field}` = {value} {unit} is outside the allowed range {range}: {fix}"
    )]
    OutOfRange {
        /// Name of the field, as written in the parameter struct.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Unit of `value` and of `range`.
        unit: &'static str,
        /// The allowed range, in interval notation.
        range: String,
        /// How to fix the input.
        fix: &'static str,
    },
}

impl ActuatorError {
    /// Checks `lo < value <= hi` (or `lo <= value` when `closed_below`), rejecting non-finite values.
    pub(crate) fn check(
        field: &'static str,
        value: f64,
        unit: &'static str,
        (lo, hi): (f64, f64),
        closed_below: bool,
        fix: &'static str,
    ) -> Result<(), Self> {
        let above = if closed_below {
            value >= lo
        } else {
            value > lo
        };
        if value.is_finite() && above && value <= hi {
            return Ok(());
        }
        let open = if closed_below { '[' } else { '(' };
        Err(Self::OutOfRange {
            field,
            value,
            unit,
            range: format!("{open}{lo}, {hi}]"),
            fix,
        })
    }
}
