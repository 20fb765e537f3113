//! The FMU's variables and their value references, derived from the model alone, so that the
//! model description written by `kangaroo fmu` and the shared library reading
//! `resources/model.toml` agree.
//!
//! Value references of the leg: 0 `time`; 1–3 the road inputs; 4–6 the line-force commands;
//! 7–9 the pressure commands; 100 + column index the channels of `trajectory.csv` (those that
//! are not inputs); 200 + index the bump stops' contact flags; 300 the actuation; 301 the
//! muscles' dynamics (`pam.dynamics`); 1000 + index the numeric model keys, in key order.
//!
//! Of a half car ([`VehicleLayout`]): 0 `time`; 1–6 the front and the rear wheel's road inputs
//! ([`VEHICLE_ROAD_INPUTS`]); 10 + index each actuator's force command; 100 + index the
//! channels of its co-simulation ([`kangaroo_sim::VehicleCoSim::channels`], those that are not
//! inputs); 200 + index the bump stops' contact flags; 1000 + index the numeric model keys.

use kangaroo_actuators::BAR;
use kangaroo_sim::Actuation;
use kangaroo_sim::COLUMNS;
use kangaroo_sim::Model;
use kangaroo_sim::{key_comments, key_unit};

use crate::units::{ascii_unit, channel_unit, parameter_keys};

/// The road inputs: displacement, velocity, acceleration (the `trajectory.csv` names).
pub const ROAD_INPUTS: [&str; 3] = ["road_z_m", "road_vz_mps", "road_acc_mps2"];
/// The line-force commands (foot, calf, thigh) [N].
pub const COMMAND_INPUTS: [&str; 3] = [
    "foot_pam_command_n",
    "calf_pam_command_n",
    "thigh_pam_command_n",
];
/// The pressure commands (foot, calf, thigh) [bar], used with `actuation = pam_pressure`.
pub const PRESSURE_INPUTS: [&str; 3] = [
    "foot_pam_pressure_command_bar",
    "calf_pam_pressure_command_bar",
    "thigh_pam_pressure_command_bar",
];
/// A half car's road inputs: each wheel's displacement, velocity and acceleration, front then
/// rear.
pub const VEHICLE_ROAD_INPUTS: [&str; 6] = [
    "front_road_z_m",
    "front_road_vz_mps",
    "front_road_acc_mps2",
    "rear_road_z_m",
    "rear_road_vz_mps",
    "rear_road_acc_mps2",
];
/// Value reference of a half car's first actuator command.
pub const VEHICLE_COMMAND_VR: u32 = 10;

/// The actuation parameter's name.
pub const ACTUATION: &str = "actuation";
/// The muscle-dynamics parameter's name: the model key it sets.
pub const DYNAMICS: &str = "pam.dynamics";
/// The levels of `pam.dynamics` in the order of their enumeration values (1-based), each with
/// what it makes of the pressure inputs.
pub const DYNAMICS_LEVELS: [(&str, &str); 3] = [
    (
        "ideal",
        "each muscle's pressure is its commanded pressure at once (the paper)",
    ),
    (
        "lag",
        "each muscle's pressure follows its commanded pressure with the first-order lag pam.pressure_time_constant",
    ),
    (
        "valve",
        "each muscle a chamber on its 5/3 valve whose pressure loop has the commanded pressure as set-point, the three fed from one reservoir (pam.valve.*, pam.supply.*)",
    ),
];

/// Value reference of the first channel output.
pub const CHANNEL_VR: u32 = 100;
/// Value reference of the first bump-stop contact flag.
pub const STOP_VR: u32 = 200;
/// Value reference of the actuation parameter.
pub const ACTUATION_VR: u32 = 300;
/// Value reference of the muscle-dynamics parameter.
pub const DYNAMICS_VR: u32 = 301;
/// Value reference of the first model-key parameter.
pub const PARAMETER_VR: u32 = 1000;

/// The variables of `model`: the leg's, or a half car's. A half car that cannot be built is
/// an error naming the key at fault.
pub fn variables(model: &Model) -> Result<Variables, kangaroo_sim::ModelError> {
    if model.vehicle.is_some() {
        return Variables::of_vehicle(model);
    }
    Ok(Variables::of(model, kangaroo_sim::stop_names(model)))
}

