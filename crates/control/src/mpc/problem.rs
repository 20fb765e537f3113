//! What a constrained MPC is asked to solve: the plant, the horizon, the hard input box and the
//! soft output bounds, and their validation.

use crate::ControlError;
use crate::SampledLq;
use nalgebra::DMatrix;

/// Longest horizon [`crate::Mpc::new`] accepts [samples]: the condensed QP is dense in the
/// moves, `(nu · N)²` entries.
pub const MAX_MPC_HORIZON: usize = 1000;

/// A QP tolerance for [`MpcProblem::tolerance`] that meets the tests' 1e-6 on the moves.
pub const MPC_TOLERANCE: f64 = 1e-6;

/// One soft output constraint, `lower ≤ y ≤ upper` with `y = c·x + d·u + f w`, that may be
/// violated at the price `linear_penalty · s + quadratic_penalty · s²` for a violation `s ≥ 0`
/// (in the units of `y`) at each step (Kerrigan and Maciejowski, *Soft constraints and exact
/// penalty functions in model predictive control*, UKACC Control 2000: with a linear price
/// above the constraint's Lagrange multiplier the soft optimum is the hard one whenever that
/// is feasible). A bound with both prices 0 is left out of the QP.
#[derive(Debug, Clone, PartialEq)]
pub struct SoftBound {
    /// Name, for messages (e.g. `deflection`).
    pub name: String,
    /// The output's map from the state (nx).
    pub c: Vec<f64>,
    /// The output's map from the inputs (nu).
    pub d: Vec<f64>,
    /// The output's map from the disturbance.
    pub f: f64,
    /// Lower bound (−∞: none).
    pub lower: f64,
    /// Upper bound (+∞: none).
    pub upper: f64,
    /// Price per unit of violation per step (≥ 0), in the cost's units per unit of `y`.
    pub linear_penalty: f64,
    /// Price per squared unit of violation per step (≥ 0).
    pub quadratic_penalty: f64,
}

/// A constrained linear MPC problem over the sampled plant of a [`SampledLq`].
#[derive(Debug, Clone, PartialEq)]
pub struct MpcProblem {
    /// `x⁺ = Φ x + Γ u + Γ_w w` with the stage cost `[x; u; w]ᵀ M_d [x; u; w]`.
    pub plant: SampledLq,
    /// Terminal cost `x_Nᵀ X x_N` (nx × nx, symmetric): the discrete Riccati solution of
    /// `plant.regulator()` makes the horizon's cost the infinite one's while no constraint is
    /// active (Rawlings, Mayne and Diehl, *Model Predictive Control: Theory, Computation, and
    /// Design*, 2nd ed., 2017, §2.5).
    pub terminal: DMatrix<f64>,
    /// Number of moves `N` (1 ..= [`MAX_MPC_HORIZON`]).
    pub horizon: usize,
    /// Hard bounds `[lower, upper]` per input, `lower ≤ 0 ≤ upper` (the rest command is
    /// always feasible); ±∞ for none.
    pub input_bounds: Vec<[f64; 2]>,
    /// Lengths of the blocks of steps over which one move is held, summing to `horizon`
    /// (e.g. `[1, 1, 1, 1, 2, 2, 4, 4, 4]` for N = 20: 9 moves planned instead of 20); empty:
    /// a move per step. Blocking makes the QP much smaller; with blocks the unconstrained
    /// first move is no longer the preview regulator's.
    pub move_blocks: Vec<usize>,
    /// Soft output bounds, applied at steps `1 ..= N` (the states after each move), or at
    /// every `soft_every`-th of them and at `N`.
    pub soft: Vec<SoftBound>,
    /// Check the soft bounds at steps `soft_every, 2 soft_every, …` and `N` only (1: at every
    /// step; Maciejowski 2002 §3.2's coincidence points): fewer rows, a cheaper QP, the bound
    /// unchecked in between.
    pub soft_every: usize,
    /// The QP's relative tolerance on the duality gap and the residuals (clarabel's
    /// `tol_gap_abs`, `tol_gap_rel`, `tol_feas`, 0 < · < 1; its default is 1e-8, a move
    /// within ~1e-6 of its bound range needs no more than [`MPC_TOLERANCE`]).
    pub tolerance: f64,
    /// Iteration limit of the QP solver per sample (≥ 1); never a time limit, so that results
    /// do not depend on the machine.
    pub max_iterations: u32,
}

