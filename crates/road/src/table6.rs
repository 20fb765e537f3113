//! The paper's Table 6 road inputs, its printed values, and our statistics of the same inputs.
//!
//! The printed values live in `data/paper/table6.csv`, embedded at compile time. They are for
//! comparison only: no road is fitted to them.

use crate::{Bump, IsoClass, IsoMethod, Road, RoadError, RoadKind, RoadSpec, Step, iso8608_spec};

const TABLE6_CSV: &str = include_str!("../../../data/paper/table6.csv");

/// One row of Table 6: a road input at a speed. Events list both signs (bump and pothole,
/// rising and falling step), whose extremes Table 6 gives together as ±0.1 m.
#[derive(Debug, Clone, PartialEq)]
pub struct Table6Case {
    /// Row label as in the CSV ("impulse", "step", "class C", "class D").
    pub label: &'static str,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// The road specs of the row (default parameters).
    pub roads: Vec<RoadSpec>,
}

impl Table6Case {
    /// Vehicle speed [m/s].
    pub fn speed_mps(&self) -> f64 {
        self.speed_kmh / 3.6
    }
}

/// The rows of Table 6 in the paper's order, with our default roads for each.
pub fn table6_cases() -> Vec<Table6Case> {
    let case = |label, speed_kmh, roads: Vec<RoadKind>| Table6Case {
        label,
        speed_kmh,
        roads: roads.into_iter().map(RoadSpec::from).collect(),
    };
    let falling = Step {
        height: -0.1,
        ..Step::default()
    };
    vec![
        case(
            "impulse",
            36.0,
            vec![
                RoadKind::Bump(Bump::default()),
                RoadKind::Bump(Bump::pothole()),
            ],
        ),
        case(
            "step",
            36.0,
            vec![RoadKind::Step(Step::default()), RoadKind::Step(falling)],
        ),
        case("class C", 60.0, vec![iso8608_spec(IsoClass::C).kind]),
        case("class D", 60.0, vec![iso8608_spec(IsoClass::D).kind]),
        case("class D", 90.0, vec![iso8608_spec(IsoClass::D).kind]),
    ]
}

/// One row of the paper's Table 6 as printed (`None` where it prints `*`).
#[derive(Debug, Clone, PartialEq)]
pub struct PaperTable6Row {
    /// Row label.
    pub road: String,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Road displacement statistics: minimum, maximum, RMS [m].
    pub z: [Option<f64>; 3],
    /// Road acceleration statistics: minimum, maximum, RMS [m/s²].
    pub a: [Option<f64>; 3],
}

/// The paper's Table 6, parsed from the embedded `data/paper/table6.csv`.
pub fn paper_table6() -> Result<Vec<PaperTable6Row>, RoadError> {
    let err = |line: usize, message: String| RoadError::Profile {
        source_name: "data/paper/table6.csv".into(),
        line,
        message,
    };
    let mut rows = Vec::new();
    for (i, line) in TABLE6_CSV.lines().enumerate() {
        if line.starts_with('#') || line.starts_with("road,") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 8 {
            return Err(err(i + 1, format!("expected 8 columns, found {}", f.len())));
        }
        let num = |s: &str| -> Result<Option<f64>, RoadError> {
            match s {
                "*" => Ok(None),
                _ => s
                    .parse()
                    .map(Some)
                    .map_err(|_| err(i + 1, format!("`{s}` is not a number"))),
            }
        };
        rows.push(PaperTable6Row {
            road: f[0].to_string(),
            speed_kmh: num(f[1])?.ok_or_else(|| err(i + 1, "speed missing".into()))?,
            z: [num(f[2])?, num(f[3])?, num(f[4])?],
            a: [num(f[5])?, num(f[6])?, num(f[7])?],
        });
    }
    Ok(rows)
}

/// Minimum, maximum and RMS (about zero) of road displacement and acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadStats {
    /// Displacement minimum, maximum, RMS [m].
    pub z: [f64; 3],
    /// Acceleration minimum, maximum, RMS [m/s²].
    pub a: [f64; 3],
    /// Number of samples pooled.
    pub samples: usize,
}

/// Statistics of `roads` pooled, each sampled at `t = k dt` for `0 ≤ t < duration` [s].
pub fn road_stats(roads: &[&dyn Road], duration_s: f64, dt_s: f64) -> Result<RoadStats, RoadError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(RoadError::bad_value("dt", dt_s, "a finite number > 0", "s"));
    }
    let n = duration_s / dt_s;
    if !(1.0..=1e9).contains(&n) {
        return Err(RoadError::bad_value(
            "duration",
            duration_s,
            "a number with 1 <= duration/dt <= 1e9",
            "s",
        ));
    }
    let n = n as usize;
    let mut z = [f64::INFINITY, f64::NEG_INFINITY, 0.0];
    let mut a = z;
    for road in roads {
        for k in 0..n {
            let s = road.sample(k as f64 * dt_s);
            for (acc, v) in [(&mut z, s.z), (&mut a, s.az)] {
                acc[0] = acc[0].min(v);
                acc[1] = acc[1].max(v);
                acc[2] += v * v;
            }
        }
    }
    let samples = n * roads.len();
    for acc in [&mut z, &mut a] {
        acc[2] = (acc[2] / samples.max(1) as f64).sqrt();
    }
    Ok(RoadStats { z, a, samples })
}

/// How [`table6_comparison`] samples the roads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table6Options {
    /// Method for the random rows (harmonic, the crate default).
    pub method: IsoMethod,
    /// Seed for the random rows (1).
    pub seed: u64,
    /// Sampled span of the random rows [s] (20).
    pub random_duration_s: f64,
    /// Sampled span of the event rows [s] (2: the event at 0.5 s and the rest after).
    pub event_duration_s: f64,
    /// Sampling step [s] (0.001).
    pub dt_s: f64,
}

impl Default for Table6Options {
    fn default() -> Self {
        Table6Options {
            method: IsoMethod::Harmonic,
            seed: 1,
            random_duration_s: 20.0,
            event_duration_s: 2.0,
            dt_s: 1e-3,
        }
    }
}

/// Our statistics of one Table 6 row beside the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct Table6Row {
    /// The row's roads and speed (random roads with the chosen method and seed).
    pub case: Table6Case,
    /// The paper's printed values.
    pub paper: PaperTable6Row,
    /// Ours, over the roads of the row pooled.
    pub ours: RoadStats,
}

/// Every Table 6 row: our min/max/RMS of road displacement and acceleration beside the paper's.
pub fn table6_comparison(opts: &Table6Options) -> Result<Vec<Table6Row>, RoadError> {
    let paper = paper_table6()?;
    let mut out = Vec::new();
    for (mut case, paper) in table6_cases().into_iter().zip(paper) {
        let mut duration = opts.event_duration_s;
        for spec in &mut case.roads {
            if let RoadKind::Iso8608(r) = &mut spec.kind {
                r.method = opts.method;
                r.seed = opts.seed;
                duration = opts.random_duration_s;
            }
        }
        let built = case
            .roads
            .iter()
            .map(|s| s.build_for(case.speed_mps(), duration))
            .collect::<Result<Vec<_>, _>>()?;
        let refs: Vec<&dyn Road> = built.iter().map(|b| b.as_ref()).collect();
        let ours = road_stats(&refs, duration, opts.dt_s)?;
        out.push(Table6Row { case, paper, ours });
    }
    Ok(out)
}
