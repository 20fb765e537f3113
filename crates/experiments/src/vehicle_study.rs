//! The half-car study: is the kangaroo leg viable on a pitching vehicle, and how does it ride
//! against a conventional half car of the same body, ride frequencies and body damping?
//!
//! Computed, in order:
//!
//! - each kangaroo corner variant's stability on the half car (its modes at the static
//!   balance), and for a variant that folds, the stiffness that would hold each folding
//!   freedom (the least spring added at that coordinate, the leg's other own freedoms guided,
//!   that leaves the symmetric stiffness positive definite);
//! - the conventional half car matched to the kangaroo one: strut rates whose rate in series
//!   with the tyre is each end's ride rate ([`RideFigures`]), and dampers that give each end
//!   the damping ratio of the kangaroo half car's bounce mode, `c = 2 ζ √(k m_end)`;
//! - passive runs of both on every seed of the road, the rear wheel a wheelbase behind the
//!   front, and the quarter leg alone on the same roads (its body acceleration beside the
//!   half cars' at the CG);
//! - both half cars under the centralised regulator (`lqr`) and with the wheelbase preview
//!   (`preview-lqr`), and the kangaroo half car under the paper's fuzzy and PID controllers at
//!   each corner, on the same roads, and what the preview takes off the rear road's cost in
//!   linear theory ([`PreviewCost`]); every run shares the batch pool
//!   ([`crate::job_pool::run_all`]).

use crate::error::ExperimentError;
use crate::job_pool::run_all;
use kangaroo_mechanics::{
    Corner, HalfCarParams, Metatarsal, Modes, RideFigures, WheelGuide, equilibrium_half_car,
    mode_kinds, modes, ride_figures,
};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{
    CornerKind, Mode, Model, Scenario, Seat, VehicleMode, run_mode, run_vehicle, vehicle_regulator,
};
use kangaroo_study::Cancel;
use serde::Serialize;

/// What the study runs.
#[derive(Debug, Clone)]
pub struct VehicleStudyConfig {
    /// The road, its seed replaced by each of `seeds`.
    pub road: RoadSpec,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Duration of each run [s].
    pub duration_s: f64,
    /// Seeds of the random road.
    pub seeds: Vec<u64>,
    /// The seat.
    pub seat: Seat,
    /// Threads (`None`: one per core).
    pub threads: Option<usize>,
    /// Show a progress bar.
    pub progress: bool,
    /// Set to stop the study.
    pub cancel: Cancel,
}

/// A kangaroo corner variant on the half car.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariantVerdict {
    /// `wheel=…,metatarsal=…`.
    pub label: String,
    /// Whether every state eigenvalue has a negative real part.
    pub stable: bool,
    /// Each mode: undamped frequency [Hz] (NaN: it folds), damping ratio and what it is.
    pub modes: Vec<ModeRow>,
    /// For each folding freedom, the stiffness that would hold it: coordinate, value and unit.
    pub needed: Vec<(String, f64, String)>,
    /// Olley's figures.
    pub ride: RideFigures,
}

/// One mode of a half car.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeRow {
    /// Natural frequency of the damped mode, |λ|/2π [Hz].
    pub frequency_hz: f64,
    /// Undamped frequency [Hz] (NaN: the mode folds).
    pub undamped_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// What moves most.
    pub kind: String,
}

/// One system's metrics over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SystemResult {
    /// The system's name.
    pub name: String,
    /// Its controller mode (`passive`, `lqr`, `preview-lqr`).
    pub mode: String,
    /// Metric name, mean and standard deviation over the seeds.
    pub metrics: Vec<(String, f64, f64)>,
}

