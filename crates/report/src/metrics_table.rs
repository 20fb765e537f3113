//! The run metrics of a reproduction (ISO 2631-1 comfort, road holding, working space,
//! energy) for every case × run × mode and the quarter car: `metrics.csv` with every metric,
//! and a table of the headline ones in the report.

use crate::document::Block;
use kangaroo_analysis::COMFORT_BAND;
use kangaroo_experiments::{Reproduction, Trace};
use kangaroo_sim::Mode;
use std::fmt::Write as _;

/// The metrics shown in the report's table (`metrics.csv` has them all): (name, header, scale).
const HEADLINE: [(&str, &str, f64); 11] = [
    ("body_acc_wk_rms_mps2", "a_w Wk [m/s²]", 1.0),
    ("body_acc_mtvv_mps2", "MTVV [m/s²]", 1.0),
    ("body_acc_vdv_mps175", "VDV [m/s^1.75]", 1.0),
    ("body_acc_crest_factor", "crest", 1.0),
    (
        "dynamic_tyre_load_ratio",
        "dyn. tyre load [% static]",
        100.0,
    ),
    ("lift_off_s", "lift-off [s]", 1.0),
    ("suspension_deflection_rms_m", "deflection RMS [mm]", 1e3),
    ("suspension_deflection_p2p_m", "deflection p-p [mm]", 1e3),
    ("damper_power_w", "dampers [W]", 1.0),
    ("air_drawn_lps", "air drawn [l/s free]", 1.0),
    ("compressor_power_w", "compressor [W]", 1.0),
];

/// Every run of `rep` as (case, run, system, trace), the leg's modes then the quarter car.
pub fn runs(rep: &Reproduction) -> Vec<(&str, &str, &'static str, &Trace)> {
    let mut out = Vec::new();
    for (c, case) in rep.cases.iter().enumerate() {
        for (r, (name, _)) in case.runs.iter().enumerate() {
            let legs = rep.leg.get(c).and_then(|x| x.get(r));
            for (m, trace) in legs.into_iter().flatten().enumerate() {
                let mode = Mode::ALL.get(m).map_or("leg", |m| m.name());
                out.push((case.key.as_str(), name.as_str(), mode, trace));
            }
            if let Some(t) = rep.baseline_runs.get(c).and_then(|x| x.get(r)) {
                out.push((case.key.as_str(), name.as_str(), "quarter-car", t));
            }
        }
    }
    out
}

/// `metrics.csv`: `case,run,system`, every metric named as in `summary.json` (empty where a
/// system has no such metric, e.g. the quarter car's bump stops), then `comfort_band`.
pub fn csv(rep: &Reproduction) -> String {
    let all = runs(rep);
    let names: Vec<String> = all
        .iter()
        .max_by_key(|r| r.3.metrics.values.len())
        .map(|r| r.3.metrics.values.iter().map(|(n, _)| n.clone()).collect())
        .unwrap_or_default();
    let mut s = format!("case,run,system,{},{COMFORT_BAND}\n", names.join(","));
    for (case, run, system, t) in all {
        let _ = writeln!(s, "{case},{run},{system}{}", t.metrics.csv_cells(&names));
    }
    s
}

/// The report's table of the headline metrics.
pub fn table(rep: &Reproduction) -> Block {
    let mut head: Vec<String> = ["case", "run", "system"].map(String::from).to_vec();
    head.extend(HEADLINE.iter().map(|(_, h, _)| h.to_string()));
    head.push("ISO 2631-1 Annex C".into());
    let rows = runs(rep)
        .into_iter()
        .map(|(case, run, system, t)| {
            let mut row = vec![case.to_string(), run.to_string(), system.to_string()];
            row.extend(HEADLINE.iter().map(|(n, _, k)| {
                t.metrics
                    .get(n)
                    .map_or("—".into(), |v| format!("{:.3}", v * k))
            }));
            row.push(t.metrics.comfort_band.clone());
            row
        })
        .collect();
    Block::Table(head, rows)
}
