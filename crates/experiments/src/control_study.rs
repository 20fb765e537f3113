//! "What control can do on this leg": every controller mode the project has (the paper's with
//! their paper settings), and the modes of the tuned model files in `data/tuned/` ([`TUNED`]),
//! beside `passive` (no muscles), `bias` (the muscles fitted and held at their bias pressure:
//! the hardware without a controller) and `zero-command` (every command zero, realised as the
//! active modes' are: the plant a control law acts on, at rest), on ISO 8608 class C and D
//! roads at 60 and 90 km/h, each metric the mean over a few road seeds; and `preview-lqr` and
//! `mpc` ([`PREVIEW_MODES`]) with the road seen [`PREVIEW_DISTANCES`] ahead (each mode's own
//! row has no look-ahead).
//!
//! The runs go through the study layer's evaluator ([`kangaroo_study::Batch`]) on the
//! one job pool; nothing is recorded (the metrics accumulate inside each run).

use crate::error::ExperimentError;
use kangaroo_road::RoadSpec;
use kangaroo_sim::AccWeighting;
use kangaroo_sim::RoadTables;
use kangaroo_sim::{Mode, Model, Scenario};
use kangaroo_study::{Batch, Evaluated, MUSCLE_SATURATED};

/// The roads and speeds of the study: (ISO 8608 class, speed [km/h]).
pub const CONTROL_CASES: [(char, f64); 4] = [('C', 60.0), ('C', 90.0), ('D', 60.0), ('D', 90.0)];

/// The metrics shown: (name, column heading). `stop_contact_s` is the sum over the stops.
pub const CONTROL_METRICS: [(&str, &str); 12] = [
    ("body_acc_wk_rms_mps2", "Wk a_w [m/s²]"),
    ("body_acc_vdv_mps175", "VDV [m/s^1.75]"),
    ("dynamic_tyre_load_rms_n", "dyn. tyre load RMS [N]"),
    ("suspension_deflection_rms_m", "deflection RMS [m]"),
    ("stop_contact_s", "time on stops [s]"),
    ("air_drawn_lps", "air drawn [l/s free]"),
    (MUSCLE_SATURATED, "muscles saturated [-]"),
    ("body_acc_rms_mps2", "body acc. RMS [m/s²]"),
    ("compressor_power_w", "compressor [W]"),
    ("valve_saturated_fraction", "valves saturated [-]"),
    ("supply_pressure_min_pa", "supply min [Pa, gauge]"),
    ("qp_fallback_fraction", "QP fallbacks [-]"),
];

/// Index in [`CONTROL_METRICS`] of the unweighted body-acceleration RMS (the frontier's axis).
pub const BODY_ACC_RMS: usize = 7;
/// Index in [`CONTROL_METRICS`] of the `Wk`-weighted body-acceleration RMS (the `Wk`
/// frontier's axis).
pub const WK_RMS: usize = 0;
/// Index in [`CONTROL_METRICS`] of the dynamic tyre load RMS.
pub const TYRE_LOAD_RMS: usize = 2;

/// The tuned model files, each for one mode: (mode, file under the repository, its text).
/// Each is read on top of the paper's model; the command that wrote it is in the file.
pub const TUNED: [(Mode, &str, &str); 3] = [
    (
        Mode::Fuzzy,
        "data/tuned/fuzzy-class-c-60.toml",
        include_str!("../../../data/tuned/fuzzy-class-c-60.toml"),
    ),
    (
        Mode::Pid,
        "data/tuned/pid-class-c-60.toml",
        include_str!("../../../data/tuned/pid-class-c-60.toml"),
    ),
    (
        Mode::Lqr,
        "data/tuned/lqr-flat-class-c-60.toml",
        include_str!("../../../data/tuned/lqr-flat-class-c-60.toml"),
    ),
];

/// The tuned models of [`TUNED`] as the study of `model` runs them: each file's keys over the
/// default model, integrated with `model`'s solver and on its pneumatics (so that every row of
/// a case is run alike).
pub fn tuned_models(model: &Model) -> Result<Vec<(Mode, &'static str, Model)>, ExperimentError> {
    TUNED
        .iter()
        .map(|&(mode, file, text)| {
            let mut m = Model::resolve(Some((file, text)), &[])?;
            m.solver = model.solver;
            m.pam = m.pam.with_pneumatics_of(&model.pam);
            Ok((mode, file, m))
        })
        .collect()
}

/// The look-ahead distances of the study's preview rows [m].
pub const PREVIEW_DISTANCES: [f64; 3] = [0.5, 1.0, 2.0];

/// The modes run with a look-ahead.
pub const PREVIEW_MODES: [Mode; 2] = [Mode::PreviewLqr, Mode::Mpc];

