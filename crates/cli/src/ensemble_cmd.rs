//! `kangaroo ensemble`: seeded random roads × modes × a parameter grid, in parallel, written to
//! `DIR/runs.csv`, `DIR/distribution.csv` and `DIR/distribution.json`, with the box plot of the
//! distributions in `DIR/distribution.svg` and `DIR/distribution.png`; or `--merge` of shard
//! directories into one study, plot included. Either prints one table of the chosen metrics
//! per mode over the roads, with the paired ratio to the first mode.

use crate::failure::Failure;
use crate::global::Global;
use clap::Args;
use kangaroo_study::{
    Bar, Plan, PlanArgs, RUNS_CSV, blocks_of_runs, is_text_metric, merge, metric_columns,
    ratio_note, resume_study, run_metrics, run_study, select_metrics, summary_text,
};
use std::path::{Path, PathBuf};

/// `kangaroo ensemble`.
#[derive(Debug, Args)]
pub struct EnsembleArgs {
    /// Random road; the seed is replaced by --seed-start … --seed-start + --count − 1.
    #[arg(long, default_value = "iso8608:class=D")]
    pub road: String,
    /// Number of roads N.
    #[arg(long, allow_negative_numbers = true, default_value_t = 100)]
    pub count: u64,
    /// Seed of the first road.
    #[arg(long, allow_negative_numbers = true, default_value_t = 1)]
    pub seed_start: u64,
    /// Comma-separated controller modes.
    #[arg(long, default_value = "passive,fuzzy,pid")]
    pub modes: String,
    /// A parameter axis, `dotted.key=v1,v2,...` (repeatable; every combination is run).
    #[arg(long, value_name = "KEY=V1,V2,...")]
    pub grid: Vec<String>,
    /// Vehicle speed [km/h].
    #[arg(long, allow_negative_numbers = true, default_value_t = 60.0, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// Simulated time of each run [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 10.0, value_parser = crate::flags::seconds)]
    pub duration: f64,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
    /// Run only the runs with index % n == i, for a job array (`i/n`).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Merge these shard directories into --out instead of running.
    #[arg(long, num_args = 1.., value_name = "DIR")]
    pub merge: Vec<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Keep the complete runs an interrupted study with the same flags and model left in
    /// --out, and run only the rest.
    #[arg(long, conflicts_with = "merge")]
    pub resume: bool,
    /// Run grid points whose start is not a stable equilibrium (see `kangaroo modes --all`).
    #[arg(long)]
    pub allow_unstable: bool,
    /// Comma-separated metrics of the console table (names as in summary.json `metrics`);
    /// by default a_w, VDV, dynamic tyre load, suspension deflection and air use.
    #[arg(long, value_delimiter = ',', conflicts_with = "all")]
    pub metric: Vec<String>,
    /// Print every metric in the console table.
    #[arg(long)]
    pub all: bool,
    /// Output directory (created if missing).
    #[arg(long, default_value = "ensemble")]
    pub out: PathBuf,
}

/// Runs `kangaroo ensemble`.
pub fn run(g: &Global, a: &EnsembleArgs) -> Result<(), Failure> {
    if !a.merge.is_empty() {
        crate::out_path::out_dir("--out", &a.out)?;
        let m = merge(&a.merge, &a.out)?;
        write_provenance(&a.out, &crate::global::resolve(g)?)?;
        write_plot(&a.out)?;
        let known = run_metrics(&a.out.join(RUNS_CSV))?;
        let metrics = table_metrics(a, &known)?;
        println!(
            "merged {} shards, {} runs, into {}\n",
            a.merge.len(),
            m.runs,
            m.dir.display()
        );
        return print_table(&a.out, &metrics);
    }
    let file = crate::global::model_file(g)?;
    let args = PlanArgs {
        road: a.road.clone(),
        count: a.count,
        seed_start: a.seed_start,
        modes: a.modes.clone(),
        grid: a.grid.clone(),
        speed_kmh: a.speed,
        duration: a.duration,
        shard: a.shard.clone(),
    };
    let plan = Plan::new(
        &args,
        file.as_ref().map(|(n, t)| (n.as_str(), t.as_str())),
        &g.sets,
    )?;
    let model = crate::global::resolve(g)?;
    plan.require_stable_starts(a.allow_unstable)?;
    if let Some(w) = plan.points.first().and_then(|p| {
        kangaroo_study::uneven_start_warning(&p.model, &plan.scenario(plan.seed_start))
    }) {
        eprintln!("warning: {w}");
    }
    let known: Vec<String> = metric_columns(&plan)
        .into_iter()
        .filter(|c| !is_text_metric(c))
        .collect();
    let metrics = table_metrics(a, &known)?;
    crate::out_path::out_dir("--out", &a.out)?;
    let bar = Bar::new(plan.shard_runs(), !a.quiet);
    let study = if a.resume { resume_study } else { run_study };
    let done = study(&plan, &a.out, a.threads.count, &bar)?;
    write_provenance(&a.out, &model)?;
    write_plot(&a.out)?;
    if let Some(note) = &done.failures {
        eprintln!("warning: {note}");
    }
    let resumed = if done.resumed > 0 {
        format!("{} kept from the interrupted study, ", done.resumed)
    } else {
        String::new()
    };
    println!(
        "{} runs ({resumed}{} failed) in {:.2} s, {:.1} runs/s, {} right-hand sides; wrote {}",
        done.runs,
        done.failed,
        done.wall_time_s,
        (done.runs - done.resumed) as f64 / done.wall_time_s.max(1e-9),
        done.rhs_evaluations,
        done.dir.display()
    );
    println!();
    print_table(&a.out, &metrics)
}

/// The metrics of the console table: every one with `--all`, else `--metric`'s or the
/// compact set, checked against `known`.
fn table_metrics(a: &EnsembleArgs, known: &[String]) -> Result<Vec<String>, Failure> {
    if a.all {
        return Ok(known.to_vec());
    }
    Ok(select_metrics("--metric", &a.metric, known)?)
}

/// Prints the table of `metrics` over the runs of the study in `dir`.
fn print_table(dir: &Path, metrics: &[String]) -> Result<(), Failure> {
    let blocks = blocks_of_runs(&dir.join(RUNS_CSV), metrics)?;
    print!("{}", summary_text(&blocks, &ratio_note("mode")));
    Ok(())
}

/// `DIR/distribution.svg` and `DIR/distribution.png`: the box plot of the study's runs in `dir`,
/// drawn by the report layer from `runs.csv` once the study's files are written.
fn write_plot(dir: &Path) -> Result<(), Failure> {
    kangaroo_report::write_distribution(dir)?;
    Ok(())
}

/// `DIR/provenance.json`: who made the study's files, when, with what (kept apart from
/// `plan.json`, which a resumed study must match byte for byte).
fn write_provenance(dir: &std::path::Path, model: &kangaroo_sim::Model) -> Result<(), Failure> {
    let p = crate::provenance::provenance(model);
    kangaroo_sim::write_atomic(&dir.join("provenance.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &p)?;
        writeln!(w)
    })
    .map_err(|e| {
        Failure::Run(anyhow::anyhow!(
            "writing {}: {e}",
            dir.join("provenance.json").display()
        ))
    })
}
