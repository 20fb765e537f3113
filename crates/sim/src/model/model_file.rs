//! The model file: every parameter of a run's plant and solver, in TOML, with the paper's
//! model embedded as the default (`models/paper.toml`).
//!
//! A model is resolved in layers: the embedded default, then an optional user file (only the
//! keys it sets), then `--set dotted.key=value` overrides. Every layer is checked against the
//! default's key tree, so a misspelt key is an error that names it and suggests the nearest
//! valid key.

use crate::error::ModelError;
use crate::model::controller_settings::{FuzzySettings, PidSettings};
use crate::model::lqr_settings::LqrSettings;
use crate::model::mpc_settings::MpcSettings;
use crate::model::pam_settings::PamSettings;
use crate::model::paper::PAPER_MODEL;
use crate::model::preview_settings::{LqWeights, PreviewSettings};
use crate::model::skyhook_settings::SkyhookSettings;
use crate::model::vehicle_settings::{HALF_CAR_MODEL, VehicleSettings};
use crate::solver::integrator::SolverParams;
use kangaroo_mechanics::{LegParams, PreloadMethod, Variant};
use serde::{Deserialize, Serialize};
use toml::Value;

/// Controller sampling.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlSettings {
    /// Sample period of the controller, with zero-order hold [s] (default 1 ms).
    pub sample_period: f64,
    /// Noise and delay of what the controller measures (default: ideal sensors).
    pub sensors: kangaroo_control::SensorOptions,
}

impl Default for ControlSettings {
    fn default() -> Self {
        Self {
            sample_period: 1.0e-3,
            sensors: kangaroo_control::SensorOptions::default(),
        }
    }
}

/// Everything that defines the simulated system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Model {
    /// Mechanical parameters (Table 4, Table 5).
    pub leg: LegParams,
    /// How the leg is held at both ends.
    pub variant: Variant,
    /// How the spring preloads are solved.
    pub preload: PreloadMethod,
    /// Integration method.
    pub solver: SolverParams,
    /// Controller sampling.
    pub control: ControlSettings,
    /// The muscles on the foot, calf and thigh lines (fuzzy and PID modes).
    pub pam: PamSettings,
    /// The fuzzy controller.
    pub fuzzy: FuzzySettings,
    /// The PID controllers.
    pub pid: PidSettings,
    /// The skyhook, groundhook and hybrid modes.
    pub skyhook: SkyhookSettings,
    /// The `lqr` and `lqr-observer` modes.
    pub lqr: LqrSettings,
    /// The road ahead as a look-ahead sensor reports it to the controller.
    pub preview: PreviewSettings,
    /// The `preview-lqr` mode.
    pub preview_lqr: LqWeights,
    /// The `mpc` mode.
    pub mpc: MpcSettings,
    /// The half vehicle whose corners the legs are (absent: the quarter leg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<VehicleSettings>,
}

impl Default for Model {
    fn default() -> Self {
        Self {
            leg: LegParams::default(),
            variant: Variant::default(),
            preload: PreloadMethod::JointBalance,
            solver: SolverParams::default(),
            control: ControlSettings::default(),
            pam: PamSettings::default(),
            fuzzy: FuzzySettings::default(),
            pid: PidSettings::default(),
            skyhook: SkyhookSettings::default(),
            lqr: LqrSettings::default(),
            preview: PreviewSettings::default(),
            // Tuned at 1 m of look-ahead (models/paper.toml has the command).
            preview_lqr: LqWeights {
                tyre_load_weight: 3.92e-7,
                deflection_weight: 254.0,
                force_weight: 1.55e-9,
                ..LqWeights::default()
            },
            mpc: MpcSettings::default(),
            vehicle: None,
        }
    }
}

