//! What one right-hand side of the leg costs alone and in lanes: thread CPU time of
//! `System::evaluate` on four different states, one after the other, against
//! `System::evaluate_lanes` of the four states at once (`F64x4`), and whether the lanes give
//! the same bits. Repetitions alternate between two such sets of states.
//!
//! `cargo run --release -p kangaroo-bench --example lanes_cost [evaluations]`

use kangaroo_bench::LegFixture;
use kangaroo_bench::cpu_or_wall as cpu;
use kangaroo_mechanics::{External, F64x4, Faults, Real, System, Variant};
use std::hint::black_box;

fn main() {
    let wall = std::time::Instant::now();
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200_000);
    for (name, variant) in [("default", Variant::default()), ("paper", Variant::PAPER)] {
        let f = LegFixture::new(variant);
        let sys = f.system();
        let n = sys.dof();
        let (qu, qdu) = f.state();
        // Four states: the fixture's, moved by a different amount per lane; and a second
        // set, moved by 0.5 mrad more, which the repetitions take by turns so that no
        // evaluation starts from its own posture (as in an integration).
        let set = |extra: f64| -> Vec<(Vec<f64>, Vec<f64>)> {
            (0..4)
                .map(|l| {
                    let d = 1e-3 * l as f64 + extra;
                    (
                        qu.iter().map(|q| q + d).collect(),
                        qdu.iter().map(|v| v - 10.0 * d).collect(),
                    )
                })
                .collect()
        };
        let sets = [set(0.0), set(5e-4)];
        let ext = External::single(0.01, 0.2, &[0.0; 3]);
        let mut ws: Vec<_> = (0..4).map(|_| sys.workspace()).collect();
        let mut acc = vec![0.0; n];
        let mut scalar = [[0.0; 8]; 4];
        let t0 = cpu(wall);
        for r in 0..reps {
            for (l, (q, v)) in sets[r % 2].iter().enumerate() {
                sys.evaluate(black_box(&mut ws[l]), q, v, &ext, &mut acc)
                    .expect("evaluates");
                scalar[l][..n].copy_from_slice(&acc);
            }
        }
        let t_scalar = cpu(wall) - t0;
        let pack = |f: &dyn Fn(usize, usize) -> f64| -> Vec<F64x4> {
            (0..n)
                .map(|i| kangaroo_mechanics::Lanes(std::array::from_fn(|l| f(l, i))))
                .collect()
        };
        let packed = sets
            .each_ref()
            .map(|states| (pack(&|l, i| states[l].0[i]), pack(&|l, i| states[l].1[i])));
        let idle = [F64x4::splat(0.0); 3];
        let ext4 = External::single(F64x4::splat(0.01), F64x4::splat(0.2), &idle);
        let sys4 = System::lanes([sys; 4]).expect("one system has its own structure");
        let mut ws4 = sys4.workspace_of::<F64x4>();
        let mut acc4 = vec![F64x4::splat(0.0); n];
        let t0 = cpu(wall);
        for r in 0..reps {
            let mut faults = Faults::new([false; 4]);
            let (q4, v4) = &packed[r % 2];
            sys4.evaluate_lanes(black_box(&mut ws4), q4, v4, &ext4, &mut acc4, &mut faults);
            assert!(faults.errors.iter().all(Option::is_none));
        }
        let t_lanes = cpu(wall) - t0;
        let same = (0..4).all(|l| (0..n).all(|i| acc4[i].0[l].to_bits() == scalar[l][i].to_bits()));
        let per = |t: f64| 1e9 * t / (4 * reps) as f64;
        println!(
            "{name}: scalar {:.1} ns per state, lanes {:.1} ns per state, speed-up {:.2}, bit-identical {same}",
            per(t_scalar),
            per(t_lanes),
            t_scalar / t_lanes
        );
    }
}
