//! One limit on the size of every study (`sensitivity` by either method, `ensemble`, `tune`):
//! a study of more runs than it is refused at once with exit code 2, the product that makes
//! it, the limit and what to change, before anything is allocated or run; and a Sobol' base
//! sample that is not a power of two is refused with the nearest that are.

mod common;
use common::{kangaroo, scratch, stderr};
use std::time::{Duration, Instant};

/// Runs `args` with `--out` in a scratch directory; its exit code, its standard error and
/// how long it took. The directory must not have been made.
fn refused(name: &str, args: &[&str]) -> (Option<i32>, String, Duration) {
    let out = scratch(name);
    let mut all = args.to_vec();
    all.extend(["--quiet", "--out", out.to_str().unwrap()]);
    let started = Instant::now();
    let o = kangaroo(&all);
    let took = started.elapsed();
    assert!(
        !out.exists(),
        "{args:?}: a refused study made its directory"
    );
    (o.status.code(), stderr(&o), took)
}

#[test]
fn morris_sample_counts_beyond_the_limit_exit_2_at_once_naming_the_product() {
    for (samples, runs) in [
        ("18446744073709551615", "110680464442257309690"),
        ("1000000000", "6000000000"),
        ("100000000", "600000000"),
    ] {
        let (code, err, took) = refused(
            "morris",
            &[
                "sensitivity",
                "--param",
                "leg.tyre.stiffness=150000..350000",
                "--metric",
                "body_acc_rms_mps2",
                "--method",
                "morris",
                "--samples",
                samples,
            ],
        );
        assert_eq!(code, Some(2), "{samples}: {err}");
        assert!(
            err.contains(&format!(
                "--samples `{samples}`: --samples × (parameters + 1) × seeds = {samples} × 2 × 3 = {runs} runs"
            )) && err.contains("10000000")
                && err.contains("give fewer trajectories"),
            "{samples}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(took < Duration::from_secs(5), "{samples}: {took:?}");
    }
}

#[test]
fn sobol_ensemble_and_tune_beyond_the_limit_exit_2_naming_the_product() {
    let cases: [(&str, Vec<&str>, &str); 3] = [
        (
            "sobol",
            vec![
                "sensitivity",
                "--param",
                "leg.tyre.stiffness=150000..350000",
                "--param",
                "leg.tyre.mass=30..50",
                "--metric",
                "body_acc_rms_mps2",
                "--method",
                "sobol",
                "--samples",
                "65536",
                "--seeds",
                "1..100",
            ],
            "--samples × (parameters + 2) × seeds = 65536 × 4 × 100 = 26214400 runs",
        ),
        (
            "ensemble",
            vec!["ensemble", "--count", "18446744073709551615"],
            "--count × modes × grid points = 18446744073709551615 × 3 × 1 = 55340232221128654845 runs",
        ),
        (
            "tune",
            vec![
                "tune",
                "--mode",
                "pid",
                "--param",
                "pid.foot.kp=20..2000:log",
                "--max-evals",
                "9223372036854775807",
            ],
            "bounds × (--max-evals + 1) × training seeds + bounds × 3 × (training + validation seeds) = 1 × 9223372036854775808 × 4 + 1 × 3 × 10",
        ),
    ];
    for (name, args, product) in cases {
        let (code, err, took) = refused(name, &args);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(
            err.contains(product) && err.contains("more than the 10000000"),
            "{name}: {err}"
        );
        assert!(took < Duration::from_secs(5), "{name}: {took:?}");
    }
}

#[test]
fn a_sobol_base_sample_not_a_power_of_two_exits_2_with_the_nearest() {
    let (code, err, _) = refused(
        "pow2",
        &[
            "sensitivity",
            "--param",
            "leg.tyre.stiffness=150000..350000",
            "--metric",
            "body_acc_rms_mps2",
            "--method",
            "sobol",
            "--samples",
            "3",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--samples `3`") && err.contains("power of two") && err.contains("2 and 4"),
        "{err}"
    );
}
