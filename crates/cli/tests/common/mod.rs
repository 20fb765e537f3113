//! Helpers shared by the command line's integration tests.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the `kangaroo` binary with `args` and waits for it.
pub fn kangaroo<S: AsRef<OsStr>>(args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kangaroo"))
        .args(args)
        .output()
        .expect("binary runs")
}

/// A directory of its own for `name` in this test file and process, removed if a run before
/// left it.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "kangaroo-{}-{name}-{}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A run's standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Significant digits of a number cell as written (`0.0249174` has 6; text cells have 0).
pub fn significant_digits(cell: &str) -> usize {
    if cell.parse::<f64>().is_err() {
        return 0;
    }
    let mantissa = cell.split(['e', 'E']).next().unwrap_or("");
    let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
    digits.trim_start_matches('0').trim_end_matches('0').len()
}

/// The first cell of the CSV `text` with more significant digits than result files write
/// (12, `kangaroo_analysis::number`), if any.
pub fn float_noise(text: &str) -> Option<String> {
    text.lines()
        .flat_map(|l| l.split(','))
        .find(|c| significant_digits(c) > 12)
        .map(str::to_string)
}
