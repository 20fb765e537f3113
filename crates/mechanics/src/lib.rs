//! Planar multibody mechanics in minimal coordinates, and the models built with it: the
//! paper's kangaroo leg in each of its readings and a conventional two-mass quarter car.
//!
//! ```
//! use kangaroo_mechanics::{LegParams, PreloadMethod, Variant, equilibrium_leg, modes};
//! let params = LegParams::default();
//! let (leg, balance) = equilibrium_leg(&params, Variant::default(), PreloadMethod::JointBalance).unwrap();
//! assert!(balance.residual.iter().all(|r| r.abs() < 1e-6));
//! assert!(modes(&leg.system).unwrap().stable);
//! ```
//!
//! # Multibody systems
//!
//! A [`System`] is a tree of [`Body`]s in absolute-angle coordinates ([`Coord`] of a
//! [`CoordKind`]), each attached to its parent by a [`Joint`], with loops closed by pinned
//! [`Coincidence`]s. Its force elements attach at points on the bodies ([`PointRef`], in a
//! body's frame [`Local`]): [`Line`]s (spring, damper and actuator), the [`Tyre`] and bump
//! [`AngleStop`]s with their contact law ([`StopLaw`]: [`LinearStop`] or Adams's IMPACT
//! function, [`ImpactStop`]). A system has at most [`MAX_COORDS`] coordinates.
//!
//! # Equations of motion
//!
//! [`System::evaluate`] solves Lagrange's equations for the accelerations of the independent
//! coordinates, in a [`Workspace`] that keeps the frames ([`BodyKin`], points as [`PointKin`]),
//! the states of the elements ([`LineState`], [`TyreState`], [`StopState`]) and the power flows
//! ([`Powers`]); the environment is [`External`] (the road, the [`LineActuators`]).
//! [`System::reduced`] gives the reduced equations as a [`SmallMat`] (solved by [`SmallLu`]
//! where factorised once), and the energies come from [`System::kinetic_energy`] and
//! [`System::potential_energy`].
//!
//! # Runs in lanes
//!
//! The equations are written once over a number type [`Real`]: `f64` for one run, [`Lanes`]
//! ([`F64x4`]) for up to [`MAX_LANES`] runs evaluated together, each lane bit for bit its own
//! `f64` evaluation. [`System::lanes`] makes one system of several of one structure,
//! [`System::evaluate_lanes`] evaluates it and records the lanes that fail in [`Faults`]. The
//! rods' `cos`/`sin` and the lines' lengths are branch-free polynomials, [`cos_sin`] and
//! [`hypot`], exact up to [`REDUCTION_LIMIT`].
//!
//! # Static balance and modes
//!
//! [`solve_balance`] finds the preloads that hold a system at rest in its reference posture
//! ([`Balance`], the residual by [`static_force`]); [`modes`] linearises it there into its
//! [`Modes`], each a [`VibrationMode`].
//!
//! # The kangaroo leg
//!
//! [`LegParams`] are the paper's Tables 4 and 5 ([`Rod`], [`LineParams`], [`TyreParams`],
//! [`StopParams`] with its [`StopLawKind`] and each rod's [`Travel`]). A [`Variant`] is how the
//! leg is held ([`BodyGuide`], [`WheelGuide`], [`Metatarsal`]); [`build_leg`] builds it with
//! given [`Preloads`] into a [`Leg`] ([`LegIndex`] says where its bodies are), and
//! [`equilibrium_leg`] with its preloads solved by a [`PreloadMethod`].
//!
//! # The quarter car
//!
//! [`build_quarter_car`] builds the two-mass quarter car of [`QuarterCarParams`],
//! [`equilibrium_quarter_car`] at rest in its static equilibrium.
//!
//! # The half car
//!
//! [`HalfCarParams`] is a body with heave and pitch on a front and a rear [`Corner`] (a
//! [`KangarooCorner`] or a [`ConventionalCorner`]) at its two [`Axle`]s; [`build_half_car`]
//! assembles it as one system ([`HalfCar`], its parts at [`CornerIndex`]es) and
//! [`equilibrium_half_car`] solves its [`HalfCarPreloads`] for the body at rest level.
//! [`mode_kinds`] names its modes ([`ModeKind`]: bounce, pitch, a wheel's hop, a leg's own) and
//! [`ride_figures`] gives Olley's [`RideFigures`].
//!
//! Every failure is a [`MechError`].
#![warn(missing_docs)]
// Index loops read like the matrix algebra they implement.
#![allow(clippy::needless_range_loop)]

mod body;
mod equilibrium;
mod error;
mod half_car;
mod half_car_modes;
mod kangaroo;
mod kinematics;
mod lane_math;
mod leg_variants;
mod linalg;
mod line;
mod modes;
mod params;
mod quarter_car;
mod real;
mod stop;
mod stop_impact;
mod stop_linear;
mod system;
mod tyre;

pub use body::{Body, Coord, CoordKind, Joint, Local, PointRef};
pub use equilibrium::{Balance, solve_balance, static_force};
pub use error::MechError;
pub use half_car::{
    Axle, ConventionalCorner, Corner, CornerIndex, HalfCar, HalfCarParams, HalfCarPreloads,
    KangarooCorner, STRUT_LENGTH, build_half_car, equilibrium_half_car,
};
pub use half_car_modes::{ModeKind, RideFigures, mode_kinds, ride_figures};
pub use kangaroo::{Leg, LegIndex, Preloads, build_leg, equilibrium_leg};
pub use kinematics::{BodyKin, PointKin};
pub use lane_math::{REDUCTION_LIMIT, cos_sin, hypot};
pub use linalg::{MAX_COORDS, SmallLu, SmallMat};
pub use line::{Line, LineState};
pub use modes::{Mode as VibrationMode, Modes, modes};
pub use params::{
    BodyGuide, LegParams, LineParams, Metatarsal, PreloadMethod, Rod, StopLawKind, StopParams,
    Travel, TyreParams, Variant, WheelGuide,
};
pub use quarter_car::{QuarterCarParams, build_quarter_car, equilibrium_quarter_car};
pub use real::{F64x4, Lanes, Real};
pub use stop::{AngleStop, StopLaw, StopState};
pub use stop_impact::ImpactStop;
pub use stop_linear::LinearStop;
pub use system::{
    Coincidence, External, Faults, LineActuators, MAX_LANES, MAX_TYRES, Powers, System, Workspace,
};
pub use tyre::{Tyre, TyreState};