/// What a half car's FMU has that the leg's has not: its channels and its actuators.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleLayout {
    /// The co-simulation's channels ([`kangaroo_sim::VehicleCoSim::channels`]).
    pub channels: Vec<String>,
    /// Each actuator's command input name (`front_foot_command_n`, …, `rear_strut_command_n`).
    pub commands: Vec<String>,
}

/// The enumeration value of an actuation in the model description (1-based).
pub fn actuation_value(a: Actuation) -> i64 {
    Actuation::ALL.iter().position(|x| *x == a).unwrap_or(0) as i64 + 1
}

/// The enumeration value of the `pam.dynamics` level `name` (1-based), if it is one of
/// [`DYNAMICS_LEVELS`].
pub fn dynamics_value(name: &str) -> Option<i64> {
    DYNAMICS_LEVELS
        .iter()
        .position(|(n, _)| *n == name)
        .map(|i| i as i64 + 1)
}

/// What a value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// The independent variable.
    Time,
    /// Road input `i` of [`ROAD_INPUTS`].
    Road(usize),
    /// Line-force command `i`.
    Command(usize),
    /// Pressure command `i`.
    Pressure(usize),
    /// Column `i` of `trajectory.csv`.
    Channel(usize),
    /// Contact flag of bump stop `i`.
    StopContact(usize),
    /// The actuation.
    Actuation,
    /// The muscles' dynamics.
    Dynamics,
    /// Model-key parameter `i`.
    Parameter(usize),
}

/// Causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Time.
    Independent,
    /// Set by the host at every communication point.
    Input,
    /// Computed.
    Output,
    /// Set before initialisation ends (variability `fixed`).
    Parameter,
}

/// The type and start value of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A float with an optional start value.
    Float64(Option<f64>),
    /// A Boolean output.
    Boolean,
    /// The actuation enumeration, with its start.
    Actuation(Actuation),
    /// The `pam.dynamics` enumeration, with its start (a level of [`DYNAMICS_LEVELS`]).
    Dynamics(&'static str),
}

/// One variable of the model description.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name (the `trajectory.csv` column, or the dotted model key).
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Type and start.
    pub kind: Kind,
    /// Unit, ASCII (`m/s2`, `N.s/m`).
    pub unit: Option<String>,
    /// Description.
    pub description: String,
}

/// The FMU's variables for one model.
#[derive(Debug, Clone)]
pub struct Variables {
    /// Every variable, in value-reference order.
    pub list: Vec<Variable>,
    /// The model keys that are parameters, with the model's values.
    pub parameters: Vec<(String, f64)>,
    /// The bump stops' names.
    pub stops: Vec<String>,
    /// A half car's channels and actuators; `None` for the leg.
    pub vehicle: Option<VehicleLayout>,
}

/// What a half car's output channel `name` is (`trajectory.csv` of `kangaroo --vehicle
/// half-car simulate`, [`kangaroo_sim::VEHICLE_COLUMNS`]).
fn vehicle_channel_description(name: &str, seat: kangaroo_sim::Seat) -> String {
    let at = format!(
        "the seat {} m forward of the CG and {} m above it",
        seat.x_m, seat.z_m
    );
    let axle = |n: &str| n.split_once('_').map_or("", |(a, _)| a).to_string();
    match name {
        "body_z_m" => "the body's heave at the CG from its static balance, up positive".into(),
        "pitch_deg" => "the body's pitch from its static balance, nose up positive".into(),
        "body_acc_mps2" => "the body's vertical acceleration at the CG".into(),
        "seat_acc_x_mps2" => format!("the seat's fore-aft acceleration, forward positive ({at})"),
        "seat_acc_z_mps2" => format!("the seat's vertical acceleration ({at})"),
        "pitch_acc_radps2" => "the body's pitch acceleration, nose up positive".into(),
        n if n.ends_with("_tyre_force_n") => format!(
            "the {} tyre's force on the road, its static load included (0 when the wheel is off the road)",
            axle(n)
        ),
        n if n.ends_with("_deflection_m") => format!(
            "the {} suspension's deflection from its static balance: the body's drop towards the wheel at that axle, compression positive",
            axle(n)
        ),
        n if n.ends_with("_force_n") => format!(
            "the force the actuator of {} delivers, a tension (positive pulls the line's ends together)",
            n.trim_end_matches("_force_n")
        ),
        n => format!("half-car channel {n}"),
    }
}

