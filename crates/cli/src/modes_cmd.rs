//! `kangaroo modes`: linearised modes at equilibrium, per variant.

use crate::Failure;
use crate::args::{Global, ModesArgs};
use crate::model_cmd::resolve;
use kangaroo_mechanics::{Modes, Variant, modes};
use kangaroo_sim::run::build_leg;

/// Runs `kangaroo modes`.
pub fn run(g: &Global, a: &ModesArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    let variants = if a.all {
        Variant::all()
    } else {
        vec![model.variant]
    };
    let mut out = Vec::new();
    for v in variants {
        let m = kangaroo_sim::Model {
            variant: v,
            ..model.clone()
        };
        let (leg, eq) = build_leg(&m)?;
        let modes = modes(&leg.system)?;
        out.push((v, eq, modes));
    }
    if a.json {
        let items: Vec<_> = out
            .iter()
            .map(|(v, eq, m)| {
                serde_json::json!({
                    "variant": v, "label": v.label(), "default": *v == Variant::default(),
                    "equilibrium": eq, "modes": m,
                })
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&items)?);
        return Ok(());
    }
    for (v, eq, m) in &out {
        print_table(
            v,
            eq.residual
                .iter()
                .map(|r| r.1)
                .fold(0.0, |a: f64, r| a.max(r.abs())),
            m,
        );
    }
    Ok(())
}

fn print_table(v: &Variant, residual: f64, m: &Modes) {
    let tag = if *v == Variant::default() {
        " (default)"
    } else {
        ""
    };
    println!("{}{tag}", v.label());
    println!(
        "  static equilibrium: {} (largest residual {residual:.3e} N or N·m); linearised: {}",
        if residual < 1e-6 {
            "exact"
        } else {
            "none exact"
        },
        if m.stable { "STABLE" } else { "UNSTABLE" }
    );
    let fmt = |x: &[f64]| {
        x.iter()
            .map(|e| format!("{e:.4e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!("  stiffness eigenvalues: {}", fmt(&m.stiffness_eigenvalues));
    println!(
        "  {:>10} {:>10} {:>12}  shape over ({})",
        "f [Hz]",
        "zeta",
        "f_undamped",
        m.coords.join(", ")
    );
    for mode in &m.modes {
        let shape = mode
            .shape
            .iter()
            .map(|x| format!("{x:+.3}"))
            .collect::<Vec<_>>()
            .join(" ");
        println!(
            "  {:>10.4} {:>10.4} {:>12.4}  {shape}",
            mode.frequency_hz, mode.damping_ratio, mode.undamped_hz
        );
    }
    println!();
}
