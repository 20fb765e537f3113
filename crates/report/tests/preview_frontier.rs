//! The frontier with preview: without a look-ahead the sampled regulators' frontier is the
//! continuous one's, and the best comfort at the tyre-load and deflection bounds improves with
//! the look-ahead while every row keeps to the bounds.

use kangaroo_experiments::{
    FrontierPreview, TYRE_LOAD_BOUND, frontier, frontier_with_preview, preview_sweep, road_noise,
};
use kangaroo_report::PreviewSweepOutput;
use kangaroo_road::RoadSpec;
use kangaroo_sim::{AccWeighting, Model};

fn road() -> kangaroo_sim::RoadNoise {
    road_noise(
        &RoadSpec::parse("iso8608:class=C,band=paper").unwrap(),
        60.0,
    )
    .unwrap()
}

#[test]
fn the_sampled_frontier_without_look_ahead_is_the_continuous_one() {
    let m = Model::default();
    let cont = frontier(&m, &road(), 4, AccWeighting::Wk, 0).unwrap();
    let none = FrontierPreview {
        distance_m: 0.0,
        speed_mps: 60.0 / 3.6,
    };
    let sampled = frontier_with_preview(&m, &road(), 4, AccWeighting::Wk, 0, Some(none)).unwrap();
    assert_eq!(sampled.preview_distance_m, Some(0.0));
    for (c, s) in cont.curve.iter().zip(&sampled.curve) {
        for (a, b) in [
            (c.body_acc_rms_mps2, s.body_acc_rms_mps2),
            (c.dynamic_tyre_load_rms_n, s.dynamic_tyre_load_rms_n),
        ] {
            assert!(
                (b / a - 1.0).abs() < 0.05,
                "{a} vs {b} at ρ = {}",
                c.tyre_load_weight
            );
        }
    }
}

#[test]
fn look_ahead_buys_comfort_within_the_bounds() {
    let s = preview_sweep(&Model::default(), &road(), 60.0 / 3.6, &[0.0, 1.0, 2.0], 0).unwrap();
    let [_, tyre, defl] = s.passive;
    for r in &s.rows {
        assert!(
            r.dynamic_tyre_load_rms_n <= TYRE_LOAD_BOUND * tyre * (1.0 + 1e-9),
            "{r:?}"
        );
        assert!(
            r.suspension_deflection_rms_m <= defl * (1.0 + 1e-9),
            "{r:?}"
        );
    }
    let wk: Vec<f64> = s.rows.iter().map(|r| r.wk_vs_passive).collect();
    assert!(wk[1] < wk[0] && wk[2] < wk[1], "{wk:?}");
    assert_eq!(s.rows[1].samples, 60);
    let csv = s.csv();
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(s.text_table().contains("vs_0_m"));
}

#[test]
fn a_negative_look_ahead_is_refused() {
    let e = preview_sweep(&Model::default(), &road(), 16.7, &[-1.0], 0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--preview-sweep"), "{e}");
}
