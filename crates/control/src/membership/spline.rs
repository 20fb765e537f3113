//! Quadratic-spline shapes: MATLAB `smf`, `zmf` and `pimf`.

/// `smf [a b]` (MATLAB documentation): 0 for x ≤ a; 2((x − a)/(b − a))² for a ≤ x ≤ (a + b)/2;
/// 1 − 2((x − b)/(b − a))² for (a + b)/2 ≤ x ≤ b; 1 for x ≥ b. With a ≥ b MATLAB makes it a step
/// from 0 to 1 at (a + b)/2 (1 from the midpoint on), and so does this.
pub(super) fn smf(x: f64, a: f64, b: f64) -> f64 {
    let mid = 0.5 * (a + b);
    if a >= b {
        return if x >= mid { 1.0 } else { 0.0 };
    }
    if x <= a {
        0.0
    } else if x <= mid {
        let t = (x - a) / (b - a);
        2.0 * t * t
    } else if x <= b {
        let t = (b - x) / (b - a);
        1.0 - 2.0 * t * t
    } else {
        1.0
    }
}

/// `zmf [a b]` (MATLAB documentation): the mirror image of [`smf`], 1 for x ≤ a, falling to 0
/// at b: μ_z(x; a, b) = 1 − μ_s(x; a, b) for a < b. With a ≥ b it is a step from 1 to 0 at
/// (a + b)/2 (1 up to and including the midpoint).
pub(super) fn zmf(x: f64, a: f64, b: f64) -> f64 {
    let mid = 0.5 * (a + b);
    if a >= b {
        return if x <= mid { 1.0 } else { 0.0 };
    }
    if x <= a {
        1.0
    } else if x <= mid {
        let t = (x - a) / (b - a);
        1.0 - 2.0 * t * t
    } else if x <= b {
        let t = (b - x) / (b - a);
        2.0 * t * t
    } else {
        0.0
    }
}

/// `pimf [a b c d]` (MATLAB documentation): μ(x) = smf(x; a, b) · zmf(x; c, d); feet at a and d,
/// shoulders at b and c.
pub(super) fn pimf(x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
    smf(x, a, b) * zmf(x, c, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_values() {
        // smf [2 8]: 2 (1/6)² at 3, ½ at the midpoint 5, 1 − 2 (1/6)² at 7.
        assert_eq!(smf(2.0, 2.0, 8.0), 0.0);
        assert!((smf(3.0, 2.0, 8.0) - 2.0 / 36.0).abs() < 1e-15);
        assert_eq!(smf(5.0, 2.0, 8.0), 0.5);
        assert!((smf(7.0, 2.0, 8.0) - (1.0 - 2.0 / 36.0)).abs() < 1e-15);
        assert_eq!(smf(9.0, 2.0, 8.0), 1.0);
        assert_eq!(smf(4.9, 6.0, 4.0), 0.0);
        assert_eq!(smf(5.0, 6.0, 4.0), 1.0);
        assert_eq!(zmf(2.0, 2.0, 8.0), 1.0);
        assert!((zmf(3.0, 2.0, 8.0) - (1.0 - 2.0 / 36.0)).abs() < 1e-15);
        assert_eq!(zmf(5.0, 2.0, 8.0), 0.5);
        assert!((zmf(7.0, 2.0, 8.0) - 2.0 / 36.0).abs() < 1e-15);
        assert_eq!(zmf(8.0, 2.0, 8.0), 0.0);
        assert_eq!(zmf(5.0, 6.0, 4.0), 1.0);
        assert_eq!(zmf(5.1, 6.0, 4.0), 0.0);
        // pimf [1 4 6 9]: 1 on the shoulders, ½ at each flank's midpoint.
        assert_eq!(pimf(5.0, 1.0, 4.0, 6.0, 9.0), 1.0);
        assert_eq!(pimf(2.5, 1.0, 4.0, 6.0, 9.0), 0.5);
        assert_eq!(pimf(7.5, 1.0, 4.0, 6.0, 9.0), 0.5);
        assert_eq!(pimf(0.0, 1.0, 4.0, 6.0, 9.0), 0.0);
    }
}
