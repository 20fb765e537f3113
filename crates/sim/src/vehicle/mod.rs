//! The half vehicle: its build from a model's `[vehicle]` (`assemble.rs`), the plant on a road
//! under both wheels (`plant.rs`), its controller modes, the centralised regulator and wheelbase preview (`regulator.rs`), a run with the vehicle's metrics (`run.rs`), the bounce and pitch transmissibility (`response.rs`) and what
//! `simulate` writes of it (`output.rs`).

pub(crate) mod assemble;
pub(crate) mod output;
pub(crate) mod plant;
pub(crate) mod regulator;
pub(crate) mod response;
pub(crate) mod run;
