//! `kangaroo sensitivity` end to end on a tiny design with short runs: bad input exits with
//! code 2 naming the flag; a study writes its files, the same bytes on 1 and 2 threads, and an
//! interrupted study resumes to the same samples and indices.

mod common;
use common::{kangaroo, scratch};

use std::path::Path;

fn study(method: &str, samples: &str, threads: &str, out: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "sensitivity",
        "--param",
        "leg.tyre.stiffness=150000..250000",
        "--param",
        "leg.foot.damping=1000..4000:log",
        "--param",
        "road.band=iso,paper",
        "--metric",
        "body_acc_rms_mps2,body_z_rms_m",
        "--road",
        "iso8608:class=D",
        "--duration",
        "0.4",
        "--seeds",
        "1..2",
        "--method",
        method,
        "--samples",
        samples,
        "--threads",
        threads,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = kangaroo(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn read(dir: &Path, f: &str) -> String {
    std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"))
}

#[test]
fn morris_is_the_same_on_any_thread_count_and_resumes_to_the_same_files() {
    let (one, two) = (scratch("m1"), scratch("m2"));
    study("morris", "2", "1", &one, &[]);
    study("morris", "2", "2", &two, &[]);
    let samples = read(&one, "samples.csv");
    assert_eq!(samples, read(&two, "samples.csv"));
    assert_eq!(read(&one, "indices.csv"), read(&two, "indices.csv"));
    assert_eq!(samples.lines().count(), 1 + 2 * 4, "{samples}");
    assert!(samples.starts_with(
        "point,leg.tyre.stiffness,leg.foot.damping,road.band,body_acc_rms_mps2,body_z_rms_m,failed\n"
    ));
    let indices = read(&one, "indices.csv");
    assert!(indices.starts_with("metric,param,mu,mu_star,sigma,effects\n"));
    assert_eq!(indices.lines().count(), 1 + 2 * 3);
    // The stiffness moves the acceleration: μ* > 0 from real runs.
    let mu_star: f64 = indices
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(3)
        .unwrap()
        .parse()
        .unwrap();
    assert!(mu_star > 0.0, "{indices}");
    let json: serde_json::Value = serde_json::from_str(&read(&one, "indices.json")).unwrap();
    let span = &json["spans"][0];
    assert_eq!(span["metric"], "body_acc_rms_mps2");
    let (lo, hi) = (span["min"].as_f64().unwrap(), span["max"].as_f64().unwrap());
    assert!(0.0 < lo && lo < hi, "{span}");
    for f in ["indices.json", "plan.json", "morris.svg", "morris.png"] {
        assert!(one.join(f).exists(), "{f}");
    }
    // Interrupt: keep the header, three rows and half a fourth, as a kill leaves them.
    let keep: String = samples.lines().take(4).map(|l| format!("{l}\n")).collect();
    let cut = format!("{keep}{}", &samples.lines().nth(4).unwrap()[..5]);
    std::fs::remove_file(one.join("samples.csv")).unwrap();
    std::fs::write(one.join(".samples.csv.partial"), cut).unwrap();
    let said = study("morris", "2", "2", &one, &["--resume"]);
    assert!(said.contains("3 kept"), "{said}");
    assert_eq!(read(&one, "samples.csv"), samples);
    assert_eq!(read(&one, "indices.csv"), read(&two, "indices.csv"));
    for d in [one, two] {
        std::fs::remove_dir_all(d).unwrap();
    }
}

#[test]
fn sobol_writes_intervals_and_its_chart() {
    let out = scratch("s");
    study("sobol", "4", "0", &out, &[]);
    assert_eq!(read(&out, "samples.csv").lines().count(), 1 + 4 * 5);
    let indices = read(&out, "indices.csv");
    assert!(indices.starts_with("metric,param,s1,s1_lo,s1_hi,st,st_lo,st_hi,rows\n"));
    assert!(out.join("sobol.svg").exists() && out.join("sobol.png").exists());
    std::fs::remove_dir_all(out).unwrap();
}

#[test]
fn bad_input_exits_with_code_2_naming_the_flag() {
    let out = scratch("bad");
    let out = out.to_str().unwrap();
    for (flag, value, extra) in [
        ("--param", "leg.tyre.stifness=1..2", vec![]),
        ("--param", "road.bnd=iso,paper", vec![]),
        ("--metric", "body_acc_rms", vec![]),
        ("--method", "fast", vec![]),
        ("--seeds", "5..1", vec![]),
        ("--samples", "0", vec![]),
        ("--levels", "3", vec![]),
        ("--resume", out, vec!["--metric", "body_z_rms_m"]),
    ] {
        let mut args = vec![
            "sensitivity",
            "--param",
            "leg.tyre.mass=30..50",
            "--metric",
            "body_acc_rms_mps2",
            "--duration",
            "0.1",
            "--quiet",
            "--out",
            out,
        ];
        for (f, v) in [("--seeds", "1"), ("--samples", "1")] {
            if f != flag {
                args.extend([f, v]);
            }
        }
        if flag == "--resume" {
            let o = kangaroo(&args);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            args.push("--resume");
            args.extend(extra);
        } else {
            args.extend([flag, value]);
        }
        let o = kangaroo(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(
            err.contains(flag) && err.contains(value),
            "{flag} {value}: {err}"
        );
    }
}
