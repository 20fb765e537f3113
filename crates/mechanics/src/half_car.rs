//! A half vehicle in the pitch plane: a body with heave and pitch on a front and a rear
//! suspension, each a kangaroo leg or a conventional corner, assembled as one [`System`].
//!
//! The body slides vertically on a massless slider at its centre of gravity (surge held, as a
//! drivetrain holds it) and turns about it (pitch, positive nose up: the body's +x axis is
//! forward). Each wheel carrier slides along the body's vertical axis, the quarter model's
//! guide now carried by the pitching body, so each leg variant keeps its meaning relative to
//! the body:
//!
//! - a kangaroo corner is the quarter leg ([`crate::build_leg`]) with its wheel carrier on the
//!   body instead of the ground, rod 1 fixed to the carrier or pinned at o, and the hip d
//!   pinned to the body (the loop of [`crate::BodyGuide::Vertical`], closed on the vehicle);
//!   its thigh line ends on the body where rod 4 ends in the quarter leg, and its bump stops
//!   limit the rods' angles from the body's (joint limits);
//! - a conventional corner is the quarter car's strut ([`crate::build_quarter_car`]) between
//!   the carrier and the body above it.
//!
//! The wheel centres sit at `z = 0` at rest and the CG `cg_height` above them; the tyres are
//! [`System::tyres`] `[front, rear]`, each on its own road. With the CG `a` behind the front
//! axle and `b` ahead of the rear one (`a + b` the wheelbase), heave `z` and pitch `θ` move the
//! body above the axles by `z + aθ` (front) and `z − bθ` (rear) to first order.

use crate::body::{Body, Coord, CoordKind, Joint, Local, PointRef};
use crate::equilibrium::{Balance, solve_balance, static_force};
use crate::error::MechError;
use crate::kangaroo::{set_reference_lengths, stop_law};
use crate::leg_variants::hip_at_rest;
use crate::line::Line;
use crate::params::{LegParams, Metatarsal, Travel, WheelGuide};
use crate::stop::AngleStop;
use crate::system::{Coincidence, System};
use crate::tyre::Tyre;
use serde::{Deserialize, Serialize};

/// A kangaroo leg at one axle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KangarooCorner {
    /// The leg: rods 1–3, lines, tyre and stops as in the quarter model. Rod 4's length and
    /// angle place the thigh line's end on the vehicle body; its mass and inertia are the
    /// vehicle body's share and are not used (the body is [`HalfCarParams::body_mass`]).
    pub leg: LegParams,
    /// How the wheel carrier slides on the body: along its vertical axis, or also along its
    /// fore-aft axis.
    pub wheel: WheelGuide,
    /// Rod 1 fixed to the carrier or pinned at o.
    pub metatarsal: Metatarsal,
}

/// A conventional strut at one axle: the quarter car's corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConventionalCorner {
    /// Unsprung mass [kg].
    pub unsprung_mass: f64,
    /// Strut spring rate [N/m].
    pub stiffness: f64,
    /// Strut damping [N·s/m].
    pub damping: f64,
    /// Tyre stiffness [N/m].
    pub tyre_stiffness: f64,
    /// Tyre damping [N·s/m].
    pub tyre_damping: f64,
}

/// The suspension at one axle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
// Built once per run, never in a loop: kept `Copy` rather than boxing the leg.
#[allow(clippy::large_enum_variant)]
pub enum Corner {
    /// A kangaroo leg.
    Kangaroo(KangarooCorner),
    /// A conventional strut.
    Conventional(ConventionalCorner),
}

impl Corner {
    /// The number of static-balance unknowns: the preloads and the tyre force.
    fn unknowns(&self) -> usize {
        match self {
            Corner::Kangaroo(_) => 4,
            Corner::Conventional(_) => 2,
        }
    }

    /// The number of line actuators (muscles or the strut's force).
    pub fn actuators(&self) -> usize {
        match self {
            Corner::Kangaroo(_) => 3,
            Corner::Conventional(_) => 1,
        }
    }
}

/// A half vehicle: the body and its two corners.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalfCarParams {
    /// Body (sprung) mass [kg].
    pub body_mass: f64,
    /// Body pitch moment of inertia about the CG [kg·m²].
    pub pitch_inertia: f64,
    /// Wheelbase, front to rear wheel centre [m].
    pub wheelbase: f64,
    /// Distance from the front wheel centre back to the CG [m], in (0, wheelbase).
    pub cg_to_front: f64,
    /// Height of the CG above the wheel centres at rest [m].
    pub cg_height: f64,
    /// Front suspension.
    pub front: Corner,
    /// Rear suspension.
    pub rear: Corner,
    /// Gravitational acceleration [m/s²].
    pub gravity: f64,
}

