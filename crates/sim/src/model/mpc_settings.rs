//! The `[mpc]` section of the model file: the constrained model predictive controller of the
//! `mpc` mode (`linear/mpc_design.rs`).

use crate::model::preview_settings::LqWeights;
use serde::{Deserialize, Serialize};

/// The `[mpc]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MpcSettings {
    /// Samples planned ahead, `N`.
    pub horizon: usize,
    /// Lengths of the blocks of samples over which one move is held, summing to `horizon`;
    /// empty: a move per sample.
    pub move_blocks: Vec<usize>,
    /// Check the soft bounds at every `soft_every`-th step of the plan and at its end.
    pub soft_every: usize,
    /// The soft bounds on the suspension deflection [m]: the travel to the bump stops.
    pub deflection_min_m: f64,
    /// Upper end of the travel [m].
    pub deflection_max_m: f64,
    /// Price of violating a soft bound, a multiple of the cost's own weight on its output
    /// (quadratic; linear at that times the bound's size) [-].
    pub penalty: f64,
    /// QP iterations per sample before the sample falls back to the last plan.
    pub max_iterations: u32,
    /// The QP's relative tolerance on its duality gap and residuals (0 < · < 1).
    pub tolerance: f64,
    /// The cost.
    pub weights: LqWeights,
}

impl Default for MpcSettings {
    fn default() -> Self {
        Self {
            horizon: 20,
            move_blocks: vec![1, 1, 1, 1, 2, 2, 4, 4, 4],
            soft_every: 4,
            deflection_min_m: -0.0267,
            deflection_max_m: 0.0797,
            penalty: 100.0,
            max_iterations: 50,
            tolerance: kangaroo_control::MPC_TOLERANCE,
            // Tuned at 1 m of look-ahead (models/paper.toml has the command).
            weights: LqWeights {
                tyre_load_weight: 3.67e-7,
                deflection_weight: 580.0,
                force_weight: 3.22e-9,
                ..LqWeights::default()
            },
        }
    }
}
