//! `kangaroo model`: print the resolved model.

use crate::Failure;
use crate::args::{Format, Global, ModelArgs};
use anyhow::Context;
use kangaroo_sim::Model;
use kangaroo_sim::run::build_leg;

/// Resolves the model from the global options.
pub fn resolve(g: &Global) -> Result<Model, Failure> {
    let text = match &g.model {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .with_context(|| format!("reading model file {}", p.display()))?,
        ),
        None => None,
    };
    let name = g
        .model
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    Ok(Model::resolve(
        text.as_deref().map(|t| (name.as_str(), t)),
        &g.sets,
    )?)
}

/// Runs `kangaroo model`.
pub fn run(g: &Global, a: &ModelArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    let mut value = serde_json::to_value(&model)?;
    if a.resolved {
        let (_, eq) = build_leg(&model)?;
        value["equilibrium"] = serde_json::to_value(&eq)?;
    }
    match a.format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&value)?),
        Format::Toml => {
            if !a.resolved && g.model.is_none() && g.sets.is_empty() {
                print!("{}", kangaroo_sim::model::PAPER_MODEL);
            } else {
                let v: toml::Value = serde_json::from_value(value)?;
                print!("{}", toml::to_string(&v)?);
            }
        }
    }
    Ok(())
}
