//! Piecewise-linear shapes: MATLAB `trimf` and `trapmf`.

/// `trimf [a b c]` (MATLAB Fuzzy Logic Toolbox documentation):
/// μ(x) = max(min((x − a)/(b − a), (c − x)/(c − b)), 0), with μ(b) = 1; a = b or b = c gives a
/// shoulder.
pub(super) fn trimf(x: f64, a: f64, b: f64, c: f64) -> f64 {
    if x == b {
        1.0
    } else if x <= a || x >= c {
        0.0
    } else if x < b {
        (x - a) / (b - a)
    } else {
        (c - x) / (c - b)
    }
}

/// `trapmf [a b c d]` (MATLAB documentation):
/// μ(x) = max(min((x − a)/(b − a), 1, (d − x)/(d − c)), 0); rises on [a, b], 1 on [b, c], falls on
/// [c, d].
pub(super) fn trapmf(x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
    let rise = if x >= b {
        1.0
    } else if x < a {
        0.0
    } else {
        (x - a) / (b - a)
    };
    let fall = if x <= c {
        1.0
    } else if x > d {
        0.0
    } else {
        (d - x) / (d - c)
    };
    rise.min(fall)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_values() {
        assert_eq!(trimf(5.0, 0.0, 5.0, 10.0), 1.0);
        assert_eq!(trimf(2.5, 0.0, 5.0, 10.0), 0.5);
        assert_eq!(trimf(8.0, 0.0, 5.0, 10.0), 0.4);
        assert_eq!(trimf(-1.0, 0.0, 5.0, 10.0), 0.0);
        assert_eq!(trimf(0.0, 0.0, 0.0, 4.0), 1.0);
        assert_eq!(trapmf(2.0, 0.0, 4.0, 6.0, 8.0), 0.5);
        assert_eq!(trapmf(5.0, 0.0, 4.0, 6.0, 8.0), 1.0);
        assert_eq!(trapmf(7.5, 0.0, 4.0, 6.0, 8.0), 0.25);
        assert_eq!(trapmf(9.0, 0.0, 4.0, 6.0, 8.0), 0.0);
    }
}
