//! `kangaroo simulate`: one run, written to `DIR/trajectory.csv` and `DIR/summary.json`; of the
//! quarter leg in any mode, or of a half car, passive.

use crate::failure::Failure;
use crate::global::{Global, resolve};
use anyhow::{Context, anyhow};
use clap::Args;
use kangaroo_sim::Summary;
use kangaroo_sim::write_atomic;
use kangaroo_sim::{Mode, RunOutput, Scenario, StartCheck};
use std::path::PathBuf;
use std::time::Instant;

/// `kangaroo simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Road, as `kind:key=value,...` (e.g. `sine:amplitude=0.01,frequency=1.5`); `--road help` lists them.
    #[arg(long, default_value = "flat")]
    pub road: String,
    /// Vehicle speed [km/h] (used by roads defined over distance; time-based roads ignore it).
    #[arg(long, default_value_t = 36.0, allow_negative_numbers = true, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// Simulated time [s].
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true, value_parser = crate::flags::seconds)]
    pub duration: f64,
    /// Seed of a random road (overrides the spec's `seed`).
    #[arg(long, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Controller mode (any case); `--help` lists every mode.
    #[arg(long, default_value = "passive", long_help = mode_help())]
    pub mode: String,
    /// Record every n-th controller sample (the summary's channel statistics use the recorded
    /// rows, its metrics every sample).
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    pub record_every: usize,
    /// Run even when the start is not a stable equilibrium (the run is then marked so in
    /// summary.json and on the console).
    #[arg(long)]
    pub allow_unstable: bool,
    /// Output directory (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Also write DIR/plot.svg and DIR/plot.png (as `kangaroo plot DIR`).
    #[arg(long)]
    pub plot: bool,
    /// A half car's seat forward of the CG [m] (default 0.25).
    #[arg(long, allow_negative_numbers = true)]
    pub seat_x: Option<f64>,
    /// A half car's seat above the CG [m] (default 0.3).
    #[arg(long, allow_negative_numbers = true)]
    pub seat_z: Option<f64>,
}

/// The long help of `--mode`: every mode of the registry with what it is.
fn mode_help() -> String {
    format!(
        "Controller mode (any case), one of:\n{}\nA half car (--vehicle half-car) runs passive, lqr (one regulator on the whole half-car state), preview-lqr (that regulator with the rear wheel's road previewed from the front's), or {} at each kangaroo corner.",
        kangaroo_sim::Mode::help_list(),
        kangaroo_sim::CORNER_MODES.map(|m| m.name()).join(", ")
    )
}

/// Runs `kangaroo simulate`.
pub fn run(g: &Global, a: &SimulateArgs) -> Result<(), Failure> {
    let model = resolve(g)?;
    if a.road == "help" {
        println!("{}", kangaroo_road::grammar_help());
        return Ok(());
    }
    let road = crate::flags::road_with_seed(&a.road, a.seed)?;
    let scenario = Scenario {
        road,
        speed_kmh: a.speed,
        duration: a.duration,
        record_every: a.record_every,
    };
    scenario.validate(model.control.sample_period)?;
    if model.vehicle.is_some() {
        return simulate_vehicle(g, a, &model, &scenario);
    }
    if a.seat_x.is_some() || a.seat_z.is_some() {
        return Err(Failure::Input(anyhow!(
            "--seat-x/--seat-z: a seat is a half car's (--vehicle half-car); the quarter leg has none, so leave them out"
        )));
    }
    let mode = Mode::parse(&a.mode)?;
    let start = StartCheck::of(&model)?;
    start.require(a.allow_unstable)?;
    let mut controller = mode.controller(&model)?;
    if controller.is_active() {
        // Fits the muscles now, so that a muscle that cannot rest on its line is refused
        // before anything is written.
        kangaroo_sim::pam_command_range(&model)?;
    }
    crate::out_path::out_dir("--out", &a.out)?;
    let _lock = kangaroo_sim::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow!("--out: {e}")))?;
    let clock = Instant::now();
    let out = kangaroo_sim::run(&model, &scenario, controller.as_mut())?;
    let wall = clock.elapsed().as_secs_f64();
    let mut provenance = crate::provenance::provenance(&model);
    if let Some(file) = &g.model {
        provenance = provenance.with_input(&file.display().to_string());
    }
    if let Some(file) = scenario.road.input_file() {
        provenance = provenance.with_input(file);
    }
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
    crate::out_path::write_json(&a.out.join("summary.json"), &json)?;
    if a.plot {
        let channels = kangaroo_sim::COLUMNS
            .iter()
            .filter_map(|&n| Some((n.to_string(), out.trajectory.channel(n)?)))
            .collect();
        kangaroo_report::write_run_plot(&a.out, &channels)?;
    }
    print_summary(a, &scenario, &summary, &out, wall, controller.is_active());
    Ok(())
}

