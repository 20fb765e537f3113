//! `kangaroo tune`: the values of any model keys (controller gains, line stiffness and
//! damping, …) that minimise a metric over training roads under constraints, checked on
//! held-out roads; writes `DIR/tune.json` and `DIR/tuned.toml` (a model file for `--model`).

use crate::failure::Failure;
use crate::global::Global;
use anyhow::anyhow;
use clap::Args;
use kangaroo_sim::Model;
use kangaroo_study::{
    Bar, Constraint, Evaluation, TuneArgs, TunePlan, TuneRow, TuneSpec, Tuned, check_failures,
    pareto, tune,
};
use std::path::{Path, PathBuf};

/// `kangaroo tune`.
#[derive(Debug, Args)]
pub struct TuneCmdArgs {
    /// Controller mode tuned (any mode, e.g. skyhook, pid, fuzzy, passive for a design).
    #[arg(long)]
    pub mode: String,
    /// A parameter, `dotted.key=LO..HI`, `=LO..HI:log` or `=a,b,c` (repeatable).
    #[arg(long, value_name = "KEY=RANGE", required = true)]
    pub param: Vec<String>,
    /// The metric minimised (mean over the training seeds), as in summary.json `metrics`.
    #[arg(long, default_value = "body_acc_wk_rms_mps2")]
    pub objective: String,
    /// `METRIC<=BOUND` or `METRIC>=BOUND`, BOUND a number, `passive` or `F*passive` (the
    /// passive leg on the same seeds); repeatable.
    #[arg(long, value_name = "METRIC<=BOUND")]
    pub constraint: Vec<String>,
    /// Trace the trade-off front: `METRIC<=B1,B2,...`, one tuning per bound of this constraint
    /// (each from the previous one's best), written as DIR/pareto.csv, DIR/pareto.svg/.png
    /// and each tuning in DIR/bound-K/.
    #[arg(long, value_name = "METRIC<=B1,B2,...")]
    pub pareto: Option<String>,
    /// Random road; its seed is replaced by each training and validation seed.
    #[arg(long, default_value = "iso8608:class=C,band=paper")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, allow_negative_numbers = true, default_value_t = 60.0, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// Simulated time of each run [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 10.0, value_parser = crate::flags::seconds)]
    pub duration: f64,
    /// Training seeds, `A..B` (inclusive) or `a,b,c`.
    #[arg(long, default_value = "1..4")]
    pub train_seeds: String,
    /// Held-out validation seeds, none of them a training seed.
    #[arg(long, default_value = "5..10")]
    pub validate_seeds: String,
    /// Most points evaluated (each on every training seed).
    #[arg(long, allow_negative_numbers = true, default_value_t = 60)]
    pub max_evals: i64,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
    /// Run points whose start is not a stable equilibrium.
    #[arg(long)]
    pub allow_unstable: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Output directory (created if missing).
    #[arg(long, default_value = "tune")]
    pub out: PathBuf,
}

/// Runs `kangaroo tune`.
pub fn run(g: &Global, a: &TuneCmdArgs) -> Result<(), Failure> {
    let file = crate::global::model_file(g)?;
    let file = file.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
    // The model's errors and the notes on its `--set` values first, as every command has them.
    let base = crate::global::resolve(g)?;
    let args = TuneArgs {
        mode: a.mode.clone(),
        params: a.param.clone(),
        objective: a.objective.clone(),
        constraints: a.constraint.clone(),
        pareto: a.pareto.clone(),
        road: a.road.clone(),
        speed_kmh: a.speed,
        duration: a.duration,
        train_seeds: a.train_seeds.clone(),
        validate_seeds: a.validate_seeds.clone(),
        max_evals: a.max_evals,
        allow_unstable: a.allow_unstable,
    };
    let TunePlan { spec, sweep, runs } =
        TunePlan::new(&args, file, &g.sets, &mut |note| eprintln!("{note}"))?;
    let train = &spec.train;
    if let Some(w) = train
        .first()
        .and_then(|s| kangaroo_study::uneven_start_warning(&base, s))
    {
        eprintln!("warning: {w}");
    }
    crate::out_path::out_dir("--out", &a.out)?;
    let _lock = kangaroo_sim::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow::anyhow!("--out: {e}")))?;
    let bar = Bar::new(runs, !a.quiet);
    if let Some(sweep) = &sweep {
        return front(a, g, &spec, sweep, &bar);
    }
    let started = std::time::Instant::now();
    use kangaroo_study::Progress;
    let tuned = tune(&spec, a.threads.count, &bar)?;
    bar.finish();
    // A tuning none of whose points ran is a failed study (exit 1), and writes no tuned model.
    let failed: Vec<&Evaluation> = tuned
        .evaluations
        .iter()
        .filter(|e| e.failed.is_some())
        .collect();
    let first = failed.first().map(|e| {
        format!(
            "{}: {}",
            e.sets.join(" "),
            e.failed.as_deref().unwrap_or("")
        )
    });
    if let Some(note) = check_failures(
        "point",
        failed.len() as u64,
        tuned.evaluations.len() as u64,
        first,
    )? {
        eprintln!("warning: {note}");
    }
    let wall = started.elapsed().as_secs_f64();
    let best = tuned.best();
    let tuned_model = spec.space.model(file, &g.sets, &best.u)?;
    write(&a.out, &tuned, &tuned_model)?;
    let runs = tuned.evaluations.len() * train.len();
    println!(
        "{} points × {} training seeds in {wall:.1} s ({:.2} points/s, {:.1} runs/s); stopped: {}",
        tuned.evaluations.len(),
        train.len(),
        tuned.evaluations.len() as f64 / wall,
        runs as f64 / wall,
        tuned.stopped
    );
    println!(
        "best: {}{}\n",
        best.sets.join(" "),
        if best.feasible {
            ""
        } else {
            "  (NO evaluated point meets every constraint)"
        }
    );
    println!("training seeds {}:", a.train_seeds);
    print!("{}", text_table(&tuned.training));
    println!("validation seeds {}:", a.validate_seeds);
    print!("{}", text_table(&tuned.validation));
    println!(
        "wrote {} and {}",
        a.out.join("tune.json").display(),
        a.out.join("tuned.toml").display()
    );
    Ok(())
}

