//! `kangaroo vehicle-study`: the half car, kangaroo legs against conventional struts of the same
//! body, ride frequencies and body damping, and the quarter leg on the same roads; each kangaroo
//! corner variant's stability on the pitching body (`DIR/vehicle_study.csv`, `vehicle_modes.csv`,
//! `vehicle_study.json`, `vehicle_study.md`).

use crate::failure::Failure;
use crate::global::{Global, resolve_vehicle};
use anyhow::anyhow;
use clap::Args;
use kangaroo_experiments::{VehicleStudyConfig, vehicle_study};
use kangaroo_report::VehicleStudyOutput;
use kangaroo_sim::Seat;
use kangaroo_study::parse_seeds;
use std::path::PathBuf;

/// `kangaroo vehicle-study`.
#[derive(Debug, Args)]
pub struct VehicleStudyArgs {
    /// Road (any kind), a random one's seed replaced by each of --seeds; a road that is not
    /// random runs once.
    #[arg(long, default_value = "iso8608:class=C,band=paper,fade=0.5")]
    pub road: String,
    /// Vehicle speed [km/h].
    #[arg(long, default_value_t = 60.0, value_parser = crate::flags::speed_kmh)]
    pub speed: f64,
    /// Simulated time of each run [s].
    #[arg(long, default_value_t = 10.0, value_parser = crate::flags::seconds)]
    pub duration: f64,
    /// Seeds of the road: FIRST..LAST (inclusive) or a list `1,2,5`.
    #[arg(long, default_value = "1..5")]
    pub seeds: String,
    /// The seat forward of the CG [m].
    #[arg(long, default_value_t = Seat::default().x_m, allow_negative_numbers = true)]
    pub seat_x: f64,
    /// The seat above the CG [m].
    #[arg(long, default_value_t = Seat::default().z_m, allow_negative_numbers = true)]
    pub seat_z: f64,
    #[command(flatten)]
    pub threads: crate::flags::Threads,
    /// Output directory (created if missing).
    #[arg(long, default_value = "vehicle-study")]
    pub out: PathBuf,
}

/// Runs `kangaroo vehicle-study` on the model's half car (the embedded one unless a model file
/// or --set change it).
pub fn run(g: &Global, a: &VehicleStudyArgs) -> Result<(), Failure> {
    let model = resolve_vehicle(g, true)?;
    let road = crate::flags::road_with_seed(&a.road, None)?;
    let mut seeds = parse_seeds("--seeds", &a.seeds)?;
    if road.seed().is_none() {
        // A road that is not random is run once.
        seeds.truncate(1);
    }
    let scenario = kangaroo_sim::Scenario {
        road: road.clone(),
        speed_kmh: a.speed,
        duration: a.duration,
        record_every: kangaroo_sim::Scenario::RECORD_START_ONLY,
    };
    scenario.validate(model.control.sample_period)?;
    if let Some(rhs) =
        kangaroo_sim::planned_rhs(&model.solver, model.control.sample_period, a.duration)
        && rhs > kangaroo_sim::MAX_RHS_PER_RUN as f64
    {
        return Err(Failure::Input(anyhow!(
            "--duration {}: a run of at most {} right-hand sides, and this one plans {rhs:.3e}; shorten it or lengthen solver.step",
            a.duration,
            kangaroo_sim::MAX_RHS_PER_RUN
        )));
    }
    let seat = Seat::on(&model, Some(a.seat_x), Some(a.seat_z))?;
    let config = VehicleStudyConfig {
        road,
        speed_kmh: a.speed,
        duration_s: a.duration,
        seeds,
        seat,
        threads: Some(a.threads.count),
        progress: true,
        cancel: Default::default(),
    };
    crate::out_path::out_dir("--out", &a.out)?;
    // One writer at a time in the output directory.
    let _lock = kangaroo_sim::DirLock::acquire(&a.out)
        .map_err(|e| Failure::Input(anyhow!("--out {}: {e}", a.out.display())))?;
    let mut study = vehicle_study(&model, &config)?;
    let mut provenance = crate::provenance::provenance(&model);
    if let Some(file) = &g.model {
        provenance = provenance.with_input(&file.display().to_string());
    }
    if let Some(file) = config.road.input_file() {
        provenance = provenance.with_input(file);
    }
    study.provenance = Some(provenance);
    let files = study.write(&a.out)?;
    println!(
        "half-car study on `{}` at {} km/h, {} s per run, seeds {} ({:.2} s):\n",
        a.road, a.speed, a.duration, a.seeds, study.wall_time_s
    );
    print!("{}", study.text());
    for w in &study.warnings {
        println!("\nwarning: {w}");
    }
    println!("\nwrote {} files to {}", files.len(), a.out.display());
    Ok(())
}
