//! What `kangaroo simulate` writes of a half-car run: `trajectory.csv`, one row per recorded
//! instant in the columns of [`VEHICLE_COLUMNS`], and `summary.json` ([`VehicleSummary`]).

use crate::error::ModelError;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::results::provenance::Provenance;
use crate::results::summary::SolverReport;
use crate::vehicle::probe::Seat;
use crate::vehicle::run::{VehicleRow, VehicleRun};
use kangaroo_mechanics::HalfCarPreloads;
use serde::Serialize;
use std::io::Write;

/// The columns of every half-car run's `trajectory.csv` (an active one's actuator forces
/// follow, [`VehicleRun::channels`]), SI units (the pitch in degrees, nose up):
/// the road under each tyre, the body's heave and pitch at the CG, the vertical acceleration
/// there, the seat's fore-aft and vertical accelerations, the pitch acceleration, and per axle
/// the tyre force and the suspension deflection (body minus wheel, at the axle).
pub const VEHICLE_COLUMNS: [&str; 13] = [
    "t_s",
    "front_road_z_m",
    "rear_road_z_m",
    "body_z_m",
    "pitch_deg",
    "body_acc_mps2",
    "seat_acc_x_mps2",
    "seat_acc_z_mps2",
    "pitch_acc_radps2",
    "front_tyre_force_n",
    "rear_tyre_force_n",
    "front_deflection_m",
    "rear_deflection_m",
];

impl VehicleRow {
    /// The row in the order of [`VEHICLE_COLUMNS`].
    pub fn values(&self) -> [f64; VEHICLE_COLUMNS.len()] {
        let s = &self.sample;
        [
            self.t,
            self.road_z_m[0],
            self.road_z_m[1],
            self.body_z_m,
            self.pitch_rad.to_degrees(),
            s.cg_acc_mps2,
            s.seat_acc_mps2[0],
            s.seat_acc_mps2[1],
            s.pitch_acc_radps2,
            s.tyre_force_n[0],
            s.tyre_force_n[1],
            s.deflection_m[0],
            s.deflection_m[1],
        ]
    }
}

impl VehicleRun {
    /// The channels of the run's `trajectory.csv`: [`VEHICLE_COLUMNS`], then under control
    /// each actuator's force ([`VehicleRun::actuator_channels`]).
    pub fn channels(&self) -> Vec<&str> {
        VEHICLE_COLUMNS
            .iter()
            .copied()
            .chain(self.actuator_channels.iter().map(String::as_str))
            .collect()
    }

    /// Row `i` in the order of [`VehicleRun::channels`].
    pub fn row_values(&self, i: usize) -> Vec<f64> {
        let r = &self.rows[i];
        let mut v = r.values().to_vec();
        v.extend_from_slice(&r.actuator_force_n[..self.actuator_channels.len()]);
        v
    }
}

/// Writes the rows of `run` as CSV: a header of [`VehicleRun::channels`], then a line per row,
/// the numbers as the quarter leg's `trajectory.csv` writes them.
pub fn write_vehicle_csv(run: &VehicleRun, w: impl Write) -> std::io::Result<()> {
    let values: Vec<Vec<f64>> = (0..run.rows.len()).map(|i| run.row_values(i)).collect();
    crate::io::trajectory::write_csv_rows(w, &run.channels(), values.iter().map(|r| &r[..]))
}

/// The metric a half car's comfort band is read from: the ISO 2631-1 point vibration total
/// value at the seat (§6.5, Annex C), as the leg's is read from its body's Wk RMS.
pub const VEHICLE_COMFORT_METRIC: &str = "seat_vibration_total_mps2";

/// A road height under a tyre at the start beyond which the summary warns [m].
pub const START_HEIGHT_M: f64 = 1e-3;

/// The warning for a half car whose road starts at the height `z` [m], if beyond
/// [`START_HEIGHT_M`]: the vehicle starts at rest on level ground, both tyres on the road's
/// start, so a road that does not start at 0 is a step it meets at once.
pub fn uneven_start(z: f64) -> Option<String> {
    (z.abs() > START_HEIGHT_M).then(|| {
        format!(
            "the road starts at {} m, not level: the car starts at rest and meets it as a step at t = 0 under both tyres (a fade-in, `fade=…`, or an event that starts later avoids it)",
            crate::io::output::number(z)
        )
    })
}

