//! Running a sensitivity study into its directory: `plan.json` first, then `samples.csv`
//! streamed in point order under a temporary name (flushed after every row, renamed when
//! complete), then `indices.csv` and `indices.json`.
//!
//! Resuming: `plan.json` must be byte for byte the one this plan writes; the complete rows of
//! `samples.csv` (ending with a newline, holding the point index expected at that position,
//! every field present) are kept, read back exactly (numbers are written in Rust's shortest
//! round-trip form), and only the remaining points run. The result is the same file an
//! uninterrupted study writes, whatever the thread count.

use crate::batch;
use crate::error::StudyError;
use crate::progress::Progress;
use crate::sensitivity::{Design, Indices, PointResult, SensitivityPlan};
use kangaroo_analysis::number;
use kangaroo_sim::RoadTables;
use kangaroo_sim::write_atomic;
use serde::Serialize;
use std::fs;
use std::io::Write as _;
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

/// The study's record, written first.
pub const SENSITIVITY_PLAN_JSON: &str = "plan.json";
/// Every evaluated point and its metrics.
pub const SAMPLES_CSV: &str = "samples.csv";
/// The indices as a table.
pub const INDICES_CSV: &str = "indices.csv";
/// The indices with the design.
pub const INDICES_JSON: &str = "indices.json";

/// A finished study.
#[derive(Debug, Clone)]
pub struct SensitivityDone {
    /// Unit coordinates of every point.
    pub points: Vec<Vec<f64>>,
    /// Each point's metric means.
    pub results: Vec<PointResult>,
    /// Per metric, its indices.
    pub indices: Vec<(String, Indices)>,
    /// Points kept from an interrupted study.
    pub resumed: usize,
    /// Points with a failed run.
    pub failed: usize,
    /// When some points failed: how many, and the first failure ([`crate::check_failures`]).
    pub failures: Option<String>,
    /// Wall time of this invocation [s].
    pub wall_time_s: f64,
    /// The output directory.
    pub dir: PathBuf,
}

/// The smallest and largest value of a metric over the points that have one: the band the
/// parameters' ranges span (at least; a sample does not find the extremes of the box).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Span {
    /// Metric name.
    pub metric: String,
    /// Least value over the points.
    pub min: f64,
    /// Greatest value over the points.
    pub max: f64,
}

/// Each metric's [`Span`] over `results`.
pub fn spans(plan: &SensitivityPlan, results: &[PointResult]) -> Vec<Span> {
    plan.metrics
        .iter()
        .enumerate()
        .map(|(m, metric)| {
            let v = results
                .iter()
                .map(|r| r.values[m])
                .filter(|v| v.is_finite());
            Span {
                metric: metric.clone(),
                min: v.clone().fold(f64::INFINITY, f64::min),
                max: v.fold(f64::NEG_INFINITY, f64::max),
            }
        })
        .collect()
}

#[derive(Serialize)]
struct IndicesFile<'a> {
    design: &'a Design,
    params: Vec<&'a str>,
    points: usize,
    failed_points: usize,
    runs_per_point: usize,
    spans: Vec<Span>,
    metrics: Vec<MetricIndices<'a>>,
}

#[derive(Serialize)]
struct MetricIndices<'a> {
    metric: &'a str,
    indices: &'a Indices,
}

/// Points per job of a study on `seeds` seeds with `points` points left on `threads`
/// threads: the fewest whose runs fill whole groups of lanes (four points on one or three
/// seeds, two on two, one on four), fewer where that would leave a thread without a job.
fn points_per_job(seeds: usize, points: usize, threads: usize) -> usize {
    let seeds = seeds.max(1);
    let lanes = kangaroo_sim::LANES;
    let gcd = (1..=lanes.min(seeds))
        .rev()
        .find(|&d| lanes.is_multiple_of(d) && seeds.is_multiple_of(d))
        .unwrap_or(1);
    (lanes / gcd).min(points.div_ceil(threads.max(1))).max(1)
}

