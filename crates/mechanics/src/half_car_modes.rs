//! The half car's modes read as a vehicle engineer reads them: each mode named for what moves
//! most (bounce, pitch, a wheel's hop, a leg folding), and Olley's ride figures (Olley 1946, as
//! summarised by Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, §5 "Pitch and bounce").
//!
//! A mode is named for the part that moves furthest in its shape, each in metres: the body (its
//! CG and its ends above the axles, `z + x θ`), each wheel (rising by `z + x θ + s`, its axle at
//! `x` and its slide `s`), rod 1 turning (its centroid's travel, `θ₁ l₁/2`) and a carrier's fore-aft
//! slide. A body mode is `bounce` when its node (where the body does not move, `x = −z/θ`) lies
//! outside the wheelbase and `pitch` when it lies inside.
//!
//! The ride rate of an end is the stiffness the body meets above that axle with the other end
//! held, the wheels and legs condensed out statically: with `K_c` the stiffness over
//! `(z, θ)` after static condensation (Guyan 1965) and `z = (b z_f + a z_r)/L`,
//! `θ = (z_f − z_r)/L`, `K_ends = Tᵀ K_c T`; the ride frequency of an end is
//! `√(K_ends,ii / m_i)/2π` with its share of the body mass, `m_f = M b/L`, `m_r = M a/L`.

use crate::half_car::{Axle, HalfCar, HalfCarParams};
use crate::modes::{Mode, Modes};
use nalgebra::DMatrix;
use serde::Serialize;

/// What moves most in a mode.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// The body rises and falls, its node outside the wheelbase.
    Bounce,
    /// The body pitches about a node inside the wheelbase.
    Pitch,
    /// A wheel hops on its tyre.
    WheelHop(Axle),
    /// A leg's own freedom (rod 1's turn, the carrier's fore-aft slide): the leg folds or
    /// sways, with the coordinate that moves most.
    Leg(Axle, String),
}

impl ModeKind {
    /// A short label: `bounce`, `pitch`, `front wheel hop`, `rear leg (theta1_rear)`.
    pub fn label(&self) -> String {
        match self {
            ModeKind::Bounce => "bounce".into(),
            ModeKind::Pitch => "pitch".into(),
            ModeKind::WheelHop(a) => format!("{} wheel hop", a.name()),
            ModeKind::Leg(a, c) => format!("{} leg ({c})", a.name()),
        }
    }
}

/// Olley's ride figures of a half car.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct RideFigures {
    /// Front ride rate, the rear end held [N/m].
    pub front_rate_n_per_m: f64,
    /// Rear ride rate, the front end held [N/m].
    pub rear_rate_n_per_m: f64,
    /// Front ride frequency [Hz].
    pub front_hz: f64,
    /// Rear ride frequency [Hz].
    pub rear_hz: f64,
    /// Rear over front ride frequency (Olley: above 1, the front softer).
    pub rear_over_front: f64,
    /// Undamped frequency of the bounce mode [Hz] (NaN if none is found).
    pub bounce_hz: f64,
    /// Undamped frequency of the pitch mode [Hz] (NaN if none is found).
    pub pitch_hz: f64,
    /// Pitch over bounce frequency (Olley: close to 1).
    pub pitch_over_bounce: f64,
    /// The dynamic index `I/(M a b)`.
    pub dynamic_index: f64,
}