impl HalfCarParams {
    /// The paper's leg at both axles under a body of twice the quarter's sprung mass: 900 kg,
    /// a 2.6 m wheelbase with 55 % of the weight on the front axle, a dynamic index
    /// `I/(m a b)` of 1.1, and the CG 0.5 m above the wheel centres, about the hips' height
    /// (`docs/model.md`).
    pub fn kangaroo() -> Self {
        let leg = LegParams::default();
        let corner = Corner::Kangaroo(KangarooCorner {
            leg,
            wheel: WheelGuide::Vertical,
            metatarsal: Metatarsal::Fixed,
        });
        Self::with_corners(corner, corner)
    }

    /// A body as [`HalfCarParams::kangaroo`]'s on conventional corners of the quarter car's
    /// wheel and tyre, with the given strut rates and dampers `[front, rear]`.
    pub fn conventional(stiffness: [f64; 2], damping: [f64; 2]) -> Self {
        let q = crate::QuarterCarParams::default();
        let corner = |i: usize| {
            Corner::Conventional(ConventionalCorner {
                unsprung_mass: q.unsprung_mass,
                stiffness: stiffness[i],
                damping: damping[i],
                tyre_stiffness: q.tyre_stiffness,
                tyre_damping: q.tyre_damping,
            })
        };
        Self::with_corners(corner(0), corner(1))
    }

    fn with_corners(front: Corner, rear: Corner) -> Self {
        let (body_mass, wheelbase, cg_to_front) = (900.0, 2.6, 1.17);
        Self {
            body_mass,
            // 1.1 · 900 · 1.17 · 1.43: a dynamic index of 1.1.
            pitch_inertia: 1656.369,
            wheelbase,
            cg_to_front,
            cg_height: 0.5,
            front,
            rear,
            gravity: 9.81,
        }
    }

    /// Distance from the CG back to the rear wheel centre, `b` [m].
    pub fn cg_to_rear(&self) -> f64 {
        self.wheelbase - self.cg_to_front
    }

    /// The dynamic index `I/(m a b)`: 1 decouples the front and rear ends.
    pub fn dynamic_index(&self) -> f64 {
        self.pitch_inertia / (self.body_mass * self.cg_to_front * self.cg_to_rear())
    }

    /// The static share of the body's weight on each axle `[front, rear]` [N], from the CG
    /// split alone.
    pub fn axle_loads(&self) -> [f64; 2] {
        let w = self.body_mass * self.gravity;
        [
            w * self.cg_to_rear() / self.wheelbase,
            w * self.cg_to_front / self.wheelbase,
        ]
    }
}

/// Which axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axle {
    /// The front axle.
    Front,
    /// The rear axle.
    Rear,
}

impl Axle {
    /// Front, then rear.
    pub const BOTH: [Axle; 2] = [Axle::Front, Axle::Rear];

    /// `front` or `rear`.
    pub fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

/// Where a corner's parts are in an assembled half car.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CornerIndex {
    /// The wheel carrier body (the wheel centre at its origin).
    pub wheel: usize,
    /// Rods 1–3 of a kangaroo corner.
    pub rods: Option<[usize; 3]>,
    /// The corner's first line; its lines follow on (a kangaroo corner's three, a strut's one).
    pub first_line: usize,
    /// The corner's first bump stop (a kangaroo corner's three; none on a strut).
    pub first_stop: usize,
}

/// An assembled half car.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCar {
    /// The multibody system; its tyres are `[front, rear]`.
    pub system: System,
    /// The vehicle body.
    pub body: usize,
    /// The corners, `[front, rear]`.
    pub corners: [CornerIndex; 2],
    /// The body's CG.
    pub centroid: PointRef,
}

impl HalfCar {
    /// A point of the body `x` forward of the CG and `z` above it [m].
    pub fn body_point(&self, x: f64, z: f64) -> PointRef {
        PointRef::on(self.body, [x, z])
    }
}

/// The unknowns of the static balance, per corner: a kangaroo corner's foot, calf and thigh
/// preloads and tyre force [N], a strut's preload and tyre force.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HalfCarPreloads {
    /// Front corner's, in that order.
    pub front: Vec<f64>,
    /// Rear corner's.
    pub rear: Vec<f64>,
}

