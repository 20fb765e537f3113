//! The time-domain cases of section 5.1 (Tables 6 and 7, Fig. 12): a road input at a speed,
//! each a pair of runs for the events (bump and pothole, rising and falling step) whose
//! statistics are pooled as Table 6 pools them (±0.1 m).

use crate::config::ReproduceConfig;
use kangaroo_road::{RoadKind, RoadSpec, table6_cases};
use serde::Serialize;

/// One row group of Table 7.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// Short name used in file names and tables ("impulse", "step", "class_c_60", ...).
    pub key: String,
    /// Row label as the paper prints it ("impulse", "class C", ...).
    pub label: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// The runs of the case: (name, road spec), e.g. ("bump", ...), ("pothole", ...).
    pub runs: Vec<(String, RoadSpec)>,
    /// Simulated time of each run [s].
    pub duration_s: f64,
}

/// Table 6's rows as Table 7's cases, with the configured seed and durations.
pub fn cases(config: &ReproduceConfig) -> Vec<Case> {
    table6_cases()
        .into_iter()
        .map(|c| {
            let mut random = false;
            let runs = c
                .roads
                .into_iter()
                .map(|mut spec| {
                    let name = match &mut spec.kind {
                        RoadKind::Bump(b) if b.height < 0.0 => "pothole",
                        RoadKind::Bump(_) => "bump",
                        RoadKind::Step(s) if s.height < 0.0 => "falling",
                        RoadKind::Step(_) => "rising",
                        RoadKind::Iso8608(r) => {
                            r.seed = config.seed;
                            random = true;
                            "random"
                        }
                        _ => "road",
                    };
                    (name.to_string(), spec)
                })
                .collect();
            let key = if random {
                format!(
                    "{}_{}",
                    c.label.replace(' ', "_").to_lowercase(),
                    c.speed_kmh
                )
            } else {
                c.label.to_string()
            };
            Case {
                key,
                label: c.label.to_string(),
                speed_kmh: c.speed_kmh,
                runs,
                duration_s: if random {
                    config.random_duration_s
                } else {
                    config.event_duration_s
                },
            }
        })
        .collect()
}
