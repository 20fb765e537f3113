//! The paper's kangaroo leg (section 2, Fig. 2, Eq. 2) assembled as a [`System`].
//!
//! Rod frames start at their proximal joint with x along the rod: rod 1 runs from o to the heel
//! b with the ankle a at `ankle_ratio · l1`; rod 2 from a to the knee c; rod 3 from c to the
//! hip d; the body (rod 4) from d forward, its centroid at `l4/2` (Eq. 2). The spring-damper
//! lines follow from the denominators of Eq. 6 (see `docs/model.md`).

use crate::body::{Body, Coord, CoordKind, Joint, PointRef};
use crate::error::MechError;
use crate::kinematics;
use crate::line::Line;
use crate::params::StopLawKind;
use crate::params::{BodyGuide, LegParams, Metatarsal, Variant, WheelGuide};
use crate::stop::{AngleStop, StopLaw};
use crate::stop_impact::ImpactStop;
use crate::stop_linear::LinearStop;
use crate::system::{Coincidence, System};
use crate::tyre::Tyre;

/// Spring preload tensions [N] (positive: tension) and the tyre's static force [N].
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preloads {
    /// Foot line preload tension [N].
    pub foot: f64,
    /// Calf line preload tension [N].
    pub calf: f64,
    /// Thigh line preload tension [N].
    pub thigh: f64,
    /// Static tyre force [N].
    pub tyre: f64,
}

impl Preloads {
    /// As a vector `[foot, calf, thigh, tyre]`.
    pub fn to_array(self) -> [f64; 4] {
        [self.foot, self.calf, self.thigh, self.tyre]
    }

    /// From a vector `[foot, calf, thigh, tyre]`.
    pub fn from_slice(x: &[f64]) -> Self {
        Self {
            foot: x[0],
            calf: x[1],
            thigh: x[2],
            tyre: x[3],
        }
    }
}

/// Where things are in an assembled leg.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LegIndex {
    /// The wheel carrier body (point o at its origin).
    pub wheel: usize,
    /// Rods 1–3.
    pub rods: [usize; 3],
    /// The vehicle body (rod 4).
    pub body: usize,
}

/// An assembled kangaroo leg.
#[derive(Debug, Clone, PartialEq)]
pub struct Leg {
    /// The multibody system.
    pub system: System,
    /// Body indices.
    pub index: LegIndex,
    /// The body's centroid.
    pub body_centroid: PointRef,
    /// The wheel centre o.
    pub wheel_centre: PointRef,
}

