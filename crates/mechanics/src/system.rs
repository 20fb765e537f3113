//! A planar multibody system in minimal coordinates and its equations of motion.
//!
//! Lagrange's equations (paper Eq. 1) for a tree of rigid bodies with absolute-angle
//! coordinates reduce to `M(q) q̈ + h(q, q̇) = Q(q, q̇, t)` with
//! `M = Σ m Jcᵀ Jc + I eₖ eₖᵀ`, `h = Σ m Jcᵀ a_bias` and `Q = Σ Jᵀ F` over gravity, line
//! forces, the tyre and the bump stops (virtual work; e.g. Shabana, *Computational Dynamics*,
//! ch. 5). Loop closures `Φ(q) = 0` (a hip pinned to a guided body) are handled by coordinate
//! partitioning (Wehage & Haug 1982): the dependent coordinates are solved from `Φ = 0` by
//! Newton's method, `q̇ = S q̇_u`, `q̈ = S q̈_u + s₀`, and the independent accelerations solve
//! `Sᵀ M S q̈_u = Sᵀ (Q − h − M s₀)`.

use crate::body::{Body, Coord, Joint, PointRef};
use crate::error::MechError;
use crate::kinematics::{self, BodyKin, PointKin};
use crate::linalg::{MAX_COORDS, SmallMat};
use crate::line::{Line, LineState};
use crate::stop::{AngleStop, StopState};
use crate::tyre::{Tyre, TyreState};

/// Two points that must coincide (a loop-closing pin): two scalar constraint equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coincidence {
    /// Point on one side of the loop.
    pub a: PointRef,
    /// Point on the other side.
    pub b: PointRef,
}

/// A complete planar multibody model.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// Generalized coordinates.
    pub coords: Vec<Coord>,
    /// Bodies, parents first.
    pub bodies: Vec<Body>,
    /// Line force elements.
    pub lines: Vec<Line>,
    /// The tyre, if any.
    pub tyre: Option<Tyre>,
    /// Bump stops.
    pub stops: Vec<AngleStop>,
    /// Loop closures.
    pub loops: Vec<Coincidence>,
    /// Gravitational acceleration [m/s²].
    pub gravity: f64,
    indep: Vec<usize>,
    dep: Vec<usize>,
}

/// The actuators on the lines: each one's tension given its line's current state, so that an
/// actuator whose force depends on length and rate (a pneumatic muscle) is evaluated on the
/// same kinematics as the line's spring and damper.
pub trait LineActuators {
    /// Tension [N] of actuator `index` ([`Line::actuator`]) on a line of length `length` [m]
    /// lengthening at `rate` [m/s].
    fn tension(&self, index: usize, length: f64, rate: f64) -> f64;
}

/// Tensions held whatever the line's state, indexed by [`Line::actuator`] (zero past the end).
impl<const N: usize> LineActuators for [f64; N] {
    fn tension(&self, index: usize, _length: f64, _rate: f64) -> f64 {
        self.get(index).copied().unwrap_or(0.0)
    }
}

/// What the environment imposes at one instant.
#[derive(Clone, Copy)]
pub struct External<'a> {
    /// Road height under the tyre [m].
    pub road_z: f64,
    /// Road vertical velocity [m/s].
    pub road_vz: f64,
    /// The line actuators.
    pub actuator: &'a dyn LineActuators,
}

impl External<'_> {
    /// A flat road and no actuator force.
    pub const PASSIVE: External<'static> = External {
        road_z: 0.0,
        road_vz: 0.0,
        actuator: &[0.0; 0],
    };
}

/// Power flows at one instant, for the energy balance.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Powers {
    /// Power dissipated by dampers, tyre and stops [W].
    pub dissipation: f64,
    /// Power put in by the road through the tyre [W].
    pub road: f64,
    /// Power put in by the actuators [W].
    pub actuator: f64,
}

