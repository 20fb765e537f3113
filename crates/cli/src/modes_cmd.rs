//! `kangaroo modes`: linearised modes at equilibrium, per variant.

use crate::failure::Failure;
use crate::global::{Global, resolve};
use clap::Args;
use kangaroo_mechanics::{Modes, Variant, VibrationMode, modes};
use kangaroo_sim::build_leg;

/// `kangaroo modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Every variant of how the leg is held, not only the model's.
    #[arg(long)]
    pub all: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also the modes of the leg with its muscles fitted and held at their bias pressure (the
    /// plant of mode `bias` and of every active mode, pressure lag included), beside the
    /// passive leg's.
    #[arg(long)]
    pub muscles: bool,
}

/// Runs `kangaroo modes`.
pub fn run(g: &Global, a: &ModesArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if model.vehicle.is_some() {
        return vehicle_modes(&model, a);
    }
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
        let held = if a.muscles {
            Some(muscle_modes(&m)?)
        } else {
            None
        };
        out.push((v, eq, modes, held));
    }
    if a.json {
        let items: Vec<_> =
            out.iter()
                .map(|(v, eq, m, held)| {
                    let mut item = serde_json::json!({
                        "variant": v, "label": v.label(), "default": *v == Variant::default(),
                        "equilibrium": eq, "modes": m,
                    });
                    if let Some(held) = held {
                        item["muscle_modes"] = serde_json::json!(held
                        .iter()
                        .map(|m| serde_json::json!({
                            "frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio,
                        }))
                        .collect::<Vec<_>>());
                    }
                    item
                })
                .collect();
        println!("{}", serde_json::to_string_pretty(&items)?);
        return Ok(());
    }
    println!("{LEGEND}\n");
    for (v, eq, m, held) in &out {
        print_table(
            v,
            eq.residual
                .iter()
                .map(|r| r.1)
                .fold(0.0, |a: f64, r| a.max(r.abs())),
            m,
        );
        if let Some(held) = held {
            println!(
                "  with the muscles fitted and held at their bias pressure (the plant of mode `bias`, pressure lag included):"
            );
            println!("  {:>10} {:>8}  kind", "f [Hz]", "zeta");
            for mode in held {
                let (f, z, what) = kind(mode);
                println!("  {f:>10} {z:>8}  {what}");
            }
            println!();
        }
    }
    Ok(())
}

/// The modes of the leg linearised with its muscles held at their bias pressure
/// ([`kangaroo_sim::LinearPlant`]): one per eigenvalue λ of its state matrix (one
/// of each complex pair), read as the passive leg's are, `|λ|/2π` and `−Re λ/|λ|` (±1 for a
/// real root); real roots first, then by frequency. No mode shapes: the states mix positions,
/// rates and pressures.
fn muscle_modes(model: &kangaroo_sim::Model) -> Result<Vec<VibrationMode>, Failure> {
    let plant = kangaroo_sim::LinearPlant::of_model(model, true)?;
    let eigenvalues = kangaroo_control::eigenvalues(&plant.a).ok_or_else(|| {
        Failure::Run(anyhow::anyhow!(
            "the eigenvalues of the leg linearised with its muscles were not found"
        ))
    })?;
    let scale = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let mut out: Vec<VibrationMode> = eigenvalues
        .iter()
        // One of each complex pair; a real root (Im within rounding of zero) once.
        .filter(|l| l.im >= -1e-12 * scale)
        .map(|l| {
            let real = l.im.abs() <= 1e-12 * scale;
            let norm = l.norm();
            VibrationMode {
                frequency_hz: norm / std::f64::consts::TAU,
                damping_ratio: if real { -l.re.signum() } else { -l.re / norm },
                undamped_hz: f64::NAN,
                shape: Vec::new(),
            }
        })
        .collect();
    out.sort_by(order);
    Ok(out)
}

/// The order of the tables: real roots first, then by frequency.
fn order(a: &VibrationMode, b: &VibrationMode) -> std::cmp::Ordering {
    let real = |m: &VibrationMode| (m.damping_ratio.abs() - 1.0).abs() < 1e-12;
    real(b)
        .cmp(&real(a))
        .then(a.frequency_hz.total_cmp(&b.frequency_hz))
}