/// `kangaroo simulate` of a half car, passive or under its regulator: `DIR/trajectory.csv` in the columns of
/// [`kangaroo_sim::VEHICLE_COLUMNS`] and `DIR/summary.json` ([`kangaroo_sim::VehicleSummary`]).
fn simulate_vehicle(
    g: &Global,
    a: &SimulateArgs,
    model: &kangaroo_sim::Model,
    scenario: &Scenario,
) -> Result<(), Failure> {
    let mode = kangaroo_sim::VehicleMode::for_model(Mode::parse(&a.mode)?, model)?;
    if a.plot {
        return Err(Failure::Input(anyhow!(
            "--plot: not for a half car (its plot is the quarter leg's), so leave it out"
        )));
    }
    let seat = kangaroo_sim::Seat::on(model, a.seat_x, a.seat_z)?;
    let unstable = kangaroo_sim::build_vehicle(model)?.unstable()?;
    if let Some(why) = &unstable
        && !a.allow_unstable
    {
        return Err(Failure::Input(anyhow!(
            "{why}; give --allow-unstable to run it anyway"
        )));
    }
    crate::out_path::out_dir("--out", &a.out)?;
    let _lock = kangaroo_sim::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow!("--out: {e}")))?;
    let clock = Instant::now();
    let run = kangaroo_sim::run_vehicle(model, scenario, seat, mode)?;
    let wall = clock.elapsed().as_secs_f64();
    let mut provenance = crate::provenance::provenance(model);
    if let Some(file) = &g.model {
        provenance = provenance.with_input(&file.display().to_string());
    }
    if let Some(file) = scenario.road.input_file() {
        provenance = provenance.with_input(file);
    }
    let summary =
        kangaroo_sim::VehicleSummary::new(model, scenario, seat, &run, provenance, wall, unstable);
    let csv = a.out.join("trajectory.csv");
    write_atomic(&csv, |w| kangaroo_sim::write_vehicle_csv(&run, w))
        .with_context(|| format!("writing {}", csv.display()))
        .map_err(Failure::Run)?;
    crate::out_path::write_json(&a.out.join("summary.json"), &summary)?;
    println!(
        "half car, {}, on `{}` at {} km/h for {} s ({wall:.2} s): wrote {} rows to {}",
        mode.name(),
        a.road,
        a.speed,
        a.duration,
        run.rows.len(),
        a.out.display()
    );
    for w in &summary.warnings {
        println!("  warning: {w}");
    }
    for name in [
        "body_acc_wk_rms_mps2",
        "seat_acc_wk_rms_mps2",
        "pitch_acc_we_rms_radps2",
        "seat_vibration_total_mps2",
        "front_dynamic_tyre_load_rms_n",
        "rear_dynamic_tyre_load_rms_n",
    ] {
        if let Some(v) = run.metric(name) {
            println!("  {name:<32} {}", kangaroo_sim::number(v));
        }
    }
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
        if active {
            format!(
                ", muscles {:.1} W, air {:.3} l/s (free air)",
                m("muscle_power_w"),
                m("air_free_lps")
            )
        } else {
            String::new()
        }
    );
    let p = &summary.model.preview;
    if p.is_on() {
        let ts = summary.model.control.sample_period;
        println!(
            "  road preview: {} m ahead, heights every {:.4} m, {} s old, noise {} m: {} road velocities ahead per sample",
            p.distance_m,
            p.spacing(scenario.speed_mps(), ts),
            p.delay_s,
            p.height_noise_m,
            p.velocity_samples(scenario.speed_mps(), ts)
        );
    }
    if m("qp_fallback_fraction").is_finite() {
        println!(
            "  QP: {:.2} % of samples fell back to the last plan (failed or at mpc.max_iterations)",
            100.0 * m("qp_fallback_fraction")
        );
    }
    if active {
        println!(
            "  compressed air: {:.3} l/s drawn (free air), compressor {:.0} W ({:.0} W ideal), {:.2} Wh/km{}",
            m("air_drawn_lps"),
            m("compressor_power_w"),
            m("compressor_power_ideal_w"),
            m("energy_per_km_wh"),
            if m("supply_pressure_min_pa").is_finite() {
                format!(
                    "; valves saturated {:.1} % (foot {:.1}, calf {:.1}, thigh {:.1}), peak flow {:.4} kg/s, supply min {:.2} bar",
                    100.0 * m("valve_saturated_fraction"),
                    100.0 * m("foot_valve_saturated_fraction"),
                    100.0 * m("calf_valve_saturated_fraction"),
                    100.0 * m("thigh_valve_saturated_fraction"),
                    m("peak_mass_flow_kgps"),
                    m("supply_pressure_min_pa") / 1e5
                )
            } else {
                String::new()
            }
        );
    }
    for p in ev.pams.iter().filter(|_| active) {
        println!(
            "  PAM {:<5} command saturated {:.3} s ({:.1} %), max pressure {:.2} bar, max tension {:.0} N",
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