/// `--pareto`: one tuning per bound, each written to `DIR/bound-K/`, and the front.
fn front(
    a: &TuneCmdArgs,
    g: &Global,
    spec: &TuneSpec,
    sweep: &[Constraint],
    bar: &Bar,
) -> Result<(), Failure> {
    use kangaroo_study::Progress;
    let started = std::time::Instant::now();
    let (file, train) = (spec.model_file, &spec.train);
    let front = pareto(spec, sweep, a.threads.count, bar)?;
    bar.finish();
    let wall = started.elapsed().as_secs_f64();
    for (k, p) in front.iter().enumerate() {
        let dir = a.out.join(format!("bound-{}", k + 1));
        crate::out_path::out_dir("--out", &dir)?;
        let model = spec.space.model(file, &g.sets, &p.tuned.best().u)?;
        write(&dir, &p.tuned, &model)?;
        println!(
            "{} (bound-{}): {}{}",
            p.constraint.text,
            k + 1,
            p.tuned.best().sets.join(" "),
            if p.tuned.best().feasible {
                ""
            } else {
                "  (NO evaluated point meets every constraint)"
            }
        );
    }
    let evaluations: usize = front.iter().map(|p| p.tuned.evaluations.len()).sum();
    println!(
        "{} tunings, {evaluations} points × {} training seeds in {wall:.1} s\n",
        front.len(),
        train.len()
    );
    println!("validation seeds {}:", a.validate_seeds);
    let rows: Vec<TuneRow> = std::iter::once(front[0].tuned.validation[0].clone())
        .chain(front.iter().map(|p| TuneRow {
            system: p.constraint.text.clone(),
            ..p.tuned.validation[2].clone()
        }))
        .collect();
    print!("{}", text_table(&rows));
    let files = kangaroo_report::ParetoFront { points: &front }.write(&a.out)?;
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    println!(
        "wrote {} and bound-*/ (tune.json, tuned.toml)",
        names.join(", ")
    );
    Ok(())
}

/// The rows as text: each metric's mean and its ratio to the passive row.
fn text_table(rows: &[TuneRow]) -> String {
    let w = rows
        .iter()
        .map(|r| r.system.len())
        .max()
        .unwrap_or(0)
        .max(8);
    let mut s = format!("{:<w$} {:<11}", "system", "mode");
    for (n, _) in &rows[0].metrics {
        s.push_str(&format!(" {n:>30}"));
    }
    s.push_str("  constraints\n");
    for r in rows {
        s.push_str(&format!("{:<w$} {:<11}", r.system, r.mode));
        for (i, (_, v)) in r.metrics.iter().enumerate() {
            let p = rows[0].metrics[i].1;
            let cell = match (v, p) {
                (Some(v), Some(p)) if p != 0.0 => {
                    format!("{v:.4} ({:+.1} %)", 100.0 * (v / p - 1.0))
                }
                (Some(v), _) => format!("{v:.4}"),
                (None, _) => "failed".into(),
            };
            s.push_str(&format!(" {cell:>30}"));
        }
        s.push_str(match (r.system.as_str(), r.feasible) {
            ("passive", _) => "  (reference)\n",
            (_, true) => "  met\n",
            (_, false) => "  NOT met\n",
        });
    }
    s
}

/// `DIR/tune.json` and `DIR/tuned.toml`, each written atomically.
fn write(dir: &Path, tuned: &Tuned, model: &Model) -> Result<(), Failure> {
    let fail = |p: &Path, e: std::io::Error| Failure::Run(anyhow!("writing {}: {e}", p.display()));
    let json = dir.join("tune.json");
    let mut value = serde_json::to_value(tuned).map_err(|e| Failure::Run(e.into()))?;
    value["provenance"] = serde_json::to_value(crate::provenance::provenance(model))
        .map_err(|e| Failure::Run(e.into()))?;
    kangaroo_sim::write_atomic(&json, |w| {
        serde_json::to_writer_pretty(&mut *w, &value)?;
        writeln!(w)
    })
    .map_err(|e| fail(&json, e))?;
    let toml = dir.join("tuned.toml");
    let command: Vec<String> = std::env::args().collect();
    kangaroo_sim::write_atomic(&toml, |w| {
        writeln!(w, "# Written by `{}`.", command.join(" "))?;
        writeln!(w, "# Tuned keys: {}", tuned.best().sets.join(" "))?;
        write!(w, "{}", model.to_toml())
    })
    .map_err(|e| fail(&toml, e))
}
