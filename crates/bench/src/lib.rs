//! Fixtures shared by the benchmarks, the allocation test and the cost/accuracy examples:
//! the systems at their static equilibrium, a plant on a class-D road and a state in motion.
//!
//! ```
//! let f = kangaroo_bench::LegFixture::new(kangaroo_mechanics::Variant::default());
//! let mut acc = vec![0.0; f.system().dof()];
//! f.evaluate_once(&mut f.system().workspace(), &mut acc).unwrap();
//! assert!(acc.iter().all(|a| a.is_finite()));
//! ```
#![warn(missing_docs)]

use kangaroo_mechanics::{
    CoordKind, External, Leg, LegParams, MechError, PreloadMethod, QuarterCarParams, System,
    Variant, Workspace, equilibrium_leg, equilibrium_quarter_car,
};
use kangaroo_road::{Road, RoadSpec};
use kangaroo_sim::Plant;
use kangaroo_sim::{Integrator, SolverParams};
use kangaroo_sim::{Model, Scenario};

/// The class-D road of the benchmarks: `iso8608:class=D` (seed 1).
pub const CLASS_D: &str = "iso8608:class=D";

/// Vehicle speed of the benchmark runs [km/h].
pub const SPEED_KMH: f64 = 60.0;

/// A mechanical system with a state away from equilibrium (a bounce in progress), so that
/// every force element is active when evaluated.
pub struct LegFixture {
    system: System,
    qu: Vec<f64>,
    qdu: Vec<f64>,
    /// A second state, half as far again from equilibrium, for [`LegFixture::evaluate_once`]
    /// to alternate with.
    other: (Vec<f64>, Vec<f64>),
    /// Evaluations made by [`LegFixture::evaluate_once`].
    calls: std::cell::Cell<usize>,
}

impl LegFixture {
    /// The kangaroo leg in `variant`, preloads solved by joint balance, displaced by 5 mm
    /// (slides) or 0.5° (angles) and moving at 0.1 m/s or 0.1 rad/s per coordinate.
    pub fn new(variant: Variant) -> Self {
        let (leg, _) = equilibrium_leg(&LegParams::default(), variant, PreloadMethod::JointBalance)
            .expect("the paper's leg has an equilibrium");
        Self::from_system(leg.system)
    }

    /// The conventional quarter car at its static equilibrium, displaced the same way.
    pub fn quarter_car() -> Self {
        let system = equilibrium_quarter_car(&QuarterCarParams::default())
            .expect("default quarter car balances");
        Self::from_system(system)
    }

    fn from_system(system: System) -> Self {
        let mut qu = system.reference_state();
        for (q, &k) in qu.iter_mut().zip(system.independent()) {
            *q += match system.coords[k].kind {
                CoordKind::Length => 0.005,
                CoordKind::Angle => 0.5f64.to_radians(),
            };
        }
        let qdu = vec![0.1; qu.len()];
        let other = Self::moved(&system, &qu, &qdu, 0.5);
        Self {
            system,
            qu,
            qdu,
            other,
            calls: std::cell::Cell::new(0),
        }
    }

    /// The state `(qu, qdu)` moved a further `share` of its displacement (5 mm or 0.5°) and
    /// of its rate (0.1) per coordinate.
    pub fn moved(system: &System, qu: &[f64], qdu: &[f64], share: f64) -> (Vec<f64>, Vec<f64>) {
        let q = qu
            .iter()
            .zip(system.independent())
            .map(|(q, &k)| {
                q + share
                    * match system.coords[k].kind {
                        CoordKind::Length => 0.005,
                        CoordKind::Angle => 0.5f64.to_radians(),
                    }
            })
            .collect();
        (q, qdu.iter().map(|v| v + share * 0.1).collect())
    }

    /// The system.
    pub fn system(&self) -> &System {
        &self.system
    }

    /// The fixture's independent coordinates and rates.
    pub fn state(&self) -> (&[f64], &[f64]) {
        (&self.qu, &self.qdu)
    }

    /// One evaluation of the equations of motion on a road 1 cm up and rising at 0.2 m/s, at
    /// the fixture state and at [`LegFixture::moved`]'s by turns, so that no evaluation
    /// starts from its own posture (as in an integration, where each stage moves it; the
    /// loop closure and the bodies' `sin_cos` would otherwise have nothing to do).
    pub fn evaluate_once(&self, ws: &mut Workspace, qddu: &mut [f64]) -> Result<(), MechError> {
        let ext = External::single(0.01, 0.2, &[0.0; 3]);
        let k = self.calls.get();
        self.calls.set(k + 1);
        let (qu, qdu) = if k.is_multiple_of(2) {
            (&self.qu, &self.qdu)
        } else {
            (&self.other.0, &self.other.1)
        };
        self.system.evaluate(ws, qu, qdu, &ext, qddu)
    }
}

/// The default model's leg, its class-D road at 60 km/h and an integrator, ready to step.
pub struct PlantFixture {
    /// The leg at equilibrium.
    pub leg: Leg,
    /// The road.
    pub road: Box<dyn Road>,
}

impl PlantFixture {
    /// The default model on the class-D road, built for `duration` [s].
    pub fn new(duration: f64) -> Self {
        let model = Model::default();
        let (leg, _) = kangaroo_sim::build_leg(&model).expect("default leg builds");
        let road = RoadSpec::parse(CLASS_D)
            .expect("valid spec")
            .build_for(SPEED_KMH / 3.6, duration)
            .expect("class-D road builds");
        Self { leg, road }
    }

    /// A plant on the road and its initial state.
    pub fn plant(&self) -> (Plant<'_>, Vec<f64>) {
        let plant = Plant::new(&self.leg.system, self.road.as_ref());
        let y = plant.initial_state();
        (plant, y)
    }

    /// An integrator for the plant's state.
    pub fn integrator(&self, params: SolverParams) -> Integrator {
        let (plant, _) = self.plant();
        Integrator::new(params, plant.dim())
    }
}

/// The benchmark scenario: the class-D road at 60 km/h for `duration` [s], recording every
/// sample.
pub fn class_d_scenario(duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(CLASS_D).expect("valid spec"),
        speed_kmh: SPEED_KMH,
        duration,
        record_every: 1,
    }
}

/// CPU time this thread has run [s], from `/proc/thread-self/schedstat` (Linux), so that
/// figures measured beside other load are not inflated by waiting for a core; `None`
/// elsewhere.
pub fn thread_cpu_time() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// This thread's CPU time [s] ([`thread_cpu_time`]), or the wall time since `start` where the
/// platform has none: what the cost examples quote.
pub fn cpu_or_wall(start: std::time::Instant) -> f64 {
    thread_cpu_time().unwrap_or_else(|| start.elapsed().as_secs_f64())
}
