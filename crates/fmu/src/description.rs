//! `modelDescription.xml` for FMI 3.0 and FMI 2.0 co-simulation, from the model alone.

use crate::model_file::MODEL_FILE;
use crate::token::instantiation_token;
use crate::variables::{
    Causality, DYNAMICS_LEVELS, Kind, Variable, Variables, actuation_value, dynamics_value,
    variables,
};
use kangaroo_sim::Actuation;
use kangaroo_sim::{Model, ModelError};
use std::fmt::Write;

/// The model identifier: the shared library's name (`kangaroo_fmu.so`).
pub const MODEL_IDENTIFIER: &str = "kangaroo_fmu";

/// The FMI version of an export.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 3.0.
    V3,
    /// FMI 2.0.
    V2,
}

impl FmiVersion {
    /// The folder of the Linux x86-64 binary inside the FMU.
    pub fn binary_dir(self) -> &'static str {
        match self {
            FmiVersion::V3 => "binaries/x86_64-linux",
            FmiVersion::V2 => "binaries/linux64",
        }
    }
}

/// Units as SI base-unit exponents `(name, [kg, m, s, rad], factor)`; other units are written
/// without a base unit.
const BASE_UNITS: &[(&str, [i32; 4], f64)] = &[
    ("s", [0, 0, 1, 0], 1.0),
    ("m", [0, 1, 0, 0], 1.0),
    ("m/s", [0, 1, -1, 0], 1.0),
    ("m/s2", [0, 1, -2, 0], 1.0),
    ("deg", [0, 0, 0, 1], std::f64::consts::PI / 180.0),
    ("rad/s2", [0, 0, -2, 1], 1.0),
    ("bar", [1, -1, -2, 0], 1.0e5),
    ("Pa", [1, -1, -2, 0], 1.0),
    ("%", [0, 0, 0, 0], 0.01),
    ("N", [1, 1, -2, 0], 1.0),
    ("J", [1, 2, -2, 0], 1.0),
    ("kg", [1, 0, 0, 0], 1.0),
    ("kg.m2", [1, 2, 0, 0], 1.0),
    ("N/m", [1, 0, -2, 0], 1.0),
    ("N.s/m", [1, 0, -1, 0], 1.0),
    ("N.m/rad", [1, 2, -2, -1], 1.0),
    ("N.m.s/rad", [1, 2, -1, -1], 1.0),
];

/// XML-escaped `s`.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A float as XML: Rust's shortest round-trip form.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn unit_definitions(vars: &Variables) -> String {
    let mut units: Vec<&str> = vars.list.iter().filter_map(|v| v.unit.as_deref()).collect();
    units.sort_unstable();
    units.dedup();
    let mut out = String::from("  <UnitDefinitions>\n");
    for u in units {
        match BASE_UNITS.iter().find(|(n, _, _)| *n == u) {
            Some((_, e, factor)) => {
                let mut attrs = String::new();
                for (name, x) in ["kg", "m", "s", "rad"].iter().zip(e) {
                    if *x != 0 {
                        let _ = write!(attrs, " {name}=\"{x}\"");
                    }
                }
                if *factor != 1.0 {
                    let _ = write!(attrs, " factor=\"{}\"", num(*factor));
                }
                let _ = writeln!(
                    out,
                    "    <Unit name=\"{}\"><BaseUnit{attrs}/></Unit>",
                    esc(u)
                );
            }
            None => {
                let _ = writeln!(out, "    <Unit name=\"{}\"/>", esc(u));
            }
        }
    }
    out.push_str("  </UnitDefinitions>\n");
    out
}

fn causality(v: &Variable) -> (&'static str, &'static str) {
    match (v.causality, v.kind) {
        (Causality::Independent, _) => ("independent", "continuous"),
        (Causality::Input, _) => ("input", "continuous"),
        (Causality::Output, Kind::Boolean) => ("output", "discrete"),
        (Causality::Output, _) => ("output", "continuous"),
        (Causality::Parameter, _) => ("parameter", "fixed"),
    }
}

/// The common attributes of a variable: name, value reference, causality, variability,
/// description.
fn common(v: &Variable) -> String {
    let (c, var) = causality(v);
    format!(
        "name=\"{}\" valueReference=\"{}\" causality=\"{c}\" variability=\"{var}\" description=\"{}\"",
        esc(&v.name),
        v.vr,
        esc(&v.description)
    )
}

fn unit_attr(v: &Variable) -> String {
    v.unit
        .as_deref()
        .map(|u| format!(" unit=\"{}\"", esc(u)))
        .unwrap_or_default()
}

fn start_attr(kind: Kind) -> String {
    match kind {
        Kind::Float64(Some(x)) => format!(" start=\"{}\"", num(x)),
        Kind::Actuation(a) => format!(" start=\"{}\"", actuation_value(a)),
        Kind::Dynamics(level) => format!(" start=\"{}\"", dynamics_value(level).unwrap_or(0)),
        _ => String::new(),
    }
}

fn header(version: &str, token_attr: &str, token: &str, vehicle: bool) -> String {
    let (name, description) = match vehicle {
        false => (
            "kangaroo_leg",
            "The PAM bionic kangaroo-leg suspension (quarter vehicle): road and line commands in, trajectory.csv channels out",
        ),
        true => (
            "kangaroo_half_car",
            "A half vehicle (body heave and pitch) on a front and a rear suspension, kangaroo legs or struts: both wheels' roads and the actuators' force commands in, the half car's trajectory.csv channels out",
        ),
    };
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"{version}\" modelName=\"{name}\" {token_attr}=\"{token}\" description=\"{description}\" generationTool=\"kangaroo {}\" variableNamingConvention=\"structured\">\n",
        env!("CARGO_PKG_VERSION")
    )
}