/// The study's results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleStudy {
    /// Where the results came from (set by the caller that knows the command line).
    pub provenance: Option<kangaroo_sim::Provenance>,
    /// What a reader should not miss: a road that does not start level under the car.
    pub warnings: Vec<String>,
    /// The model's own half car, its corners as the model gives them.
    pub model: VariantVerdict,
    /// The road as given, its seed replaced by each of `seeds`.
    pub road: String,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Duration of each run [s].
    pub duration_s: f64,
    /// The seat.
    pub seat: Seat,
    /// Every kangaroo corner variant on the half car.
    pub variants: Vec<VariantVerdict>,
    /// The conventional half car's strut rates and dampers, `[front, rear]`.
    pub conventional_struts: [(f64, f64); 2],
    /// The conventional half car's ride figures.
    pub conventional_ride: RideFigures,
    /// The systems run ([`SYSTEMS`]): the kangaroo half car, the conventional one and the
    /// quarter leg, passive, then both half cars under `lqr` and `preview-lqr`, and the kangaroo
    /// half car under the paper's fuzzy and PID controllers at each corner (when both its
    /// corners are kangaroo legs).
    pub systems: Vec<SystemResult>,
    /// What the wheelbase preview takes off each half car's regulated cost of the rear road,
    /// in linear theory.
    pub preview_cost: Vec<PreviewCost>,
    /// Seeds run.
    pub seeds: Vec<u64>,
    /// Wall time [s].
    pub wall_time_s: f64,
}

/// The expected cost per sample of the rear road (white velocity of unit variance) under a
/// half car's regulator, without and with the wheelbase preview
/// ([`kangaroo_sim::VehicleRegulator`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PreviewCost {
    /// The half car.
    pub system: String,
    /// Samples previewed.
    pub samples: usize,
    /// Without preview.
    pub blind: f64,
    /// With it.
    pub previewed: f64,
}

/// What a system of the study is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum System {
    /// The model's half car (0) or the conventional one (1), in a mode.
    Half(usize, VehicleMode),
    /// The quarter leg alone, passive.
    Quarter,
}

/// The systems the study runs, by name.
pub const SYSTEMS: [(&str, System); 9] = [
    (
        "the model's half car",
        System::Half(0, VehicleMode::Passive),
    ),
    (
        "conventional half car",
        System::Half(1, VehicleMode::Passive),
    ),
    ("quarter leg", System::Quarter),
    (
        "the model's half car, lqr",
        System::Half(0, VehicleMode::Lqr),
    ),
    (
        "the model's half car, preview-lqr",
        System::Half(0, VehicleMode::PreviewLqr),
    ),
    (
        "the model's half car, fuzzy",
        System::Half(0, VehicleMode::Corners(Mode::Fuzzy)),
    ),
    (
        "the model's half car, pid",
        System::Half(0, VehicleMode::Corners(Mode::Pid)),
    ),
    (
        "conventional half car, lqr",
        System::Half(1, VehicleMode::Lqr),
    ),
    (
        "conventional half car, preview-lqr",
        System::Half(1, VehicleMode::PreviewLqr),
    ),
];

/// The four readings of a kangaroo corner, each at both axles.
pub const CORNER_VARIANTS: [(WheelGuide, Metatarsal); 4] = [
    (WheelGuide::Vertical, Metatarsal::Fixed),
    (WheelGuide::Vertical, Metatarsal::Revolute),
    (WheelGuide::FreeX, Metatarsal::Fixed),
    (WheelGuide::FreeX, Metatarsal::Revolute),
];

/// `params` with every kangaroo corner in `variant`.
pub fn with_corner_variant(
    params: &HalfCarParams,
    variant: (WheelGuide, Metatarsal),
) -> HalfCarParams {
    let mut p = *params;
    for c in [&mut p.front, &mut p.rear] {
        if let Corner::Kangaroo(k) = c {
            k.wheel = variant.0;
            k.metatarsal = variant.1;
        }
    }
    p
}

