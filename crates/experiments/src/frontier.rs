//! The attainable limit of comfort against road holding on the linearised leg: the LQR frontier
//! for white road velocity, every mode's point beside it, and the measured points of a
//! `kangaroo compare` run (its `compare.csv`) to put beside the linear ones.
//!
//! For each tyre-load weight ρ of a log-spaced sweep, the regulator minimising
//! `E[a² + ρ F_t² + q s² + r Σu²]` (`r` = `lqr.force_weight`, `q` the least deflection weight
//! that keeps the deflection RMS at or below the passive leg's, found by Brent's method in log q) is
//! closed around the leg with its muscles, and its stationary RMS values on the road come from
//! the Lyapunov equation ([`ClosedLoop::rms`]). Every regulator is optimal for its weights, so
//! no linear controller of these muscles with the same force cost and deflection does better on
//! both axes: the curve of (tyre-load RMS, body-acceleration RMS) is the frontier. A mode's
//! distance to it is its body-acceleration RMS over the frontier's at the same tyre-load RMS
//! (interpolated in log ρ), minus one.
//!
//! With a look-ahead ([`FrontierPreview`], `kangaroo frontier --preview-distance D`) each
//! regulator is the optimal preview regulator of the same weights sampled at the controller's
//! period (`preview-lqr`, [`kangaroo_sim::SampledLq::preview`]), and every RMS value, the
//! passive leg's included, is the sampled loop's ([`kangaroo_sim::sampled_rms`]): the
//! frontier of what a linear controller that sees `D` ahead can attain.
//!
//! With [`AccWeighting::Wk`] the same holds for the ISO 2631-1 `Wk`-weighted acceleration, the
//! comfort measure `a_w`: the regulators minimise `E[a_w² + ρ F_t² + q s² + r Σu²]` on the leg
//! augmented with the analog `Wk` filter ([`kangaroo_sim::gains`]), and every
//! loop's `a_w` RMS comes from the same Lyapunov equation with the filter on its body
//! acceleration ([`ClosedLoop::with_output_filter`]).

use crate::error::ExperimentError;
use argmin::core::{CostFunction, Executor};
use argmin::solver::brent::BrentRoot;
use kangaroo_road::{RoadKind, RoadSpec};
use kangaroo_sim::{AccWeighting, LqrSettings};
use kangaroo_sim::{BODY_ACC, DEFLECTION, LinearPlant, OUTPUTS, TYRE_LOAD};
use kangaroo_sim::{ClosedLoop, RoadNoise};
use kangaroo_sim::{Mode, Model};
use kangaroo_sim::{SampledRoad, sampled_design, sampled_rms};
use kangaroo_sim::{gains, weighting_filter};
use kangaroo_sim::{lqr_law, mode_law, with_weighting};
use serde::Serialize;
use std::cell::RefCell;

/// One point of the frontier.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrontierPoint {
    /// Tyre-load weight ρ [1/N²] (body acceleration weighted 1 s⁴/m²).
    pub tyre_load_weight: f64,
    /// Deflection weight that holds the deflection at the passive leg's [1/m²].
    pub deflection_weight: f64,
    /// Body-acceleration RMS [m/s²] (`Wk`-weighted on a `Wk` frontier).
    pub body_acc_rms_mps2: f64,
    /// Dynamic tyre-load RMS [N].
    pub dynamic_tyre_load_rms_n: f64,
    /// Suspension-deflection RMS [m].
    pub suspension_deflection_rms_m: f64,
    /// RMS of the foot, calf and thigh commands [N].
    pub command_rms_n: [f64; 3],
}

/// A system's point beside the frontier.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SystemPoint {
    /// System name (a mode, or a row of a measured `compare.csv`).
    pub system: String,
    /// `linear` (this model's linear closed loop) or `measured` (a nonlinear run).
    pub source: String,
    /// Body-acceleration RMS [m/s²] (`Wk`-weighted beside a `Wk` frontier).
    pub body_acc_rms_mps2: f64,
    /// Dynamic tyre-load RMS [N].
    pub dynamic_tyre_load_rms_n: f64,
    /// Suspension-deflection RMS [m].
    pub suspension_deflection_rms_m: f64,
    /// Body-acceleration RMS over the frontier's at the same tyre-load RMS, minus one [-]
    /// (NaN outside the frontier's range).
    pub above_frontier: f64,
    /// The same with both RMS values first taken relative to the passive leg of the same
    /// source and put back on the linear passive leg's scale [-]: for a measured point, its
    /// distance with the linear road model's offset from a run's road divided out; for a
    /// linear point, `above_frontier` itself (NaN without a passive point of its source).
    pub above_frontier_vs_passive: f64,
}