/// How a mode reads: `(f [Hz] or "-", zeta or "-", what it is)`.
fn kind(mode: &VibrationMode) -> (String, String, String) {
    let (f, z) = (mode.frequency_hz, mode.damping_ratio);
    if (z.abs() - 1.0).abs() < 1e-12 {
        // A real root λ: |λ| = 2π f is its rate, the sign of −ζ its direction.
        let rate = 2.0 * std::f64::consts::PI * f;
        let what = if z > 0.0 {
            format!("real root, decays at {rate:.3} 1/s")
        } else {
            format!("real root, GROWS at {rate:.3} 1/s (unstable)")
        };
        ("-".into(), "-".into(), what)
    } else if z < 0.0 {
        (
            format!("{f:.4}"),
            format!("{z:.4}"),
            "growing oscillation (unstable)".into(),
        )
    } else {
        (format!("{f:.4}"), format!("{z:.4}"), "oscillation".into())
    }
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
        if residual < kangaroo_sim::RESIDUAL_TOLERANCE {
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
    println!(
        "  stiffness eigenvalues [N/m, N·m/rad, mixed over coordinates; < 0 folds]: {}",
        fmt(&m.stiffness_eigenvalues)
    );
    println!(
        "  {:>10} {:>8} {:>12}  {:<42} shape over ({})",
        "f [Hz]",
        "zeta",
        "f_undamped",
        "kind",
        m.coords.join(", ")
    );
    let mut modes: Vec<&VibrationMode> = m.modes.iter().collect();
    modes.sort_by(|a, b| order(a, b));
    for mode in modes {
        let shape = mode
            .shape
            .iter()
            .map(|x| format!("{x:+.3}"))
            .collect::<Vec<_>>()
            .join(" ");
        let (f, z, what) = kind(mode);
        let undamped = if mode.undamped_hz.is_nan() {
            "folds".to_string()
        } else {
            format!("{:.4}", mode.undamped_hz)
        };
        println!("  {f:>10} {z:>8} {undamped:>12}  {what:<42} {shape}");
    }
    println!();
}

/// What the columns mean, printed once above the tables.
const LEGEND: &str = "f: damped natural frequency; zeta: damping ratio (< 0: a growing oscillation); \
f_undamped: frequency of the matching undamped mode (\"folds\": its stiffness is negative); \
a real root is a motion that does not oscillate, given by its rate. Real roots first, then by frequency.";

/// `kangaroo modes` of a half car: each mode named, the verdict, what would hold a folding
/// freedom, and Olley's ride figures; with `--all`, for every kangaroo corner variant.
fn vehicle_modes(model: &kangaroo_sim::Model, a: &ModesArgs) -> Result<(), Failure> {
    use kangaroo_experiments::{CORNER_VARIANTS, variant_label, verdict, with_corner_variant};
    if a.muscles {
        return Err(Failure::Input(anyhow::anyhow!(
            "--muscles: the half car's modes are the passive legs' only; leave out --muscles"
        )));
    }
    let params = model
        .vehicle
        .as_ref()
        .ok_or_else(|| Failure::Run(anyhow::anyhow!("no vehicle")))?
        .params(&model.leg)?;
    kangaroo_sim::build_vehicle(model)?;
    let cases: Vec<(String, kangaroo_mechanics::HalfCarParams)> = if a.all {
        CORNER_VARIANTS
            .iter()
            .map(|&v| (variant_label(v), with_corner_variant(&params, v)))
            .collect()
    } else {
        vec![(kangaroo_experiments::corners_label(&params), params)]
    };
    let verdicts = cases
        .into_iter()
        .map(|(label, p)| verdict(&p, label))
        .collect::<Result<Vec<_>, _>>()?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&verdicts)?);
        return Ok(());
    }
    println!(
        "half car: {} kg body, pitch inertia {} kg·m², wheelbase {} m, CG {} m behind the front axle and {} m above the wheel centres\n",
        params.body_mass,
        params.pitch_inertia,
        params.wheelbase,
        params.cg_to_front,
        params.cg_height
    );
    println!(
        "f: natural frequency |λ|/2π of the damped mode, f0: frequency with the damping left out (NaN: the mode folds, K φ = ω² M φ with ω² < 0), zeta: damping ratio (−1: a real root that grows); kind: what moves furthest\n"
    );
    for v in &verdicts {
        println!(
            "{}: {}",
            v.label,
            if v.stable {
                "stable: the legs hold the pitching body"
            } else {
                "UNSTABLE: the legs fold under the body"
            }
        );
        println!("  {:>10} {:>10} {:>8}  kind", "f [Hz]", "f0 [Hz]", "zeta");
        for m in &v.modes {
            println!(
                "  {:>10.3} {:>10.3} {:>8.3}  {}{}",
                m.frequency_hz,
                m.undamped_hz,
                m.damping_ratio,
                m.kind,
                if m.undamped_hz.is_nan() {
                    " (folds)"
                } else {
                    ""
                }
            );
        }
        for (c, k, unit) in &v.needed {
            println!(
                "  to hold {c}: a stiffness of at least {k:.0} {unit} there, or a guide (wheel=vertical,metatarsal=fixed)"
            );
        }
        if v.stable {
            let figures: Vec<String> = v
                .ride
                .olley()
                .iter()
                .map(|(label, x)| format!("{label} {x:.3}"))
                .collect();
            println!("  ride: {}", figures.join(", "));
        }
        println!();
    }
    Ok(())
}
