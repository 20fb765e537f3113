//! Impulse and step inputs reach their analytic extremes (Table 6: ±0.1 m, ±80 m/s² at 36 km/h).

use kangaroo_road::{Bump, EventShape, Road, RoadSample, Step};

/// Min and max of z and az over a dense sampling of `[0, 2]` s.
fn extremes(road: &dyn Road) -> ([f64; 2], [f64; 2]) {
    let mut z = [f64::INFINITY, f64::NEG_INFINITY];
    let mut a = z;
    for k in 0..=200_000 {
        let RoadSample { z: zz, az, .. } = road.sample(k as f64 * 1e-5);
        z = [z[0].min(zz), z[1].max(zz)];
        a = [a[0].min(az), a[1].max(az)];
    }
    (z, a)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

#[test]
fn default_bump_and_pothole_peak_at_their_height_and_80_m_s2() {
    let v = 10.0;
    for bump in [Bump::default(), Bump::pothole()] {
        let h = bump.height;
        let peak = bump.peak_acceleration(v);
        assert!(close(peak, 80.0, 1e-12), "peak {peak}");
        // h 2π² v² / L² with L = π/2.
        assert!(close(
            peak,
            0.1 * 2.0 * std::f64::consts::PI.powi(2) * v * v / bump.length.powi(2),
            1e-12
        ));
        let road = bump.at_speed(v).unwrap();
        let (z, a) = extremes(&road);
        assert!(close(if h > 0.0 { z[1] } else { z[0] }, h, 1e-9));
        assert_eq!(if h > 0.0 { z[0] } else { z[1] }, 0.0);
        assert!(close(a[1], 80.0, 1e-6) && close(a[0], -80.0, 1e-6), "{a:?}");
        // Crest at mid-length: z = h, az = −h 2π² v²/L² (curvature opposes the height).
        let mid = road.sample(bump.start + 0.5 * bump.length / v);
        assert!(
            close(mid.z, h, 1e-12)
                && close(mid.az, -h.signum() * 80.0, 1e-9)
                && mid.vz.abs() < 1e-9,
            "{mid:?}"
        );
        assert_eq!(road.sample(bump.start - 1e-9), RoadSample::default());
        assert_eq!(
            road.sample(bump.start + bump.length / v + 1e-9),
            RoadSample::default()
        );
    }
}

#[test]
fn default_steps_rise_and_fall_by_their_height_with_80_m_s2() {
    let v = 10.0;
    for height in [0.1, -0.1] {
        let step = Step {
            height,
            ..Step::default()
        };
        assert!(close(step.peak_acceleration(v), 80.0, 1e-12));
        let road = step.at_speed(v).unwrap();
        let (z, a) = extremes(&road);
        assert!(close(
            z[0].min(z[1]).abs().max(z[1].abs().max(z[0].abs())),
            0.1,
            1e-12
        ));
        assert!(close(road.sample(5.0).z, height, 1e-15));
        assert_eq!(road.sample(0.0).z, 0.0);
        assert!(close(a[1], 80.0, 1e-6) && close(a[0], -80.0, 1e-6), "{a:?}");
        // Foot: az = +h π² v²/(2L²) just after the start.
        let foot = road.sample(step.start + 1e-12);
        assert!(close(foot.az, height.signum() * 80.0, 1e-6));
    }
}

#[test]
fn quintic_shape_peaks_at_its_formula_and_has_no_curvature_jump() {
    let v = 10.0;
    let bump = Bump {
        shape: EventShape::Quintic,
        ..Bump::default()
    };
    let road = bump.at_speed(v).unwrap();
    let (_, a) = extremes(&road);
    // 4 h (10/√3) v²/L².
    let peak = 4.0 * 0.1 * 10.0 / 3f64.sqrt() * v * v / bump.length.powi(2);
    assert!(close(bump.peak_acceleration(v), peak, 1e-12));
    assert!(close(a[1].max(-a[0]), peak, 1e-4));
    assert!(road.sample(bump.start + 1e-9).az.abs() < 1e-3);
    let step = Step {
        shape: EventShape::Quintic,
        ..Step::default()
    }
    .at_speed(v)
    .unwrap();
    assert!(step.sample(0.5 + 1e-9).az.abs() < 1e-3);
}
