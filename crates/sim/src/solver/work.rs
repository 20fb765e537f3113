//! Bounds on the work one run may ask for, so that a mistyped step or duration is an error up
//! front that names the product and the limit, not a run that never ends.
//!
//! A fixed-step run's work is known before it starts: its controller samples times the RK4
//! steps of each sample times four right-hand sides ([`planned_rhs`]). An adaptive run's is
//! not, so the integrator counts its right-hand sides and stops the run at the same limit
//! ([`MAX_RHS_PER_RUN`]), and a largest step that alone would pass it is refused up front; `solver.min_step` has a floor
//! ([`MIN_ADAPTIVE_STEP`](crate::solver::work_limits::MIN_ADAPTIVE_STEP)) so that it
//! cannot stall in steps below the resolution of time itself.

use crate::error::ModelError;
use crate::solver::integrator::{Method, SolverParams, fixed_steps};
use crate::solver::work_limits::MAX_RHS_PER_RUN;

/// Right-hand sides a fixed-step run of `duration` [s] makes at controller period
/// `sample_period` [s]; `None` for an adaptive method, whose work is not known before it runs.
pub fn planned_rhs(solver: &SolverParams, sample_period: f64, duration: f64) -> Option<f64> {
    match solver.method {
        Method::Rk4 => {
            let samples = (duration / sample_period).round().max(1.0);
            let (steps, _) = fixed_steps(sample_period, solver.step);
            Some(samples * steps as f64 * 4.0)
        }
        Method::Dopri5 => None,
    }
}

/// Checks that a run of `duration` [s] stays within [`MAX_RHS_PER_RUN`]; `duration_name` is
/// what the user calls the duration (`--duration`, `communicationStepSize`).
pub fn check_run(
    solver: &SolverParams,
    sample_period: f64,
    duration: f64,
    duration_name: &str,
) -> Result<(), ModelError> {
    match planned_rhs(solver, sample_period, duration) {
        Some(rhs) if rhs > MAX_RHS_PER_RUN as f64 => Err(ModelError::TooMuchWork {
            product: format!(
                "{duration_name} {duration} s / solver.step {} s × 4 stages = {rhs:.3e} right-hand sides",
                solver.step
            ),
            limit: format!("{MAX_RHS_PER_RUN:.0e} per run"),
            fix: format!(
                "a solver.step of at least {:.1e} s for this duration, or a {duration_name} of at most {:.3e} s at this step",
                solver.step * rhs / MAX_RHS_PER_RUN as f64,
                duration * MAX_RHS_PER_RUN as f64 / rhs
            ),
        }),
        Some(_) => Ok(()),
        // An adaptive run takes at least `duration / max_step` steps of six right-hand sides
        // (Dormand–Prince, first stage reused), whatever its tolerances.
        None => {
            let least = (duration / solver.max_step).ceil() * 6.0;
            if least > MAX_RHS_PER_RUN as f64 {
                return Err(ModelError::TooMuchWork {
                    product: format!(
                        "{duration_name} {duration} s / solver.max_step {} s × 6 stages = at least {least:.3e} right-hand sides",
                        solver.max_step
                    ),
                    limit: format!("{MAX_RHS_PER_RUN:.0e} per run"),
                    fix: format!(
                        "a solver.max_step of at least {:.1e} s for this duration, or a {duration_name} of at most {:.3e} s at this largest step",
                        solver.max_step * least / MAX_RHS_PER_RUN as f64,
                        duration * MAX_RHS_PER_RUN as f64 / least
                    ),
                });
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::work_limits::MIN_STEP;

    #[test]
    fn the_paper_run_is_far_inside_and_a_femtosecond_step_is_refused() {
        let mut s = SolverParams::default();
        assert_eq!(planned_rhs(&s, 1e-3, 10.0), Some(10_000.0 * 10.0 * 4.0));
        assert!(check_run(&s, 1e-3, 10.0, "--duration").is_ok());
        s.step = MIN_STEP;
        let e = check_run(&s, 1e-3, 1e5, "--duration")
            .unwrap_err()
            .to_string();
        assert!(e.contains("right-hand sides") && e.contains("1e9"), "{e}");
        s.method = Method::Dopri5;
        assert!(
            check_run(&s, 1e-3, 1e5, "--duration").is_ok(),
            "checked as it runs"
        );
        // Its largest step bounds its least work.
        s.max_step = 1e-9;
        let e = check_run(&s, 1e-3, 10.0, "--duration")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("solver.max_step") && e.contains("6.000e10"),
            "{e}"
        );
    }
}
