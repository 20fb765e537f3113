//! The half car's figures in `docs/model.md` ("The half car") are the code's: each corner
//! variant's verdict and modes, what would hold a folding leg, Olley's figures, and the
//! passive comparison of `kangaroo vehicle-study`.

use kangaroo_experiments::{
    CORNER_VARIANTS, VehicleStudyConfig, variant_label, vehicle_study, verdict, with_corner_variant,
};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Model, Seat};

fn docs() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/model.md")).unwrap()
}

fn assert_quoted(doc: &str, text: &str) {
    assert!(doc.contains(text), "docs/model.md does not say `{text}`");
}

#[test]
fn the_modes_and_the_holding_stiffnesses_are_the_codes() {
    let doc = docs();
    let model = Model::resolve_vehicle(None, &[], true).unwrap();
    let params = model.vehicle.clone().unwrap().params(&model.leg).unwrap();
    let v: Vec<_> = CORNER_VARIANTS
        .iter()
        .map(|&c| verdict(&with_corner_variant(&params, c), variant_label(c)).unwrap())
        .collect();
    let hz = |i: usize, kind: &str| {
        v[i].modes
            .iter()
            .find(|m| m.kind == kind)
            .unwrap()
            .undamped_hz
    };
    assert_quoted(
        &doc,
        &format!(
            "pitch {:.3} Hz, bounce {:.3} Hz, wheel hops {:.3} / {:.3} Hz",
            hz(0, "pitch"),
            hz(0, "bounce"),
            hz(0, "front wheel hop"),
            hz(0, "rear wheel hop")
        ),
    );
    let needed = |i: usize, coord: &str| v[i].needed.iter().find(|(c, _, _)| c == coord).unwrap().1;
    assert_quoted(
        &doc,
        &format!(
            "{:.0} N·m/rad (front) and {:.0} N·m/rad (rear)",
            needed(1, "theta1_front"),
            needed(1, "theta1_rear")
        ),
    );
    assert_quoted(
        &doc,
        &format!(
            "{:.0} N/m (front) and {:.0} N/m (rear)",
            needed(2, "x_wheel_front"),
            needed(2, "x_wheel_rear")
        ),
    );
    assert_quoted(
        &doc,
        &format!(
            "at least {:.0} / {:.0} N/m fore and aft with rod 1 fixed, and {:.0} / {:.0} N·m/rad",
            needed(3, "x_wheel_front"),
            needed(3, "x_wheel_rear"),
            needed(3, "theta1_front"),
            needed(3, "theta1_rear")
        ),
    );
    assert_eq!(
        v.iter().map(|v| v.stable).collect::<Vec<_>>(),
        [true, false, false, false]
    );
    let r = v[0].ride;
    assert_quoted(
        &doc,
        &format!(
            "front ride {:.3} Hz, rear {:.3} Hz (rear/front {:.3}",
            r.front_hz, r.rear_hz, r.rear_over_front
        ),
    );
    assert_quoted(
        &doc,
        &format!(
            "pitch/bounce {:.3}, dynamic index {:.3}",
            r.pitch_over_bounce, r.dynamic_index
        ),
    );
}