/// Scratch space and results of one evaluation; allocate once per system, reuse every step.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// All coordinates (dependent ones solved).
    pub q: [f64; MAX_COORDS],
    /// All coordinate rates.
    pub qd: [f64; MAX_COORDS],
    /// All coordinate accelerations.
    pub qdd: [f64; MAX_COORDS],
    /// Body frames.
    pub frames: Vec<BodyKin>,
    /// Line states.
    pub lines: Vec<LineState>,
    /// Tyre state.
    pub tyre: TyreState,
    /// Stop states.
    pub stops: Vec<StopState>,
    /// Power flows.
    pub powers: Powers,
    mass: SmallMat,
    force: [f64; MAX_COORDS],
    s: [[f64; MAX_COORDS]; MAX_COORDS],
    s0: [f64; MAX_COORDS],
    /// Coordinates of the last loop closure, for the first-order predictor.
    q_last: Option<[f64; MAX_COORDS]>,
    /// Loop-closure Jacobian over the dependent coordinates at the last closure (factorised
    /// in place by the acceleration solve).
    jv: SmallMat,
    /// Reduced mass matrix of the last evaluation (factorised in place by the solve).
    mr: SmallMat,
    /// Reduced force of the last evaluation (the accelerations after the solve).
    fr: [f64; MAX_COORDS],
}

impl System {
    /// Builds and checks a system. Dependent coordinates must match the loop equations
    /// (two per [`Coincidence`]), parents must precede children, prismatic joints need a
    /// non-rotating parent, and each coordinate drives exactly one joint.
    pub fn new(
        coords: Vec<Coord>,
        bodies: Vec<Body>,
        lines: Vec<Line>,
        tyre: Option<Tyre>,
        stops: Vec<AngleStop>,
        loops: Vec<Coincidence>,
        gravity: f64,
    ) -> Result<Self, MechError> {
        let n = coords.len();
        let bad = |s: String| Err(MechError::Invalid(s));
        if n == 0 || n > MAX_COORDS {
            return bad(format!(
                "{n} coordinates; between 1 and {MAX_COORDS} are supported"
            ));
        }
        let mut used = vec![0usize; n];
        let mut rotates = vec![false; bodies.len()];
        for (i, b) in bodies.iter().enumerate() {
            if let Some(p) = b.parent
                && p >= i
            {
                return bad(format!("body `{}` comes before its parent", b.name));
            }
            if !(b.mass >= 0.0 && b.inertia >= 0.0) {
                return bad(format!("body `{}` has negative mass or inertia", b.name));
            }
            let parent_rotates = b.parent.is_some_and(|p| rotates[p]);
            match b.joint {
                Joint::Revolute { coord, .. } => {
                    if coord >= n {
                        return bad(format!("body `{}` uses coordinate {coord}", b.name));
                    }
                    used[coord] += 1;
                    rotates[i] = true;
                }
                Joint::Prismatic { coord, axis, .. } => {
                    if coord >= n {
                        return bad(format!("body `{}` uses coordinate {coord}", b.name));
                    }
                    if parent_rotates {
                        return bad(format!("prismatic body `{}` has a rotating parent", b.name));
                    }
                    if ((axis[0].hypot(axis[1])) - 1.0).abs() > 1e-12 {
                        return bad(format!(
                            "prismatic axis of `{}` is not a unit vector",
                            b.name
                        ));
                    }
                    used[coord] += 1;
                }
                Joint::Locked { .. } => rotates[i] = parent_rotates,
            }
        }
        if let Some(k) = used.iter().position(|&u| u != 1) {
            return bad(format!(
                "coordinate `{}` drives {} joints, not 1",
                coords[k].name, used[k]
            ));
        }
        let check_point = |p: &PointRef| p.body.is_none_or(|b| b < bodies.len());
        for l in &lines {
            if !check_point(&l.from) || !check_point(&l.to) {
                return bad(format!("line `{}` attaches to a missing body", l.name));
            }
        }
        for s in &stops {
            if s.body >= bodies.len() {
                return bad(format!("stop `{}` is on a missing body", s.name));
            }
        }
        let dep: Vec<usize> = (0..n).filter(|&k| coords[k].dependent).collect();
        let indep: Vec<usize> = (0..n).filter(|&k| !coords[k].dependent).collect();
        if dep.len() != 2 * loops.len() {
            return bad(format!(
                "{} dependent coordinates for {} loop equations",
                dep.len(),
                2 * loops.len()
            ));
        }
        if indep.is_empty() {
            return bad("no independent coordinate".into());
        }
        Ok(Self {
            coords,
            bodies,
            lines,
            tyre,
            stops,
            loops,
            gravity,
            indep,
            dep,
        })
    }

