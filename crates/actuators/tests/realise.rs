//! Command realisation: force(pressure_for(F)) == F, and saturation when F is out of reach.

use kangaroo_actuators::{BAR, Pam, PamParams, RealisationMode};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

fn modes() -> [RealisationMode; 3] {
    [
        RealisationMode::default(),
        RealisationMode::Bias {
            pressure: 1.5 * BAR,
        },
        RealisationMode::PullOnly,
    ]
}

#[test]
fn round_trip_when_not_saturated() {
    for params in [PamParams::foot(), PamParams::calf(), PamParams::thigh()] {
        for mode in modes() {
            let pam = Pam::new(params, mode).unwrap();
            for i in 0..=20 {
                let length = params.nominal_length * (1.0 - 0.2 * f64::from(i) / 20.0);
                for rate in [-0.2, -1e-4, 0.0, 3e-4, 0.2] {
                    for j in 0..=40 {
                        let cmd = -1000.0 + 50.0 * f64::from(j);
                        let r = pam.realise(cmd, length, rate);
                        let (p, saturated) = pam.pressure_for(cmd, length, rate);
                        assert_eq!((p, saturated), (r.pressure, r.saturated));
                        assert!((0.0..=params.muscle.max_pressure).contains(&p));
                        let delivered = pam.force(length, rate, p) - pam.bias_force(length);
                        assert!(close(delivered + r.bias, r.delivered));
                        if saturated {
                            let bound = cmd.clamp(r.command_min, r.command_max);
                            assert!(bound != cmd);
                            assert!(close(delivered, bound), "{delivered} vs bound {bound}");
                        } else {
                            assert!(close(delivered, cmd), "{mode:?}: {delivered} vs {cmd}");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn bias_mode_idles_at_the_bias_pressure() {
    let pam = Pam::new(PamParams::foot(), RealisationMode::default()).unwrap();
    let (p, saturated) = pam.pressure_for(0.0, 0.248, 0.0);
    assert!(close(p, 3.0 * BAR) && !saturated);
    let r = pam.realise(0.0, 0.248, 0.0);
    assert!(close(r.command_min, -r.bias));
    assert!(close(
        r.command_max,
        pam.static_force(0.248, 6.0 * BAR) - r.bias
    ));
}

#[test]
fn saturation_clamps_to_the_pressure_range() {
    let pam = Pam::new(PamParams::thigh(), RealisationMode::default()).unwrap();
    let (p, saturated) = pam.pressure_for(1.0e4, 0.108, 0.0);
    assert!(saturated);
    assert_eq!(p, 6.0 * BAR);
    let (p, saturated) = pam.pressure_for(-1.0e4, 0.108, 0.0);
    assert!(saturated);
    assert_eq!(p, 0.0);
}

#[test]
fn pull_only_gives_zero_bar_for_pushes() {
    let pam = Pam::new(PamParams::calf(), RealisationMode::PullOnly).unwrap();
    let (p, saturated) = pam.pressure_for(-10.0, 0.218, 0.0);
    assert_eq!(p, 0.0);
    assert!(saturated);
    let (p, saturated) = pam.pressure_for(0.0, 0.218, 0.0);
    assert_eq!(p, 0.0);
    assert!(!saturated);
    assert_eq!(pam.bias_force(0.218), 0.0);
}

#[test]
fn nan_commands_give_nan_pressure() {
    let pam = Pam::new(PamParams::foot(), RealisationMode::default()).unwrap();
    for (cmd, length, rate) in [
        (f64::NAN, 0.248, 0.0),
        (0.0, f64::NAN, 0.0),
        (0.0, 0.248, f64::NAN),
    ] {
        let (p, saturated) = pam.pressure_for(cmd, length, rate);
        assert!(p.is_nan() && saturated);
    }
    let (p, saturated) = pam.pressure_for(f64::INFINITY, 0.248, 0.0);
    assert!(p == 6.0 * BAR && saturated);
}
