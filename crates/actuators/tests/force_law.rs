//! Known answers and monotonicity of the DMSP-20 force law (Eq. 8, Eq. 9).

use kangaroo_actuators::{BAR, ForceLaw, MuscleParams, Pam, PamParams, RealisationMode};

fn lines() -> [(&'static str, Pam); 3] {
    let pam = |p| Pam::new(p, RealisationMode::default()).unwrap();
    [
        ("foot", pam(PamParams::foot())),
        ("calf", pam(PamParams::calf())),
        ("thigh", pam(PamParams::thigh())),
    ]
}

fn length(pam: &Pam, eps: f64) -> f64 {
    pam.params().nominal_length * (1.0 - eps)
}

#[test]
fn six_bar_no_contraction_is_a_dmsp20_force() {
    for (name, pam) in lines() {
        let f = pam.force(pam.params().nominal_length, 0.0, 6.0 * BAR);
        assert!((1300.0..=1800.0).contains(&f), "{name}: {f} N");
        // k0 (a − b) π r0² p, the wall term is 0 at rest.
        assert!((f - 1693.38).abs() < 0.01, "{name}: {f} N");
    }
}

#[test]
fn zero_force_at_full_contraction() {
    for (name, pam) in lines() {
        for bar in [1.0, 2.0, 3.0, 4.5, 6.0] {
            let p = bar * BAR;
            let full = pam.full_contraction(p);
            assert!(full > 0.0 && full < pam.params().muscle.pressure_free_contraction());
            let raw = pam.law().raw_force(full, p, 0.0);
            assert!(raw.abs() < 1e-6, "{name} {bar} bar: {raw} N at ε = {full}");
            if full <= pam.params().muscle.max_contraction {
                assert_eq!(pam.force(length(&pam, full + 1e-6), 0.0, p), 0.0);
                assert!(pam.force(length(&pam, full - 1e-3), 0.0, p) > 0.0);
            }
        }
        assert_eq!(pam.full_contraction(0.0), 0.0);
    }
}

#[test]
fn full_contraction_at_six_bar_is_near_the_datasheet_stroke() {
    for (name, pam) in lines() {
        let full = pam.full_contraction(6.0 * BAR);
        assert!((0.20..0.26).contains(&full), "{name}: {full}");
    }
}

#[test]
fn force_falls_with_contraction_and_rises_with_pressure() {
    for (name, pam) in lines() {
        for bar in [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            let p = bar * BAR;
            let end = pam
                .full_contraction(p)
                .min(pam.params().muscle.max_contraction);
            let mut previous = f64::INFINITY;
            for i in 0..=200 {
                let eps = end * f64::from(i) / 200.0 * (1.0 - 1e-9);
                let f = pam.force(length(&pam, eps), 0.0, p);
                assert!(f < previous, "{name} {bar} bar: not falling at ε = {eps}");
                let lower = pam.force(length(&pam, eps), 0.0, p - 0.25 * BAR);
                assert!(
                    lower < f,
                    "{name} {bar} bar: not rising with p at ε = {eps}"
                );
                previous = f;
            }
        }
    }
}

#[test]
fn a_muscle_only_pulls() {
    for (name, pam) in lines() {
        for i in 0..=50 {
            let eps = 0.25 * f64::from(i) / 50.0;
            for bar in [0.0, 0.3, 1.0, 6.0] {
                for rate in [-1.0, 0.0, 1.0] {
                    let s = pam.sample(length(&pam, eps), rate, bar * BAR);
                    assert!(s.force >= 0.0, "{name}");
                    assert_eq!(
                        s.force_clamped,
                        pam.law().raw_force(eps, bar * BAR, rate) < 0.0
                    );
                }
            }
        }
    }
}

#[test]
fn lengths_outside_the_datasheet_range_are_clamped_and_flagged() {
    let pam = Pam::new(PamParams::foot(), RealisationMode::PullOnly).unwrap();
    let stretched = pam.sample(0.260, 0.0, 6.0 * BAR);
    assert!(stretched.contraction.clamped);
    assert_eq!(stretched.contraction.value, 0.0);
    assert_eq!(stretched.force, pam.force(0.250, 0.0, 6.0 * BAR));
    let short = pam.sample(0.150, 0.0, 6.0 * BAR);
    assert!(short.contraction.clamped);
    assert_eq!(short.contraction.value, 0.25);
    assert!(!pam.contraction(0.240).clamped);
    let over = pam.sample(0.240, 0.0, 9.0 * BAR);
    assert!(over.pressure_clamped);
    assert_eq!(over.force, pam.force(0.240, 0.0, 6.0 * BAR));
}

#[test]
fn friction_resists_motion() {
    let pam = Pam::new(PamParams::foot(), RealisationMode::default()).unwrap();
    let at_rest = pam.force(0.240, 0.0, 4.0 * BAR);
    let lengthening = pam.force(0.240, 0.1, 4.0 * BAR);
    let shortening = pam.force(0.240, -0.1, 4.0 * BAR);
    assert!((lengthening - at_rest - 54.5).abs() < 1e-6);
    assert!((at_rest - shortening - 54.5).abs() < 1e-6);
}

#[test]
fn eq8_is_chou_hannaford_without_the_corrections() {
    let p = PamParams {
        muscle: MuscleParams {
            k0: 1.0,
            k1: 1.0,
            wall_modulus: 0.0,
            friction: 0.0,
            ..MuscleParams::default()
        },
        ..PamParams::foot()
    };
    let law = ForceLaw::new(&p);
    let theta = 22.0_f64.to_radians();
    for eps in [0.0_f64, 0.1, 0.2] {
        let d0 = 0.020;
        let expected = std::f64::consts::PI * d0 * d0 / 4.0
            * 6.0e5
            * (3.0 * (1.0 - eps).powi(2) / theta.tan().powi(2) - 1.0 / theta.sin().powi(2));
        assert!((law.raw_force(eps, 6.0e5, 0.0) - expected).abs() < 1e-9 * expected);
        assert!((law.chou_hannaford(eps, 6.0e5) - expected).abs() < 1e-9 * expected);
    }
}

#[test]
fn table1_coefficients_would_make_the_muscle_push() {
    // Table 1 prints θ0 = 68°, a = 0.6523, b = 1.1632: a < b, so a(1 − ε)² − b < 0 always.
    let table1 = MuscleParams {
        braid_angle_deg: 68.0,
        ..MuscleParams::default()
    };
    assert!((table1.b() - 1.1632).abs() < 1e-3);
    assert!(table1.a() < table1.b());
    assert!(table1.validate().is_err());
    let ours = MuscleParams::default();
    assert!((ours.a() - 18.378).abs() < 1e-3 && (ours.b() - 7.126).abs() < 1e-3);
}

#[test]
fn wall_term_is_zero_at_rest_and_resists_contraction() {
    let law = ForceLaw::new(&PamParams::foot());
    assert!(law.wall_force(0.0).abs() < 1e-9);
    for i in 1..=25 {
        assert!(law.wall_force(0.01 * f64::from(i)) > 0.0);
    }
}

#[test]
fn nan_inputs_give_nan() {
    let pam = Pam::new(PamParams::calf(), RealisationMode::default()).unwrap();
    assert!(pam.force(f64::NAN, 0.0, 3.0 * BAR).is_nan());
    assert!(pam.force(0.2, f64::NAN, 3.0 * BAR).is_nan());
    assert!(pam.force(0.2, 0.0, f64::NAN).is_nan());
    assert!(pam.stiffness(f64::NAN, 3.0 * BAR).is_nan());
    assert!(pam.stiffness(0.2, f64::NAN).is_nan());
    assert!(pam.full_contraction(f64::NAN).is_nan());
    assert!(pam.force(f64::INFINITY, 0.0, 3.0 * BAR).is_finite());
    assert_eq!(pam.stiffness(f64::NEG_INFINITY, 3.0 * BAR), 0.0);
}
