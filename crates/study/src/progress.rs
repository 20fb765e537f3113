//! Observing a study's progress: a terminal progress bar, or nothing.

use std::io::IsTerminal;

/// Told each time a run completes; called from the worker threads.
pub trait Progress: Sync {
    /// One more run completed.
    fn run_done(&self);

    /// The study's runs are all done.
    fn finish(&self) {}
}

/// Reports nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Progress for Quiet {
    fn run_done(&self) {}
}

/// A progress bar on standard error (drawn only when it is a terminal).
#[derive(Debug)]
pub struct Bar(indicatif::ProgressBar);

impl Bar {
    /// A bar for `total` runs; hidden when `enabled` is false or standard error is not a
    /// terminal.
    pub fn new(total: u64, enabled: bool) -> Self {
        let bar = if enabled && std::io::stderr().is_terminal() {
            indicatif::ProgressBar::new(total)
        } else {
            indicatif::ProgressBar::hidden()
        };
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} runs, {per_sec}, eta {eta}",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        Self(bar)
    }
}

impl Progress for Bar {
    fn run_done(&self) {
        self.0.inc(1);
    }

    fn finish(&self) {
        self.0.finish_and_clear();
    }
}
