//! The Fig. 13 frequency sweep by the paper's method (Eq. 16, 17), per mode: every frequency of
//! the default grid simulated for its dropped transient plus K = 10 periods, as `reproduce`
//! runs it (RK4 at the 1 ms controller period).

use criterion::{Criterion, criterion_group, criterion_main};
use kangaroo_mechanics::modes;
use kangaroo_report::ReproduceConfig;
use kangaroo_report::leg_run::{leg_run, reproduction_model};
use kangaroo_report::sweep::{SweepRun, slowest_time_constant};
use kangaroo_sim::run::build_leg;
use kangaroo_sim::{Mode, Model};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let config = ReproduceConfig::default();
    let model = reproduction_model(&Model::default(), &config);
    let (leg, _) = build_leg(&model).expect("default leg");
    let tau = slowest_time_constant(&modes(&leg.system).expect("modes").eigenvalues);
    let ts = model.control.sample_period;
    let runs: Vec<(f64, SweepRun)> = config
        .sweep
        .grid
        .frequencies()
        .into_iter()
        .map(|f| (f, SweepRun::new(&config.sweep, f, ts, tau)))
        .collect();
    let simulated: f64 = runs.iter().map(|(_, r)| r.duration_s).sum();
    eprintln!(
        "sweep: {} frequencies, {simulated:.0} s simulated per mode",
        runs.len()
    );
    let mut g = c.benchmark_group("fig13_sweep");
    g.sample_size(10);
    for mode in Mode::ALL {
        g.bench_function(mode.name(), |b| {
            b.iter(|| {
                for (f, r) in &runs {
                    let tr = leg_run(
                        &model,
                        &r.road,
                        None,
                        36.0,
                        r.duration_s,
                        mode,
                        r.record_every,
                        "sweep",
                    )
                    .expect("sweep run");
                    black_box(r.measure(*f, &tr));
                }
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(10));
    targets = bench
}
criterion_main!(benches);
