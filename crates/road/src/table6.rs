//! The paper's Table 6 road inputs, its printed values, and our statistics of the same inputs.
//!
//! The printed values live in `data/paper/table6.csv`, embedded at compile time. They are for
//! comparison only: no road is fitted to them.

use crate::{Band, Bump, IsoClass, RoadError, RoadKind, RoadSpec, Step, iso8608_spec};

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

    /// `true` for the random-road rows.
    pub fn is_random(&self) -> bool {
        self.roads
            .iter()
            .any(|s| matches!(s.kind, RoadKind::Iso8608(_)))
    }
}

/// The rows of Table 6 in the paper's order, with our default roads for each, the random roads
/// in the band reading `band`.
pub fn table6_cases(band: Band) -> Vec<Table6Case> {
    let random = |class| {
        let mut kind = iso8608_spec(class).kind;
        if let RoadKind::Iso8608(r) = &mut kind {
            r.harmonic = band.apply(&r.harmonic);
        }
        kind
    };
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
        case("class C", 60.0, vec![random(IsoClass::C)]),
        case("class D", 60.0, vec![random(IsoClass::D)]),
        case("class D", 90.0, vec![random(IsoClass::D)]),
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