impl MpcProblem {
    /// Every size, sign and finiteness the solver relies on; the error names the field.
    pub(crate) fn validate(&self) -> Result<(), ControlError> {
        let p = &self.plant;
        let (n, m) = (p.nx(), p.nu());
        if !(1..=MAX_MPC_HORIZON).contains(&self.horizon) {
            return Err(ControlError::invalid(
                "MpcProblem.horizon",
                self.horizon,
                format!("1 ..= {MAX_MPC_HORIZON} samples"),
                "give the number of moves to plan, at least 1",
            ));
        }
        let blocked = self
            .move_blocks
            .iter()
            .try_fold(0usize, |a, &b| a.checked_add(b));
        if !self.move_blocks.is_empty()
            && (blocked != Some(self.horizon) || self.move_blocks.contains(&0))
        {
            return Err(ControlError::invalid(
                "MpcProblem.move_blocks",
                format!("{:?}", self.move_blocks),
                format!("block lengths ≥ 1 summing to the horizon {}", self.horizon),
                "make the blocks add up to the horizon, or leave them empty",
            ));
        }
        if self.soft_every == 0 {
            return Err(ControlError::invalid(
                "MpcProblem.soft_every",
                0,
                "at least 1",
                "give 1 to check the soft bounds at every step",
            ));
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(ControlError::invalid(
                "MpcProblem.tolerance",
                self.tolerance,
                "0 < tolerance < 1",
                "give e.g. MPC_TOLERANCE",
            ));
        }
        if self.max_iterations == 0 {
            return Err(ControlError::invalid(
                "MpcProblem.max_iterations",
                0,
                "at least 1",
                "give the QP solver an iteration limit (e.g. 50)",
            ));
        }
        if n == 0
            || m == 0
            || p.phi.ncols() != n
            || p.gamma.nrows() != n
            || p.gamma_w.shape() != (n, 1)
            || p.weight.shape() != (n + m + 1, n + m + 1)
        {
            return Err(ControlError::invalid(
                "MpcProblem.plant",
                format!(
                    "Φ {:?}, Γ {:?}, Γ_w {:?}, M_d {:?}",
                    p.phi.shape(),
                    p.gamma.shape(),
                    p.gamma_w.shape(),
                    p.weight.shape()
                ),
                "Φ n × n, Γ n × m, Γ_w n × 1, M_d (n + m + 1) square, n, m ≥ 1",
                "build the plant with SampledLq::from_continuous",
            ));
        }
        let finite = |m: &DMatrix<f64>| m.iter().all(|v| v.is_finite());
        if !(finite(&p.phi) && finite(&p.gamma) && finite(&p.gamma_w) && finite(&p.weight)) {
            return Err(ControlError::invalid(
                "MpcProblem.plant",
                "a non-finite entry",
                "finite matrices",
                "build the plant with SampledLq::from_continuous",
            ));
        }
        if self.terminal.shape() != (n, n) || !finite(&self.terminal) {
            return Err(ControlError::invalid(
                "MpcProblem.terminal",
                format!("{:?}", self.terminal.shape()),
                format!("a finite {n} × {n} matrix"),
                "give the Riccati solution plant.regulator()?.x",
            ));
        }
        if self.input_bounds.len() != m {
            return Err(ControlError::invalid(
                "MpcProblem.input_bounds",
                format!("{} bounds", self.input_bounds.len()),
                format!("one [lower, upper] per input ({m})"),
                "give a bound per input",
            ));
        }
        for (i, &[lo, hi]) in self.input_bounds.iter().enumerate() {
            if lo.is_nan() || hi.is_nan() || lo > 0.0 || hi < 0.0 {
                return Err(ControlError::invalid(
                    format!("MpcProblem.input_bounds[{i}]"),
                    format!("[{lo}, {hi}]"),
                    "lower ≤ 0 ≤ upper (±inf for none)",
                    "widen the bound to contain the rest command 0",
                ));
            }
        }
        for (j, s) in self.soft.iter().enumerate() {
            let field = |f: &str| format!("MpcProblem.soft[{j}] '{}'.{f}", s.name);
            if s.c.len() != n || !s.c.iter().all(|v| v.is_finite()) {
                return Err(ControlError::invalid(
                    field("c"),
                    format!("{} entries", s.c.len()),
                    format!("{n} finite entries, one per state"),
                    "give the output's row of C",
                ));
            }
            if s.d.len() != m || !s.d.iter().all(|v| v.is_finite()) {
                return Err(ControlError::invalid(
                    field("d"),
                    format!("{} entries", s.d.len()),
                    format!("{m} finite entries, one per input"),
                    "give the output's row of D",
                ));
            }
            if !s.f.is_finite() {
                return Err(ControlError::invalid(
                    field("f"),
                    s.f,
                    "a finite number",
                    "give the output's disturbance feedthrough",
                ));
            }
            let both_open = s.lower == f64::NEG_INFINITY && s.upper == f64::INFINITY;
            if s.lower.is_nan()
                || s.upper.is_nan()
                || s.lower > s.upper
                || s.lower == f64::INFINITY
                || s.upper == f64::NEG_INFINITY
                || both_open
            {
                return Err(ControlError::invalid(
                    field("lower, upper"),
                    format!("[{}, {}]", s.lower, s.upper),
                    "lower ≤ upper, at least one finite",
                    "order the bounds, or drop the bound",
                ));
            }
            for (name, v) in [
                ("linear_penalty", s.linear_penalty),
                ("quadratic_penalty", s.quadratic_penalty),
            ] {
                if !(v >= 0.0 && v.is_finite()) {
                    return Err(ControlError::invalid(
                        field(name),
                        v,
                        "a finite number ≥ 0",
                        "give a price ≥ 0 (0 and 0 ignore the bound)",
                    ));
                }
            }
        }
        Ok(())
    }
}
