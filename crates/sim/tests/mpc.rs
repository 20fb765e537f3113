//! The `mpc` mode: known answers.
//!
//! - Where no bound is reached, the plan's first move is the preview regulator's: with a move
//!   per sample and no soft bounds, `mpc` runs as `preview-lqr` (to the QP's tolerance), the
//!   look-ahead past its horizon included.
//! - A QP limited to one iteration falls back to the last plan, and the run counts it in
//!   `qp_fallback_fraction` (absent for a controller that solves nothing).
//! - Bad `[mpc]` keys are refused, each naming itself.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, RunOutput, Scenario, run_mode};

fn scenario(road: &str, speed_kmh: f64, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        speed_kmh,
        duration,
        record_every: 1,
    }
}

fn model() -> Model {
    let mut m = Model::default();
    m.solver.step = 1e-3;
    m
}

fn get(out: &RunOutput, name: &str) -> f64 {
    out.metrics.get(name).unwrap()
}

#[test]
fn without_a_bound_reached_mpc_is_the_preview_regulator() {
    let mut m = model();
    // 0.3 m at 30 km/h: 36 road velocities known, 16 of them past the 20-sample horizon
    // (valued by the terminal cost).
    m.preview.distance_m = 0.3;
    m.mpc.move_blocks.clear();
    m.mpc.penalty = 0.0;
    m.mpc.weights = m.preview_lqr;
    // A 1.5 mm bump: every command well inside the muscles' ranges.
    let s = scenario("bump:height=0.0015", 30.0, 1.5);
    let mpc = run_mode(&m, &s, Mode::Mpc).unwrap();
    let lqr = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    let range = kangaroo_sim::pam_command_range(&m).unwrap();
    for (i, line) in ["foot", "calf", "thigh"].iter().enumerate() {
        let name = format!("{line}_pam_command_n");
        let (a, b) = (
            mpc.trajectory.channel(&name).unwrap(),
            lqr.trajectory.channel(&name).unwrap(),
        );
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let inside = range[i][0].abs().min(range[i][1]);
        assert!(
            scale > 10.0 && scale < 0.9 * inside,
            "{line}: {scale} N of {inside} N"
        );
        let err = a
            .iter()
            .zip(b)
            .fold(0.0f64, |e, (x, y)| e.max((x - y).abs()));
        assert!(
            err < 1e-4 * scale,
            "{line}: {err} N apart, commands up to {scale} N"
        );
    }
    assert_eq!(get(&mpc, "qp_fallback_fraction"), 0.0);
    assert!(get(&lqr, "qp_fallback_fraction").is_nan());
}

#[test]
fn an_iteration_limit_falls_back_and_is_counted() {
    let mut m = model();
    m.mpc.max_iterations = 1;
    let out = run_mode(
        &m,
        &scenario("iso8608:class=C,band=paper,seed=2", 60.0, 0.5),
        Mode::Mpc,
    )
    .unwrap();
    let f = get(&out, "qp_fallback_fraction");
    assert!(f > 0.9, "{f}");
    m.mpc.max_iterations = 50;
    let out = run_mode(
        &m,
        &scenario("iso8608:class=C,band=paper,seed=2", 60.0, 0.5),
        Mode::Mpc,
    )
    .unwrap();
    assert_eq!(get(&out, "qp_fallback_fraction"), 0.0);
}

#[test]
fn bad_mpc_keys_name_themselves() {
    for (set, key) in [
        ("mpc.horizon=0", "mpc.horizon"),
        ("mpc.move_blocks=[1,2]", "mpc.move_blocks"),
        ("mpc.move_blocks=[0,20]", "mpc.move_blocks"),
        ("mpc.deflection_min_m=0.01", "mpc.deflection_min_m"),
        ("mpc.deflection_max_m=-0.01", "mpc.deflection_max_m"),
        ("mpc.soft_every=0", "mpc.soft_every"),
        ("mpc.penalty=-1", "mpc.penalty"),
        ("mpc.max_iterations=0", "mpc.max_iterations"),
        ("mpc.weights.force_weight=0", "mpc.weights.force_weight"),
        ("mpc.horizon=201", "mpc.horizon"),
        (
            "mpc.move_blocks=[9223372036854775807,9223372036854775807,22]",
            "mpc.move_blocks",
        ),
        ("mpc.penalty=1e18", "mpc.penalty"),
        ("mpc.deflection_max_m=1e9", "mpc.deflection_max_m"),
    ] {
        let e = Model::resolve(None, &[set.to_string()])
            .unwrap_err()
            .to_string();
        assert!(e.contains(key), "{set}: {e}");
    }
}

#[test]
fn weights_the_riccati_equation_cannot_take_name_the_weights() {
    let mut m = model();
    m.mpc.weights.acc_weight = 1e30;
    let e = run_mode(&m, &scenario("flat", 60.0, 0.1), Mode::Mpc)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("mpc.weights") && e.contains("acc_weight 1e30"),
        "{e}"
    );
}
