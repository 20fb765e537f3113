//! The FMU's muscle dynamics (`pam.dynamics`, a parameter and a model key): a step of a
//! pressure input is the commanded pressure at once under `ideal`, the first-order lag's
//! known answer under `lag`, and under `valve` the set-point of a pressure loop that fills the
//! chamber in milliseconds from a reservoir that dips and is refilled; the air states start
//! over on reset.

use kangaroo_actuators::BAR;
use kangaroo_fmu::{
    DYNAMICS, DYNAMICS_LEVELS, DYNAMICS_VR, FmiVersion, Instance, actuation_value, dynamics_value,
    instantiation_token, model_description,
};
use kangaroo_sim::{Actuation, Model};
use std::path::PathBuf;

const H: f64 = 1e-3;
/// The paper model's bias and supply pressures [bar].
const BIAS: f64 = 3.0;
const SUPPLY: f64 = 8.0;

/// An instance of `model` read from a resources folder of its own.
fn instance(tag: &str, model: &Model) -> Instance {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("kangaroo-fmu-valve-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = model.to_toml();
    std::fs::write(dir.join("model.toml"), &text).unwrap();
    Instance::new(&dir, &instantiation_token(&text)).unwrap()
}

fn vr(inst: &Instance, name: &str) -> u32 {
    inst.vars.list.iter().find(|v| v.name == name).unwrap().vr
}

/// Equal but for the rounding of a conversion from Pa to bar.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs()
}

fn level(name: &str) -> i64 {
    dynamics_value(name).unwrap()
}

/// Sets the actuation `pam_pressure` and the muscle dynamics `dynamics` (if any), and
/// initialises.
fn start(inst: &mut Instance, dynamics: Option<&str>) {
    let pressure = actuation_value(Actuation::PamPressure);
    inst.set_enum(vr(inst, "actuation"), pressure).unwrap();
    if let Some(d) = dynamics {
        inst.set_enum(DYNAMICS_VR, level(d)).unwrap();
    }
    inst.enter_initialization(0.0).unwrap();
    inst.exit_initialization().unwrap();
}

/// The foot, calf and supply pressure outputs [bar] after each of `steps` steps, the foot's
/// set-point stepped to 5 bar before the first.
fn foot_step(inst: &mut Instance, steps: usize) -> Vec<[f64; 3]> {
    let names = [
        "foot_pam_pressure_bar",
        "calf_pam_pressure_bar",
        "supply_pressure_bar",
    ];
    let vrs = names.map(|n| vr(inst, n));
    let at_start = vrs.map(|v| inst.get_f64(v).unwrap());
    let want = [BIAS, BIAS, SUPPLY];
    assert!(
        at_start.iter().zip(want).all(|(p, w)| close(*p, w)),
        "at rest, before the step: {at_start:?}"
    );
    inst.set_f64(vr(inst, "foot_pam_pressure_command_bar"), 5.0)
        .unwrap();
    (0..steps)
        .map(|k| {
            inst.do_step(k as f64 * H, H).unwrap();
            vrs.map(|v| inst.get_f64(v).unwrap())
        })
        .collect()
}

#[test]
fn a_pressure_step_is_at_once_under_ideal_the_lag_under_lag_and_through_the_valve_under_valve() {
    let paper = Model::default();
    assert!(close(paper.pam.bias_pressure / BAR, BIAS));
    assert!(close(paper.pam.supply.pressure / BAR, SUPPLY));
    let tau = paper.pam.pressure_time_constant;
    let mut runs = Vec::new();
    for (name, _) in DYNAMICS_LEVELS {
        let mut inst = instance(name, &paper);
        start(&mut inst, Some(name));
        runs.push(foot_step(&mut inst, 300));
    }
    let [ideal, lag, valve] = [&runs[0], &runs[1], &runs[2]];
    let rise = |run: &[[f64; 3]], k: usize| run[k - 1][0] - BIAS;
    println!(
        "foot pressure rise after 1, 2, 5, 10, 20 ms [bar]: ideal {:?}, lag {:?}, valve {:?}",
        [1, 2, 5, 10, 20].map(|k| rise(ideal, k)),
        [1, 2, 5, 10, 20].map(|k| rise(lag, k)),
        [1, 2, 5, 10, 20].map(|k| rise(valve, k)),
    );
    // ideal: the commanded pressure from the first step on.
    assert!(ideal.iter().all(|r| (r[0] - 5.0).abs() < 1e-12));
    // lag: 5 − 2 exp(−t/τ).
    for (k, r) in lag.iter().enumerate() {
        let t = (k + 1) as f64 * H;
        let want = 5.0 - 2.0 * (-t / tau).exp();
        assert!(
            (r[0] - want).abs() < 1e-6,
            "lag at {t} s: {} vs {want}",
            r[0]
        );
    }
    // valve: not at once, but it fills faster than the lag and settles on the set-point.
    assert!(
        rise(valve, 1) > 0.0 && rise(valve, 1) < 0.25 * 2.0,
        "{}",
        rise(valve, 1)
    );
    assert!(rise(valve, 5) > rise(lag, 5));
    for r in &valve[20..] {
        assert!(
            (r[0] - 5.0).abs() < 0.1,
            "the loop holds its set-point: {r:?}"
        );
    }
    // The calf's set-point did not move; its loop holds the chamber there as the leg moves.
    assert!(valve.iter().all(|r| (r[1] - BIAS).abs() < 0.01));
    // The supply: the set pressure without valves; with them it dips while the foot's
    // chamber fills and the compressor brings it back.
    assert!(ideal.iter().chain(lag).all(|r| close(r[2], SUPPLY)));
    let least = valve.iter().map(|r| r[2]).fold(f64::INFINITY, f64::min);
    let end = valve.last().unwrap()[2];
    println!("valve: supply from {SUPPLY} bar down to {least} bar, {end} bar at 0.3 s");
    assert!(least < SUPPLY - 1e-3 && least > SUPPLY - 0.1, "{least}");
    assert!(end > least, "refilled: {end} > {least}");
}

