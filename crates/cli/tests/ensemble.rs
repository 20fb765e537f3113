//! `kangaroo ensemble` end to end: bad flags exit with code 2 naming the flag, shards run
//! from the binary merge into the unsharded study's `runs.csv` and its distribution plot, the
//! plot has one box per mode (per grid point and mode) and metric, and the console table's
//! statistics and paired ratios are those of `runs.csv`.

mod common;
use common::{float_noise, kangaroo, scratch};

#[test]
fn bad_flags_exit_with_code_2_naming_the_flag() {
    let out = scratch("bad");
    let out = out.to_str().unwrap();
    for (flag, value) in [
        ("--shard", "3/2"),
        ("--modes", "passive,skyhok"),
        ("--grid", "leg.tyre.stifness=1,2"),
        ("--metric", "body_acc_wk"),
    ] {
        let o = kangaroo(&[
            "ensemble",
            "--count",
            "1",
            "--duration",
            "0.1",
            flag,
            value,
            "--out",
            out,
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.contains(flag) && err.contains(value), "{err}");
    }
}

#[test]
fn shards_merge_into_the_unsharded_runs() {
    let (all, a, b, merged) = (
        scratch("all"),
        scratch("a"),
        scratch("b"),
        scratch("merged"),
    );
    let common = [
        "ensemble",
        "--count",
        "2",
        "--modes",
        "passive,fuzzy",
        "--duration",
        "0.2",
        "--quiet",
        "--set",
        "solver.method=dopri5",
    ];
    let run = |extra: &[&str]| {
        let o = kangaroo(&[&common[..], extra].concat());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&["--out", all.to_str().unwrap()]);
    run(&["--shard", "0/2", "--out", a.to_str().unwrap()]);
    run(&["--shard", "1/2", "--out", b.to_str().unwrap()]);
    let o = kangaroo(&[
        "ensemble",
        "--merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "runs.csv",
        "distribution.csv",
        "distribution.json",
        "distribution.svg",
        "distribution.png",
    ] {
        assert!(
            std::fs::read(all.join(f)).unwrap() == std::fs::read(merged.join(f)).unwrap(),
            "{f} of the merged shards differs from the one-machine study's"
        );
    }
    // Two modes, six metrics, no grid: twelve boxes.
    assert_eq!(boxes(&all), 12);
    for d in [all, a, b, merged] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// The boxes of the distribution plot in `dir`: its SVG's translucent rectangles (the legend's
/// swatches are opaque). Checks that the PNG is one too.
fn boxes(dir: &std::path::Path) -> usize {
    let png = std::fs::read(dir.join("distribution.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n") && png.ends_with(b"IEND\xaeB`\x82"));
    let svg = std::fs::read_to_string(dir.join("distribution.svg")).unwrap();
    assert!(svg.trim_end().ends_with("</svg>"));
    svg.match_indices("<rect")
        .filter(|(i, _)| {
            let end = svg[*i..].find('>').map_or(svg.len(), |e| i + e);
            svg[*i..end].contains("opacity=\"0.3\"")
        })
        .count()
}

#[test]
fn the_distribution_plot_has_one_box_per_grid_point_mode_and_metric() {
    let out = scratch("plot");
    let o = kangaroo(&[
        "ensemble",
        "--count",
        "3",
        "--modes",
        "passive,skyhook,pid",
        "--grid",
        "leg.tyre.mass=30,40",
        "--duration",
        "0.2",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Two grid points × three modes × the six metrics of the compact set.
    assert_eq!(boxes(&out), 36);
    let svg = std::fs::read_to_string(out.join("distribution.svg")).unwrap();
    for label in [
        "tyre.mass=30",
        "tyre.mass=40",
        "skyhook",
        "5th and 95th percentiles",
        "first to the third quartile",
        "median",
    ] {
        assert!(svg.contains(label), "{label}");
    }
    let _ = std::fs::remove_dir_all(out);
}

/// The values of column `name` of the runs of `mode` in `runs.csv`, in run order.
fn values(runs: &str, mode: &str, name: &str) -> Vec<f64> {
    let mut lines = runs.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|c| c[2] == mode)
        .map(|c| c[col].parse().unwrap())
        .collect()
}

#[test]
fn the_console_table_holds_the_runs_statistics_and_paired_ratios() {
    let out = scratch("table");
    let o = kangaroo(&[
        "ensemble",
        "--count",
        "3",
        "--modes",
        "passive,skyhook",
        "--duration",
        "0.5",
        "--quiet",
        "--metric",
        "body_acc_wk_rms_mps2,dynamic_tyre_load_rms_n",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let console = String::from_utf8_lossy(&o.stdout);
    let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    for metric in ["body_acc_wk_rms_mps2", "dynamic_tyre_load_rms_n"] {
        let block = console
            .split("\n\n")
            .find(|b| b.starts_with(metric))
            .unwrap_or_else(|| panic!("{metric}: {console}"));
        let row = |mode: &str| -> Vec<String> {
            let line = block.lines().find(|l| l.starts_with(mode)).unwrap();
            line.split_whitespace().map(str::to_string).collect()
        };
        // Every seed ran in both modes, so the paired ratio is the ratio of the means.
        let (p, s) = (
            values(&runs, "passive", metric),
            values(&runs, "skyhook", metric),
        );
        let ratio = s.iter().sum::<f64>() / p.iter().sum::<f64>();
        let shown: f64 = row("skyhook")[6].parse().unwrap();
        assert!(
            (shown - ratio).abs() <= 5e-4,
            "{metric}: {shown} vs {ratio}"
        );
        assert_eq!(row("passive")[6], "1");
        let mean: f64 = row("passive")[2].parse().unwrap();
        let want = p.iter().sum::<f64>() / 3.0;
        assert!(
            (mean - want).abs() <= 1e-3 * want,
            "{metric}: {mean} vs {want}"
        );
    }
    assert!(!console.contains("air_drawn_lps") && console.contains("paired by seed"));
    for f in ["runs.csv", "distribution.csv", "timing.csv"] {
        let text = std::fs::read_to_string(out.join(f)).unwrap();
        assert_eq!(float_noise(&text), None, "{f}");
    }
    let _ = std::fs::remove_dir_all(out);
}