/// Builds the leg in a variant with the given preloads.
pub fn build(p: &LegParams, variant: Variant, preloads: &Preloads) -> Result<Leg, MechError> {
    let rad = f64::to_radians;
    let (l1, l2, l3, l4) = (
        p.metatarsal.length,
        p.tibia.length,
        p.femur.length,
        p.body.length,
    );
    let mut coords = Vec::new();
    let mut coord = |name: &str, kind, reference, dependent| {
        coords.push(Coord {
            name: name.into(),
            kind,
            reference,
            dependent,
        });
        coords.len() - 1
    };
    let looped = variant.body != BodyGuide::Free;
    let mut bodies = Vec::new();
    let mut push = |b: Body| {
        bodies.push(b);
        bodies.len() - 1
    };
    let ground = |name: &str, joint| Body {
        name: name.into(),
        mass: 0.0,
        inertia: 0.0,
        centroid: [0.0; 2],
        parent: None,
        joint,
    };
    let slide = |at, axis, coord| Joint::Prismatic {
        at,
        axis,
        coord,
        angle: 0.0,
    };
    let mut wheel_parent = None;
    if variant.wheel == WheelGuide::FreeX {
        let c = coord("x_wheel", CoordKind::Length, 0.0, false);
        wheel_parent = Some(push(ground(
            "wheel_x_slider",
            slide([0.0; 2], [1.0, 0.0], c),
        )));
    }
    let zc = coord("z_wheel", CoordKind::Length, 0.0, false);
    let wheel = push(Body {
        name: "wheel".into(),
        mass: p.tyre.mass,
        parent: wheel_parent,
        ..ground("wheel", slide([0.0; 2], [0.0, 1.0], zc))
    });
    let rod = |name: &str, r: &crate::params::Rod, parent, joint| Body {
        name: name.into(),
        mass: r.mass,
        inertia: r.inertia,
        centroid: [r.length / 2.0, 0.0],
        parent: Some(parent),
        joint,
    };
    let j1 = match variant.metatarsal {
        Metatarsal::Fixed => Joint::Locked {
            at: [0.0; 2],
            angle: rad(p.metatarsal.angle_deg),
        },
        Metatarsal::Revolute => Joint::Revolute {
            at: [0.0; 2],
            coord: coord(
                "theta1",
                CoordKind::Angle,
                rad(p.metatarsal.angle_deg),
                false,
            ),
        },
    };
    let r1 = push(rod("metatarsal", &p.metatarsal, wheel, j1));
    let c2 = coord("theta2", CoordKind::Angle, rad(p.tibia.angle_deg), looped);
    let r2 = push(rod(
        "tibia",
        &p.tibia,
        r1,
        Joint::Revolute {
            at: [p.ankle_ratio * l1, 0.0],
            coord: c2,
        },
    ));
    let c3 = coord("theta3", CoordKind::Angle, rad(p.femur.angle_deg), looped);
    let r3 = push(rod(
        "femur",
        &p.femur,
        r2,
        Joint::Revolute {
            at: [l2, 0.0],
            coord: c3,
        },
    ));
    let hip_ref = {
        // Hip d at the reference posture, for placing the body guide.
        let a = [
            p.ankle_ratio * l1 * rad(p.metatarsal.angle_deg).cos(),
            p.ankle_ratio * l1 * rad(p.metatarsal.angle_deg).sin(),
        ];
        let c = [
            a[0] + l2 * rad(p.tibia.angle_deg).cos(),
            a[1] + l2 * rad(p.tibia.angle_deg).sin(),
        ];
        [
            c[0] + l3 * rad(p.femur.angle_deg).cos(),
            c[1] + l3 * rad(p.femur.angle_deg).sin(),
        ]
    };
    let th4 = rad(p.body.angle_deg);
    let body_rod = |parent, joint, origin_offset: f64| Body {
        name: "body".into(),
        mass: p.body.mass,
        inertia: p.body.inertia,
        centroid: [l4 / 2.0 - origin_offset, 0.0],
        parent,
        joint,
    };
    // `offset`: distance from the hip to the body frame origin along rod 4.
    let (body, offset, loops) = match variant.body {
        BodyGuide::Free => {
            let c4 = coord("theta4", CoordKind::Angle, th4, false);
            (
                push(body_rod(
                    Some(r3),
                    Joint::Revolute {
                        at: [l3, 0.0],
                        coord: c4,
                    },
                    0.0,
                )),
                0.0,
                false,
            )
        }
        BodyGuide::Vertical => {
            let cz = coord("z_body", CoordKind::Length, 0.0, false);
            let joint = Joint::Prismatic {
                at: hip_ref,
                axis: [0.0, 1.0],
                coord: cz,
                angle: th4,
            };
            (push(body_rod(None, joint, 0.0)), 0.0, true)
        }
        BodyGuide::VerticalPitch => {
            let cz = coord("z_body", CoordKind::Length, 0.0, false);
            let centroid_ref = [
                hip_ref[0] + l4 / 2.0 * th4.cos(),
                hip_ref[1] + l4 / 2.0 * th4.sin(),
            ];
            let slider = push(ground("body_slider", slide(centroid_ref, [0.0, 1.0], cz)));
            let c4 = coord("theta4", CoordKind::Angle, th4, false);
            (
                push(body_rod(
                    Some(slider),
                    Joint::Revolute {
                        at: [0.0; 2],
                        coord: c4,
                    },
                    l4 / 2.0,
                )),
                l4 / 2.0,
                true,
            )
        }
    };
    let on = PointRef::on;
    let hip_on_body = on(body, [-offset, 0.0]);
    let loops = if loops {
        vec![Coincidence {
            a: on(r3, [l3, 0.0]),
            b: hip_on_body,
        }]
    } else {
        Vec::new()
    };
    let line = |name: &str, from, to, lp: &crate::params::LineParams, preload, act| Line {
        name: name.into(),
        from,
        to,
        stiffness: lp.stiffness,
        damping: lp.damping,
        reference_length: 0.0,
        preload,
        actuator: Some(act),
    };
    let mut lines = vec![
        line(
            "foot",
            on(r1, [l1, 0.0]),
            on(r2, [l2 / 2.0, 0.0]),
            &p.foot,
            preloads.foot,
            0,
        ),
        line(
            "calf",
            on(r2, [l2 / 2.0, 0.0]),
            on(r3, [l3 / 2.0, 0.0]),
            &p.calf,
            preloads.calf,
            1,
        ),
        line(
            "thigh",
            on(r3, [0.0, 0.0]),
            on(body, [l4 - offset, 0.0]),
            &p.thigh,
            preloads.thigh,
            2,
        ),
    ];
    let stop = |name: &str, body, t: &crate::params::Travel| AngleStop {
        name: name.into(),
        body,
        min: rad(t.min_deg),
        max: rad(t.max_deg),
        law: stop_law(&p.stops),
    };
    let stops = vec![
        stop("theta1", r1, &p.stops.theta1),
        stop("theta2", r2, &p.stops.theta2),
        stop("theta3", r3, &p.stops.theta3),
    ];
    let tyre = Tyre {
        at: on(wheel, [0.0; 2]),
        stiffness: p.tyre.stiffness,
        damping: p.tyre.damping,
        static_deflection: preloads.tyre / p.tyre.stiffness,
        reference_height: 0.0,
    };
    // Reference lengths from the reference posture.
    let mut frames = vec![kinematics::BodyKin::GROUND; bodies.len()];
    let q: Vec<f64> = coords.iter().map(|c| c.reference).collect();
    kinematics::bodies(&bodies, &q, &vec![0.0; q.len()], &mut frames);
    for l in &mut lines {
        let (a, b) = (
            kinematics::point(&frames, &l.from).p,
            kinematics::point(&frames, &l.to).p,
        );
        l.reference_length = (b[0] - a[0]).hypot(b[1] - a[1]);
    }
    let system = System::new(coords, bodies, lines, Some(tyre), stops, loops, p.gravity)?;
    Ok(Leg {
        system,
        index: LegIndex {
            wheel,
            rods: [r1, r2, r3],
            body,
        },
        body_centroid: on(body, [l4 / 2.0 - offset, 0.0]),
        wheel_centre: on(wheel, [0.0; 2]),
    })
}

/// The contact law of the bump stops.
fn stop_law(s: &crate::params::StopParams) -> StopLaw {
    match s.law {
        StopLawKind::Linear => StopLaw::Linear(LinearStop {
            stiffness: s.stiffness,
            damping: s.damping,
        }),
        StopLawKind::Impact => StopLaw::Impact(ImpactStop::new(
            s.stiffness,
            s.exponent,
            s.reference_deg.to_radians(),
            s.damping,
            s.full_damping_deg.to_radians(),
        )),
    }
}
