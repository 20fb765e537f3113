//! What a first-time user hit, one regression test per item: crashes on large inputs, runs that
//! were nonsense but exited 0, flags that could not take negative values, output paths with
//! different exit codes, measured roads that ran off their end in silence.

mod common;
use common::{kangaroo, scratch, stderr};

use std::process::{Command, Output};

/// The `summary.json` that a run wrote into `dir`.
fn summary_of(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Exit code 2 and a message that contains every one of `words`.
fn refused(o: &Output, words: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for w in words {
        assert!(err.contains(w), "`{w}` missing from: {err}");
    }
}

#[test]
fn a_long_duration_is_refused_up_front_with_the_limit_and_the_fix() {
    // Was: "memory allocation of 30400000304 bytes failed", exit 134.
    let o = kangaroo(&["simulate", "--duration", "100000"]);
    refused(&o, &["--duration", "5000000 rows", "--record-every 20"]);
    // The fix it names is accepted by the check.
    let o = kangaroo(&["simulate", "--duration", "100000", "--record-every", "0"]);
    refused(&o, &["--record-every"]);
}

#[test]
fn a_road_profile_with_too_many_rows_is_refused() {
    let out = scratch("road-rows");
    let o = kangaroo(&[
        "road",
        "--duration",
        "100000",
        "--dt",
        "1e-6",
        "--out",
        out.join("r.csv").to_str().unwrap(),
    ]);
    refused(&o, &["--dt", "10000000 rows"]);
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn negative_numbers_reach_the_range_check() {
    // Was: "unexpected argument '-6' found".
    for (cmd, flag, value) in [
        ("simulate", "--speed", "-60"),
        ("simulate", "--duration", "-0.5"),
        ("road", "--speed", "-60"),
        ("road", "--duration", "-1"),
        ("ensemble", "--speed", "-60"),
    ] {
        let o = kangaroo(&[cmd, flag, value, "--out", "/nonexistent-never-written"]);
        refused(&o, &[flag, value]);
        assert!(
            !stderr(&o).contains("unexpected argument"),
            "{}",
            stderr(&o)
        );
    }
    for (cmd, flag) in [
        ("simulate", "--seed"),
        ("ensemble", "--count"),
        ("road", "--seed"),
    ] {
        let o = kangaroo(&[cmd, flag, "-3"]);
        refused(&o, &[flag, "-3"]);
        assert!(
            !stderr(&o).contains("unexpected argument"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn an_output_path_under_a_file_is_bad_input_for_every_subcommand() {
    let dir = scratch("outfile");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let under = file.join("sub");
    let under = under.to_str().unwrap();
    for args in [
        vec!["simulate", "--duration", "0.01", "--out", under],
        vec![
            "road",
            "--duration",
            "0.1",
            "--out",
            &format!("{under}/r.csv"),
        ],
        vec![
            "ensemble",
            "--count",
            "1",
            "--duration",
            "0.1",
            "--out",
            under,
        ],
        vec!["reproduce", "--quick", "--out", under],
    ] {
        let o = kangaroo(&args);
        refused(&o, &["--out"]);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn modes_are_read_in_any_case_and_a_typo_gets_a_suggestion() {
    let out = scratch("mode-case");
    let o = kangaroo(&[
        "simulate",
        "--mode",
        "Fuzzy",
        "--duration",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = kangaroo(&["simulate", "--mode", "fuzy"]);
    refused(&o, &["--mode", "did you mean `fuzzy`"]);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn simulate_takes_a_seed_and_echoes_the_road_as_typed() {
    let out = scratch("seed");
    let run = |seed: &str| {
        let o = kangaroo(&[
            "simulate",
            "--road",
            "iso8608:class=C",
            "--seed",
            seed,
            "--duration",
            "0.2",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read_to_string(out.join("trajectory.csv")).unwrap()
    };
    assert_ne!(run("1"), run("2"), "the seed changes the road");
    // A seed on a road that is not random is ignored with a note, as `seed=` in the spec is,
    // so that one loop over seeds drives every road.
    let o = kangaroo(&[
        "simulate",
        "--road",
        "sine",
        "--seed",
        "2",
        "--duration",
        "0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("--seed 2 is ignored: a `sine` road is not random"));
    let o = kangaroo(&[
        "simulate",
        "--road",
        "sine:amplitude=0.01,frequency=1.5",
        "--duration",
        "0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    let text = stdout(&o);
    assert!(text.contains("sine:amplitude=0.01,frequency=1.5"), "{text}");
    assert!(
        text.contains("time-based") && !text.contains("km/h"),
        "{text}"
    );
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn an_unstable_start_is_refused_unless_allowed_and_then_flagged() {
    // Was: the body pitched to −59° and fell 0.175 m, exit 0, printing only an RMS.
    let out = scratch("unstable");
    let o = kangaroo(&[
        "--set",
        "variant.body=vertical_pitch",
        "simulate",
        "--road",
        "bump",
        "--duration",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(
        &o,
        &["not a static equilibrium", "unstable", "--allow-unstable"],
    );
    assert!(!out.join("summary.json").exists());
    let o = kangaroo(&[
        "--set",
        "variant.body=vertical_pitch",
        "simulate",
        "--road",
        "bump",
        "--duration",
        "0.2",
        "--allow-unstable",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("warning: the start"), "{}", stderr(&o));
    let s = summary_of(&out);
    assert_eq!(s["start"]["stable"], false);
    assert_eq!(s["warnings"].as_array().unwrap().len(), 1);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn an_unphysical_tyre_is_refused_with_the_bound() {
    // Was: accepted, with a static tyre deflection of 4983 m.
    let o = kangaroo(&["--set", "leg.tyre.stiffness=1", "simulate"]);
    refused(&o, &["leg.tyre.stiffness", "at least 49835 N/m", "0.1 m"]);
}

#[test]
fn a_muscle_that_would_rest_outside_its_stroke_is_refused() {
    let out = scratch("stroke-rest");
    let o = kangaroo(&[
        "--set",
        "pam.thigh.nominal_length=0.3",
        "simulate",
        "--mode",
        "skyhook",
        "--out",
        out.to_str().unwrap(),
    ]);
    refused(&o, &["pam.thigh.nominal_length", "contraction"]);
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn the_console_summary_shows_stop_contacts_and_lift_off() {
    let out = scratch("events");
    let o = kangaroo(&[
        "simulate",
        "--road",
        "sine:amplitude=0.5",
        "--duration",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("bump stops: theta"), "{text}");
    assert!(text.contains("tyre lift-offs:"), "{text}");
    let s = summary_of(&out);
    assert!(s["events"]["airborne_time_s"].as_f64().unwrap() > 0.0);
    assert!(s["events"].get("lift_off_time_s").is_none());
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn summary_carries_its_provenance() {
    let out = scratch("provenance");
    let o = kangaroo(&[
        "simulate",
        "--duration",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary_of(&out);
    let p = &s["provenance"];
    assert!(p["tool"].as_str().unwrap().starts_with("kangaroo "));
    assert!(p["date_utc"].as_str().unwrap().ends_with('Z'));
    assert_eq!(p["model_fingerprint"].as_str().unwrap().len(), 16);
    let args: Vec<&str> = p["command_line"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(&args[1..3], &["simulate", "--duration"]);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_measured_road_driven_past_its_end_is_refused_unless_extended() {
    // Was: a 100 m profile driven for 250 m was frozen at its last height from t = 4 s.
    let dir = scratch("measured");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("p.csv");
    let mut text = String::from("x_m,z_mm\n");
    for i in 0..=100 {
        text.push_str(&format!("{i},{}\n", 10.0 * (i as f64 * 0.3).sin()));
    }
    std::fs::write(&csv, text).unwrap();
    let road = format!("measured:file={}", csv.display());
    let out = dir.join("out");
    let run = |road: &str| {
        kangaroo(&[
            "simulate",
            "--road",
            road,
            "--speed",
            "90",
            "--duration",
            "10",
            "--record-every",
            "100",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    refused(&run(&road), &["covers 100 m", "extend=hold", "at most 4"]);
    for extend in ["hold", "repeat"] {
        let o = run(&format!("{road},extend={extend}"));
        assert!(o.status.success(), "{extend}: {}", stderr(&o));
    }
    // The profile is identified by its content in the provenance.
    let s = summary_of(&out);
    let input = &s["provenance"]["input_files"][0];
    assert_eq!(input["path"], csv.to_str().unwrap());
    assert_eq!(
        input["bytes"].as_u64(),
        Some(std::fs::metadata(&csv).unwrap().len())
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_model_output_loads_back_through_model() {
    // Was: only plain `model` output loaded; `--resolved`, JSON and summary.json did not.
    let dir = scratch("model-back");
    std::fs::create_dir_all(&dir).unwrap();
    let sets = ["--set", "leg.tyre.stiffness=210000"];
    let reference = kangaroo(&[sets[0], sets[1], "model"]);
    assert!(reference.status.success());
    for (name, args) in [
        ("resolved.toml", vec!["model", "--resolved"]),
        ("model.json", vec!["model", "--format", "json"]),
        (
            "resolved.json",
            vec!["model", "--resolved", "--format", "json"],
        ),
    ] {
        let mut all = vec![sets[0], sets[1]];
        all.extend(&args);
        let o = kangaroo(&all);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let path = dir.join(name);
        std::fs::write(&path, &o.stdout).unwrap();
        let back = kangaroo(&["--model", path.to_str().unwrap(), "model"]);
        assert!(back.status.success(), "{name}: {}", stderr(&back));
        assert_eq!(stdout(&back), stdout(&reference), "{name}");
    }
    let resolved = String::from_utf8(kangaroo(&["model", "--resolved"]).stdout).unwrap();
    assert!(
        resolved.contains("tyre_deflection_m = 0.0249174  # [m]"),
        "{resolved}"
    );
    assert!(
        resolved.contains("stiffness = 200000.0  # [N/m]"),
        "{resolved}"
    );
    // The model block of summary.json, extracted, is a model file too.
    let out = dir.join("run");
    let o = kangaroo(&[
        sets[0],
        sets[1],
        "simulate",
        "--duration",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary_of(&out);
    let block = dir.join("block.json");
    std::fs::write(&block, s["model"].to_string()).unwrap();
    let back = kangaroo(&["--model", block.to_str().unwrap(), "model"]);
    assert_eq!(stdout(&back), stdout(&reference));
    // Times in the trajectory are short: 0.009, not 0.009000000000000001.
    let csv = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    assert!(csv.lines().nth(10).unwrap().starts_with("0.009,"), "{csv}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn modes_tables_explain_real_and_unstable_roots() {
    // Was: bare ±1.0000 damping ratios and NaN frequencies, no units on the eigenvalues.
    let o = kangaroo(&["modes", "--all"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(!text.contains("NaN") && !text.contains("1.0000 "), "{text}");
    assert!(
        text.contains("real root, GROWS") && text.contains("folds"),
        "{text}"
    );
    assert!(text.contains("stiffness eigenvalues [N/m"), "{text}");
    assert_eq!(text.matches("(default)").count(), 1, "{text}");
}

#[test]
fn ensembles_carry_their_provenance() {
    let out = scratch("ens-provenance");
    let o = kangaroo(&[
        "ensemble",
        "--count",
        "1",
        "--duration",
        "0.05",
        "--modes",
        "passive",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("provenance.json")).unwrap())
            .unwrap();
    assert_eq!(p["command_line"][1], "ensemble");
    assert!(p["model_fingerprint"].is_string() && p["date_utc"].is_string());
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn summary_gives_the_dynamic_part_of_every_force() {
    let out = scratch("dynamic");
    let o = kangaroo(&[
        "simulate",
        "--road",
        "bump",
        "--duration",
        "1.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary_of(&out);
    let absolute = &s["channels"]["tyre_force_n"];
    let dynamic = &s["dynamic_forces"]["tyre_force_n"];
    let static_load = s["equilibrium"]["preloads"]["tyre"].as_f64().unwrap();
    for k in ["min", "max", "mean"] {
        let (a, d) = (absolute[k].as_f64().unwrap(), dynamic[k].as_f64().unwrap());
        assert!((a - static_load - d).abs() < 1e-6, "{k}: {a} vs {d}");
    }
    assert!(dynamic["rms"].as_f64().unwrap() > 100.0);
    for line in ["foot_force_n", "calf_force_n", "thigh_force_n"] {
        assert!(
            s["dynamic_forces"][line]["rms"].as_f64().unwrap() > 0.0,
            "{line}"
        );
    }
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn simulate_takes_the_output_lock_too() {
    // Was: two `simulate` runs, or a `simulate` inside a running ensemble's directory, both
    // wrote the same directory and exited 0.
    let out = scratch("sim-lock");
    let first = Command::new(env!("CARGO_BIN_EXE_kangaroo"))
        .args([
            "simulate",
            "--road",
            "iso8608:class=C",
            "--duration",
            "200",
            "--record-every",
            "1000",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let lock = out.join(".kangaroo.lock");
    let start = std::time::Instant::now();
    while !lock.exists() {
        assert!(start.elapsed().as_secs() < 60, "no lock taken");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let o = kangaroo(&[
        "simulate",
        "--duration",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    let mut first = first;
    first.kill().ok();
    first.wait().ok();
    refused(&o, &["in use by another kangaroo process"]);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn decimated_records_are_bounded_and_flagged() {
    // Was: --record-every 5000 on a 3 s run recorded one row and reported an RMS of 0.
    let out = scratch("decimated");
    let o = kangaroo(&[
        "simulate",
        "--road",
        "bump",
        "--duration",
        "3",
        "--record-every",
        "5000",
    ]);
    refused(&o, &["--record-every", "3000 controller samples"]);
    let o = kangaroo(&[
        "simulate",
        "--road",
        "bump",
        "--duration",
        "1",
        "--record-every",
        "10",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("one per 10 controller samples"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_muscle_driven_outside_its_stroke_is_flagged() {
    // Was: the thigh line stretched 48 % past the muscle's relaxed length without a word.
    let out = scratch("stroke");
    let o = kangaroo(&[
        "simulate",
        "--mode",
        "bias",
        "--road",
        "bump",
        "--duration",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("outside its working stroke"),
        "{}",
        stderr(&o)
    );
    let s = summary_of(&out);
    let thigh = &s["events"]["pams"][2];
    assert!(thigh["outside_stroke_s"].as_f64().unwrap() > 0.0);
    assert!(thigh["contraction_range"][0].as_f64().unwrap() < 0.0);
    // The bias baseline holds the bias pressure.
    for p in s["events"]["pams"].as_array().unwrap() {
        assert_eq!(p["max_pressure_bar"].as_f64(), Some(3.0), "{p}");
    }
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn ensemble_refuses_what_it_would_only_fail_later() {
    // Was: a grid value the leg cannot carry became `run_failed` rows, exit 0, no reason.
    let out = scratch("ens-grid");
    let base = ["ensemble", "--count", "1", "--duration", "0.1", "--out"];
    let run = |extra: &[&str]| {
        let mut a: Vec<&str> = base.to_vec();
        a.push(out.to_str().unwrap());
        a.extend(extra);
        kangaroo(&a)
    };
    refused(
        &run(&["--grid", "leg.tyre.stiffness=150000,250"]),
        &["--grid", "value `250`", "at least"],
    );
    refused(
        &run(&["--grid", "leg.tyre.stiffness=150000,150000"]),
        &["listed twice"],
    );
    refused(
        &run(&["--modes", "passive,fuzy"]),
        &["skyhook", "did you mean `fuzzy`"],
    );
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn output_files_of_fuzzy_and_fis_are_checked_up_front() {
    // Was: exit 1 after writing the first file.
    let dir = scratch("fis-out");
    std::fs::create_dir_all(&dir).unwrap();
    let fis = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/fis/examples/matlab/tipper.fis"
    );
    let o = kangaroo(&[
        "fis",
        "surface",
        fis,
        "--points",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    refused(&o, &["--out", "is a directory"]);
    let s1 = dir.join("s1.csv");
    std::fs::write(dir.join("a-file"), "x").unwrap();
    let o = kangaroo(&[
        "fuzzy",
        "--surface",
        s1.to_str().unwrap(),
        "--export-fis",
        dir.join("a-file/x.fis").to_str().unwrap(),
    ]);
    refused(&o, &["--export-fis"]);
    assert!(!s1.exists(), "nothing is written before the check");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_whole_summary_loads_as_the_model_it_ran() {
    let out = scratch("summary-model");
    let o = kangaroo(&[
        "--set",
        "leg.tyre.damping=600",
        "simulate",
        "--duration",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = out.join("summary.json");
    let back = kangaroo(&["--model", summary.to_str().unwrap(), "model"]);
    assert!(back.status.success(), "{}", stderr(&back));
    let want = kangaroo(&["--set", "leg.tyre.damping=600", "model"]);
    assert_eq!(stdout(&back), stdout(&want));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_mistyped_choice_names_the_key_the_choices_and_the_nearest() {
    // Was: "model: unknown variant `revolut`, expected `fixed` or `revolute`".
    let o = kangaroo(&["--set", "variant.metatarsal=revolut", "modes"]);
    refused(
        &o,
        &[
            "`variant.metatarsal` = revolut",
            "fixed, revolute",
            "did you mean `revolute`",
        ],
    );
    let o = kangaroo(&["--set", "skyhook.velocity=measure", "modes"]);
    refused(&o, &["skyhook.velocity", "did you mean `measured`"]);
}

#[test]
fn fis_eval_says_how_many_points_were_clamped() {
    let dir = scratch("fis-clamp");
    std::fs::create_dir_all(&dir).unwrap();
    let pts = dir.join("p.csv");
    std::fs::write(&pts, "service,food\n-5,20\n5,5\n").unwrap();
    let fis = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/fis/examples/matlab/tipper.fis"
    );
    let o = kangaroo(&["fis", "eval", fis, "--input", pts.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("1 of 2 points lie outside"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_ensemble_with_an_unstable_grid_point_is_refused_unless_allowed() {
    let out = scratch("ens-unstable");
    let args = |extra: &[&str]| {
        let mut a = vec![
            "ensemble",
            "--count",
            "1",
            "--duration",
            "0.05",
            "--modes",
            "passive",
            "--quiet",
            "--grid",
            "variant.body=vertical,vertical_pitch",
            "--out",
        ];
        a.push(out.to_str().unwrap());
        a.extend(extra);
        kangaroo(&a)
    };
    refused(
        &args(&[]),
        &["--grid `variant.body=vertical_pitch`", "--allow-unstable"],
    );
    let o = args(&["--allow-unstable"]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn global_options_on_both_sides_of_the_subcommand_all_apply_in_order() {
    // Was: the overrides before the subcommand were dropped without a word when the
    // subcommand had its own.
    let o = kangaroo(&[
        "--set",
        "leg.body.mass=500",
        "--set=fuzzy.k_u.1=-80",
        "model",
        "--format",
        "json",
        "--set",
        "solver.step=0.001",
        "--set",
        "leg.body.mass=510",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(m["leg"]["body"]["mass"], 510.0, "the later override wins");
    assert_eq!(m["fuzzy"]["k_u"][1], -80.0);
    assert_eq!(m["solver"]["step"], 0.001);
    let file = scratch("two-models");
    std::fs::create_dir_all(&file).unwrap();
    let a = file.join("a.toml");
    std::fs::write(&a, "[leg.body]\nmass = 400.0\n").unwrap();
    let a = a.to_str().unwrap();
    let o = kangaroo(&["--model", a, "model", "--model", a]);
    refused(&o, &["--model is given 2 times", "--set"]);
    let o = kangaroo(&[
        "--model",
        a,
        "model",
        "--format",
        "json",
        "--set",
        "solver.step=0.001",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(m["leg"]["body"]["mass"], 400.0);
    assert_eq!(m["solver"]["step"], 0.001);
}
