//! What each metre of look-ahead buys on this leg: for each preview distance, the least
//! `Wk`-weighted body acceleration RMS a linear preview regulator attains on the linearised
//! leg with the dynamic tyre load RMS at most [`TYRE_LOAD_BOUND`] × the passive leg's and the
//! deflection RMS at most the passive leg's (`kangaroo frontier --preview-sweep`).
//!
//! For a tyre-load weight ρ the least deflection weight `q` that meets the deflection bound is
//! found as on the frontier ([`crate::frontier`]); the tyre load falls as ρ grows, so the best
//! comfort under the tyre-load bound is where the tyre load meets it, found by bisection in
//! log ρ over [`TYRE_WEIGHT_RANGE`] (or at its bottom, when the bound is met there). Every
//! loop is the sampled preview regulator's, evaluated at the sample instants
//! ([`kangaroo_sim::sampled_rms`]); the passive leg is evaluated the same way.

use crate::error::ExperimentError;
use crate::frontier::{
    FrontierPreview, TYRE_WEIGHT_RANGE, least_weight, preview_lqr_rms, sampled_passive_rms,
};
use kangaroo_sim::{AccWeighting, LinearPlant, LqrSettings, Model, RoadNoise};
use serde::Serialize;

/// The tyre-load bound of the sweep, a multiple of the passive leg's RMS.
pub const TYRE_LOAD_BOUND: f64 = 1.1;

/// Bisection steps in log ρ (7 decades to 10⁻⁸ of a decade).
pub const TYRE_WEIGHT_BISECTIONS: usize = 30;

/// The best regulator at one look-ahead.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PreviewSweepRow {
    /// Look-ahead [m].
    pub distance_m: f64,
    /// Road velocities known ahead, one per controller sample.
    pub samples: usize,
    /// Its tyre-load weight ρ [1/N²].
    pub tyre_load_weight: f64,
    /// Its deflection weight [1/m²].
    pub deflection_weight: f64,
    /// `Wk`-weighted body acceleration RMS [m/s²].
    pub body_acc_wk_rms_mps2: f64,
    /// Dynamic tyre load RMS [N].
    pub dynamic_tyre_load_rms_n: f64,
    /// Suspension deflection RMS [m].
    pub suspension_deflection_rms_m: f64,
    /// `body_acc_wk_rms_mps2` over the passive leg's [-].
    pub wk_vs_passive: f64,
    /// RMS of the foot, calf and thigh commands [N].
    pub command_rms_n: [f64; 3],
}

/// The sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PreviewSweep {
    /// The road model's intensity [m²/s] and cut-off [Hz].
    pub road_intensity_m2ps: f64,
    /// The road model's low-pass cut-off [Hz].
    pub road_cutoff_hz: f64,
    /// Vehicle speed [m/s].
    pub speed_mps: f64,
    /// Controller sample period [s].
    pub sample_period_s: f64,
    /// Force weight of every regulator [1/N²].
    pub force_weight: f64,
    /// The passive leg's `Wk` acceleration, tyre-load and deflection RMS.
    pub passive: [f64; 3],
    /// One row per look-ahead, in the order asked.
    pub rows: Vec<PreviewSweepRow>,
}

/// The sweep of `model` on `road` at `speed_mps` over `distances` [m], one look-ahead per job
/// on `threads` threads of the batch pool (0: one per core).
pub fn preview_sweep(
    model: &Model,
    road: &RoadNoise,
    speed_mps: f64,
    distances: &[f64],
    threads: usize,
) -> Result<PreviewSweep, ExperimentError> {
    if let Some(d) = distances
        .iter()
        .find(|d| !(d.is_finite() && **d >= 0.0 && **d <= 50.0))
    {
        return Err(ExperimentError::Input {
            flag: "--preview-sweep".into(),
            value: d.to_string(),
            allowed: "look-ahead distances in [0, 50] [m], comma-separated".into(),
        });
    }
    let ts = model.control.sample_period;
    for &distance_m in distances {
        FrontierPreview {
            distance_m,
            speed_mps,
        }
        .checked_samples(ts, "--preview-sweep")?;
    }
    let plant = LinearPlant::of_model(model, true)?;
    let p = sampled_passive_rms(model, AccWeighting::Wk, road)?;
    let (tyre_bound, defl_bound) = (TYRE_LOAD_BOUND * p[1], p[2]);
    let job = |i: usize| -> Result<PreviewSweepRow, ExperimentError> {
        let preview = FrontierPreview {
            distance_m: distances[i],
            speed_mps,
        };
        let at_rho = |rho: f64| {
            least_weight(
                |q: f64| {
                    let s = LqrSettings {
                        acc_weight: 1.0,
                        acc_weighting: AccWeighting::Wk,
                        tyre_load_weight: rho,
                        deflection_weight: q,
                        ..model.lqr
                    };
                    preview_lqr_rms(&plant, &s, road, preview, ts)
                },
                defl_bound,
            )
        };
        let [lo, hi] = TYRE_WEIGHT_RANGE.map(f64::log10);
        let (mut lo, mut hi) = (lo, hi);
        let mut best = (lo, at_rho(10f64.powf(lo))?);
        if best.1.1[1] > tyre_bound {
            // The top of the range if even it misses the bound (the row then shows by how much).
            best = (hi, at_rho(10f64.powf(hi))?);
            if best.1.1[1] <= tyre_bound {
                for _ in 0..TYRE_WEIGHT_BISECTIONS {
                    let mid = 0.5 * (lo + hi);
                    let r = at_rho(10f64.powf(mid))?;
                    if r.1[1] <= tyre_bound {
                        hi = mid;
                        best = (mid, r);
                    } else {
                        lo = mid;
                    }
                }
            }
        }
        let (m, (q, r)) = best;
        Ok(PreviewSweepRow {
            distance_m: preview.distance_m,
            samples: preview.samples(ts),
            tyre_load_weight: 10f64.powf(m),
            deflection_weight: q,
            body_acc_wk_rms_mps2: r[0],
            dynamic_tyre_load_rms_n: r[1],
            suspension_deflection_rms_m: r[2],
            wk_vs_passive: r[0] / p[0],
            command_rms_n: [r[3], r[4], r[5]],
        })
    };
    let rows = kangaroo_study::run_collect(distances.len(), None, threads, job)
        .map_err(|e| ExperimentError::threads(threads, e.why))?
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    Ok(PreviewSweep {
        road_intensity_m2ps: road.intensity,
        road_cutoff_hz: road.cutoff_hz,
        speed_mps,
        sample_period_s: ts,
        force_weight: model.lqr.force_weight,
        passive: [p[0], p[1], p[2]],
        rows,
    })
}