/// The frontier and the points beside it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Frontier {
    /// The road model.
    pub road_intensity_m2ps: f64,
    /// The road model's low-pass cut-off [Hz].
    pub road_cutoff_hz: f64,
    /// The force weight the frontier is drawn at [1/N²].
    pub force_weight: f64,
    /// The acceleration it is of: the acceleration itself or its `Wk`-weighted form.
    pub acc_weighting: AccWeighting,
    /// The frontier, by increasing tyre-load weight.
    pub curve: Vec<FrontierPoint>,
    /// Each mode's linear point (modes without a linear form left out).
    pub points: Vec<SystemPoint>,
    /// The look-ahead of the frontier's regulators [m], if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub preview_distance_m: Option<f64>,
}

/// A look-ahead of the frontier's regulators.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrontierPreview {
    /// How far ahead the regulator sees [m] (0: the sampled regulator without preview).
    pub distance_m: f64,
    /// Vehicle speed [m/s], which turns the distance into samples.
    pub speed_mps: f64,
}

impl FrontierPreview {
    /// Road velocities the regulator sampled every `ts` [s] knows ahead.
    pub fn samples(&self, ts: f64) -> usize {
        (self.distance_m / (self.speed_mps * ts) + 1e-9).floor() as usize
    }

    /// [`FrontierPreview::samples`], refused past [`kangaroo_sim::MAX_PREVIEW_SAMPLES`] (what
    /// a run's sensor holds) with an error naming `flag`.
    pub fn checked_samples(&self, ts: f64, flag: &str) -> Result<usize, ExperimentError> {
        let n = self.samples(ts);
        if n > kangaroo_sim::MAX_PREVIEW_SAMPLES {
            return Err(ExperimentError::Input {
                flag: flag.into(),
                value: self.distance_m.to_string(),
                allowed: format!(
                    "a look-ahead of at most {} samples of {ts} s: at {:.3} m/s at most {:.3} m (a higher --speed sees further in as many samples)",
                    kangaroo_sim::MAX_PREVIEW_SAMPLES,
                    self.speed_mps,
                    kangaroo_sim::MAX_PREVIEW_SAMPLES as f64 * self.speed_mps * ts
                ),
            });
        }
        Ok(n)
    }
}

/// The regulator of weights `s` with look-ahead `p`, sampled every `ts`, closed around
/// `plant`: its RMS values on `road` as [`rms`] orders them.
pub(crate) fn preview_lqr_rms(
    plant: &LinearPlant,
    s: &LqrSettings,
    road: &RoadNoise,
    p: FrontierPreview,
    ts: f64,
) -> Result<[f64; 6], ExperimentError> {
    let d = sampled_design(plant, s, ts).map_err(lin)?;
    let g = d.lq.preview(p.samples(ts)).map_err(lin)?;
    sampled_rms(&d, &g.regulator.k, &g.preview, &SampledRoad::of(road, ts)).map_err(lin)
}

/// The passive leg's RMS values as [`preview_lqr_rms`] evaluates a loop.
pub(crate) fn sampled_passive_rms(
    model: &Model,
    weighting: AccWeighting,
    road: &RoadNoise,
) -> Result<[f64; 6], ExperimentError> {
    let ts = model.control.sample_period;
    let plant = LinearPlant::of_model(model, false)?;
    let s = LqrSettings {
        acc_weighting: weighting,
        ..model.lqr
    };
    let d = sampled_design(&plant, &s, ts).map_err(lin)?;
    let k = nalgebra::DMatrix::zeros(3, d.lq.nx());
    sampled_rms(&d, &k, &[], &SampledRoad::of(road, ts)).map_err(lin)
}

/// Tyre-load weights of the sweep [1/N²]: from nearly pure comfort to mostly road holding.
pub const TYRE_WEIGHT_RANGE: [f64; 2] = [1e-10, 1e-3];