/// Whether a half car's channel `name` is time or an input (the road heights).
fn is_vehicle_input(name: &str) -> bool {
    name == "t_s" || VEHICLE_ROAD_INPUTS.contains(&name)
}

/// Whether column `name` is an output (not time and not an input).
fn is_output(name: &str) -> bool {
    name != "t_s" && !ROAD_INPUTS.contains(&name) && !COMMAND_INPUTS.contains(&name)
}

/// A variable.
fn var(
    name: &str,
    vr: u32,
    causality: Causality,
    kind: Kind,
    unit: Option<&str>,
    description: String,
) -> Variable {
    Variable {
        name: name.to_string(),
        vr,
        causality,
        kind,
        unit: unit.map(str::to_string),
        description,
    }
}

/// Time and the inputs: the road, the line commands and the pressure commands.
fn inputs(model: &Model) -> Vec<Variable> {
    let mut list = vec![time_variable()];
    let road_what = ["displacement", "velocity", "acceleration"];
    for (i, name) in ROAD_INPUTS.iter().enumerate() {
        list.push(var(
            name,
            1 + i as u32,
            Causality::Input,
            Kind::Float64(Some(0.0)),
            channel_unit(name),
            format!(
                "road {} under the tyre at the communication point (extrapolated over the step with the other two)",
                road_what[i]
            ),
        ));
    }
    let lines = ["foot", "calf", "thigh"];
    for (i, name) in COMMAND_INPUTS.iter().enumerate() {
        list.push(var(
            name,
            4 + i as u32,
            Causality::Input,
            Kind::Float64(Some(0.0)),
            Some("N"),
            format!(
                "{} line command, held over the step (actuation line_force or pam_force)",
                lines[i]
            ),
        ));
    }
    let bias_bar = model.pam.bias_pressure / BAR;
    for (i, name) in PRESSURE_INPUTS.iter().enumerate() {
        list.push(var(
            name,
            7 + i as u32,
            Causality::Input,
            Kind::Float64(Some(bias_bar)),
            Some("bar"),
            format!(
                "{} muscle commanded gauge pressure (under pam.dynamics = valve the set-point of its pressure loop), held over the step (actuation pam_pressure)",
                lines[i]
            ),
        ));
    }
    list
}

/// The outputs: the channels of `trajectory.csv` that are not inputs, and the bump stops'
/// contact flags.
fn outputs(stops: &[String], list: &mut Vec<Variable>) {
    for (c, name) in COLUMNS.iter().enumerate() {
        if is_output(name) {
            list.push(var(
                name,
                CHANNEL_VR + c as u32,
                Causality::Output,
                Kind::Float64(None),
                channel_unit(name),
                output_description(name),
            ));
        }
    }
    stop_outputs(stops, list);
}

/// Each bump stop's contact flag of `stops`, an output.
fn stop_outputs(stops: &[String], list: &mut Vec<Variable>) {
    for (i, s) in stops.iter().enumerate() {
        list.push(var(
            &format!("{s}_stop_contact"),
            STOP_VR + i as u32,
            Causality::Output,
            Kind::Boolean,
            None,
            format!("bump stop {s} in contact"),
        ));
    }
}

/// The independent variable.
fn time_variable() -> Variable {
    var(
        "time",
        0,
        Causality::Independent,
        Kind::Float64(None),
        Some("s"),
        "simulated time".into(),
    )
}

/// The description of the output channel `name`: what the pressures are, or the channel's name.
fn output_description(name: &str) -> String {
    if name == "supply_pressure_bar" {
        return "supply gauge pressure: under pam.dynamics = valve the reservoir's (it sags when the muscles draw more air than the compressor delivers), pam.supply.pressure otherwise, 0 without muscles (actuation line_force)".into();
    }
    match name.strip_suffix("_pam_pressure_bar") {
        Some(line) => format!(
            "{line} muscle actual gauge pressure: the commanded one under pam.dynamics = ideal, the lagged one under lag, the chamber's under valve (trajectory.csv channel {name})"
        ),
        None => format!("trajectory.csv channel {name}"),
    }
}

