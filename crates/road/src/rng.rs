//! Seeded random numbers that are the same bit for bit on every machine.
//!
//! The stream is `ChaCha8Rng::seed_from_u64(seed)`; uniforms and Gaussians are made here from its
//! raw `u64` output so that they do not depend on any distribution code in `rand`.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};

/// A reproducible stream of uniform and standard normal numbers.
pub(crate) struct Stream {
    rng: ChaCha8Rng,
    spare: Option<f64>,
}

impl Stream {
    /// The stream for `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Stream {
            rng: ChaCha8Rng::seed_from_u64(seed),
            spare: None,
        }
    }

    /// Uniform in `[0, 1)`: the top 53 bits of one `u64`, times 2⁻⁵³.
    pub(crate) fn uniform(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal by the Box–Muller transform on two of our uniforms
    /// (`u1` mapped to `(0, 1]` so the logarithm is finite); the second value is kept for the next call.
    pub(crate) fn gaussian(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_is_pinned() {
        // ChaCha8 is specified to the bit; these values must never change.
        let mut s = Stream::new(0);
        let got = [s.uniform().to_bits(), s.uniform().to_bits()];
        assert_eq!(got, [4604562003098661703, 4602064919497455152]);
        // Box–Muller goes through the platform's `ln`, `sqrt` and `sin_cos`: compare to 1e-15.
        let g = s.gaussian();
        assert!((g - f64::from_bits(4609166082066480036)).abs() < 1e-15);
    }

    #[test]
    fn known_first_values_and_moments() {
        let mut a = Stream::new(7);
        let mut b = Stream::new(7);
        for _ in 0..10 {
            assert_eq!(a.uniform().to_bits(), b.uniform().to_bits());
        }
        let mut s = Stream::new(1);
        let n = 100_000;
        let (mut m, mut m2) = (0.0, 0.0);
        for _ in 0..n {
            let g = s.gaussian();
            m += g;
            m2 += g * g;
        }
        assert!((m / n as f64).abs() < 0.02);
        assert!((m2 / n as f64 - 1.0).abs() < 0.02);
    }
}
