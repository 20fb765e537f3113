//! Known answers for the run metrics: VDV, crest factor and MTVV of a sine, zero dynamic tyre
//! load at the static load, bump-stop times, the energy integrals, and the comfort band.

use kangaroo_analysis::{Metrics, MetricsAccumulator, MetricsSetup, Sample};
use std::f64::consts::TAU;

fn setup() -> MetricsSetup {
    MetricsSetup {
        sample_period_s: 1e-3,
        static_tyre_load_n: 5000.0,
        stops: vec!["theta1".into(), "theta2".into()],
        air: Default::default(),
    }
}

fn get(m: &Metrics, name: &str) -> f64 {
    m.get(name).unwrap_or_else(|| panic!("no metric {name}"))
}

/// Pushes `a(t)` as body acceleration for `seconds` at 1 kHz (t = 0 included).
fn run(seconds: f64, a: impl Fn(f64) -> f64) -> Metrics {
    let mut m = MetricsAccumulator::new(&setup()).unwrap();
    let n = (seconds / 1e-3).round() as usize;
    for i in 0..=n {
        let t = i as f64 * 1e-3;
        let s = Sample {
            body_acc_mps2: a(t),
            tyre_force_n: 5000.0,
            ..Sample::default()
        };
        m.push(&s, [false, false]);
    }
    m.finish()
}

#[test]
fn vdv_of_a_weighted_sine_equals_its_closed_form() {
    // a_w(t) = |Wk(f)| A sin ωt in steady state: VDV = |Wk| A (3T/8)^¼ over whole periods.
    // The settling of the 0.4 Hz band limit is kept short by a 8 Hz sine over 40 s.
    let (f, amp, t) = (8.0, 2.0, 40.0);
    let m = run(t, |t| amp * (TAU * f * t).sin());
    let w = kangaroo_analysis::Weighting::Wk.magnitude(f);
    let vdv = w * amp * (3.0 * t / 8.0).powf(0.25);
    let got = get(&m, "body_acc_vdv_mps175");
    assert!((got / vdv - 1.0).abs() < 0.01, "VDV {got} vs {vdv}");
    // Steady sine: MTVV = a_w = |W| A/√2; crest factor √2, raised a little by the start
    // transient of the band-limiting high-pass (the sine starts at full slope).
    let a_w = w * amp / 2f64.sqrt();
    for name in ["body_acc_wk_rms_mps2", "body_acc_mtvv_mps2"] {
        let v = get(&m, name);
        assert!((v / a_w - 1.0).abs() < 0.01, "{name} {v} vs {a_w}");
    }
    let crest = get(&m, "body_acc_crest_factor");
    assert!(crest >= 2f64.sqrt() * 0.999 && crest < 1.6, "crest {crest}");
    let rms = get(&m, "body_acc_rms_mps2");
    assert!((rms / (amp / 2f64.sqrt()) - 1.0).abs() < 1e-3, "rms {rms}");
    // Signed extremes of the unweighted acceleration: ±A, sampled at 1 kHz (8 Hz: within 1e-3).
    let (lo, hi) = (get(&m, "body_acc_min_mps2"), get(&m, "body_acc_max_mps2"));
    assert!(
        (lo + amp).abs() < 1e-3 * amp && (hi - amp).abs() < 1e-3 * amp,
        "{lo} {hi}"
    );
    assert_eq!(get(&m, "body_acc_peak_mps2"), hi.max(-lo));
}

#[test]
fn mtvv_catches_a_one_second_burst_that_the_rms_averages_out() {
    let burst = |t: f64| {
        if (10.0..11.0).contains(&t) {
            3.0 * (TAU * 6.3 * t).sin()
        } else {
            0.0
        }
    };
    let m = run(30.0, burst);
    let (mtvv, rms) = (
        get(&m, "body_acc_mtvv_mps2"),
        get(&m, "body_acc_wk_rms_mps2"),
    );
    assert!(mtvv > 4.0 * rms, "MTVV {mtvv} vs a_w {rms}");
    // Peak |Wk(6.3 Hz)| · 3 over a_w = |Wk| · 3/√2 · √(1/30): crest ≈ √60 = 7.7.
    let crest = get(&m, "body_acc_crest_factor");
    assert!((crest / 60f64.sqrt() - 1.0).abs() < 0.05, "crest {crest}");
}

