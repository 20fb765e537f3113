//! Prints the static balance and the modes of every variant of the kangaroo leg.
use kangaroo_mechanics::{LegParams, PreloadMethod, Variant, equilibrium_leg, modes};

fn main() {
    let p = LegParams::default();
    for v in Variant::all() {
        match equilibrium_leg(&p, v, PreloadMethod::JointBalance) {
            Ok((leg, b)) => {
                let m = modes(&leg.system);
                println!(
                    "{}: preloads {:?}\n  residual {:?}",
                    v.label(),
                    b.x,
                    b.residual
                );
                match m {
                    Ok(m) => println!(
                        "  K eig {:?}\n  stable {} freqs {:?}",
                        m.stiffness_eigenvalues,
                        m.stable,
                        m.modes
                            .iter()
                            .map(|x| (x.frequency_hz, x.damping_ratio))
                            .collect::<Vec<_>>()
                    ),
                    Err(e) => println!("  modes: {e}"),
                }
            }
            Err(e) => println!("{}: {e}", v.label()),
        }
    }
}
