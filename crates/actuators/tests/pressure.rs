//! The first-order pressure lag: exact steps against the analytic step response.

use kangaroo_actuators::{BAR, PressureLag};

#[test]
fn exact_step_matches_the_step_response() {
    let lag = PressureLag {
        time_constant: 0.03,
    };
    let (p0, cmd) = (1.0 * BAR, 5.0 * BAR);
    for dt in [1e-4, 1e-3, 0.01, 0.05] {
        let mut p = p0;
        for n in 1..=200 {
            p = lag.step(p, cmd, dt);
            let t = f64::from(n) * dt;
            let analytic = cmd + (p0 - cmd) * (-t / 0.03).exp();
            assert!((p - analytic).abs() < 1e-9 * BAR, "dt = {dt}, t = {t}");
        }
    }
}

#[test]
fn derivative_is_the_slope_of_the_step() {
    let lag = PressureLag::default();
    let (p, cmd, h) = (2.0 * BAR, 4.0 * BAR, 1e-7);
    let slope = (lag.step(p, cmd, h) - p) / h;
    assert!((slope - lag.derivative(p, cmd)).abs() < 1e-5 * slope.abs());
    assert!((lag.derivative(p, cmd) - 2.0 * BAR / 0.03).abs() < 1e-6);
}

#[test]
fn instant_lag_follows_the_command() {
    let lag = PressureLag::instant();
    assert!(lag.is_instant());
    assert_eq!(lag.step(1.0 * BAR, 4.0 * BAR, 1e-3), 4.0 * BAR);
    assert_eq!(lag.derivative(1.0 * BAR, 4.0 * BAR), 0.0);
}

#[test]
fn degenerate_steps() {
    let lag = PressureLag::default();
    assert_eq!(lag.step(1.0 * BAR, 4.0 * BAR, 0.0), 1.0 * BAR);
    assert_eq!(lag.step(1.0 * BAR, 4.0 * BAR, -1.0), 1.0 * BAR);
    assert!(lag.step(1.0 * BAR, 4.0 * BAR, f64::NAN).is_nan());
    assert_eq!(lag.step(1.0 * BAR, 4.0 * BAR, f64::INFINITY), 4.0 * BAR);
}