#[test]
fn the_dynamics_is_a_parameter_that_reset_restores_and_the_air_starts_over() {
    let mut inst = instance("reset", &Model::default());
    assert_eq!(
        inst.get_enum(DYNAMICS_VR).unwrap(),
        level("lag"),
        "the model file's"
    );
    for bad in [4, 0, -1, i64::MIN, i64::MAX] {
        let e = inst.set_enum(DYNAMICS_VR, bad).unwrap_err();
        assert!(
            e.0.contains(DYNAMICS) && e.0.contains("3 (valve)"),
            "{}",
            e.0
        );
    }
    assert_eq!(
        inst.get_enum(DYNAMICS_VR).unwrap(),
        level("lag"),
        "unchanged"
    );
    start(&mut inst, Some("valve"));
    assert_eq!(inst.get_enum(DYNAMICS_VR).unwrap(), level("valve"));
    let e = inst.set_enum(DYNAMICS_VR, level("ideal")).unwrap_err();
    assert!(e.0.contains("before initialization ends"), "{}", e.0);
    // Swing the foot's set-point between 0 and 6 bar: the reservoir drains.
    let foot = vr(&inst, "foot_pam_pressure_command_bar");
    let supply = vr(&inst, "supply_pressure_bar");
    for k in 0..400 {
        let p = if (k / 25) % 2 == 0 { 6.0 } else { 0.0 };
        inst.set_f64(foot, p).unwrap();
        inst.do_step(k as f64 * H, H).unwrap();
    }
    let drained = inst.get_f64(supply).unwrap();
    println!("after 0.4 s of 0–6 bar swings at 20 Hz: supply {drained} bar");
    assert!(drained < SUPPLY - 0.05, "{drained}");
    inst.reset();
    assert_eq!(inst.get_enum(DYNAMICS_VR).unwrap(), level("lag"));
    start(&mut inst, Some("valve"));
    assert!(
        close(inst.get_f64(supply).unwrap(), SUPPLY),
        "the reservoir full again"
    );
    let foot_out = vr(&inst, "foot_pam_pressure_bar");
    assert!(close(inst.get_f64(foot_out).unwrap(), BIAS));
    let again = foot_step(&mut inst, 50);
    let mut fresh = instance("fresh", &Model::default());
    start(&mut fresh, Some("valve"));
    assert_eq!(again, foot_step(&mut fresh, 50), "as a new instance");
}

#[test]
fn a_model_file_with_valve_dynamics_is_the_parameter_set_to_valve() {
    let valve = Model::resolve(None, &["pam.dynamics=\"valve\"".to_string()]).unwrap();
    let mut from_file = instance("file", &valve);
    assert_eq!(from_file.get_enum(DYNAMICS_VR).unwrap(), level("valve"));
    start(&mut from_file, None);
    let mut from_parameter = instance("parameter", &Model::default());
    start(&mut from_parameter, Some("valve"));
    assert_eq!(
        foot_step(&mut from_file, 100),
        foot_step(&mut from_parameter, 100)
    );
    // An FMU exported from it starts the parameter at valve and lists the pressures.
    for version in [FmiVersion::V3, FmiVersion::V2] {
        let xml = model_description(version, &valve.to_toml()).unwrap();
        let line = |name: &str| {
            let key = format!("name=\"{name}\"");
            xml.lines()
                .find(|l| l.contains(&key))
                .unwrap_or_else(|| panic!("{version:?}: no {name}"))
                .to_string()
        };
        let dynamics = line(DYNAMICS);
        assert!(
            dynamics.contains("causality=\"parameter\"")
                && dynamics.contains("declaredType=\"PamDynamics\"")
                && dynamics.contains("start=\"3\""),
            "{dynamics}"
        );
        for name in [
            "foot_pam_pressure_bar",
            "calf_pam_pressure_bar",
            "thigh_pam_pressure_bar",
            "supply_pressure_bar",
        ] {
            let l = line(name);
            assert!(
                l.contains("causality=\"output\"") && l.contains("bar"),
                "{l}"
            );
        }
        assert!(line("foot_pam_pressure_command_bar").contains("set-point"));
        for (name, _) in DYNAMICS_LEVELS {
            assert!(xml.contains(&format!("<Item name=\"{name}\" value=\"{}\"", level(name))));
        }
    }
}

#[test]
fn every_level_is_one_the_model_takes() {
    for (name, _) in DYNAMICS_LEVELS {
        let m = Model::resolve(None, &[format!("{DYNAMICS}=\"{name}\"")]).unwrap();
        assert_eq!(m.pam.dynamics.name(), name);
    }
}
