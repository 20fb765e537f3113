//! The run metrics as the loop feeds them: zero dynamic tyre load at rest, the same metrics
//! whatever `record_every`, the unweighted RMS equal to the recorded channel's, the damper
//! energy equal to the plant's dissipation integral when the dampers are the only losses, and
//! muscle air use only in the active modes.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, run, run_mode};

fn scenario(road: &str, duration: f64, record_every: usize) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        duration,
        record_every,
        ..Scenario::default()
    }
}

#[test]
fn a_run_at_rest_has_no_dynamic_tyre_load() {
    for mode in Mode::ALL {
        let out = run_mode(&Model::default(), &scenario("flat", 2.0, 1), mode).unwrap();
        let m = &out.metrics;
        let dyn_rms = m.get("dynamic_tyre_load_rms_n").unwrap();
        assert!(dyn_rms < 1e-6, "{}: {dyn_rms} N", mode.name());
        assert!(m.get("body_acc_wk_rms_mps2").unwrap() < 1e-6);
        assert_eq!(m.get("lift_off_s"), Some(0.0));
        assert!(m.get("tyre_load_min_n").unwrap() > 4000.0);
    }
}

#[test]
fn metrics_do_not_depend_on_record_every() {
    let road = "iso8608:class=D,seed=3";
    let every = run_mode(&Model::default(), &scenario(road, 3.0, 1), Mode::Pid).unwrap();
    let sparse = run_mode(&Model::default(), &scenario(road, 3.0, 250), Mode::Pid).unwrap();
    assert_eq!(every.metrics, sparse.metrics);
    assert!(sparse.trajectory.len() < 20);
    let acc = every.trajectory.channel("body_acc_mps2").unwrap();
    let rms = (acc.iter().map(|a| a * a).sum::<f64>() / acc.len() as f64).sqrt();
    let m = every.metrics.get("body_acc_rms_mps2").unwrap();
    assert!((m / rms - 1.0).abs() < 1e-12, "{m} vs {rms}");
}

#[test]
fn damper_energy_is_the_plants_dissipation_when_only_the_dampers_dissipate() {
    let mut model = Model::default();
    model.leg.tyre.damping = 0.0;
    model.leg.stops.damping = 0.0;
    let out = run(
        &model,
        &scenario("sine:amplitude=0.01,frequency=1.5", 3.0, 1),
        &mut kangaroo_control::Passive,
    )
    .unwrap();
    let plant = *out
        .trajectory
        .channel("dissipated_energy_j")
        .unwrap()
        .last()
        .unwrap();
    let ours = out.metrics.get("damper_energy_j").unwrap();
    assert!(plant > 1.0, "{plant} J");
    assert!((ours / plant - 1.0).abs() < 1e-3, "{ours} J vs {plant} J");
    assert_eq!(out.metrics.get("air_free_l"), Some(0.0));
}

#[test]
fn active_modes_use_air_and_report_muscle_work() {
    let s = scenario("iso8608:class=C,seed=1", 2.0, 1);
    let out = run_mode(&Model::default(), &s, Mode::Pid).unwrap();
    let air = out.metrics.get("air_free_lps").unwrap();
    assert!(air > 0.0 && air.is_finite(), "{air} l/s");
    let plant = *out
        .trajectory
        .channel("actuator_work_j")
        .unwrap()
        .last()
        .unwrap();
    let ours = out.metrics.get("muscle_work_j").unwrap();
    assert!(
        (ours - plant).abs() < 1e-2 * plant.abs().max(1.0),
        "{ours} J vs {plant} J"
    );
}
