//! Sigmoidal shapes: MATLAB `sigmf`, `dsigmf` and `psigmf`.

/// `sigmf [a c]` (MATLAB documentation): μ(x) = 1 / (1 + exp(−a (x − c))); a > 0 opens to the
/// right, a < 0 to the left.
pub(super) fn sigmf(x: f64, a: f64, c: f64) -> f64 {
    1.0 / (1.0 + (-a * (x - c)).exp())
}

/// `dsigmf [a₁ c₁ a₂ c₂]` (MATLAB documentation): μ(x) = |f₁(x) − f₂(x)| with
/// f_k = 1/(1 + exp(−a_k (x − c_k))); the absolute value is MATLAB's implementation and keeps μ
/// in [0, 1].
pub(super) fn dsigmf(x: f64, a1: f64, c1: f64, a2: f64, c2: f64) -> f64 {
    (sigmf(x, a1, c1) - sigmf(x, a2, c2)).abs()
}

/// `psigmf [a₁ c₁ a₂ c₂]` (MATLAB documentation): μ(x) = f₁(x) · f₂(x), the sigmoids as for
/// [`dsigmf`].
pub(super) fn psigmf(x: f64, a1: f64, c1: f64, a2: f64, c2: f64) -> f64 {
    sigmf(x, a1, c1) * sigmf(x, a2, c2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_values() {
        assert_eq!(sigmf(4.0, 2.0, 4.0), 0.5);
        // a (x − c) = ln 3: 1/(1 + 1/3) = 3/4.
        let x = 4.0 + 3f64.ln() / 2.0;
        assert!((sigmf(x, 2.0, 4.0) - 0.75).abs() < 1e-15);
        assert!((sigmf(x, -2.0, 4.0) - 0.25).abs() < 1e-15);
        // dsigmf [5 2 5 7] at the first crossover: ½ − 1/(1 + e^25).
        let d = 0.5 - 1.0 / (1.0 + 25f64.exp());
        assert!((dsigmf(2.0, 5.0, 2.0, 5.0, 7.0) - d).abs() < 1e-15);
        // Reversed order still in [0, 1].
        assert!((dsigmf(2.0, 5.0, 7.0, 5.0, 2.0) - d).abs() < 1e-15);
        // psigmf [2 3 −5 8] at 3: ½ · 1/(1 + e^(−25)).
        let p = 0.5 / (1.0 + (-25f64).exp());
        assert!((psigmf(3.0, 2.0, 3.0, -5.0, 8.0) - p).abs() < 1e-15);
    }
}