    /// Number of independent coordinates (degrees of freedom).
    pub fn dof(&self) -> usize {
        self.indep.len()
    }

    /// Indices of the independent coordinates, in state order.
    pub fn independent(&self) -> &[usize] {
        &self.indep
    }

    /// Reference values of the independent coordinates.
    pub fn reference_state(&self) -> Vec<f64> {
        self.indep
            .iter()
            .map(|&k| self.coords[k].reference)
            .collect()
    }

    /// A workspace sized for this system, holding the reference posture.
    pub fn workspace(&self) -> Workspace {
        let mut q = [0.0; MAX_COORDS];
        for (k, c) in self.coords.iter().enumerate() {
            q[k] = c.reference;
        }
        Workspace {
            q,
            qd: [0.0; MAX_COORDS],
            qdd: [0.0; MAX_COORDS],
            frames: vec![BodyKin::GROUND; self.bodies.len()],
            lines: vec![LineState::default(); self.lines.len()],
            tyre: TyreState::default(),
            stops: vec![StopState::default(); self.stops.len()],
            powers: Powers::default(),
            mass: SmallMat::zeros(self.coords.len()),
            force: [0.0; MAX_COORDS],
            s: [[0.0; MAX_COORDS]; MAX_COORDS],
            s0: [0.0; MAX_COORDS],
            q_last: None,
            jv: SmallMat::zeros(0),
            mr: SmallMat::zeros(0),
            fr: [0.0; MAX_COORDS],
        }
    }

    /// Sets the posture from independent coordinates `qu` and rates `qdu`, solving the loop
    /// closures, and leaves frames with velocities in `ws`.
    pub fn set_state(&self, ws: &mut Workspace, qu: &[f64], qdu: &[f64]) -> Result<(), MechError> {
        let n = self.coords.len();
        for (i, &k) in self.indep.iter().enumerate() {
            ws.q[k] = qu[i];
            ws.qd[k] = qdu[i];
        }
        if self.loops.is_empty() {
            kinematics::bodies(&self.bodies, &ws.q[..n], &ws.qd[..n], &mut ws.frames);
            Ok(())
        } else {
            self.close_loops(ws)
        }
    }