/// The items of an enumeration type: `(name, value, description)` each.
fn items(item: &str, list: impl Iterator<Item = (&'static str, i64, &'static str)>) -> String {
    list.map(|(name, value, description)| {
        format!(
            "      <{item} name=\"{name}\" value=\"{value}\" description=\"{}\"/>\n",
            esc(description)
        )
    })
    .collect()
}

fn actuation_items(item: &str) -> String {
    items(
        item,
        Actuation::ALL
            .iter()
            .map(|a| (a.name(), actuation_value(*a), a.description())),
    )
}

fn dynamics_items(item: &str) -> String {
    items(
        item,
        DYNAMICS_LEVELS
            .iter()
            .zip(1..)
            .map(|((name, description), value)| (*name, value, *description)),
    )
}

fn experiment(model: &Model) -> String {
    format!(
        "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"failed calls, naming the variable\"/>\n  </LogCategories>\n  <DefaultExperiment startTime=\"0.0\" stopTime=\"5.0\" stepSize=\"{}\"/>\n",
        num(model.control.sample_period)
    )
}

/// The `modelDescription.xml` of the FMU whose `resources/model.toml` is `model_text`.
pub fn model_description(version: FmiVersion, model_text: &str) -> Result<String, ModelError> {
    let model = Model::resolve(Some((MODEL_FILE, model_text)), &[])?;
    let vars = variables(&model)?;
    let token = instantiation_token(model_text);
    // The actuation and the muscle dynamics are the leg's: a half car has neither variable.
    let enumerations = vars.vehicle.is_none();
    let outputs: Vec<&Variable> = vars
        .list
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let mut x = String::new();
    match version {
        FmiVersion::V3 => {
            x += &header("3.0", "instantiationToken", &token, !enumerations);
            let _ = writeln!(
                x,
                "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" hasEventMode=\"false\"/>"
            );
            x += &unit_definitions(&vars);
            if enumerations {
                x += "  <TypeDefinitions>\n    <EnumerationType name=\"Actuation\">\n";
                x += &actuation_items("Item");
                x += "    </EnumerationType>\n    <EnumerationType name=\"PamDynamics\">\n";
                x += &dynamics_items("Item");
                x += "    </EnumerationType>\n  </TypeDefinitions>\n";
            }
            x += &experiment(&model);
            x += "  <ModelVariables>\n";
            for v in &vars.list {
                let (tag, extra) = match v.kind {
                    Kind::Float64(_) => ("Float64", unit_attr(v)),
                    Kind::Boolean => ("Boolean", String::new()),
                    Kind::Actuation(_) => ("Enumeration", " declaredType=\"Actuation\"".into()),
                    Kind::Dynamics(_) => ("Enumeration", " declaredType=\"PamDynamics\"".into()),
                };
                let _ = writeln!(x, "    <{tag} {}{extra}{}/>", common(v), start_attr(v.kind));
            }
            x += "  </ModelVariables>\n  <ModelStructure>\n";
            for v in &outputs {
                let _ = writeln!(x, "    <Output valueReference=\"{}\"/>", v.vr);
            }
            for v in &outputs {
                let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", v.vr);
            }
        }
        FmiVersion::V2 => {
            x += &header("2.0", "guid", &token, !enumerations);
            let _ = writeln!(
                x,
                "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"/>"
            );
            x += &unit_definitions(&vars);
            if enumerations {
                x += "  <TypeDefinitions>\n    <SimpleType name=\"Actuation\">\n     <Enumeration>\n";
                x += &actuation_items("Item");
                x += "     </Enumeration>\n    </SimpleType>\n    <SimpleType name=\"PamDynamics\">\n     <Enumeration>\n";
                x += &dynamics_items("Item");
                x += "     </Enumeration>\n    </SimpleType>\n  </TypeDefinitions>\n";
            }
            x += &experiment(&model);
            x += "  <ModelVariables>\n";
            for v in &vars.list {
                let initial = if v.causality == Causality::Parameter {
                    " initial=\"exact\""
                } else {
                    ""
                };
                let inner = match v.kind {
                    Kind::Float64(_) => format!("<Real{}{}/>", unit_attr(v), start_attr(v.kind)),
                    Kind::Boolean => "<Boolean/>".into(),
                    Kind::Actuation(_) => format!(
                        "<Enumeration declaredType=\"Actuation\"{}/>",
                        start_attr(v.kind)
                    ),
                    Kind::Dynamics(_) => format!(
                        "<Enumeration declaredType=\"PamDynamics\"{}/>",
                        start_attr(v.kind)
                    ),
                };
                let _ = writeln!(
                    x,
                    "    <ScalarVariable {}{initial}>{inner}</ScalarVariable>",
                    common(v)
                );
            }
            x += "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
            let index = |v: &Variable| 1 + vars.list.iter().position(|w| w.vr == v.vr).unwrap_or(0);
            for v in &outputs {
                let _ = writeln!(x, "      <Unknown index=\"{}\"/>", index(v));
            }
            x += "    </Outputs>\n    <InitialUnknowns>\n";
            for v in &outputs {
                let _ = writeln!(x, "      <Unknown index=\"{}\"/>", index(v));
            }
            x += "    </InitialUnknowns>\n";
        }
    }
    x += "  </ModelStructure>\n</fmiModelDescription>\n";
    Ok(x)
}
