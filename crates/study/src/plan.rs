//! The run list of a study, from its flags: which roads, modes and parameter sets, in which
//! order, and which of them this shard runs.
//!
//! Runs are numbered `index = (point · count + seed_offset) · modes + mode`: the mode varies
//! fastest, then the road seed, then the grid point. The numbering is the same for every shard
//! and thread count, so it is what orders `runs.csv`.

use crate::error::StudyError;
use crate::shard::Shard;
use kangaroo_road::{RoadKind, RoadSpec};
use kangaroo_sim::{Mode, Model, ModelError, Scenario};
use serde::Serialize;

/// A study's flags as given, before validation.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanArgs {
    /// Random road spec whose seed the study varies (`iso8608:class=D`).
    pub road: String,
    /// Number of roads N (100).
    pub count: u64,
    /// Seed of the first road S; roads use seeds S…S+N−1 (1).
    pub seed_start: u64,
    /// Comma-separated controller modes (`passive,fuzzy,pid`).
    pub modes: String,
    /// Parameter axes, each `dotted.key=v1,v2,...` (none).
    pub grid: Vec<String>,
    /// Vehicle speed [km/h] (60).
    pub speed_kmh: f64,
    /// Simulated time of each run [s] (10).
    pub duration: f64,
    /// `i/n`: run only the runs with `index % n == i` (all runs).
    pub shard: Option<String>,
}

impl Default for PlanArgs {
    fn default() -> Self {
        Self {
            road: "iso8608:class=D".into(),
            count: 100,
            seed_start: 1,
            modes: "passive,fuzzy,pid".into(),
            grid: Vec::new(),
            speed_kmh: 60.0,
            duration: 10.0,
            shard: None,
        }
    }
}

/// One parameter axis of the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridAxis {
    /// Dotted model key, as for `--set`.
    pub key: String,
    /// Values, as written (TOML literals).
    pub values: Vec<String>,
}

/// One combination of grid values and the model it resolves to.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPoint {
    /// One value per axis, in axis order.
    pub values: Vec<String>,
    /// The base model with these values set.
    pub model: Model,
}

/// One run of the study.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSpec {
    /// Position in the unsharded run list.
    pub index: u64,
    /// Grid point index.
    pub point: usize,
    /// Road seed.
    pub seed: u64,
    /// Controller mode.
    pub mode: Mode,
}

/// A validated study.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The road, with the seed replaced run by run.
    pub road: RoadSpec,
    /// Seed of the first road.
    pub seed_start: u64,
    /// Number of roads.
    pub count: u64,
    /// Modes, in the order given.
    pub modes: Vec<Mode>,
    /// Grid axes, in the order given.
    pub grid: Vec<GridAxis>,
    /// Every grid point (one, holding the base model, without a grid).
    pub points: Vec<GridPoint>,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Simulated time of each run [s].
    pub duration: f64,
    /// The shard this process runs, if any.
    pub shard: Option<Shard>,
    base: Model,
}

impl Plan {
    /// Checks that every grid point starts from an exact and stable equilibrium
    /// ([`crate::require_stable_start`]); `allow_unstable` lets such points run anyway. The error
    /// names the grid point at fault.
    pub fn require_stable_starts(&self, allow_unstable: bool) -> Result<(), StudyError> {
        for point in &self.points {
            let at = || {
                let at: Vec<String> = self
                    .grid
                    .iter()
                    .zip(&point.values)
                    .map(|(axis, v)| format!("{}={v}", axis.key))
                    .collect();
                at.join(",")
            };
            crate::start::require_stable_start(&point.model, allow_unstable).map_err(
                |e| match self.grid.is_empty() {
                    true => StudyError::input("--model", "the base model (with any --set)", e),
                    false => StudyError::input("--grid", at(), e),
                },
            )?;
        }
        Ok(())
    }

