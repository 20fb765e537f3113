//! One rule for `--threads` on every subcommand that has it: 0 means one per core (the batch
//! pool's convention), a negative count is bad input naming the flag.

mod common;
use common::{kangaroo, scratch, stderr};

/// The subcommands with `--threads`, each as a small run.
fn commands() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        (
            "ensemble",
            vec![
                "ensemble",
                "--count",
                "1",
                "--modes",
                "passive",
                "--duration",
                "0.2",
            ],
        ),
        (
            "sensitivity",
            vec![
                "sensitivity",
                "--param",
                "leg.tyre.stiffness=150000..350000",
                "--metric",
                "body_acc_rms_mps2",
                "--samples",
                "1",
                "--seeds",
                "1",
                "--duration",
                "0.2",
            ],
        ),
        (
            "tune",
            vec![
                "tune",
                "--mode",
                "passive",
                "--param",
                "leg.calf.damping=100..2000",
                "--max-evals",
                "1",
                "--train-seeds",
                "1",
                "--validate-seeds",
                "2",
                "--duration",
                "0.2",
            ],
        ),
        (
            "compare",
            vec!["compare", "--systems", "passive", "--duration", "0.2"],
        ),
        (
            "response",
            vec!["response", "--systems", "quarter-car", "--freqs", "2"],
        ),
        ("frontier", vec!["frontier", "--points", "2"]),
    ]
}

#[test]
fn zero_threads_means_one_per_core_on_every_subcommand() {
    for (name, args) in commands() {
        let out = scratch(name);
        let mut all = args.clone();
        all.extend(["--threads", "0", "--out", out.to_str().unwrap()]);
        if !matches!(name, "compare" | "frontier") {
            all.push("--quiet");
        }
        let o = kangaroo(&all);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let _ = std::fs::remove_dir_all(out);
    }
}

/// `reproduce` is too long to run here: its flags are checked before the output path, so
/// `--threads 0` with an output path that is a file is refused for the path, not the threads
/// (it was refused for the threads).
#[test]
fn reproduce_takes_zero_threads_and_refuses_a_negative_count() {
    let file = scratch("reproduce-file");
    std::fs::write(&file, "").unwrap();
    let o = kangaroo(&[
        "reproduce",
        "--quick",
        "--quiet",
        "--threads",
        "0",
        "--out",
        file.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("is a file") && !err.contains("`threads`"),
        "{err}"
    );
    std::fs::remove_file(file).unwrap();
    for (name, mut args) in commands()
        .into_iter()
        .chain([("reproduce", vec!["reproduce"])])
    {
        args.extend(["--threads", "-1"]);
        let o = kangaroo(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains("--threads"), "{name}: {err}");
    }
}
