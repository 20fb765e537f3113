//! The road preview sensor and the `preview-lqr` mode: known answers.
//!
//! - Without a look-ahead, `preview-lqr` is `lqr` sampled at the controller's period: its
//!   closed-loop RMS values are `lqr`'s within 1 %.
//! - The expected cost falls monotonically with the preview and levels off.
//! - A reading whose delay eats the whole look-ahead is no preview at all, bit for bit.
//! - Seeded noise on the heights is reproducible, and costs comfort.
//! - Bad input is refused with its key named.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, RunOutput, Scenario, preview_gains, run_mode};

fn scenario(road: &str, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        speed_kmh: 60.0,
        duration,
        record_every: 1,
    }
}

fn model(distance: f64) -> Model {
    let mut m = Model::default();
    m.solver.step = 1e-3;
    m.preview.distance_m = distance;
    m
}

fn get(out: &RunOutput, name: &str) -> f64 {
    out.metrics.get(name).unwrap()
}

const RMS: [&str; 3] = [
    "body_acc_wk_rms_mps2",
    "dynamic_tyre_load_rms_n",
    "suspension_deflection_rms_m",
];

#[test]
fn without_a_look_ahead_preview_lqr_is_lqr_sampled() {
    let s = scenario("iso8608:class=C,band=paper,seed=3", 6.0);
    let mut m = model(0.0);
    // `lqr`'s weights (the embedded `[preview_lqr]` ones are tuned for a look-ahead).
    let l = m.lqr;
    m.preview_lqr = kangaroo_sim::LqWeights {
        acc_weight: l.acc_weight,
        acc_weighting: l.acc_weighting,
        tyre_load_weight: l.tyre_load_weight,
        deflection_weight: l.deflection_weight,
        force_weight: l.force_weight,
    };
    let lqr = run_mode(&m, &s, Mode::Lqr).unwrap();
    let sampled = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    for name in RMS {
        let (a, b) = (get(&lqr, name), get(&sampled, name));
        assert!(
            (b / a - 1.0).abs() < 0.01,
            "{name}: lqr {a}, preview-lqr at 0 m {b}"
        );
    }
}

#[test]
fn the_cost_falls_with_the_preview_and_levels_off() {
    let m = model(0.0);
    let (_, _, g) = preview_gains(&m).unwrap();
    let step = 60.0 / 3.6 * m.control.sample_period;
    let at = |metres: f64| g.cost_per_sample((metres / step).round() as usize);
    let costs: Vec<f64> = (0..=g.preview.len())
        .map(|n| g.cost_per_sample(n))
        .collect();
    assert!(costs.windows(2).all(|c| c[1] <= c[0] * (1.0 + 1e-12)));
    let all = *costs.last().unwrap();
    let gain = at(0.0) - all;
    assert!(gain > 0.05 * at(0.0), "{} → {all}", at(0.0));
    // Where it levels off: the look-ahead that gains 95 % and 99 % of what preview can.
    let reach = |part: f64| {
        let n = costs
            .iter()
            .position(|c| at(0.0) - c >= part * gain)
            .unwrap();
        n as f64 * step
    };
    let (r95, r99) = (reach(0.95), reach(0.99));
    eprintln!(
        "cost per sample {:e} without preview, {all:e} with all; 95 % of the gain by {r95:.2} m, 99 % by {r99:.2} m; 0.5 m: {:.0} %, 1 m: {:.0} %, 2 m: {:.0} %",
        at(0.0),
        100.0 * (at(0.0) - at(0.5)) / gain,
        100.0 * (at(0.0) - at(1.0)) / gain,
        100.0 * (at(0.0) - at(2.0)) / gain
    );
    assert!(r95 > 0.5 && r95 < 8.0 && r99 < 16.0, "{r95} {r99}");
    // docs/model.md quotes these numbers as the code computes them.
    let part = |m: f64| 100.0 * (at(0.0) - at(m)) / gain;
    let quote = format!(
        "{:.0} % of what preview can gain comes with 0.5 m, {:.0} % with 1 m, {:.0} % with 2 m, 95 % by {r95:.1} m and 99 % by {r99:.1} m",
        part(0.5),
        part(1.0),
        part(2.0)
    );
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/model.md"))
        .unwrap();
    assert!(doc.contains(&quote), "docs/model.md should quote `{quote}`");
}