    /// Validates `args` against the model given by an optional model file `(name, text)` and
    /// `--set` overrides. Every error names the flag and the value at fault.
    pub fn new(
        args: &PlanArgs,
        model_file: Option<(&str, &str)>,
        sets: &[String],
    ) -> Result<Self, StudyError> {
        let base = Model::resolve(model_file, sets).map_err(StudyError::Model)?;
        let road =
            RoadSpec::parse(&args.road).map_err(|e| StudyError::input("--road", &args.road, e))?;
        if !matches!(road.kind, RoadKind::Iso8608(_)) {
            return Err(StudyError::input(
                "--road",
                &args.road,
                "a random road (`iso8608:...`), whose seed the study varies",
            ));
        }
        if args.count == 0 {
            return Err(StudyError::input(
                "--count",
                0,
                "a number of roads, 1 or more",
            ));
        }
        if args.seed_start.checked_add(args.count - 1).is_none() {
            return Err(StudyError::input(
                "--seed-start",
                args.seed_start,
                format!(
                    "a seed such that seed + count − 1 fits in 64 bits (count {})",
                    args.count
                ),
            ));
        }
        let modes = parse_modes(&args.modes)?;
        let grid = parse_grid(&args.grid)?;
        let grid_len = grid
            .iter()
            .try_fold(1u64, |n, a| n.checked_mul(a.values.len() as u64))
            .unwrap_or(u64::MAX);
        crate::study_size::check_runs(
            "--count",
            args.count,
            &[&[
                ("--count", args.count),
                ("modes", modes.len() as u64),
                ("grid points", grid_len),
            ]],
            "give fewer roads, modes or grid values, or split the study into several over \
             --seed-start",
        )?;
        let points = grid_points(&grid, model_file, sets)?;
        for point in points.iter().filter(|p| p.model.vehicle.is_some()) {
            for &m in &modes {
                kangaroo_sim::VehicleMode::for_model(m, &point.model).map_err(|e| match e {
                    ModelError::Invalid {
                        key,
                        value,
                        allowed,
                    } if key == "--mode" => {
                        StudyError::input("--modes", &args.modes, format!("`{value}`: {allowed}"))
                    }
                    e => StudyError::input("--modes", &args.modes, e),
                })?;
            }
        }
        let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
        let plan = Self {
            road,
            seed_start: args.seed_start,
            count: args.count,
            modes,
            grid,
            points,
            speed_kmh: args.speed_kmh,
            duration: args.duration,
            shard,
            base,
        };
        plan.scenario(args.seed_start)
            .validate(plan.base.control.sample_period)
            .map_err(|e| match e {
                ModelError::Invalid {
                    key,
                    value,
                    allowed,
                } => StudyError::input(&key, value, allowed),
                other => StudyError::input("--duration", args.duration, other),
            })?;
        crate::study_size::check_work(plan.total_runs(), &plan.base, plan.duration)?;
        Ok(plan)
    }

    /// Runs in the whole study, over every shard.
    pub fn total_runs(&self) -> u64 {
        self.points.len() as u64 * self.count * self.modes.len() as u64
    }

    /// Runs in this shard.
    pub fn shard_runs(&self) -> u64 {
        let total = self.total_runs();
        match self.shard {
            None => total,
            Some(s) => total / s.count + u64::from(total % s.count > s.index),
        }
    }

    /// The run at `index` of the unsharded list.
    pub fn run(&self, index: u64) -> RunSpec {
        let m = self.modes.len() as u64;
        let mode = self.modes[(index % m) as usize];
        let rest = index / m;
        RunSpec {
            index,
            point: (rest / self.count) as usize,
            seed: self.seed_start + rest % self.count,
            mode,
        }
    }

    /// This shard's runs, in run order.
    pub fn runs(&self) -> impl Iterator<Item = RunSpec> + '_ {
        (0..self.shard_runs()).map(|k| self.shard_run(k))
    }

    /// The `k`-th run of this shard.
    pub fn shard_run(&self, k: u64) -> RunSpec {
        let (first, step) = self.shard.map_or((0, 1), |s| (s.index, s.count));
        self.run(first + k * step)
    }

    /// The scenario of the road with `seed`. The metrics are accumulated at every controller
    /// sample inside the run, so nothing but the first row is recorded.
    pub fn scenario(&self, seed: u64) -> Scenario {
        let mut road = self.road.clone();
        if let RoadKind::Iso8608(iso) = &mut road.kind {
            iso.seed = seed;
        }
        Scenario {
            road,
            speed_kmh: self.speed_kmh,
            duration: self.duration,
            record_every: Scenario::RECORD_START_ONLY,
        }
    }

    /// What identifies the study in `plan.json`: equal for every shard but for `shard`.
    pub fn record(&self) -> serde_json::Value {
        serde_json::json!({
            "road": self.road.to_string(),
            "seed_start": self.seed_start,
            "count": self.count,
            "modes": self.modes.iter().map(|m| m.name()).collect::<Vec<_>>(),
            "grid": self.grid,
            "speed_kmh": self.speed_kmh,
            "duration_s": self.duration,
            "total_runs": self.total_runs(),
            "model": self.base,
            "shard": self.shard.map(|s| serde_json::json!({"index": s.index, "count": s.count})),
        })
    }
}