/// The warning of [`uneven_start`] for the half car of `model` on `scenario`'s road.
pub fn vehicle_start_warning(
    model: &Model,
    scenario: &Scenario,
) -> Result<Option<String>, ModelError> {
    let road = crate::vehicle::assemble::build_vehicle_road(model, scenario)?;
    Ok(uneven_start(road.sample(0.0).z))
}

/// `summary.json` of a half-car run.
#[derive(Debug, Clone, Serialize)]
pub struct VehicleSummary {
    /// Where this output came from.
    pub provenance: Provenance,
    /// What a reader should not miss: a start that is not stable, a road that does not start
    /// level under both tyres; empty when there is nothing.
    pub warnings: Vec<String>,
    /// The controller mode (`passive`: the half car runs without muscles).
    pub mode: String,
    /// The scenario.
    pub scenario: Scenario,
    /// The resolved model, its `[vehicle]` section among it.
    pub model: Model,
    /// The seat the seat metrics are of.
    pub seat: Seat,
    /// The static balance: both legs' preloads and both tyre forces.
    pub equilibrium: HalfCarPreloads,
    /// Min, max, mean and RMS of every recorded channel, by channel name (in trajectory order).
    pub channels: serde_json::Map<String, serde_json::Value>,
    /// The half vehicle's metrics ([`kangaroo_analysis::VehicleAccumulator`]), by name, and
    /// `comfort_band`, the ISO 2631-1 Annex C band of [`VEHICLE_COMFORT_METRIC`]; one a run does
    /// not have is `null`.
    pub metrics: serde_json::Map<String, serde_json::Value>,
    /// Solver work.
    pub solver: SolverReport,
}

impl VehicleSummary {
    /// The summary of `run`, made of `model` on `scenario` with the seat `seat`; `unstable`
    /// is why its start was not stable, if it was run so.
    pub fn new(
        model: &Model,
        scenario: &Scenario,
        seat: Seat,
        run: &VehicleRun,
        provenance: Provenance,
        wall_time_s: f64,
        unstable: Option<String>,
    ) -> Self {
        let mut warnings: Vec<String> = unstable.into_iter().collect();
        if let Some(first) = run.rows.first() {
            warnings.extend(uneven_start(first.road_z_m[0]));
        }
        let rows: Vec<Vec<f64>> = (0..run.rows.len()).map(|i| run.row_values(i)).collect();
        let resolved = crate::results::summary::STOP_PENETRATION_RESOLVED_DEG;
        for (name, deg) in &run.stop_penetration_deg {
            if *deg > resolved {
                warnings.push(format!(
                    "bump stop {name} was penetrated {deg:.2}°, more than the {resolved}° its stiff linear model is made for: motion on the stops is only qualitative"
                ));
            }
        }
        Self {
            warnings,
            provenance,
            mode: run.mode.name().into(),
            scenario: scenario.clone(),
            model: model.clone(),
            seat,
            equilibrium: run.preloads.clone(),
            channels: run
                .channels()
                .iter()
                .enumerate()
                .filter_map(|(j, name)| {
                    let x: Vec<f64> = rows.iter().map(|r| r[j]).collect();
                    let stats = kangaroo_analysis::ChannelStats::of(&x)?;
                    Some((name.to_string(), serde_json::to_value(stats).ok()?))
                })
                .collect(),
            metrics: run
                .metrics
                .iter()
                .map(|(k, v)| (k.clone(), serde_json::Value::from(*v)))
                .chain(run.metric(VEHICLE_COMFORT_METRIC).map(|a_v| {
                    let band = kangaroo_analysis::comfort_band(a_v);
                    (kangaroo_analysis::COMFORT_BAND.to_string(), band.into())
                }))
                .collect(),
            solver: SolverReport {
                method: format!("{:?}", model.solver.method).to_lowercase(),
                stats: run.stats,
                wall_time_s,
            },
        }
    }
}
