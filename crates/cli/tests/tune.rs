//! `kangaroo tune` end to end, on a tiny budget and short runs: bad flags exit with code 2
//! naming the flag; a tuning writes tune.json and tuned.toml, `simulate --model tuned.toml`
//! reproduces the tuned metrics, and the result does not depend on `--threads`; `--pareto`
//! traces a front whose training objective does not rise as the bound loosens.

mod common;
use common::{kangaroo, scratch};

const PARAM: &str = "skyhook.c_sky=1000..30000:log";

#[test]
fn bad_flags_exit_with_code_2_naming_the_flag() {
    let out = scratch("bad");
    let out = out.to_str().unwrap();
    for (flag, value, says) in [
        (
            "--objective",
            "body_acc_wk_rms",
            "did you mean `body_acc_wk_rms_mps2`",
        ),
        (
            "--constraint",
            "dynamic_tyre_load_rms_n<1.1",
            "expected `METRIC<=BOUND`",
        ),
        ("--validate-seeds", "3..5", "also a training seed"),
        ("--train-seeds", "4..1", "A <= B"),
        ("--mode", "skyhok", "did you mean `skyhook`"),
        ("--max-evals", "0", "at least 1"),
        ("--road", "flat", "not random"),
        (
            "--pareto",
            "dynamic_tyre_load_rms_n<=1.1*passive",
            "at least two bounds",
        ),
        ("--pareto", "dynamic_tyre_load_rms<=1,2", "did you mean"),
        (
            "--pareto",
            "dynamic_tyre_load_rms_n<=1,,2",
            "bound 2 is empty",
        ),
    ] {
        // `--mode` is required: given once, with the bad value or a good one.
        let (mode, other, other_value) = if flag == "--mode" {
            (value, "--threads", "1")
        } else {
            ("skyhook", flag, value)
        };
        let o = kangaroo(&[
            "tune",
            "--param",
            PARAM,
            "--duration",
            "0.2",
            "--mode",
            mode,
            other,
            other_value,
            "--out",
            out,
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.contains(flag) || err.contains(value), "{flag}: {err}");
        assert!(err.contains(says), "{flag} {value}: {err}");
    }
}

fn metric(v: &serde_json::Value, name: &str) -> f64 {
    v.as_array()
        .unwrap()
        .iter()
        .find(|p| p[0] == name)
        .and_then(|p| p[1].as_f64())
        .unwrap()
}

#[test]
fn a_tuning_writes_a_model_that_reproduces_its_metrics_on_any_thread_count() {
    let run = |name: &str, threads: &str| {
        let dir = scratch(name);
        let o = kangaroo(&[
            "tune",
            "--mode",
            "skyhook",
            "--param",
            PARAM,
            "--constraint",
            "dynamic_tyre_load_rms_n<=1.5*passive",
            "--duration",
            "0.5",
            "--train-seeds",
            "1,2",
            "--validate-seeds",
            "3",
            "--max-evals",
            "5",
            "--threads",
            threads,
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ]);
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("tune.json")).unwrap()).unwrap();
        (dir, json, text)
    };
    let (dir, one, text) = run("one", "1");
    let (_, two, _) = run("two", "2");
    assert_eq!(one["evaluations"], two["evaluations"]);
    assert_eq!(one["validation"], two["validation"]);
    let evals = one["evaluations"].as_array().unwrap();
    assert!(!evals.is_empty() && evals.len() <= 5, "{}", evals.len());
    assert!(
        text.contains("validation seeds 3") && text.contains("tuned"),
        "{text}"
    );
    let best = &evals[one["best"].as_u64().unwrap() as usize];
    let tuned_row = &one["validation"][2];
    assert_eq!(tuned_row["system"], "tuned");
    // The best point is no worse on the training seeds than the starting point.
    let start_obj = metric(&one["training"][1]["metrics"], "body_acc_wk_rms_mps2");
    assert!(best["objective"].as_f64().unwrap() <= start_obj + 1e-12);
    // simulate --model tuned.toml on the validation seed gives the tuned row's metrics.
    let sim = scratch("sim");
    let model = dir.join("tuned.toml");
    let o = kangaroo(&[
        "--model",
        model.to_str().unwrap(),
        "simulate",
        "--mode",
        "skyhook",
        "--road",
        "iso8608:class=C,band=paper",
        "--seed",
        "3",
        "--speed",
        "60",
        "--duration",
        "0.5",
        "--out",
        sim.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sim.join("summary.json")).unwrap()).unwrap();
    for name in ["body_acc_wk_rms_mps2", "dynamic_tyre_load_rms_n"] {
        let got = summary["metrics"][name].as_f64().unwrap();
        let want = metric(&tuned_row["metrics"], name);
        assert!(
            (got - want).abs() <= 1e-9 * want.abs().max(1.0),
            "{name}: {got} vs {want}"
        );
    }
    for d in [dir, sim, scratch("two")] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn a_front_loosens_its_bound_without_losing_comfort_on_the_training_seeds() {
    let dir = scratch("pareto");
    let bounds = ["0.98*passive", "1.05*passive", "1.2*passive"];
    let sweep = format!("dynamic_tyre_load_rms_n<={}", bounds.join(","));
    let o = kangaroo(&[
        "tune",
        "--mode",
        "skyhook",
        "--param",
        PARAM,
        "--pareto",
        &sweep,
        "--constraint",
        "dynamic_tyre_load_rms_n<=1.1*passive",
        "--duration",
        "0.5",
        "--train-seeds",
        "1,2",
        "--validate-seeds",
        "3",
        "--max-evals",
        "4",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("--constraint \"dynamic_tyre_load_rms_n<=1.1*passive\" is replaced"),
        "{err}"
    );
    let csv = std::fs::read_to_string(dir.join("pareto.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 2 + bounds.len(), "{csv}");
    assert!(lines[1].starts_with("passive,,"), "{csv}");
    for f in ["pareto.svg", "pareto.png"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    // Each tuning starts from the previous best, which meets the looser bound too, so the best
    // feasible objective on the training seeds cannot rise along the front.
    let (mut previous, mut checked): (Option<(bool, f64)>, usize) = (None, 0);
    for (k, bound) in bounds.iter().enumerate() {
        let sub = dir.join(format!("bound-{}", k + 1));
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(sub.join("tune.json")).unwrap()).unwrap();
        assert!(sub.join("tuned.toml").exists());
        let c = &json["constraints"];
        assert_eq!(c.as_array().unwrap().len(), 1, "{c}");
        assert_eq!(
            c[0]["text"],
            format!("dynamic_tyre_load_rms_n<={bound}"),
            "{c}"
        );
        let best = &json["evaluations"][json["best"].as_u64().unwrap() as usize];
        let (feasible, objective) = (
            best["feasible"].as_bool().unwrap(),
            best["objective"].as_f64().unwrap(),
        );
        if let Some((true, before)) = previous {
            assert!(feasible, "{bound}: the previous best meets it");
            assert!(
                objective <= before + 1e-12,
                "{bound}: {objective} > {before}"
            );
            checked += 1;
        }
        assert!(text.contains(bound), "{text}");
        previous = Some((feasible, objective));
    }
    assert!(checked >= 1, "no bound after a feasible one");
    let _ = std::fs::remove_dir_all(dir);
}