/// The road model of a random-road spec at `speed_kmh`: an ISO 8608 class of waviness 2, cut off
/// at the top of its band at that speed.
pub fn road_noise(road: &RoadSpec, speed_kmh: f64) -> Result<RoadNoise, ExperimentError> {
    let bad = |allowed: &str| ExperimentError::Input {
        flag: "--road".into(),
        value: road.to_string(),
        allowed: allowed.into(),
    };
    let RoadKind::Iso8608(iso) = &road.kind else {
        return Err(bad("an iso8608 road (the frontier is for a random road)"));
    };
    if (iso.psd.waviness - 2.0).abs() > 1e-12 {
        return Err(bad("waviness w = 2 (white road velocity)"));
    }
    let v = speed_kmh / 3.6;
    let (_, n_hi) = iso.harmonic.band(v);
    Ok(RoadNoise::iso8608(iso.psd.gd_n0, v, n_hi * v))
}

/// RMS of body acceleration (weighted by `w`), tyre load, deflection and the three commands
/// of `cl`.
fn rms(cl: &ClosedLoop, road: &RoadNoise, w: AccWeighting) -> Result<[f64; 6], ExperimentError> {
    let (r, acc) = match w.weighting() {
        None => {
            let r = cl.rms(road).map_err(lin)?;
            let acc = r[BODY_ACC];
            (r, acc)
        }
        Some(w) => {
            let r = cl
                .with_output_filter(BODY_ACC, &weighting_filter(w))
                .rms(road)
                .map_err(lin)?;
            let acc = r[r.len() - 1];
            (r, acc)
        }
    };
    let u = OUTPUTS.len();
    Ok([acc, r[TYRE_LOAD], r[DEFLECTION], r[u], r[u + 1], r[u + 2]])
}

pub(crate) fn lin(e: kangaroo_control::ControlError) -> ExperimentError {
    ExperimentError::Input {
        flag: "lqr".into(),
        value: String::new(),
        allowed: e.to_string(),
    }
}

/// The regulator of weights `(ρ, q)` (cost on the acceleration weighted as `s` says) closed
/// around `plant`, its RMS values on `road`.
fn lqr_rms(
    plant: &LinearPlant,
    s: &LqrSettings,
    road: &RoadNoise,
) -> Result<[f64; 6], ExperimentError> {
    let g = gains(plant, s).map_err(lin)?;
    let law = match &g.weighting {
        Some((f, k_w)) => with_weighting(lqr_law(&g.k), plant.nx(), f, k_w),
        None => lqr_law(&g.k),
    };
    rms(
        &ClosedLoop::new(plant, &law).map_err(lin)?,
        road,
        s.acc_weighting,
    )
}

/// Bracket of the deflection weight's search, in log₁₀ q.
pub const DEFLECTION_WEIGHT_LOG_RANGE: [f64; 2] = [-2.0, 10.0];

/// Width in log₁₀ q to which [`least_weight`] brackets the weight (a relative error in q of
/// 2.3·10⁻¹⁰).
pub const DEFLECTION_WEIGHT_TOLERANCE: f64 = 1e-10;

/// The least deflection weight `q` whose regulator keeps the deflection RMS (`at(q)[2]`) at
/// or below `limit`, and that regulator's RMS values: `q = 0` when it already does, else the
/// root of `ln(deflection / limit)` in log₁₀ q on [`DEFLECTION_WEIGHT_LOG_RANGE`] by Brent's
/// method (argmin's `BrentRoot`; Brent, *Algorithms for Minimization without Derivatives*,
/// 1973, ch. 4), the deflection falling as its weight grows. The weight returned is the least
/// evaluated one that meets the limit, within [`DEFLECTION_WEIGHT_TOLERANCE`] of the root.
/// Should the limit be met at the bottom of the range, that is the weight; should it be
/// missed at the top, the top is (and its regulator misses the limit).
pub(crate) fn least_weight(
    at: impl Fn(f64) -> Result<[f64; 6], ExperimentError>,
    limit: f64,
) -> Result<(f64, [f64; 6]), ExperimentError> {
    let r = at(0.0)?;
    if r[2] <= limit {
        return Ok((0.0, r));
    }
    let [lo, hi] = DEFLECTION_WEIGHT_LOG_RANGE;
    // Every evaluation, in log₁₀ q: the answer is read from them.
    let seen = RefCell::new(Vec::<(f64, [f64; 6])>::new());
    let first_error = RefCell::new(None);
    let excess = |m: f64| -> f64 {
        // Brent's method starts by evaluating the ends again.
        if let Some((_, r)) = seen.borrow().iter().find(|(x, _)| *x == m) {
            return (r[2] / limit).ln();
        }
        match at(10f64.powf(m)) {
            Ok(r) => {
                seen.borrow_mut().push((m, r));
                (r[2] / limit).ln()
            }
            Err(e) => {
                first_error.borrow_mut().get_or_insert(e);
                f64::NAN
            }
        }
    };
    let (f_lo, f_hi) = (excess(lo), excess(hi));
    if let Some(e) = first_error.take() {
        return Err(e);
    }
    if f_lo > 0.0 && f_hi > 0.0 {
        let r = seen.borrow()[1].1;
        return Ok((10f64.powf(hi), r));
    }
    if f_lo > 0.0 {
        let solved = Executor::new(
            Excess(&excess),
            BrentRoot::new(lo, hi, DEFLECTION_WEIGHT_TOLERANCE),
        )
        .configure(|s| s.max_iters(200))
        .run();
        if let Some(e) = first_error.take() {
            return Err(e);
        }
        solved.map_err(|e| ExperimentError::Input {
            flag: "lqr".into(),
            value: String::new(),
            allowed: format!("a deflection weight meeting the passive deflection ({e})"),
        })?;
    }
    let seen = seen.into_inner();
    let (m, r) = seen
        .iter()
        .filter(|(_, r)| r[2] <= limit)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .copied()
        .expect("the top of the range or the bottom meets the limit here");
    Ok((10f64.powf(m), r))
}

