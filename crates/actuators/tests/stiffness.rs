//! The analytic stiffness dF/dl against central finite differences of the force.

use kangaroo_actuators::{BAR, Pam, PamParams, RealisationMode};

fn check(pam: &Pam, length: f64, pressure: f64) {
    let h = 1e-7;
    let fd = (pam.static_force(length + h, pressure) - pam.static_force(length - h, pressure))
        / (2.0 * h);
    let k = pam.stiffness(length, pressure);
    assert!(
        (k - fd).abs() <= 1e-5 * k.abs().max(1.0),
        "l = {length}, p = {pressure}: analytic {k}, finite difference {fd}"
    );
}

#[test]
fn stiffness_is_the_derivative_of_force() {
    for params in [PamParams::foot(), PamParams::calf(), PamParams::thigh()] {
        let pam = Pam::new(params, RealisationMode::default()).unwrap();
        for bar in [0.5, 1.0, 3.0, 6.0] {
            let p = bar * BAR;
            let end = pam.full_contraction(p).min(params.muscle.max_contraction);
            for i in 1..40 {
                let eps = end * f64::from(i) / 40.0;
                check(&pam, params.nominal_length * (1.0 - eps), p);
            }
        }
    }
}

#[test]
fn stiffness_on_the_static_lengths() {
    for (params, length) in [
        (PamParams::foot(), 0.248),
        (PamParams::calf(), 0.218),
        (PamParams::thigh(), 0.108),
    ] {
        let pam = Pam::new(params, RealisationMode::default()).unwrap();
        check(&pam, length, 3.0 * BAR);
        let k = pam.stiffness(length, 3.0 * BAR);
        assert!(
            (2.0e4..6.0e4).contains(&k),
            "l0 = {}: {k} N/m",
            params.nominal_length
        );
    }
}

#[test]
fn slack_or_clamped_muscles_have_no_stiffness() {
    let pam = Pam::new(PamParams::foot(), RealisationMode::default()).unwrap();
    assert_eq!(pam.stiffness(0.26, 6.0 * BAR), 0.0);
    assert_eq!(pam.stiffness(0.15, 6.0 * BAR), 0.0);
    assert_eq!(pam.stiffness(0.22, 0.0), 0.0);
    assert!(pam.stiffness(0.22, 6.0 * BAR) > 0.0);
}
