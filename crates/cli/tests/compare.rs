//! `kangaroo compare --seeds`: every system on every seed in `compare_seeds.csv`, their means
//! in `compare.csv` (which `frontier --measured` still reads), the console table's paired
//! ratios, and the flag's errors.

mod common;
use common::{float_noise, kangaroo, scratch, stderr};

/// The column `name` of a CSV, as text per row.
fn column<'a>(csv: &'a str, name: &str) -> Vec<&'a str> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == name).unwrap();
    lines.map(|l| l.split(',').nth(col).unwrap()).collect()
}

/// The values of metric `name` of `system` in `compare_seeds.csv`, by seed.
fn per_seed(csv: &str, system: &str, name: &str) -> Vec<(u64, f64)> {
    let systems = column(csv, "system");
    let seeds = column(csv, "seed");
    let values = column(csv, name);
    (0..systems.len())
        .filter(|&i| systems[i] == system)
        .map(|i| (seeds[i].parse().unwrap(), values[i].parse().unwrap()))
        .collect()
}

/// The console table's ratio of `system` in the block of `metric`.
fn console_ratio(out: &str, metric: &str, system: &str) -> f64 {
    let block = out
        .split("\n\n")
        .find(|b| b.starts_with(metric))
        .unwrap_or_else(|| panic!("no block of {metric} in {out}"));
    let line = block
        .lines()
        .find(|l| l.split_whitespace().next() == Some(system))
        .unwrap();
    line.split_whitespace().last().unwrap().parse().unwrap()
}

#[test]
fn seeds_run_every_system_on_every_seed_and_compare_csv_holds_their_means() {
    let dir = scratch("seeds");
    let out = dir.join("cmp");
    let systems = ["passive", "pid", "quarter-car"];
    let o = kangaroo(&[
        "--set",
        "solver.step=0.001",
        "compare",
        "--road",
        "iso8608:class=D",
        "--seeds",
        "1..3",
        "--systems",
        &systems.join(","),
        "--duration",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let console = String::from_utf8_lossy(&o.stdout).into_owned();
    let seeds = std::fs::read_to_string(out.join("compare_seeds.csv")).unwrap();
    let means = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    assert_eq!(seeds.lines().count(), 1 + 3 * systems.len(), "{seeds}");
    assert_eq!(column(&means, "system"), systems);
    let metric = "body_acc_wk_rms_mps2";
    for (i, sys) in systems.iter().enumerate() {
        let runs = per_seed(&seeds, sys, metric);
        assert_eq!(
            runs.iter().map(|r| r.0).collect::<Vec<_>>(),
            [1, 2, 3],
            "{sys}"
        );
        let mean = runs.iter().map(|r| r.1).sum::<f64>() / 3.0;
        let got: f64 = column(&means, metric)[i].parse().unwrap();
        assert!(
            (got - mean).abs() <= 1e-10 * mean.abs(),
            "{sys}: {got} vs {mean}"
        );
    }
    // The runs differ from seed to seed.
    let passive = per_seed(&seeds, "passive", metric);
    assert!(passive[0].1 != passive[1].1);
    // The console's ratio is the paired ratio of the per-seed values.
    for (sys, m) in [("pid", metric), ("quarter-car", "dynamic_tyre_load_rms_n")] {
        let a = per_seed(&seeds, sys, m);
        let r = per_seed(&seeds, "passive", m);
        let paired = a.iter().map(|v| v.1).sum::<f64>() / r.iter().map(|v| v.1).sum::<f64>();
        let shown = console_ratio(&console, m, sys);
        assert!(
            (shown - paired).abs() <= 5e-4,
            "{sys} {m}: {shown} vs {paired}"
        );
    }
    assert!(console.contains("paired by seed"), "{console}");
    // Every file's numbers rounded as result files are.
    for f in ["compare.csv", "compare_seeds.csv", "compare_history.csv"] {
        let text = std::fs::read_to_string(out.join(f)).unwrap();
        assert_eq!(float_noise(&text), None, "{f}");
    }
    // The frontier reads the means as it reads one run's compare.csv.
    let f = dir.join("frontier");
    let o = kangaroo(&[
        "frontier",
        "--road",
        "iso8608:class=D",
        "--points",
        "3",
        "--measured",
        out.join("compare.csv").to_str().unwrap(),
        "--out",
        f.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let points = std::fs::read_to_string(f.join("points.csv")).unwrap();
    assert_eq!(
        points.matches(",measured,").count(),
        systems.len(),
        "{points}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn seeds_of_a_road_that_is_not_random_and_with_seed_are_refused() {
    let dir = scratch("bad");
    let out = dir.join("cmp");
    let o = kangaroo(&[
        "compare",
        "--road",
        "bump",
        "--seeds",
        "1..3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--seeds") && stderr(&o).contains("not random"),
        "{}",
        stderr(&o)
    );
    let o = kangaroo(&["compare", "--seeds", "1..3", "--seed", "2"]);
    assert_eq!(o.status.code(), Some(2));
    for (flag, value, says) in [
        ("--seeds", "3..1", "FIRST..LAST"),
        (
            "--metric",
            "body_acc_wk",
            "did you mean `body_acc_wk_rms_mps2`",
        ),
    ] {
        let o = kangaroo(&["compare", flag, value, "--out", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{flag}");
        assert!(
            stderr(&o).contains(flag) && stderr(&o).contains(says),
            "{}",
            stderr(&o)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn all_prints_every_metric_and_metric_chooses_the_blocks() {
    let dir = scratch("all");
    let out = dir.join("cmp");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "compare",
            "--systems",
            "passive,skyhook",
            "--duration",
            "0.5",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = kangaroo(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let compact = run(&[]);
    assert!(compact.contains("air_drawn_lps") && !compact.contains("body_z_max_m"));
    let all = run(&["--all"]);
    assert!(
        all.contains("body_z_max_m") && all.contains("comfort:"),
        "{all}"
    );
    let chosen = run(&["--metric", "body_z_max_m,lift_offs"]);
    assert!(chosen.contains("body_z_max_m") && !chosen.contains("air_drawn_lps"));
    let _ = std::fs::remove_dir_all(&dir);
}
