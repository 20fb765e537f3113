//! What the run metrics cost: the CPU time of a 10 s class-D run (60 km/h, every mode, the
//! metrics fed at every 1 ms sample inside it) against the CPU time of feeding the same
//! 10 001 samples, taken from the run's recorded channels, through the accumulators alone.
//! (The loop's extraction of a sample — two point evaluations on the evaluated workspace — is
//! not in the second figure.)
//!
//! `cargo run --release -p kangaroo-bench --example metrics_cost [duration_s]`

use kangaroo_analysis::{MetricsAccumulator, MetricsSetup, Sample};
use kangaroo_bench::{class_d_scenario, thread_cpu_time};
use kangaroo_sim::{Mode, Model, run_mode};

fn main() {
    let duration: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10.0);
    let model = Model::default();
    println!("mode     run CPU [s]  metrics CPU [s]  metrics / run");
    for mode in Mode::ALL {
        let t0 = thread_cpu_time().unwrap_or(f64::NAN);
        let out = run_mode(&model, &class_d_scenario(duration), mode).expect("run completes");
        let run_s = thread_cpu_time().unwrap_or(f64::NAN) - t0;
        let ch = |n: &str| out.trajectory.channel(n).expect("channel exists");
        let (acc, z, d, tyre) = (
            ch("body_acc_mps2"),
            ch("body_z_m"),
            ch("suspension_deflection_m"),
            ch("tyre_force_n"),
        );
        let setup = MetricsSetup {
            sample_period_s: model.control.sample_period,
            static_tyre_load_n: out.equilibrium.preloads.tyre,
            stops: vec!["theta1".into(), "theta2".into(), "theta3".into()],
            air: Default::default(),
        };
        // Repeated so that the time is well above the clock's resolution.
        let reps = 20;
        let t1 = thread_cpu_time().unwrap_or(f64::NAN);
        let mut last = None;
        for _ in 0..reps {
            let mut m = MetricsAccumulator::new(&setup).expect("metrics build");
            for i in 0..acc.len() {
                let s = Sample {
                    body_acc_mps2: acc[i],
                    body_z_m: z[i],
                    deflection_m: d[i],
                    tyre_force_n: tyre[i],
                    damper_power_w: acc[i] * d[i],
                    muscle_power_w: z[i],
                    air_content_l: tyre[i] * 1e-4,
                    ..Sample::default()
                };
                m.push(&s, [false, d[i] > 0.03, false]);
            }
            last = Some(m.finish());
        }
        let metrics_s = (thread_cpu_time().unwrap_or(f64::NAN) - t1) / reps as f64;
        std::hint::black_box(last);
        println!(
            "{:<8} {run_s:>11.4} {metrics_s:>16.6} {:>13.2} %",
            mode.name(),
            100.0 * metrics_s / run_s
        );
    }
}