fn parse_modes(list: &str) -> Result<Vec<Mode>, StudyError> {
    let mut modes = Vec::new();
    for name in list.split(',').map(str::trim) {
        let mode = Mode::parse(name).map_err(|e| {
            let allowed = match e {
                kangaroo_sim::ModelError::Invalid { allowed, .. } => {
                    allowed.trim_start_matches("one of ").to_string()
                }
                other => other.to_string(),
            };
            StudyError::input(
                "--modes",
                list,
                format!("`{name}` is not a mode; use a comma-separated list of {allowed}"),
            )
        })?;
        if modes.contains(&mode) {
            return Err(StudyError::input(
                "--modes",
                list,
                format!("`{name}` is listed twice"),
            ));
        }
        modes.push(mode);
    }
    Ok(modes)
}

fn parse_grid(axes: &[String]) -> Result<Vec<GridAxis>, StudyError> {
    let mut grid: Vec<GridAxis> = Vec::new();
    for axis in axes {
        let bad = |why: &str| StudyError::input("--grid", axis, why);
        let (key, values) = axis
            .split_once('=')
            .ok_or_else(|| bad("expected `dotted.key=v1,v2,...`"))?;
        let key = key.trim();
        let values: Vec<String> = values.split(',').map(|v| v.trim().to_string()).collect();
        if key.is_empty() || values.iter().any(String::is_empty) {
            return Err(bad(
                "expected `dotted.key=v1,v2,...` with no empty key or value",
            ));
        }
        if let Some(v) = values
            .iter()
            .enumerate()
            .find(|(i, v)| values[..*i].contains(v))
            .map(|(_, v)| v)
        {
            return Err(bad(&format!("the value `{v}` is listed twice")));
        }
        if grid.iter().any(|a| a.key == key) {
            return Err(bad("this key already has a --grid axis"));
        }
        grid.push(GridAxis {
            key: key.into(),
            values,
        });
    }
    Ok(grid)
}

/// Every combination of the axes (the last axis varying fastest), each resolved to a model.
fn grid_points(
    grid: &[GridAxis],
    model_file: Option<(&str, &str)>,
    sets: &[String],
) -> Result<Vec<GridPoint>, StudyError> {
    // Resolve each value on its own first, so that an error names the axis at fault.
    for axis in grid {
        crate::param_space::refuse_vehicle_key(
            "--grid",
            &format!("{}={}", axis.key, axis.values.join(",")),
            &axis.key,
            model_file,
            sets,
        )?;
        for v in &axis.values {
            let set = format!("{}={v}", axis.key);
            let refused = |e: kangaroo_sim::ModelError| {
                StudyError::input(
                    "--grid",
                    format!("{}={}", axis.key, axis.values.join(",")),
                    format!("value `{v}`: {e}"),
                )
            };
            let model = Model::resolve(model_file, &[sets, std::slice::from_ref(&set)].concat())
                .map_err(refused)?;
            // The static balance is solved before any run, so that a value the leg (or the
            // half car's legs) cannot carry (e.g. a tyre too soft for the load) is refused
            // here, not as failed runs.
            match model.vehicle {
                Some(_) => kangaroo_sim::build_vehicle(&model).map(|_| ()),
                None => kangaroo_sim::build_leg(&model).map(|_| ()),
            }
            .map_err(refused)?;
        }
    }
    let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
    for axis in grid {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                (0..axis.values.len()).map(move |i| {
                    let mut c = c.clone();
                    c.push(i);
                    c
                })
            })
            .collect();
        if combos.len() > 1_000_000 {
            return Err(StudyError::input(
                "--grid",
                &axis.key,
                "at most 10⁶ grid points",
            ));
        }
    }
    combos
        .into_iter()
        .map(|combo| {
            let mut all = sets.to_vec();
            let mut values = Vec::new();
            for (axis, &i) in grid.iter().zip(&combo) {
                all.push(format!("{}={}", axis.key, axis.values[i]));
                values.push(axis.values[i].clone());
            }
            let model = Model::resolve(model_file, &all)
                .map_err(|e| StudyError::input("--grid", all[sets.len()..].join(" "), e))?;
            Ok(GridPoint { values, model })
        })
        .collect()
}
