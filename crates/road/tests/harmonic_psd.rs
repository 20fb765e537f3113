//! The harmonic ISO 8608 road has the ISO spectrum: Welch PSD in space vs `Gd(n)` per octave.

use kangaroo_analysis::psd::{Window, welch};
use kangaroo_road::{HarmonicParams, HarmonicRoad, IsoClass, Road, RoadPsd};

const DX: f64 = 0.1; // sample spacing [m]: Nyquist 5 cycles/m, above the 2.83 band edge
const SEGMENT: usize = 1 << 15; // 3277 m: 36 bins across the lowest octave (0.011–0.022)
const SEEDS: [u64; 3] = [1, 2, 3];

/// Worst relative error over the octave bands `[0.011·2^k, 0.011·2^(k+1))`, k = 0 … 7, of the
/// seed-averaged Welch band power against `∫ Gd dn` over the band.
fn worst_octave_error(class: IsoClass) -> f64 {
    let psd = RoadPsd::class(class);
    let params = HarmonicParams::default();
    let n = SEGMENT * 3;
    let mut power = [0.0; 8];
    for seed in SEEDS {
        // At 1 m/s, time is distance: z(t = x) is the spatial profile.
        let road = HarmonicRoad::new(&psd, &params, seed, 1.0).unwrap();
        let z: Vec<f64> = (0..n).map(|k| road.sample(k as f64 * DX).z).collect();
        let est = welch(&z, 1.0 / DX, SEGMENT, SEGMENT / 2, Window::Hann).unwrap();
        for (k, p) in power.iter_mut().enumerate() {
            let lo = params.n_min * 2f64.powi(k as i32);
            *p += est.band_power(lo, 2.0 * lo) / SEEDS.len() as f64;
        }
    }
    let mut worst: f64 = 0.0;
    for (k, p) in power.iter().enumerate() {
        let lo = params.n_min * 2f64.powi(k as i32);
        let expected = psd.band_variance(lo, 2.0 * lo);
        let err = p / expected - 1.0;
        println!(
            "class {} octave {lo:.4}-{:.4} cycles/m: error {:+.2} %",
            class.letter(),
            2.0 * lo,
            100.0 * err
        );
        worst = worst.max(err.abs());
    }
    worst
}

#[test]
fn harmonic_road_psd_matches_iso8608_in_every_octave() {
    for class in [IsoClass::A, IsoClass::C, IsoClass::H] {
        let worst = worst_octave_error(class);
        println!(
            "class {}: worst octave error {:.2} %",
            class.letter(),
            100.0 * worst
        );
        assert!(
            worst < 0.15,
            "class {}: worst octave error {worst}",
            class.letter()
        );
    }
}

#[test]
fn harmonic_variance_is_the_band_integral() {
    let psd = RoadPsd::class(IsoClass::C);
    let params = HarmonicParams::default();
    let road = HarmonicRoad::new(&psd, &params, 9, 10.0).unwrap();
    let exact = psd.band_variance(params.n_min, params.n_max);
    // Gd(n0) n0² (1/n_min − 1/n_max) for w = 2.
    let closed = 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
    assert!((road.variance() - exact).abs() < 1e-12 * exact);
    assert!((exact - closed).abs() < 1e-12 * closed);
}
