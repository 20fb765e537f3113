//! The driver: owns the loop over controller sampling instants, holds the commands between
//! them (zero-order hold), advances the plant, records channels and watches for faults.

use crate::error::{ModelError, RunError};
use crate::guard::Guard;
use crate::integrator::OdeSystem;
use crate::integrator::{Integrator, Stats, StepError};
use crate::model::Model;
use crate::plant::Plant;
use crate::scenario::Scenario;
use crate::trajectory::{COLUMNS, Trajectory};
use kangaroo_control::{Controller, Sensors};
use kangaroo_mechanics::{Balance, Leg, Preloads, equilibrium_leg};
use serde::Serialize;

/// Contacts with one bump stop.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ContactStats {
    /// Name of the limited angle.
    pub name: String,
    /// Number of separate contacts.
    pub contacts: u64,
    /// Time spent in contact [s].
    pub time_s: f64,
    /// Deepest penetration [deg].
    pub max_penetration_deg: f64,
}

/// Discrete events of a run, sampled at every controller instant.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Events {
    /// Bump-stop contacts, per stop.
    pub bump_stops: Vec<ContactStats>,
    /// Tyre lift-offs (force reaching zero).
    pub lift_offs: u64,
    /// Time with the tyre off the ground [s].
    pub lift_off_time_s: f64,
}

/// The static balance a run starts from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EquilibriumReport {
    /// Solved spring preloads and tyre force [N].
    pub preloads: Preloads,
    /// Static tyre compression [m].
    pub tyre_deflection_m: f64,
    /// Remaining generalized force per independent coordinate [N or N·m].
    pub residual: Vec<(String, f64)>,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// Recorded channels.
    pub trajectory: Trajectory,
    /// Integrator work.
    pub stats: Stats,
    /// Events.
    pub events: Events,
    /// The static balance.
    pub equilibrium: EquilibriumReport,
}

/// Builds the leg of `model` at its static equilibrium.
pub fn build_leg(model: &Model) -> Result<(Leg, EquilibriumReport), ModelError> {
    let (leg, balance) = equilibrium_leg(&model.leg, model.variant, model.preload)?;
    Ok((leg.clone(), report(&leg, &balance, model)))
}

fn report(leg: &Leg, b: &Balance, model: &Model) -> EquilibriumReport {
    let names = leg
        .system
        .independent()
        .iter()
        .map(|&k| leg.system.coords[k].name.clone());
    EquilibriumReport {
        preloads: Preloads::from_slice(&b.x),
        tyre_deflection_m: b.x[3] / model.leg.tyre.stiffness,
        residual: names.zip(b.residual.iter().copied()).collect(),
    }
}

/// Runs `scenario` on `model` under `controller`.
pub fn run(
    model: &Model,
    scenario: &Scenario,
    controller: &mut dyn Controller,
) -> Result<RunOutput, RunError> {
    model.validate()?;
    scenario.validate(model.control.sample_period)?;
    let (leg, equilibrium) = build_leg(model)?;
    let road = scenario
        .road
        .build_for(scenario.speed_mps(), scenario.duration)
        .map_err(|e| ModelError::Invalid {
            key: "--road".into(),
            value: scenario.road.to_string(),
            allowed: e.to_string(),
        })?;
    let sys = &leg.system;
    let mut plant = Plant::new(sys, road.as_ref());
    let n = plant.dof();
    let mut y = plant.initial_state();
    let mut dy = vec![0.0; y.len()];
    let mut integrator = Integrator::new(model.solver, y.len());
    let ts = model.control.sample_period;
    let samples = (scenario.duration / ts).round() as u64;
    let mut traj = Trajectory::with_capacity((samples as usize) / scenario.record_every + 1);
    let mut events = Events {
        bump_stops: sys
            .stops
            .iter()
            .map(|s| ContactStats {
                name: s.name.clone(),
                ..Default::default()
            })
            .collect(),
        ..Default::default()
    };
    let guard = Guard::new(sys);
    let mech = |t: f64, k: u64| {
        move |source| RunError::Mechanics {
            t,
            sample: k,
            source,
        }
    };
    let mut t = 0.0;
    plant.rhs(t, &y, &mut dy).map_err(mech(t, 0))?;
    let mut rec = Recorder::new(&leg, &plant);
    traj.push(&rec.row(&plant, t, &y));
    for k in 0..samples {
        let sensors = rec.sensors(&plant, t, &y);
        plant.actuator = controller.update(&sensors);
        let t_next = (k + 1) as f64 * ts;
        integrator
            .advance(&mut plant, t, t_next, &mut y)
            .map_err(|e| match e {
                StepError::Rhs(source) => RunError::Mechanics {
                    t,
                    sample: k,
                    source,
                },
                StepError::StepTooSmall { t, h } => RunError::StepTooSmall { t, h },
            })?;
        t = t_next;
        if let Some((i, value, why)) = guard.check(&y[..2 * n]) {
            let (name, rate) = if i < n { (i, "") } else { (i - n, "_rate") };
            let coord = format!("{}{rate}", sys.coords[sys.independent()[name]].name);
            return Err(RunError::Diverged {
                t,
                sample: k + 1,
                coord,
                value,
                why,
            });
        }
        plant.rhs(t, &y, &mut dy).map_err(mech(t, k + 1))?;
        rec.events(&plant, ts, &mut events);
        if ((k + 1) as usize).is_multiple_of(scenario.record_every) {
            traj.push(&rec.row(&plant, t, &y));
        }
    }
    Ok(RunOutput {
        trajectory: traj,
        stats: integrator.stats,
        events,
        equilibrium,
    })
}

