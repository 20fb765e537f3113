//! Parameters of the kangaroo leg (paper Table 4, Table 5) and of how it is held (the variant).

use serde::{Deserialize, Serialize};

/// One rod of the leg (or the body, rod 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rod {
    /// Length [m].
    pub length: f64,
    /// Mass [kg].
    pub mass: f64,
    /// Moment of inertia about the centroid [kg·m²].
    pub inertia: f64,
    /// Static absolute angle from +x [deg].
    pub angle_deg: f64,
}

/// Spring rate and damping of one bionic line (tendon spring + muscle damper).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineParams {
    /// Spring rate [N/m].
    pub stiffness: f64,
    /// Damping coefficient [N·s/m].
    pub damping: f64,
}

/// A joint-travel range on an absolute rod angle (Table 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Travel {
    /// Lower limit [deg].
    pub min_deg: f64,
    /// Upper limit [deg].
    pub max_deg: f64,
}

/// Bump stops at the Table 5 travel limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopParams {
    /// The contact law.
    pub law: StopLawKind,
    /// Contact stiffness [N·m/rad]: the linear law's, the secant stiffness at
    /// `reference_deg` for the `impact` law.
    pub stiffness: f64,
    /// Contact damping [N·m·s/rad]: the linear law's, the largest one (reached at
    /// `full_damping_deg`) for the `impact` law.
    pub damping: f64,
    /// `impact` law: exponent e of `k pᵉ` [-].
    pub exponent: f64,
    /// `impact` law: penetration at which the secant stiffness is `stiffness` [deg].
    pub reference_deg: f64,
    /// `impact` law: penetration at which the damping reaches `damping` [deg].
    pub full_damping_deg: f64,
    /// Range of θ1, the metatarsal (Table 5: 137°…168.5°).
    pub theta1: Travel,
    /// Range of θ2, the tibia-fibula (Table 5: 52.8°…64.2°).
    pub theta2: Travel,
    /// Range of θ3, the femur (Table 5: 138°…162.7°).
    pub theta3: Travel,
}

/// Which bump-stop contact law ([`crate::stop::StopLaw`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopLawKind {
    /// Linear spring and damper from first contact.
    Linear,
    /// Adams's IMPACT function: progressive spring, damping ramped in with penetration.
    Impact,
}

/// The tyre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreParams {
    /// Mass of wheel and tyre at point o, m_t [kg] (not given in the paper).
    pub mass: f64,
    /// Radial stiffness k_t [N/m] (not given in the paper).
    pub stiffness: f64,
    /// Damping c_t [N·s/m] (not given in the paper).
    pub damping: f64,
}

/// How the body is guided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyGuide {
    /// Vertical slide, no pitch (a quarter-car body).
    Vertical,
    /// Vertical slide with free pitch about the centroid.
    VerticalPitch,
    /// Free in x, z and pitch, carried only by the hip (the paper's Eq. 2).
    Free,
}

/// How the wheel carrier (point o) is guided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelGuide {
    /// Vertical slide (the paper's h_t, o fixed in x).
    Vertical,
    /// Free in x and z.
    FreeX,
}

/// How rod 1 (the metatarsal) is attached at o.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metatarsal {
    /// Rigidly fixed to the wheel carrier (only hip, knee and ankle are joints, section 2).
    Fixed,
    /// Free to turn about o (θ1 a coordinate, Eq. 2).
    Revolute,
}

/// How the leg is held at both ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    /// Body guide.
    pub body: BodyGuide,
    /// Wheel-carrier guide.
    pub wheel: WheelGuide,
    /// Rod 1 at o.
    pub metatarsal: Metatarsal,
}

impl Default for Variant {
    /// Rod 1 fixed to a vertically guided carrier, body on a vertical guide: the one reading
    /// whose equilibrium is statically stable (`docs/model.md`).
    fn default() -> Self {
        Self {
            body: BodyGuide::Vertical,
            wheel: WheelGuide::Vertical,
            metatarsal: Metatarsal::Fixed,
        }
    }
}

impl Variant {
    /// The paper's own generalized coordinates (Eq. 2): h_t, θ1…θ4, o fixed in x.
    pub const PAPER: Self = Self {
        body: BodyGuide::Free,
        wheel: WheelGuide::Vertical,
        metatarsal: Metatarsal::Revolute,
    };

    /// The variant in which the preloads are solved exactly: body vertical without pitch,
    /// wheel free in x, rod 1 free about o. Every other variant with a vertical body is a
    /// restriction of it, so its equilibrium holds there too.
    pub const BALANCE: Self = Self {
        body: BodyGuide::Vertical,
        wheel: WheelGuide::FreeX,
        metatarsal: Metatarsal::Revolute,
    };

