//! Regressions of an adversarial trial of the command line: each case once hung, crashed,
//! wrote a corrupt file or ran on a road of NaN with exit 0. Each is now bad input (exit 2)
//! found before any work, with a message that names the key and the limit.

mod common;
use common::{kangaroo, scratch, stderr};
use std::time::{Duration, Instant};

/// Runs `args`, expects exit 2 within a few seconds, returns the message.
fn refused(args: &[&str]) -> String {
    let start = Instant::now();
    let o = kangaroo(args);
    let msg = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {msg}");
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "{args:?} took {:?} before refusing",
        start.elapsed()
    );
    msg
}

#[test]
fn an_unbounded_step_or_run_is_refused_up_front() {
    let out = scratch("step");
    let out = out.to_str().unwrap();
    let m = refused(&[
        "--set",
        "solver.step=1e-300",
        "simulate",
        "--road",
        "bump",
        "--duration",
        "1",
        "--out",
        out,
    ]);
    assert!(
        m.contains("solver.step") && m.contains("1e-300") && m.contains("1e-7"),
        "{m}"
    );
    assert!(m.len() < 300, "the value is written short: {m}");
    let m = refused(&[
        "--set",
        "solver.step=1e-7",
        "simulate",
        "--road",
        "bump",
        "--duration",
        "1000",
        "--out",
        out,
    ]);
    assert!(
        m.contains("right-hand sides") && m.contains("1e9 per run"),
        "{m}"
    );
    let m = refused(&[
        "--set",
        "solver.method=dopri5",
        "--set",
        "solver.min_step=1e-300",
        "simulate",
        "--out",
        out,
    ]);
    assert!(m.contains("solver.min_step") && m.contains("1e-12"), "{m}");
}

#[test]
fn roads_that_would_be_nan_or_infinite_are_refused_naming_the_key() {
    let out = scratch("roads");
    let out = out.to_str().unwrap();
    for (road, key) in [
        ("sine:frequency=1e308", "frequency"),
        ("sine:amplitude=1e308", "amplitude"),
        ("bump:height=1e308", "height"),
        ("pothole:depth=1e308", "depth"),
        ("sweep:f_end=1e308", "f_end"),
        ("iso8608:n_max=1e155", "n_max"),
        ("iso8608:f_min=0.5,f_max=1e300", "f_max"),
        ("sine:frequency=600", "frequency"),
        ("sine:frequency=500", "frequency"),
        ("iso8608:n_min=1e-300", "n_min"),
        ("iso8608:f_min=1e-300,f_max=1e-299", "f_min"),
        ("iso8608:gd_n0=1e300", "gd_n0"),
        ("iso8608:method=filtered,n00=1e-300", "n00"),
    ] {
        let m = refused(&["simulate", "--road", road, "--duration", "1", "--out", out]);
        assert!(m.contains(&format!("`{key}`")), "{road}: {m}");
    }
    let m = refused(&[
        "simulate",
        "--road",
        "iso8608:class=C,band=paper",
        "--speed",
        "1e-200",
        "--duration",
        "1",
        "--out",
        out,
    ]);
    assert!(m.contains("--speed") && m.contains("1e-200"), "{m}");
    let dir = scratch("profile");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("p.csv");
    std::fs::write(&csv, "x_m,z_m\n0,0\n1,0\n2,1e308\n3,0\n4,0\n").unwrap();
    let spec = format!("measured:file={}", csv.display());
    let m = refused(&[
        "simulate",
        "--road",
        &spec,
        "--speed",
        "3.6",
        "--duration",
        "1",
        "--out",
        out,
    ]);
    assert!(m.contains("line 4") && m.contains("1e308"), "{m}");
}

#[cfg(target_os = "linux")]
#[test]
fn an_unwritable_output_is_refused_before_the_work() {
    // /proc takes no new files, whoever runs the test (root writes any directory mode).
    for args in [
        &["road", "--road", "bump", "--out", "/proc/kangaroo-road.csv"][..],
        &["fmu", "--out", "/proc/kangaroo-leg.fmu"],
        &[
            "fis",
            "surface",
            "data/fis/examples/matlab/tipper.fis",
            "--out",
            "/proc/kangaroo-surface.csv",
        ],
        &[
            "compare",
            "--road",
            "bump",
            "--systems",
            "passive,fuzzy",
            "--out",
            "/proc",
        ],
    ] {
        let args: Vec<&str> = args.to_vec();
        let dir = env!("CARGO_MANIFEST_DIR");
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_kangaroo"))
            .args(&args)
            .current_dir(format!("{dir}/../.."))
            .output()
            .unwrap();
        let m = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {m}");
        assert!(m.contains("cannot write in /proc"), "{args:?}: {m}");
        assert!(
            o.stdout.is_empty(),
            "{args:?}: nothing ran: {}",
            String::from_utf8_lossy(&o.stdout)
        );
    }
}

#[test]
fn two_writers_of_one_road_file_leave_one_whole_file() {
    let dir = scratch("writers");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("s.csv");
    for _ in 0..3 {
        let spawn = |seed: &str| {
            std::process::Command::new(env!("CARGO_BIN_EXE_kangaroo"))
                .args(["road", "--road", &format!("iso8608:class=C,seed={seed}")])
                .args(["--speed", "60", "--duration", "20", "--out"])
                .arg(&out)
                .stdout(std::process::Stdio::null())
                .spawn()
                .unwrap()
        };
        let (mut a, mut b) = (spawn("1"), spawn("2"));
        assert!(a.wait().unwrap().success() && b.wait().unwrap().success());
        let text = std::fs::read_to_string(&out).unwrap();
        let alone = |seed: &str| {
            let one = dir.join(format!("alone-{seed}.csv"));
            let o = kangaroo(&[
                "road",
                "--road",
                &format!("iso8608:class=C,seed={seed}"),
                "--speed",
                "60",
                "--duration",
                "20",
                "--out",
                one.to_str().unwrap(),
            ]);
            assert!(o.status.success());
            std::fs::read_to_string(one).unwrap()
        };
        assert!(
            text == alone("1") || text == alone("2"),
            "the file is one writer's whole output"
        );
    }
    let partials: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains("partial"))
        .collect();
    assert!(partials.is_empty(), "{partials:?}");
}
