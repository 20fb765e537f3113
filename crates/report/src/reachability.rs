//! "Can the paper's values be reached?": every quantity the paper leaves open, each over a
//! physically plausible range (the sources in `docs/model.md`, "Ranges of the paper's
//! unknowns"), sampled by an Owen-scrambled Sobol' sequence ([`kangaroo_study::sobol::sequence`])
//! beside the nominal setting; every point runs Table 7's cases in the paper's three modes
//! through the study layer's evaluator ([`kangaroo_study::evaluate::Batch`]) on the one job
//! pool. What the sample spans for each Table 7 cell, against the paper's value, is built from
//! these runs in [`crate::reachability_table`].
//!
//! Each point drives one record of each random road with its own seed (`first_seed + point`):
//! the paper shows one record of an unknown realisation, so the record-to-record scatter
//! (Table 7's standard deviations) is part of what the sample spans.

use crate::error::ReportError;
use kangaroo_road::{Band, RoadSpec, table6_cases};
use kangaroo_sim::{Mode, Model, Scenario, StartCheck};
use kangaroo_study::batch;
use kangaroo_study::evaluate::{Batch, Evaluated};
use kangaroo_study::param_space::{Axis, Param};
use kangaroo_study::sobol;
use serde::Serialize;

/// Scrambling seed of the sample (fixed: the same configuration gives the same points).
pub const DESIGN_SEED: u32 = 12;

/// The statistics of a Table 7 cell: body displacement min, max, RMS [m], then body
/// acceleration min, max, RMS [m/s²], as run metrics.
pub const STATS: [&str; 6] = [
    "body_z_min_m",
    "body_z_max_m",
    "body_z_rms_m",
    "body_acc_min_mps2",
    "body_acc_max_mps2",
    "body_acc_rms_mps2",
];

/// Where an unknown acts: the runs in which it can change anything.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Scope {
    /// Every case in every mode.
    Every,
    /// The active modes (the muscles are not fitted in passive mode).
    Active,
    /// The fuzzy mode.
    Fuzzy,
    /// The random roads.
    RandomRoads,
    /// The impulse and step events.
    Events,
}

impl Scope {
    /// Whether the unknown acts on a case (`random`: a random road) in `mode`.
    pub fn applies(self, random: bool, mode: Mode) -> bool {
        match self {
            Scope::Every => true,
            Scope::Active => mode != Mode::Passive,
            Scope::Fuzzy => mode == Mode::Fuzzy,
            Scope::RandomRoads => random,
            Scope::Events => !random,
        }
    }

    /// Words for a table.
    pub fn describe(self) -> &'static str {
        match self {
            Scope::Every => "every case and mode",
            Scope::Active => "fuzzy and PID",
            Scope::Fuzzy => "fuzzy",
            Scope::RandomRoads => "random roads",
            Scope::Events => "impulse and step",
        }
    }
}

/// One quantity the paper leaves open, its range and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Unknown {
    /// The key (a model key as for `--set`, or `road.*`, `record.*`, `variant`) and its range.
    pub param: Param,
    /// Where it acts.
    pub scope: Scope,
    /// Where the range comes from.
    pub source: &'static str,
}

