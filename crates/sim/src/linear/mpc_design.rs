//! The `mpc` mode's problem, from the model: the leg's linearisation with its muscles and lag
//! and the `[mpc.weights]` cost sampled at the controller's period ([`sampled_design`]), the
//! discrete Riccati solution as the terminal cost, each muscle's command range at the static
//! posture as hard bounds on the moves ([`PamBank::command_range`]), and two soft bounds on the
//! outputs at the sample instants: the suspension deflection within the travel to the bump
//! stops (`mpc.deflection_min_m … deflection_max_m`) and the dynamic tyre load above minus
//! the static load (the tyre stays on the ground).
//!
//! A soft bound's violation `s` costs `ρ w T (s² + b s)` per step, `w` the cost's own weight
//! on that output, `T` the sample period, `b` the bound's size and `ρ` = `mpc.penalty`: in
//! the units of the stage cost, the quadratic price ρ times the cost's and an exact (linear)
//! price in proportion (Kerrigan and Maciejowski 2000).

use crate::error::ModelError;
use crate::leg::assemble::build_leg;
use crate::leg::pam_bank::PamBank;
use crate::linear::linearise::{DEFLECTION, LinearPlant, TYRE_LOAD};
use crate::linear::preview_design::sampled_feedback;
use crate::linear::sampled_design::{SampledDesign, sampled_design};
use crate::model::model_file::Model;
use crate::model::preview_settings::MAX_PREVIEW_SAMPLES;
use kangaroo_control::{ControlError, Mpc, MpcProblem, Predictive, SoftBound};
use nalgebra::DMatrix;

/// A design that cannot be made of the `[mpc.weights]`.
fn bad_weights(e: ControlError, model: &Model) -> ModelError {
    ModelError::Invalid {
        key: "mpc.weights".into(),
        value: model.mpc.weights.to_string(),
        allowed: format!(
            "weights the Riccati equation can be solved with ({e}); keep them within a few decades of [lqr]'s"
        ),
    }
}

fn bad(e: ControlError, model: &Model) -> ModelError {
    ModelError::Invalid {
        key: "mpc".into(),
        value: format!(
            "horizon {}, blocks {:?}",
            model.mpc.horizon, model.mpc.move_blocks
        ),
        allowed: e.to_string(),
    }
}

/// The `mpc` problem of `model`, with the leg's linearisation and the sampled design plant.
pub fn mpc_problem(model: &Model) -> Result<(LinearPlant, SampledDesign, MpcProblem), ModelError> {
    let s = &model.mpc;
    let ts = model.control.sample_period;
    let plant = LinearPlant::of_model(model, true)?;
    let weights = s.weights.lqr(&model.lqr);
    let d = sampled_design(&plant, &weights, ts).map_err(|e| bad_weights(e, model))?;
    let terminal = d.lq.regulator().map_err(|e| bad_weights(e, model))?.x;
    let (nx, nu) = (d.lq.nx(), d.lq.nu());
    let (mut leg, equilibrium) = build_leg(model)?;
    let static_load = equilibrium.preloads.tyre;
    let input_bounds = PamBank::fit(&model.pam, &mut leg.system)?
        .command_range()
        .to_vec();
    let soft = |name: &str, row: usize, lower: f64, upper: f64, weight: f64| {
        let (c, dd) = (&d.continuous.c, &d.continuous.d);
        let quadratic = s.penalty * weight * ts;
        let size = [lower, upper]
            .iter()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |a, v| a.max(v.abs()));
        SoftBound {
            name: name.into(),
            c: (0..nx).map(|j| c[(row, j)]).collect(),
            d: (0..nu).map(|j| dd[(row, j)]).collect(),
            f: dd[(row, nu)],
            lower,
            upper,
            linear_penalty: quadratic * size,
            quadratic_penalty: quadratic,
        }
    };
    let problem = MpcProblem {
        plant: d.lq.clone(),
        terminal,
        horizon: s.horizon,
        input_bounds,
        move_blocks: s.move_blocks.clone(),
        soft: vec![
            soft(
                "deflection",
                DEFLECTION,
                s.deflection_min_m,
                s.deflection_max_m,
                weights.deflection_weight,
            ),
            soft(
                "tyre load",
                TYRE_LOAD,
                -static_load,
                f64::INFINITY,
                weights.tyre_load_weight,
            ),
        ],
        soft_every: s.soft_every,
        tolerance: s.tolerance,
        max_iterations: s.max_iterations,
    };
    Ok((plant, d, problem))
}

/// The `mpc` mode's controller.
pub fn mpc_controller(model: &Model) -> Result<Predictive, ModelError> {
    let ts = model.control.sample_period;
    let (plant, d, problem) = mpc_problem(model)?;
    let mpc = Mpc::new(problem).map_err(|e| bad(e, model))?;
    // The state's reference: the road shift and the weighting filter, no gain of its own.
    let zero = DMatrix::zeros(3, d.lq.nx());
    let reference = sampled_feedback(&plant, &d, &zero, ts).map_err(|e| bad(e, model))?;
    // The look-ahead past the horizon, valued as the preview regulator's cost-to-go.
    let beyond =
        d.lq.preview(MAX_PREVIEW_SAMPLES)
            .map_err(|e| bad(e, model))?
            .cost_to_go;
    Predictive::new(mpc, reference, beyond, ts).map_err(|e| bad(e, model))
}
