//! The filtered-white-noise road: variance against its closed form, speed scaling, and the
//! grid dependence of its (interpolant's) acceleration.

use kangaroo_road::{FilteredNoiseRoad, FilteredParams, IsoClass, Road, RoadPsd};

/// Sample variance of the grid values over `duration` [s], averaged over a few seeds.
fn sample_variance(params: &FilteredParams, speed: f64, duration: f64) -> f64 {
    let psd = RoadPsd::class(IsoClass::D);
    let seeds = [1u64, 2, 3, 4];
    let mut total = 0.0;
    for seed in seeds {
        let road = FilteredNoiseRoad::new(&psd, params, seed, speed, duration).unwrap();
        let n = (duration / params.dt) as usize;
        let ms: f64 = (0..n)
            .map(|k| road.sample(k as f64 * params.dt).z.powi(2))
            .sum::<f64>()
            / n as f64;
        total += ms / seeds.len() as f64;
    }
    total
}

#[test]
fn variance_matches_closed_form_and_does_not_depend_on_speed() {
    let params = FilteredParams {
        dt: 0.01,
        ..FilteredParams::default()
    };
    let psd = RoadPsd::class(IsoClass::D);
    // σ² = π n0² Gd(n0) / (2 n00), whatever the speed.
    let closed = std::f64::consts::PI * 0.01 * 1024e-6 / (2.0 * 0.011);
    for speed in [10.0, 25.0] {
        assert!((params.stationary_variance(&psd, speed) - closed).abs() < 1e-12 * closed);
        // Correlation time 1/(2π n00 v) ≤ 1.5 s; 4 × 2000 s gives a sampling error of a few %.
        let var = sample_variance(&params, speed, 2000.0);
        println!("v = {speed} m/s: sample variance {var:.4e}, closed form {closed:.4e}");
        assert!((var / closed - 1.0).abs() < 0.1);
    }
}

#[test]
fn fixed_temporal_cutoff_makes_rms_grow_with_the_root_of_speed() {
    let params = FilteredParams {
        f0: Some(0.5),
        dt: 0.01,
        ..FilteredParams::default()
    };
    let psd = RoadPsd::class(IsoClass::D);
    let (v1, v2) = (60.0 / 3.6, 90.0 / 3.6);
    let closed = |v: f64| std::f64::consts::PI * 0.01 * 1024e-6 * v / (2.0 * 0.5);
    assert!((params.stationary_variance(&psd, v1) - closed(v1)).abs() < 1e-12 * closed(v1));
    let r1 = sample_variance(&params, v1, 1000.0).sqrt();
    let r2 = sample_variance(&params, v2, 1000.0).sqrt();
    assert!((r1 / closed(v1).sqrt() - 1.0).abs() < 0.1);
    assert!((r2 / r1 / 1.5f64.sqrt() - 1.0).abs() < 0.1);
}

#[test]
fn acceleration_is_the_interpolants_and_grows_as_the_grid_shrinks() {
    let psd = RoadPsd::class(IsoClass::C);
    let rms_az = |dt: f64| {
        let params = FilteredParams {
            dt,
            ..FilteredParams::default()
        };
        let road = FilteredNoiseRoad::new(&psd, &params, 5, 20.0, 200.0).unwrap();
        let n = 200_000;
        ((0..n)
            .map(|k| road.sample(k as f64 * 1e-3 + 0.37e-3).az.powi(2))
            .sum::<f64>()
            / n as f64)
            .sqrt()
    };
    // E[az²] ∝ Δt⁻³: halving Δt multiplies the RMS by about 2^1.5 ≈ 2.8.
    let ratio = rms_az(0.005) / rms_az(0.01);
    assert!((2.2..3.5).contains(&ratio), "ratio {ratio}");
}

#[test]
fn prefix_does_not_depend_on_generated_duration() {
    let psd = RoadPsd::class(IsoClass::C);
    let p = FilteredParams::default();
    let short = FilteredNoiseRoad::new(&psd, &p, 3, 15.0, 10.0).unwrap();
    let long = FilteredNoiseRoad::new(&psd, &p, 3, 15.0, 30.0).unwrap();
    for k in 0..9000 {
        let t = k as f64 * 1e-3 + 1e-4;
        let (a, b) = (short.sample(t), long.sample(t));
        assert!((a.z - b.z).abs() < 1e-12 && (a.az - b.az).abs() < 1e-6 * (1.0 + b.az.abs()));
    }
}
