//! The study's files and their row formats, written and read back here alone. Computed numbers
//! are rounded to 12 significant digits and written shortest ([`kangaroo_sim::number`]),
//! so a file is identical on every machine.
//!
//! - `runs.csv`: `run,seed,mode,<grid keys>,status,<metrics>`, one row per run in run order;
//!   deterministic (the same bytes for any thread count or sharding). Read back by
//!   [`RunsFile`], one metric column at a time in groups of one mode at one grid point, for
//!   the distributions and the console table.
//! - `timing.csv`: `run,wall_time_s,rhs_evaluations`, which varies from machine to machine.
//! - `plan.json`: what identifies the study (see [`crate::Plan::record`]).
//! - `distribution.csv` / `distribution.json`: each metric's distribution per mode and grid
//!   point, computed from `runs.csv` alone.
//! - `distribution.svg` / `distribution.png`: the box plot of `runs.csv`, drawn by the report
//!   layer once the `kangaroo ensemble` command has written the study (`DISTRIBUTION_PLOTS`).

use crate::error::StudyError;
use crate::metrics::{RunMetrics, metric_columns};
use crate::plan::{Plan, RunSpec};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::fs;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

/// Summary rows.
pub const RUNS_CSV: &str = "runs.csv";
/// Wall time and work per run.
pub const TIMING_CSV: &str = "timing.csv";
/// The study's identity.
pub const PLAN_JSON: &str = "plan.json";
/// Columns of `runs.csv` before the grid keys.
pub const LEADING: [&str; 3] = ["run", "seed", "mode"];

/// How a run ended, as written in the `status` column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Completed.
    Ok,
    /// The controller could not be built.
    Controller,
    /// The run stopped on a fault (divergence, loop closure, step size).
    Failed,
}

impl Status {
    /// The word in `runs.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Controller => "controller_error",
            Status::Failed => "run_failed",
        }
    }
}

/// The header of `runs.csv` for `plan`.
pub fn runs_header(plan: &Plan) -> String {
    let mut cols: Vec<&str> = LEADING.to_vec();
    cols.extend(plan.grid.iter().map(|a| a.key.as_str()));
    cols.push("status");
    let metrics = metric_columns(plan);
    cols.extend(metrics.iter().map(String::as_str));
    cols.join(",")
}

/// One `runs.csv` row (no newline), its metrics in `plan`'s columns. A failed run has empty
/// metric cells.
pub fn runs_row(plan: &Plan, spec: &RunSpec, status: Status, m: Option<&RunMetrics>) -> String {
    let mut s = format!("{},{},{}", spec.index, spec.seed, spec.mode.name());
    for v in &plan.points[spec.point].values {
        let _ = write!(s, ",{v}");
    }
    let _ = write!(s, ",{}", status.name());
    let columns = metric_columns(plan);
    match m {
        // Each in its column, empty where the run has no such metric (a passive half car's
        // actuators).
        Some(m) => {
            let numbers: Vec<String> = columns
                .into_iter()
                .filter(|c| !crate::metrics::is_text_metric(c))
                .collect();
            s.push_str(&m.csv_cells(&numbers));
        }
        None => s.push_str(&",".repeat(columns.len())),
    }
    s
}

/// The header of `timing.csv`.
pub const TIMING_HEADER: &str = "run,wall_time_s,rhs_evaluations";

/// The run index in column 0 of a row.
pub fn run_index(line: &str) -> Option<u64> {
    line.split(',').next()?.parse().ok()
}

/// The temporary name a file is written under until complete.
pub fn partial(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.partial"))
}

/// Writes `plan.json`.
pub fn write_plan(dir: &Path, record: &serde_json::Value) -> Result<(), StudyError> {
    let path = dir.join(PLAN_JSON);
    let text = serde_json::to_string_pretty(record).expect("a JSON value serialises");
    kangaroo_sim::write_atomic(&path, |w| writeln!(w, "{text}")).map_err(StudyError::writing(&path))
}

/// A `runs.csv` read back: its header, and one metric column at a time over its rows (the file
/// is read again for each column, so memory holds one number per run, not one row).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunsFile {
    path: PathBuf,
    cols: Vec<String>,
    status: usize,
}

/// The runs of one mode at one grid point in a `runs.csv`, with their cells of one metric.
#[derive(Debug, Clone, PartialEq)]
pub struct RunGroup {
    /// Controller mode.
    pub mode: String,
    /// Grid values, one per grid key ([`RunsFile::keys`]).
    pub point: Vec<String>,
    /// Index of the first group at the same grid point (the group itself for the first).
    pub first_at_point: usize,
    /// `(seed, value)` of each run, in run order; the value is `None` where the cell holds no
    /// number (a run that failed).
    pub cells: Vec<(u64, Option<f64>)>,
}