/// The model keys among the unknowns: `--param` syntax, scope, source of the range.
const MODEL_UNKNOWNS: [(&str, Scope, &str); 10] = [
    (
        "leg.tyre.mass=25..60",
        Scope::Every,
        "unsprung mass of a passenger-car to a light off-road corner (Gillespie, ch. 6)",
    ),
    (
        "leg.tyre.stiffness=150000..350000",
        Scope::Every,
        "radial stiffness of car to light-truck tyres (Wong, ch. 1)",
    ),
    (
        "leg.tyre.damping=0..1500",
        Scope::Every,
        "0: none in Eq. 5; a rolling tyre's is a few hundred N·s/m",
    ),
    (
        "leg.tibia.inertia=0.025..0.4:log",
        Scope::Every,
        "Table 4 about an unstated point: half of it, or m l²/12, up to it plus m l²/4",
    ),
    (
        "leg.femur.inertia=0.01..0.52:log",
        Scope::Every,
        "as the tibia's",
    ),
    (
        "leg.stops.law=linear,impact",
        Scope::Every,
        "Table 5 gives travel limits only; Adams's IMPACT is its contact law",
    ),
    (
        "leg.stops.stiffness=20000..2000000:log",
        Scope::Every,
        "a decade either side of the 200 kN·m/rad default",
    ),
    (
        "pam.bias_pressure=100000..500000",
        Scope::Active,
        "inside the DMSP-20's 0–6 bar with room both ways",
    ),
    (
        "pam.pressure_time_constant=0..0.1",
        Scope::Active,
        "0: the paper's ideal valve; 0.1 s a slow valve and hose",
    ),
    (
        "fuzzy.k_ec=0.5,0.0005",
        Scope::Fuzzy,
        "EC per second (the literal K_ec) or per 1 ms sample (K_ec T_s)",
    ),
];

/// The random road's generator and band: `paper_band` (harmonic, temporal band
/// `road.f_min`–`road.f_max`), `iso_band` (harmonic, ISO spatial band 0.011–2.83 cycles/m),
/// `filtered` (filtered white noise, lower cut-off `road.f_min`, no upper one).
pub const GENERATORS: [&str; 3] = ["paper_band", "iso_band", "filtered"];

/// How the sample is drawn and run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachConfig {
    /// Points of the Sobol' sequence (the nominal setting is run beside them).
    pub points: usize,
    /// Seed of the nominal point's random roads; point `i` runs seed `first_seed + i`.
    pub first_seed: u64,
    /// The reproduction's event record [s]; the range is ⅔ to 2 times it.
    pub event_record_s: f64,
    /// The reproduction's random-road record [s]; the range is ½ to 2 times it.
    pub random_record_s: f64,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

/// One Table 7 case as the study runs it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachCase {
    /// Row label as the paper prints it ("impulse", "class C", ...).
    pub label: String,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// A random road (else an event: bump and pothole, or rising and falling step, pooled).
    pub random: bool,
    /// ISO 8608 class of a random road.
    pub class: Option<char>,
    /// The event roads.
    pub events: Vec<RoadSpec>,
}

/// One point of the sample and what its runs gave.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachPoint {
    /// Unit coordinates (`None` for the nominal point 0).
    pub u: Option<Vec<f64>>,
    /// The value of each unknown, as written.
    pub values: Vec<String>,
    /// Seed of its random roads.
    pub seed: u64,
    /// `[mode][case]` the six [`STATS`] (NaN where a run failed), modes as [`Mode::ALL`].
    pub stats: Vec<Vec<[f64; 6]>>,
    /// Why a run failed, if one did (the first in run order).
    pub failed: Option<String>,
}

/// The study: unknowns, the variants checked, the cases and every point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reachability {
    /// How it was drawn.
    pub config: ReachConfig,
    /// The unknowns sampled.
    pub unknowns: Vec<Unknown>,
    /// Every variant (`body/wheel/metatarsal`) and whether it starts from a stable rest;
    /// only those that do are sampled.
    pub variants: Vec<(String, bool)>,
    /// The cases, in Table 7's order.
    pub cases: Vec<ReachCase>,
    /// Point 0 is the nominal setting, then the sample.
    pub points: Vec<ReachPoint>,
}

const BODIES: [&str; 3] = ["vertical", "vertical_pitch", "free"];
const WHEELS: [&str; 2] = ["vertical", "free_x"];
const RODS: [&str; 2] = ["fixed", "revolute"];

/// The model with `sets` on top (its own text as the model file).
fn with_sets(text: &str, sets: &[String]) -> Result<Model, String> {
    Model::resolve(Some(("reproduction model", text)), sets).map_err(|e| e.to_string())
}

