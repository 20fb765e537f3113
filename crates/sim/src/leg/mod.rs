//! The leg as a plant: built at its static balance, with the road of its run (`assemble.rs`),
//! its muscles fitted (`pam_bank.rs`) with their valves and reservoir (`valve_bank.rs`), as a
//! first-order ODE (`plant.rs`), what is read off it after an evaluation (`measure.rs`), and
//! its posture at a recorded instant, for drawing (`posture.rs`).

pub(crate) mod assemble;
pub(crate) mod measure;
pub(crate) mod pam_bank;
pub(crate) mod plant;
pub(crate) mod posture;
pub(crate) mod valve_bank;