    /// Newton iteration on the dependent coordinates, then their rates from `Φ_q q̇ = 0`.
    /// The dependent coordinates start from a first-order prediction off the last closure,
    /// `q_v ≈ q_v,last + S (q_u − q_u,last)`, so one Newton step usually suffices.
    fn close_loops(&self, ws: &mut Workspace) -> Result<(), MechError> {
        let n = self.coords.len();
        let m = self.dep.len();
        if let Some(last) = ws.q_last {
            for &k in &self.dep {
                let mut q = last[k];
                for (c, &u) in self.indep.iter().enumerate() {
                    q += ws.s[k][c] * (ws.q[u] - last[u]);
                }
                ws.q[k] = q;
            }
        }
        let mut residual = f64::INFINITY;
        for it in 0..30 {
            // Positions and Jacobians do not depend on the rates; those are fixed up below.
            kinematics::bodies(&self.bodies, &ws.q[..n], &ws.qd[..n], &mut ws.frames);
            let mut jac = SmallMat::zeros(m);
            let mut rhs = [0.0; MAX_COORDS];
            residual = 0.0;
            for (c, lp) in self.loops.iter().enumerate() {
                let (a, b) = (
                    kinematics::point(&ws.frames, &lp.a),
                    kinematics::point(&ws.frames, &lp.b),
                );
                for r in 0..2 {
                    let row = 2 * c + r;
                    rhs[row] = -(a.p[r] - b.p[r]);
                    residual = f64::max(residual, rhs[row].abs());
                    for (j, &k) in self.dep.iter().enumerate() {
                        jac.a[row][j] = a.j[r][k] - b.j[r][k];
                    }
                }
            }
            if residual < 1e-13 {
                break;
            }
            if !residual.is_finite() || it == 29 {
                return Err(MechError::LoopClosure {
                    residual,
                    iterations: it + 1,
                });
            }
            if !jac.solve_in_place(&mut rhs[..m]) {
                return Err(MechError::Singular {
                    what: "loop-closure Jacobian",
                });
            }
            for (j, &k) in self.dep.iter().enumerate() {
                ws.q[k] += rhs[j];
            }
        }
        debug_assert!(residual < 1e-13);
        // Velocities and the partition S = [I; −Φ_v⁻¹ Φ_u] (stored in ws.s, columns = indep).
        let (jv, ju) = self.loop_jacobians(&ws.frames);
        ws.jv = jv;
        let nu = self.indep.len();
        for col in 0..nu {
            let mut b = [0.0; MAX_COORDS];
            for (row, br) in b.iter_mut().enumerate().take(m) {
                *br = -ju[row][col];
            }
            let mut lu = jv;
            if !lu.solve_in_place(&mut b[..m]) {
                return Err(MechError::Singular {
                    what: "loop-closure Jacobian",
                });
            }
            for k in 0..n {
                ws.s[k][col] = 0.0;
            }
            ws.s[self.indep[col]][col] = 1.0;
            for (j, &k) in self.dep.iter().enumerate() {
                ws.s[k][col] = b[j];
            }
        }
        for &k in &self.dep {
            ws.qd[k] = (0..nu).map(|c| ws.s[k][c] * ws.qd[self.indep[c]]).sum();
        }
        kinematics::rates(&self.bodies, &ws.qd[..n], &mut ws.frames);
        ws.q_last = Some(ws.q);
        Ok(())
    }

    /// Loop Jacobian split into dependent (square) and independent columns.
    fn loop_jacobians(&self, frames: &[BodyKin]) -> (SmallMat, [[f64; MAX_COORDS]; MAX_COORDS]) {
        let m = self.dep.len();
        let mut jv = SmallMat::zeros(m);
        let mut ju = [[0.0; MAX_COORDS]; MAX_COORDS];
        for (c, lp) in self.loops.iter().enumerate() {
            let (a, b) = (
                kinematics::point(frames, &lp.a),
                kinematics::point(frames, &lp.b),
            );
            for r in 0..2 {
                let row = 2 * c + r;
                for (j, &k) in self.dep.iter().enumerate() {
                    jv.a[row][j] = a.j[r][k] - b.j[r][k];
                }
                for (j, &k) in self.indep.iter().enumerate() {
                    ju[row][j] = a.j[r][k] - b.j[r][k];
                }
            }
        }
        (jv, ju)
    }

    /// Kinematics of a point at the workspace's current state.
    pub fn point(&self, ws: &Workspace, p: &PointRef) -> PointKin {
        kinematics::point(&ws.frames, p)
    }

    /// Evaluates the equations of motion at `(qu, qdu)`: writes the independent accelerations
    /// into `qddu` and leaves every force, state and power in `ws`. Allocation-free.
    pub fn evaluate(
        &self,
        ws: &mut Workspace,
        qu: &[f64],
        qdu: &[f64],
        ext: &External<'_>,
        qddu: &mut [f64],
    ) -> Result<(), MechError> {
        self.reduce(ws, qu, qdu, ext)?;
        let n = self.coords.len();
        let nu = self.indep.len();
        let Workspace { mr, fr, .. } = ws;
        if !mr.solve_in_place(&mut fr[..nu]) {
            return Err(MechError::Singular { what: "mass" });
        }
        if self.loops.is_empty() {
            ws.qdd[..n].copy_from_slice(&ws.fr[..n]);
        } else {
            for k in 0..n {
                ws.qdd[k] = ws.s0[k] + (0..nu).map(|c| ws.s[k][c] * ws.fr[c]).sum::<f64>();
            }
        }
        for (i, &k) in self.indep.iter().enumerate() {
            qddu[i] = ws.qdd[k];
        }
        Ok(())
    }