/// `ln(deflection / limit)` at log₁₀ q, the function whose root [`least_weight`] finds.
struct Excess<'a, F: Fn(f64) -> f64>(&'a F);

impl<F: Fn(f64) -> f64> CostFunction for Excess<'_, F> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, m: &f64) -> Result<f64, argmin::core::Error> {
        Ok((self.0)(*m))
    }
}

/// The frontier of `model` on `road` with `points` tyre-load weights, of the acceleration
/// weighted by `weighting`, and every mode's point. The points are designed on `threads`
/// threads of the batch pool (0: one per core); each is computed as alone, so the frontier
/// does not depend on the thread count.
pub fn frontier(
    model: &Model,
    road: &RoadNoise,
    points: usize,
    weighting: AccWeighting,
    threads: usize,
) -> Result<Frontier, ExperimentError> {
    frontier_with_preview(model, road, points, weighting, threads, None)
}

/// [`frontier`] of regulators that see `preview` ahead (module doc).
pub fn frontier_with_preview(
    model: &Model,
    road: &RoadNoise,
    points: usize,
    weighting: AccWeighting,
    threads: usize,
    preview: Option<FrontierPreview>,
) -> Result<Frontier, ExperimentError> {
    let plant = LinearPlant::of_model(model, true)?;
    let (passive_plant, none) = mode_law(model, Mode::Passive)?.expect("passive is linear");
    let passive = match preview {
        None => rms(
            &ClosedLoop::new(&passive_plant, &none).map_err(lin)?,
            road,
            weighting,
        )?,
        Some(_) => sampled_passive_rms(model, weighting, road)?,
    };
    let limit = passive[2];
    let ts = model.control.sample_period;
    if let Some(p) = preview {
        p.checked_samples(ts, "--preview-distance")?;
    }
    let [lo, hi] = TYRE_WEIGHT_RANGE.map(f64::log10);
    let design = |i: usize| -> Result<FrontierPoint, ExperimentError> {
        let rho = 10f64.powf(lo + (hi - lo) * i as f64 / (points.max(2) - 1) as f64);
        let at = |q: f64| {
            // The frontier's weighting, whatever the model's.
            let s = LqrSettings {
                acc_weight: 1.0,
                acc_weighting: weighting,
                tyre_load_weight: rho,
                deflection_weight: q,
                ..model.lqr
            };
            match preview {
                None => lqr_rms(&plant, &s, road),
                Some(p) => preview_lqr_rms(&plant, &s, road, p, ts),
            }
        };
        let (q, r) = least_weight(at, limit)?;
        Ok(FrontierPoint {
            tyre_load_weight: rho,
            deflection_weight: q,
            body_acc_rms_mps2: r[0],
            dynamic_tyre_load_rms_n: r[1],
            suspension_deflection_rms_m: r[2],
            command_rms_n: [r[3], r[4], r[5]],
        })
    };
    let curve = kangaroo_study::run_collect(points.max(2), None, threads, design)
        .map_err(|e| ExperimentError::threads(threads, e.why))?
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let mut f = Frontier {
        road_intensity_m2ps: road.intensity,
        road_cutoff_hz: road.cutoff_hz,
        force_weight: model.lqr.force_weight,
        acc_weighting: weighting,
        curve,
        points: Vec::new(),
        preview_distance_m: preview.map(|p| p.distance_m),
    };
    for mode in Mode::EVERY {
        if let Some((source, r)) = linear_point(model, mode, road, weighting)? {
            f.points
                .push(f.point(mode.name(), source, r[0], r[1], r[2]));
        }
    }
    Ok(f)
}