/// The model file `(name, text)` that [`Model::resolve`] reads as the half car: the file with an
/// empty `[vehicle]` section added where it has no `vehicle` key, or, without a file, that
/// section alone (named `--vehicle half-car`). A file that does not parse is kept as it is, for
/// its own error. So a command that resolves its models from a file and overrides (a study,
/// each point anew) resolves each over the embedded half car, as
/// [`Model::resolve_vehicle`] with `half_car` set does.
pub fn half_car_file(file: Option<(&str, &str)>) -> (String, String) {
    let Some((name, text)) = file else {
        return ("--vehicle half-car".into(), "[vehicle]\n".into());
    };
    let has_vehicle =
        toml::from_str::<toml::Table>(text).map_or(true, |t| t.contains_key("vehicle"));
    match has_vehicle {
        true => (name.into(), text.into()),
        false => (name.into(), format!("{text}\n[vehicle]\n")),
    }
}

impl Model {
    /// Resolves a model from the embedded default, an optional model file's text and
    /// `key=value` overrides, then validates it. A file with a `[vehicle]` section or an
    /// override of a `vehicle.` key selects the half vehicle ([`Model::resolve_vehicle`]).
    pub fn resolve(file: Option<(&str, &str)>, sets: &[String]) -> Result<Self, ModelError> {
        Self::resolve_vehicle(file, sets, false)
    }

    /// As [`Model::resolve`], over the embedded half vehicle (`models/half-car.toml`) as well
    /// when `half_car` is set, or when the file or an override names a `vehicle` key.
    pub fn resolve_vehicle(
        file: Option<(&str, &str)>,
        sets: &[String],
        half_car: bool,
    ) -> Result<Self, ModelError> {
        let embedded = |text: &str| {
            toml::from_str::<Value>(text).map_err(|e| ModelError::Toml {
                origin: "embedded model".into(),
                message: e.to_string(),
            })
        };
        let mut default = embedded(PAPER_MODEL)?;
        let user = file
            .map(|(name, text)| read_model_text(name, text))
            .transpose()?;
        let names_vehicle = user
            .as_ref()
            .and_then(Value::as_table)
            .is_some_and(|t| t.contains_key("vehicle"))
            || sets.iter().any(|s| {
                s.trim_start().starts_with("vehicle.") || s.trim_start().starts_with("vehicle=")
            });
        if (half_car || names_vehicle)
            && let (Value::Table(d), Value::Table(v)) = (&mut default, embedded(HALF_CAR_MODEL)?)
        {
            d.extend(v);
        }
        let mut merged = default.clone();
        // A kangaroo corner's `[vehicle.<axle>.leg]` takes the keys of `[leg]`: the schema has
        // them all, the merged model only those given (the rest are `[leg]`'s).
        if let Some(leg) = default.get("leg").cloned()
            && let Some(Value::Table(vehicle)) = default.get_mut("vehicle")
        {
            for axle in ["front", "rear"] {
                if let Some(Value::Table(corner)) = vehicle.get_mut(axle) {
                    corner.insert("leg".into(), leg.clone());
                }
            }
        }
        if let Some(mut user) = user {
            if let Value::Table(t) = &mut user {
                // `kangaroo model --resolved` adds the solved static balance: an output,
                // derived from the rest, which is solved again on every run.
                t.remove("equilibrium");
            }
            merge(&mut merged, &default, user, "")?;
        }
        for set in sets {
            let (key, value) = parse_set(set)?;
            let (key, value) = element_set(&merged, set, key, value)?;
            let mut patch = value;
            for part in key.rsplit('.') {
                let mut t = toml::map::Map::new();
                t.insert(part.to_string(), patch);
                patch = Value::Table(t);
            }
            merge(&mut merged, &default, patch, "")?;
        }
        if merged.get("vehicle").is_some() {
            refuse_ignored_keys(&merged, &default)?;
        }
        let model = Model::deserialize(merged).map_err(|e| choice_error(&e.to_string()))?;
        model.validate()?;
        Ok(model)
    }

    /// This model as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }
}

/// The value at the dotted `path` of `v`.
fn at<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(v, |v, part| v.get(part))
}

