//! The leg linearised about its static balance with its muscles, realisation and pressure lag
//! (`linearise.rs`), the LQR and Kalman gains designed on it (`lqr_design.rs`), the same sampled at the controller's period (`sampled_design.rs`) the preview regulator on it (`preview_design.rs`), the constrained MPC on it (`mpc_design.rs`) and its closed loop's RMS values (`sampled_loop.rs`), a controller's
//! linear form closed around it (`closed_loop.rs`), and whether a run starts from a stable
//! equilibrium (`start_check.rs`).

pub(crate) mod closed_loop;
pub(crate) mod linearise;
pub(crate) mod lqr_design;
pub(crate) mod mpc_design;
pub(crate) mod preview_design;
pub(crate) mod sampled_design;
pub(crate) mod sampled_loop;
pub(crate) mod start_check;
