//! `kangaroo model`: print the resolved model.

use crate::Failure;
use crate::args::{Format, Global, ModelArgs};
use anyhow::Context;
use kangaroo_sim::Model;
use kangaroo_sim::run::build_leg;

/// The model file named by `--model`, as `(name, text)`, if any.
pub fn model_file(g: &Global) -> Result<Option<(String, String)>, Failure> {
    let Some(p) = &g.model else { return Ok(None) };
    let text = std::fs::read_to_string(p)
        .with_context(|| format!("reading model file {}", p.display()))?;
    Ok(Some((p.display().to_string(), text)))
}

/// Resolves the model from the global options.
pub fn resolve(g: &Global) -> Result<Model, Failure> {
    let file = model_file(g)?;
    Ok(Model::resolve(
        file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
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