    /// The reduced equations `M_r q̈_u = f_r` at `(qu, qdu)`: returns `(M_r, f_r)` with
    /// `M_r = Sᵀ M S` and `f_r = Sᵀ (Q − h − M s₀)` (just `M` and `Q − h` without loops).
    pub fn reduced(
        &self,
        ws: &mut Workspace,
        qu: &[f64],
        qdu: &[f64],
        ext: &External<'_>,
    ) -> Result<(SmallMat, [f64; MAX_COORDS]), MechError> {
        self.reduce(ws, qu, qdu, ext)?;
        Ok((ws.mr, ws.fr))
    }

    /// Fills `ws.mr` and `ws.fr` with the reduced equations at `(qu, qdu)`.
    fn reduce(
        &self,
        ws: &mut Workspace,
        qu: &[f64],
        qdu: &[f64],
        ext: &External<'_>,
    ) -> Result<(), MechError> {
        self.set_state(ws, qu, qdu)?;
        let n = self.coords.len();
        self.assemble(ws, ext);
        if self.loops.is_empty() {
            ws.mr = ws.mass;
            ws.fr = ws.force;
            return Ok(());
        }
        let nu = self.indep.len();
        // s₀ = [0; Φ_v⁻¹ γ] with γ = −(a_bias,a − a_bias,b).
        let m = self.dep.len();
        let mut gamma = [0.0; MAX_COORDS];
        for (c, lp) in self.loops.iter().enumerate() {
            let (a, b) = (self.point(ws, &lp.a), self.point(ws, &lp.b));
            gamma[2 * c] = -(a.bias[0] - b.bias[0]);
            gamma[2 * c + 1] = -(a.bias[1] - b.bias[1]);
        }
        if !ws.jv.solve_in_place(&mut gamma[..m]) {
            return Err(MechError::Singular {
                what: "loop-closure Jacobian",
            });
        }
        ws.s0 = [0.0; MAX_COORDS];
        for (j, &k) in self.dep.iter().enumerate() {
            ws.s0[k] = gamma[j];
        }
        // M_r = Sᵀ (M S), one column of M S at a time; f_r = Sᵀ (Q − h − M s₀).
        ws.mr.n = nu;
        let mut col = [0.0; MAX_COORDS];
        for c in 0..nu {
            for i in 0..n {
                col[i] = (0..n).map(|k| ws.mass.a[i][k] * ws.s[k][c]).sum();
            }
            for r in 0..nu {
                ws.mr.a[r][c] = (0..n).map(|k| ws.s[k][r] * col[k]).sum();
            }
        }
        for i in 0..n {
            col[i] = ws.force[i] - (0..n).map(|k| ws.mass.a[i][k] * ws.s0[k]).sum::<f64>();
        }
        for r in 0..nu {
            ws.fr[r] = (0..n).map(|k| ws.s[k][r] * col[k]).sum();
        }
        Ok(())
    }

