//! Table 7: minimum, maximum and RMS of body displacement and acceleration per case and mode,
//! with the RMS decrease relative to the road, `100 (1 − RMS(body)/RMS(road))` [%], each run of
//! a case pooled.

use crate::cases::Case;
use crate::error::ReportError;
use crate::paper::{PaperTable7Row, paper_table7};
use crate::trace::{Trace, pooled};
use kangaroo_sim::Mode;
use serde::Serialize;

/// Which suspension a row is about.
pub const LEG: &str = "kangaroo leg";
/// The baseline's name in tables.
pub const BASELINE: &str = "quarter car";

/// One row of Table 7, ours, with the paper's matching row when there is one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table7Row {
    /// [`LEG`] or [`BASELINE`].
    pub model: String,
    /// Case key ("impulse", "class_c_60", ...).
    pub case: String,
    /// Road label as the paper prints it.
    pub road: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Mode name.
    pub mode: String,
    /// Body displacement: minimum, maximum, RMS [m], RMS decrease [%].
    pub z: [f64; 4],
    /// Body acceleration: minimum, maximum, RMS [m/s²], RMS decrease [%].
    pub a: [f64; 4],
    /// Bump-stop contacts, summed over the case's runs.
    pub stop_contacts: u64,
    /// Tyre lift-offs, summed over the case's runs.
    pub lift_offs: u64,
    /// The paper's row for the leg in this case and mode.
    pub paper: Option<PaperTable7Row>,
}

fn row(model: &str, case: &Case, mode: Mode, runs: &[&Trace]) -> Table7Row {
    let stats = |body: fn(&Trace) -> &[f64], road: fn(&Trace) -> &[f64]| {
        let b = pooled(runs, body);
        let r = pooled(runs, road);
        [b.min, b.max, b.rms, 100.0 * (1.0 - b.rms / r.rms)]
    };
    Table7Row {
        model: model.into(),
        case: case.key.clone(),
        road: case.label.clone(),
        speed_kmh: case.speed_kmh,
        mode: mode.name().into(),
        z: stats(|t| &t.body_z, |t| &t.road_z),
        a: stats(|t| &t.body_acc, |t| &t.road_acc),
        stop_contacts: runs.iter().map(|t| t.stop_contacts).sum(),
        lift_offs: runs.iter().map(|t| t.lift_offs).sum(),
        paper: None,
    }
}

/// Every row: the leg's cases × modes, then the baseline's cases.
pub fn table7(
    cases: &[Case],
    leg: &[Vec<Vec<Trace>>],
    baseline: &[Vec<Trace>],
) -> Result<Vec<Table7Row>, ReportError> {
    let paper = paper_table7()?;
    let mut rows = Vec::new();
    for (c, case) in cases.iter().enumerate() {
        for (m, mode) in Mode::ALL.into_iter().enumerate() {
            let runs: Vec<&Trace> = leg[c].iter().map(|r| &r[m]).collect();
            let mut r = row(LEG, case, mode, &runs);
            r.paper = paper
                .iter()
                .find(|p| p.road == case.label && p.speed_kmh == case.speed_kmh && p.mode == r.mode)
                .cloned();
            rows.push(r);
        }
    }
    for (c, case) in cases.iter().enumerate() {
        let runs: Vec<&Trace> = baseline[c].iter().collect();
        rows.push(row(BASELINE, case, Mode::Passive, &runs));
    }
    Ok(rows)
}
