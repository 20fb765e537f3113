//! The linear bump stop: `τ = k p + c ṗ` from first contact (a stiff spring and damper).

use crate::real::Real;

/// A linear spring and damper acting from first contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearStop<P = f64> {
    /// Contact stiffness k [N·m/rad].
    pub stiffness: P,
    /// Contact damping c [N·m·s/rad].
    pub damping: P,
}

impl<T: Real> LinearStop<T> {
    /// Torque magnitude `k p + c ṗ` and its elastic part `k p`.
    #[inline(always)]
    pub fn magnitude(&self, p: T, p_rate: T) -> (T, T) {
        let elastic = self.stiffness * p;
        (elastic + self.damping * p_rate, elastic)
    }
}

impl LinearStop {
    /// The law with each parameter (stiffness, damping) mapped by `f`.
    pub(crate) fn map_params<Q>(&self, f: &mut dyn FnMut(f64) -> Q) -> LinearStop<Q> {
        let stiffness = f(self.stiffness);
        let damping = f(self.damping);
        LinearStop { stiffness, damping }
    }

    /// `½ k p²` [J].
    pub fn potential(&self, p: f64) -> f64 {
        0.5 * self.stiffness * p * p
    }
}
