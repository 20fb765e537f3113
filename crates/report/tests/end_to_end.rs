//! The reproduction on a reduced grid, end to end: every output file exists and parses with the
//! expected rows and columns, and the CSVs are byte-identical with 1 and 2 threads.

use kangaroo_experiments::{FrequencyGrid, ReproduceConfig, SweepConfig, reproduce};
use kangaroo_report::ReproductionOutput;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn tiny() -> ReproduceConfig {
    let d = ReproduceConfig::quick();
    ReproduceConfig {
        event_duration_s: 1.0,
        random_duration_s: 1.0,
        seeds: 2,
        sweep: SweepConfig {
            measure_periods: 2.0,
            settle_time_constants: 3.0,
            grid: FrequencyGrid {
                explicit_hz: vec![2.0, 9.0, 20.0],
                ..FrequencyGrid::default()
            },
            ..d.sweep
        },
        plot_points: 200,
        progress: false,
        ..d
    }
}

fn out_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("kangaroo-report-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn csvs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "csv").then(|| {
                let name = p.file_name().unwrap().to_string_lossy().to_string();
                (name, std::fs::read(&p).unwrap())
            })
        })
        .collect()
}

/// Header and data rows of a CSV; every row has the header's number of fields.
fn table(dir: &Path, name: &str) -> (Vec<String>, usize) {
    let text = std::fs::read_to_string(dir.join(name)).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut rows = 0;
    for l in lines {
        // Quoted fields (claims.csv) may hold commas: count outside quotes.
        let (mut n, mut q) = (1, false);
        for c in l.chars() {
            match c {
                '"' => q = !q,
                ',' if !q => n += 1,
                _ => {}
            }
        }
        assert_eq!(n, header.len(), "{name}: row `{l}`");
        rows += 1;
    }
    (header, rows)
}

