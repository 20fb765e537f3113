//! A 10 s class-D run (60 km/h) per mode, through `kangaroo_sim::run` with the controller of
//! `Mode::controller`, and the road sampling that every right-hand side pays for.

use criterion::{Criterion, criterion_group, criterion_main};
use kangaroo_bench::{CLASS_D, SPEED_KMH, class_d_scenario};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model};
use std::hint::black_box;
use std::time::Duration;

fn runs(c: &mut Criterion) {
    let model = Model::default();
    let scenario = class_d_scenario(10.0);
    let mut g = c.benchmark_group("run_10s_class_d");
    g.sample_size(10);
    for mode in Mode::ALL {
        let ok = mode
            .controller(&model)
            .ok()
            .and_then(|mut ctl| kangaroo_sim::run(&model, &scenario, ctl.as_mut()).ok());
        if ok.is_none() {
            eprintln!("skipping {}: the mode does not run", mode.name());
            continue;
        }
        g.bench_function(mode.name(), |b| {
            b.iter(|| {
                let mut ctl = mode.controller(&model).unwrap();
                let out = kangaroo_sim::run(&model, &scenario, ctl.as_mut()).unwrap();
                black_box(out.stats.rhs_evaluations)
            })
        });
    }
    g.finish();
}

fn road(c: &mut Criterion) {
    let road = RoadSpec::parse(CLASS_D)
        .unwrap()
        .build_for(SPEED_KMH / 3.6, 10.0)
        .unwrap();
    let mut t = 0.0;
    c.bench_function("road_sample_class_d", |b| {
        b.iter(|| {
            t += 2.5e-5;
            black_box(road.sample(black_box(t)).z)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    targets = road, runs
}
criterion_main!(benches);
