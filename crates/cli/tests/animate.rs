//! `kangaroo animate DIR` from the command line: the SVG of a `simulate` run, and every bad
//! input (no directory, no or a truncated trajectory.csv, NaN, no rows, a summary.json of a
//! half car or of no `simulate` run, flags out of range) an input error naming the file or flag.

mod common;
use common::{kangaroo, scratch, stderr};
use std::path::Path;

/// A `simulate` output of `duration` seconds of a pothole in `dir`.
fn simulate(dir: &Path, duration: &str) {
    let o = kangaroo(&[
        "simulate",
        "--road",
        "pothole",
        "--duration",
        duration,
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Runs `animate` on `dir` with `extra` flags; returns the exit code and standard error.
fn animate(dir: &Path, extra: &[&str]) -> (i32, String) {
    let mut args = vec!["animate", dir.to_str().unwrap()];
    args.extend(extra);
    let o = kangaroo(&args);
    (o.status.code().unwrap_or(-1), stderr(&o))
}

#[test]
fn animate_writes_one_svg_beside_the_run() {
    let dir = scratch("svg");
    simulate(&dir, "1");
    let o = kangaroo(&["animate", dir.to_str().unwrap(), "--fps", "20"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(
        said.contains("animation.svg") && said.contains("21 frames"),
        "{said}"
    );
    let svg = std::fs::read_to_string(dir.join("animation.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("pothole"));
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        !names
            .iter()
            .any(|n| n.contains("partial") || n.contains(".tmp")),
        "{names:?}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_an_input_error_naming_the_file_and_the_fix() {
    let dir = scratch("bad");
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(
        e.contains("does not exist") && e.contains("kangaroo simulate"),
        "{e}"
    );
    simulate(&dir, "0.5");
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let summary = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let restore = || {
        std::fs::write(dir.join("trajectory.csv"), &csv).unwrap();
        std::fs::write(dir.join("summary.json"), &summary).unwrap();
    };
    // A trajectory.csv cut off in its last row.
    std::fs::write(dir.join("trajectory.csv"), &csv[..csv.len() - 40]).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("trajectory.csv") && e.contains("cells"), "{e}");
    // No rows.
    std::fs::write(dir.join("trajectory.csv"), csv.lines().next().unwrap()).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(
        e.contains("at least two recorded rows") && e.contains("has 0"),
        "{e}"
    );
    // NaN in a column.
    let mut lines: Vec<String> = csv.lines().map(String::from).collect();
    let col = lines[0].split(',').position(|c| c == "body_z_m").unwrap();
    let mut cells: Vec<String> = lines[5].split(',').map(String::from).collect();
    cells[col] = "NaN".into();
    lines[5] = cells.join(",");
    std::fs::write(dir.join("trajectory.csv"), lines.join("\n")).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(
        e.contains("body_z_m") && e.contains("NaN") && e.contains("row 6"),
        "{e}"
    );
    restore();
    // No trajectory.csv.
    std::fs::remove_file(dir.join("trajectory.csv")).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("trajectory.csv"), "{e}");
    restore();
    // A summary.json of another command, of a half car, and none.
    std::fs::write(
        dir.join("summary.json"),
        "{\"provenance\": {}, \"rows\": []}",
    )
    .unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(
        e.contains("summary.json") && e.contains("another command"),
        "{e}"
    );
    let mut v: serde_json::Value = serde_json::from_str(&summary).unwrap();
    v["model"]["vehicle"] = serde_json::json!({"wheelbase": 2.7});
    std::fs::write(dir.join("summary.json"), v.to_string()).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("half car"), "{e}");
    std::fs::remove_file(dir.join("summary.json")).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("summary.json"), "{e}");
    restore();
    // The trajectory of another run beside this summary: a run of a longer femur on a flat
    // road, which its geometry alone would let through.
    let other = scratch("other");
    let o = kangaroo(&[
        "--set",
        "leg.femur.length=0.3",
        "simulate",
        "--road",
        "flat",
        "--duration",
        "0.5",
        "--out",
        other.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::copy(other.join("trajectory.csv"), dir.join("trajectory.csv")).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("different runs"), "{e}");
    std::fs::remove_dir_all(&other).ok();
    restore();
    // DIR a file, and an animation.svg that is not a file.
    let (code, e) = animate(&dir.join("summary.json"), &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("not a directory"), "{e}");
    std::fs::create_dir(dir.join("animation.svg")).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(e.contains("not a regular file"), "{e}");
    std::fs::remove_dir(dir.join("animation.svg")).unwrap();
    // A trajectory of another model than its summary's.
    let mut v: serde_json::Value = serde_json::from_str(&summary).unwrap();
    v["model"]["leg"]["femur"]["angle_deg"] = serde_json::json!(150.0);
    std::fs::write(dir.join("summary.json"), v.to_string()).unwrap();
    let (code, e) = animate(&dir, &[]);
    assert_eq!(code, 2, "{e}");
    assert!(
        e.contains("trajectory.csv row 2") && e.contains("one `kangaroo simulate` run"),
        "{e}"
    );
    restore();
    // Flags.
    for (flags, name) in [
        (&["--fps", "0"][..], "--fps"),
        (&["--speedup", "1000"][..], "--speedup"),
        (&["--from", "9"][..], "--from"),
        (&["--from", "0.3", "--to", "0.2"][..], "--to"),
        (&["--max-frames", "1"][..], "--max-frames"),
        (
            &[
                "--from",
                "0.1",
                "--to",
                "0.104",
                "--fps",
                "1000",
                "--speedup",
                "100",
            ][..],
            "--speedup",
        ),
        (&["--from", "-1"][..], "--from"),
    ] {
        let (code, e) = animate(&dir, flags);
        assert_eq!(code, 2, "{flags:?}: {e}");
        assert!(e.contains(name), "{flags:?}: {e}");
    }
    let o = kangaroo(&[
        "--set",
        "leg.tyre.damping=1",
        "animate",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("reads no model"), "{}", stderr(&o));
    assert!(!dir.join("animation.svg").exists());
    std::fs::remove_dir_all(&dir).ok();
}
