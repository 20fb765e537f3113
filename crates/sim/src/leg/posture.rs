//! The leg's posture at a recorded instant: every rod, joint, line end and the body placed by
//! the model's own kinematics from the coordinates a run recorded, and which bump stops are in
//! contact, for drawing the leg to scale (`kangaroo animate`).
//!
//! A row of `trajectory.csv` holds the wheel centre's and the body centroid's rise from the
//! start [m] and the absolute rod angles θ1…θ4 (Table 4, Eq. 2). Each coordinate of the leg's
//! [`System`](kangaroo_mechanics::System) in the model's variant is one of these, but for the
//! wheel carrier's horizontal slide of a `free_x` leg, which is not recorded: the hip's loop
//! closure is linear in that slide (it translates the whole chain from o to the hip), so one
//! Newton step on the loop's horizontal equation gives it exactly. The posture is then checked
//! against every recorded value (the loop closed, the rod angles, the wheel and body heights)
//! to [`POSTURE_TOLERANCE`]: a trajectory of another model is an error, never a wrong drawing.

use crate::error::ModelError;
use crate::leg::assemble::build_leg;
use crate::model::model_file::Model;
use kangaroo_mechanics::{Leg, Local, PointRef, Workspace};

/// Largest mismatch allowed between a posture and the row it is read from, in metres (loop
/// closure, wheel and body heights) and radians (rod angles): `trajectory.csv` holds 12
/// significant digits, so a row of the same model agrees to ~1e-10.
pub const POSTURE_TOLERANCE: f64 = 1e-6;

/// The recorded coordinates of one instant (the channels of `trajectory.csv`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordedPose {
    /// `wheel_z_m`: the wheel centre's rise from the start [m].
    pub wheel_z_m: f64,
    /// `body_z_m`: the body centroid's rise from the start [m].
    pub body_z_m: f64,
    /// `theta1_deg` … `theta4_deg`: absolute angles of rods 1–4 from +x [deg].
    pub theta_deg: [f64; 4],
}

/// Whether a bump stop is in contact at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct StopContact {
    /// The stop's name (`theta1`, …).
    pub name: String,
    /// Which rod it limits (0–2: rods 1–3).
    pub rod: usize,
    /// The limited angle [deg].
    pub angle_deg: f64,
    /// `true` when the angle is beyond a limit.
    pub contact: bool,
}

/// The leg drawn at one instant, world coordinates [m] (x forward, z up, the wheel centre at
/// the origin at rest).
#[derive(Debug, Clone, PartialEq)]
pub struct Posture {
    /// The wheel centre o.
    pub wheel: [f64; 2],
    /// Rods 1–3, each from its proximal joint to its far end: o → heel b, ankle a → knee c,
    /// knee c → hip d.
    pub rods: [[[f64; 2]; 2]; 3],
    /// The ankle a on rod 1.
    pub ankle: [f64; 2],
    /// The body (rod 4), from the hip d to its front end.
    pub body: [[f64; 2]; 2],
    /// The body's centroid.
    pub body_centroid: [f64; 2],
    /// The foot, calf and thigh lines (spring, damper and muscle), each from one attachment
    /// point to the other.
    pub lines: Vec<[[f64; 2]; 2]>,
    /// Every bump stop.
    pub stops: Vec<StopContact>,
}

/// The leg of a model, placed at recorded instants.
#[derive(Debug, Clone)]
pub struct LegFigure {
    leg: Leg,
    ws: Workspace,
    /// Coordinates of the last posture, all of them.
    q: Vec<f64>,
    /// Rods 1–4's lengths [m].
    lengths: [f64; 4],
    /// Where the ankle is on rod 1 (`leg.ankle_ratio`).
    ankle_ratio: f64,
    /// Distance from the hip to the body frame's origin along rod 4 [m].
    offset: f64,
    /// Wheel-centre and body-centroid heights at the start [m].
    start: [f64; 2],
}

impl LegFigure {
    /// The leg of `model` as its runs build it ([`build_leg`]: the same geometry, variant and
    /// static posture).
    pub fn new(model: &Model) -> Result<Self, ModelError> {
        let (leg, _) = build_leg(model)?;
        let p = &model.leg;
        let lengths = [
            p.metatarsal.length,
            p.tibia.length,
            p.femur.length,
            p.body.length,
        ];
        let q: Vec<f64> = leg.system.coords.iter().map(|c| c.reference).collect();
        let mut ws = leg.system.workspace();
        leg.system.place(&mut ws, &q);
        let start = [
            leg.system.point(&ws, &leg.wheel_centre).p[1],
            leg.system.point(&ws, &leg.body_centroid).p[1],
        ];
        Ok(Self {
            offset: lengths[3] / 2.0 - leg.body_centroid.local[0],
            ws,
            q,
            lengths,
            ankle_ratio: p.ankle_ratio,
            start,
            leg,
        })
    }

    /// The tyre's static compression δ₀ [m]: the road under the wheel centre lies δ₀ above
    /// where an uncompressed tyre would touch it at rest (`kangaroo_mechanics::Tyre`).
    pub fn static_tyre_deflection(&self) -> f64 {
        self.leg
            .system
            .tyres
            .first()
            .map_or(0.0, |t| t.static_deflection)
    }

    /// The posture of the recorded instant `pose`; `row` names it in errors.
    pub fn posture(&mut self, pose: &RecordedPose, row: &str) -> Result<Posture, ModelError> {
        let bad = |what: &str, value: String, allowed: String| ModelError::Invalid {
            key: format!("{row}: {what}"),
            value,
            allowed,
        };
        let values = [pose.wheel_z_m, pose.body_z_m]
            .into_iter()
            .chain(pose.theta_deg);
        if let Some(v) = values.clone().find(|v| !v.is_finite()) {
            return Err(bad(
                "a recorded coordinate",
                v.to_string(),
                "finite wheel_z_m, body_z_m and theta1_deg … theta4_deg".into(),
            ));
        }
        let residual = self.place(pose, &bad)?;
        self.check(pose, residual, &bad)?;
        Ok(self.read())
    }

