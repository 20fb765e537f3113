//! Constrained linear model predictive control over a [`SampledLq`](crate::SampledLq): at each
//! sample, the plan of `N` moves that minimises the sampled LQ cost over the horizon plus a
//! terminal cost, with hard bounds on the inputs and soft bounds on outputs, from the measured
//! state and the previewed disturbance; its first move is applied (receding horizon).
//!
//! - The QP is condensed (the states eliminated, Maciejowski, *Predictive Control with
//!   Constraints*, 2002, ch. 3): its Hessian and constraint matrix are constant and built
//!   once in [`Mpc::new`], together with the affine maps from the state and the preview to
//!   its linear term and its bounds, so a sample costs two matrix–vector products and one
//!   solve (`condense.rs`).
//! - The terminal cost is the discrete Riccati solution, so that with no constraint active
//!   the plan's first move is the preview regulator's, `−K x₀ − Σ K_i w_i`
//!   ([`SampledLq::preview`](crate::SampledLq::preview)); Rawlings, Mayne and Diehl, *Model
//!   Predictive Control*, 2nd ed., 2017, §2.5.
//! - The moves may be held over blocks of steps ([`MpcProblem::move_blocks`]), fewer
//!   variables for a cheaper QP.
//! - Output bounds are soft, with exact (linear) and quadratic penalties on their violation
//!   (Kerrigan and Maciejowski, UKACC Control 2000), so that every QP is feasible.
//! - The QP is solved by clarabel's interior-point method (Goulart and Chen, *Clarabel: an
//!   interior-point solver for conic programs with quadratic objectives*, 2024), the data
//!   updated in place between samples (`update_q`, `update_b`), the iteration count its only
//!   limit, without iterative refinement ([`MpcProblem::tolerance`] sets its accuracy).
//! - A sample whose QP is not solved (iteration limit, numerical trouble) applies the last
//!   solved plan shifted by the samples since it was made, zero beyond its end, clipped to
//!   the input bounds, and counts in [`MpcStats`]. A solve never panics.

mod condense;
mod problem;
#[cfg(test)]
mod tests;

pub use problem::{MAX_MPC_HORIZON, MPC_TOLERANCE, MpcProblem, SoftBound};

use crate::ControlError;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use condense::{Condensed, condense};
#[cfg(test)]
use nalgebra::DMatrix;
use nalgebra::DVector;

/// What an [`Mpc`] has done since it was built or reset.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MpcStats {
    /// Samples solved (QP calls).
    pub solves: u64,
    /// QPs whose status was not solved (iteration limit included).
    pub failures: u64,
    /// Of `failures`, those that reached `max_iterations`.
    pub iteration_limit_hits: u64,
    /// QPs that clarabel reported solved to its reduced accuracy (`AlmostSolved`), accepted
    /// as solved.
    pub almost_solved: u64,
    /// Samples whose move came from the shifted last plan: failures and samples with a
    /// non-finite or mis-sized state or preview.
    pub fallbacks: u64,
    /// Interior-point iterations over all solves.
    pub iterations_total: u64,
}

/// A constrained linear MPC (module doc).
pub struct Mpc {
    nx: usize,
    nu: usize,
    horizon: usize,
    bounds: Vec<[f64; 2]>,
    qp: Condensed,
    solver: DefaultSolver<f64>,
    theta: DVector<f64>,
    q: Vec<f64>,
    b: Vec<f64>,
    /// The last solved plan `[u₀ … u_{N−1}]` in the inputs' units; empty before the first.
    plan: Vec<f64>,
    /// Samples since `plan` was made.
    age: usize,
    stats: MpcStats,
}

