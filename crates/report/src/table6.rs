//! Table 6: the statistics of the road inputs, ours beside the paper's.

use crate::config::ReproduceConfig;
use crate::error::ReportError;
use kangaroo_road::{Table6Options, table6_comparison};
use serde::Serialize;

/// One row of Table 6.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table6Out {
    /// Row label ("impulse", "class C", ...).
    pub road: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Ours: displacement minimum, maximum, RMS [m].
    pub z: [f64; 3],
    /// Ours: acceleration minimum, maximum, RMS [m/s²].
    pub a: [f64; 3],
    /// The paper's displacement minimum, maximum, RMS [m] (`None`: printed `*`).
    pub paper_z: [Option<f64>; 3],
    /// The paper's acceleration minimum, maximum, RMS [m/s²].
    pub paper_a: [Option<f64>; 3],
}

/// Table 6 over the configured record lengths and seed, sampled every millisecond.
pub fn table6(config: &ReproduceConfig) -> Result<Vec<Table6Out>, ReportError> {
    let opts = Table6Options {
        seed: config.seed,
        random_duration_s: config.random_duration_s,
        event_duration_s: config.event_duration_s,
        ..Table6Options::default()
    };
    Ok(table6_comparison(&opts)?
        .into_iter()
        .map(|r| Table6Out {
            road: r.case.label.to_string(),
            speed_kmh: r.case.speed_kmh,
            z: r.ours.z,
            a: r.ours.a,
            paper_z: r.paper.z,
            paper_a: r.paper.a,
        })
        .collect())
}
