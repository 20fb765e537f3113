//! Controllers for the three PAM lines of the kangaroo leg.
//!
//! - [`Passive`]: no force (the paper's passive mode);
//! - [`PaperFuzzy`]: the Mamdani fuzzy controller of section 4.2 (Eqs. 10–13, Table 2), built on
//!   a general [`Mamdani`] engine that also reads and writes MATLAB `.fis` files ([`from_fis`],
//!   [`to_fis`]);
//! - [`PaperPid`]: one discrete PID per line, section 4.3 (Eqs. 14, 15, Table 3);
//! - [`Lqr`], [`LqrObserver`]: the linear-quadratic regulator on the full state or on a Kalman
//!   observer, with its Riccati and Lyapunov solvers ([`care`], [`lyapunov`]);
//! - [`SampledLq`], [`Mpc`]: the sampled LQ problem with preview gains, and constrained linear
//!   MPC over it (hard input bounds, soft output bounds, clarabel's interior-point QP);
//! - [`Sensed`]: wraps any controller with seeded sensor noise and a measurement delay.
//!
//! The simulator owns the loop: it calls [`Controller::update`] once per sample period and holds
//! the commands until the next call (zero-order hold).
//!
//! ```
//! use kangaroo_control::{Controller, PaperFuzzy, PaperFuzzyParams, Sensors};
//!
//! let mut c = PaperFuzzy::new(PaperFuzzyParams::default())?;
//! let f = c.update(&Sensors { body_acc: -5.0, ..Sensors::default() });
//! // Body accelerating downwards: all three lines pull (Table 2, E = NM, EC = ZE).
//! assert!(f.iter().all(|&x| x > 0.0));
//! # Ok::<(), kangaroo_control::ControlError>(())
//! ```
#![warn(missing_docs)]
// Units are written in brackets ([N], [s]) as everywhere in the project; they are not links.
#![allow(rustdoc::broken_intra_doc_links)]

mod bias;
mod dare;
mod defuzz;
mod error;
mod fis;
mod fuzzy;
mod hybrid_damper;
mod lqr;
mod lqr_observer;
mod lqr_weighting;
mod lyapunov;
mod mamdani;
mod membership;
mod mpc;
mod operators;
mod paper_fuzzy;
mod paper_pid;
mod paper_table;
mod passive;
mod pid;
mod predictive;
mod preview;
mod preview_lqr;
mod riccati;
mod rule;
mod sampled_lq;
mod sensor;
mod spec;
mod surface;
mod zero_command;

pub use bias::Bias;
pub use dare::{DARE_MAX_ITERATIONS, DARE_TOLERANCE, Dare, dare};
pub use defuzz::Defuzz;
pub use error::ControlError;
pub use fis::{from_fis, to_fis};
pub use fuzzy::{FuzzyController, FuzzyScaling, LOOP_SHAPE, check_loop_shape};
pub use hybrid_damper::{HybridDamper, HybridParams, VelocityEstimate};
pub use lqr::{Lqr, StateFeedback};
pub use lqr_observer::{LqrObserver, OBSERVER_MEASUREMENTS, ObserverMatrices};
pub use lqr_weighting::{MAX_WEIGHTING_STATE, WeightingFeedback};
pub use lyapunov::{KRONECKER_DIM, MAX_LYAPUNOV_DIM, eigenvalues, is_stable, lyapunov};
pub use mamdani::Mamdani;
pub use membership::{MATLAB_SHAPES, MembershipFn, Term, Variable};
pub use mpc::{MAX_MPC_HORIZON, MPC_TOLERANCE, Mpc, MpcProblem, MpcStats, SoftBound};
pub use operators::{AggMethod, AndMethod, Connective, ImpMethod, OrMethod};
pub use paper_fuzzy::{PaperFuzzy, PaperFuzzyParams, paper_fis, paper_input_sigma, paper_spec};
pub use paper_pid::{PaperPid, PidParams};
pub use paper_table::{Linguistic, TABLE2};
pub use passive::Passive;
pub use pid::{AntiWindup, Pid, PidGains};
pub use predictive::Predictive;
pub use preview::RoadPreview;
pub use preview_lqr::PreviewLqr;
pub use riccati::{CARE_TOLERANCE, Care, Lq, care, kleinman};
pub use rule::Rule;
pub use sampled_lq::{PreviewGains, SampledLq};
pub use sensor::{MAX_DELAY_SAMPLES, Sensed, SensorOptions, SplitMix64};
pub use spec::{DEFAULT_RESOLUTION, MAX_RESOLUTION, MamdaniSpec};
pub use surface::{MAX_SURFACE_POINTS, Surface};
pub use zero_command::ZeroCommand;

