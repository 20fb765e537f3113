//! Simulation: the model file, integrators, the plant, the driver loop with a sampled
//! controller, recorded channels and run summaries.
//!
//! ```
//! use kangaroo_sim::{Model, Scenario, run};
//! let model = Model::default();
//! let scenario = Scenario { duration: 0.1, ..Scenario::default() };
//! let out = run(&model, &scenario, &mut kangaroo_control::Passive).unwrap();
//! assert_eq!(out.trajectory.len(), 101);
//! ```
#![warn(missing_docs)]
// Index loops read like the numerical recipes they implement.
#![allow(clippy::needless_range_loop)]

pub mod actuation;
pub mod allocation;
pub mod closed_loop;
pub mod controller_settings;
pub mod cosim;
pub mod error;
pub mod guard;
pub mod integrator;
pub mod lanes;
pub mod linear_law;
pub mod linearise;
pub mod lqr_design;
pub mod lqr_settings;
pub mod mode;
pub mod model;
pub mod model_comments;
pub mod output;
pub mod pam_bank;
pub mod pams;
pub mod plant;
pub mod progress;
pub mod provenance;
mod recorder;
pub mod run;
mod run_state;
pub mod scenario;
pub mod skyhook_settings;
pub mod start_check;
pub mod summary;
pub mod tableau;
pub mod trajectory;
pub mod units;
mod validate;
pub mod work;

pub use error::{ModelError, RunError};
pub use kangaroo_analysis::input_file;
pub use mode::Mode;
pub use model::Model;
pub use run::{RunOutput, RunStart, run, run_mode, run_on_road, run_on_road_from, run_with_stop};
pub use scenario::Scenario;
pub use start_check::StartCheck;