/// The first road seed of the study: the tuned settings (the embedded ones of `skyhook`,
/// `hybrid` and `lqr`, the files of [`TUNED`]) were tuned on seeds 1–4, so the study runs on held-out roads.
pub const CONTROL_FIRST_SEED: u64 = 5;

/// How the study is run.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlStudyConfig {
    /// Number of road seeds of each case, from [`CONTROL_FIRST_SEED`] on.
    pub seeds: u64,
    /// Simulated time of each run [s].
    pub duration_s: f64,
    /// Band reading of the random roads (`paper` or `iso`).
    pub band: String,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

/// One mode on one case.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlRow {
    /// ISO 8608 class.
    pub class: char,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// The mode.
    pub mode: Mode,
    /// The tuned model file the mode ran on ([`TUNED`]), or `None` for the study's model.
    pub tuned: Option<&'static str>,
    /// How far ahead the controller saw the road [m] (`preview.distance_m`; 0: not at all).
    pub preview_m: f64,
    /// Mean of each [`CONTROL_METRICS`] entry over the completed runs (NaN if none).
    pub means: Vec<f64>,
    /// Runs that did not complete.
    pub failed: usize,
    /// The mode's linear point's distance to the LQR frontier of the case's road
    /// ([`crate::frontier`]): body-acceleration RMS over the frontier's at the same tyre-load
    /// RMS, minus one (NaN for a mode without a linear form or outside the frontier's range).
    pub frontier_linear: f64,
    /// The same for the runs' mean RMS values, relative to the runs' passive leg
    /// ([`crate::frontier::Frontier::above_vs_passive`]).
    pub frontier_run: f64,
    /// [`ControlRow::frontier_linear`] against the frontier of the `Wk`-weighted acceleration.
    pub frontier_wk_linear: f64,
    /// [`ControlRow::frontier_run`] against the frontier of the `Wk`-weighted acceleration.
    pub frontier_wk_run: f64,
}

impl ControlRow {
    /// `true` for a mode on the study's own model: not on a tuned file, no look-ahead.
    pub fn is_base(&self) -> bool {
        self.tuned.is_none() && self.preview_m == 0.0
    }
}

/// Runs every mode of [`Mode::EVERY`] on every case of [`CONTROL_CASES`].
pub fn control_study(
    model: &Model,
    config: &ControlStudyConfig,
) -> Result<Vec<ControlRow>, ExperimentError> {
    let mut scenarios = Vec::new();
    for &(class, speed_kmh) in &CONTROL_CASES {
        for seed in CONTROL_FIRST_SEED..CONTROL_FIRST_SEED + config.seeds {
            let spec = format!("iso8608:class={class},band={},seed={seed}", config.band);
            scenarios.push(Scenario {
                road: RoadSpec::parse(&spec).map_err(|e| ExperimentError::Config {
                    field: "control study road".into(),
                    value: spec.clone(),
                    allowed: e.to_string(),
                })?,
                speed_kmh,
                duration: config.duration_s,
                record_every: Scenario::RECORD_START_ONLY,
            });
        }
    }
    let seeds = config.seeds as usize;
    let mut rows = Vec::new();
    let tuned = tuned_models(model)?;
    // The tuned models run the same roads as the modes: each road tabulated once.
    let roads = RoadTables::default();
    let with_preview = PREVIEW_DISTANCES.map(|d| {
        let mut m = model.clone();
        m.preview.distance_m = d;
        (m, PREVIEW_MODES.to_vec(), None)
    });
    for (m, modes, file) in std::iter::once((model.clone(), Mode::EVERY.to_vec(), None))
        .chain(
            tuned
                .iter()
                .map(|(mode, file, m)| (m.clone(), vec![*mode], Some(*file))),
        )
        .chain(with_preview)
    {
        let preview_m = m.preview.distance_m;
        let models = [m];
        let batch = Batch {
            models: &models,
            scenarios: &scenarios,
            modes: &modes,
            allow_unstable: false,
            roads: Some(&roads),
        };
        let runs = evaluate(&batch, config.threads)?;
        for (c, &(class, speed_kmh)) in CONTROL_CASES.iter().enumerate() {
            for (k, &mode) in modes.iter().enumerate() {
                let of_case: Vec<&Evaluated> = (0..seeds)
                    .map(|s| &runs[batch.index(0, c * seeds + s, k)])
                    .collect();
                let means = CONTROL_METRICS
                    .iter()
                    .map(|(name, _)| mean(of_case.iter().filter_map(|r| metric(r, name))))
                    .collect();
                rows.push(ControlRow {
                    class,
                    speed_kmh,
                    mode,
                    tuned: file,
                    preview_m,
                    means,
                    failed: of_case
                        .iter()
                        .filter(|r| matches!(r, Evaluated::Failed(_)))
                        .count(),
                    frontier_linear: f64::NAN,
                    frontier_run: f64::NAN,
                    frontier_wk_linear: f64::NAN,
                    frontier_wk_run: f64::NAN,
                });
            }
        }
    }
    for &(class, speed_kmh) in &CONTROL_CASES {
        for weighting in [AccWeighting::Flat, AccWeighting::Wk] {
            let case = Case {
                class,
                speed_kmh,
                weighting,
            };
            frontier_distances(model, &tuned, config, case, &mut rows)?;
        }
    }
    // Each case's rows together, the tuned and preview ones after the study's.
    rows.sort_by_key(|r| {
        CONTROL_CASES
            .iter()
            .position(|&(c, v)| c == r.class && v == r.speed_kmh)
    });
    Ok(rows)
}

