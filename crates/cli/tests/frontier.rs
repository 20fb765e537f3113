//! `kangaroo frontier`: the files, the `Wk` frontier beside the flat one, measured points from
//! a compare run on either axis, and a bad weighting refused.

mod common;
use common::{kangaroo, scratch};

/// The column `name` of the row of `system` in a CSV.
fn cell(csv: &str, system: &str, name: &str) -> f64 {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == name).unwrap();
    let row = lines
        .find(|l| l.starts_with(&format!("{system},")))
        .unwrap();
    row.split(',').nth(col).unwrap().parse().unwrap()
}

#[test]
fn the_wk_frontier_is_of_a_w_and_takes_a_compare_run_s_measured_a_w() {
    let dir = scratch("wk");
    let cmp = dir.join("cmp");
    let o = kangaroo(&[
        "--set",
        "solver.step=0.001",
        "compare",
        "--systems",
        "passive,lqr",
        "--duration",
        "2",
        "--out",
        cmp.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let measured = cmp.join("compare.csv");
    let mut points = Vec::new();
    for w in ["flat", "wk"] {
        let out = dir.join(w);
        let o = kangaroo(&[
            "frontier",
            "--road",
            "iso8608:class=C",
            "--points",
            "4",
            "--acc-weighting",
            w,
            "--measured",
            measured.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let curve = std::fs::read_to_string(out.join("frontier.csv")).unwrap();
        assert_eq!(curve.lines().count(), 5, "{curve}");
        points.push(std::fs::read_to_string(out.join("points.csv")).unwrap());
    }
    let (flat, wk) = (&points[0], &points[1]);
    assert!(
        flat.starts_with("system,source,body_acc_rms_mps2,"),
        "{flat}"
    );
    assert!(
        wk.starts_with("system,source,body_acc_wk_rms_mps2,"),
        "{wk}"
    );
    // The linear passive leg's a_w is below its acceleration's RMS; the measured points are
    // the compare run's own columns.
    assert!(
        cell(wk, "passive", "body_acc_wk_rms_mps2") < cell(flat, "passive", "body_acc_rms_mps2")
    );
    let compare = std::fs::read_to_string(&measured).unwrap();
    let measured_row = |csv: &str, col: &str| {
        csv.lines()
            .filter(|l| l.starts_with("lqr,measured,"))
            .map(|l| {
                let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
                let i = header.iter().position(|h| *h == col).unwrap();
                l.split(',').nth(i).unwrap().parse::<f64>().unwrap()
            })
            .next()
            .unwrap()
    };
    assert_eq!(
        measured_row(wk, "body_acc_wk_rms_mps2"),
        cell(&compare, "lqr", "body_acc_wk_rms_mps2")
    );
    assert_eq!(
        measured_row(flat, "body_acc_rms_mps2"),
        cell(&compare, "lqr", "body_acc_rms_mps2")
    );
    // Regression: a compare run of another road or speed was measured against this frontier
    // without a word.
    let o = kangaroo(&[
        "frontier",
        "--road",
        "iso8608:class=C",
        "--speed",
        "90",
        "--measured",
        measured.to_str().unwrap(),
        "--out",
        dir.join("other").to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("at 60 km/h") && err.contains("not on"),
        "{err}"
    );
    let o = kangaroo(&[
        "frontier",
        "--acc-weighting",
        "wd",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--acc-weighting"));
}