    /// Every combination, for `kangaroo modes --all`.
    pub fn all() -> Vec<Self> {
        let mut v = Vec::new();
        for body in [
            BodyGuide::Vertical,
            BodyGuide::VerticalPitch,
            BodyGuide::Free,
        ] {
            for wheel in [WheelGuide::Vertical, WheelGuide::FreeX] {
                for metatarsal in [Metatarsal::Fixed, Metatarsal::Revolute] {
                    v.push(Self {
                        body,
                        wheel,
                        metatarsal,
                    });
                }
            }
        }
        v
    }

    /// A short name such as `body=vertical,wheel=vertical,metatarsal=fixed`.
    pub fn label(&self) -> String {
        format!(
            "body={},wheel={},metatarsal={}",
            self.body.name(),
            self.wheel.name(),
            self.metatarsal.name()
        )
    }
}

impl BodyGuide {
    /// The name used in model files.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Vertical => "vertical",
            Self::VerticalPitch => "vertical_pitch",
            Self::Free => "free",
        }
    }
}

impl WheelGuide {
    /// The name used in model files.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Vertical => "vertical",
            Self::FreeX => "free_x",
        }
    }
}

impl Metatarsal {
    /// The name used in model files.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Fixed => "fixed",
            Self::Revolute => "revolute",
        }
    }
}

/// How the spring preloads are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PreloadMethod {
    /// Solve exactly in [`Variant::BALANCE`] and use the result in every variant.
    JointBalance,
    /// Least squares in the run's own variant (the nearest equilibrium where none is exact).
    LeastSquares,
}

/// The kangaroo-leg model: everything mechanical.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegParams {
    /// Rod 1, metatarsal (Table 4: 0.28 m, 6 kg, 0.12 kg·m², 159.4°).
    pub metatarsal: Rod,
    /// Rod 2, tibia-fibula (Table 4: 0.42 m, 8 kg, 0.05 kg·m², 56.3°).
    pub tibia: Rod,
    /// Rod 3, femur (Table 4: 0.21 m, 4 kg, 0.47 kg·m², 156.5°).
    pub femur: Rod,
    /// Rod 4, the vehicle body (Table 4: 0.26 m, sprung mass 450 kg, 0.15 kg·m², 0°).
    pub body: Rod,
    /// Ankle position along rod 1, l_oa / l_ob (section 2: 2/3).
    pub ankle_ratio: f64,
    /// Foot line: heel b to the midpoint of rod 2 (Table 4: 3.18e4 N/m, 2276 N·s/m).
    pub foot: LineParams,
    /// Calf line: midpoint of rod 2 to the midpoint of rod 3 (Table 4: 1.26e4 N/m, 1451 N·s/m).
    pub calf: LineParams,
    /// Thigh line: knee c to the front end of rod 4 (Table 4: 3.84e4 N/m, 2498 N·s/m).
    pub thigh: LineParams,
    /// Tyre and wheel.
    pub tyre: TyreParams,
    /// Bump stops (Table 5).
    pub stops: StopParams,
    /// Gravitational acceleration [m/s²].
    pub gravity: f64,
}

impl Default for LegParams {
    fn default() -> Self {
        let rod = |length, mass, inertia, angle_deg| Rod {
            length,
            mass,
            inertia,
            angle_deg,
        };
        let line = |stiffness, damping| LineParams { stiffness, damping };
        let travel = |min_deg, max_deg| Travel { min_deg, max_deg };
        Self {
            metatarsal: rod(0.28, 6.0, 0.12, 159.4),
            tibia: rod(0.42, 8.0, 0.05, 56.3),
            femur: rod(0.21, 4.0, 0.47, 156.5),
            body: rod(0.26, 450.0, 0.15, 0.0),
            ankle_ratio: 2.0 / 3.0,
            foot: line(3.18e4, 2276.0),
            calf: line(1.26e4, 1451.0),
            thigh: line(3.84e4, 2498.0),
            tyre: TyreParams {
                mass: 40.0,
                stiffness: 2.0e5,
                damping: 500.0,
            },
            stops: StopParams {
                law: StopLawKind::Linear,
                stiffness: 2.0e5,
                damping: 500.0,
                exponent: 2.2,
                reference_deg: 1.0,
                full_damping_deg: 0.5,
                theta1: travel(137.0, 168.5),
                theta2: travel(52.8, 64.2),
                theta3: travel(138.0, 162.7),
            },
            gravity: 9.81,
        }
    }
}
