//! One right-hand-side evaluation (`System::evaluate`) of each model and variant.

use criterion::{Criterion, criterion_group, criterion_main};
use kangaroo_bench::LegFixture;
use kangaroo_mechanics::Variant;
use std::hint::black_box;
use std::time::Duration;

fn rhs(c: &mut Criterion) {
    let cases = [
        ("leg_default", LegFixture::new(Variant::default())),
        ("leg_paper", LegFixture::new(Variant::PAPER)),
        ("quarter_car", LegFixture::quarter_car()),
    ];
    let mut g = c.benchmark_group("rhs");
    for (name, f) in &cases {
        let mut ws = f.system().workspace();
        let mut acc = vec![0.0; f.system().dof()];
        g.bench_function(*name, |b| {
            b.iter(|| {
                f.evaluate_once(black_box(&mut ws), &mut acc).unwrap();
                black_box(acc[0])
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    targets = rhs
}
criterion_main!(benches);
