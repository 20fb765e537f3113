//! Summary statistics of a recorded channel.

use serde::{Deserialize, Serialize};

/// Minimum, maximum, mean and root-mean-square of a channel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ChannelStats {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Arithmetic mean.
    pub mean: f64,
    /// Root mean square `√(Σx²/N)`.
    pub rms: f64,
}

impl ChannelStats {
    /// Statistics of `x`; `None` when `x` is empty.
    pub fn of(x: &[f64]) -> Option<Self> {
        if x.is_empty() {
            return None;
        }
        let n = x.len() as f64;
        let (mut min, mut max, mut sum, mut sq) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
        for &v in x {
            min = min.min(v);
            max = max.max(v);
            sum += v;
            sq += v * v;
        }
        Some(Self {
            min,
            max,
            mean: sum / n,
            rms: (sq / n).sqrt(),
        })
    }
}

/// Root mean square of `x` (zero for an empty slice).
pub fn rms(x: &[f64]) -> f64 {
    ChannelStats::of(x).map_or(0.0, |s| s.rms)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_rms_is_amplitude_over_root_two() {
        let x: Vec<f64> = (0..1000)
            .map(|i| (2.0 * std::f64::consts::PI * i as f64 / 100.0).sin())
            .collect();
        let s = ChannelStats::of(&x).unwrap();
        assert!((s.rms - 1.0 / 2f64.sqrt()).abs() < 1e-12);
        assert!(s.mean.abs() < 1e-12);
        assert!((s.max - 1.0).abs() < 1e-3 && (s.min + 1.0).abs() < 1e-3);
        assert!(ChannelStats::of(&[]).is_none());
    }
}
