//! `kangaroo compare`: the leg in each controller mode and the quarter car on the same road,
//! one table of metrics with ratios to the first system, `DIR/compare.csv`, `compare.json`,
//! `compare.md` and overlaid time histories (`compare.svg`, `compare.png`).

use crate::Failure;
use crate::args::Global;
use crate::model_cmd::resolve;
use anyhow::anyhow;
use clap::Args;
use kangaroo_report::{CompareConfig, ReportError, System, compare};
use kangaroo_road::RoadSpec;
use std::path::PathBuf;

/// `kangaroo compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Road, as `kind:key=value,...` (any kind; `kangaroo simulate --road help` lists them).
    #[arg(long, default_value = "iso8608:class=C")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, default_value_t = 60.0, value_parser = crate::args::speed_kmh)]
    pub speed: f64,
    /// Simulated time [s].
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
    /// Seed of a random road (replaces the road's own `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Comma-separated systems: the leg in any mode (passive, fuzzy, pid, bias, skyhook,
    /// groundhook, hybrid, lqr, lqr-observer) and quarter-car; the first is the reference
    /// of the ratios.
    #[arg(long, default_value = "passive,fuzzy,pid,quarter-car")]
    pub systems: String,
    /// Worker threads (0: one per core); the results do not depend on it.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "N",
        default_value_t = 0
    )]
    pub threads: usize,
    /// Output directory (created if missing).
    #[arg(long, default_value = "compare")]
    pub out: PathBuf,
}

/// Runs `kangaroo compare`.
pub fn run(g: &Global, a: &CompareArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    crate::out_path::out_dir("--out", &a.out)?;
    let road = RoadSpec::parse(&a.road).map_err(|e| anyhow!("--road `{}`: {e}", a.road))?;
    let road = match a.seed {
        Some(seed) => CompareConfig::with_seed(road, seed),
        None => road,
    };
    let config = CompareConfig {
        road,
        speed_kmh: a.speed,
        duration_s: a.duration,
        systems: System::parse_list(&a.systems)?,
        threads: Some(a.threads),
        cancel: Default::default(),
    };
    let cmp = compare(&model, &config).map_err(|e| match e {
        ReportError::Run { .. } | ReportError::Baseline(_) | ReportError::Mechanics { .. } => {
            Failure::Run(e.into())
        }
        ReportError::Model(m) => Failure::Input(m.into()),
        other => Failure::Input(other.into()),
    })?;
    let files = cmp.write(&a.out).map_err(|e| Failure::Run(e.into()))?;
    println!(
        "compared {} systems on `{}` at {} km/h for {} s in {:.2} s (ratios to {}):\n",
        cmp.runs.len(),
        config.road,
        config.speed_kmh,
        config.duration_s,
        cmp.wall_time_s,
        config.systems[0].name()
    );
    print!("{}", cmp.text_table(110));
    println!("\nwrote {} files to {}", files.len(), a.out.display());
    Ok(())
}
