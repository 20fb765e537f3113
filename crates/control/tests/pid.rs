//! Discrete PID against closed-form responses of a first-order plant, and anti-windup.

use kangaroo_control::{AntiWindup, Controller, PaperPid, Pid, PidGains, PidParams, Sensors};

const TS: f64 = 1e-3;

fn pid(kp: f64, ki: f64, kd: f64, limits: [f64; 2], aw: AntiWindup) -> Pid {
    Pid::new(PidGains { kp, ki, kd }, TS, 0.0, limits, aw).unwrap()
}

const FREE: [f64; 2] = [f64::NEG_INFINITY, f64::INFINITY];

/// Plant x_{k+1} = a x_k + b u_k, control u_k from e_k = r − x_k.
fn simulate(c: &mut Pid, a: f64, b: f64, r: f64, x0: f64, n: usize) -> Vec<f64> {
    let mut x = x0;
    let mut out = vec![x];
    for _ in 0..n {
        let u = c.step(r - x);
        x = a * x + b * u;
        out.push(x);
    }
    out
}

// P only: x_{k+1} = (a − b K_p) x_k + b K_p r, so x_k = x_∞ + (x_0 − x_∞)(a − b K_p)^k with
// x_∞ = b K_p r / (1 − a + b K_p).
#[test]
fn proportional_control_of_a_first_order_plant() {
    let (a, b, kp, r, x0) = (0.95, 0.1, 2.0, 1.0, 0.3);
    let xs = simulate(
        &mut pid(kp, 0.0, 0.0, FREE, AntiWindup::None),
        a,
        b,
        r,
        x0,
        200,
    );
    let x_inf = b * kp * r / (1.0 - a + b * kp);
    for (k, x) in xs.iter().enumerate() {
        let exact = x_inf + (x0 - x_inf) * (a - b * kp).powi(k as i32);
        assert!((x - exact).abs() < 1e-12, "k = {k}: {x} vs {exact}");
    }
}

// PI with I_k = I_{k−1} + K_i T_s e_k and u_k = K_p e_k + I_k. With ξ_k = x_k − r and
// η_k = I_{k−1} − I_∞, I_∞ = r (1 − a)/b, the deviations obey
//   [ξ, η]_{k+1} = [[a − b K_c, b], [−K_i T_s, 1]] [ξ, η]_k,   K_c = K_p + K_i T_s,
// whose solution is ξ_k = c₁ λ₁^k + c₂ λ₂^k with λ the eigenvalues and c fitted to ξ_0, ξ_1.
#[test]
fn proportional_integral_control_of_a_first_order_plant() {
    let (a, b, kp, ki, r, x0) = (0.95, 0.1, 1.0, 40.0, 1.0, 0.0);
    let xs = simulate(
        &mut pid(kp, ki, 0.0, FREE, AntiWindup::None),
        a,
        b,
        r,
        x0,
        400,
    );
    let kc = kp + ki * TS;
    let (m11, m12, m21) = (a - b * kc, b, -ki * TS);
    let (tr, det) = (m11 + 1.0, m11 - m12 * m21);
    let disc = tr * tr - 4.0 * det;
    assert!(disc > 0.0, "choose gains with real eigenvalues");
    let (l1, l2) = ((tr + disc.sqrt()) / 2.0, (tr - disc.sqrt()) / 2.0);
    let i_inf = r * (1.0 - a) / b;
    let (xi0, eta0) = (x0 - r, 0.0 - i_inf);
    let xi1 = m11 * xi0 + m12 * eta0;
    let c2 = (xi1 - l1 * xi0) / (l2 - l1);
    let c1 = xi0 - c2;
    for (k, x) in xs.iter().enumerate() {
        let exact = r + c1 * l1.powi(k as i32) + c2 * l2.powi(k as i32);
        assert!((x - exact).abs() < 1e-10, "k = {k}: {x} vs {exact}");
    }
    assert!(
        (xs[400] - r).abs() < 1e-3,
        "integral action removes the offset"
    );
}

// Filtered derivative of a unit step in e at k = 1: D_1 = K_d / (T_f + T_s), then
// D_k = D_1 (T_f / (T_f + T_s))^{k−1}.
#[test]
fn filtered_derivative_of_a_step() {
    let (kd, tf) = (2.0, 0.01);
    let mut c = Pid::new(
        PidGains {
            kp: 0.0,
            ki: 0.0,
            kd,
        },
        TS,
        tf,
        FREE,
        AntiWindup::None,
    )
    .unwrap();
    assert_eq!(c.step(0.0), 0.0);
    let d1 = kd / (tf + TS);
    for k in 1..50 {
        let want = d1 * (tf / (tf + TS)).powi(k - 1);
        assert!((c.step(1.0) - want).abs() < 1e-9 * d1);
    }
}

#[test]
fn integrator_does_not_wind_up_while_saturated() {
    let limits = [-100.0, 100.0];
    let (kp, ki) = (10.0, 1000.0);
    for aw in [
        AntiWindup::Clamping,
        AntiWindup::BackCalculation { gain: ki / kp },
    ] {
        let mut c = pid(kp, ki, 0.0, limits, aw);
        let outputs: Vec<f64> = (0..100_000).map(|_| c.step(5.0)).collect();
        assert!(
            outputs[100..].iter().all(|&u| u == 100.0),
            "{aw:?}: saturates"
        );
        assert!(c.integral().abs() <= 100.0, "{aw:?}: I = {}", c.integral());
        // Once the error reverses, the output leaves saturation within a few samples.
        let leave = (0..1000).position(|_| c.step(-1.0) < 100.0).unwrap();
        assert!(leave < 20, "{aw:?}: stuck for {leave} samples");
    }
    let mut unprotected = pid(kp, ki, 0.0, limits, AntiWindup::None);
    for _ in 0..100_000 {
        unprotected.step(5.0);
    }
    assert!(
        unprotected.integral() > 1e5,
        "without anti-windup the integrator grows"
    );
}

#[test]
fn back_calculation_uses_the_delivered_force() {
    let aw = AntiWindup::BackCalculation { gain: 50.0 };
    let mut c = pid(0.0, 100.0, 0.0, FREE, aw);
    c.step(1.0);
    let i1 = c.integral();
    c.observe_delivered(0.0); // the actuator delivered nothing
    c.step(1.0);
    // I_2 = I_1 + T_s (K_i e + K_b (0 − u_1)), u_1 = I_1.
    let want = i1 + TS * (100.0 + 50.0 * (0.0 - i1));
    assert!((c.integral() - want).abs() < 1e-15);
}

#[test]
fn paper_pid_defaults_and_sign() {
    let p = PidParams::default();
    let k: Vec<[f64; 3]> = p.gains.iter().map(|g| [g.kp, g.ki, g.kd]).collect();
    assert_eq!(
        k,
        vec![
            [120.0, 3000.0, 6.0],
            [10.0, 1600.0, 15.0],
            [150.0, 5800.0, 4.0]
        ]
    );
    let mut c = PaperPid::new(p).unwrap();
    // e = 0 − a_b: an upward body acceleration gives negative (pushing) commands.
    let f = c.update(&Sensors {
        body_acc: 1.0,
        ..Sensors::default()
    });
    assert_eq!(f, [-120.0 - 3.0, -10.0 - 1.6, -150.0 - 5.8]);
    c.reset();
    assert_eq!(c.update(&Sensors::default()), [0.0; 3]);
    assert!(
        PaperPid::new(PidParams {
            output_limits: [[1.0, -1.0]; 3],
            ..p
        })
        .is_err()
    );
}
