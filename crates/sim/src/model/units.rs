//! Values with a unit where a user would type one (`--set pam.bias_pressure=3bar`,
//! `leg.foot.stiffness=26.88kN/m`, `leg.metatarsal.length=280mm`, `--speed 60km/h`),
//! converted to the key's own unit (SI, as every key of the model is), and a note for a bare
//! number that is implausible in the key's unit (`pam.bias_pressure=3` is 3 Pa, not 3 bar).

/// A unit a value may be given in: its name, its quantity, and its size in the quantity's SI
/// unit (the km/h of a speed counts as its own unit: `--speed` is in km/h).
const UNITS: &[(&str, &str, f64)] = &[
    ("Pa", "pressure", 1.0),
    ("kPa", "pressure", 1e3),
    ("MPa", "pressure", 1e6),
    ("mbar", "pressure", 1e2),
    ("bar", "pressure", 1e5),
    ("psi", "pressure", 6_894.757_293_168),
    ("N/m", "stiffness", 1.0),
    ("kN/m", "stiffness", 1e3),
    ("N/mm", "stiffness", 1e3),
    ("kN/mm", "stiffness", 1e6),
    ("N·s/m", "damping", 1.0),
    ("Ns/m", "damping", 1.0),
    ("N*s/m", "damping", 1.0),
    ("kN·s/m", "damping", 1e3),
    ("kNs/m", "damping", 1e3),
    ("N·m/rad", "torsional stiffness", 1.0),
    ("kN·m/rad", "torsional stiffness", 1e3),
    ("N·m·s/rad", "torsional damping", 1.0),
    ("m", "length", 1.0),
    ("cm", "length", 1e-2),
    ("mm", "length", 1e-3),
    ("s", "time", 1.0),
    ("ms", "time", 1e-3),
    ("kg", "mass", 1.0),
    ("g", "mass", 1e-3),
    ("t", "mass", 1e3),
    ("N", "force", 1.0),
    ("kN", "force", 1e3),
    ("Hz", "frequency", 1.0),
    ("kHz", "frequency", 1e3),
    ("deg", "angle", 1.0),
    ("°", "angle", 1.0),
    ("rad", "angle", 180.0 / std::f64::consts::PI),
    ("km/h", "speed", 1.0),
    ("m/s", "speed", 3.6),
    ("m3", "volume", 1.0),
    ("m³", "volume", 1.0),
    ("l", "volume", 1e-3),
    ("cm3", "volume", 1e-6),
    ("cm³", "volume", 1e-6),
    ("l/s", "free-air flow", 1.0),
    ("l/min", "free-air flow", 1.0 / 60.0),
    ("m3/min", "free-air flow", 1e3 / 60.0),
];

fn unit(name: &str) -> Option<(&'static str, f64)> {
    UNITS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, q, f)| (q, f))
}

/// `text` split into a number and a unit suffix (`3bar` → (3, "bar"), `26.88 kN/m`), or
/// `None` when it is not a number followed by a unit.
fn split(text: &str) -> Option<(f64, &str)> {
    let text = text.trim();
    let end = text
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || ((c == '-' || c == '+') && (i == 0 || text[..i].ends_with(['e', 'E'])))
                || ((c == 'e' || c == 'E')
                    && text[i + 1..]
                        .starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+')))
        })
        .map(|(i, _)| i)?;
    let number: f64 = text[..end].parse().ok()?;
    let suffix = text[end..].trim();
    (!suffix.is_empty()).then_some((number, suffix))
}

/// Whether `text` is a number followed by a unit (`3bar`, `26.88 kN/m`).
pub fn has_unit(text: &str) -> bool {
    split(text).is_some()
}

/// `text` with a unit suffix converted to `target` (the key's unit, e.g. `Pa`): `Ok(None)` when
/// `text` has no unit suffix; an error saying why when the unit is unknown or measures another
/// quantity than `target`.
pub fn convert(text: &str, target: &str) -> Result<Option<f64>, String> {
    let Some((number, given)) = split(text) else {
        return Ok(None);
    };
    let known = || {
        UNITS
            .iter()
            .map(|(n, _, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some((quantity, size)) = unit(given) else {
        return Err(format!(
            "`{given}` is not a unit this tool converts (it knows {})",
            known()
        ));
    };
    let Some((want, want_size)) = unit(target) else {
        return Err(format!(
            "the key's unit is [{target}], which takes a plain number, not `{given}`"
        ));
    };
    if quantity != want {
        return Err(format!(
            "`{given}` is a unit of {quantity}, not of {want} [{target}]"
        ));
    }
    // Rounded as result numbers are (12 digits), so that 16.67m/s reads 60.012 km/h.
    Ok(Some(kangaroo_analysis::rounded(number * size / want_size)))
}

/// A note for a plain number that is implausible in its key's unit (`unit`): a gauge pressure
/// below 1 kPa (bar or MPa meant), a stiffness below 100 N/m (kN/m meant); `None` otherwise.
pub fn implausible(key: &str, value: f64, unit: &str) -> Option<String> {
    let hint = match unit {
        "Pa" if value > 0.0 && value < 1e3 => format!(
            "{value} Pa is far below any working pressure (a DMSP-20 works at 0–6 bar): for {value} bar write {value}bar ({} Pa)",
            value * 1e5
        ),
        "N/m" if value > 0.0 && value < 100.0 => {
            format!("{value} N/m is softer than a rubber band: for {value} kN/m write {value}kN/m")
        }
        "kg" if value > 0.0 && value < 1e-2 => {
            format!("{value} kg is less than a gram: for grams write {value}g, or give kilograms")
        }
        _ => return None,
    };
    Some(format!("note: `{key}` = {value} [{unit}]: {hint}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_with_a_unit_are_converted_to_the_keys_unit() {
        assert_eq!(convert("3bar", "Pa").unwrap(), Some(3e5));
        assert_eq!(convert("300kPa", "Pa").unwrap(), Some(3e5));
        assert_eq!(convert("26.88kN/m", "N/m").unwrap(), Some(26_880.0));
        assert_eq!(convert("280 mm", "m").unwrap(), Some(0.28));
        assert_eq!(
            convert("16.6667m/s", "km/h")
                .unwrap()
                .map(|v| (v * 1e3).round()),
            Some(60_000.0)
        );
        assert_eq!(convert("1.5e-3s", "s").unwrap(), Some(1.5e-3));
        assert_eq!(convert("-2e+1deg", "deg").unwrap(), Some(-20.0));
        assert_eq!(convert("300000", "Pa").unwrap(), None);
        assert_eq!(convert("rk4", "-").unwrap(), None);
        assert!(convert("3bar", "N/m").unwrap_err().contains("pressure"));
        assert!(convert("3furlong", "m").unwrap_err().contains("not a unit"));
        assert!(
            implausible("pam.bias_pressure", 3.0, "Pa")
                .unwrap()
                .contains("3bar")
        );
        assert!(implausible("pam.bias_pressure", 3e5, "Pa").is_none());
    }
}
