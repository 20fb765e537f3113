//! Options for every subcommand (`--model`, `--set`, on either side of the subcommand) and the
//! model they resolve to.

use crate::failure::Failure;
use anyhow::Context;
use clap::Args;
use kangaroo_sim::Model;
use std::path::PathBuf;

/// Options for every subcommand.
#[derive(Debug, Args)]
pub struct Global {
    /// Model file (TOML); keys it leaves out keep the paper's values.
    #[arg(long, global = true, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Override one model parameter, e.g. `--set leg.tyre.stiffness=250000` (repeatable).
    #[arg(long = "set", global = true, value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// The vehicle the legs are corners of: `half-car` is the embedded half vehicle (two legs
    /// under a pitching body; `simulate`, `response`, `modes`, `ensemble`, `tune`,
    /// `sensitivity`, `fmu` and `model` take it, `kangaroo vehicle-study` runs it whether given or
    /// not). Without it, the quarter leg, unless the
    /// model file has a [vehicle] section or a --set names a vehicle key.
    #[arg(long, global = true, value_enum, value_name = "VEHICLE")]
    pub vehicle: Option<Vehicle>,
}

/// A vehicle of `--vehicle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Vehicle {
    /// Two kangaroo legs under a body with heave and pitch (`crates/sim/models/half-car.toml`, shown by `kangaroo --vehicle half-car model`).
    HalfCar,
}

impl Global {
    /// The global options as the command line gives them, in order, on either side of the
    /// subcommand: clap hands an option marked `global` that is given both before and after
    /// the subcommand only the values after it (clap-rs/clap#1570), which would drop
    /// `kangaroo --set a=1 simulate --set b=2`'s first override without a word. `args` is the
    /// whole command line, program name first; `parsed` what clap made of it. A `--model`
    /// given twice, one on each side, is an error, as it is on one side.
    pub fn from_command_line(
        args: impl IntoIterator<Item = std::ffi::OsString>,
        parsed: Global,
    ) -> Result<Global, String> {
        let mut sets = Vec::new();
        let mut models = Vec::new();
        let mut args = args
            .into_iter()
            .skip(1)
            .map(|a| a.to_string_lossy().into_owned());
        while let Some(a) = args.next() {
            let (flag, inline) = match a.split_once('=') {
                Some((f, v)) => (f.to_string(), Some(v.to_string())),
                None => (a.clone(), None),
            };
            let into = match flag.as_str() {
                "--" => break,
                "--set" => &mut sets,
                "--model" => &mut models,
                _ => continue,
            };
            if let Some(v) = inline.or_else(|| args.next()) {
                into.push(v);
            }
        }
        if models.len() > 1 {
            return Err(format!(
                "--model is given {} times ({}): give one model file, and --set for the keys \
                 to change on top of it",
                models.len(),
                models.join(", ")
            ));
        }
        // What clap parsed stands unless the command line holds more of it (the values of
        // both sides of the subcommand).
        Ok(Global {
            vehicle: parsed.vehicle,
            model: parsed.model.or_else(|| models.pop().map(PathBuf::from)),
            sets: if sets.len() > parsed.sets.len() {
                sets
            } else {
                parsed.sets
            },
        })
    }
}

/// The model file named by `--model`, as `(name, text)`, if any; with `--vehicle half-car`,
/// the file as the half car ([`kangaroo_sim::half_car_file`]: an empty `[vehicle]` section
/// added), so that the batch commands, which resolve each of their models from the file and
/// the overrides, each resolve the half car.
pub fn model_file(g: &Global) -> Result<Option<(String, String)>, Failure> {
    let file = match &g.model {
        None => None,
        Some(p) => {
            let text = kangaroo_sim::read_text(p)
                .with_context(|| format!("reading model file {}", p.display()))?;
            Some((p.display().to_string(), text))
        }
    };
    Ok(match g.vehicle {
        None => file,
        Some(Vehicle::HalfCar) => Some(kangaroo_sim::half_car_file(
            file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
        )),
    })
}

/// Resolves the model from the global options.
pub fn resolve(g: &Global) -> Result<Model, Failure> {
    resolve_vehicle(g, false)
}

/// Resolves the model from the global options, over the embedded half car when
/// `half_car` is set or `--vehicle half-car` is given.
pub fn resolve_vehicle(g: &Global, half_car: bool) -> Result<Model, Failure> {
    let file = model_file(g)?;
    let model = Model::resolve_vehicle(
        file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
        &g.sets,
        half_car || g.vehicle.is_some(),
    )?;
    for note in kangaroo_sim::set_notes(&g.sets) {
        eprintln!("{note}");
    }
    Ok(model)
}
