//! Sensor noise is deterministic per seed; a delay of n samples delays exactly n samples.

use kangaroo_control::{Commands, Controller, Sensed, SensorOptions, Sensors};

/// Echoes what it sees: body acceleration, velocity and time.
struct Echo;

impl Controller for Echo {
    fn update(&mut self, s: &Sensors) -> Commands {
        [s.body_acc, s.body_vel, s.t]
    }
}

fn truth(k: usize) -> Sensors<'static> {
    Sensors {
        t: k as f64 * 1e-3,
        body_acc: k as f64,
        body_vel: -(k as f64),
        ..Sensors::default()
    }
}

fn run(options: SensorOptions, n: usize) -> Vec<Commands> {
    let mut c = Sensed::new(Echo, options).unwrap();
    (0..n).map(|k| c.update(&truth(k))).collect()
}

#[test]
fn ideal_sensors_pass_through_exactly() {
    for (k, out) in run(SensorOptions::default(), 100).iter().enumerate() {
        assert_eq!(*out, [k as f64, -(k as f64), k as f64 * 1e-3]);
    }
}

#[test]
fn noise_is_deterministic_for_a_seed() {
    let noisy = SensorOptions {
        seed: 42,
        body_acc_std: 0.5,
        body_vel_std: 0.01,
        ..Default::default()
    };
    let (a, b) = (run(noisy, 1000), run(noisy, 1000));
    assert_eq!(a, b);
    let other = run(SensorOptions { seed: 43, ..noisy }, 1000);
    assert_ne!(a, other);
    // reset() replays the same sequence.
    let mut c = Sensed::new(Echo, noisy).unwrap();
    let first: Vec<Commands> = (0..50).map(|k| c.update(&truth(k))).collect();
    c.reset();
    let again: Vec<Commands> = (0..50).map(|k| c.update(&truth(k))).collect();
    assert_eq!(first, again);
}

#[test]
fn noise_has_the_requested_statistics() {
    let n = 40_000;
    let out = run(
        SensorOptions {
            seed: 1,
            body_acc_std: 2.0,
            ..Default::default()
        },
        n,
    );
    let noise: Vec<f64> = out
        .iter()
        .enumerate()
        .map(|(k, o)| o[0] - k as f64)
        .collect();
    let mean = noise.iter().sum::<f64>() / n as f64;
    let std = (noise.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    assert!(mean.abs() < 0.05, "mean {mean}");
    assert!((std - 2.0).abs() < 0.05, "std {std}");
}

#[test]
fn delay_of_n_samples_delays_exactly() {
    for n in [1, 2, 7] {
        let out = run(
            SensorOptions {
                delay_samples: n,
                ..Default::default()
            },
            50,
        );
        for (k, o) in out.iter().enumerate() {
            let seen = k.saturating_sub(n) as f64;
            assert_eq!(o[0], seen, "delay {n}, sample {k}");
            assert_eq!(o[1], -seen);
            assert_eq!(o[2], k as f64 * 1e-3, "time is not delayed");
        }
    }
}

#[test]
fn invalid_options_are_rejected() {
    assert!(
        Sensed::new(
            Echo,
            SensorOptions {
                body_acc_std: -1.0,
                ..Default::default()
            }
        )
        .is_err()
    );
    assert!(
        Sensed::new(
            Echo,
            SensorOptions {
                body_z_std: f64::NAN,
                ..Default::default()
            }
        )
        .is_err()
    );
    let huge = SensorOptions {
        delay_samples: usize::MAX,
        ..Default::default()
    };
    assert!(Sensed::new(Echo, huge).is_err());
}