/// The keys a half car reads that have no effect on it, each with what to set instead: the
/// quarter leg's body and variant, the leg's controllers' keys a half car has no use for, the
/// valve-fed pneumatics, each corner's keys of the other kind and what of `[leg]` a corner's
/// own leg cannot change (its body, gravity). `merged` is the model as TOML; a key is a path
/// whose every key under it is meant.
fn half_car_ignored_keys(merged: &Value) -> Vec<(String, String)> {
    let mut keys: Vec<(String, String)> = [
        ("leg.body.mass", "the body's mass is vehicle.body_mass"),
        (
            "leg.body.inertia",
            "the body's pitch inertia is vehicle.pitch_inertia",
        ),
        (
            "variant.body",
            "the half car's body heaves and pitches on its legs",
        ),
        (
            "variant.wheel",
            "set vehicle.front.wheel and vehicle.rear.wheel",
        ),
        (
            "variant.metatarsal",
            "set vehicle.front.metatarsal and vehicle.rear.metatarsal",
        ),
        (
            "lqr.acc_weighting",
            "the half car's regulators weight the seat's acceleration flat",
        ),
        (
            "lqr.road_noise",
            "the half car's regulators measure the full state",
        ),
        (
            "lqr.acc_noise_std",
            "the half car's regulators measure the full state",
        ),
        (
            "lqr.deflection_noise_std",
            "the half car's regulators measure the full state",
        ),
        (
            "preview",
            "the half car's preview is the front wheel's road, a wheelbase ahead of the rear",
        ),
        (
            "preview_lqr",
            "the half car's preview-lqr takes [lqr]'s acc_weight, tyre_load_weight, deflection_weight and force_weight",
        ),
        ("mpc", "a half car runs no MPC"),
        (
            "pam.polytropic_index",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
        (
            "pam.dead_volume",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
        (
            "pam.valve",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
        (
            "pam.supply",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
        (
            "pam.muscle.friction",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
        (
            "pam.muscle.friction_velocity",
            "the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's",
        ),
    ]
    .into_iter()
    .map(|(k, i)| (k.to_string(), i.to_string()))
    .collect();
    for axle in ["front", "rear"] {
        let kangaroo = at(merged, &format!("vehicle.{axle}.kind"))
            .and_then(Value::as_str)
            .is_none_or(|k| k == "kangaroo");
        let (other, others): (&str, &[&str]) = if kangaroo {
            (
                "conventional",
                &[
                    "unsprung_mass",
                    "stiffness",
                    "damping",
                    "tyre_stiffness",
                    "tyre_damping",
                ],
            )
        } else {
            ("kangaroo", &["wheel", "metatarsal", "leg"])
        };
        for k in others {
            // A kangaroo corner's own tyre is its leg's.
            let own = match (kangaroo, *k) {
                (true, "tyre_stiffness") => format!(
                    ", or give this corner's leg its own: vehicle.{axle}.leg.tyre.stiffness"
                ),
                (true, "tyre_damping") => {
                    format!(", or give this corner's leg its own: vehicle.{axle}.leg.tyre.damping")
                }
                _ => String::new(),
            };
            keys.push((
                format!("vehicle.{axle}.{k}"),
                format!(
                    "it is a {other} corner's key; set vehicle.{axle}.kind = \"{other}\" to use it{own}"
                ),
            ));
        }
        if kangaroo {
            for (k, instead) in [
                ("body.mass", "the body's mass is vehicle.body_mass"),
                (
                    "body.inertia",
                    "the body's pitch inertia is vehicle.pitch_inertia",
                ),
                (
                    "gravity",
                    "one gravity acts on the whole vehicle: leg.gravity",
                ),
            ] {
                keys.push((format!("vehicle.{axle}.leg.{k}"), instead.to_string()));
            }
        }
    }
    keys
}

/// A half car's keys that have no effect on it ([`half_car_ignored_keys`]): one changed from
/// its default in `merged` is an error that names it and the key to set instead, rather than a
/// run that silently ignores it.
fn refuse_ignored_keys(merged: &Value, default: &Value) -> Result<(), ModelError> {
    // The first key at or under `path` whose value differs from the default, and its value.
    fn first_change(m: &Value, d: Option<&Value>, path: &str) -> Option<(String, String)> {
        if Some(m) == d {
            return None;
        }
        match (m, d) {
            (Value::Table(t), Some(Value::Table(dt))) => t
                .iter()
                .find_map(|(k, v)| first_change(v, dt.get(k), &format!("{path}.{k}"))),
            _ => Some((path.to_string(), m.to_string())),
        }
    }
    let changed_key =
        |path: &str| at(merged, path).and_then(|m| first_change(m, at(default, path), path));
    let refuse = |key: &str, value: String, instead: &str| ModelError::Invalid {
        key: key.into(),
        value,
        allowed: format!("its default only: a half car ignores this key ({instead})"),
    };
    for (key, instead) in half_car_ignored_keys(merged) {
        // A corner's own leg holds only what was given: a key there is refused whatever its
        // value (the paper's gravity under a model's other `leg.gravity` is a change too).
        let corner_leg = key.starts_with("vehicle.") && key.split('.').nth(2) == Some("leg");
        let found = match corner_leg {
            true => at(merged, &key).map(|v| (key.clone(), v.to_string())),
            false => changed_key(&key),
        };
        match found {
            Some((key, value)) if corner_leg => {
                let allowed = match key.split('.').count() {
                    3 => format!("a strut corner has no leg of its own ({instead})"),
                    _ => format!("no such key on a corner's own leg ({instead})"),
                };
                return Err(ModelError::Invalid {
                    key,
                    value,
                    allowed,
                });
            }
            Some((key, v)) => return Err(refuse(&key, v, &instead)),
            None => {}
        }
    }
    if at(merged, "pam.dynamics").and_then(Value::as_str) == Some("valve") {
        return Err(ModelError::Invalid {
            key: "pam.dynamics".into(),
            value: "\"valve\"".into(),
            allowed: "\"lag\" or \"ideal\": the half car's actuators are forces lagged by pam.pressure_time_constant within the muscles' range at rest; the valve-fed pneumatics and the muscles' friction are the leg's".into(),
        });
    }
    Ok(())
}

impl Model {
    /// The model keys a half car reads that have no effect on it (the paths of
    /// [`half_car_ignored_keys`]: a path stands for every key under it); none for the leg.
    pub fn ignored_keys(&self) -> Vec<String> {
        if self.vehicle.is_none() {
            return Vec::new();
        }
        let Ok(merged) = Value::try_from(self) else {
            return Vec::new();
        };
        half_car_ignored_keys(&merged)
            .into_iter()
            .map(|(k, _)| k)
            .collect()
    }
}

/// The deserializer's message, reworded where a key takes one of a few names: serde says
/// "unknown variant `revolut`, expected `fixed` or `revolute`\nin `variant.metatarsal`"; this
/// says which key, the choices and the nearest one.
fn choice_error(message: &str) -> ModelError {
    let plain = || ModelError::Toml {
        origin: "model".into(),
        message: message.to_string(),
    };
    let Some(rest) = message.strip_prefix("unknown variant `") else {
        return plain();
    };
    let Some((given, rest)) = rest.split_once("`, expected ") else {
        return plain();
    };
    let (choices, key) = match rest.split_once("\nin `") {
        Some((c, k)) => (c, k.trim_end().trim_end_matches('`')),
        None => return plain(),
    };
    let names: Vec<&str> = choices
        .split(['`', ','])
        .map(|w| w.trim().trim_start_matches("or ").trim())
        .filter(|w| !w.is_empty() && *w != "or" && *w != "one of")
        .collect();
    let hint = nearest(&given.to_ascii_lowercase(), &names)
        .map(|n| format!(" (did you mean `{n}`?)"))
        .unwrap_or_default();
    ModelError::Invalid {
        key: key.to_string(),
        value: given.to_string(),
        allowed: format!("one of {}{hint}", names.join(", ")),
    }
}

/// A model file's text as a TOML value: JSON when `name` ends in `.json` or the text is a JSON
/// object (`kangaroo model --format json`, the `model` block of `summary.json`), TOML otherwise.
fn read_model_text(name: &str, text: &str) -> Result<Value, ModelError> {
    let err = |message: String| ModelError::Toml {
        origin: name.into(),
        message,
    };
    if name.ends_with(".json") || text.trim_start().starts_with('{') {
        let json: serde_json::Value =
            serde_json::from_str(text).map_err(|e| err(format!("JSON: {e}")))?;
        // A whole `summary.json`: its `model` block is the model it ran (its metrics may hold
        // `null`, which TOML has no value for).
        let json = match json {
            serde_json::Value::Object(mut t) if t.contains_key("provenance") => {
                t.remove("model").unwrap_or(serde_json::Value::Object(t))
            }
            other => other,
        };
        serde_json::from_value(json).map_err(|e| err(format!("JSON: {e}")))
    } else {
        toml::from_str(text).map_err(|e| err(e.to_string()))
    }
}

/// An override of one element of an array, `fuzzy.k_u.0=200` or `pid.output_limits.0.1=500`
/// (indices from 0), as the override of the whole array with that element replaced; any other
/// override as it is (a misspelt key before an index then gets the usual unknown-key error).
fn element_set(
    merged: &Value,
    set: &str,
    key: String,
    value: Value,
) -> Result<(String, Value), ModelError> {
    let parts: Vec<&str> = key.split('.').map(str::trim).collect();
    let is_index = |p: &str| {
        let digits = p.strip_prefix('-').unwrap_or(p);
        !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit())
    };
    let Some(k) = parts.iter().position(|p| is_index(p)) else {
        return Ok((key, value));
    };
    let array_key = parts[..k].join(".");
    let Some(found) = parts[..k]
        .iter()
        .try_fold(merged, |v, part| v.as_table().and_then(|t| t.get(*part)))
    else {
        return Ok((key, value));
    };
    let fail = |why: String| ModelError::Set {
        set: set.into(),
        why,
    };
    if !found.is_array() {
        return Err(fail(format!(
            "`{array_key}` is not an array, so `.{}` cannot index it; set the key itself",
            parts[k]
        )));
    }
    let replaced = replace_element(found, &array_key, &parts[k..], value).map_err(fail)?;
    Ok((array_key, replaced))
}

/// `array` with the element at the path of indices `indices` replaced by `value` (an integer
/// taken as a float where the element is one); `name` is the array's key, for messages.
fn replace_element(
    array: &Value,
    name: &str,
    indices: &[&str],
    value: Value,
) -> Result<Value, String> {
    let Some((first, rest)) = indices.split_first() else {
        return match (array, value) {
            (Value::Float(_), Value::Integer(i)) => Ok(Value::Float(i as f64)),
            (old, new) if std::mem::discriminant(old) == std::mem::discriminant(&new) => Ok(new),
            (old, new) => Err(format!(
                "`{name}` = {new} is not allowed: expected a {} like the present {old}",
                old.type_str()
            )),
        };
    };
    let Value::Array(items) = array else {
        return Err(format!(
            "`{name}` is not an array, so `.{first}` cannot index it; set `{name}` itself"
        ));
    };
    let index = first
        .parse::<usize>()
        .ok()
        .filter(|&i| i < items.len())
        .ok_or_else(|| {
            format!(
                "`{name}` has {} elements: the index is 0 to {}, not {first}",
                items.len(),
                items.len().saturating_sub(1)
            )
        })?;
    let mut items = items.clone();
    items[index] = replace_element(&items[index], &format!("{name}.{index}"), rest, value)?;
    Ok(Value::Array(items))
}

/// Splits `a.b.c=value`, reading the value as TOML (a bare word is a string).
fn parse_set(set: &str) -> Result<(String, Value), ModelError> {
    let Some((key, raw)) = set.split_once('=') else {
        return Err(ModelError::Set {
            set: set.into(),
            why: "expected `dotted.key=value`".into(),
        });
    };
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|p| p.trim().is_empty()) {
        return Err(ModelError::Set {
            set: set.into(),
            why: "the key has an empty part".into(),
        });
    }
    let raw = raw.trim();
    let value = match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
        Ok(mut t) => t.remove("v").unwrap_or(Value::String(raw.into())),
        Err(_) => with_unit(key, raw, set)?.unwrap_or(Value::String(raw.into())),
    };
    Ok((key.to_string(), value))
}

/// A `--set` value with a unit suffix (`3bar`, `26.88kN/m`) in the key's own unit, or `None`
/// when it has none ([`crate::model::units`]).
fn with_unit(key: &str, raw: &str, set: &str) -> Result<Option<Value>, ModelError> {
    let comments = crate::model::comments::key_comments();
    let unit = crate::model::comments::key_unit(&comments, key).unwrap_or_else(|| "-".into());
    crate::model::units::convert(raw, &unit)
        .map(|v| v.map(Value::Float))
        .map_err(|why| ModelError::Set {
            set: set.into(),
            why,
        })
}

/// Notes for `--set` values that are plain numbers implausible in their key's unit
/// (`pam.bias_pressure=3` is 3 Pa), for the caller to show; the model is resolved as given.
pub fn set_notes(sets: &[String]) -> Vec<String> {
    let comments = crate::model::comments::key_comments();
    sets.iter()
        .filter_map(|set| {
            let (key, raw) = set.split_once('=')?;
            let value: f64 = raw.trim().parse().ok()?;
            let unit = crate::model::comments::key_unit(&comments, key.trim())?;
            crate::model::units::implausible(key.trim(), value, &unit)
        })
        .collect()
}

/// Merges `patch` into `into`, checking each key against `schema` (the default model).
/// Integers are accepted where the default is a float.
fn merge(into: &mut Value, schema: &Value, patch: Value, path: &str) -> Result<(), ModelError> {
    let (Value::Table(into_t), Value::Table(schema_t)) = (into, schema) else {
        return Err(ModelError::Invalid {
            key: path.into(),
            value: patch.to_string(),
            allowed: "a value, not a table".into(),
        });
    };
    let Value::Table(patch_t) = patch else {
        return Err(ModelError::Invalid {
            key: path.into(),
            value: patch.to_string(),
            allowed: "a table of keys".into(),
        });
    };
    for (k, v) in patch_t {
        let full = if path.is_empty() {
            k.clone()
        } else {
            format!("{path}.{k}")
        };
        let Some(expected) = schema_t.get(&k) else {
            let names: Vec<&str> = schema_t.keys().map(String::as_str).collect();
            return Err(ModelError::UnknownKey {
                suggestion: nearest(&k, &names).map(|s| {
                    if path.is_empty() {
                        s.to_string()
                    } else {
                        format!("{path}.{s}")
                    }
                }),
                valid: names.join(", "),
                key: full,
            });
        };
        let v = match (expected, v) {
            (Value::Float(_), Value::Integer(i)) => Value::Float(i as f64),
            (Value::Table(_), v @ Value::Table(_)) => {
                // A table the schema has and the merged model has not yet (a corner's leg).
                let into = into_t
                    .entry(k)
                    .or_insert_with(|| Value::Table(toml::map::Map::new()));
                merge(into, expected, v, &full)?;
                continue;
            }
            (e, v) if std::mem::discriminant(e) == std::mem::discriminant(&v) => v,
            (e, v) => {
                return Err(ModelError::Invalid {
                    key: full,
                    value: v.to_string(),
                    allowed: {
                        let t = e.type_str();
                        let a = if t.starts_with(['a', 'e', 'i', 'o', 'u']) {
                            "an"
                        } else {
                            "a"
                        };
                        format!("{a} {t} (like {e})")
                    },
                });
            }
        };
        into_t.insert(k, v);
    }
    Ok(())
}

/// The candidate closest to `word` by edit distance, if reasonably close.
pub fn nearest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    candidates
        .iter()
        .map(|c| (kangaroo_road::edit_distance(word, c), *c))
        .min()
        .filter(|(d, c)| *d <= (c.len().max(word.len()) / 2).max(2))
        .map(|(_, c)| c)
}