    /// Sets every coordinate from `pose`, solving the unrecorded horizontal slide of the wheel;
    /// returns the loop-closure residual of the posture [m].
    fn place(
        &mut self,
        pose: &RecordedPose,
        bad: &dyn Fn(&str, String, String) -> ModelError,
    ) -> Result<f64, ModelError> {
        let sys = &self.leg.system;
        let mut slide = None;
        for (k, c) in sys.coords.iter().enumerate() {
            self.q[k] = match c.name.as_str() {
                "theta1" => pose.theta_deg[0].to_radians(),
                "theta2" => pose.theta_deg[1].to_radians(),
                "theta3" => pose.theta_deg[2].to_radians(),
                "theta4" => pose.theta_deg[3].to_radians(),
                "z_wheel" => c.reference + pose.wheel_z_m,
                "z_body" => c.reference + pose.body_z_m,
                "x_wheel" => {
                    slide = Some(k);
                    c.reference
                }
                other => {
                    return Err(bad(
                        "the leg's coordinates",
                        format!("`{other}`"),
                        "a leg whose coordinates trajectory.csv records (z_wheel, x_wheel, theta1 … theta4, z_body)".into(),
                    ));
                }
            };
        }
        let mut residual = sys.place(&mut self.ws, &self.q);
        if let (Some(k), Some(lp)) = (slide, sys.loops.first()) {
            // The residual's x is linear in the slide, which moves every point of one side.
            let (a, b) = (sys.point(&self.ws, &lp.a), sys.point(&self.ws, &lp.b));
            let slope = a.j[0][k] - b.j[0][k];
            if slope != 0.0 {
                self.q[k] -= (a.p[0] - b.p[0]) / slope;
                residual = sys.place(&mut self.ws, &self.q);
            }
        }
        Ok(residual)
    }

    /// Checks the placed posture against every recorded value.
    fn check(
        &self,
        pose: &RecordedPose,
        residual: f64,
        bad: &dyn Fn(&str, String, String) -> ModelError,
    ) -> Result<(), ModelError> {
        let sys = &self.leg.system;
        let other_run = "a row of a run of the model in summary.json (are trajectory.csv and summary.json from one `kangaroo simulate` run?)";
        if residual > POSTURE_TOLERANCE {
            return Err(bad(
                "the hip's loop closure",
                format!("{residual:.3e} m"),
                other_run.into(),
            ));
        }
        let mut bodies = self.leg.index.rods.to_vec();
        bodies.push(self.leg.index.body);
        for (i, &b) in bodies.iter().enumerate() {
            let (got, want) = (self.ws.frames[b].angle, pose.theta_deg[i].to_radians());
            if (got - want).abs() > POSTURE_TOLERANCE {
                return Err(bad(
                    &format!("theta{}_deg", i + 1),
                    pose.theta_deg[i].to_string(),
                    format!(
                        "{other_run}; the leg's kinematics give {:.6}°",
                        got.to_degrees()
                    ),
                ));
            }
        }
        let heights = [
            ("wheel_z_m", &self.leg.wheel_centre, pose.wheel_z_m, 0),
            ("body_z_m", &self.leg.body_centroid, pose.body_z_m, 1),
        ];
        for (name, point, want, i) in heights {
            let got = sys.point(&self.ws, point).p[1] - self.start[i];
            if (got - want).abs() > POSTURE_TOLERANCE {
                return Err(bad(
                    name,
                    want.to_string(),
                    format!("{other_run}; the leg's kinematics give {got:.9} m"),
                ));
            }
        }
        Ok(())
    }

    /// The placed posture's points and stop contacts.
    fn read(&self) -> Posture {
        let sys = &self.leg.system;
        let frames = &self.ws.frames;
        let at = |body: usize, r: Local| frames[body].position(r);
        let [r1, r2, r3] = self.leg.index.rods;
        let b = self.leg.index.body;
        let [l1, l2, l3, l4] = self.lengths;
        let point = |p: &PointRef| sys.point(&self.ws, p).p;
        Posture {
            wheel: point(&self.leg.wheel_centre),
            rods: [
                [at(r1, [0.0, 0.0]), at(r1, [l1, 0.0])],
                [at(r2, [0.0, 0.0]), at(r2, [l2, 0.0])],
                [at(r3, [0.0, 0.0]), at(r3, [l3, 0.0])],
            ],
            ankle: at(r1, [self.ankle_ratio * l1, 0.0]),
            body: [at(b, [-self.offset, 0.0]), at(b, [l4 - self.offset, 0.0])],
            body_centroid: point(&self.leg.body_centroid),
            lines: sys
                .lines
                .iter()
                .map(|l| [point(&l.from), point(&l.to)])
                .collect(),
            stops: sys
                .stops
                .iter()
                .map(|s| {
                    let rel = s.relative_to.map_or(0.0, |r| frames[r].angle);
                    let angle = frames[s.body].angle - rel;
                    StopContact {
                        name: s.name.clone(),
                        rod: self
                            .leg
                            .index
                            .rods
                            .iter()
                            .position(|&r| r == s.body)
                            .unwrap_or(0),
                        angle_deg: angle.to_degrees(),
                        contact: angle < s.min || angle > s.max,
                    }
                })
                .collect(),
        }
    }
}
