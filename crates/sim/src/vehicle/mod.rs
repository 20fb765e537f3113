//! The half vehicle: its build from a model's `[vehicle]` (`assemble.rs`), the plant on a road
//! under both wheels (`plant.rs`), where a run reads it (`probe.rs`), its controller modes,
//! the centralised regulator with wheelbase preview (`regulator.rs`) and the quarter modes per
//! corner (`corner_control.rs`), a run with the vehicle's
//! metrics (`run.rs`), its bounce and pitch transmissibility (`response.rs`), what
//! `simulate` writes of a run (`output.rs`) and its co-simulation, the FMU's plant
//! (`cosim.rs`).

pub(crate) mod assemble;
pub(crate) mod corner_control;
pub(crate) mod cosim;
pub(crate) mod output;
pub(crate) mod plant;
pub(crate) mod probe;
pub(crate) mod regulator;
pub(crate) mod response;
pub(crate) mod run;
