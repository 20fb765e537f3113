//! A road tabulated on a uniform time grid and interpolated by quintic Hermite polynomials,
//! for roads that are expensive to evaluate (a 200-harmonic ISO 8608 road costs 200 `sin_cos`
//! per sample, several per integrator step).
//!
//! Each cell `[t_k, t_k + h]` carries the quintic that matches `z`, `ż` and `z̈` of the
//! underlying road at both ends, so the interpolant is C² and exact at the nodes; its error is
//! `O(h⁶ z⁽⁶⁾)` in displacement and `O(h⁴ z⁽⁶⁾)` in acceleration (de Boor, *A Practical Guide to
//! Splines*, ch. 2). Outside the tabulated span the underlying road is evaluated directly.

use crate::{Road, RoadError, RoadSample};

/// A road tabulated over `[0, duration]` with step `h`.
pub struct Tabulated<R> {
    road: R,
    step: f64,
    end: f64,
    /// Six coefficients per cell, of `p(s) = Σ cₖ sᵏ` with `s = (t − t_k)/h`.
    coef: Vec<[f64; 6]>,
}

impl<R: Road> Tabulated<R> {
    /// Tabulates `road` over `[0, duration]` [s] with step `step` [s].
    pub fn new(road: R, duration: f64, step: f64) -> Result<Self, RoadError> {
        let cells = Self::cells(duration, step)?;
        let samples: Vec<RoadSample> = (0..=cells).map(|k| road.sample(k as f64 * step)).collect();
        Self::from_grid(road, step, &samples)
    }

    /// A table from `samples` of `road` at `t_k = k · step` (at least two), e.g. computed by a
    /// faster recurrence than [`Road::sample`].
    pub fn from_grid(road: R, step: f64, samples: &[RoadSample]) -> Result<Self, RoadError> {
        if samples.len() < 2 {
            return Err(RoadError::bad_value(
                "samples",
                samples.len(),
                "at least 2",
                "-",
            ));
        }
        for (i, s) in samples.iter().enumerate() {
            RoadError::check_finite(i as f64 * step, s)?;
        }
        let coef = samples
            .windows(2)
            .map(|w| quintic(w[0], w[1], step))
            .collect::<Vec<_>>();
        Ok(Self {
            road,
            step,
            end: coef.len() as f64 * step,
            coef,
        })
    }

    /// Number of cells covering `[0, duration]`, with the arguments checked.
    pub fn cells(duration: f64, step: f64) -> Result<usize, RoadError> {
        if !(step > 0.0 && step.is_finite()) {
            return Err(RoadError::bad_value("table_step", step, "> 0", "s"));
        }
        if !(duration > 0.0 && duration.is_finite() && duration / step <= 1.0e8) {
            return Err(RoadError::bad_value(
                "duration",
                duration,
                "> 0 and at most 1e8 table steps",
                "s",
            ));
        }
        Ok(((duration / step).ceil() as usize).max(1))
    }
}

/// Coefficients of the quintic on one cell matching value, slope and curvature at both ends.
fn quintic(a: RoadSample, b: RoadSample, h: f64) -> [f64; 6] {
    let (c0, c1, c2) = (a.z, h * a.vz, 0.5 * h * h * a.az);
    let big_a = b.z - (c0 + c1 + c2);
    let big_b = h * b.vz - (c1 + 2.0 * c2);
    let big_c = h * h * b.az - 2.0 * c2;
    [
        c0,
        c1,
        c2,
        10.0 * big_a - 4.0 * big_b + 0.5 * big_c,
        -15.0 * big_a + 7.0 * big_b - big_c,
        6.0 * big_a - 3.0 * big_b + 0.5 * big_c,
    ]
}

impl<R: Road> Road for Tabulated<R> {
    fn data_spacing(&self) -> Option<f64> {
        self.road.data_spacing()
    }
    fn sample(&self, t: f64) -> RoadSample {
        if !(t >= 0.0 && t < self.end) {
            return self.road.sample(t);
        }
        let x = t / self.step;
        let k = (x as usize).min(self.coef.len() - 1);
        let s = x - k as f64;
        let c = &self.coef[k];
        let h = self.step;
        let z = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
        let dz = c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
        let ddz = 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
        RoadSample {
            z,
            vz: dz / h,
            az: ddz / (h * h),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RoadSpec;

    #[test]
    fn matches_the_road_at_nodes_and_between_them() {
        let spec = RoadSpec::parse("iso8608:class=D,seed=3").unwrap();
        let exact = spec.build_for(25.0, 2.0).unwrap();
        let table = Tabulated::new(spec.build_for(25.0, 2.0).unwrap(), 2.0, 2.5e-4).unwrap();
        let (mut ez, mut ea, mut sz, mut sa) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for i in 0..20000 {
            let t = i as f64 * 0.999e-4;
            let (e, p) = (exact.sample(t), table.sample(t));
            ez = ez.max((e.z - p.z).abs());
            ea = ea.max((e.az - p.az).abs());
            sz = sz.max(e.z.abs());
            sa = sa.max(e.az.abs());
        }
        assert!(ez < 1e-9 * sz.max(1e-3), "displacement error {ez} of {sz}");
        assert!(ea < 1e-4 * sa, "acceleration error {ea} of {sa}");
        // Past the table the road itself answers.
        assert_eq!(table.sample(3.0), exact.sample(3.0));
    }

    #[test]
    fn reproduces_a_quintic_exactly() {
        struct Poly;
        impl Road for Poly {
            fn sample(&self, t: f64) -> RoadSample {
                RoadSample {
                    z: t.powi(5) - t * t,
                    vz: 5.0 * t.powi(4) - 2.0 * t,
                    az: 20.0 * t.powi(3) - 2.0,
                }
            }
        }
        let table = Tabulated::new(Poly, 1.0, 0.1).unwrap();
        for t in [0.0, 0.033, 0.5, 0.77, 0.9999] {
            let (e, p) = (Poly.sample(t), table.sample(t));
            assert!(
                (e.z - p.z).abs() < 1e-13
                    && (e.vz - p.vz).abs() < 1e-11
                    && (e.az - p.az).abs() < 1e-9
            );
        }
    }

    #[test]
    fn bad_steps_are_errors() {
        assert!(Tabulated::new(crate::Flat, 1.0, 0.0).is_err());
        assert!(Tabulated::new(crate::Flat, f64::NAN, 0.1).is_err());
    }
}
