//! A workload to profile (`valgrind --tool=callgrind` or `perf record`): `run` makes one 1 s
//! passive class-D run at 60 km/h; `rhs` makes 100 000 evaluations of the default leg.
//!
//! `cargo run --release -p kangaroo-bench --example profile [run|rhs]`

use kangaroo_bench::{LegFixture, class_d_scenario};
use kangaroo_mechanics::Variant;
use std::hint::black_box;

fn main() {
    match std::env::args().nth(1).as_deref().unwrap_or("run") {
        "rhs" => {
            let f = LegFixture::new(Variant::default());
            let mut ws = f.system().workspace();
            let mut acc = vec![0.0; f.system().dof()];
            for _ in 0..100_000 {
                f.evaluate_once(black_box(&mut ws), &mut acc).unwrap();
                black_box(acc[0]);
            }
        }
        _ => {
            let model = kangaroo_sim::Model::default();
            let out = kangaroo_sim::run(
                &model,
                &class_d_scenario(1.0),
                &mut kangaroo_control::Passive,
            )
            .expect("runs");
            println!("{} rhs", out.stats.rhs_evaluations);
        }
    }
}