/// The point of `mode`'s linear form on `road`, as [`frontier`] lists it: its source
/// (`linear`, or `linear, unstable` with NaN values when the loop does not settle) and its
/// acceleration (weighted by `weighting`), tyre-load and deflection RMS; `None` for a mode
/// without a linear form.
pub fn linear_point(
    model: &Model,
    mode: Mode,
    road: &RoadNoise,
    weighting: AccWeighting,
) -> Result<Option<(&'static str, [f64; 3])>, ExperimentError> {
    let Some((p, law)) = mode_law(model, mode)? else {
        return Ok(None);
    };
    let cl = ClosedLoop::new(&p, &law).map_err(lin)?;
    if !cl.stable() {
        // No stationary covariance: the linear form of the mode does not settle.
        return Ok(Some(("linear, unstable", [f64::NAN; 3])));
    }
    let r = rms(&cl, road, weighting)?;
    Ok(Some(("linear", [r[0], r[1], r[2]])))
}

impl Frontier {
    /// The name of its acceleration's column, as in `summary.json` and `compare.csv`:
    /// `body_acc_rms_mps2`, or `body_acc_wk_rms_mps2` for a `Wk` frontier.
    pub fn acc_column(&self) -> &'static str {
        match self.acc_weighting {
            AccWeighting::Flat => "body_acc_rms_mps2",
            AccWeighting::Wk => "body_acc_wk_rms_mps2",
        }
    }

    /// The systems of a `compare.csv` (its text `csv`, named `name` in errors) as measured
    /// points beside the frontier.
    pub fn measured(&self, name: &str, csv: &str) -> Result<Vec<SystemPoint>, ExperimentError> {
        let bad = |allowed: String| ExperimentError::Input {
            flag: "--measured".into(),
            value: name.into(),
            allowed,
        };
        // The `compare.csv` columns a measured point is read from.
        let columns = [
            "system",
            self.acc_column(),
            "dynamic_tyre_load_rms_n",
            "suspension_deflection_rms_m",
        ];
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let idx: Vec<usize> = columns
            .iter()
            .map(|c| header.iter().position(|h| h == c))
            .collect::<Option<_>>()
            .ok_or_else(|| {
                bad(format!(
                    "a compare.csv with the columns {}",
                    columns.join(", ")
                ))
            })?;
        let mut out = Vec::new();
        for (row, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let cells: Vec<&str> = line.split(',').collect();
            let num = |k: usize| -> Result<f64, ExperimentError> {
                cells
                    .get(idx[k])
                    .and_then(|c| c.trim().parse::<f64>().ok())
                    .ok_or_else(|| {
                        bad(format!(
                            "a number in column {} of row {}",
                            columns[k],
                            row + 2
                        ))
                    })
            };
            let system = cells.get(idx[0]).copied().unwrap_or("").trim();
            out.push(self.point(system, "measured", num(1)?, num(2)?, num(3)?));
        }
        // Relative to the measured passive leg, if the run has one.
        let passive = out
            .iter()
            .find(|p| p.system == kangaroo_sim::Mode::Passive.name())
            .map(|p| (p.body_acc_rms_mps2, p.dynamic_tyre_load_rms_n));
        for p in &mut out {
            p.above_frontier_vs_passive = passive.map_or(f64::NAN, |pm| {
                self.above_vs_passive(p.body_acc_rms_mps2, p.dynamic_tyre_load_rms_n, pm)
            });
        }
        Ok(out)
    }

    /// The frontier's body-acceleration RMS at tyre-load RMS `tyre` [N], by linear
    /// interpolation between its points; `None` outside its range.
    pub fn acc_at(&self, tyre: f64) -> Option<f64> {
        self.curve.windows(2).find_map(|w| {
            let (a, b) = (&w[0], &w[1]);
            let (x0, x1) = (a.dynamic_tyre_load_rms_n, b.dynamic_tyre_load_rms_n);
            let inside = (x0.min(x1)..=x0.max(x1)).contains(&tyre) && x1 != x0;
            inside.then(|| {
                let t = (tyre - x0) / (x1 - x0);
                a.body_acc_rms_mps2 + t * (b.body_acc_rms_mps2 - a.body_acc_rms_mps2)
            })
        })
    }

    /// A system's point with its distance to the frontier; `above_frontier_vs_passive` is set
    /// as for a linear point.
    pub fn point(&self, system: &str, source: &str, acc: f64, tyre: f64, defl: f64) -> SystemPoint {
        let above = self.acc_at(tyre).map_or(f64::NAN, |f| acc / f - 1.0);
        SystemPoint {
            system: system.into(),
            source: source.into(),
            body_acc_rms_mps2: acc,
            dynamic_tyre_load_rms_n: tyre,
            suspension_deflection_rms_m: defl,
            above_frontier: above,
            above_frontier_vs_passive: above,
        }
    }

    /// The linear passive leg's (body-acceleration, tyre-load) RMS, if among the points.
    pub fn linear_passive(&self) -> Option<(f64, f64)> {
        self.points
            .iter()
            .find(|p| p.system == Mode::Passive.name() && p.source == "linear")
            .map(|p| (p.body_acc_rms_mps2, p.dynamic_tyre_load_rms_n))
    }

    /// The distance to the frontier of a point `(acc, tyre)` [m/s², N] whose source's passive
    /// leg is at `passive` (same units), both taken relative to that passive leg and put on
    /// the linear passive leg's scale: `(acc/acc_p) a_l / F((tyre/tyre_p) t_l) − 1`, with
    /// `(a_l, t_l)` the linear passive point and `F` the frontier. NaN without a linear
    /// passive point or outside the frontier's range.
    pub fn above_vs_passive(&self, acc: f64, tyre: f64, passive: (f64, f64)) -> f64 {
        let Some((al, tl)) = self.linear_passive() else {
            return f64::NAN;
        };
        let (a, t) = (acc / passive.0 * al, tyre / passive.1 * tl);
        self.acc_at(t).map_or(f64::NAN, |f| a / f - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// A deflection RMS falling with its weight as a regulator's does, `1 / (1 + √q)`, with the
    /// other five values zero; the calls counted.
    fn deflection(calls: &Cell<usize>) -> impl Fn(f64) -> Result<[f64; 6], ExperimentError> + '_ {
        move |q| {
            calls.set(calls.get() + 1);
            Ok([0.0, 0.0, 1.0 / (1.0 + q.sqrt()), 0.0, 0.0, 0.0])
        }
    }

    #[test]
    fn the_least_weight_meets_the_limit_next_to_the_root_in_few_designs() {
        for root in [0.02, 1.0, 5855.7, 3e9] {
            let calls = Cell::new(0);
            let limit = 1.0 / (1.0 + f64::sqrt(root));
            let (q, r) = least_weight(deflection(&calls), limit).unwrap();
            assert!(r[2] <= limit, "{root}: {r:?} above {limit}");
            let decades = (q / root).log10();
            assert!(
                (0.0..=2.0 * DEFLECTION_WEIGHT_TOLERANCE).contains(&decades)
                    || (q - root).abs() <= 1e-12 * root,
                "{root}: {q} is {decades} decades from it"
            );
            // The bisection it replaces made 41 designs after the one at q = 0.
            assert!(calls.get() <= 16, "{root}: {} designs", calls.get());
        }
    }

    #[test]
    fn the_ends_of_the_range_are_kept_as_the_bisection_kept_them() {
        let calls = Cell::new(0);
        // Met at q = 0: no search.
        let (q, _) = least_weight(deflection(&calls), 1.0).unwrap();
        assert_eq!((q, calls.get()), (0.0, 1));
        // Met at the bottom of the range: its weight.
        let (q, r) = least_weight(deflection(&calls), 0.99).unwrap();
        assert_eq!(q, 10f64.powf(DEFLECTION_WEIGHT_LOG_RANGE[0]));
        assert!(r[2] <= 0.99);
        // Missed at the top: the top, and its regulator, which misses the limit.
        let (q, r) = least_weight(deflection(&calls), 1e-6).unwrap();
        assert_eq!(q, 10f64.powf(DEFLECTION_WEIGHT_LOG_RANGE[1]));
        assert!(r[2] > 1e-6);
        // A design that fails is the search's error.
        let failing = |q: f64| {
            if q > 1.0 {
                Err(ExperimentError::Input {
                    flag: "lqr".into(),
                    value: q.to_string(),
                    allowed: "a design".into(),
                })
            } else {
                Ok([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
            }
        };
        assert!(least_weight(failing, 0.5).is_err());
    }
}
