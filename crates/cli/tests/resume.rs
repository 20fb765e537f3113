//! A `reproduce` or `ensemble` killed mid-run (SIGKILL) leaves only complete files under final
//! names, and `--resume` finishes the rest with the same files as an uninterrupted run.

mod common;
use common::{kangaroo, scratch};

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// `base`, `--out dir`, then `extra`.
fn command(base: &[&str], dir: &Path, extra: &[&str]) -> Vec<String> {
    let out = ["--out", dir.to_str().unwrap()];
    base.iter()
        .chain(&out)
        .chain(extra)
        .map(|s| s.to_string())
        .collect()
}

fn spawn(args: &[String]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_kangaroo"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("binary starts")
}

/// Polls `ready` until it holds, then kills `child` with SIGKILL. Fails if the child ends
/// first, so that the test never passes without an interruption.
fn kill_when(mut child: Child, what: &str, ready: impl Fn() -> bool) {
    let start = Instant::now();
    while !ready() {
        if let Some(status) = child.try_wait().expect("child status") {
            panic!("the run ended ({status}) before {what}: make it longer");
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no {what} after 120 s"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("SIGKILL");
    let status = child.wait().expect("child reaped");
    assert!(!status.success(), "the killed run reported success");
}

/// Fields of a CSV line, commas inside double quotes not counting.
fn fields(line: &str) -> usize {
    let mut quoted = false;
    1 + line
        .chars()
        .filter(|&c| {
            if c == '"' {
                quoted = !quoted;
            }
            c == ',' && !quoted
        })
        .count()
}

/// Every file of `dir` not hidden, by name.
fn visible(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), p))
        .filter(|(n, _)| !n.starts_with('.'))
        .map(|(n, p)| (n, std::fs::read(p).unwrap()))
        .collect()
}

/// Every visible file of `dir` is whole: CSV with a header and rows of its field count ending
/// in a newline, JSON that parses, PNG ending in its IEND chunk, SVG closed.
fn assert_complete(dir: &Path) {
    for (name, bytes) in visible(dir) {
        let text = || String::from_utf8(bytes.clone()).expect("UTF-8");
        match name.rsplit('.').next().unwrap_or("") {
            "csv" => {
                let t = text();
                assert!(t.ends_with('\n'), "{name} does not end with a newline");
                let mut lines = t.lines();
                let header = lines.next().unwrap_or_else(|| panic!("{name} is empty"));
                for l in lines {
                    assert_eq!(fields(l), fields(header), "{name}: row `{l}`");
                }
            }
            "json" => {
                serde_json::from_slice::<serde_json::Value>(&bytes)
                    .unwrap_or_else(|e| panic!("{name} does not parse: {e}"));
            }
            "png" => assert!(bytes.ends_with(&[0xae, 0x42, 0x60, 0x82]), "{name} is cut"),
            "svg" => assert!(text().trim_end().ends_with("</svg>"), "{name} is cut"),
            _ => assert!(!bytes.is_empty(), "{name} is empty"),
        }
    }
}

fn cache_entries(dir: &Path) -> usize {
    let Ok(fps) = std::fs::read_dir(dir.join(".cache")) else {
        return 0;
    };
    fps.filter_map(|e| std::fs::read_dir(e.ok()?.path()).ok())
        .flatten()
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.file_name().to_string_lossy().ends_with(".bin"))
        })
        .count()
}

