//! `kangaroo road`: write a road profile as seen at a speed, or compare Table 6.

use crate::Failure;
use anyhow::{Context, anyhow};
use clap::Args;
use kangaroo_road::{IsoMethod, RoadSpec, Table6Options, table6_comparison};
use kangaroo_sim::output::write_atomic;
use std::path::PathBuf;

/// Most rows `kangaroo road` writes to one profile.
pub const MAX_PROFILE_ROWS: u64 = 10_000_000;

/// `kangaroo road`.
#[derive(Debug, Args)]
pub struct RoadArgs {
    /// Road, as `kind:key=value,...`; `--road help` lists the kinds and keys.
    #[arg(long, default_value = "iso8608:class=C")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, allow_negative_numbers = true, default_value_t = 60.0)]
    pub speed: f64,
    /// Length of the profile in time [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 20.0)]
    pub duration: f64,
    /// Sample interval [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 1e-3)]
    pub dt: f64,
    /// Seed of a random road (overrides the spec's `seed`).
    #[arg(long, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Output CSV file (`t_s, x_m, z_m, vz_mps, az_mps2`).
    #[arg(long, default_value = "road.csv")]
    pub out: PathBuf,
    /// Print the Table 6 road statistics beside the paper's instead of writing a profile.
    #[arg(long)]
    pub table6: bool,
}

/// Runs `kangaroo road`.
pub fn run(a: &RoadArgs) -> Result<(), Failure> {
    if a.road == "help" {
        println!("{}", kangaroo_road::grammar_help());
        return Ok(());
    }
    if a.table6 {
        return table6(a.seed.unwrap_or(1));
    }
    let mut spec = RoadSpec::parse(&a.road).map_err(|e| anyhow!("--road `{}`: {e}", a.road))?;
    if let Some(seed) = a.seed
        && !spec.set_seed(seed)
    {
        return Err(Failure::Input(anyhow!(
            "--seed {seed}: the road `{}` is not random and has no seed; drop --seed or use an iso8608 road",
            a.road
        )));
    }
    let bad = |flag: &str, v: f64, allowed: &str| {
        Failure::Input(anyhow!("{flag} = {v} is not allowed: expected {allowed}"))
    };
    if !(a.speed > 0.0 && a.speed <= 400.0) {
        return Err(bad("--speed", a.speed, "a speed in (0, 400] [km/h]"));
    }
    if !(a.duration > 0.0 && a.duration <= 1e5) {
        return Err(bad("--duration", a.duration, "a time in (0, 1e5] [s]"));
    }
    if !(a.dt > 0.0 && a.dt <= a.duration) {
        return Err(bad(
            "--dt",
            a.dt,
            "a positive interval no longer than --duration [s]",
        ));
    }
    let rows = (a.duration / a.dt).round() + 1.0;
    if rows > MAX_PROFILE_ROWS as f64 {
        return Err(bad(
            "--dt",
            a.dt,
            &format!(
                "an interval of at least {:.3e} s for --duration {} s: the profile may have at most {MAX_PROFILE_ROWS} rows (≈ 0.7 GB of CSV); this one would have {rows:.3e}",
                a.duration / (MAX_PROFILE_ROWS - 1) as f64,
                a.duration
            ),
        ));
    }
    crate::out_path::out_file("--out", &a.out)?;
    let v = a.speed / 3.6;
    let road = spec
        .build_for(v, a.duration)
        .map_err(|e| anyhow!("--road `{spec}`: {e}"))?;
    let n = (a.duration / a.dt).round() as usize;
    write_atomic(&a.out, |w| {
        writeln!(w, "t_s,x_m,z_m,vz_mps,az_mps2")?;
        for k in 0..=n {
            let t = k as f64 * a.dt;
            let s = road.sample(t);
            writeln!(w, "{t},{},{},{},{}", v * t, s.z, s.vz, s.az)?;
        }
        Ok(())
    })
    .with_context(|| format!("writing {}", a.out.display()))
    .map_err(Failure::Run)?;
    println!(
        "wrote {} samples of `{spec}` at {} km/h to {}",
        n + 1,
        a.speed,
        a.out.display()
    );
    Ok(())
}

fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or("*".into(), |v| format!("{v:.digits$}"))
}

/// Prints every Table 6 row: our statistics beside the paper's, for both random-road methods.
fn table6(seed: u64) -> Result<(), Failure> {
    for method in [IsoMethod::Harmonic, IsoMethod::Filtered] {
        let opts = Table6Options {
            method,
            seed,
            ..Table6Options::default()
        };
        let rows = table6_comparison(&opts).map_err(|e| Failure::Run(e.into()))?;
        println!(
            "ISO 8608 method: {} (seed {seed}; the paper's values are references, not inputs)",
            method.name()
        );
        println!(
            "{:<10} {:>5} | {:^29} | {:^29} | {:^29} | {:^29}",
            "road",
            "km/h",
            "paper: z min/max/RMS [m]",
            "ours: z min/max/RMS [m]",
            "paper: a min/max/RMS [m/s²]",
            "ours: a min/max/RMS [m/s²]"
        );
        for r in rows {
            let (p, o) = (&r.paper, &r.ours);
            println!(
                "{:<10} {:>5} | {:>9} {:>9} {:>9} | {:>9.4} {:>9.4} {:>9.4} | {:>9} {:>9} {:>9} | {:>9.2} {:>9.2} {:>9.2}",
                r.case.label,
                r.case.speed_kmh,
                cell(p.z[0], 4),
                cell(p.z[1], 4),
                cell(p.z[2], 4),
                o.z[0],
                o.z[1],
                o.z[2],
                cell(p.a[0], 2),
                cell(p.a[1], 2),
                cell(p.a[2], 2),
                o.a[0],
                o.a[1],
                o.a[2],
            );
        }
        println!();
    }
    Ok(())
}