/// The corners of a half car as a label: `front kangaroo wheel=…,metatarsal=…; rear conventional`.
pub fn corners_label(p: &HalfCarParams) -> String {
    let corner = |c: &Corner| match c {
        Corner::Kangaroo(k) => format!("kangaroo {}", variant_label((k.wheel, k.metatarsal))),
        Corner::Conventional(_) => "conventional".to_string(),
    };
    format!("front {}; rear {}", corner(&p.front), corner(&p.rear))
}

/// The label of a corner variant.
pub fn variant_label(variant: (WheelGuide, Metatarsal)) -> String {
    format!("wheel={},metatarsal={}", variant.0.name(), variant.1.name())
}

/// The modes, their names and the verdict of the half car `params`.
pub fn verdict(params: &HalfCarParams, label: String) -> Result<VariantVerdict, ExperimentError> {
    let mech = |source| ExperimentError::Mechanics {
        what: format!("the half car ({label})"),
        source,
    };
    let (car, _, _) = equilibrium_half_car(params).map_err(mech)?;
    let m = modes(&car.system).map_err(mech)?;
    let kinds = mode_kinds(&car, params, &m);
    let ride = ride_figures(params, &m, &kinds);
    // Each leg freedom that does not hold by itself: its holding stiffness, the others guided.
    let needed = if m.stable {
        Vec::new()
    } else {
        m.coords
            .iter()
            .filter(|c| c.starts_with("theta1_") || c.starts_with("x_wheel_"))
            .map(|c| {
                let unit = if c.starts_with("theta") {
                    "N·m/rad"
                } else {
                    "N/m"
                };
                (c.clone(), holding_stiffness(&m, c), unit.to_string())
            })
            .filter(|(_, k, _)| *k > 0.0)
            .collect()
    };
    Ok(VariantVerdict {
        label,
        stable: m.stable,
        modes: m
            .modes
            .iter()
            .zip(&kinds)
            .map(|(md, k)| ModeRow {
                frequency_hz: md.frequency_hz,
                undamped_hz: md.undamped_hz,
                damping_ratio: md.damping_ratio,
                kind: k.label(),
            })
            .collect(),
        needed,
        ride,
    })
}

