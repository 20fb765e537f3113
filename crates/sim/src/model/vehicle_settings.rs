//! The `[vehicle]` section: a half vehicle, its body and its two corners
//! (`models/half-car.toml`, embedded as [`HALF_CAR_MODEL`]).

use crate::error::ModelError;
use kangaroo_mechanics::{
    ConventionalCorner, Corner, HalfCarParams, KangarooCorner, LegParams, Metatarsal, WheelGuide,
};
use serde::{Deserialize, Serialize};

/// Heaviest body (and unsprung mass) a half car may have [kg].
pub const MAX_BODY_MASS: f64 = 2.0e4;

/// Longest wheelbase [m].
pub const MAX_WHEELBASE_M: f64 = 20.0;

/// Lowest CG below the wheel centres [m]: about a wheel's radius, where the road is.
pub const MAX_CG_BELOW_WHEELS_M: f64 = 0.3;

/// Most stiffness of a conventional corner's strut or tyre [N/m]: the leg's tyre's bound.
pub const MAX_CORNER_STIFFNESS: f64 = 1.0e8;

/// Most damping of a conventional corner's strut or tyre [N·s/m].
pub const MAX_CORNER_DAMPING: f64 = 1.0e6;

/// The dynamic indices `I/(m a b)` a half car may have (cars are near 1).
pub const DYNAMIC_INDEX_RANGE: (f64, f64) = (0.1, 10.0);

/// The half car's section as shipped, merged over the paper's model when a vehicle is selected.
pub const HALF_CAR_MODEL: &str = include_str!("../../models/half-car.toml");

/// The kind of suspension at an axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CornerKind {
    /// The kangaroo leg of the model's `[leg]`.
    Kangaroo,
    /// A conventional strut.
    Conventional,
}

/// One axle's suspension (`[vehicle.front]`, `[vehicle.rear]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CornerSettings {
    /// `kangaroo` or `conventional`.
    pub kind: CornerKind,
    /// Kangaroo: how the wheel carrier slides on the body.
    pub wheel: WheelGuide,
    /// Kangaroo: rod 1 fixed to the carrier or pinned at o.
    pub metatarsal: Metatarsal,
    /// Conventional: unsprung mass [kg].
    pub unsprung_mass: f64,
    /// Conventional: strut spring rate [N/m].
    pub stiffness: f64,
    /// Conventional: strut damping [N·s/m].
    pub damping: f64,
    /// Conventional: tyre stiffness [N/m].
    pub tyre_stiffness: f64,
    /// Conventional: tyre damping [N·s/m].
    pub tyre_damping: f64,
    /// Kangaroo: the `[leg]` keys this corner's leg has otherwise (`[vehicle.front.leg]`), the
    /// rest being `[leg]`'s; `None` (or empty) for the leg of `[leg]`. Checked against `[leg]`
    /// when the model is resolved.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leg: Option<toml::Table>,
}

