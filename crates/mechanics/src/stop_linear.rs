//! The linear bump stop: `τ = k p + c ṗ` from first contact (a stiff spring and damper).

use crate::real::Real;

/// A linear spring and damper acting from first contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearStop {
    /// Contact stiffness k [N·m/rad].
    pub stiffness: f64,
    /// Contact damping c [N·m·s/rad].
    pub damping: f64,
}

impl LinearStop {
    /// Torque magnitude `k p + c ṗ` and its elastic part `k p`.
    #[inline(always)]
    pub fn magnitude<T: Real>(&self, p: T, p_rate: T) -> (T, T) {
        let elastic = T::splat(self.stiffness) * p;
        (elastic + T::splat(self.damping) * p_rate, elastic)
    }

    /// `½ k p²` [J].
    pub fn potential(&self, p: f64) -> f64 {
        0.5 * self.stiffness * p * p
    }
}