/// The least stiffness added at coordinate `coord` that makes the symmetric stiffness
/// positive definite with the leg's other own freedoms (rod 1's turn, a carrier's fore-aft
/// slide, other than `coord`) guided; bisection in the logarithm to 0.1 %. NaN when no
/// stiffness up to 1e9 does it (the fold is elsewhere).
fn holding_stiffness(m: &Modes, coord: &str) -> f64 {
    let own = |c: &str| c.starts_with("theta1_") || c.starts_with("x_wheel_");
    let keep: Vec<usize> = (0..m.coords.len())
        .filter(|&i| !own(&m.coords[i]) || m.coords[i] == coord)
        .collect();
    let Some(at) = keep.iter().position(|&i| m.coords[i] == coord) else {
        return f64::NAN;
    };
    let held = |k: f64| {
        let n = keep.len();
        let mat = nalgebra::DMatrix::from_fn(n, n, |i, j| {
            let (a, b) = (keep[i], keep[j]);
            0.5 * (m.stiffness[a][b] + m.stiffness[b][a]) + if i == at && j == at { k } else { 0.0 }
        });
        mat.symmetric_eigenvalues().iter().all(|&e| e > 0.0)
    };
    if held(0.0) {
        return 0.0;
    }
    let (mut lo, mut hi) = (1e-3f64, 1e9f64);
    if !held(hi) {
        return f64::NAN;
    }
    while hi / lo > 1.001 {
        let mid = (lo * hi).sqrt();
        if held(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The conventional half car with the body of `kangaroo` and, at each end, its ride rate and
/// its bounce mode's damping ratio: from the struts whose rate in series with the tyre is each
/// end's ride rate, corrected by fixed-point iteration until the conventional half car's own
/// ride rates and bounce damping ratio are the targets to 1e-6 (its carriers slide along the
/// pitching body too, which softens its ride a little as it does the kangaroo's).
pub fn matched_conventional(
    kangaroo: &HalfCarParams,
    ride: &RideFigures,
    zeta: f64,
) -> Result<HalfCarParams, ExperimentError> {
    let target = [ride.front_rate_n_per_m, ride.rear_rate_n_per_m];
    let mut series = target;
    let mut damping_scale = 1.0;
    let mut p = struts_for(kangaroo, series, zeta, damping_scale)?;
    for _ in 0..30 {
        let v = verdict(&p, "conventional".into())?;
        let achieved = [v.ride.front_rate_n_per_m, v.ride.rear_rate_n_per_m];
        let z = v
            .modes
            .iter()
            .find(|m| m.kind == "bounce")
            .map_or(zeta, |m| m.damping_ratio);
        let worst = (0..2)
            .map(|i| (achieved[i] / target[i] - 1.0).abs())
            .fold((z / zeta - 1.0).abs(), f64::max);
        if worst < 1e-6 {
            return Ok(p);
        }
        for i in 0..2 {
            series[i] *= target[i] / achieved[i];
        }
        damping_scale *= zeta / z;
        p = struts_for(kangaroo, series, zeta, damping_scale)?;
    }
    Err(ExperimentError::Baseline(
        "the conventional half car's ride rates and bounce damping did not settle on the kangaroo half car's in 30 steps".into(),
    ))
}

/// Struts whose rates in series with the tyre are `series` `[front, rear]` [N/m], damped to
/// `zeta` at each end (times `damping_scale`), under the body of `kangaroo`.
fn struts_for(
    kangaroo: &HalfCarParams,
    series: [f64; 2],
    zeta: f64,
    damping_scale: f64,
) -> Result<HalfCarParams, ExperimentError> {
    let ride = &RideFigures {
        front_rate_n_per_m: series[0],
        rear_rate_n_per_m: series[1],
        ..RideFigures::default()
    };
    // Each strut on the tyre of the kangaroo half car's corner at its axle, so that a corner
    // with its own tyre (`vehicle.rear.leg.tyre`) is matched like for like.
    let tyre = |c: &Corner| match c {
        Corner::Kangaroo(k) => (k.leg.tyre.stiffness, k.leg.tyre.damping),
        Corner::Conventional(c) => (c.tyre_stiffness, c.tyre_damping),
    };
    let tyres = [tyre(&kangaroo.front), tyre(&kangaroo.rear)];
    let (a, b, l) = (
        kangaroo.cg_to_front,
        kangaroo.cg_to_rear(),
        kangaroo.wheelbase,
    );
    let mut struts = [(0.0, 0.0); 2];
    for (i, (rate, share)) in [
        (ride.front_rate_n_per_m, kangaroo.body_mass * b / l),
        (ride.rear_rate_n_per_m, kangaroo.body_mass * a / l),
    ]
    .into_iter()
    .enumerate()
    {
        let kt = tyres[i].0;
        if !(rate > 0.0 && rate < kt) {
            return Err(ExperimentError::Baseline(format!(
                "the kangaroo half car's ride rate at the {} axle is {rate} N/m: no strut in series with a {kt} N/m tyre gives it",
                ["front", "rear"][i],
            )));
        }
        let k = rate * kt / (kt - rate);
        struts[i] = (k, damping_scale * 2.0 * zeta * (k * share).sqrt());
    }
    let mut p = HalfCarParams::conventional([struts[0].0, struts[1].0], [struts[0].1, struts[1].1]);
    for (corner, (kt, ct)) in [&mut p.front, &mut p.rear].into_iter().zip(tyres) {
        if let Corner::Conventional(c) = corner {
            c.tyre_stiffness = kt;
            c.tyre_damping = ct;
        }
    }
    p.body_mass = kangaroo.body_mass;
    p.pitch_inertia = kangaroo.pitch_inertia;
    p.wheelbase = kangaroo.wheelbase;
    p.cg_to_front = kangaroo.cg_to_front;
    p.cg_height = kangaroo.cg_height;
    p.gravity = kangaroo.gravity;
    Ok(p)
}

/// The model of a half car `params` (its corners as the model's keys give them).
fn model_of(base: &Model, params: &HalfCarParams) -> Model {
    let mut m = base.clone();
    if let Some(v) = &mut m.vehicle {
        v.body_mass = params.body_mass;
        v.pitch_inertia = params.pitch_inertia;
        for (s, c) in [(&mut v.front, &params.front), (&mut v.rear, &params.rear)] {
            if let Corner::Conventional(c) = c {
                s.kind = CornerKind::Conventional;
                s.unsprung_mass = c.unsprung_mass;
                s.stiffness = c.stiffness;
                s.damping = c.damping;
                s.tyre_stiffness = c.tyre_stiffness;
                s.tyre_damping = c.tyre_damping;
            }
        }
    }
    m
}

/// Metrics the quarter leg's runs report beside the half cars'.
pub const QUARTER_METRICS: [&str; 3] = [
    "body_acc_wk_rms_mps2",
    "body_acc_rms_mps2",
    "dynamic_tyre_load_rms_n",
];

/// Runs the study on the half car of `model` (its `[vehicle]`).
pub fn vehicle_study(
    model: &Model,
    config: &VehicleStudyConfig,
) -> Result<VehicleStudy, ExperimentError> {
    let start = std::time::Instant::now();
    let settings = model.vehicle.as_ref().ok_or_else(|| {
        ExperimentError::Model(kangaroo_sim::ModelError::Invalid {
            key: "vehicle".into(),
            value: "absent".into(),
            allowed:
                "a half vehicle: give --vehicle half-car or a model file with a [vehicle] section"
                    .into(),
        })
    })?;
    let params = settings.params(&model.leg)?;
    let own = verdict(&params, corners_label(&params))?;
    if !own.stable {
        let folding: Vec<&str> = own
            .modes
            .iter()
            .filter(|m| m.undamped_hz.is_nan())
            .map(|m| m.kind.as_str())
            .collect();
        return Err(ExperimentError::Model(kangaroo_sim::ModelError::Invalid {
            key: "vehicle".into(),
            value: "a half car that folds".into(),
            allowed: format!(
                "a half car that stands, and this one's modes are not stable ({} fold); `kangaroo modes` with the same model says what would hold it",
                folding.join(", ")
            ),
        }));
    }
    let mut variants = Vec::new();
    for v in CORNER_VARIANTS {
        variants.push(verdict(&with_corner_variant(&params, v), variant_label(v))?);
    }

    let zeta = own
        .modes
        .iter()
        .find(|m| m.kind == "bounce")
        .map_or(0.3, |m| m.damping_ratio);
    let conventional = matched_conventional(&params, &own.ride, zeta)?;
    let conv_verdict = verdict(&conventional, "conventional".into())?;
    let struts = match (conventional.front, conventional.rear) {
        (Corner::Conventional(f), Corner::Conventional(r)) => {
            [(f.stiffness, f.damping), (r.stiffness, r.damping)]
        }
        _ => unreachable!("the matched half car has struts"),
    };
    let half_models = [model.clone(), model_of(model, &conventional)];
    let mut quarter = model.clone();
    quarter.vehicle = None;
    let seeds = if config.seeds.is_empty() {
        vec![1]
    } else {
        config.seeds.clone()
    };
    let scenario = |seed: u64| {
        let mut road = config.road.clone();
        road.set_seed(seed);
        Scenario {
            road,
            speed_kmh: config.speed_kmh,
            duration: config.duration_s,
            record_every: Scenario::RECORD_START_ONLY,
        }
    };
    let n = seeds.len();
    // The quarter modes at each corner command kangaroo legs: left out for a half car with a
    // strut corner.
    let both_kangaroo = matches!(
        (&params.front, &params.rear),
        (Corner::Kangaroo(_), Corner::Kangaroo(_))
    );
    let runs: Vec<(&str, System)> = SYSTEMS
        .iter()
        .copied()
        .filter(|(_, s)| both_kangaroo || !matches!(s, System::Half(_, VehicleMode::Corners(_))))
        .collect();
    let jobs = runs.len() * n;
    let results = run_all(
        jobs,
        |i| match runs[i / n].1 {
            System::Quarter => 1.0,
            System::Half(_, VehicleMode::Passive) => 2.0,
            System::Half(..) => 2.5,
        },
        |_| 1,
        |i| {
            let ((name, system), seed) = (runs[i / n], seeds[i % n]);
            let t = std::time::Instant::now();
            let case = format!("{name} on seed {seed}");
            let failed = |source| ExperimentError::Run {
                case: case.clone(),
                source,
            };
            let metrics = match system {
                System::Half(k, mode) => {
                    run_vehicle(&half_models[k], &scenario(seed), config.seat, mode)
                        .map_err(failed)?
                        .metrics
                }
                System::Quarter => {
                    let out = run_mode(&quarter, &scenario(seed), Mode::Passive).map_err(failed)?;
                    QUARTER_METRICS
                        .iter()
                        .filter_map(|k| out.metrics.get(k).map(|v| (k.to_string(), v)))
                        .collect()
                }
            };
            Ok((metrics, t.elapsed().as_secs_f64()))
        },
        config.threads,
        config.progress,
        &config.cancel,
    )?;
    let systems = runs
        .iter()
        .enumerate()
        .map(|(s, (name, system))| {
            let runs: Vec<&Vec<(String, f64)>> =
                results[s * n..(s + 1) * n].iter().map(|(m, _)| m).collect();
            let metrics = runs[0]
                .iter()
                .enumerate()
                .map(|(k, (name, _))| {
                    let v: Vec<f64> = runs.iter().map(|r| r[k].1).collect();
                    let mean = v.iter().sum::<f64>() / v.len() as f64;
                    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>()
                        / (v.len().max(2) - 1) as f64;
                    (name.clone(), mean, var.sqrt())
                })
                .collect();
            SystemResult {
                name: (*name).into(),
                mode: match system {
                    System::Half(_, m) => m.name(),
                    System::Quarter => VehicleMode::Passive.name(),
                }
                .into(),
                metrics,
            }
        })
        .collect();
    let speed = config.speed_kmh / 3.6;
    let preview_cost = [("the model's half car", 0), ("conventional half car", 1)]
        .iter()
        .map(|&(name, k)| {
            let r =
                vehicle_regulator(&half_models[k], speed, config.seat, VehicleMode::PreviewLqr)?;
            Ok(PreviewCost {
                system: name.into(),
                samples: r.preview_samples(),
                blind: r.blind_cost,
                previewed: r.previewed_cost,
            })
        })
        .collect::<Result<Vec<_>, kangaroo_sim::ModelError>>()?;
    let mut warnings = Vec::new();
    let mut first = config.road.clone();
    first.set_seed(seeds[0]);
    if let Ok(road) = first.build(config.speed_kmh / 3.6) {
        let z = road.sample(0.0).z;
        if z.abs() > kangaroo_sim::START_HEIGHT_M {
            warnings.push(format!(
                "the road of seed {} starts at {} m, not level: every car starts at rest and meets it as a step at t = 0 (a fade-in, `fade=…`, avoids it)",
                seeds[0],
                kangaroo_sim::number(z)
            ));
        }
    }
    Ok(VehicleStudy {
        provenance: None,
        warnings,
        model: own,
        road: config.road.to_string(),
        speed_kmh: config.speed_kmh,
        duration_s: config.duration_s,
        seat: config.seat,
        variants,
        conventional_struts: struts,
        conventional_ride: conv_verdict.ride,
        systems,
        preview_cost,
        seeds,
        wall_time_s: start.elapsed().as_secs_f64(),
    })
}