/// Turns plant evaluations into recorded rows, sensors and events.
struct Recorder<'a> {
    leg: &'a Leg,
    body0: f64,
    wheel0: f64,
    energy0: f64,
    in_contact: Vec<bool>,
    airborne: bool,
}

impl<'a> Recorder<'a> {
    /// Takes the reference values from the plant's first evaluation.
    fn new(leg: &'a Leg, plant: &Plant<'_>) -> Self {
        let sys = &leg.system;
        Self {
            leg,
            body0: sys.point(&plant.ws, &leg.body_centroid).p[1],
            wheel0: sys.point(&plant.ws, &leg.wheel_centre).p[1],
            energy0: sys.potential_energy(&plant.ws),
            in_contact: vec![false; sys.stops.len()],
            airborne: false,
        }
    }

    /// Body centroid height, velocity and acceleration after the last evaluation.
    fn body(&self, plant: &Plant<'_>) -> [f64; 3] {
        let sys = &self.leg.system;
        let ws = &plant.ws;
        let nc = sys.coords.len();
        let c = sys.point(ws, &self.leg.body_centroid);
        let v = c.velocity(&ws.qd[..nc])[1];
        let a: f64 = (0..nc).map(|k| c.j[1][k] * ws.qdd[k]).sum::<f64>() + c.bias[1];
        [c.p[1] - self.body0, v, a]
    }

    fn sensors(&self, plant: &Plant<'_>, t: f64, _y: &[f64]) -> Sensors {
        let [z, v, a] = self.body(plant);
        let wheel = self.leg.system.point(&plant.ws, &self.leg.wheel_centre).p[1] - self.wheel0;
        Sensors {
            t,
            body_acc: a,
            body_vel: v,
            body_z: z,
            suspension_deflection: z - wheel,
        }
    }

    fn events(&mut self, plant: &Plant<'_>, dt: f64, ev: &mut Events) {
        for (i, st) in plant.ws.stops.iter().enumerate() {
            let touching = st.penetration > 0.0;
            let c = &mut ev.bump_stops[i];
            if touching {
                if !self.in_contact[i] {
                    c.contacts += 1;
                }
                c.time_s += dt;
                c.max_penetration_deg = c.max_penetration_deg.max(st.penetration.to_degrees());
            }
            self.in_contact[i] = touching;
        }
        let off = plant.ws.tyre.force <= 0.0;
        if off {
            if !self.airborne {
                ev.lift_offs += 1;
            }
            ev.lift_off_time_s += dt;
        }
        self.airborne = off;
    }

    fn row(&self, plant: &Plant<'_>, t: f64, y: &[f64]) -> [f64; COLUMNS.len()] {
        let sys = &self.leg.system;
        let ws = &plant.ws;
        let n = sys.dof();
        let r = plant.road.sample(t);
        let [bz, bv, ba] = self.body(plant);
        let wz = sys.point(ws, &self.leg.wheel_centre).p[1] - self.wheel0;
        let idx = self.leg.index;
        let ang = |b: usize| ws.frames[b].angle.to_degrees();
        let l = &ws.lines;
        let ke = sys.kinetic_energy(ws);
        let pe = sys.potential_energy(ws) - self.energy0;
        let (diss, road, act) = (y[2 * n], y[2 * n + 1], y[2 * n + 2]);
        [
            t,
            r.z,
            r.vz,
            r.az,
            bz,
            bv,
            ba,
            wz,
            ang(idx.rods[0]),
            ang(idx.rods[1]),
            ang(idx.rods[2]),
            ang(idx.body),
            l[0].deflection(&sys.lines[0]),
            l[1].deflection(&sys.lines[1]),
            l[2].deflection(&sys.lines[2]),
            l[0].spring + l[0].damper,
            l[1].spring + l[1].damper,
            l[2].spring + l[2].damper,
            l[0].actuator,
            l[1].actuator,
            l[2].actuator,
            ws.tyre.force,
            bz - wz,
            ke,
            pe,
            diss,
            road,
            act,
            ke + pe + diss - road - act,
        ]
    }
}
