//! A smooth fade-in at the start of a road, so that a run which starts at rest on the static
//! equilibrium is not hit by the road's initial height and slope at t = 0.

use crate::{Road, RoadSample};

/// The road multiplied by a C² quintic ramp `w(s) = 10s³ − 15s⁴ + 6s⁵`, `s = t/T`, over its
/// first `T` seconds. Derivatives are exact by the product rule:
/// `ż_f = w ż + ẇ z`, `z̈_f = w z̈ + 2ẇ ż + ẅ z`.
#[derive(Debug, Clone)]
pub struct FadeIn<R> {
    road: R,
    time: f64,
}

impl<R: Road> FadeIn<R> {
    /// Fades `road` in over `time` [s] (0 or less: no fade).
    pub fn new(road: R, time: f64) -> Self {
        Self { road, time }
    }
}

impl<R: Road> Road for FadeIn<R> {
    fn data_spacing(&self) -> Option<f64> {
        self.road.data_spacing()
    }
    fn sample(&self, t: f64) -> RoadSample {
        let r = self.road.sample(t);
        if t >= self.time || t.is_nan() {
            return r;
        }
        if t <= 0.0 {
            return RoadSample::default();
        }
        let tt = self.time;
        let s = t / tt;
        let w = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
        let dw = 30.0 * s * s * (1.0 - s) * (1.0 - s) / tt;
        let ddw = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (tt * tt);
        RoadSample {
            z: w * r.z,
            vz: w * r.vz + dw * r.z,
            az: w * r.az + 2.0 * dw * r.vz + ddw * r.z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Sine;

    #[test]
    fn starts_at_rest_and_has_exact_derivatives() {
        let road = FadeIn::new(
            Sine {
                amplitude: 0.01,
                frequency: 2.0,
                phase: 1.0,
            },
            0.5,
        );
        assert_eq!(road.sample(0.0), RoadSample::default());
        let h = 1e-5;
        for t in [0.05, 0.2, 0.37, 0.49] {
            let (m, c, p) = (road.sample(t - h), road.sample(t), road.sample(t + h));
            assert!(((p.z - m.z) / (2.0 * h) - c.vz).abs() < 1e-7, "vz at {t}");
            assert!(((p.vz - m.vz) / (2.0 * h) - c.az).abs() < 1e-5, "az at {t}");
        }
        let s = Sine {
            amplitude: 0.01,
            frequency: 2.0,
            phase: 1.0,
        };
        assert_eq!(road.sample(0.7), s.sample(0.7));
    }

    #[test]
    fn iso8608_fade_key_round_trips_and_starts_flat() {
        let spec = crate::RoadSpec::parse("iso8608:class=D,fade=1").unwrap();
        assert!(spec.to_string().contains("fade=1"), "{spec}");
        assert_eq!(crate::RoadSpec::parse(&spec.to_string()).unwrap(), spec);
        let exact = spec.build_for(16.7, 5.0).unwrap();
        let table = spec.build_tabulated(16.7, 5.0, 2.5e-4).unwrap();
        for road in [&exact, &table] {
            assert_eq!(road.sample(0.0), RoadSample::default());
            assert!(road.sample(2.0).z != 0.0);
        }
        assert!((exact.sample(0.3).z - table.sample(0.3).z).abs() < 1e-9);
        assert!(crate::RoadSpec::parse("iso8608:fade=-1").is_err());
    }
}