/// The parameters: the actuation, the muscles' dynamics (`model`'s as start), and the model
/// keys `parameters` with their descriptions and units from the model's key comments.
fn model_parameters(model: &Model, parameters: &[(String, f64)], list: &mut Vec<Variable>) {
    list.push(var(
        ACTUATION,
        ACTUATION_VR,
        Causality::Parameter,
        Kind::Actuation(Actuation::PamForce),
        None,
        "what the command inputs drive".into(),
    ));
    list.push(var(
        DYNAMICS,
        DYNAMICS_VR,
        Causality::Parameter,
        Kind::Dynamics(model.pam.dynamics.name()),
        None,
        "how the muscles' pressures follow their commanded pressures".into(),
    ));
    model_key_parameters(parameters, list);
}

/// The model keys `parameters` as parameters, with their descriptions and units from the
/// model's key comments.
fn model_key_parameters(parameters: &[(String, f64)], list: &mut Vec<Variable>) {
    let comments = key_comments();
    for (i, (key, value)) in parameters.iter().enumerate() {
        // The rear corner's keys are commented once, at the front's; a corner's own leg's
        // keys at `[leg]`'s.
        let corner_leg = kangaroo_sim::corner_leg_key(key);
        let commented = corner_leg
            .as_ref()
            .map(|(_, k)| k.clone())
            .unwrap_or_else(|| key.replacen("vehicle.rear.", "vehicle.front.", 1));
        let section = commented.rsplit_once('.').map_or("", |(s, _)| s);
        let own = comments
            .get(key.as_str())
            .or_else(|| comments.get(&commented));
        let description = [comments.get(section), own]
            .into_iter()
            .flatten()
            .cloned()
            .collect::<Vec<_>>()
            .join("; ");
        list.push(Variable {
            name: key.clone(),
            vr: PARAMETER_VR + i as u32,
            causality: Causality::Parameter,
            kind: Kind::Float64(Some(*value)),
            unit: key_unit(&comments, &commented).and_then(|u| ascii_unit(&u)),
            description: match (&corner_leg, description.is_empty()) {
                (Some((axle, k)), _) => format!(
                    "the {axle} corner's own {k}, over [leg]'s{}{description}",
                    if description.is_empty() { "" } else { ": " }
                ),
                (None, true) => format!("model key {key}"),
                (None, false) => description,
            },
        });
    }
}

impl Variables {
    /// The variables of `model`, whose leg has the bump stops `stops`.
    pub fn of(model: &Model, stops: Vec<String>) -> Self {
        let mut list = inputs(model);
        outputs(&stops, &mut list);
        let parameters = parameter_keys(model);
        model_parameters(model, &parameters, &mut list);
        Self {
            list,
            parameters,
            stops,
            vehicle: None,
        }
    }

