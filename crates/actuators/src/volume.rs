//! The inner volume of a braided muscle and the free air it holds.
//!
//! Chou & Hannaford (1996), *Measurement and modeling of McKibben pneumatic artificial
//! muscles*: with braid threads of fixed length `B` wound `n` times, a muscle of length
//! `l = B cos θ` has radius `r = B sin θ / (2π n)` and volume `V = π r² l`. Relative to the
//! relaxed state (`l0`, `r0`, `θ0`), at contraction `ε = (l0 − l)/l0`, `cos θ = (1 − ε) cos θ0`
//! and
//!
//! `V(ε) = π r0² l0 (1 − ε) (1 − (1 − ε)² cos² θ0) / sin² θ0`.

use crate::PamParams;

/// Standard atmospheric pressure [Pa]: the reference of gauge pressures and of free air.
pub const ATMOSPHERE: f64 = 101_325.0;

/// Inner volume of the muscle `p` at length `length_m` [m], in m³ (the geometric contraction,
/// not clamped).
pub fn volume(p: &PamParams, length_m: f64) -> f64 {
    volume_with(p, braid_sin_cos(p), length_m)
}

/// `(sin θ0, cos θ0)` of the muscle `p`'s braid angle, what [`volume`] and [`volume_rate`]
/// take: computed once by a caller that evaluates them at every right-hand side.
pub(crate) fn braid_sin_cos(p: &PamParams) -> (f64, f64) {
    p.muscle.braid_angle_deg.to_radians().sin_cos()
}

/// [`volume`] with the braid's `(sin θ0, cos θ0)` given ([`braid_sin_cos`]).
pub(crate) fn volume_with(p: &PamParams, (s, c): (f64, f64), length_m: f64) -> f64 {
    let stretch = length_m / p.nominal_length;
    std::f64::consts::PI
        * p.muscle.radius
        * p.muscle.radius
        * p.nominal_length
        * stretch
        * (1.0 - stretch * stretch * c * c)
        / (s * s)
}

/// `dV/dt` [m³/s] of the muscle `p` at length `length_m` [m] changing at `rate` [m/s]: the
/// derivative of [`volume`], `dV/dl = π r0² (1 − 3 (l/l0)² cos² θ0) / sin² θ0`.
pub fn volume_rate(p: &PamParams, length_m: f64, rate: f64) -> f64 {
    volume_rate_with(p, braid_sin_cos(p), length_m, rate)
}

/// [`volume_rate`] with the braid's `(sin θ0, cos θ0)` given ([`braid_sin_cos`]).
pub(crate) fn volume_rate_with(p: &PamParams, (s, c): (f64, f64), length_m: f64, rate: f64) -> f64 {
    let stretch = length_m / p.nominal_length;
    std::f64::consts::PI
        * p.muscle.radius
        * p.muscle.radius
        * (1.0 - 3.0 * stretch * stretch * c * c)
        / (s * s)
        * rate
}

/// The free-air volume the muscle holds at gauge pressure `gauge_pa` [Pa] and length
/// `length_m` [m], isothermal: `(p + p_atm) V / p_atm` [m³].
pub fn free_air(p: &PamParams, length_m: f64, gauge_pa: f64) -> f64 {
    (gauge_pa + ATMOSPHERE) * volume(p, length_m) / ATMOSPHERE
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relaxed_volume_is_the_tube_and_contraction_first_swells_it() {
        let p = PamParams::default();
        let tube = std::f64::consts::PI * p.muscle.radius * p.muscle.radius * p.nominal_length;
        assert!((volume(&p, p.nominal_length) / tube - 1.0).abs() < 1e-12);
        // dV/dε > 0 at ε = 0 while θ0 is below the magic angle 54.7°.
        assert!(volume(&p, 0.9 * p.nominal_length) > tube);
        assert!((free_air(&p, p.nominal_length, ATMOSPHERE) / tube - 2.0).abs() < 1e-12);
    }

    #[test]
    fn volume_rate_is_the_derivative_of_the_volume() {
        let p = PamParams::thigh();
        for stretch in [1.0, 0.9, 0.8] {
            let l = stretch * p.nominal_length;
            let h = 1e-7;
            let numeric = (volume(&p, l + h) - volume(&p, l - h)) / (2.0 * h);
            let analytic = volume_rate(&p, l, 1.0);
            assert!(
                (numeric - analytic).abs() < 1e-6 * analytic.abs(),
                "{numeric} {analytic}"
            );
            assert_eq!(volume_rate(&p, l, -0.5), -0.5 * analytic);
        }
    }
}
