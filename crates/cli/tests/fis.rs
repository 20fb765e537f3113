//! `kangaroo fis eval` / `fis surface` end to end, and the bounds on every size flag.

mod common;
use common::{kangaroo, stderr};

use kangaroo_control::{MAX_RESOLUTION, MAX_SURFACE_POINTS};
use std::path::PathBuf;

fn example(name: &str) -> String {
    format!(
        "{}/../../data/fis/examples/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kangaroo-fis-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn eval_reads_the_header_in_any_order_and_writes_inputs_then_outputs() {
    let input = scratch("points.csv");
    std::fs::write(&input, "food, service\n0,0\n\n10,10\n").unwrap();
    let out = scratch("tips.csv");
    let o = kangaroo(&[
        "fis",
        "eval",
        &example("fuzzylite/tipper.fis"),
        "--input",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("cannot drive the leg's loop"),
        "{}",
        stderr(&o)
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "service,food,tip");
    assert_eq!(lines.len(), 3);
    // Worst service and food: a cheap tip, near 5 (the published value is 5.0757).
    let tip: f64 = lines[1].split(',').nth(2).unwrap().parse().unwrap();
    assert!((tip - 5.0757).abs() < 0.15, "{tip}");
}

#[test]
fn eval_on_published_results_reproduces_them() {
    // The reference file also has the output columns; eval ignores them.
    let o = kangaroo(&[
        "fis",
        "eval",
        &example("fuzzylite/mam22.fis"),
        "--input",
        &example("reference/mam22.csv"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let ours = String::from_utf8(o.stdout).unwrap();
    let want = std::fs::read_to_string(example("reference/mam22.csv")).unwrap();
    assert_eq!(ours.lines().count(), want.lines().count());
    for (a, b) in ours.lines().zip(want.lines()).skip(1) {
        let parse = |l: &str| -> Vec<f64> { l.split(',').map(|x| x.parse().unwrap()).collect() };
        let (a, b) = (parse(a), parse(b));
        for k in 2..4 {
            // 5e-3 of the output range [-5, 5]: see tests/fis_conformance.rs in kangaroo-control.
            assert!((a[k] - b[k]).abs() <= 0.05, "{a:?} vs {b:?}");
        }
    }
}

#[test]
fn surface_covers_every_input_range() {
    let o = kangaroo(&[
        "fis",
        "surface",
        &example("matlab/tipper1.fis"),
        "--points",
        "5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let first: Vec<&str> = text.lines().map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(first, ["service", "0", "2.5", "5", "7.5", "10"]);
    let o = kangaroo(&[
        "fis",
        "surface",
        &example("fuzzylite/shower.fis"),
        "--points",
        "3",
    ]);
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.lines().next(), Some("temp,flow,cold,hot"));
    assert_eq!(text.lines().count(), 1 + 9);
    assert!(text.lines().nth(2).unwrap().starts_with("-20,0,"), "{text}");
}

#[test]
fn the_paper_file_is_said_to_fit_the_loop() {
    let fis = format!(
        "{}/../../data/fis/kangaroo_paper.fis",
        env!("CARGO_MANIFEST_DIR")
    );
    let o = kangaroo(&["fis", "surface", &fis, "--points", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("can also drive the leg's loop"),
        "{}",
        stderr(&o)
    );
}

/// Every size flag has a bound, stated in its help and in its error, with exit code 2.
#[test]
fn size_flags_are_bounded() {
    let tipper = example("fuzzylite/tipper.fis");
    let points = format!("2 ..= {MAX_SURFACE_POINTS}");
    let samples = format!("2 ..= {MAX_RESOLUTION}");
    let resolution = format!("[2, {MAX_RESOLUTION}]");
    let help = String::from_utf8(kangaroo(&["fis", "surface", "--help"]).stdout).unwrap();
    assert!(help.contains(&points) && help.contains(&samples), "{help}");
    let help = String::from_utf8(kangaroo(&["fuzzy", "--help"]).stdout).unwrap();
    assert!(help.contains(&points), "{help}");
    let input = scratch("one.csv");
    std::fs::write(&input, "service,food\n1,2\n").unwrap();
    let too_many = (MAX_RESOLUTION + 1).to_string();
    let out = scratch("never.csv");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["fis", "surface", &tipper, "--points", "1"], &points),
        (
            vec!["fis", "surface", &tipper, "--points", "100000000"],
            &points,
        ),
        (
            vec!["fis", "surface", &tipper, "--num-points", "1"],
            &samples,
        ),
        (
            vec!["fis", "surface", &tipper, "--num-points", &too_many],
            &samples,
        ),
        (
            vec![
                "fis",
                "eval",
                &tipper,
                "--input",
                input.to_str().unwrap(),
                "--num-points",
                "0",
            ],
            &samples,
        ),
        (
            vec![
                "fuzzy",
                "--surface",
                out.to_str().unwrap(),
                "--points",
                "100000000",
            ],
            &points,
        ),
        (
            vec!["fuzzy", "--surface", out.to_str().unwrap(), "--points", "1"],
            &points,
        ),
        (
            vec![
                "fuzzy",
                "--surface",
                out.to_str().unwrap(),
                "--set",
                "fuzzy.resolution=100000000",
            ],
            &resolution,
        ),
    ];
    for (args, bound) in cases {
        let o = kangaroo(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(bound), "{args:?}: {}", stderr(&o));
    }
    assert!(!out.exists());
    // A grid too large in all (three inputs of 1001 points) is refused with a usable bound.
    let three = scratch("three.fis");
    let text = std::fs::read_to_string(example("fuzzylite/tipper.fis")).unwrap();
    let text = text
        .replace("NumInputs=2", "NumInputs=3")
        .replace(
            "[Output1]",
            "[Input3]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='m':'smf',[0 1]\n\n[Output1]",
        )
        .replace(" , ", " 0.000 , ");
    std::fs::write(&three, text).unwrap();
    let o = kangaroo(&[
        "fis",
        "surface",
        three.to_str().unwrap(),
        "--points",
        "1001",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("use --points ≤ 100 for 3 inputs"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_points_files_are_clear_errors() {
    let tipper = example("fuzzylite/tipper.fis");
    for (csv, says) in [
        ("servise,food\n1,2\n", "did you mean `service`?"),
        ("service\n1\n", "no column for input `food`"),
        ("service,food,service\n1,2,3\n", "twice"),
        (
            "service,food\n1,2,3\n",
            "line 2: 3 values for the 2 columns",
        ),
        (
            "service,food\n1,abc\n",
            "line 2 column `food`: `abc` is not a number",
        ),
        ("service,food\n1,NaN\n", "is not a number"),
        ("", "empty file"),
    ] {
        let input = scratch("bad.csv");
        std::fs::write(&input, csv).unwrap();
        let o = kangaroo(&["fis", "eval", &tipper, "--input", input.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{csv:?}");
        assert!(stderr(&o).contains(says), "{csv:?}: {}", stderr(&o));
    }
    let o = kangaroo(&["fis", "eval", "no-such.fis", "--input", "x.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no-such.fis"), "{}", stderr(&o));
}
