//! What a 10 s run of the half car costs against one of the quarter leg on the same random
//! road at 60 km/h with RK4 at 1 ms, the half car passive and under control (the centralised
//! regulator, with wheelbase preview, and the paper's PID at each corner): thread CPU time
//! (best of the repetitions) and right-hand sides.
//!
//! `cargo run --release -p kangaroo-bench --example vehicle_cost [repetitions]`

use kangaroo_bench::cpu_or_wall as cpu;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, Scenario, Seat, VehicleMode, run_mode, run_vehicle};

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
    let mut best_q = f64::INFINITY;
    let mut rhs_q = 0;
    for _ in 0..reps {
        let t = cpu(wall);
        let out = run_mode(&quarter, &scenario, Mode::Passive).expect("the quarter leg runs");
        best_q = best_q.min(cpu(wall) - t);
        rhs_q = out.stats.rhs_evaluations;
    }
    println!("10 s, RK4 at 1 ms, best of {reps}:");
    println!(
        "  quarter leg, passive:   {:.4} s CPU, {rhs_q} right-hand sides, {:.2} µs each",
        best_q,
        1e6 * best_q / rhs_q as f64
    );
    for mode in [
        VehicleMode::Passive,
        VehicleMode::Lqr,
        VehicleMode::PreviewLqr,
        VehicleMode::Corners(Mode::Pid),
    ] {
        let (mut best, mut rhs) = (f64::INFINITY, 0);
        for _ in 0..reps {
            let t = cpu(wall);
            let run =
                run_vehicle(&half, &scenario, Seat::default(), mode).expect("the half car runs");
            best = best.min(cpu(wall) - t);
            rhs = run.stats.rhs_evaluations;
        }
        println!(
            "  half car, {:<12} {:.4} s CPU, {rhs} right-hand sides, {:.2} µs each, {:.2}× the quarter leg",
            format!("{}:", mode.name()),
            best,
            1e6 * best / rhs as f64,
            best / best_q
        );
    }
}
