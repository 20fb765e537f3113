//! `control.sensors`: noisy and delayed measurements reach the controller, deterministically.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, run};

fn body_acc(sets: &[&str], mode: Mode) -> Vec<f64> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let model = Model::resolve(None, &sets).unwrap();
    let sc = Scenario {
        road: RoadSpec::parse("sine:amplitude=0.01,frequency=1.5").unwrap(),
        duration: 0.5,
        ..Scenario::default()
    };
    let mut c = mode.controller(&model).unwrap();
    run(&model, &sc, c.as_mut())
        .unwrap()
        .trajectory
        .channel("body_acc_mps2")
        .unwrap()
}

#[test]
fn noise_and_delay_change_the_closed_loop_and_repeat_exactly() {
    let ideal = body_acc(&[], Mode::Pid);
    let noisy = body_acc(
        &["control.sensors.body_acc_std=0.5", "control.sensors.seed=3"],
        Mode::Pid,
    );
    let again = body_acc(
        &["control.sensors.body_acc_std=0.5", "control.sensors.seed=3"],
        Mode::Pid,
    );
    let other = body_acc(
        &["control.sensors.body_acc_std=0.5", "control.sensors.seed=4"],
        Mode::Pid,
    );
    let delayed = body_acc(&["control.sensors.delay_samples=20"], Mode::Fuzzy);
    assert_ne!(ideal, noisy);
    assert_eq!(noisy, again);
    assert_ne!(noisy, other);
    assert_ne!(body_acc(&[], Mode::Fuzzy), delayed);
}

#[test]
fn sensors_do_not_touch_the_passive_mode() {
    let ideal = body_acc(&[], Mode::Passive);
    assert_eq!(
        ideal,
        body_acc(&["control.sensors.body_acc_std=0.5"], Mode::Passive)
    );
}
