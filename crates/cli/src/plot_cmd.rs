//! `kangaroo plot DIR`: `DIR/plot.svg` and `DIR/plot.png` of a `kangaroo simulate` output.

use crate::failure::Failure;
use clap::Args;
use kangaroo_report::{read_trajectory, write_run_plot};
use std::path::PathBuf;

/// `kangaroo plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// A `kangaroo simulate` output directory (holding trajectory.csv).
    pub dir: PathBuf,
}

/// Runs `kangaroo plot`.
pub fn run(a: &PlotArgs) -> Result<(), Failure> {
    let channels = read_trajectory(&a.dir.join("trajectory.csv"))?;
    if channels.contains_key("front_tyre_force_n") {
        return Err(Failure::Input(anyhow::anyhow!(
            "DIR {}: a half car's run (its trajectory.csv has the columns of kangaroo_sim::VEHICLE_COLUMNS); `kangaroo plot` draws the quarter leg's channels, so plot a quarter leg's run",
            a.dir.display()
        )));
    }
    let files = write_run_plot(&a.dir, &channels)?;
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}