#[test]
fn killed_reproduce_leaves_complete_files_and_resumes_to_the_same_results() {
    let (cut, whole) = (scratch("reproduce-cut"), scratch("reproduce-whole"));
    const BASE: [&str; 3] = ["reproduce", "--quick", "--quiet"];
    let args = command(&BASE, &cut, &["--threads", "1"]);
    kill_when(spawn(&args), "the first finished simulation", || {
        cache_entries(&cut) >= 1
    });
    assert!(
        !cut.join("report.html").exists() && !cut.join("run.json").exists(),
        "the kill came after the reproduction was written"
    );
    assert_complete(&cut);

    let o = kangaroo(&command(&BASE, &cut, &["--threads", "1", "--resume"]));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("kept from the interrupted run"), "{stdout}");
    assert_complete(&cut);

    let o = kangaroo(&command(&BASE, &whole, &["--threads", "2"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (visible(&cut), visible(&whole));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    // run.json and the reports hold wall times; everything else is the same bytes.
    for (name, bytes) in &a {
        if !["run.json", "report.md", "report.html"].contains(&name.as_str()) {
            assert!(bytes == &b[name], "{name} differs after the resume");
        }
    }
    assert!(a.keys().filter(|n| n.ends_with(".csv")).count() >= 10);

    // Regression: one flipped byte in a kept result was read back as a changed number. It now
    // fails its checksum, is computed again with a note, and the files are the same.
    let kept: Vec<_> = std::fs::read_dir(cut.join(".cache"))
        .unwrap()
        .flat_map(|fp| std::fs::read_dir(fp.unwrap().path()).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bin"))
        .collect();
    let victim = kept
        .iter()
        .max_by_key(|p| p.metadata().unwrap().len())
        .unwrap();
    let mut bytes = std::fs::read(victim).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0x01;
    std::fs::write(victim, bytes).unwrap();
    let o = kangaroo(&command(&BASE, &cut, &["--threads", "1", "--resume"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let note = String::from_utf8_lossy(&o.stderr);
    assert!(
        note.contains("1 kept results") && note.contains("checksum"),
        "{note}"
    );
    let again = visible(&cut);
    for (name, bytes) in &again {
        if !["run.json", "report.md", "report.html"].contains(&name.as_str()) {
            assert!(
                bytes == &b[name],
                "{name} differs after a corrupt kept result"
            );
        }
    }
    // Provenance in run.json and the report, a table of contents with anchors.
    let run: serde_json::Value = serde_json::from_slice(&b["run.json"]).unwrap();
    assert_eq!(run["provenance"]["command_line"][1], "reproduce");
    let html = String::from_utf8_lossy(&b["report.html"]);
    assert!(html.contains("<h2 id=\"provenance\">") && html.contains("href=\"#provenance\""));
    let _ = std::fs::remove_dir_all(&cut);
    let _ = std::fs::remove_dir_all(&whole);
}

#[test]
fn killed_ensemble_leaves_complete_files_and_resumes_to_the_same_results() {
    let (cut, whole) = (scratch("ensemble-cut"), scratch("ensemble-whole"));
    const BASE: [&str; 8] = [
        "ensemble",
        "--count",
        "120",
        "--duration",
        "0.2",
        "--modes",
        "passive",
        "--quiet",
    ];
    let args = command(&BASE, &cut, &["--threads", "1"]);
    // A row is kept once both files hold it (`runs.csv`'s row is flushed before
    // `timing.csv`'s): the kill waits for a complete row in each.
    let partials = [
        cut.join(".runs.csv.partial"),
        cut.join(".timing.csv.partial"),
    ];
    kill_when(spawn(&args), "the first complete row", || {
        partials
            .iter()
            .all(|p| std::fs::read(p).is_ok_and(|b| b.iter().filter(|&&c| c == b'\n').count() >= 2))
    });
    assert!(
        !cut.join("runs.csv").exists() && !cut.join("distribution.csv").exists(),
        "the kill came after the study was written"
    );
    assert!(cut.join("plan.json").exists());
    assert_complete(&cut);

    // Another study in the same directory is refused, naming the flag.
    let mut other = command(&BASE, &cut, &["--resume"]);
    other[2] = "121".into();
    let o = kangaroo(&other);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--resume") && err.contains("`count` (120 then, 121 now)"),
        "{err}"
    );

    let o = kangaroo(&command(&BASE, &cut, &["--threads", "1", "--resume"]));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        stdout.contains("kept from the interrupted study"),
        "{stdout}"
    );
    assert_complete(&cut);

    let o = kangaroo(&command(&BASE, &whole, &["--threads", "2"]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (visible(&cut), visible(&whole));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    for name in [
        "runs.csv",
        "distribution.csv",
        "distribution.json",
        "plan.json",
    ] {
        assert!(a[name] == b[name], "{name} differs after the resume");
    }
    let runs = |m: &BTreeMap<String, Vec<u8>>, f: &str| {
        String::from_utf8_lossy(&m[f])
            .lines()
            .skip(1)
            .map(|l| l.split(',').next().unwrap().to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(runs(&a, "timing.csv"), runs(&b, "timing.csv"));
    assert_eq!(runs(&a, "runs.csv").len(), 120);
    let _ = std::fs::remove_dir_all(&cut);
    let _ = std::fs::remove_dir_all(&whole);
}

#[test]
fn an_interrupted_ensemble_keeps_every_run_it_finished() {
    // Was: rows buffered in chunks of 32 per thread; ≈ 25 runs done, the partial file was
    // empty, and `--resume` ran everything again.
    let cut = scratch("ensemble-prompt");
    const BASE: [&str; 8] = [
        "ensemble",
        "--count",
        "40",
        "--duration",
        "1",
        "--modes",
        "passive",
        "--quiet",
    ];
    // The rows both files hold (`runs.csv`'s row is flushed before `timing.csv`'s).
    let partials = [
        cut.join(".runs.csv.partial"),
        cut.join(".timing.csv.partial"),
    ];
    let rows = || {
        partials
            .iter()
            .map(|p| {
                std::fs::read(p)
                    .map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count())
                    .saturating_sub(1)
            })
            .min()
            .unwrap_or(0)
    };
    kill_when(
        spawn(&command(&BASE, &cut, &["--threads", "2"])),
        "five finished runs on disk",
        || rows() >= 5,
    );
    let kept = rows();
    assert_complete(&cut);
    let o = kangaroo(&command(&BASE, &cut, &["--threads", "2", "--resume"]));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let resumed: usize = stdout
        .split(" kept from the interrupted study")
        .next()
        .and_then(|s| s.rsplit('(').next())
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or_else(|| panic!("no kept count in {stdout}"));
    assert!(resumed >= kept, "kept {resumed} of the {kept} rows on disk");
    let _ = std::fs::remove_dir_all(&cut);
}

#[test]
fn a_second_process_on_the_same_output_is_refused_at_once() {
    // Was: the second failed after 37 s with "No such file or directory (os error 2)".
    let dir = scratch("ensemble-lock");
    const BASE: [&str; 8] = [
        "ensemble",
        "--count",
        "400",
        "--duration",
        "1",
        "--modes",
        "passive",
        "--quiet",
    ];
    let first = spawn(&command(&BASE, &dir, &["--threads", "1"]));
    let started = Instant::now();
    while !dir.join("plan.json").exists() {
        assert!(started.elapsed() < Duration::from_secs(60), "no plan.json");
        std::thread::sleep(Duration::from_millis(5));
    }
    let o = kangaroo(&command(&BASE, &dir, &["--threads", "1"]));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("in use by another kangaroo process"), "{err}");
    kill_when(first, "the refusal", || true);
    // The killed holder leaves no stale lock: a resume takes the directory over.
    let o = kangaroo(&command(
        &[
            "ensemble",
            "--count",
            "2",
            "--duration",
            "0.1",
            "--modes",
            "passive",
            "--quiet",
        ],
        &dir,
        &[],
    ));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn progress_is_printed_as_plain_lines_when_stderr_is_not_a_terminal() {
    // Was: nothing at all in a log; the README's ensemble example ran 238 s in silence.
    let dir = scratch("ensemble-lines");
    let o = kangaroo(&command(
        &[
            "ensemble",
            "--count",
            "3",
            "--duration",
            "0.1",
            "--modes",
            "passive",
        ],
        &dir,
        &[],
    ));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("3/3 runs (100.0 %)"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