impl HalfCarPreloads {
    /// The static tyre force of each corner `[front, rear]` [N].
    pub fn tyre_forces(&self) -> [f64; 2] {
        [
            *self.front.last().unwrap_or(&0.0),
            *self.rear.last().unwrap_or(&0.0),
        ]
    }
}

/// Strut length of a conventional corner at rest [m] (only its direction matters while it is
/// positive), the quarter car's.
pub const STRUT_LENGTH: f64 = 0.3;

/// Builds the half car with the given preloads. With `balance`, every kangaroo corner is built
/// with its carrier free fore and aft and rod 1 pinned, the variant whose joints all carry the
/// static load (see [`equilibrium_half_car`]).
pub fn build_half_car(
    p: &HalfCarParams,
    preloads: &HalfCarPreloads,
    balance: bool,
) -> Result<HalfCar, MechError> {
    check(p)?;
    let mut b = Builder::default();
    let heave = b.coord("z_body", CoordKind::Length, 0.0, false);
    let slider = b.body(
        "body_slider",
        0.0,
        0.0,
        None,
        Joint::Prismatic {
            at: [0.0, p.cg_height],
            axis: [0.0, 1.0],
            coord: heave,
            angle: 0.0,
        },
    );
    let pitch = b.coord("pitch", CoordKind::Angle, 0.0, false);
    let body = b.body(
        "body",
        p.body_mass,
        p.pitch_inertia,
        Some(slider),
        Joint::Revolute {
            at: [0.0; 2],
            coord: pitch,
        },
    );
    let mut corners = Vec::with_capacity(2);
    for (axle, corner, x, pre) in [
        (Axle::Front, &p.front, p.cg_to_front, &preloads.front),
        (Axle::Rear, &p.rear, -p.cg_to_rear(), &preloads.rear),
    ] {
        let at = [x, -p.cg_height];
        let pre = |i: usize| pre.get(i).copied().unwrap_or(0.0);
        corners.push(match corner {
            Corner::Kangaroo(k) => b.kangaroo(axle, k, body, at, [pre(0), pre(1), pre(2)], balance),
            Corner::Conventional(c) => b.conventional(axle, c, body, at, pre(0)),
        });
        let tyre_force = pre(corner.unknowns() - 1);
        let (stiffness, damping) = match corner {
            Corner::Kangaroo(k) => (k.leg.tyre.stiffness, k.leg.tyre.damping),
            Corner::Conventional(c) => (c.tyre_stiffness, c.tyre_damping),
        };
        b.tyres.push(Tyre {
            at: PointRef::on(
                corners.last().map_or(0, |c: &CornerIndex| c.wheel),
                [0.0; 2],
            ),
            stiffness,
            damping,
            static_deflection: tyre_force / stiffness,
            reference_height: 0.0,
        });
    }
    let Builder {
        coords,
        bodies,
        mut lines,
        tyres,
        stops,
        loops,
    } = b;
    set_reference_lengths(&coords, &bodies, &mut lines);
    let system = System::new(coords, bodies, lines, tyres, stops, loops, p.gravity)?;
    Ok(HalfCar {
        system,
        body,
        corners: [corners[0], corners[1]],
        centroid: PointRef::on(body, [0.0; 2]),
    })
}

/// Builds the half car with its preloads solved so that the body rests level at the design
/// posture under gravity: every preload and tyre force at once, in the variant where each
/// kangaroo corner's carrier is free fore and aft and its rod 1 pinned (so each of its joints
/// carries its share, as [`crate::PreloadMethod::JointBalance`] does for the quarter leg), with
/// the body's heave and pitch. The count of unknowns equals the count of equations (4 + 4
/// against 3 + 3 + 2 for two legs, 2 + 2 against 1 + 1 + 2 for two struts), so the balance is
/// exact when it is regular. Returns the half car in its own variants and the balance there.
pub fn equilibrium_half_car(
    p: &HalfCarParams,
) -> Result<(HalfCar, HalfCarPreloads, Balance), MechError> {
    check(p)?;
    let (nf, nr) = (p.front.unknowns(), p.rear.unknowns());
    let split = |x: &[f64]| HalfCarPreloads {
        front: x[..nf].to_vec(),
        rear: x[nf..nf + nr].to_vec(),
    };
    let make = |x: &[f64]| build_half_car(p, &split(x), true).map(|c| c.system);
    let solved = solve_balance(nf + nr, &make)?;
    let preloads = split(&solved.x);
    let car = build_half_car(p, &preloads, false)?;
    let residual = static_force(&car.system)?;
    Ok((
        car,
        preloads,
        Balance {
            x: solved.x,
            residual,
        },
    ))
}

