//! The gains of the `preview-lqr` mode: the leg's linearisation with its muscles and the
//! `[preview_lqr]` weights (the `lqr` cost) sampled at the controller's period
//! ([`sampled_design`]), the regulator from the discrete Riccati solution and the preview gains
//! from its shift structure ([`kangaroo_control::SampledLq::preview`]).

use crate::error::ModelError;
use crate::linear::linearise::LinearPlant;
use crate::linear::lqr_design::{state_feedback, weighting_feedback};
use crate::linear::sampled_design::{SampledDesign, sampled_design};
use crate::model::model_file::Model;
use crate::model::preview_settings::MAX_PREVIEW_SAMPLES;
use kangaroo_control::{ControlError, PreviewGains, PreviewLqr, StateFeedback};
use nalgebra::DMatrix;

fn bad(e: ControlError, model: &Model) -> ModelError {
    ModelError::Invalid {
        key: "preview_lqr".into(),
        value: model.preview_lqr.to_string(),
        allowed: format!(
            "weights the Riccati equation can be solved with ({e}); keep them within a few decades of [lqr]'s"
        ),
    }
}

/// The sampled design plant of `preview-lqr` for `model`, and its leg's linearisation.
pub fn preview_design(model: &Model) -> Result<(LinearPlant, SampledDesign), ModelError> {
    let plant = LinearPlant::of_model(model, true)?;
    let s = model.preview_lqr.lqr(&model.lqr);
    let d = sampled_design(&plant, &s, model.control.sample_period).map_err(|e| bad(e, model))?;
    Ok((plant, d))
}

/// The state feedback of a sampled design's gain `k` (on the leg's states, then the weighting
/// filter's) as the controllers take it.
pub fn sampled_feedback(
    plant: &LinearPlant,
    d: &SampledDesign,
    k: &DMatrix<f64>,
    ts: f64,
) -> Result<StateFeedback, ControlError> {
    let f = state_feedback(plant, &k.columns(0, d.nx).into_owned())?;
    Ok(match &d.filter {
        Some(filter) => {
            let kw = k.columns(d.nx, k.ncols() - d.nx).into_owned();
            f.with_weighting(weighting_feedback(filter, &kw, ts)?)
        }
        None => f,
    })
}

/// The `preview-lqr` regulator and its preview gains for up to [`MAX_PREVIEW_SAMPLES`]
/// samples ahead.
pub fn preview_gains(
    model: &Model,
) -> Result<(LinearPlant, SampledDesign, PreviewGains), ModelError> {
    let (plant, d) = preview_design(model)?;
    let g =
        d.lq.preview(MAX_PREVIEW_SAMPLES)
            .map_err(|e| bad(e, model))?;
    Ok((plant, d, g))
}

/// The `preview-lqr` mode's controller: it uses as many preview gains as the look-ahead
/// sensor's reading reaches (none without `[preview]`: the sampled `lqr`).
pub fn preview_lqr_controller(model: &Model) -> Result<PreviewLqr, ModelError> {
    let ts = model.control.sample_period;
    let (plant, d, g) = preview_gains(model)?;
    let f = sampled_feedback(&plant, &d, &g.regulator.k, ts).map_err(|e| bad(e, model))?;
    let gains = g
        .preview
        .iter()
        .map(|k| std::array::from_fn(|i| k[i]))
        .collect();
    PreviewLqr::new(f, gains, ts).map_err(|e| bad(e, model))
}
