//! `kangaroo sensitivity`: Morris screening or Sobol' indices of run metrics over model keys
//! and road keys; writes `DIR/samples.csv`, `DIR/indices.csv`, `DIR/indices.json` and a chart
//! (`DIR/morris.svg`/`.png` or `DIR/sobol.svg`/`.png`).

use crate::failure::Failure;
use crate::global::Global;
use clap::Args;
use kangaroo_study::{Bar, SensitivityArgs, SensitivityPlan, parse_seeds, run_sensitivity, spans};
use std::path::PathBuf;

/// `kangaroo sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityCmdArgs {
    /// A parameter: a model key `KEY=LO..HI`, `KEY=LO..HI:log` or `KEY=a,b,c`, or a key of the
    /// road spec as `road.KEY=...` (e.g. `road.band=iso,paper`) (repeatable).
    #[arg(long = "param", value_name = "KEY=RANGE", required = true)]
    pub params: Vec<String>,
    /// Comma-separated run metrics (names as in summary.json `metrics`), each the mean over
    /// the seeds.
    #[arg(long, value_delimiter = ',', required = true)]
    pub metric: Vec<String>,
    /// Road; a random road's seed is replaced by each of --seeds.
    #[arg(long, default_value = "iso8608:class=C")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, allow_negative_numbers = true, default_value_t = 60.0, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// Simulated time of each run [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 10.0, value_parser = crate::flags::seconds)]
    pub duration: f64,
    /// Road seeds every point runs: FIRST..LAST (inclusive) or a list.
    #[arg(long, default_value = "1..3")]
    pub seeds: String,
    /// Controller mode.
    #[arg(long, default_value = "passive")]
    pub mode: String,
    /// `morris` (screening: μ*, σ) or `sobol` (first-order and total indices).
    #[arg(long, default_value = "morris")]
    pub method: String,
    /// Morris trajectories r (points: r (k + 1)), or the Sobol' base sample N (points:
    /// N (k + 2); a power of two, 2 … 65536). A study of more than 10⁷ runs (points × seeds)
    /// is refused.
    #[arg(long, allow_negative_numbers = true, default_value_t = 10)]
    pub samples: usize,
    /// Morris grid levels p (even).
    #[arg(long, allow_negative_numbers = true, default_value_t = 4)]
    pub levels: usize,
    /// Seed of the design (Morris starting points, Sobol' scrambling).
    #[arg(long, allow_negative_numbers = true, default_value_t = 1)]
    pub design_seed: u64,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
    /// Keep the points an interrupted study with the same flags left in --out; run the rest.
    #[arg(long)]
    pub resume: bool,
    /// Run points whose start is not a stable equilibrium.
    #[arg(long)]
    pub allow_unstable: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Output directory (created if missing).
    #[arg(long, default_value = "sensitivity")]
    pub out: PathBuf,
}

/// Runs `kangaroo sensitivity`.
pub fn run(g: &Global, a: &SensitivityCmdArgs) -> Result<(), Failure> {
    let args = SensitivityArgs {
        params: a.params.clone(),
        metrics: a.metric.iter().map(|m| m.trim().to_string()).collect(),
        road: a.road.clone(),
        speed_kmh: a.speed,
        duration: a.duration,
        seeds: parse_seeds("--seeds", &a.seeds)?,
        mode: a.mode.clone(),
        method: a.method.clone(),
        samples: a.samples,
        levels: a.levels,
        design_seed: a.design_seed,
        allow_unstable: a.allow_unstable,
    };
    let plan = SensitivityPlan::new(&args, crate::global::model_file(g)?, &g.sets)?;
    if let Some(w) = plan.start_warning() {
        eprintln!("warning: {w}");
    }
    crate::out_path::out_dir("--out", &a.out)?;
    let points = plan.points().len();
    let bar = Bar::new((points * plan.seeds.len()) as u64, !a.quiet);
    let done = run_sensitivity(&plan, &a.out, a.threads.count, &bar, a.resume)?;
    let keys: Vec<String> = plan.space.params.iter().map(|p| p.key.clone()).collect();
    kangaroo_report::write_sensitivity(&a.out, &keys, &done.indices)?;
    let kept = if done.resumed > 0 {
        format!(", {} kept from the interrupted study", done.resumed)
    } else {
        String::new()
    };
    if let Some(note) = &done.failures {
        eprintln!("warning: {note}");
    }
    for s in spans(&plan, &done.results) {
        println!("{}: {} … {} over the points", s.metric, s.min, s.max);
    }
    println!();
    print!("{}", ranking(&keys, &done.indices));
    println!(
        "{points} points × {} seeds ({} failed{kept}) in {:.1} s; wrote {}",
        plan.seeds.len(),
        done.failed,
        done.wall_time_s,
        done.dir.display()
    );
    Ok(())
}

/// The answer on the console: per metric, the parameters from the most to the least
/// influential, by Morris μ* (with μ and σ) or Sobol' ST (with S1 and ST's 95 % interval).
fn ranking(keys: &[String], indices: &[(String, kangaroo_study::Indices)]) -> String {
    use kangaroo_study::{Indices, short_number as n};
    use std::fmt::Write;
    let width = keys
        .iter()
        .chain(indices.iter().map(|(m, _)| m))
        .map(|k| k.chars().count())
        .max()
        .unwrap_or(0);
    let mut out = String::new();
    for (metric, ix) in indices {
        let rows: Vec<(f64, [String; 3])> = match ix {
            Indices::Morris(m) => m
                .iter()
                .map(|i| (i.mu_star, [n(i.mu_star), n(i.mu), n(i.sigma)]))
                .collect(),
            Indices::Sobol(s) => s
                .params
                .iter()
                .map(|i| {
                    let ci = format!("{} … {}", n(i.st.lo), n(i.st.hi));
                    (i.st.value, [n(i.st.value), n(i.s1.value), ci])
                })
                .collect(),
        };
        let head = match ix {
            Indices::Morris(_) => ["mu*", "mu", "sigma"],
            Indices::Sobol(_) => ["ST", "S1", "ST 95 %"],
        };
        let mut order: Vec<usize> = (0..rows.len()).collect();
        // Most influential first; a parameter without an index (NaN) last.
        order.sort_by(|&a, &b| rows[b].0.total_cmp(&rows[a].0).then(a.cmp(&b)));
        order.sort_by_key(|&i| rows[i].0.is_nan());
        let _ = writeln!(
            out,
            "{metric:<width$}  {:>10} {:>10} {:>21}",
            head[0], head[1], head[2]
        );
        for i in order {
            let [a, b, c] = &rows[i].1;
            let _ = writeln!(out, "{:<width$}  {a:>10} {b:>10} {c:>21}", keys[i]);
        }
        out.push('\n');
    }
    out
}
