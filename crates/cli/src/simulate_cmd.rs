//! `kangaroo simulate`: one run, written to `DIR/trajectory.csv` and `DIR/summary.json`.

use crate::Failure;
use crate::args::{Global, SimulateArgs};
use crate::model_cmd::resolve;
use anyhow::{Context, anyhow};
use kangaroo_road::RoadSpec;
use kangaroo_sim::output::write_atomic;
use kangaroo_sim::summary::Summary;
use kangaroo_sim::{Mode, RunError, RunOutput, Scenario, StartCheck};
use std::time::Instant;

/// Runs `kangaroo simulate`.
pub fn run(g: &Global, a: &SimulateArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if a.road == "help" {
        println!("{}", kangaroo_road::grammar_help());
        return Ok(());
    }
    let mut road = RoadSpec::parse(&a.road).map_err(|e| anyhow!("--road `{}`: {e}", a.road))?;
    if let Some(seed) = a.seed
        && !road.set_seed(seed)
    {
        return Err(Failure::Input(anyhow!(
            "--seed {seed}: the road `{}` is not random and has no seed; drop --seed or use an iso8608 road",
            a.road
        )));
    }
    let scenario = Scenario {
        road,
        speed_kmh: a.speed,
        duration: a.duration,
        record_every: a.record_every,
    };
    scenario.validate(model.control.sample_period)?;
    let mode = Mode::parse(&a.mode)?;
    let start = StartCheck::of(&model)?;
    start.require(a.allow_unstable)?;
    crate::out_path::out_dir("--out", &a.out)?;
    let _lock = kangaroo_sim::output::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow!("--out: {e}")))?;
    let mut controller = mode.controller(&model)?;
    let clock = Instant::now();
    let out = kangaroo_sim::run(&model, &scenario, controller.as_mut()).map_err(|e| match e {
        RunError::Model(m) => Failure::Input(m.into()),
        other => Failure::Run(other.into()),
    })?;
    let wall = clock.elapsed().as_secs_f64();
    let provenance = crate::provenance(&model);
    let summary = Summary::new(
        mode.name(),
        &model,
        &scenario,
        &out,
        start,
        provenance,
        wall,
    );
    write_atomic(&a.out.join("trajectory.csv"), |w| {
        out.trajectory.write_csv(w)
    })
    .with_context(|| format!("writing {}", a.out.join("trajectory.csv").display()))
    .map_err(Failure::Run)?;
    let json = summary.to_json().map_err(|e| Failure::Run(e.into()))?;
    write_atomic(&a.out.join("summary.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &json)?;
        writeln!(w)
    })
    .with_context(|| format!("writing {}", a.out.join("summary.json").display()))
    .map_err(Failure::Run)?;
    print_summary(a, &scenario, &summary, &out, wall, controller.is_active());
    Ok(())
}

/// The console summary: what ran, the headline statistics and every event a reader should see.
fn print_summary(
    a: &SimulateArgs,
    scenario: &Scenario,
    summary: &Summary,
    out: &RunOutput,
    wall: f64,
    active: bool,
) {
    let stat = |ch: &str, s: &str| {
        summary
            .channels
            .get(ch)
            .and_then(|v| v[s].as_f64())
            .unwrap_or(f64::NAN)
    };
    let speed = if scenario.road.is_time_based() {
        "(a time-based road: the speed does not change it)".to_string()
    } else {
        format!("at {} km/h", scenario.speed_kmh)
    };
    println!(
        "simulated {} s of `{}` {speed} in {:.3} s ({} steps, {} right-hand sides); wrote {}",
        scenario.duration,
        a.road,
        wall,
        out.stats.steps,
        out.stats.rhs_evaluations,
        a.out.display()
    );
    println!(
        "  body acceleration RMS {:.4} m/s² (peak {:.3}); body displacement RMS {:.5} m; tyre force min {:.0} N",
        stat("body_acc_mps2", "rms"),
        stat("body_acc_mps2", "max")
            .abs()
            .max(stat("body_acc_mps2", "min").abs()),
        stat("body_z_m", "rms"),
        stat("tyre_force_n", "min"),
    );
    let ev = &out.events;
    let stops: Vec<String> = ev
        .bump_stops
        .iter()
        .filter(|s| s.contacts > 0)
        .map(|s| {
            format!(
                "{} {} contact(s), {:.3} s, deepest {:.2}°",
                s.name, s.contacts, s.time_s, s.max_penetration_deg
            )
        })
        .collect();
    if stops.is_empty() {
        println!("  bump stops: no contact");
    } else {
        println!("  bump stops: {}", stops.join("; "));
    }
    println!(
        "  tyre lift-offs: {} (in the air {:.3} s of {} s)",
        ev.lift_offs, ev.airborne_time_s, scenario.duration
    );
    for p in ev.pams.iter().filter(|_| active) {
        println!(
            "  PAM {:<5} saturated {:.3} s ({:.1} %), max pressure {:.2} bar, max tension {:.0} N",
            p.name,
            p.saturated_time_s,
            100.0 * p.saturated_fraction,
            p.max_pressure_bar,
            p.max_force_n
        );
    }
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
}
