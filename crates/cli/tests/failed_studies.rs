//! A study none of whose runs succeeded is a failed study (exit code 1, "no run succeeded"
//! with the first failure), not NaN indices or empty distributions with exit code 0; a study
//! with some failed runs succeeds and says how many failed on standard error. A class-H road
//! at 60 km/h throws the leg more than 2 m within a second: every run of it diverges.

mod common;
use common::{kangaroo, scratch, stderr};

fn run(name: &str, args: &[&str]) -> (Option<i32>, String) {
    let out = scratch(name);
    let mut all = args.to_vec();
    all.extend([
        "--duration",
        "1.5",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let o = kangaroo(&all);
    let _ = std::fs::remove_dir_all(out);
    (o.status.code(), stderr(&o))
}

#[test]
fn an_ensemble_whose_every_run_fails_exits_1() {
    let (code, err) = run(
        "all",
        &[
            "ensemble",
            "--road",
            "iso8608:class=H",
            "--count",
            "3",
            "--modes",
            "passive,pid",
        ],
    );
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("no run succeeded: 6 of 6 failed; the first failure: run 0 (seed 1, passive): simulation diverged"),
        "{err}"
    );
}

#[test]
fn an_ensemble_with_some_failed_runs_exits_0_and_counts_them() {
    // A fuzzy gain of 1e200 makes the fuzzy runs overflow; the passive ones are fine.
    let (code, err) = run(
        "some",
        &[
            "--set",
            "fuzzy.k_u.1=1e200",
            "ensemble",
            "--count",
            "2",
            "--modes",
            "passive,fuzzy",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning: 2 of 4 runs failed")
            && err.contains("the first failure: run 1 (seed 1, fuzzy)"),
        "{err}"
    );
}

#[test]
fn a_sensitivity_study_without_a_point_that_succeeded_exits_1() {
    let study = |name: &str, road: &str, param: &str| {
        run(
            name,
            &[
                "sensitivity",
                "--param",
                param,
                "--metric",
                "body_acc_rms_mps2",
                "--road",
                road,
                "--samples",
                "2",
                "--seeds",
                "1",
            ],
        )
    };
    for method in ["morris", "sobol"] {
        let (code, err) = run(
            method,
            &[
                "sensitivity",
                "--param",
                "leg.tyre.stiffness=150000..350000",
                "--metric",
                "body_acc_rms_mps2",
                "--road",
                "iso8608:class=H",
                "--method",
                method,
                "--samples",
                "2",
                "--seeds",
                "1..2",
            ],
        );
        assert_eq!(code, Some(1), "{method}: {err}");
        assert!(
            err.contains("no point succeeded") && err.contains("the first failure: point 0: "),
            "{method}: {err}"
        );
    }
    // Half the points on class H, the second point of each trajectory: no elementary effect
    // can be formed, so the study has no index and fails, saying how many points failed.
    let (code, err) = study("some-points", "iso8608:class=C", "road.class=C,H");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("no sensitivity index could be computed: 2 of 4 points failed")
            && err.contains("point 1: "),
        "{err}"
    );
}

#[test]
fn a_tuning_none_of_whose_points_ran_exits_1_and_writes_no_model() {
    // Regression: every evaluation failed, yet exit 0 and a tuned.toml with a 200-digit gain.
    let out = scratch("tune");
    let o = kangaroo(&[
        "tune",
        "--mode",
        "fuzzy",
        "--param",
        "fuzzy.k_u.1=1e199..1e200",
        "--objective",
        "body_acc_rms_mps2",
        "--train-seeds",
        "1",
        "--validate-seeds",
        "2",
        "--max-evals",
        "3",
        "--duration",
        "1",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("no point succeeded"), "{err}");
    assert!(!out.join("tuned.toml").exists());
    let _ = std::fs::remove_dir_all(out);
}

#[test]
fn a_sensitivity_study_that_computes_no_index_exits_1() {
    // Regression: half the points failed, the rest made no whole trajectory, and the study
    // wrote NaN indices with exit 0.
    let (code, err) = run(
        "no-index",
        &[
            "sensitivity",
            "--param",
            "leg.foot.damping=1e-300..1e300:log",
            "--metric",
            "body_acc_rms_mps2",
            "--samples",
            "2",
            "--seeds",
            "1",
        ],
    );
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("no sensitivity index could be computed"),
        "{err}"
    );
}
