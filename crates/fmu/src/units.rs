//! Units of the FMU's variables, and which model keys are its parameters.

use kangaroo_sim::Model;

/// The model sections whose numbers are parameters (the others configure the built-in
/// controllers, which the host replaces); a half car's `vehicle` too.
pub const PARAMETER_SECTIONS: [&str; 4] = ["leg", "pam", "solver", "vehicle"];

/// The unit of a channel, from its name's suffix.
pub fn channel_unit(name: &str) -> Option<&'static str> {
    let suffixes = [
        ("_radps2", "rad/s2"),
        ("_mps2", "m/s2"),
        ("_mps", "m/s"),
        ("_deg", "deg"),
        ("_bar", "bar"),
        ("_pct", "%"),
        ("_m", "m"),
        ("_n", "N"),
        ("_j", "J"),
        ("_s", "s"),
    ];
    suffixes
        .iter()
        .find(|(s, _)| name.ends_with(s))
        .map(|(_, u)| *u)
}

/// `unit` in ASCII (`·` → `.`, `²` → `2`, `³` → `3`); `None` for a pure number (`-`).
pub fn ascii_unit(unit: &str) -> Option<String> {
    let u = unit
        .replace('·', ".")
        .replace('²', "2")
        .replace('³', "3")
        .replace(' ', "");
    (u != "-" && !u.is_empty()).then_some(u)
}

/// The numeric keys of `model` under [`PARAMETER_SECTIONS`], with their values, in key order.
pub fn parameter_keys(model: &Model) -> Vec<(String, f64)> {
    fn walk(prefix: &str, v: &toml::Value, out: &mut Vec<(String, f64)>) {
        match v {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    walk(&format!("{prefix}.{k}"), v, out);
                }
            }
            toml::Value::Float(x) => out.push((prefix.to_string(), *x)),
            _ => {}
        }
    }
    let value = toml::Value::try_from(model).unwrap_or(toml::Value::Table(Default::default()));
    let mut out = Vec::new();
    for section in PARAMETER_SECTIONS {
        if let Some(v) = value.get(section) {
            walk(section, v, &mut out);
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}
