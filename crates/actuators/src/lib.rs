//! Pneumatic artificial muscles (Festo DMSP-20) acting along the leg's force lines, and the
//! valves and supply that feed them.
//!
//! # The muscle
//!
//! Section 4.1 of the paper models each muscle with the Chou–Hannaford law (Eq. 8) corrected
//! for the rubber wall and for friction (Eq. 9), with the parameters of Table 1. This crate
//! holds that force law ([`ForceLaw`]), its parameters ([`PamParams`]), the muscle on one line
//! as the simulator uses it ([`Pam`]: force, stiffness, full contraction), the realisation of
//! a commanded line force as a pressure ([`RealisationMode`], [`Pam::realise`]) and the
//! optional valve lag ([`PressureLag`]). The braid's volume is [`volume`].
//!
//! # The catalogue force law
//!
//! [`ForceLawKind::Catalogue`] replaces Eq. 9's static force by a least-squares fit to Festo's
//! DMSP-20 force–contraction diagram ([`CatalogueFit`], its points [`DMSP20_POINTS`]):
//! [`Pam::with_force_law`]. Eq. 9 stays the default.
//!
//! # Valve-fed muscles
//!
//! A muscle on a 5/3 proportional valve ([`PneumaticMuscle`]) carries its chamber pressure,
//! spool position and pressure-loop integrator as a state ([`AirState`]) whose right-hand side
//! ([`PneumaticMuscle::derivative`]) is made of pure functions: the ISO 6358 flow of each valve
//! path ([`Iso6358`], [`sonic_conductance_from_nominal_flow`]), the chamber's pressure equation
//! ([`chamber_pressure_rate`]), the spool ([`spool_rate`], [`spool_openings`]) and the PI loop
//! ([`PressureLoop`]). The muscles share a supply ([`SupplyParams`]: reservoir, compressor and
//! its power) whose pressure the caller carries. Every parameter is in [`PneumaticParams`]
//! ([`ValveParams`], [`SupplyParams`]); the gas constants are [`R_AIR`], [`T0`], [`RHO_ANR`].
//!
//! Lengths are in m, forces in N (tension positive), pressures at the API are gauge pressures in
//! Pa; the pneumatic state and the flow equations are in absolute pressure.
//!
//! ```
//! use kangaroo_actuators::{BAR, Pam, PamParams, PressureLag, RealisationMode};
//!
//! let foot = Pam::new(PamParams::foot(), RealisationMode::default())?;
//! // About 1.7 kN at 6 bar and no contraction (DMSP-20 datasheet: about 1.5 kN).
//! let f = foot.force(0.250, 0.0, 6.0 * BAR);
//! assert!((1300.0..1800.0).contains(&f));
//!
//! // Ask for 100 N less than the bias tension at the static length, then let the valve act.
//! let (p_cmd, saturated) = foot.pressure_for(-100.0, 0.248, 0.0);
//! assert!(!saturated);
//! let lag = PressureLag::default();
//! let p = lag.step(3.0 * BAR, p_cmd, 1.0); // many time constants later
//! let delivered = foot.force(0.248, 0.0, p) - foot.bias_force(0.248);
//! assert!((delivered + 100.0).abs() < 1e-6);
//! # Ok::<(), kangaroo_actuators::ActuatorError>(())
//! ```
#![warn(missing_docs)]

mod catalogue_fit;
mod chamber;
mod error;
mod force_law;
mod force_law_kind;
mod gas;
mod pam;
mod params;
mod pneumatic_muscle;
mod pneumatic_params;
mod pressure;
mod pressure_loop;
mod realisation_mode;
mod realise;
mod spool;
mod supply;
mod valve_flow;
mod valve_params;
mod volume;

pub use catalogue_fit::{CatalogueFit, CataloguePoint, DMSP20_POINTS};
pub use chamber::{air_mass, chamber_pressure_rate};
pub use error::ActuatorError;
pub use force_law::ForceLaw;
pub use force_law_kind::ForceLawKind;
pub use gas::{R_AIR, RHO_ANR, T0, free_air_density};
pub use pam::{Contraction, ForceSample, Pam};
pub use params::{BAR, MuscleParams, PamParams};
pub use pneumatic_muscle::{
    AirFlows, AirRate, AirState, AirStep, PneumaticMuscle, PneumaticRates, ValveDrive,
};
pub use pneumatic_params::PneumaticParams;
pub use pressure::PressureLag;
pub use pressure_loop::PressureLoop;
pub use realisation_mode::RealisationMode;
pub use realise::Realisation;
pub use spool::{spool_openings, spool_rate};
pub use supply::{SupplyParams, UNLOADER_BAND, free_air_volume};
pub use valve_flow::{Iso6358, LAMINAR_RATIO, sonic_conductance_from_nominal_flow};
pub use valve_params::ValveParams;
pub use volume::{ATMOSPHERE, free_air, volume, volume_rate};
