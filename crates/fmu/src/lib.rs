//! The kangaroo leg as a Functional Mock-up Unit: a thin FMI 3.0 and FMI 2.0 co-simulation
//! layer over [`kangaroo_sim::CoSim`], with no physics of its own.
//!
//! # The C functions
//!
//! The shared library (`kangaroo_fmu.so`, named by [`MODEL_IDENTIFIER`]) exports the C
//! functions of both standards, those of [`fmi3`] and of [`fmi2`], the two modules this crate
//! keeps public as the standards' namespaces (each with its callback types). Every function
//! catches panics and answers the FMI error status with a logged message; the host's instance
//! pointer is an id into a registry of live instances, never reused, so that a call on a freed
//! or unknown instance is an error and never a crash, and the library stays loaded once a host
//! has loaded it. The FMU-state pointers are ids in the same way.
//!
//! # Instances
//!
//! An [`Instance`] reads the model back from the FMU's `resources/` folder ([`MODEL_FILE`]) at
//! instantiation, checks the host's token against it ([`instantiation_token`]), and follows
//! the FMI [`State`] machine whatever the version; every failure is an [`FmuError`] whose
//! message names the variable.
//!
//! # FMU states
//!
//! [`Instance::save_state`] takes everything of an instance that evolves as an [`FmuState`]
//! (the co-simulation cloned), [`Instance::restore_state`] puts it back, and the instance goes
//! on bit for bit as it did from there. [`Instance::serialize_state`] writes a state as bytes
//! (a header with the format's [`FORMAT_VERSION`] and the FMU's token, a checksum, then the
//! state) and [`Instance::deserialize_state`] reads them back into an instance of the same
//! FMU, refusing another FMU's state or a truncated or altered buffer with a message naming
//! what differs. The host's state pointers are ids, as its instance pointers are: a freed or
//! foreign one is an error, never a crash.
//!
//! # Variables
//!
//! The [`Variables`] of a model ([`variables`]) come from the model alone, so that the model
//! description and the library agree: each [`Variable`] has a [`Causality`], a [`Kind`] and a
//! value reference, which stands for a [`Slot`]. Inputs are the road ([`ROAD_INPUTS`]) and the
//! line commands ([`COMMAND_INPUTS`], or [`PRESSURE_INPUTS`]); outputs the channels of
//! `trajectory.csv` from [`CHANNEL_VR`] on and the bump stops' contact flags from [`STOP_VR`];
//! parameters the [`ACTUATION`] at [`ACTUATION_VR`] (its values by [`actuation_value`]), the
//! muscles' [`DYNAMICS`] at [`DYNAMICS_VR`] (the model key `pam.dynamics`, its levels
//! [`DYNAMICS_LEVELS`] numbered by [`dynamics_value`]; under `valve` the pressure inputs are
//! the set-points of the muscles' pressure loops) and the numeric model keys under
//! [`PARAMETER_SECTIONS`] from [`PARAMETER_VR`] on ([`parameter_keys`]). Units come from a channel's name ([`channel_unit`]) or a key's
//! comment, in ASCII ([`ascii_unit`]).
//!
//! # The model description
//!
//! [`model_description`] writes `modelDescription.xml` for an [`FmiVersion`] from the model
//! file, as `kangaroo fmu` packs it.
#![warn(missing_docs)]
#![allow(non_snake_case)]

mod description;
mod ffi;
pub mod fmi2;
pub mod fmi3;
mod fmu_state;
mod instance;
mod model_file;
mod state_format;
mod state_handles;
mod token;
mod units;
mod values;
mod variables;

pub use description::{FmiVersion, MODEL_IDENTIFIER, model_description};
pub use fmu_state::FmuState;
pub use instance::{FmuError, Instance, State};
pub use model_file::MODEL_FILE;
pub use state_format::FORMAT_VERSION;
pub use token::instantiation_token;
pub use units::{PARAMETER_SECTIONS, ascii_unit, channel_unit, parameter_keys};
pub use variables::{
    ACTUATION, ACTUATION_VR, CHANNEL_VR, COMMAND_INPUTS, Causality, DYNAMICS, DYNAMICS_LEVELS,
    DYNAMICS_VR, Kind, PARAMETER_VR, PRESSURE_INPUTS, ROAD_INPUTS, STOP_VR, Slot,
    VEHICLE_COMMAND_VR, VEHICLE_ROAD_INPUTS, Variable, Variables, VehicleLayout, actuation_value,
    dynamics_value, variables,
};