/// Runs (or, with `resume`, continues) `plan` into `dir` on `threads` threads. A study none of
/// whose points has a value (each has a failed run) writes its files and is
/// [`StudyError::NoneSucceeded`]; one with some failed points says so in
/// [`SensitivityDone::failures`].
pub fn run_sensitivity(
    plan: &SensitivityPlan,
    dir: &Path,
    threads: usize,
    progress: &dyn Progress,
    resume: bool,
) -> Result<SensitivityDone, StudyError> {
    let start = std::time::Instant::now();
    let _lock = kangaroo_sim::DirLock::acquire(dir)
        .map_err(|e| StudyError::input("--out", dir.display(), e))?;
    let text = serde_json::to_string_pretty(plan).expect("a plan serialises") + "\n";
    let plan_path = dir.join(SENSITIVITY_PLAN_JSON);
    let previous = fs::read_to_string(&plan_path).ok();
    let keep = resume && previous.is_some();
    if keep && previous.as_deref() != Some(text.as_str()) {
        return Err(StudyError::input(
            "--resume",
            dir.display(),
            format!(
                "the directory holds another study (its {SENSITIVITY_PLAN_JSON} differs); give the same flags and model, another --out, or no --resume"
            ),
        ));
    }
    let samples = dir.join(SAMPLES_CSV);
    let partial = dir.join(format!(".{SAMPLES_CSV}.partial"));
    if keep {
        if samples.exists() {
            fs::rename(&samples, &partial).map_err(StudyError::writing(&partial))?;
        }
    } else {
        for f in [
            &samples,
            &partial,
            &dir.join(INDICES_CSV),
            &dir.join(INDICES_JSON),
        ] {
            match fs::remove_file(f) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(StudyError::writing(f)(e));
                }
                _ => {}
            }
        }
        write_atomic(&plan_path, |w| w.write_all(text.as_bytes()))
            .map_err(StudyError::writing(&plan_path))?;
    }
    let points = plan.points();
    let header = header(plan);
    let (mut results, end) = read_kept(plan, &partial, &header)?;
    let resumed = results.len();
    let file = fs::OpenOptions::new()
        .create(true)
        .write(true)
        .truncate(false)
        .open(&partial)
        .map_err(StudyError::writing(&partial))?;
    file.set_len(end).map_err(StudyError::writing(&partial))?;
    let mut w = std::io::BufWriter::new(file);
    use std::io::Seek as _;
    w.seek(std::io::SeekFrom::End(0))
        .map_err(StudyError::writing(&partial))?;
    if end == 0 {
        writeln!(w, "{header}").map_err(StudyError::writing(&partial))?;
    }
    let mut io_error = None;
    let rest = &points[resumed..];
    let roads = RoadTables::default();
    // A job is a few neighbouring points, whose runs fill the lanes together.
    let per_job = points_per_job(plan.seeds.len(), rest.len(), batch::thread_count(threads));
    let jobs: Vec<&[Vec<f64>]> = rest.chunks(per_job).collect();
    batch::run_ordered(
        jobs.len(),
        None,
        threads,
        |j| plan.evaluate_points(jobs[j], &roads),
        |j, done| {
            for (k, r) in done.into_iter().enumerate() {
                let i = j * per_job + k;
                let row = row(plan, resumed + i, &rest[i], &r);
                if let Err(e) = writeln!(w, "{row}").and_then(|_| w.flush()) {
                    io_error = Some(e);
                    return ControlFlow::Break(());
                }
                for _ in &plan.seeds {
                    progress.run_done();
                }
                results.push(r);
            }
            ControlFlow::Continue(())
        },
    )
    .map_err(|e| StudyError::input("--threads", e.threads, e.why))?;
    progress.finish();
    if let Some(e) = io_error {
        return Err(StudyError::writing(&partial)(e));
    }
    drop(w);
    fs::rename(&partial, &samples).map_err(StudyError::writing(&samples))?;
    let indices: Vec<(String, Indices)> = (0..plan.metrics.len())
        .map(|m| (plan.metrics[m].clone(), plan.indices(&points, &results, m)))
        .collect();
    let failed = results.iter().filter(|r| r.failed.is_some()).count();
    write_indices(plan, dir, &indices, &results, points.len(), failed)?;
    let first = results
        .iter()
        .enumerate()
        .find_map(|(i, r)| r.failed.as_ref().map(|why| format!("point {i}: {why}")));
    let failures =
        crate::error::check_failures("point", failed as u64, points.len() as u64, first.clone())?;
    // Points that ran but too few to compute any index (a Morris trajectory needs both of its
    // points, a Sobol' row all of its): the study has no answer, as if none had run.
    let computed = |i: &Indices| match i {
        Indices::Morris(v) => v.iter().any(|m| m.effects > 0 && m.mu_star.is_finite()),
        Indices::Sobol(s) => s.rows > 0 && s.params.iter().any(|p| p.s1.value.is_finite()),
    };
    // Points that all ran, but a metric none of whose runs has a value: absent in these runs.
    if failed == 0
        && let Some((metric, _)) = indices.iter().find(|(_, i)| !computed(i))
    {
        return Err(StudyError::input(
            "--metric",
            metric,
            "no point has a value of this metric: it is absent in these runs (the valve \
             metrics need pam.dynamics = \"valve\", and a passive leg has no valves)",
        ));
    }
    if failed > 0 && !indices.iter().any(|(_, i)| computed(i)) {
        return Err(StudyError::NoIndex {
            failed: failed as u64,
            total: points.len() as u64,
            first: first.unwrap_or_else(|| "not known".into()),
        });
    }
    Ok(SensitivityDone {
        points,
        results,
        indices,
        resumed,
        failed,
        failures,
        wall_time_s: start.elapsed().as_secs_f64(),
        dir: dir.to_path_buf(),
    })
}

fn header(plan: &SensitivityPlan) -> String {
    let keys: Vec<&str> = plan.space.params.iter().map(|p| p.key.as_str()).collect();
    format!("point,{},{},failed", keys.join(","), plan.metrics.join(","))
}