#[test]
fn the_passive_comparison_is_the_studys() {
    let doc = docs();
    let model = Model::resolve_vehicle(None, &[], true).unwrap();
    let config = VehicleStudyConfig {
        road: RoadSpec::parse("iso8608:class=C,band=paper,fade=0.5").unwrap(),
        speed_kmh: 60.0,
        duration_s: 10.0,
        seeds: (1..=5).collect(),
        seat: Seat::default(),
        threads: None,
        progress: false,
        cancel: Default::default(),
    };
    let study = vehicle_study(&model, &config).unwrap();
    let mean = |system: usize, metric: &str| {
        study.systems[system]
            .metrics
            .iter()
            .find(|(n, _, _)| n == metric)
            .unwrap()
            .1
    };
    let pair = |metric: &str, digits: usize| {
        format!(
            "{:.digits$} {}against {:.digits$}",
            mean(0, metric),
            match metric {
                "body_acc_wk_rms_mps2" => "m/s² kangaroo ",
                _ => "",
            },
            mean(1, metric)
        )
    };
    let flat = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    for (metric, digits) in [
        ("body_acc_wk_rms_mps2", 3),
        ("seat_vibration_total_mps2", 3),
        ("pitch_acc_we_rms_radps2", 3),
        ("front_dynamic_tyre_load_rms_n", 0),
    ] {
        assert_quoted(&flat, &pair(metric, digits));
    }
    assert_quoted(
        &flat,
        &format!(
            "on the same roads has {:.3} m/s²",
            mean(2, "body_acc_wk_rms_mps2")
        ),
    );
    // Under control, the same study: the kangaroo and the conventional half car under `lqr`
    // and `preview-lqr`.
    let by = |name: &str, metric: &str| {
        study
            .systems
            .iter()
            .find(|x| x.name == name)
            .unwrap()
            .metrics
            .iter()
            .find(|(n, _, _)| n == metric)
            .unwrap()
            .1
    };
    let k = "the model's half car";
    assert_quoted(
        &flat,
        &format!(
            "seat `a_v` falls from {:.3} (passive) to {:.3} under `lqr` and {:.3} with the preview",
            by(k, "seat_vibration_total_mps2"),
            by(&format!("{k}, lqr"), "seat_vibration_total_mps2"),
            by(&format!("{k}, preview-lqr"), "seat_vibration_total_mps2"),
        ),
    );
    let change = |system: &str, metric: &str| {
        100.0
            * (by(&format!("{system}, preview-lqr"), metric)
                / by(&format!("{system}, lqr"), metric)
                - 1.0)
    };
    for system in [k, "conventional half car"] {
        assert_quoted(
            &flat,
            &format!(
                "rear dynamic tyre load by {:.1} % ({:.0} → {:.0} N) and pitch `We` by {:.1} %, for {:.1} % more actuator power",
                -change(system, "rear_dynamic_tyre_load_rms_n"),
                by(&format!("{system}, lqr"), "rear_dynamic_tyre_load_rms_n"),
                by(
                    &format!("{system}, preview-lqr"),
                    "rear_dynamic_tyre_load_rms_n"
                ),
                -change(system, "pitch_acc_we_rms_radps2"),
                change(system, "actuator_power_mean_w"),
            ),
        );
    }
    assert_quoted(
        &flat,
        &format!(
            "clipped in {:.0} % of the samples under `lqr` and {:.0} % under `preview-lqr`",
            100.0 * by(&format!("{k}, lqr"), "actuator_clipped_fraction"),
            100.0 * by(&format!("{k}, preview-lqr"), "actuator_clipped_fraction"),
        ),
    );
    let c = &study.preview_cost;
    assert_quoted(
        &flat,
        &format!(
            "to {:.3} (kangaroo) and {:.3} (conventional) of its blind value, over {} samples",
            c[0].previewed / c[0].blind,
            c[1].previewed / c[1].blind,
            c[0].samples
        ),
    );
    assert_quoted(
        &flat,
        &format!(
            "seat `a_v` to {:.3} (fuzzy) and {:.3} (PID) and its pitch `We` to {:.3} and {:.3} rad/s² against {:.3} passive, its muscles at an end of their range in {:.0} % and {:.0} % of the samples",
            by(&format!("{k}, fuzzy"), "seat_vibration_total_mps2"),
            by(&format!("{k}, pid"), "seat_vibration_total_mps2"),
            by(&format!("{k}, fuzzy"), "pitch_acc_we_rms_radps2"),
            by(&format!("{k}, pid"), "pitch_acc_we_rms_radps2"),
            by(k, "pitch_acc_we_rms_radps2"),
            100.0 * by(&format!("{k}, fuzzy"), "actuator_clipped_fraction"),
            100.0 * by(&format!("{k}, pid"), "actuator_clipped_fraction"),
        ),
    );
}
