//! The columns of a measured-profile CSV: which one is the distance, which the elevation, and
//! in what unit, read from the header.
//!
//! A header names each column `quantity_unit` (or `quantity [unit]`): distance as `x`, `distance` or `s` in `m`, `cm`,
//! `mm` or `km`; elevation as `z`, `elevation`, `height` or `h` in `m`, `cm`, `mm` or `um`.
//! The other columns of `kangaroo road`'s own output (`t_s`, `vz_mps`, `az_mps2`) are skipped,
//! so its files read back as they are. Any other column, a known quantity in an unknown unit, or
//! a name without a unit, is an error: a unit guessed wrong would scale the road silently.
//! A file without a header has two columns, distance and elevation, in metres.

/// Names of distance columns (before the unit suffix).
const DISTANCE: &[&str] = &["x", "distance", "s"];
/// Names of elevation columns (before the unit suffix).
const ELEVATION: &[&str] = &["z", "elevation", "height", "h"];
/// Distance units and their size in metres.
const DISTANCE_UNITS: &[(&str, f64)] = &[("m", 1.0), ("cm", 0.01), ("mm", 1e-3), ("km", 1e3)];
/// Elevation units and their size in metres.
const ELEVATION_UNITS: &[(&str, f64)] = &[("m", 1.0), ("cm", 0.01), ("mm", 1e-3), ("um", 1e-6)];
/// Columns of `kangaroo road`'s output that a profile does not need.
const SKIPPED: &[&str] = &["t_s", "vz_mps", "az_mps2"];

/// Where the distance and elevation are, and their scale to metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Columns {
    /// Index of the distance column.
    pub distance: usize,
    /// Metres per unit of the distance column.
    pub distance_scale: f64,
    /// Index of the elevation column.
    pub elevation: usize,
    /// Metres per unit of the elevation column.
    pub elevation_scale: f64,
    /// Number of columns a data line has.
    pub count: usize,
}

impl Columns {
    /// Two columns, distance and elevation, in metres (a file without a header).
    pub(crate) const PLAIN: Columns = Columns {
        distance: 0,
        distance_scale: 1.0,
        elevation: 1,
        elevation_scale: 1.0,
        count: 2,
    };

    /// Reads the header fields; the error says what is wrong and what is accepted.
    pub(crate) fn from_header(fields: &[&str]) -> Result<Self, String> {
        let mut distance = None;
        let mut elevation = None;
        for (i, raw) in fields.iter().enumerate() {
            let name = raw.trim().trim_matches('"').to_ascii_lowercase();
            if SKIPPED.contains(&name.as_str()) {
                continue;
            }
            let (quantity, unit) = split_unit(&name);
            let (slot, units, what) = if DISTANCE.contains(&quantity) {
                (&mut distance, DISTANCE_UNITS, "distance")
            } else if ELEVATION.contains(&quantity) {
                (&mut elevation, ELEVATION_UNITS, "elevation")
            } else {
                return Err(format!(
                    "header column `{raw}` is not a profile column; name the distance {} and the elevation {} with the unit after `_` (e.g. `x_m,z_mm`)",
                    names(DISTANCE, DISTANCE_UNITS),
                    names(ELEVATION, ELEVATION_UNITS)
                ));
            };
            let Some(&(_, scale)) = units.iter().find(|(u, _)| *u == unit) else {
                let known: Vec<&str> = units.iter().map(|(u, _)| *u).collect();
                return Err(if unit.is_empty() {
                    format!(
                        "header column `{raw}` has no unit; write it as `{quantity}_m` (or _{})",
                        known[1..].join(", _")
                    )
                } else {
                    format!(
                        "header column `{raw}`: unit `{unit}` is not known for a {what}; use one of {}",
                        known.join(", ")
                    )
                });
            };
            if slot.is_some() {
                return Err(format!(
                    "header has more than one {what} column (`{raw}` is the second)"
                ));
            }
            *slot = Some((i, scale));
        }
        match (distance, elevation) {
            (Some((d, ds)), Some((e, es))) => Ok(Columns {
                distance: d,
                distance_scale: ds,
                elevation: e,
                elevation_scale: es,
                count: fields.len(),
            }),
            _ => Err(format!(
                "header needs a distance column ({}) and an elevation column ({})",
                names(DISTANCE, DISTANCE_UNITS),
                names(ELEVATION, ELEVATION_UNITS)
            )),
        }
    }
}

/// `x_m`, `x [m]` or `x (m)` as `("x", "m")`; a name without a unit as `(name, "")`.
fn split_unit(name: &str) -> (&str, &str) {
    if let Some(open) = name.find(['[', '(']) {
        let unit = name[open + 1..].trim_end_matches([']', ')']).trim();
        return (name[..open].trim(), unit);
    }
    name.rsplit_once('_').unwrap_or((name, ""))
}

fn names(quantities: &[&str], units: &[(&str, f64)]) -> String {
    let u: Vec<&str> = units.iter().map(|(u, _)| *u).collect();
    format!("{}_{{{}}}", quantities.join("|"), u.join(","))
}