fn row(plan: &SensitivityPlan, i: usize, u: &[f64], r: &PointResult) -> String {
    let mut s = i.to_string();
    for (p, &x) in plan.space.params.iter().zip(u) {
        s.push(',');
        s.push_str(&p.value(x).replace(',', ";"));
    }
    for v in &r.values {
        s.push(',');
        if v.is_finite() {
            s.push_str(&v.to_string());
        }
    }
    s.push(',');
    if let Some(why) = &r.failed {
        s.push_str(&why.replace([',', '\n', '\r'], ";"));
    }
    s
}

/// The complete rows of an interrupted `samples.csv` and the byte offset after them (0: none,
/// the header to be written).
fn read_kept(
    plan: &SensitivityPlan,
    path: &Path,
    header: &str,
) -> Result<(Vec<PointResult>, u64), StudyError> {
    let text = match fs::read(path) {
        Ok(t) => String::from_utf8_lossy(&t).into_owned(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((Vec::new(), 0)),
        Err(e) => return Err(StudyError::reading(path)(e)),
    };
    let Some(body) = text.strip_prefix(&format!("{header}\n")) else {
        return Ok((Vec::new(), 0));
    };
    let (k, m) = (plan.space.dim(), plan.metrics.len());
    let mut kept = Vec::new();
    let mut end = header.len() + 1;
    for line in body.split_inclusive('\n') {
        let Some(line) = line.strip_suffix('\n') else {
            break;
        };
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != k + m + 2 || f[0] != kept.len().to_string() {
            break;
        }
        let values: Vec<f64> = f[k + 1..k + 1 + m]
            .iter()
            .map(|v| v.parse().unwrap_or(f64::NAN))
            .collect();
        let failed = (!f[k + m + 1].is_empty()).then(|| f[k + m + 1].to_string());
        kept.push(PointResult { values, failed });
        end += line.len() + 1;
    }
    Ok((kept, end as u64))
}

fn write_indices(
    plan: &SensitivityPlan,
    dir: &Path,
    indices: &[(String, Indices)],
    results: &[PointResult],
    points: usize,
    failed: usize,
) -> Result<(), StudyError> {
    let keys: Vec<&str> = plan.space.params.iter().map(|p| p.key.as_str()).collect();
    let mut csv = String::new();
    match plan.design {
        Design::Morris(_) => csv.push_str("metric,param,mu,mu_star,sigma,effects\n"),
        Design::Sobol(_) => csv.push_str("metric,param,s1,s1_lo,s1_hi,st,st_lo,st_hi,rows\n"),
    }
    for (metric, ix) in indices {
        for (i, key) in keys.iter().enumerate() {
            let cells = match ix {
                Indices::Morris(m) => {
                    let m = m[i];
                    format!(
                        "{},{},{},{}",
                        number(m.mu),
                        number(m.mu_star),
                        number(m.sigma),
                        m.effects
                    )
                }
                Indices::Sobol(s) => {
                    let p = s.params[i];
                    format!(
                        "{},{},{},{},{},{},{}",
                        number(p.s1.value),
                        number(p.s1.lo),
                        number(p.s1.hi),
                        number(p.st.value),
                        number(p.st.lo),
                        number(p.st.hi),
                        s.rows
                    )
                }
            };
            csv.push_str(&format!("{metric},{key},{cells}\n"));
        }
    }
    let path = dir.join(INDICES_CSV);
    write_atomic(&path, |w| w.write_all(csv.as_bytes())).map_err(StudyError::writing(&path))?;
    let file = IndicesFile {
        design: &plan.design,
        params: keys,
        points,
        failed_points: failed,
        runs_per_point: plan.seeds.len(),
        spans: spans(plan, results),
        metrics: indices
            .iter()
            .map(|(metric, indices)| MetricIndices { metric, indices })
            .collect(),
    };
    let mut value = serde_json::to_value(&file).expect("indices serialise");
    kangaroo_sim::round_json(&mut value);
    let path = dir.join(INDICES_JSON);
    write_atomic(&path, |w| {
        serde_json::to_writer_pretty(&mut *w, &value)?;
        writeln!(w)
    })
    .map_err(StudyError::writing(&path))
}

#[cfg(test)]
mod tests {
    use super::points_per_job;

    /// Jobs whose runs fill groups of four lanes, none of the threads left idle.
    #[test]
    fn jobs_fill_the_lanes_without_idling_a_thread() {
        assert_eq!(points_per_job(1, 100, 2), 4);
        assert_eq!(points_per_job(3, 100, 2), 4);
        assert_eq!(points_per_job(2, 100, 2), 2);
        assert_eq!(points_per_job(4, 100, 2), 1);
        assert_eq!(points_per_job(6, 100, 2), 2);
        assert_eq!(points_per_job(3, 5, 2), 3);
        assert_eq!(points_per_job(1, 1, 8), 1);
        assert_eq!(points_per_job(3, 0, 2), 1);
    }
}
