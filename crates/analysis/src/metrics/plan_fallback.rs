//! How often an optimising controller (`mpc`) could not use the plan it solved for: the
//! fraction of its samples whose command came from its fallback (the last solved plan,
//! shifted) because the solve failed or reached its iteration limit. Absent (NaN) for a
//! controller that solves nothing.

/// The metric's name.
pub const QP_FALLBACK_FRACTION: &str = "qp_fallback_fraction";

/// The fallback accumulator.
#[derive(Debug, Clone, Default)]
pub struct PlanFallback {
    samples: u64,
    fallbacks: u64,
}

impl PlanFallback {
    /// Takes one controller sample: `Some(true)` when its command was a fallback, `None` when
    /// the controller solves nothing.
    pub fn push(&mut self, fell_back: Option<bool>) {
        if let Some(f) = fell_back {
            self.samples += 1;
            self.fallbacks += u64::from(f);
        }
    }

    /// The metric, appended to `out`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let v = if self.samples == 0 {
            f64::NAN
        } else {
            self.fallbacks as f64 / self.samples as f64
        };
        out.push((QP_FALLBACK_FRACTION.into(), v));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fraction_counts_only_the_samples_that_solved_something() {
        let mut f = PlanFallback::default();
        let mut out = Vec::new();
        f.write(&mut out);
        assert!(out[0].1.is_nan());
        for s in [None, Some(false), Some(true), Some(false), Some(false)] {
            f.push(s);
        }
        out.clear();
        f.write(&mut out);
        assert_eq!(out[0], (QP_FALLBACK_FRACTION.to_string(), 0.25));
    }
}
