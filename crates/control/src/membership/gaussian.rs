//! Gaussian shapes: MATLAB `gaussmf` and `gauss2mf`.

/// `gaussmf [σ c]` (MATLAB documentation): μ(x) = exp(−(x − c)² / (2σ²)).
pub(super) fn gaussmf(x: f64, sigma: f64, c: f64) -> f64 {
    let z = (x - c) / sigma;
    (-0.5 * z * z).exp()
}

/// `gauss2mf [σ₁ c₁ σ₂ c₂]` (MATLAB documentation): μ(x) = f₁(x) · f₂(x) with
/// f₁ = exp(−(x − c₁)²/(2σ₁²)) for x < c₁ and 1 otherwise (the left flank), and
/// f₂ = exp(−(x − c₂)²/(2σ₂²)) for x > c₂ and 1 otherwise (the right flank). With c₁ ≤ c₂ the
/// plateau [c₁, c₂] is 1; with c₁ > c₂ the maximum is below 1.
pub(super) fn gauss2mf(x: f64, sigma1: f64, c1: f64, sigma2: f64, c2: f64) -> f64 {
    let left = if x < c1 { gaussmf(x, sigma1, c1) } else { 1.0 };
    let right = if x > c2 { gaussmf(x, sigma2, c2) } else { 1.0 };
    left * right
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_values() {
        assert_eq!(gaussmf(5.0, 1.5, 5.0), 1.0);
        // One σ away: e^(−1/2).
        assert!((gaussmf(6.5, 1.5, 5.0) - (-0.5f64).exp()).abs() < 1e-15);
        // gauss2mf [1 3 2 6]: plateau on [3, 6], σ = 1 on the left, 2 on the right.
        assert_eq!(gauss2mf(4.5, 1.0, 3.0, 2.0, 6.0), 1.0);
        assert!((gauss2mf(2.0, 1.0, 3.0, 2.0, 6.0) - (-0.5f64).exp()).abs() < 1e-15);
        assert!((gauss2mf(10.0, 1.0, 3.0, 2.0, 6.0) - (-2.0f64).exp()).abs() < 1e-15);
        // c₁ > c₂: both flanks act at the midpoint, exp(−1/2)·exp(−1/8) for [1 5 2 4] at 4.5.
        let both = (-0.5f64 * 0.25 - 0.5 * 0.0625).exp();
        assert!((gauss2mf(4.5, 1.0, 5.0, 2.0, 4.0) - both).abs() < 1e-15);
    }
}
