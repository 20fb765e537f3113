//! Runs: the driver loop (`driver.rs`) and its work at each controller sample (`run_state.rs`),
//! which records channels and events (`recorder.rs`, into what a run produced: `outcome.rs`)
//! and watches for divergence (`guard.rs`); runs in lanes (`lanes.rs`, one group advanced in
//! lockstep in `lane_group.rs`); the co-simulation a host steps (`cosim.rs`, what its
//! commands drive in `actuation.rs`); and the leg a learning agent steps on a seeded road
//! (`episode.rs`).

pub(crate) mod actuation;
pub(crate) mod cosim;
pub(crate) mod driver;
pub(crate) mod episode;
pub(crate) mod guard;
mod lane_group;
pub(crate) mod lanes;
pub(crate) mod outcome;
mod preview_sensor;
mod recorder;
pub(crate) mod run_state;