    /// The variables of the half car of `model`: the roads under both wheels and the
    /// actuators' force commands in, its co-simulation's channels and stop contacts out, the
    /// numeric model keys as parameters.
    pub fn of_vehicle(model: &Model) -> Result<Self, kangaroo_sim::ModelError> {
        let sim = kangaroo_sim::VehicleCoSim::new(model, 0.0)?;
        let seat = kangaroo_sim::Seat::on(model, None, None)?;
        let channels = sim.channels().to_vec();
        let stops: Vec<String> = sim.stop_names().map(str::to_string).collect();
        let mut list = vec![time_variable()];
        let what = ["displacement", "velocity", "acceleration"];
        for (i, name) in VEHICLE_ROAD_INPUTS.iter().enumerate() {
            let wheel = if i < 3 { "front" } else { "rear" };
            list.push(var(
                name,
                1 + i as u32,
                Causality::Input,
                Kind::Float64(Some(0.0)),
                channel_unit(name),
                format!(
                    "road {} under the {wheel} tyre at the communication point (extrapolated over the step with the wheel's other two)",
                    what[i % 3]
                ),
            ));
        }
        let forces = &channels[kangaroo_sim::VEHICLE_COLUMNS.len()..];
        let commands: Vec<String> = forces
            .iter()
            .map(|f| f.replace("_force_n", "_command_n"))
            .collect();
        let follows = match model.pam.dynamics.name() {
            "ideal" => "at once (pam.dynamics = ideal)".to_string(),
            _ => format!(
                "through the lag pam.pressure_time_constant ({} s at export)",
                model.pam.pressure_time_constant
            ),
        };
        for (i, (name, force)) in commands.iter().zip(forces).enumerate() {
            let [lo, hi] = sim.command_range()[i];
            let range = match lo.is_finite() && hi.is_finite() {
                true => format!(
                    "clipped to [{lo:.0}, {hi:.0}] N, the corner's muscle's range at rest with the parameters at export"
                ),
                false => "unlimited (a strut)".to_string(),
            };
            list.push(var(
                name,
                VEHICLE_COMMAND_VR + i as u32,
                Causality::Input,
                Kind::Float64(Some(0.0)),
                Some("N"),
                format!(
                    "force command of the actuator on that line, a tension (positive pulls the line's ends together; on a strut, body and wheel), held over the step; the delivered force {force} follows it {follows}, {range}"
                ),
            ));
        }
        for (c, name) in channels.iter().enumerate() {
            if !is_vehicle_input(name) {
                list.push(var(
                    name,
                    CHANNEL_VR + c as u32,
                    Causality::Output,
                    Kind::Float64(None),
                    channel_unit(name),
                    vehicle_channel_description(name, seat),
                ));
            }
        }
        stop_outputs(&stops, &mut list);
        // The keys a half car ignores are no parameters of it: each takes its default only.
        let ignored = model.ignored_keys();
        let parameters: Vec<(String, f64)> = parameter_keys(model)
            .into_iter()
            .filter(|(k, _)| {
                !ignored.iter().any(|i| {
                    k == i
                        || k.strip_prefix(i.as_str())
                            .is_some_and(|r| r.starts_with('.'))
                })
            })
            .collect();
        model_key_parameters(&parameters, &mut list);
        Ok(Self {
            list,
            parameters,
            stops,
            vehicle: Some(VehicleLayout { channels, commands }),
        })
    }

    /// What value reference `vr` stands for.
    pub fn slot(&self, vr: u32) -> Option<Slot> {
        let i = |base: u32| (vr - base) as usize;
        if let Some(v) = &self.vehicle {
            let (channels, commands) = (v.channels.len() as u32, v.commands.len() as u32);
            return match vr {
                0 => Some(Slot::Time),
                1..=6 => Some(Slot::Road(i(1))),
                VEHICLE_COMMAND_VR.. if vr < VEHICLE_COMMAND_VR + commands => {
                    Some(Slot::Command(i(VEHICLE_COMMAND_VR)))
                }
                CHANNEL_VR.. if vr < CHANNEL_VR + channels => {
                    let c = i(CHANNEL_VR);
                    (!is_vehicle_input(&v.channels[c])).then_some(Slot::Channel(c))
                }
                STOP_VR.. if vr < STOP_VR + self.stops.len() as u32 => {
                    Some(Slot::StopContact(i(STOP_VR)))
                }
                PARAMETER_VR.. if vr < PARAMETER_VR + self.parameters.len() as u32 => {
                    Some(Slot::Parameter(i(PARAMETER_VR)))
                }
                _ => None,
            };
        }
        match vr {
            0 => Some(Slot::Time),
            1..=3 => Some(Slot::Road(i(1))),
            4..=6 => Some(Slot::Command(i(4))),
            7..=9 => Some(Slot::Pressure(i(7))),
            CHANNEL_VR.. if vr < CHANNEL_VR + COLUMNS.len() as u32 => {
                is_output(COLUMNS[i(CHANNEL_VR)]).then_some(Slot::Channel(i(CHANNEL_VR)))
            }
            STOP_VR.. if vr < STOP_VR + self.stops.len() as u32 => {
                Some(Slot::StopContact(i(STOP_VR)))
            }
            ACTUATION_VR => Some(Slot::Actuation),
            DYNAMICS_VR => Some(Slot::Dynamics),
            PARAMETER_VR.. if vr < PARAMETER_VR + self.parameters.len() as u32 => {
                Some(Slot::Parameter(i(PARAMETER_VR)))
            }
            _ => None,
        }
    }

    /// The name of the variable with value reference `vr`, or `vr` itself.
    pub fn name(&self, vr: u32) -> String {
        self.list
            .iter()
            .find(|v| v.vr == vr)
            .map_or_else(|| format!("value reference {vr}"), |v| v.name.clone())
    }
}