/// One case of the study and the acceleration of the frontier it is measured against.
#[derive(Debug, Clone, Copy)]
struct Case {
    class: char,
    speed_kmh: f64,
    weighting: AccWeighting,
}

/// Fills in the frontier distances of the rows of one case: every point against the frontier
/// of the study's model; a tuned mode's linear point is its own model's.
fn frontier_distances(
    model: &Model,
    tuned: &[(Mode, &'static str, Model)],
    config: &ControlStudyConfig,
    case: Case,
    rows: &mut [ControlRow],
) -> Result<(), ExperimentError> {
    let Case {
        class,
        speed_kmh,
        weighting,
    } = case;
    let spec = format!("iso8608:class={class},band={}", config.band);
    let road = RoadSpec::parse(&spec).map_err(|e| ExperimentError::Config {
        field: "control study road".into(),
        value: spec.clone(),
        allowed: e.to_string(),
    })?;
    let noise = crate::frontier::road_noise(&road, speed_kmh)?;
    let f = crate::frontier::frontier(model, &noise, FRONTIER_POINTS, weighting, config.threads)?;
    let mut linear: Vec<(Mode, Option<&str>, f64)> = f
        .points
        .iter()
        .filter(|p| p.source == "linear")
        .filter_map(|p| {
            Mode::parse(&p.system)
                .ok()
                .map(|m| (m, None, p.above_frontier))
        })
        .collect();
    for (mode, file, m) in tuned {
        // The tuned mode's own linear point, against the study model's frontier.
        if let Some(("linear", r)) = crate::frontier::linear_point(m, *mode, &noise, weighting)? {
            let d = f.point(mode.name(), "linear", r[0], r[1], 0.0);
            linear.push((*mode, Some(*file), d.above_frontier));
        }
    }
    let acc = match weighting {
        AccWeighting::Flat => BODY_ACC_RMS,
        AccWeighting::Wk => WK_RMS,
    };
    let case = |r: &ControlRow| r.class == class && r.speed_kmh == speed_kmh;
    let passive = rows
        .iter()
        .find(|r| case(r) && r.mode == Mode::Passive && r.is_base())
        .map(|r| (r.means[acc], r.means[TYRE_LOAD_RMS]));
    for r in rows.iter_mut().filter(|r| case(r)) {
        let on_linear = linear
            .iter()
            .find(|(m, file, _)| *m == r.mode && *file == r.tuned && r.preview_m == 0.0)
            .map_or(f64::NAN, |l| l.2);
        let on_runs = passive.map_or(f64::NAN, |pm| {
            f.above_vs_passive(r.means[acc], r.means[TYRE_LOAD_RMS], pm)
        });
        match weighting {
            AccWeighting::Flat => (r.frontier_linear, r.frontier_run) = (on_linear, on_runs),
            AccWeighting::Wk => (r.frontier_wk_linear, r.frontier_wk_run) = (on_linear, on_runs),
        }
    }
    Ok(())
}

/// Points of each case's frontier.
const FRONTIER_POINTS: usize = 25;

/// The runs of `batch` on `threads` worker threads (0: one per core); a thread count the system
/// cannot start is a configuration error.
pub(crate) fn evaluate(
    batch: &Batch<'_>,
    threads: usize,
) -> Result<Vec<Evaluated>, ExperimentError> {
    batch
        .evaluate(threads)
        .map_err(|e| ExperimentError::threads(e.threads, e.why))
}

/// A metric of a run; `stop_contact_s` summed over the stops.
pub(crate) fn metric(r: &Evaluated, name: &str) -> Option<f64> {
    let Evaluated::Ok { metrics, .. } = r else {
        return None;
    };
    if name == "stop_contact_s" {
        let prefix = "stop_contact_s.";
        let names = metrics.names();
        let stops: Vec<&str> = names
            .iter()
            .copied()
            .filter(|n| n.starts_with(prefix))
            .collect();
        return Some(stops.iter().filter_map(|n| metrics.get(n)).sum());
    }
    metrics.get(name)
}

/// The mean of `x`, NaN if empty.
pub(crate) fn mean(x: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = x.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if n == 0 { f64::NAN } else { s / n as f64 }
}
