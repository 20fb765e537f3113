//! `kangaroo simulate`: one run, written to `DIR/trajectory.csv` and `DIR/summary.json`.

use crate::Failure;
use crate::args::{Global, SimulateArgs};
use crate::model_cmd::resolve;
use anyhow::{Context, anyhow};
use kangaroo_road::RoadSpec;
use kangaroo_sim::output::write_atomic;
use kangaroo_sim::summary::Summary;
use kangaroo_sim::{Mode, RunError, Scenario};
use std::time::Instant;

/// Runs `kangaroo simulate`.
pub fn run(g: &Global, a: &SimulateArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if a.road == "help" {
        println!("{}", kangaroo_road::grammar_help());
        return Ok(());
    }
    let road = RoadSpec::parse(&a.road).map_err(|e| anyhow!("--road `{}`: {e}", a.road))?;
    let scenario = Scenario {
        road,
        speed_kmh: a.speed,
        duration: a.duration,
        record_every: a.record_every,
    };
    scenario.validate(model.control.sample_period)?;
    let mode = Mode::parse(&a.mode)?;
    let mut controller = mode.controller(&model)?;
    let start = Instant::now();
    let out = kangaroo_sim::run(&model, &scenario, controller.as_mut()).map_err(|e| match e {
        RunError::Model(m) => Failure::Input(m.into()),
        other => Failure::Run(other.into()),
    })?;
    let wall = start.elapsed().as_secs_f64();
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("creating output directory {}", a.out.display()))?;
    let summary = Summary::new(mode.name(), &model, &scenario, &out, wall);
    write_atomic(&a.out.join("trajectory.csv"), |w| {
        out.trajectory.write_csv(w)
    })
    .with_context(|| format!("writing {}", a.out.join("trajectory.csv").display()))
    .map_err(Failure::Run)?;
    write_atomic(&a.out.join("summary.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &summary)?;
        writeln!(w)
    })
    .with_context(|| format!("writing {}", a.out.join("summary.json").display()))
    .map_err(Failure::Run)?;
    if a.plot {
        let channels = kangaroo_sim::trajectory::COLUMNS
            .iter()
            .filter_map(|&n| Some((n.to_string(), out.trajectory.channel(n)?)))
            .collect();
        kangaroo_report::run_plot::write_run_plot(&a.out, &channels)
            .map_err(|e| Failure::Run(e.into()))?;
    }
    let body = summary
        .channels
        .get("body_acc_mps2")
        .and_then(|v| v["rms"].as_f64())
        .unwrap_or(f64::NAN);
    println!(
        "simulated {} s of `{}` at {} km/h in {:.3} s ({} steps, {} right-hand sides); body acceleration RMS {:.4} m/s²; wrote {}",
        scenario.duration,
        scenario.road,
        scenario.speed_kmh,
        wall,
        out.stats.steps,
        out.stats.rhs_evaluations,
        body,
        a.out.display()
    );
    let m = |name: &str| out.metrics.get(name).unwrap_or(f64::NAN);
    println!(
        "  ride (ISO 2631-1): a_w {:.4} m/s² (Wk), MTVV {:.4} m/s², VDV {:.4} m/s^1.75, crest {:.2}: {}",
        m("body_acc_wk_rms_mps2"),
        m("body_acc_mtvv_mps2"),
        m("body_acc_vdv_mps175"),
        m("body_acc_crest_factor"),
        out.metrics.comfort_band
    );
    println!(
        "  road holding: dynamic tyre load RMS {:.1} N ({:.1} % of static), min tyre load {:.0} N, off the ground {:.3} s",
        m("dynamic_tyre_load_rms_n"),
        100.0 * m("dynamic_tyre_load_ratio"),
        m("tyre_load_min_n"),
        m("lift_off_s")
    );
    println!(
        "  working space: deflection RMS {:.2} mm, peak-to-peak {:.2} mm; dampers {:.1} W{}",
        1e3 * m("suspension_deflection_rms_m"),
        1e3 * m("suspension_deflection_p2p_m"),
        m("damper_power_w"),
        if controller.is_active() {
            format!(
                ", muscles {:.1} W, air {:.3} l/s (free air)",
                m("muscle_power_w"),
                m("air_free_lps")
            )
        } else {
            String::new()
        }
    );
    for p in out.events.pams.iter().filter(|_| controller.is_active()) {
        println!(
            "  PAM {:<5} saturated {:.3} s ({:.1} %), max pressure {:.2} bar, max tension {:.0} N",
            p.name,
            p.saturated_time_s,
            100.0 * p.saturated_fraction,
            p.max_pressure_bar,
            p.max_force_n
        );
    }
    Ok(())
}