/// Checks the vehicle's own data (the legs' are the quarter model's).
fn check(p: &HalfCarParams) -> Result<(), MechError> {
    let bad = |key: &str, value: f64, fix: &str| {
        Err(MechError::Invalid(format!(
            "vehicle.{key} = {value}: {fix}"
        )))
    };
    if !(p.body_mass.is_finite() && p.body_mass > 0.0) {
        return bad("body_mass", p.body_mass, "give a positive mass in kg");
    }
    if !(p.pitch_inertia.is_finite() && p.pitch_inertia > 0.0) {
        return bad(
            "pitch_inertia",
            p.pitch_inertia,
            "give a positive moment of inertia in kg·m²",
        );
    }
    if !(p.wheelbase.is_finite() && p.wheelbase > 0.0) {
        return bad("wheelbase_m", p.wheelbase, "give a positive length in m");
    }
    if !(p.cg_to_front.is_finite() && p.cg_to_front > 0.0 && p.cg_to_front < p.wheelbase) {
        return bad(
            "cg_to_front_m",
            p.cg_to_front,
            &format!(
                "the CG must lie between the axles: give a value in (0, wheelbase_m = {})",
                p.wheelbase
            ),
        );
    }
    if !p.cg_height.is_finite() {
        return bad("cg_height_m", p.cg_height, "give a finite height in m");
    }
    Ok(())
}

/// The structure being assembled.
#[derive(Default)]
struct Builder {
    coords: Vec<Coord>,
    bodies: Vec<Body>,
    lines: Vec<Line>,
    tyres: Vec<Tyre>,
    stops: Vec<AngleStop>,
    loops: Vec<Coincidence>,
}

impl Builder {
    fn coord(&mut self, name: &str, kind: CoordKind, reference: f64, dependent: bool) -> usize {
        self.coords.push(Coord {
            name: name.into(),
            kind,
            reference,
            dependent,
        });
        self.coords.len() - 1
    }

    fn body(
        &mut self,
        name: &str,
        mass: f64,
        inertia: f64,
        parent: Option<usize>,
        joint: Joint,
    ) -> usize {
        self.body_at(name, mass, inertia, [0.0; 2], parent, joint)
    }

    fn body_at(
        &mut self,
        name: &str,
        mass: f64,
        inertia: f64,
        centroid: Local,
        parent: Option<usize>,
        joint: Joint,
    ) -> usize {
        self.bodies.push(Body {
            name: name.into(),
            mass,
            inertia,
            centroid,
            parent,
            joint,
        });
        self.bodies.len() - 1
    }

    /// The wheel carrier of `axle` on `body` at `at` (body frame), sliding along the body's
    /// vertical axis and, with `free_x`, on a massless slider along its fore-aft axis.
    fn carrier(&mut self, axle: Axle, body: usize, at: Local, mass: f64, free_x: bool) -> usize {
        let a = axle.name();
        let (parent, at) = if free_x {
            let coord = self.coord(&format!("x_wheel_{a}"), CoordKind::Length, 0.0, false);
            let slider = self.body(
                &format!("wheel_x_slider_{a}"),
                0.0,
                0.0,
                Some(body),
                Joint::Prismatic {
                    at,
                    axis: [1.0, 0.0],
                    coord,
                    angle: 0.0,
                },
            );
            (slider, [0.0; 2])
        } else {
            (body, at)
        };
        let coord = self.coord(&format!("z_wheel_{a}"), CoordKind::Length, 0.0, false);
        self.body(
            &format!("wheel_{a}"),
            mass,
            0.0,
            Some(parent),
            Joint::Prismatic {
                at,
                axis: [0.0, 1.0],
                coord,
                angle: 0.0,
            },
        )
    }