#[test]
fn reduced_reproduction_writes_every_file_and_is_thread_count_independent() {
    let model = kangaroo_sim::Model::default();
    let one = ReproduceConfig {
        threads: Some(1),
        ..tiny()
    };
    let two = ReproduceConfig {
        threads: Some(2),
        ..tiny()
    };
    let (d1, d2) = (out_dir("t1"), out_dir("t2"));
    // Side by side, so that the one-thread run leaves the second core to the other.
    let files = std::thread::scope(|scope| {
        let other = scope.spawn(|| reproduce(&model, &two).unwrap().write(&d2).unwrap());
        let files = reproduce(&model, &one).unwrap().write(&d1).unwrap();
        other.join().unwrap();
        files
    });

    for f in &files {
        assert!(f.exists(), "{} missing", f.display());
    }
    let (h, rows) = table(&d1, "table7.csv");
    assert_eq!(h.len(), 36);
    assert_eq!(
        rows,
        5 * 3 + 3 + 8,
        "15 leg rows on the paper band, 3 passive on the ISO band, 8 baseline rows"
    );
    assert_eq!(
        table(&d1, "table6.csv").1,
        2 + 3 + 3,
        "events once, random per band"
    );
    assert_eq!(table(&d1, "table6.csv").0.len(), 25);
    let (h, rows) = table(&d1, "metrics.csv");
    assert_eq!(
        rows,
        (2 * 2 + 3 * 2) * 4 + 3 * 2 * 2,
        "2 event cases × 2 runs and 3 random cases × 2 seeds on the paper band, each in 3 modes \
         and the quarter car; 3 random cases × 2 seeds on the ISO band, passive and quarter car"
    );
    assert!(h.iter().any(|c| c == "body_acc_vdv_mps175") && h.last().unwrap() == "comfort_band");
    for p in [
        "fig13a.csv",
        "fig13b.csv",
        "baseline_a.csv",
        "baseline_b.csv",
    ] {
        let (h, rows) = table(&d1, p);
        assert_eq!(rows, 3, "{p}");
        assert_eq!(h[0], "f_hz");
        assert_eq!(h.len(), 5, "{p}: f and four curves");
    }
    for p in [
        "fig12a", "fig12b", "fig12c", "fig12d", "fig12e", "fig12f", "fig12g", "fig12h", "fig12i",
        "fig12j",
    ] {
        let (h, rows) = table(&d1, &format!("{p}.csv"));
        assert_eq!(h[0], "t_s", "{p}");
        assert_eq!(rows, 1001, "{p}: 1 s at 1 ms and t = 0");
    }
    assert_eq!(
        table(&d1, "fig12e.csv").0.len(),
        1 + 2 * 4,
        "2 steps × (3 modes + baseline)"
    );
    assert_eq!(table(&d1, "claims.csv").1, 10);
    let (h, rows) = table(&d1, "reachability.csv");
    assert_eq!(
        rows,
        2 * 3 * 3 + 3 * 3 * 6,
        "the paper's values: 3 modes × 3 displacement statistics of the 2 events, 6 statistics \
         of the 3 random cases"
    );
    assert_eq!(h[..4], ["road", "speed_kmh", "mode", "statistic"]);
    // As written: the band holds the nominal value, and the verdict follows from the numbers.
    let text = std::fs::read_to_string(d1.join("reachability.csv")).unwrap();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let x = |i: usize| f[i].parse::<f64>().unwrap();
        let (nominal, lo, hi, paper) = (x(4), x(5), x(6), x(7));
        assert!(lo <= nominal && nominal <= hi, "{line}");
        let inside = lo <= paper && paper <= hi;
        assert_eq!(f[8], if inside { "yes" } else { "no" }, "{line}");
        if !inside {
            let edge = if paper > hi { hi } else { lo };
            assert!((x(9) * edge / paper - 1.0).abs() < 1e-9, "{line}");
        }
    }
    let (h, rows) = table(&d1, "reachability_points.csv");
    assert_eq!(
        rows,
        tiny().reach_points + 1,
        "the nominal point and the sample"
    );
    assert_eq!(
        h.len(),
        3 + 16 + 72,
        "point, seed, failed; the unknowns; the cells"
    );
    for j in [
        "table6",
        "table7",
        "claims",
        "baseline",
        "fig13",
        "fig12",
        "baseline_fr",
        "run",
        "linear",
    ] {
        let text = std::fs::read_to_string(d1.join(format!("{j}.json"))).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap_or_else(|e| panic!("{j}: {e}"));
    }
    for s in ["fig12", "fig13", "baseline", "comfort_per_watt"] {
        let svg = std::fs::read_to_string(d1.join(format!("{s}.svg"))).unwrap();
        assert!(
            svg.contains("<svg") && svg.trim_end().ends_with("</svg>"),
            "{s}.svg"
        );
        let png = std::fs::read(d1.join(format!("{s}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{s}.png");
    }
    let html = std::fs::read_to_string(d1.join("report.html")).unwrap();
    assert_eq!(
        html.matches("<svg").count(),
        5,
        "four inlined figures and the animation"
    );
    // The pothole run, animated, beside the report and in it.
    let anim = std::fs::read_to_string(d1.join("animation.svg")).unwrap();
    assert!(anim.starts_with("<svg") && anim.contains("<animate ") && !anim.contains("<script"));
    assert!(anim.contains("fuzzy mode, the pothole of the impulse case"));
    assert!(html.contains("The leg in the pothole, animated"));
    assert!(
        !html.contains("<script") && !html.contains("<link"),
        "self-contained"
    );
    let md = std::fs::read_to_string(d1.join("report.md")).unwrap();
    assert!(md.contains("Table 7") && md.contains("paper"));
    assert!(md.contains("QUICK reproduction"), "a quick report says so");
    assert!(
        md.contains("](animation.svg)"),
        "the report shows the animation"
    );
    // The findings come before the contents, and name the mode that control.csv has lowest.
    let findings = md.find("> **Findings**").expect("a findings box");
    assert!(findings < md.find("Contents:").unwrap());
    let control = std::fs::read_to_string(d1.join("control.csv")).unwrap();
    let mut lines = control.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (wk, mode, class, speed) = (
        col("body_acc_wk_rms_mps2"),
        col("mode"),
        col("class"),
        col("speed_kmh"),
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let best = rows
        .iter()
        .filter(|r| r[class] == "C" && r[speed] == "60" && r[mode] != "passive")
        .min_by(|a, b| {
            let v = |r: &Vec<&str>| r[wk].parse::<f64>().unwrap_or(f64::INFINITY);
            v(a).total_cmp(&v(b))
        })
        .unwrap();
    let line = md[findings..]
        .lines()
        .find(|l| l.contains("Class C at 60 km/h"))
        .expect("a line for class C at 60 km/h");
    assert!(
        line.contains(&format!("`{}`'s", best[mode])),
        "{line} / best {}",
        best[mode]
    );
    assert!(
        md.contains("band=iso") && md.contains("10 × 10 s"),
        "both readings, records"
    );
    // On valve-fed muscles every active mode draws air through its valves and the supply
    // sags below its set pressure; the passive leg has no valves (empty cells).
    let valve = std::fs::read_to_string(d1.join("valve_control.csv")).unwrap();
    let mut lines = valve.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (mode, power, supply) = (
        col("mode"),
        col("compressor_power_w"),
        col("supply_pressure_min_pa"),
    );
    for r in lines.map(|l| l.split(',').collect::<Vec<&str>>()) {
        let p: f64 = r[power].parse().unwrap();
        if r[mode] == "passive" {
            assert_eq!((p, r[supply]), (0.0, ""), "{r:?}");
        } else {
            assert!(p > 0.0, "{r:?}");
            let s: f64 = r[supply].parse().unwrap();
            assert!(s < 8e5 && s > 0.0, "{r:?}");
        }
    }
    let (h, rows) = table(&d1, "comfort_per_watt.csv");
    assert_eq!(rows, 2 + 8 + 7, "passive, bias, the lqr and pid families");
    assert_eq!(h.last().map(String::as_str), Some("best_within_w"));
    assert!(md.contains("Comfort per watt") && md.contains("budget [W]"));

    let (c1, c2) = (csvs(&d1), csvs(&d2));
    assert_eq!(c1.keys().collect::<Vec<_>>(), c2.keys().collect::<Vec<_>>());
    for (name, bytes) in &c1 {
        assert!(bytes == &c2[name], "{name} differs between 1 and 2 threads");
    }
    let _ = (std::fs::remove_dir_all(&d1), std::fs::remove_dir_all(&d2));
}

/// The leg's time-domain runs are made in lanes, the modes of up to four roads together: each
/// is bit for bit the run made alone.
#[test]
fn each_time_domain_run_is_its_run_made_alone() {
    let config = ReproduceConfig {
        threads: Some(2),
        control_seeds: 0,
        reach_points: 0,
        ..tiny()
    };
    let r = reproduce(&kangaroo_sim::Model::default(), &config).unwrap();
    let mut checked = 0;
    for (case, runs) in r.cases.iter().zip(&r.leg) {
        for ((name, spec), modes) in case.runs.iter().zip(runs) {
            assert_eq!(modes.len(), case.modes.len());
            for (&mode, trace) in case.modes.iter().zip(modes) {
                let alone = kangaroo_experiments::leg_run(
                    &r.model,
                    spec,
                    None,
                    case.speed_kmh,
                    case.duration_s,
                    mode,
                    1,
                    name,
                )
                .unwrap();
                // Compared through their bits: a NaN metric equals itself.
                assert_eq!(
                    format!("{trace:?}"),
                    format!("{alone:?}"),
                    "{} {name} {}",
                    case.key,
                    mode.name()
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 5 * 3, "{checked} runs checked");
}
