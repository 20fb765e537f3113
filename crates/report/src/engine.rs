//! Runs independent jobs on a local thread pool, with an optional progress bar, and returns
//! their results in job order: the results do not depend on the number of threads.

use crate::error::ReportError;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;

/// A job's result with the seconds it took.
type Timed<T> = Result<(T, f64), ReportError>;

/// Runs `work(i)` for `i` in `0..count`, heaviest first by `cost(i)`, on `threads` threads
/// (`None`: one per core). Each job returns its result with the seconds it took (for the
/// timing breakdown only: results never depend on it); they come back in index order.
pub fn run_all<T: Send>(
    count: usize,
    cost: impl Fn(usize) -> f64 + Sync,
    work: impl Fn(usize) -> Timed<T> + Sync,
    threads: Option<usize>,
    progress: bool,
) -> Result<Vec<(T, f64)>, ReportError> {
    let mut order: Vec<usize> = (0..count).collect();
    order.sort_by(|&a, &b| cost(b).total_cmp(&cost(a)).then(a.cmp(&b)));
    let bar = progress_bar(count as u64, progress);
    let lines = (progress && !std::io::stderr().is_terminal())
        .then(|| kangaroo_sim::progress::PlainLines::new("simulations", count as u64));
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        builder = builder.num_threads(n);
    }
    let pool = builder.build().map_err(|e| ReportError::Config {
        field: "threads".into(),
        value: format!("{threads:?}"),
        allowed: format!("a thread count the system can start ({e})"),
    })?;
    let done: Vec<(usize, Timed<T>)> = pool.install(|| {
        order
            .par_iter()
            .with_max_len(1)
            .map(|&i| {
                let r = work(i);
                bar.inc(1);
                if let Some(l) = &lines {
                    l.inc();
                }
                (i, r)
            })
            .collect()
    });
    bar.finish_and_clear();
    if let Some(l) = &lines {
        l.finish();
    }
    let mut slots: Vec<Option<(T, f64)>> = (0..count).map(|_| None).collect();
    // Report the first failure in job order, whatever order the jobs finished in.
    let mut failures: Vec<(usize, ReportError)> = Vec::new();
    for (i, r) in done {
        match r {
            Ok(v) => slots[i] = Some(v),
            Err(e) => failures.push((i, e)),
        }
    }
    if let Some((_, e)) = failures.into_iter().min_by_key(|(i, _)| *i) {
        return Err(e);
    }
    Ok(slots.into_iter().flatten().collect())
}

/// A bar on stderr when it is a terminal and `show` is set; hidden otherwise (plain lines
/// take its place in a log: [`kangaroo_sim::progress::PlainLines`]).
fn progress_bar(len: u64, show: bool) -> ProgressBar {
    if !(show && std::io::stderr().is_terminal()) {
        return ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::hidden());
    }
    let bar = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template(
        "{spinner} reproducing [{bar:40}] {pos}/{len} runs, {elapsed} elapsed, eta {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