impl CornerSettings {
    /// This corner's leg: `leg` with the corner's `[vehicle.<axle>.leg]` keys over it (`axle`
    /// names the corner in an error).
    pub fn leg_of(&self, axle: &str, leg: &LegParams) -> Result<LegParams, ModelError> {
        let Some(over) = self.leg.as_ref().filter(|t| !t.is_empty()) else {
            return Ok(*leg);
        };
        fn overlay(into: &mut toml::Table, over: &toml::Table) {
            for (k, v) in over {
                match (into.get_mut(k), v) {
                    (Some(toml::Value::Table(i)), toml::Value::Table(o)) => overlay(i, o),
                    (_, v) => {
                        into.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        let invalid = |e: String| ModelError::Invalid {
            key: format!("vehicle.{axle}.leg"),
            value: toml::Value::Table(over.clone()).to_string(),
            allowed: format!("keys of [leg] with their values ({e})"),
        };
        let mut table = toml::Table::try_from(leg).map_err(|e| invalid(e.to_string()))?;
        overlay(&mut table, over);
        table.try_into().map_err(|e| invalid(e.to_string()))
    }
}

/// The `[vehicle]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSettings {
    /// Body mass [kg].
    pub body_mass: f64,
    /// Pitch moment of inertia about the CG [kg·m²].
    pub pitch_inertia: f64,
    /// Wheelbase [m].
    pub wheelbase_m: f64,
    /// Front wheel centre back to the CG [m].
    pub cg_to_front_m: f64,
    /// CG above the wheel centres [m].
    pub cg_height_m: f64,
    /// Front suspension.
    pub front: CornerSettings,
    /// Rear suspension.
    pub rear: CornerSettings,
}

impl VehicleSettings {
    /// The half car of these settings with the kangaroo legs of `leg`, each corner's with its
    /// own `[vehicle.<axle>.leg]` keys over it.
    pub fn params(&self, leg: &LegParams) -> Result<HalfCarParams, ModelError> {
        let corner = |axle: &str, c: &CornerSettings| -> Result<Corner, ModelError> {
            Ok(match c.kind {
                CornerKind::Kangaroo => Corner::Kangaroo(KangarooCorner {
                    leg: c.leg_of(axle, leg)?,
                    wheel: c.wheel,
                    metatarsal: c.metatarsal,
                }),
                CornerKind::Conventional => Corner::Conventional(ConventionalCorner {
                    unsprung_mass: c.unsprung_mass,
                    stiffness: c.stiffness,
                    damping: c.damping,
                    tyre_stiffness: c.tyre_stiffness,
                    tyre_damping: c.tyre_damping,
                }),
            })
        };
        Ok(HalfCarParams {
            body_mass: self.body_mass,
            pitch_inertia: self.pitch_inertia,
            wheelbase: self.wheelbase_m,
            cg_to_front: self.cg_to_front_m,
            cg_height: self.cg_height_m,
            front: corner("front", &self.front)?,
            rear: corner("rear", &self.rear)?,
            gravity: leg.gravity,
        })
    }

    /// Checks every key: a body that can be carried, a CG between the axles, conventional
    /// corners with positive rates.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |key: &str, value: f64, allowed: String| {
            Err(ModelError::Invalid {
                key: format!("vehicle.{key}"),
                value: value.to_string(),
                allowed,
            })
        };
        let positive = |key: &str, v: f64, unit: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                bad(key, v, format!("a positive value [{unit}]"))
            }
        };
        positive("body_mass", self.body_mass, "kg")?;
        if self.body_mass > MAX_BODY_MASS {
            return bad(
                "body_mass",
                self.body_mass,
                format!("a body of at most {MAX_BODY_MASS} kg (a heavy truck's half) [kg]"),
            );
        }
        positive("pitch_inertia", self.pitch_inertia, "kg·m²")?;
        positive("wheelbase_m", self.wheelbase_m, "m")?;
        if self.wheelbase_m > MAX_WHEELBASE_M {
            return bad(
                "wheelbase_m",
                self.wheelbase_m,
                format!("a wheelbase of at most {MAX_WHEELBASE_M} m [m]"),
            );
        }
        if !(self.cg_to_front_m > 0.0 && self.cg_to_front_m < self.wheelbase_m) {
            return bad(
                "cg_to_front_m",
                self.cg_to_front_m,
                format!(
                    "a CG between the axles: more than 0 and less than vehicle.wheelbase_m = {} [m]",
                    self.wheelbase_m
                ),
            );
        }
        if !(self.cg_height_m.is_finite()
            && self.cg_height_m >= -MAX_CG_BELOW_WHEELS_M
            && self.cg_height_m <= self.wheelbase_m)
        {
            return bad(
                "cg_height_m",
                self.cg_height_m,
                format!(
                    "a height above the wheel centres from -{MAX_CG_BELOW_WHEELS_M} (a wheel's radius: the road is below) to vehicle.wheelbase_m = {} [m]",
                    self.wheelbase_m
                ),
            );
        }
        let index = self.pitch_inertia
            / (self.body_mass * self.cg_to_front_m * (self.wheelbase_m - self.cg_to_front_m));
        let (lo, hi) = DYNAMIC_INDEX_RANGE;
        if !(lo..=hi).contains(&index) {
            let ab = self.body_mass * self.cg_to_front_m * (self.wheelbase_m - self.cg_to_front_m);
            return bad(
                "pitch_inertia",
                self.pitch_inertia,
                format!(
                    "a dynamic index I/(m a b) in [{lo}, {hi}] (cars are near 1; this one's is {index:.3e}): a pitch inertia from {:.0} to {:.0} [kg·m²]",
                    lo * ab,
                    hi * ab
                ),
            );
        }
        // Every corner key is checked whatever the corner's kind, so that a model written out
        // reads back.
        for (axle, c) in [("front", &self.front), ("rear", &self.rear)] {
            positive(&format!("{axle}.unsprung_mass"), c.unsprung_mass, "kg")?;
            positive(&format!("{axle}.stiffness"), c.stiffness, "N/m")?;
            positive(&format!("{axle}.tyre_stiffness"), c.tyre_stiffness, "N/m")?;
            for (key, v) in [("damping", c.damping), ("tyre_damping", c.tyre_damping)] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(&format!("{axle}.{key}"), v, "zero or more [N·s/m]".into());
                }
            }
            for (key, v, most, unit) in [
                ("stiffness", c.stiffness, MAX_CORNER_STIFFNESS, "N/m"),
                (
                    "tyre_stiffness",
                    c.tyre_stiffness,
                    MAX_CORNER_STIFFNESS,
                    "N/m",
                ),
                ("damping", c.damping, MAX_CORNER_DAMPING, "N·s/m"),
                ("tyre_damping", c.tyre_damping, MAX_CORNER_DAMPING, "N·s/m"),
            ] {
                if v > most {
                    return bad(
                        &format!("{axle}.{key}"),
                        v,
                        format!(
                            "at most {most:e} [{unit}] (a stiffer or more damped corner is rigid, and its mode is beyond any integrator step)"
                        ),
                    );
                }
            }
            if c.kind == CornerKind::Conventional && c.unsprung_mass > MAX_BODY_MASS {
                return bad(
                    &format!("{axle}.unsprung_mass"),
                    c.unsprung_mass,
                    format!("at most {MAX_BODY_MASS} [kg]"),
                );
            }
        }
        Ok(())
    }
}
