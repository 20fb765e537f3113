//! What a 10 s run of the half car costs against one of the quarter leg, both passive on the
//! same random road at 60 km/h with RK4 at 1 ms: thread CPU time (best of the repetitions) and
//! right-hand sides.
//!
//! `cargo run --release -p kangaroo-bench --example vehicle_cost [repetitions]`

use kangaroo_bench::cpu_or_wall as cpu;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, Seat, run_mode, run_vehicle};

fn main() {
    let wall = std::time::Instant::now();
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let sets = vec!["solver.step=0.001".to_string()];
    let quarter = Model::resolve(None, &sets).expect("the quarter leg resolves");
    let half = Model::resolve_vehicle(None, &sets, true).expect("the half car resolves");
    let scenario = Scenario {
        road: RoadSpec::parse("iso8608:class=C,band=paper,seed=1").expect("road"),
        speed_kmh: 60.0,
        duration: 10.0,
        record_every: Scenario::RECORD_START_ONLY,
    };
    let (mut best_q, mut best_h) = (f64::INFINITY, f64::INFINITY);
    let (mut rhs_q, mut rhs_h) = (0, 0);
    for _ in 0..reps {
        let t = cpu(wall);
        let out = run_mode(&quarter, &scenario, Mode::Passive).expect("the quarter leg runs");
        best_q = best_q.min(cpu(wall) - t);
        rhs_q = out.stats.rhs_evaluations;
        let t = cpu(wall);
        let run = run_vehicle(
            &half,
            &scenario,
            Seat::default(),
            kangaroo_sim::VehicleMode::Passive,
        )
        .expect("the half car runs");
        best_h = best_h.min(cpu(wall) - t);
        rhs_h = run.stats.rhs_evaluations;
    }
    println!("10 s passive, RK4 at 1 ms, best of {reps}:");
    println!(
        "  quarter leg: {:.4} s CPU, {rhs_q} right-hand sides, {:.2} µs each",
        best_q,
        1e6 * best_q / rhs_q as f64
    );
    println!(
        "  half car:    {:.4} s CPU, {rhs_h} right-hand sides, {:.2} µs each",
        best_h,
        1e6 * best_h / rhs_h as f64
    );
    println!("  ratio: {:.2}", best_h / best_q);
}
