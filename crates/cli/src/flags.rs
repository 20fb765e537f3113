//! Flag values every subcommand reads the same way: `--threads`, `--speed` and `--duration`
//! with their units, `--road` with `--seed`, and `--sweep`.

use crate::failure::Failure;
use clap::{Args, ValueEnum};
use kangaroo_experiments::SweepMethod;

/// `--threads`, the one rule of every subcommand that runs a batch.
#[derive(Debug, Clone, Copy, Args)]
pub struct Threads {
    /// Worker threads (0: one per core); the results do not depend on it.
    #[arg(
        id = "threads",
        long = "threads",
        allow_negative_numbers = true,
        value_name = "N",
        default_value_t = 0
    )]
    pub count: usize,
}

/// A `--speed`: km/h as a plain number, or with a unit (`60km/h`, `16.7m/s`).
pub fn speed_kmh(text: &str) -> Result<f64, String> {
    if let Ok(v) = text.trim().parse::<f64>() {
        return Ok(v);
    }
    kangaroo_sim::convert(text, "km/h")?
        .ok_or_else(|| format!("`{text}` is not a speed: give km/h, e.g. 60 or 60km/h or 16.7m/s"))
}

/// A `--duration`: seconds as a plain number, or with a unit (`500ms`, `10s`).
pub fn seconds(text: &str) -> Result<f64, String> {
    if let Ok(v) = text.trim().parse::<f64>() {
        return Ok(v);
    }
    kangaroo_sim::convert(text, "s")?
        .ok_or_else(|| format!("`{text}` is not a duration: give seconds, e.g. 10 or 10s or 500ms"))
}

/// The `--road` spec, its seed replaced by `--seed` if given; bad input names the flag.
pub fn road_with_seed(spec: &str, seed: Option<u64>) -> Result<kangaroo_road::RoadSpec, Failure> {
    let mut road = kangaroo_road::RoadSpec::parse(spec)
        .map_err(|e| Failure::Input(anyhow::anyhow!("--road `{spec}`: {e}")))?;
    if let Some(note) = kangaroo_road::RoadSpec::ignored_seed(spec) {
        eprintln!("{note}");
    }
    // As `seed=` in the spec: a seed on a road that is not random is ignored with a note, so
    // that one loop over seeds drives every road.
    if let Some(seed) = seed
        && !road.set_seed(seed)
    {
        eprintln!(
            "note: --seed {seed} is ignored: a `{}` road is not random",
            road.kind_name()
        );
    }
    Ok(road)
}

/// How each frequency is simulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SweepArg {
    /// From the linearised periodic steady state until the RMS has converged.
    Steady,
    /// The paper's procedure: from rest, transient dropped, RMS over the last K periods.
    Paper,
}

impl SweepArg {
    /// The library's method.
    pub fn method(self) -> SweepMethod {
        match self {
            SweepArg::Steady => SweepMethod::Steady,
            SweepArg::Paper => SweepMethod::Paper,
        }
    }
}
