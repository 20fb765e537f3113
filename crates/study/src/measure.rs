//! What a study keeps of a run: its metrics and its work. The runs of a job are the leg's, in
//! lanes ([`run_block`]), or a half car's ([`kangaroo_sim::run_vehicle`], one by one, at the
//! model's default seat, a passive one's actuator metrics 0), in any mix; each output is the
//! run's made alone.

use crate::batch::{BlockRun, RunFailure, run_block};
use kangaroo_analysis::{Metrics, comfort_band};
use kangaroo_sim::{
    ACTUATOR_CLIPPED, RoadTables, RunOutput, Seat, VEHICLE_ACTUATOR_METRICS, VehicleMode,
    run_vehicle,
};

pub use kangaroo_sim::VEHICLE_COMFORT_METRIC;

/// One run's metrics and work.
#[derive(Debug, Clone)]
pub struct Measured {
    /// Its metrics, in the run's column order, with the comfort band.
    pub metrics: Metrics,
    /// Right-hand-side evaluations it took.
    pub rhs_evaluations: u64,
    /// The fraction of controller samples at which a command was clamped: the leg's mean over
    /// its three muscles, the half car's share of samples with any actuator's command clipped
    /// (`actuator_clipped_fraction`); 0 when passive.
    pub saturated_fraction: f64,
}

/// Runs the runs of one job, the leg's in lanes and the half cars' one by one, and returns
/// their metrics in the order given.
pub fn measure_block(
    runs: &[BlockRun<'_>],
    tables: Option<&RoadTables>,
) -> Vec<Result<Measured, RunFailure>> {
    let legs: Vec<BlockRun<'_>> = runs
        .iter()
        .filter(|r| r.model.vehicle.is_none())
        .copied()
        .collect();
    let mut leg_outputs = run_block(&legs, tables).into_iter();
    runs.iter()
        .map(|r| match r.model.vehicle {
            Some(_) => measure_vehicle(r),
            None => leg_outputs
                .next()
                .expect("one output per leg run")
                .map(measured),
        })
        .collect()
}

/// A leg's run output to what a study keeps.
pub(crate) fn measured(out: RunOutput) -> Measured {
    let pams = &out.events.pams;
    let saturated = pams.iter().map(|p| p.saturated_fraction).sum::<f64>();
    Measured {
        metrics: out.metrics,
        rhs_evaluations: out.stats.rhs_evaluations,
        saturated_fraction: saturated / pams.len().max(1) as f64,
    }
}

/// A half car's run in the study's mode, at the default seat.
fn measure_vehicle(r: &BlockRun<'_>) -> Result<Measured, RunFailure> {
    let mode = VehicleMode::for_model(r.mode, r.model).map_err(RunFailure::Controller)?;
    let seat = Seat::on(r.model, None, None).map_err(RunFailure::Controller)?;
    let run = run_vehicle(r.model, r.scenario, seat, mode).map_err(RunFailure::Run)?;
    let band = comfort_band(run.metric(VEHICLE_COMFORT_METRIC).unwrap_or(f64::NAN));
    let saturated_fraction = run.metric(ACTUATOR_CLIPPED).unwrap_or(0.0);
    let mut values = run.metrics;
    if mode == VehicleMode::Passive {
        // A passive car's actuators exert no force, draw no power and clip nothing: its
        // actuator metrics are 0, so that a bound relative to passive, or a passive reference,
        // has a value.
        values.extend(VEHICLE_ACTUATOR_METRICS.map(|k| (k.to_string(), 0.0)));
    }
    Ok(Measured {
        saturated_fraction,
        rhs_evaluations: run.stats.rhs_evaluations,
        metrics: Metrics {
            values,
            comfort_band: band,
        },
    })
}