#[test]
fn the_look_ahead_improves_the_ride_and_a_delay_takes_it_back() {
    let s = scenario("iso8608:class=C,band=paper,seed=3", 4.0);
    let none = run_mode(&model(0.0), &s, Mode::PreviewLqr).unwrap();
    let ahead = run_mode(&model(1.0), &s, Mode::PreviewLqr).unwrap();
    assert!(
        get(&ahead, RMS[1]) < 0.95 * get(&none, RMS[1]),
        "tyre load {} vs {}",
        get(&ahead, RMS[1]),
        get(&none, RMS[1])
    );
    assert!(get(&ahead, RMS[0]) < get(&none, RMS[0]));
    // A reading 60 ms old at 60 km/h has moved 1 m: nothing is left ahead.
    let mut late = model(1.0);
    late.preview.delay_s = 0.06;
    let late = run_mode(&late, &s, Mode::PreviewLqr).unwrap();
    assert_eq!(late.metrics, none.metrics);
}

#[test]
fn noise_on_the_heights_is_seeded_and_costs_comfort() {
    let s = scenario("iso8608:class=C,band=paper,seed=3", 3.0);
    let mut m = model(1.0);
    let clean = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    m.preview.height_noise_m = 0.002;
    let a = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    let b = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    assert_eq!(a.metrics, b.metrics);
    assert!(get(&a, RMS[0]) > get(&clean, RMS[0]));
    m.control.sensors.seed = 7;
    let c = run_mode(&m, &s, Mode::PreviewLqr).unwrap();
    assert_ne!(a.metrics, c.metrics);
}

#[test]
fn bad_preview_input_names_its_key() {
    let err = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        Model::resolve(None, &sets).unwrap_err().to_string()
    };
    for (set, key) in [
        ("preview.distance_m=-1", "preview.distance_m"),
        ("preview.distance_m=nan", "preview.distance_m"),
        ("preview.spacing_m=-0.1", "preview.spacing_m"),
        ("preview.delay_s=-1", "preview.delay_s"),
        ("preview.height_noise_m=-1", "preview.height_noise_m"),
        ("preview_lqr.force_weight=0", "preview_lqr.force_weight"),
    ] {
        let e = err(&[set]);
        assert!(e.contains(key), "{set}: {e}");
    }
}

#[test]
fn a_measured_road_refuses_a_look_ahead_past_its_end_or_finer_than_its_points() {
    let dir = std::env::temp_dir().join(format!("kangaroo-preview-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("profile.csv");
    let rows: String = (0..=200)
        .map(|i| format!("{},{}\n", i as f64 * 0.1, 0.01 * (i as f64 * 0.3).sin()))
        .collect();
    std::fs::write(&file, format!("x_m,z_m\n{rows}")).unwrap();
    let road = |extend: &str| format!("measured:file={},extend={extend}", file.display());
    // 20 m of profile; 1.1 s at 60 km/h drives 18.3 m, and 2 m ahead would pass the end.
    let s = scenario(&road("error"), 1.1);
    let e = run_mode(&model(2.0), &s, Mode::PreviewLqr)
        .unwrap_err()
        .to_string();
    assert!(e.contains("preview.distance_m"), "{e}");
    assert!(run_mode(&model(1.0), &s, Mode::PreviewLqr).is_ok());
    assert!(run_mode(&model(2.0), &scenario(&road("hold"), 1.1), Mode::PreviewLqr).is_ok());
    let mut fine = model(1.0);
    fine.preview.spacing_m = 0.05;
    let e = run_mode(&fine, &s, Mode::PreviewLqr)
        .unwrap_err()
        .to_string();
    assert!(e.contains("preview.spacing_m"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