#[test]
fn the_static_tyre_load_has_no_dynamic_part() {
    let m = run(2.0, |_| 0.0);
    assert_eq!(get(&m, "dynamic_tyre_load_rms_n"), 0.0);
    assert_eq!(get(&m, "dynamic_tyre_load_ratio"), 0.0);
    assert_eq!(get(&m, "tyre_load_min_n"), 5000.0);
    assert_eq!(get(&m, "lift_off_s"), 0.0);
    assert_eq!(m.comfort_band, "not uncomfortable");
}

#[test]
fn tyre_load_stops_and_energy_integrate_over_the_sample_periods() {
    let mut m = MetricsAccumulator::new(&setup()).unwrap();
    for i in 0..=1000 {
        let t = i as f64 * 1e-3;
        let s = Sample {
            // ±1000 N square wave, off the ground for 0.2 s.
            tyre_force_n: if (0.4..0.6).contains(&t) {
                -1.0
            } else if i % 2 == 0 {
                6000.0
            } else {
                4000.0
            },
            deflection_m: 0.01 * (TAU * t).sin(),
            damper_power_w: 2.0 * t, // ∫₀¹ 2t dt = 1 J
            muscle_power_w: -3.0,
            air_content_l: if i % 100 < 50 { 1.0 } else { 1.5 },
            ..Sample::default()
        };
        m.push(&s, [(0.1..0.3).contains(&t), false]);
    }
    let m = m.finish();
    assert!((get(&m, "lift_off_s") - 0.2).abs() < 1.5e-3);
    assert_eq!(get(&m, "lift_offs"), 1.0);
    assert_eq!(get(&m, "tyre_load_min_n"), -1.0);
    assert!((get(&m, "stop_contact_s.theta1") - 0.2).abs() < 1.5e-3);
    assert_eq!(get(&m, "stop_contact_s.theta2"), 0.0);
    assert_eq!(get(&m, "bump_stop_contacts"), 1.0);
    assert!((get(&m, "suspension_deflection_p2p_m") - 0.02).abs() < 1e-6);
    assert!((get(&m, "suspension_deflection_rms_m") - 0.01 / 2f64.sqrt()).abs() < 1e-5);
    assert!((get(&m, "damper_energy_j") - 1.0).abs() < 1e-12);
    assert!((get(&m, "damper_power_w") - 1.0).abs() < 1e-12);
    assert!((get(&m, "muscle_work_j") + 3.0).abs() < 1e-12);
    // Ten fillings of 0.5 l (the first sample is the starting content, not a filling).
    assert!((get(&m, "air_free_l") - 5.0).abs() < 1e-12);
}

#[test]
fn summary_json_groups_the_stop_times_by_joint() {
    let m = run(0.5, |_| 0.0);
    let v = serde_json::to_value(&m).unwrap();
    assert_eq!(v["stop_contact_s"]["theta1"], 0.0);
    assert_eq!(v["comfort_band"], "not uncomfortable");
    for name in [
        "body_acc_wk_rms_mps2",
        "body_acc_wd_rms_mps2",
        "body_acc_mtvv_mps2",
        "body_acc_vdv_mps175",
        "body_acc_crest_factor",
        "dynamic_tyre_load_rms_n",
        "dynamic_tyre_load_ratio",
        "tyre_load_min_n",
        "lift_off_s",
        "suspension_deflection_rms_m",
        "suspension_deflection_p2p_m",
    ] {
        assert!(v[name].is_number(), "{name} missing from {v}");
    }
}