impl std::fmt::Debug for Mpc {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mpc")
            .field("nx", &self.nx)
            .field("nu", &self.nu)
            .field("horizon", &self.horizon)
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl Mpc {
    /// Validates `p` and builds everything constant: the condensed QP, its maps from the state
    /// and preview, and the solver (its matrices factorised symbolically once).
    pub fn new(p: MpcProblem) -> Result<Self, ControlError> {
        p.validate()?;
        let qp = condense(&p)?;
        let settings = settings(p.max_iterations, p.tolerance)?;
        let rows = qp.b0.len();
        let solver = DefaultSolver::new(
            &qp.p,
            &qp.q0,
            &qp.a,
            &qp.b0,
            &[NonnegativeConeT(rows)],
            settings,
        )
        .map_err(|e| solver_error(e.to_string()))?;
        let (nx, nu) = (p.plant.nx(), p.plant.nu());
        Ok(Self {
            nx,
            nu,
            horizon: p.horizon,
            bounds: p.input_bounds,
            theta: DVector::zeros(nx + p.horizon + nx),
            q: qp.q0.clone(),
            b: qp.b0.clone(),
            qp,
            solver,
            plan: Vec::new(),
            age: 0,
            stats: MpcStats::default(),
        })
    }

    /// Number of states the plan is made from.
    pub fn nx(&self) -> usize {
        self.nx
    }

    /// Number of inputs.
    pub fn nu(&self) -> usize {
        self.nu
    }

    /// Number of moves planned.
    pub fn horizon(&self) -> usize {
        self.horizon
    }

    /// The first move of the plan from the state `x0` (nx) with the disturbances `w` (`w[i]`
    /// at step `i`; beyond the values given, 0; beyond `N`, ignored), clipped to the input
    /// bounds. A QP not solved, or an `x0` of the wrong length or anything non-finite in `x0`
    /// or `w`, gives the fallback (module doc) instead.
    pub fn solve(&mut self, x0: &[f64], w: &[f64]) -> Vec<f64> {
        self.solve_with(x0, w, &[])
    }

    /// [`Mpc::solve`] with the terminal cost's term in the disturbances known beyond the
    /// horizon, `2 x_Nᵀ r` with `r = Σ_j p_j w_{N+j}` ([`crate::PreviewGains::cost_to_go`]):
    /// with it, and no bound active, the first move is the preview regulator's however far
    /// the look-ahead reaches past the horizon. `r` has `nx` entries, or none for no term.
    pub fn solve_with(&mut self, x0: &[f64], w: &[f64], r: &[f64]) -> Vec<f64> {
        let known = w.len().min(self.horizon);
        let good = x0.len() == self.nx
            && (r.is_empty() || r.len() == self.nx)
            && x0.iter().chain(&w[..known]).chain(r).all(|v| v.is_finite());
        if good && self.solve_qp(x0, &w[..known], r) {
            self.age = 0;
            return self.clipped(0);
        }
        self.stats.fallbacks += 1;
        self.age += 1;
        self.clipped(self.age)
    }

    /// Sets up and solves one QP; `true` with a plan made.
    fn solve_qp(&mut self, x0: &[f64], w: &[f64], r: &[f64]) -> bool {
        let nx = self.nx;
        self.theta.fill(0.0);
        self.theta.rows_mut(0, nx).copy_from_slice(x0);
        self.theta.rows_mut(nx, w.len()).copy_from_slice(w);
        self.theta
            .rows_mut(nx + self.horizon, r.len())
            .copy_from_slice(r);
        self.stats.solves += 1;
        let nuv = self.qp.nv;
        let qu = &self.qp.q_theta * &self.theta;
        self.q[..nuv].copy_from_slice(qu.as_slice());
        let from = self.qp.b_theta_from;
        let bt = &self.qp.b_theta * &self.theta;
        for (i, v) in bt.iter().enumerate() {
            self.b[from + i] = self.qp.b0[from + i] + v;
        }
        if self.solver.update_q(&self.q).is_err() || self.solver.update_b(&self.b).is_err() {
            self.stats.failures += 1;
            return false;
        }
        self.solver.solve();
        self.stats.iterations_total += u64::from(self.solver.info.iterations);
        let status = self.solver.solution.status;
        let x = &self.solver.solution.x;
        let solved = match status {
            SolverStatus::Solved => true,
            SolverStatus::AlmostSolved => {
                self.stats.almost_solved += 1;
                true
            }
            _ => false,
        } && x[..nuv].iter().all(|v| v.is_finite());
        if !solved {
            self.stats.failures += 1;
            if status == SolverStatus::MaxIterations {
                self.stats.iteration_limit_hits += 1;
            }
            return false;
        }
        let (scale, nu) = (&self.qp.scale, self.nu);
        self.plan.clear();
        for &b in &self.qp.step_block {
            self.plan.extend((0..nu).map(|i| x[b * nu + i] * scale[i]));
        }
        true
    }

    /// Move `k` of the last plan clipped to the bounds; 0 past its end or with no plan.
    fn clipped(&self, k: usize) -> Vec<f64> {
        (0..self.nu)
            .map(|i| {
                let v = self.plan.get(k * self.nu + i).copied().unwrap_or(0.0);
                let [lo, hi] = self.bounds[i];
                v.clamp(lo, hi)
            })
            .collect()
    }

    /// What the controller has done since it was built or reset.
    pub fn stats(&self) -> MpcStats {
        self.stats
    }

    /// Forgets the last plan and the statistics.
    pub fn reset(&mut self) {
        self.plan.clear();
        self.age = 0;
        self.stats = MpcStats::default();
    }

    /// The last solved plan `[u₀ … u_{N−1}]` (nu · N, inputs' units, not clipped), as made at
    /// its sample; empty before the first solve and after [`Mpc::reset`].
    pub fn last_plan(&self) -> &[f64] {
        &self.plan
    }
}

/// clarabel's settings: the data updatable in place (no presolve, no zeros dropped), the
/// iteration count the only limit, and no iterative refinement of the KKT solves (a third of
/// a solve's time on the leg, and not needed at the tolerances of a control move once the QP
/// is scaled, `condense.rs`).
fn settings(
    max_iterations: u32,
    tolerance: f64,
) -> Result<clarabel::solver::DefaultSettings<f64>, ControlError> {
    DefaultSettingsBuilder::default()
        .max_iter(max_iterations)
        .verbose(false)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .iterative_refinement_enable(false)
        .tol_gap_abs(tolerance)
        .tol_gap_rel(tolerance)
        .tol_feas(tolerance)
        .build()
        .map_err(|e| solver_error(e.to_string()))
}

fn solver_error(e: String) -> ControlError {
    ControlError::invalid(
        "MpcProblem",
        format!("clarabel refused the QP: {e}"),
        "a QP clarabel accepts",
        "report this: the problem passed validation",
    )
}

/// `[x_k]` of the plant driven by the plan `u` (nu · N) and `w` (0 beyond its end), k = 0 … N.
#[cfg(test)]
pub(crate) fn simulate(
    plant: &crate::SampledLq,
    x0: &[f64],
    u: &[f64],
    w: &[f64],
) -> Vec<DVector<f64>> {
    let m = plant.nu();
    let mut x = vec![DVector::from_column_slice(x0)];
    for k in 0..u.len() / m {
        let uk = DMatrix::from_column_slice(m, 1, &u[k * m..(k + 1) * m]);
        let wk = w.get(k).copied().unwrap_or(0.0);
        let next = &plant.phi * &x[k] + &plant.gamma * uk + &plant.gamma_w * wk;
        x.push(DVector::from_column_slice(next.as_slice()));
    }
    x
}