/// The variant sets of `name` (`body/wheel/metatarsal`).
fn variant_sets(name: &str) -> Vec<String> {
    let parts: Vec<&str> = name.split('/').collect();
    ["body", "wheel", "metatarsal"]
        .iter()
        .zip(parts)
        .map(|(k, v)| format!("variant.{k}={v}"))
        .collect()
}

/// Every variant of `text`'s model and whether it starts from an exact, stable rest.
fn variants(text: &str) -> Vec<(String, bool)> {
    let mut out = Vec::new();
    for b in BODIES {
        for w in WHEELS {
            for r in RODS {
                let name = format!("{b}/{w}/{r}");
                let stable = with_sets(text, &variant_sets(&name))
                    .ok()
                    .and_then(|m| StartCheck::of(&m).ok())
                    .is_some_and(|c| c.warning().is_none());
                out.push((name, stable));
            }
        }
    }
    out
}

/// The unknowns, with the record ranges around `config`'s records and the stable variants.
fn unknowns(config: &ReachConfig, variants: &[(String, bool)]) -> Result<Vec<Unknown>, String> {
    let (e, r) = (config.event_record_s, config.random_record_s);
    let mut specs: Vec<(String, Scope, &'static str)> = MODEL_UNKNOWNS
        .iter()
        .map(|(s, scope, src)| (s.to_string(), *scope, *src))
        .collect();
    specs.extend([
        (
            format!("road.generator={}", GENERATORS.join(",")),
            Scope::RandomRoads,
            "not stated: harmonic in Fig. 13's band, in ISO 8608's, or filtered noise",
        ),
        (
            "road.f_min=0.25..1:log".into(),
            Scope::RandomRoads,
            "an octave either side of Fig. 13's 0.5 Hz (filtered: its cut-off)",
        ),
        (
            "road.f_max=12.5..50:log".into(),
            Scope::RandomRoads,
            "an octave either side of Fig. 13's 25 Hz (paper_band only)",
        ),
        (
            "road.fade=0..2".into(),
            Scope::RandomRoads,
            "0: the road as generated; up to 2 s of fade-in",
        ),
        (
            format!("record.events_s={}..{}", 2.0 * e / 3.0, 2.0 * e),
            Scope::Events,
            "not stated; it sets an event's RMS",
        ),
        (
            format!("record.random_s={}..{}", 0.5 * r, 2.0 * r),
            Scope::RandomRoads,
            "not stated; it sets a record's extremes",
        ),
    ]);
    let stable: Vec<&str> = variants
        .iter()
        .filter(|(_, s)| *s)
        .map(|(n, _)| n.as_str())
        .collect();
    if stable.len() > 1 {
        specs.push((
            format!("variant={}", stable.join(",")),
            Scope::Every,
            "Eq. 2 and section 2 disagree; the readings that start from rest",
        ));
    }
    specs
        .into_iter()
        .map(|(spec, scope, source)| {
            Ok(Unknown {
                param: Param::parse(&spec).map_err(|e| e.to_string())?,
                scope,
                source,
            })
        })
        .collect()
}

/// The nominal value of each unknown: the model's own, Fig. 13's band, the records of the
/// reproduction.
fn nominal_values(model: &Model, unknowns: &[Unknown], config: &ReachConfig) -> Vec<String> {
    let json = serde_json::to_value(model).unwrap_or_default();
    let at = |key: &str| {
        let v = key.split('.').fold(&json, |v, part| &v[part]);
        match v {
            serde_json::Value::String(s) => s.clone(),
            other => other.to_string(),
        }
    };
    unknowns
        .iter()
        .map(|u| match u.param.key.as_str() {
            "road.generator" => GENERATORS[0].to_string(),
            "road.f_min" => format!("{:?}", kangaroo_road::PAPER_BAND_HZ[0]),
            "road.f_max" => format!("{:?}", kangaroo_road::PAPER_BAND_HZ[1]),
            "road.fade" => "0.0".into(),
            "record.events_s" => format!("{:?}", config.event_record_s),
            "record.random_s" => format!("{:?}", config.random_record_s),
            "variant" => ["body", "wheel", "metatarsal"]
                .map(|k| at(&format!("variant.{k}")))
                .join("/"),
            key => at(key),
        })
        .collect()
}

/// Table 7's cases: Table 6's rows, the events with their two roads.
fn reach_cases() -> Vec<ReachCase> {
    table6_cases(Band::Paper)
        .into_iter()
        .map(|c| ReachCase {
            label: c.label.to_string(),
            speed_kmh: c.speed_kmh,
            random: c.is_random(),
            class: c.is_random().then(|| c.label.chars().last()).flatten(),
            events: if c.is_random() { Vec::new() } else { c.roads },
        })
        .collect()
}

/// The random road of `class` under a point's values, as a spec.
pub fn random_road_spec(class: char, value: impl Fn(&str) -> Option<String>) -> String {
    let get = |k: &str, d: &str| value(k).unwrap_or_else(|| d.to_string());
    let fade = get("road.fade", "0").parse::<f64>().unwrap_or(0.0);
    let (f_min, f_max) = (get("road.f_min", "0.5"), get("road.f_max", "25"));
    let mut s = match get("road.generator", GENERATORS[0]).as_str() {
        "iso_band" => format!("iso8608:class={class},band=iso"),
        "filtered" => format!("iso8608:class={class},method=filtered,f0={f_min}"),
        _ => format!("iso8608:class={class},f_min={f_min},f_max={f_max}"),
    };
    if fade > 0.0 {
        s += &format!(",fade={fade}");
    }
    s
}

/// The model and the scenarios (cases in order, the events' two roads each) of one point.
fn point_runs(
    text: &str,
    unknowns: &[Unknown],
    values: &[String],
    seed: u64,
    cases: &[ReachCase],
    config: &ReachConfig,
) -> Result<(Model, Vec<Scenario>), String> {
    let value = |key: &str| {
        unknowns
            .iter()
            .position(|u| u.param.key == key)
            .map(|i| values[i].clone())
    };
    let mut sets = Vec::new();
    for (u, v) in unknowns.iter().zip(values) {
        match u.param.key.as_str() {
            k if k.starts_with("road.") || k.starts_with("record.") => {}
            "variant" => sets.extend(variant_sets(v)),
            k => sets.push(format!("{k}={v}")),
        }
    }
    let model = with_sets(text, &sets)?;
    let seconds = |key: &str, d: f64| value(key).and_then(|v| v.parse().ok()).unwrap_or(d);
    let (events_s, random_s) = (
        seconds("record.events_s", config.event_record_s),
        seconds("record.random_s", config.random_record_s),
    );
    let mut scenarios = Vec::new();
    for c in cases {
        let scenario = |road: RoadSpec, duration| Scenario {
            road,
            speed_kmh: c.speed_kmh,
            duration,
            record_every: Scenario::RECORD_START_ONLY,
        };
        if let Some(class) = c.class {
            let spec = random_road_spec(class, value);
            let mut road = RoadSpec::parse(&spec).map_err(|e| format!("road `{spec}`: {e}"))?;
            road.set_seed(seed);
            scenarios.push(scenario(road, random_s));
        } else {
            scenarios.extend(c.events.iter().map(|r| scenario(r.clone(), events_s)));
        }
    }
    Ok((model, scenarios))
}

/// The six statistics of each case from its runs (events pooled over their two roads of equal
/// length: extremes of the extremes, RMS of the mean square); NaN where a run failed.
fn case_stats(cases: &[ReachCase], runs: &[Evaluated]) -> Vec<[f64; 6]> {
    let mut k = 0;
    let mut out = Vec::new();
    for c in cases {
        let n = if c.random { 1 } else { c.events.len() };
        let set = &runs[k..k + n];
        k += n;
        let values = |name: &str| -> Vec<f64> {
            set.iter()
                .map(|r| r.metric(name).unwrap_or(f64::NAN))
                .collect()
        };
        let mut s = [f64::NAN; 6];
        for (i, name) in STATS.iter().enumerate() {
            let v = values(name);
            if v.iter().any(|x| x.is_nan()) {
                continue;
            }
            s[i] = match i % 3 {
                0 => v.iter().copied().fold(f64::INFINITY, f64::min),
                1 => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                _ => (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt(),
            };
        }
        out.push(s);
    }
    out
}

/// Runs the study on `model` (the model as the reproduction integrates it).
pub fn reachability(model: &Model, config: &ReachConfig) -> Result<Reachability, ReportError> {
    let bad = |field: &str, value: String, allowed: String| ReportError::Config {
        field: field.into(),
        value,
        allowed,
    };
    if config.points > sobol::MAX_BASE_SAMPLES {
        return Err(bad(
            "reach_points",
            config.points.to_string(),
            format!("0 to {} points", sobol::MAX_BASE_SAMPLES),
        ));
    }
    let text = model.to_toml();
    let variants = variants(&text);
    let unknowns = unknowns(config, &variants)
        .map_err(|e| bad("reachability unknowns", e, "valid `--param` ranges".into()))?;
    let cases = reach_cases();
    let mut points = vec![ReachPoint {
        u: None,
        values: nominal_values(model, &unknowns, config),
        seed: config.first_seed,
        stats: Vec::new(),
        failed: None,
    }];
    for (i, u) in sobol::sequence(config.points, unknowns.len(), DESIGN_SEED)
        .into_iter()
        .enumerate()
    {
        points.push(ReachPoint {
            values: unknowns
                .iter()
                .zip(&u)
                .map(|(k, &x)| k.param.value(x))
                .collect(),
            u: Some(u),
            seed: config.first_seed + 1 + i as u64,
            stats: Vec::new(),
            failed: None,
        });
    }
    let modes = Mode::ALL;
    let jobs = points.len() * modes.len();
    let done = batch::run_collect(jobs, None, config.threads, |j| {
        let (p, mode) = (&points[j / modes.len()], modes[j % modes.len()]);
        let (m, scenarios) = match point_runs(&text, &unknowns, &p.values, p.seed, &cases, config) {
            Ok(r) => r,
            Err(why) => return (Vec::new(), Some(why)),
        };
        let runs = Batch {
            models: std::slice::from_ref(&m),
            scenarios: &scenarios,
            modes: &[mode],
            allow_unstable: false,
        }
        .evaluate(1);
        match runs {
            Ok(runs) => {
                let failed = runs.iter().find_map(|r| match r {
                    Evaluated::Failed(why) => Some(format!("{} mode: {why}", mode.name())),
                    Evaluated::Ok { .. } => None,
                });
                (case_stats(&cases, &runs), failed)
            }
            Err(e) => (Vec::new(), Some(e.to_string())),
        }
    })
    .map_err(|e| bad("threads", e.threads.to_string(), e.why))?;
    for (j, (stats, failed)) in done.into_iter().enumerate() {
        let p = &mut points[j / modes.len()];
        let stats = if stats.is_empty() {
            vec![[f64::NAN; 6]; cases.len()]
        } else {
            stats
        };
        p.stats.push(stats);
        if p.failed.is_none() {
            p.failed = failed;
        }
    }
    Ok(Reachability {
        config: config.clone(),
        unknowns,
        variants,
        cases,
        points,
    })
}

impl Reachability {
    /// Level of unknown `k` at point `p` for a choice (its index among the choices), or its
    /// unit coordinate for a range; `None` for the nominal point.
    pub fn coordinate(&self, p: usize, k: usize) -> Option<f64> {
        let u = self.points[p].u.as_ref()?[k];
        Some(match &self.unknowns[k].param.axis {
            Axis::Choice(c) => ((u * c.len() as f64) as usize).min(c.len() - 1) as f64,
            Axis::Range { .. } => u,
        })
    }
}
