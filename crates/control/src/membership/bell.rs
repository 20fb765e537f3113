//! The generalised bell: MATLAB `gbellmf`.

/// `gbellmf [a b c]` (MATLAB documentation): μ(x) = 1 / (1 + |(x − c)/a|^(2b)).
///
/// At x = c this is 1 for b > 0, ½ for b = 0 and 0 for b < 0, as MATLAB's implementation gives.
pub(super) fn gbellmf(x: f64, a: f64, b: f64, c: f64) -> f64 {
    let t = (x - c) / a;
    1.0 / (1.0 + (t * t).powf(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_values() {
        // Centre 1, crossover ½ at c ± a whatever the slope b.
        assert_eq!(gbellmf(5.0, 2.0, 4.0, 5.0), 1.0);
        assert_eq!(gbellmf(7.0, 2.0, 4.0, 5.0), 0.5);
        assert_eq!(gbellmf(3.0, 2.0, 1.0, 5.0), 0.5);
        // |(x − c)/a| = 2, b = 1: 1/(1 + 4).
        assert_eq!(gbellmf(9.0, 2.0, 1.0, 5.0), 0.2);
        // A negative a has the same shape.
        assert_eq!(gbellmf(9.0, -2.0, 1.0, 5.0), 0.2);
        assert_eq!(gbellmf(5.0, 2.0, 0.0, 5.0), 0.5);
        assert_eq!(gbellmf(5.0, 2.0, -1.0, 5.0), 0.0);
    }
}