impl RideFigures {
    /// Olley's figures as `(label, value)`, in the order the reports show them: the ride
    /// frequencies [Hz], their ratio, the bounce and pitch frequencies [Hz], theirs, and the
    /// dynamic index.
    pub fn olley(&self) -> [(&'static str, f64); 7] {
        [
            ("front ride [Hz]", self.front_hz),
            ("rear ride [Hz]", self.rear_hz),
            ("rear/front", self.rear_over_front),
            ("bounce [Hz]", self.bounce_hz),
            ("pitch [Hz]", self.pitch_hz),
            ("pitch/bounce", self.pitch_over_bounce),
            ("dynamic index", self.dynamic_index),
        ]
    }
}

/// Each mode of `modes` (of `car`) named by [`ModeKind`].
///
/// Where two oscillating modes are body modes, the one whose node lies further from the CG is
/// the bounce and the other the pitch, wherever their nodes lie (with unequal ends both nodes
/// may lie inside the wheelbase).
pub fn mode_kinds(car: &HalfCar, p: &HalfCarParams, modes: &Modes) -> Vec<ModeKind> {
    let mut kinds: Vec<ModeKind> = modes.modes.iter().map(|m| kind(car, p, modes, m)).collect();
    let at = |m: &Mode, name: &str| {
        modes
            .coords
            .iter()
            .position(|c| c == name)
            .map_or(0.0, |i| m.shape[i])
    };
    let body: Vec<usize> = (0..kinds.len())
        .filter(|&i| {
            matches!(kinds[i], ModeKind::Bounce | ModeKind::Pitch)
                && !modes.modes[i].undamped_hz.is_nan()
        })
        .collect();
    if body.len() == 2 {
        // |node| = |z/θ|, infinite for a mode without pitch.
        let node = |i: usize| {
            let m = &modes.modes[i];
            (at(m, "z_body") / at(m, "pitch")).abs()
        };
        let (far, near) = if node(body[0]) >= node(body[1]) {
            (body[0], body[1])
        } else {
            (body[1], body[0])
        };
        kinds[far] = ModeKind::Bounce;
        kinds[near] = ModeKind::Pitch;
    }
    kinds
}

fn kind(car: &HalfCar, p: &HalfCarParams, modes: &Modes, m: &Mode) -> ModeKind {
    let at = |name: &str| {
        modes
            .coords
            .iter()
            .position(|c| c == name)
            .map_or(0.0, |i| m.shape[i])
    };
    let (z, th) = (at("z_body"), at("pitch"));
    // Each part's largest displacement in the mode [m, of the normalised shape].
    let mut moves = vec![(
        "body".to_string(),
        z.abs()
            .max((z + p.cg_to_front * th).abs())
            .max((z - p.cg_to_rear() * th).abs()),
    )];
    for (axle, x) in [(Axle::Front, p.cg_to_front), (Axle::Rear, -p.cg_to_rear())] {
        let rise = z + x * th + at(&format!("z_wheel_{}", axle.name()));
        moves.push((format!("wheel_{}", axle.name()), rise.abs()));
    }
    for (i, name) in modes.coords.iter().enumerate() {
        let reach = match name.as_str() {
            "z_body" | "pitch" => continue,
            c if c.starts_with("z_wheel_") => continue,
            // Rod 1 turning: its centroid's travel.
            c if c.starts_with("theta1_") => corner_leg(car, c).map_or(1.0, |r| r),
            _ => 1.0,
        };
        moves.push((name.clone(), m.shape[i].abs() * reach));
    }
    let most = moves
        .iter()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(n, _)| n.clone())
        .unwrap_or_default();
    let axle_of = |s: &str| {
        if s.ends_with("front") {
            Axle::Front
        } else {
            Axle::Rear
        }
    };
    match most.as_str() {
        "body" => {
            // The node x = −z/θ, from the CG, forward positive.
            let inside = th != 0.0 && {
                let node = -z / th;
                node < p.cg_to_front && node > -p.cg_to_rear()
            };
            if inside {
                ModeKind::Pitch
            } else {
                ModeKind::Bounce
            }
        }
        w if w.starts_with("wheel_") => ModeKind::WheelHop(axle_of(w)),
        c => ModeKind::Leg(axle_of(c), c.to_string()),
    }
}

/// The distance from o to the centroid of rod 1 of the corner a `theta1_<axle>` coordinate
/// belongs to [m].
fn corner_leg(car: &HalfCar, coord: &str) -> Option<f64> {
    let axle = if coord.ends_with("front") { 0 } else { 1 };
    let rods = car.corners[axle].rods?;
    let rod = &car.system.bodies[rods[0]];
    Some(rod.centroid[0])
}

/// Olley's ride figures of `car` from its `modes`.
pub fn ride_figures(p: &HalfCarParams, modes: &Modes, kinds: &[ModeKind]) -> RideFigures {
    let n = modes.coords.len();
    let k = DMatrix::from_fn(n, n, |i, j| {
        0.5 * (modes.stiffness[i][j] + modes.stiffness[j][i])
    });
    let body: Vec<usize> = ["z_body", "pitch"]
        .iter()
        .filter_map(|c| modes.coords.iter().position(|x| x == c))
        .collect();
    let other: Vec<usize> = (0..n).filter(|i| !body.contains(i)).collect();
    let pick = |rows: &[usize], cols: &[usize]| {
        DMatrix::from_fn(rows.len(), cols.len(), |i, j| k[(rows[i], cols[j])])
    };
    let kbb = pick(&body, &body);
    let kbo = pick(&body, &other);
    let koo = pick(&other, &other);
    let condensed = match koo.clone().lu().solve(&kbo.transpose()) {
        Some(x) if !other.is_empty() => kbb - &kbo * x,
        _ => kbb,
    };
    let (a, b, l) = (p.cg_to_front, p.cg_to_rear(), p.wheelbase);
    let t = DMatrix::from_row_slice(2, 2, &[b / l, a / l, 1.0 / l, -1.0 / l]);
    let ends = t.transpose() * condensed * t;
    let (kf, kr) = (ends[(0, 0)], ends[(1, 1)]);
    let hz = |k: f64, m: f64| (k / m).sqrt() / std::f64::consts::TAU;
    let (mf, mr) = (p.body_mass * b / l, p.body_mass * a / l);
    let first = |want: &ModeKind| {
        modes
            .modes
            .iter()
            .zip(kinds)
            .find(|(_, k)| *k == want)
            .map_or(f64::NAN, |(m, _)| m.undamped_hz)
    };
    let (front_hz, rear_hz) = (hz(kf, mf), hz(kr, mr));
    let (bounce_hz, pitch_hz) = (first(&ModeKind::Bounce), first(&ModeKind::Pitch));
    RideFigures {
        front_rate_n_per_m: kf,
        rear_rate_n_per_m: kr,
        front_hz,
        rear_hz,
        rear_over_front: rear_hz / front_hz,
        bounce_hz,
        pitch_hz,
        pitch_over_bounce: pitch_hz / bounce_hz,
        dynamic_index: p.dynamic_index(),
    }
}
