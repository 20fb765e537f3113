//! Runs independent jobs on the batch pool ([`kangaroo_study::run_ordered`]), with an optional
//! progress bar, and returns their results in job order: the results do not depend on the
//! number of threads.

use crate::error::ExperimentError;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use kangaroo_study::{Cancel, run_ordered};
use std::io::IsTerminal;
use std::ops::ControlFlow;

/// A job's result with the seconds it took.
type Timed<T> = Result<(T, f64), ExperimentError>;

/// Runs `work(i)` for `i` in `0..count`, heaviest first by `cost(i)`, on `threads` threads
/// (`None` or 0: one per core), until `cancel` is set (then no further job starts and the
/// result is [`ExperimentError::Interrupted`]). Each job returns its result with the seconds it took (for the
/// timing breakdown only: results never depend on it); they come back in index order. The progress
/// advances by `size(i)` when job `i` is done.
pub fn run_all<T: Send>(
    count: usize,
    cost: impl Fn(usize) -> f64 + Sync,
    size: impl Fn(usize) -> u64 + Sync,
    work: impl Fn(usize) -> Timed<T> + Sync,
    threads: Option<usize>,
    progress: bool,
    cancel: &Cancel,
) -> Result<Vec<(T, f64)>, ExperimentError> {
    let mut order: Vec<usize> = (0..count).collect();
    order.sort_by(|&a, &b| cost(b).total_cmp(&cost(a)).then(a.cmp(&b)));
    let total: u64 = (0..count).map(&size).sum();
    let bar = progress_bar(total, progress);
    let lines = (progress && !std::io::stderr().is_terminal())
        .then(|| kangaroo_sim::PlainLines::new("simulations", total));
    // Results come back in job order, so the first failure seen is the first in job order,
    // whatever order the jobs finished in; no job starts after it.
    let mut done: Vec<(T, f64)> = Vec::with_capacity(count);
    let mut failure: Option<ExperimentError> = None;
    run_ordered(
        count,
        Some(&order),
        threads.unwrap_or(0),
        |i| {
            if cancel.is_cancelled() {
                return Err(ExperimentError::Interrupted);
            }
            let r = work(i);
            bar.inc(size(i));
            if let Some(l) = &lines {
                l.add(size(i));
            }
            r
        },
        |_, r| match r {
            Ok(v) => {
                done.push(v);
                ControlFlow::Continue(())
            }
            Err(e) => {
                failure = Some(e);
                ControlFlow::Break(())
            }
        },
    )
    .map_err(|e| ExperimentError::threads(format!("{threads:?}"), e.why))?;
    bar.finish_and_clear();
    if let Some(l) = &lines {
        l.finish();
    }
    match failure {
        Some(e) => Err(e),
        None => Ok(done),
    }
}

/// A bar on stderr when it is a terminal and `show` is set; hidden otherwise (plain lines
/// take its place in a log: [`kangaroo_sim::PlainLines`]).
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