    /// A kangaroo leg at `axle`, its wheel centre at `at` on the body at rest.
    fn kangaroo(
        &mut self,
        axle: Axle,
        k: &KangarooCorner,
        body: usize,
        at: Local,
        preloads: [f64; 3],
        balance: bool,
    ) -> CornerIndex {
        let p = &k.leg;
        let a = axle.name();
        let rad = f64::to_radians;
        let free_x = balance || k.wheel == WheelGuide::FreeX;
        let wheel = self.carrier(axle, body, at, p.tyre.mass, free_x);
        let rod1 = &p.metatarsal;
        let joint1 = if balance || k.metatarsal == Metatarsal::Revolute {
            Joint::Revolute {
                at: [0.0; 2],
                coord: self.coord(
                    &format!("theta1_{a}"),
                    CoordKind::Angle,
                    rad(rod1.angle_deg),
                    false,
                ),
            }
        } else {
            Joint::Locked {
                at: [0.0; 2],
                angle: rad(rod1.angle_deg),
            }
        };
        let centroid = |r: &crate::params::Rod| [r.length / 2.0, 0.0];
        let r1 = self.body_at(
            &format!("metatarsal_{a}"),
            rod1.mass,
            rod1.inertia,
            centroid(rod1),
            Some(wheel),
            joint1,
        );
        let coord2 = self.coord(
            &format!("theta2_{a}"),
            CoordKind::Angle,
            rad(p.tibia.angle_deg),
            true,
        );
        let r2 = self.body_at(
            &format!("tibia_{a}"),
            p.tibia.mass,
            p.tibia.inertia,
            centroid(&p.tibia),
            Some(r1),
            Joint::Revolute {
                at: [p.ankle_ratio * rod1.length, 0.0],
                coord: coord2,
            },
        );
        let coord3 = self.coord(
            &format!("theta3_{a}"),
            CoordKind::Angle,
            rad(p.femur.angle_deg),
            true,
        );
        let r3 = self.body_at(
            &format!("femur_{a}"),
            p.femur.mass,
            p.femur.inertia,
            centroid(&p.femur),
            Some(r2),
            Joint::Revolute {
                at: [p.tibia.length, 0.0],
                coord: coord3,
            },
        );
        let hip_rel = hip_at_rest(p);
        let hip = [at[0] + hip_rel[0], at[1] + hip_rel[1]];
        self.loops.push(Coincidence {
            a: PointRef::on(r3, [p.femur.length, 0.0]),
            b: PointRef::on(body, hip),
        });
        let th4 = rad(p.body.angle_deg);
        let thigh_end = [
            hip[0] + p.body.length * th4.cos(),
            hip[1] + p.body.length * th4.sin(),
        ];
        let first_line = self.lines.len();
        let on = PointRef::on;
        let actuator0 = self.lines.iter().filter(|l| l.actuator.is_some()).count();
        for (i, (name, from, to, lp)) in [
            (
                "foot",
                on(r1, [rod1.length, 0.0]),
                on(r2, [p.tibia.length / 2.0, 0.0]),
                &p.foot,
            ),
            (
                "calf",
                on(r2, [p.tibia.length / 2.0, 0.0]),
                on(r3, [p.femur.length / 2.0, 0.0]),
                &p.calf,
            ),
            ("thigh", on(r3, [0.0, 0.0]), on(body, thigh_end), &p.thigh),
        ]
        .into_iter()
        .enumerate()
        {
            self.lines.push(Line {
                name: format!("{name}_{a}"),
                from,
                to,
                stiffness: lp.stiffness,
                damping: lp.damping,
                reference_length: 0.0,
                preload: preloads[i],
                actuator: Some(actuator0 + i),
            });
        }
        let first_stop = self.stops.len();
        let stop = |name: &str, rod: usize, t: &Travel| AngleStop {
            name: format!("{name}_{a}"),
            body: rod,
            relative_to: Some(body),
            min: t.min_deg.to_radians(),
            max: t.max_deg.to_radians(),
            law: stop_law(&p.stops),
        };
        let stops = [
            stop("theta1", r1, &p.stops.theta1),
            stop("theta2", r2, &p.stops.theta2),
            stop("theta3", r3, &p.stops.theta3),
        ];
        self.stops.extend(stops);
        CornerIndex {
            wheel,
            rods: Some([r1, r2, r3]),
            first_line,
            first_stop,
        }
    }

    /// A conventional strut at `axle`, its wheel centre at `at` on the body at rest.
    fn conventional(
        &mut self,
        axle: Axle,
        c: &ConventionalCorner,
        body: usize,
        at: Local,
        preload: f64,
    ) -> CornerIndex {
        let wheel = self.carrier(axle, body, at, c.unsprung_mass, false);
        let first_line = self.lines.len();
        let actuator = self.lines.iter().filter(|l| l.actuator.is_some()).count();
        self.lines.push(Line {
            name: format!("strut_{}", axle.name()),
            from: PointRef::on(wheel, [0.0; 2]),
            to: PointRef::on(body, [at[0], at[1] + STRUT_LENGTH]),
            stiffness: c.stiffness,
            damping: c.damping,
            reference_length: 0.0,
            preload,
            actuator: Some(actuator),
        });
        CornerIndex {
            wheel,
            rods: None,
            first_line,
            first_stop: self.stops.len(),
        }
    }
}