impl RunsFile {
    /// Reads the header of the `runs.csv` at `path`; one without a `status` column is
    /// [`StudyError::Merge`].
    pub fn open(path: &Path) -> Result<Self, StudyError> {
        let f = fs::File::open(path).map_err(StudyError::reading(path))?;
        let line = BufReader::new(f)
            .lines()
            .next()
            .transpose()
            .map_err(StudyError::reading(path))?
            .unwrap_or_default();
        let cols: Vec<String> = line.split(',').map(str::to_string).collect();
        let status = cols
            .iter()
            .position(|c| c == "status")
            .ok_or_else(|| StudyError::Merge {
                dir: path.to_path_buf(),
                why: "no `status` column".into(),
            })?;
        Ok(Self {
            path: path.to_path_buf(),
            cols,
            status,
        })
    }

    /// The grid keys, in axis order (the columns between `mode` and `status`).
    pub fn keys(&self) -> &[String] {
        &self.cols[LEADING.len()..self.status]
    }

    /// The metric columns, in order (those after `status`, text ones included).
    pub fn metrics(&self) -> &[String] {
        &self.cols[self.status + 1..]
    }

    /// The groups of the runs (one per mode at each grid point, in order of first appearance,
    /// that is run order) with their cells of metric column `m` (an index into
    /// [`RunsFile::metrics`]). One pass over the file; a row with another number of cells than
    /// the header is [`StudyError::Merge`].
    pub fn groups(&self, m: usize) -> Result<Vec<RunGroup>, StudyError> {
        let runs = &self.path;
        let col = self.status + 1 + m;
        let mut groups: Vec<RunGroup> = Vec::new();
        let mut index: HashMap<String, usize> = HashMap::new();
        let mut first_at: HashMap<String, usize> = HashMap::new();
        let f = fs::File::open(runs).map_err(StudyError::reading(runs))?;
        for line in BufReader::new(f).lines().skip(1) {
            let line = line.map_err(StudyError::reading(runs))?;
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != self.cols.len() {
                return Err(StudyError::Merge {
                    dir: runs.to_path_buf(),
                    why: format!(
                        "a row with {} cells, not {}: `{line}`",
                        cells.len(),
                        self.cols.len()
                    ),
                });
            }
            let point = &cells[LEADING.len()..self.status];
            let g = match index.get(&cells[2..self.status].join(",")) {
                Some(&g) => g,
                None => {
                    let first_at_point = *first_at.entry(point.join(",")).or_insert(groups.len());
                    groups.push(RunGroup {
                        mode: cells[2].to_string(),
                        point: point.iter().map(|v| v.to_string()).collect(),
                        first_at_point,
                        cells: Vec::new(),
                    });
                    index.insert(cells[2..self.status].join(","), groups.len() - 1);
                    groups.len() - 1
                }
            };
            let seed = cells[1].parse().unwrap_or(0);
            groups[g].cells.push((seed, cells[col].parse().ok()));
        }
        Ok(groups)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_are_read_back_in_groups_of_a_mode_at_a_grid_point() {
        let dir = std::env::temp_dir().join(format!("kangaroo-runs-file-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join(RUNS_CSV);
        fs::write(
            &path,
            "run,seed,mode,k,status,a,comfort_band\n\
             0,1,passive,1,ok,2.5,x\n\
             1,1,pid,1,run_failed,,\n\
             2,2,passive,1,ok,3.5,x\n\
             3,2,pid,1,ok,NaN,x\n\
             4,1,passive,2,ok,1,x\n",
        )
        .unwrap();
        let file = RunsFile::open(&path).unwrap();
        assert_eq!(file.keys(), ["k"]);
        assert_eq!(file.metrics(), ["a", "comfort_band"]);
        let g = file.groups(0).unwrap();
        let shape: Vec<(&str, &[String], usize)> = g
            .iter()
            .map(|g| (g.mode.as_str(), g.point.as_slice(), g.first_at_point))
            .collect();
        assert_eq!(
            shape,
            [
                ("passive", &["1".to_string()][..], 0),
                ("pid", &["1".to_string()][..], 0),
                ("passive", &["2".to_string()][..], 2),
            ]
        );
        assert_eq!(g[0].cells, [(1, Some(2.5)), (2, Some(3.5))]);
        assert_eq!(g[1].cells[0], (1, None));
        assert!(g[1].cells[1].1.unwrap().is_nan());
        fs::write(&path, "run,seed,mode,status,a\n0,1,passive,ok\n").unwrap();
        let e = RunsFile::open(&path).unwrap().groups(0).unwrap_err();
        assert!(e.to_string().contains("a row with 4 cells, not 5"), "{e}");
        fs::write(&path, "run,seed,mode,a\n").unwrap();
        assert!(RunsFile::open(&path).is_err());
        fs::remove_dir_all(&dir).unwrap();
    }
}