/// What a controller can measure at a sampling instant. All SI units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Sensors<'a> {
    /// Time [s].
    pub t: f64,
    /// Body vertical acceleration [m/s²].
    pub body_acc: f64,
    /// Body vertical velocity [m/s].
    pub body_vel: f64,
    /// Body vertical displacement from static equilibrium [m].
    pub body_z: f64,
    /// Suspension deflection (body minus wheel displacement) [m].
    pub suspension_deflection: f64,
    /// Wheel-centre vertical velocity [m/s].
    pub wheel_vel: f64,
    /// Each muscle's tension minus its tension at rest (foot, calf, thigh) [N]: what a load
    /// cell in series with the muscle reads, the force the muscle actually applies; 0 without
    /// muscles.
    pub muscle_tension: [f64; 3],
    /// Each muscle's actual gauge pressure [Pa]: the commanded one with an ideal valve, the
    /// lagged one, or the chamber's with valve-fed muscles; 0 without muscles.
    pub pam_pressure: [f64; 3],
    /// The supply's gauge pressure [Pa]: the reservoir's with valve-fed muscles, its set
    /// pressure otherwise; 0 without muscles.
    pub supply_pressure: f64,
    /// The plant's full state, for controllers that assume ideal measurement of it (`lqr`).
    pub state: PlantState,
    /// The road ahead of the tyre as a look-ahead sensor reports it; empty without one.
    pub preview: RoadPreview<'a>,
}

/// Most states a [`PlantState`] holds: positions and rates of up to 8 coordinates and three
/// pressures, with room to spare.
pub const MAX_PLANT_STATE: usize = 20;

/// The plant's state at a sampling instant as its linearisation orders it: deviations of the
/// independent coordinates from the static posture [m or rad], their rates [m/s or rad/s], and
/// the muscles' pressure deviations from the bias [bar] when the pressures are states; and the
/// road height under the tyre [m]. A fixed array: sensing allocates nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantState {
    /// The state; entries from `len` on are 0.
    pub x: [f64; MAX_PLANT_STATE],
    /// Number of states.
    pub len: usize,
    /// Road height under the tyre [m].
    pub road_z: f64,
}

impl Default for PlantState {
    fn default() -> Self {
        Self {
            x: [0.0; MAX_PLANT_STATE],
            len: 0,
            road_z: 0.0,
        }
    }
}

/// Force commands for the three PAM lines (foot, calf, thigh) [N], tension positive.
pub type Commands = [f64; 3];

/// A sampled-data controller: called once per sample period; its output is held (ZOH).
pub trait Controller: Send {
    /// Computes the three line-force commands from the sensors at one sampling instant.
    fn update(&mut self, sensors: &Sensors<'_>) -> Commands;

    /// Reports the line forces actually delivered after the last command (e.g. after actuator
    /// saturation). Optional; the default ignores it. [`PaperPid`] uses it for back-calculation.
    fn observe_delivered(&mut self, _delivered: &Commands) {}

    /// Returns the controller to its initial state so that it can be reused for another run.
    fn reset(&mut self) {}

    /// The sample period the controller was designed for [s], if it depends on one; a simulator
    /// should call `update` at exactly this period.
    fn sample_period(&self) -> Option<f64> {
        None
    }

    /// Whether the commands drive the PAMs. `false` ([`Passive`]) means the muscles are not
    /// pressurised and the PAM lines carry no force; the default is `true`.
    fn is_active(&self) -> bool {
        true
    }

    /// Whether the muscles are held at the pressure they were fitted at (the bias) and the
    /// commands are not realised at all ([`Bias`]); the default is `false`.
    fn holds_pressure(&self) -> bool {
        false
    }

    /// For a controller that solves an optimisation at each sample ([`Predictive`]): whether
    /// the last update's commands came from its fallback (the solve failed or reached its
    /// iteration limit); `None` for one that solves nothing (the default).
    fn fell_back(&self) -> Option<bool> {
        None
    }
}

impl<C: Controller + ?Sized> Controller for Box<C> {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        (**self).update(sensors)
    }
    fn observe_delivered(&mut self, delivered: &Commands) {
        (**self).observe_delivered(delivered);
    }
    fn reset(&mut self) {
        (**self).reset();
    }
    fn sample_period(&self) -> Option<f64> {
        (**self).sample_period()
    }
    fn is_active(&self) -> bool {
        (**self).is_active()
    }
    fn holds_pressure(&self) -> bool {
        (**self).holds_pressure()
    }
    fn fell_back(&self) -> Option<bool> {
        (**self).fell_back()
    }
}