    /// Assembles the full mass matrix and `Q − h` at the frames in `ws`.
    fn assemble(&self, ws: &mut Workspace, ext: &External<'_>) {
        let n = self.coords.len();
        ws.mass = SmallMat::zeros(n);
        ws.force = [0.0; MAX_COORDS];
        for (b, body) in self.bodies.iter().enumerate() {
            if body.mass == 0.0 && body.inertia == 0.0 {
                continue;
            }
            let c = ws.frames[b].point(body.centroid);
            for i in 0..n {
                for k in 0..n {
                    ws.mass.a[i][k] += body.mass * (c.j[0][i] * c.j[0][k] + c.j[1][i] * c.j[1][k]);
                }
                // Q − h: gravity minus the velocity-product inertia terms.
                ws.force[i] +=
                    body.mass * (c.j[1][i] * (-self.gravity - c.bias[1]) - c.j[0][i] * c.bias[0]);
            }
            if let Some(k) = ws.frames[b].angle_coord {
                ws.mass.a[k][k] += body.inertia;
            }
        }
        let mut powers = Powers::default();
        for (i, line) in self.lines.iter().enumerate() {
            let (fa, ra) = kinematics::frame(&ws.frames, &line.from);
            let (fb, rb) = kinematics::frame(&ws.frames, &line.to);
            let (pa, pb) = (fa.position(ra), fb.position(rb));
            let d = [pb[0] - pa[0], pb[1] - pa[1]];
            let length = d[0].hypot(d[1]);
            let u = [d[0] / length, d[1] / length];
            // ∂L/∂q = uᵀ (J_b − J_a)
            let mut dl = [0.0; MAX_COORDS];
            fb.add_projected_jacobian(rb, u, 1.0, &mut dl[..n]);
            fa.add_projected_jacobian(ra, u, -1.0, &mut dl[..n]);
            let rate: f64 = (0..n).map(|k| dl[k] * ws.qd[k]).sum();
            let st = LineState {
                length,
                rate,
                spring: line.preload + line.stiffness * (length - line.reference_length),
                damper: line.damping * rate,
                actuator: line
                    .actuator
                    .map_or(0.0, |a| ext.actuator.tension(a, length, rate)),
            };
            let t = st.tension();
            for k in 0..n {
                ws.force[k] -= t * dl[k];
            }
            powers.dissipation += st.damper * rate;
            powers.actuator -= st.actuator * rate;
            ws.lines[i] = st;
        }
        if let Some(tyre) = &self.tyre {
            let (f, r) = kinematics::frame(&ws.frames, &tyre.at);
            let mut jz = [0.0; MAX_COORDS];
            f.add_projected_jacobian(r, [0.0, 1.0], 1.0, &mut jz[..n]);
            let vz: f64 = (0..n).map(|k| jz[k] * ws.qd[k]).sum();
            let st = tyre.state(f.position(r)[1], vz, ext.road_z, ext.road_vz);
            for k in 0..n {
                ws.force[k] += st.force * jz[k];
            }
            let elastic = tyre.stiffness * st.compression.max(0.0);
            powers.road += st.force * ext.road_vz;
            powers.dissipation += (st.force - elastic) * st.rate;
            ws.tyre = st;
        }
        for (i, stop) in self.stops.iter().enumerate() {
            let f = &ws.frames[stop.body];
            let st = stop.state(f.angle, f.omega);
            if let Some(k) = f.angle_coord {
                ws.force[k] += st.torque;
            }
            powers.dissipation -= (st.torque - st.elastic_torque) * f.omega;
            ws.stops[i] = st;
        }
        ws.powers = powers;
    }

    /// Kinetic energy `½ q̇ᵀ M q̇` at the last evaluation [J].
    pub fn kinetic_energy(&self, ws: &Workspace) -> f64 {
        let n = self.coords.len();
        let mut e = 0.0;
        for i in 0..n {
            for k in 0..n {
                e += ws.qd[i] * ws.mass.a[i][k] * ws.qd[k];
            }
        }
        0.5 * e
    }

    /// Potential energy (gravity, springs, tyre, stops) at the last evaluation [J], with
    /// gravity measured from z = 0 and elastic energies from the reference lengths.
    pub fn potential_energy(&self, ws: &Workspace) -> f64 {
        let mut e = 0.0;
        for (b, body) in self.bodies.iter().enumerate() {
            e += body.mass * self.gravity * ws.frames[b].point(body.centroid).p[1];
        }
        for (line, st) in self.lines.iter().zip(&ws.lines) {
            e += line.potential(st.length);
        }
        if let Some(t) = &self.tyre {
            e += t.potential(&ws.tyre);
        }
        for (s, st) in self.stops.iter().zip(&ws.stops) {
            e += s.potential(st);
        }
        e
    }
}
