//! The half car from the command line: `--vehicle half-car modes` (the verdict per corner
//! variant), `simulate` (its trajectory and summary, the library's run), `vehicle-study` (its
//! files), and the commands that run one leg refusing a vehicle.

mod common;
use common::{kangaroo, scratch, stderr};

#[test]
fn modes_of_the_half_car_give_the_verdict_of_every_corner_variant() {
    let out = kangaroo(&["--vehicle", "half-car", "modes", "--all", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let variants = v.as_array().unwrap();
    assert_eq!(variants.len(), 4);
    let stable: Vec<bool> = variants
        .iter()
        .map(|v| v["stable"].as_bool().unwrap())
        .collect();
    assert_eq!(stable, [true, false, false, false]);
    let kinds: Vec<&str> = variants[0]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["kind"].as_str().unwrap())
        .collect();
    for k in ["bounce", "pitch", "front wheel hop", "rear wheel hop"] {
        assert!(kinds.contains(&k), "{kinds:?}");
    }
    // A folding variant says what would hold it.
    assert!(!variants[1]["needed"].as_array().unwrap().is_empty());
    // The table form names the verdict.
    let text = kangaroo(&["--vehicle", "half-car", "modes"]);
    let text = String::from_utf8_lossy(&text.stdout).into_owned();
    assert!(
        text.contains("stable: the legs hold the pitching body"),
        "{text}"
    );
    assert!(text.contains("pitch/bounce"), "{text}");
}

#[test]
fn simulate_of_the_half_car_writes_the_run_of_the_library() {
    let dir = scratch("half-car-run");
    let out = kangaroo(&[
        "--vehicle",
        "half-car",
        "simulate",
        "--road",
        "iso8608:class=C,band=paper",
        "--seed",
        "3",
        "--speed",
        "60",
        "--duration",
        "0.5",
        "--seat-x",
        "-0.4",
        "--record-every",
        "5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        kangaroo_sim::VEHICLE_COLUMNS.join(",")
    );
    assert_eq!(lines.count(), 101, "every fifth of 501 samples");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["mode"], "passive");
    assert_eq!(summary["seat"]["x_m"], -0.4);
    // The library's run of the same model, road and seat.
    let model = kangaroo_sim::Model::resolve_vehicle(None, &[], true).unwrap();
    let scenario = kangaroo_sim::Scenario {
        road: kangaroo_road::RoadSpec::parse("iso8608:class=C,band=paper,seed=3").unwrap(),
        speed_kmh: 60.0,
        duration: 0.5,
        record_every: 5,
    };
    let seat = kangaroo_sim::Seat {
        x_m: -0.4,
        z_m: 0.3,
    };
    let run =
        kangaroo_sim::run_vehicle(&model, &scenario, seat, kangaroo_sim::VehicleMode::Passive)
            .unwrap();
    for (name, v) in &run.metrics {
        assert_eq!(summary["metrics"][name].as_f64(), Some(*v), "{name}");
    }
    // Under the regulator with the wheelbase preview: the library's run of that mode.
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "simulate",
        "--mode",
        "preview-lqr",
        "--road",
        "iso8608:class=C,band=paper",
        "--seed",
        "3",
        "--speed",
        "60",
        "--duration",
        "0.5",
        "--record-every",
        "5",
        "--seat-x",
        "-0.4",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let active: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(active["mode"], "preview-lqr");
    // Under control the actuators' forces follow the vehicle's channels.
    let header = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let header = header.lines().next().unwrap().to_string();
    assert!(
        header.starts_with(&kangaroo_sim::VEHICLE_COLUMNS.join(","))
            && header.ends_with(",rear_foot_force_n,rear_calf_force_n,rear_thigh_force_n"),
        "{header}"
    );
    let run = kangaroo_sim::run_vehicle(
        &model,
        &scenario,
        seat,
        kangaroo_sim::VehicleMode::PreviewLqr,
    )
    .unwrap();
    assert!(run.metric("actuator_force_rms_n").unwrap() > 0.0);
    for (name, v) in &run.metrics {
        assert_eq!(active["metrics"][name].as_f64(), Some(*v), "{name}");
    }
    // A half car's output is not the quarter leg's: animate and plot say so.
    for cmd in ["animate", "plot"] {
        let o = kangaroo(&[cmd, dir.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{cmd}");
        assert!(stderr(&o).contains("half car"), "{cmd}: {}", stderr(&o));
    }
    // Both tyres start on the road's start: level here, so no warning; a random road that
    // starts off level under both is warned of.
    let first: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(first[1], first[2], "both tyres start on the road's start");
    let warned = |summary: &serde_json::Value| {
        summary["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains("the road starts at"))
    };
    assert_eq!(warned(&summary), first[1].abs() > 1e-3);
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "simulate",
        "--road",
        "iso8608:class=D,seed=1",
        "--duration",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let off: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(warned(&off), "{}", off["warnings"]);
    // A bump deep enough to drive the legs far into their stops is warned of, stop by stop.
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "simulate",
        "--road",
        "bump:height=0.3",
        "--speed",
        "60",
        "--duration",
        "1.5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let deep: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let stops: Vec<&str> = deep["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|w| w.as_str())
        .filter(|w| w.starts_with("bump stop theta"))
        .collect();
    assert!(
        stops.iter().any(|w| w.contains("_front")) && stops.iter().any(|w| w.contains("_rear")),
        "{stops:?}"
    );
    // A half car that folds is refused, and run with --allow-unstable says why in its summary.
    let folding = [
        "--vehicle",
        "half-car",
        "--set",
        "vehicle.front.wheel=free_x",
        "simulate",
        "--duration",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
    ];
    let o = kangaroo(&folding);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--allow-unstable"), "{}", stderr(&o));
    let mut allowed = folding.to_vec();
    allowed.push("--allow-unstable");
    let o = kangaroo(&allowed);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(
        summary["warnings"][0]
            .as_str()
            .unwrap()
            .contains("not stable"),
        "{}",
        summary["warnings"]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_vehicle_study_writes_its_tables() {
    let dir = scratch("study");
    let out = kangaroo(&[
        "vehicle-study",
        "--seeds",
        "1,2",
        "--duration",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(dir.join("vehicle_study.csv")).unwrap();
    for system in [
        "the model's half car",
        "conventional half car",
        "quarter leg",
    ] {
        assert!(
            csv.contains(&format!("{system},body_acc_wk_rms_mps2,")),
            "{csv}"
        );
    }
    assert!(csv.contains("the model's half car,seat_vibration_total_mps2,"));
    assert!(csv.contains("the model's half car, pid,actuator_force_rms_n,"));
    // A strut at one axle: the quarter modes at each corner are left out, the rest run.
    let struts = scratch("study-strut");
    let out = kangaroo(&[
        "--set",
        "vehicle.rear.kind=conventional",
        "vehicle-study",
        "--seeds",
        "1",
        "--duration",
        "0.5",
        "--out",
        struts.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(struts.join("vehicle_study.csv")).unwrap();
    assert!(csv.contains("the model's half car, preview-lqr,") && !csv.contains(", pid,"));
    let _ = std::fs::remove_dir_all(&struts);
    for f in [
        "vehicle_modes.csv",
        "vehicle_study.json",
        "vehicle_study.md",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_vehicle_input_is_refused_with_the_key_and_exit_code_2() {
    for (args, names) in [
        (vec!["vehicle-study", "--seat-x", "10"], "--seat-x"),
        (vec!["vehicle-study", "--seat-z", "nan"], "--seat-z"),
        (vec!["vehicle-study", "--road", "iso8608:class=Z"], "--road"),
        (vec!["vehicle-study", "--speed", "0"], "--speed"),
        (vec!["vehicle-study", "--duration", "0"], "--duration"),
        (
            vec![
                "--set",
                "vehicle.front.metatarsal=revolute",
                "vehicle-study",
            ],
            "folds",
        ),
        (
            vec![
                "--vehicle",
                "half-car",
                "ensemble",
                "--count",
                "1",
                "--modes",
                "passive,mpc",
            ],
            "--modes",
        ),
        (
            vec![
                "--set",
                "vehicle.front.metatarsal=revolute",
                "ensemble",
                "--count",
                "1",
            ],
            "fold",
        ),
        (
            vec![
                "--set",
                "vehicle.rear.kind=conventional",
                "ensemble",
                "--count",
                "1",
                "--modes",
                "passive,pid",
            ],
            "vehicle.rear.kind",
        ),
        (
            vec![
                "ensemble",
                "--count",
                "1",
                "--grid",
                "vehicle.body_mass=900,950",
            ],
            "--vehicle half-car",
        ),
        (
            vec![
                "--set",
                "vehicle.body_mass=1000",
                "sensitivity",
                "--param",
                "leg.foot.damping=1000..3000",
                "--metric",
                "suspension_deflection_rms_m",
            ],
            "seat_vibration_total_mps2",
        ),
        (
            vec![
                "--vehicle",
                "half-car",
                "tune",
                "--mode",
                "mpc",
                "--param",
                "leg.foot.damping=1000..3000",
            ],
            "--mode",
        ),
        (vec!["vehicle-study", "--duration", "1e5"], "--duration"),
        (
            vec!["--set", "vehicle.pitch_inertia=1e20", "modes"],
            "vehicle.pitch_inertia",
        ),
        (
            vec!["--set", "vehicle.cg_height_m=-2.5", "modes"],
            "vehicle.cg_height_m",
        ),
        (
            vec![
                "--set",
                "vehicle.front.kind=conventional",
                "--set",
                "vehicle.front.stiffness=3000",
                "modes",
            ],
            "vehicle.front.stiffness",
        ),
        (
            vec!["--set", "vehicle.front.unsprung_mass=nan", "modes"],
            "vehicle.front.unsprung_mass",
        ),
        (
            vec!["--set", "vehicle.cg_to_front_m=2.6", "modes"],
            "vehicle.cg_to_front_m",
        ),
        (
            vec!["--set", "vehicle.pitch_inertia=-1", "vehicle-study"],
            "vehicle.pitch_inertia",
        ),
        (
            vec!["--vehicle", "half-car", "simulate", "--mode", "mpc"],
            "`--mode` = mpc",
        ),
        (
            vec!["--vehicle", "half-car", "simulate", "--seat-x", "9"],
            "--seat-x",
        ),
        (
            vec!["--vehicle", "half-car", "simulate", "--plot"],
            "--plot",
        ),
        (vec!["simulate", "--seat-z", "0.3"], "--seat-x/--seat-z"),
        (
            vec!["--vehicle", "half-car", "response", "--amplitude", "0.02"],
            "--amplitude",
        ),
        (
            vec!["--vehicle", "half-car", "response", "--freqs", "2,-1"],
            "--freqs",
        ),
        (vec!["response", "--speed", "30"], "--speed"),
        (
            vec![
                "--vehicle",
                "half-car",
                "--set",
                "vehicle.front.wheel=free_x",
                "response",
            ],
            "not stable",
        ),
        (
            vec!["--vehicle", "half-car", "response", "--f-max", "1e9"],
            "--f-max",
        ),
        (
            vec!["--vehicle", "half-car", "road", "--road", "bump"],
            "--vehicle",
        ),
        (
            vec!["--vehicle", "half-car", "modes", "--muscles"],
            "--muscles",
        ),
    ] {
        // A study refused after it took its output directory leaves it in a scratch place.
        let scratch_out = scratch("refused");
        let mut args = args;
        if args.contains(&"vehicle-study") {
            args.extend(["--out", scratch_out.to_str().unwrap()]);
        }
        let out = kangaroo(&args);
        let _ = std::fs::remove_dir_all(&scratch_out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(names), "{args:?}: {}", stderr(&out));
    }
}

#[test]
fn response_of_the_half_car_is_the_librarys_transmissibility() {
    let dir = scratch("half-car-response");
    let out = kangaroo(&[
        "--vehicle",
        "half-car",
        "response",
        "--freqs",
        "0.5,1,3.205",
        "--speed",
        "60",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(dir.join("vehicle_response.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        kangaroo_sim::VEHICLE_RESPONSE_COLUMNS.join(",")
    );
    let model = kangaroo_sim::Model::resolve_vehicle(None, &[], true).unwrap();
    let rows = kangaroo_sim::vehicle_response(
        &model,
        60.0 / 3.6,
        kangaroo_sim::Seat::default(),
        &[0.5, 1.0, 3.205],
    )
    .unwrap();
    for (line, row) in lines.zip(&rows) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        for (a, b) in v.iter().zip(row.0) {
            assert!((a - b).abs() <= 1e-10 * b.abs(), "{line}");
        }
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("vehicle_response.json")).unwrap())
            .unwrap();
    assert!((json["first_heave_null_hz"].as_f64().unwrap() - 60.0 / 3.6 / 5.2).abs() < 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `ensemble`, `tune` and `sensitivity` run the half car: each ensemble row holds the
/// library's run of that seed and mode at the default seat (to the CSV's 12 digits), a grid
/// over a vehicle key moves the vehicle's metrics, and the tuned model reads back as a half
/// car.
#[test]
fn the_batch_commands_run_the_half_car() {
    let dir = scratch("half-car-batch");
    let ens = dir.join("ensemble");
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "ensemble",
        "--count",
        "2",
        "--modes",
        "passive,lqr,pid",
        "--duration",
        "0.5",
        "--grid",
        "vehicle.cg_to_front_m=1.1,1.4",
        "--quiet",
        "--out",
        ens.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("seat_vibration_total_mps2") && stdout.contains("actuator_power_mean_w"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(ens.join("runs.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 12, "2 grid points × 2 seeds × 3 modes");
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for row in &rows {
        assert_eq!(row[col("status")], "ok", "{row:?}");
        let (seed, mode, cg) = (row[1], row[2], row[col("vehicle.cg_to_front_m")]);
        let model = kangaroo_sim::Model::resolve_vehicle(
            None,
            &[format!("vehicle.cg_to_front_m={cg}")],
            true,
        )
        .unwrap();
        let scenario = kangaroo_sim::Scenario {
            road: kangaroo_road::RoadSpec::parse(&format!("iso8608:class=D,seed={seed}")).unwrap(),
            speed_kmh: 60.0,
            duration: 0.5,
            record_every: kangaroo_sim::Scenario::RECORD_START_ONLY,
        };
        let mode = kangaroo_sim::VehicleMode::of(kangaroo_sim::Mode::parse(mode).unwrap()).unwrap();
        let seat = kangaroo_sim::Seat::on(&model, None, None).unwrap();
        let run = kangaroo_sim::run_vehicle(&model, &scenario, seat, mode).unwrap();
        for name in ["seat_vibration_total_mps2", "rear_dynamic_tyre_load_rms_n"] {
            let cell: f64 = row[col(name)].parse().unwrap();
            let v = run.metric(name).unwrap();
            assert!(
                (cell - v).abs() <= 1e-11 * v.abs(),
                "{row:?} {name}: {cell} vs {v}"
            );
        }
        let power: f64 = row[col("actuator_power_mean_w")].parse().unwrap();
        assert_eq!(
            power == 0.0,
            mode == kangaroo_sim::VehicleMode::Passive,
            "{row:?}"
        );
    }
    // The CG's position moves the pitch.
    let pitch = |cg: &str| -> f64 {
        rows.iter()
            .filter(|r| r[col("vehicle.cg_to_front_m")] == cg && r[2] == "passive")
            .map(|r| r[col("pitch_acc_we_rms_radps2")].parse::<f64>().unwrap())
            .sum()
    };
    assert!((pitch("1.1") - pitch("1.4")).abs() > 1e-3 * pitch("1.1"));

    let tune = dir.join("tune");
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "tune",
        "--mode",
        "lqr",
        "--param",
        "lqr.force_weight=1e-10..1e-8:log",
        "--objective",
        "seat_vibration_total_mps2",
        "--constraint",
        "rear_dynamic_tyre_load_rms_n<=1.1*passive",
        "--constraint",
        "actuator_power_mean_w<=1000",
        "--train-seeds",
        "1",
        "--validate-seeds",
        "2",
        "--max-evals",
        "3",
        "--duration",
        "0.5",
        "--quiet",
        "--out",
        tune.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("front_dynamic_tyre_load_rms_n"), "{stdout}");
    let tuned = std::fs::read_to_string(tune.join("tuned.toml")).unwrap();
    let model = kangaroo_sim::Model::resolve(Some(("tuned.toml", &tuned)), &[]).unwrap();
    assert!(model.vehicle.is_some(), "the tuned model is a half car");

    // Shards merge, but not over one of themselves.
    for i in 0..2 {
        let shard = format!("{i}/2");
        let out = dir.join(format!("shard{i}"));
        let o = kangaroo(&[
            "--vehicle",
            "half-car",
            "ensemble",
            "--count",
            "2",
            "--modes",
            "passive",
            "--duration",
            "0.2",
            "--shard",
            &shard,
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let (s0, s1) = (dir.join("shard0"), dir.join("shard1"));
    let merge = |out: &std::path::Path| {
        kangaroo(&[
            "ensemble",
            "--merge",
            s0.to_str().unwrap(),
            s1.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let o = merge(&s0);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("overwrite"), "{}", stderr(&o));
    let o = merge(&dir.join("merged"));
    assert!(o.status.success(), "{}", stderr(&o));

    let sens = dir.join("sensitivity");
    let o = kangaroo(&[
        "--vehicle",
        "half-car",
        "sensitivity",
        "--param",
        "vehicle.pitch_inertia=1200..2000",
        "--param",
        "leg.thigh.damping=1500..3500",
        "--metric",
        "pitch_acc_we_rms_radps2",
        "--samples",
        "2",
        "--seeds",
        "1",
        "--duration",
        "0.5",
        "--quiet",
        "--out",
        sens.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let indices = std::fs::read_to_string(sens.join("indices.csv")).unwrap();
    assert!(indices.contains("vehicle.pitch_inertia"), "{indices}");
    // The answer on the console: both parameters, the larger μ* first.
    let stdout = String::from_utf8_lossy(&o.stdout);
    let ranked: Vec<(String, f64)> = stdout
        .lines()
        .skip_while(|l| !(l.starts_with("pitch_acc_we_rms_radps2 ") && l.contains("mu*")))
        .skip(1)
        .take(2)
        .map(|l| {
            let mut f = l.split_whitespace();
            (
                f.next().unwrap().to_string(),
                f.next().unwrap().parse().unwrap(),
            )
        })
        .collect();
    assert_eq!(ranked.len(), 2, "{stdout}");
    assert!(ranked[0].1 >= ranked[1].1, "{stdout}");
    assert!(
        ranked.iter().any(|(k, _)| k == "vehicle.pitch_inertia"),
        "{stdout}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
