//! The frequency-weighted part of a regulator whose cost is on a filtered output, such as the
//! ISO 2631-1 `Wk`-weighted body acceleration: the weighting filter's states `x_w`, run on the
//! measured body acceleration, fed back with their own gain, `u_w = −K_w x_w`.
//!
//! The regulator is designed on the plant augmented with the filter (Anderson and Moore 1990,
//! §6.2, frequency-shaped cost functionals), so its gain has a part for the plant's states and
//! one for the filter's; this type is the second. The filter's continuous states are advanced
//! over each sample by their exact discretisation `x_w ← Φ x_w + Γ ā`, the input `ā` the mean
//! of the acceleration at the two ends of the sample (the trapezoidal rule for the input).

use crate::{Commands, ControlError};

/// Most states of a weighting filter (four second-order sections).
pub const MAX_WEIGHTING_STATE: usize = 8;

/// The weighting filter's states and their gain.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFeedback {
    phi: [[f64; MAX_WEIGHTING_STATE]; MAX_WEIGHTING_STATE],
    gamma: [f64; MAX_WEIGHTING_STATE],
    gain: [[f64; MAX_WEIGHTING_STATE]; 3],
    n: usize,
    x: [f64; MAX_WEIGHTING_STATE],
    last_acc: f64,
}

impl WeightingFeedback {
    /// From the filter's discretisation `Φ` (n × n), `Γ` (n) over one sample and the gain
    /// `K_w` (3 rows of n); the error names what does not fit.
    pub fn new(phi: &[Vec<f64>], gamma: &[f64], gain: &[Vec<f64>]) -> Result<Self, ControlError> {
        let n = gamma.len();
        if n > MAX_WEIGHTING_STATE
            || phi.len() != n
            || phi.iter().any(|r| r.len() != n)
            || gain.len() != 3
            || gain.iter().any(|r| r.len() != n)
        {
            return Err(ControlError::invalid(
                "WeightingFeedback",
                format!(
                    "{} × {:?} filter, {} gain rows",
                    phi.len(),
                    phi.first().map(Vec::len),
                    gain.len()
                ),
                format!(
                    "a square filter of at most {MAX_WEIGHTING_STATE} states and 3 gain rows of as many"
                ),
                "build the gain and the filter from the same augmented design",
            ));
        }
        if let Some(v) = phi
            .iter()
            .flatten()
            .chain(gamma)
            .chain(gain.iter().flatten())
            .find(|v| !v.is_finite())
        {
            return Err(ControlError::invalid(
                "WeightingFeedback",
                v,
                "finite filter and gains",
                "check the weights the gain was computed from",
            ));
        }
        let mut w = Self {
            phi: [[0.0; MAX_WEIGHTING_STATE]; MAX_WEIGHTING_STATE],
            gamma: [0.0; MAX_WEIGHTING_STATE],
            gain: [[0.0; MAX_WEIGHTING_STATE]; 3],
            n,
            x: [0.0; MAX_WEIGHTING_STATE],
            last_acc: 0.0,
        };
        for (row, src) in w.phi.iter_mut().zip(phi) {
            row[..n].copy_from_slice(src);
        }
        w.gamma[..n].copy_from_slice(gamma);
        for (row, src) in w.gain.iter_mut().zip(gain) {
            row[..n].copy_from_slice(src);
        }
        Ok(w)
    }

    /// Advances the filter to this sample, whose measured body acceleration is `acc` [m/s²],
    /// and returns `−K_w x_w`.
    pub fn commands(&mut self, acc: f64) -> Commands {
        self.advance(acc);
        let n = self.n;
        self.gain
            .map(|row| -(0..n).map(|j| row[j] * self.x[j]).sum::<f64>())
    }

    /// Advances the filter to this sample, whose measured body acceleration is `acc` [m/s²],
    /// and returns its states `x_w`.
    pub fn advance(&mut self, acc: f64) -> &[f64] {
        let n = self.n;
        let input = 0.5 * (self.last_acc + acc);
        let mut next = [0.0; MAX_WEIGHTING_STATE];
        for (i, x) in next.iter_mut().enumerate().take(n) {
            *x = (0..n).map(|j| self.phi[i][j] * self.x[j]).sum::<f64>() + self.gamma[i] * input;
        }
        self.x = next;
        self.last_acc = acc;
        &self.x[..n]
    }

    /// Back to rest (the leg at its static balance, no acceleration).
    pub fn reset(&mut self) {
        self.x = [0.0; MAX_WEIGHTING_STATE];
        self.last_acc = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_first_order_filter_integrates_the_mean_acceleration() {
        // x' = −x + a over one sample: Φ = e^−h, Γ = 1 − e^−h; gain 2 on the foot.
        let h: f64 = 0.1;
        let mut w = WeightingFeedback::new(
            &[vec![(-h).exp()]],
            &[1.0 - (-h).exp()],
            &[vec![2.0], vec![0.0], vec![0.0]],
        )
        .unwrap();
        let u = w.commands(1.0);
        let x1 = (1.0 - (-h).exp()) * 0.5;
        assert!((u[0] + 2.0 * x1).abs() < 1e-15, "{u:?}");
        let u = w.commands(1.0);
        let x2 = (-h).exp() * x1 + (1.0 - (-h).exp());
        assert!((u[0] + 2.0 * x2).abs() < 1e-15, "{u:?}");
        assert_eq!(u[1], 0.0);
        w.reset();
        assert_eq!(w.commands(0.0), [0.0; 3]);
    }

    #[test]
    fn a_filter_that_does_not_fit_its_gain_is_refused() {
        let e = WeightingFeedback::new(
            &[vec![1.0]],
            &[1.0],
            &[vec![1.0, 2.0], vec![0.0], vec![0.0]],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("WeightingFeedback"), "{e}");
        let e = WeightingFeedback::new(
            &[vec![f64::NAN]],
            &[1.0],
            &[vec![1.0], vec![0.0], vec![0.0]],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("finite"), "{e}");
    }
}
