//! `runs.csv` carries the run metrics under their `summary.json` names, a distribution for
//! every numeric one and none for the comfort band.

use kangaroo_study::{Plan, PlanArgs, Quiet, run_study};

#[test]
fn runs_csv_has_every_metric_and_the_distribution_skips_the_text_column() {
    let args = PlanArgs {
        count: 2,
        modes: "passive".into(),
        duration: 0.3,
        ..PlanArgs::default()
    };
    let plan = Plan::new(&args, None, &[]).unwrap();
    let dir = std::env::temp_dir().join(format!("kangaroo-metric-columns-{}", std::process::id()));
    run_study(&plan, &dir, 1, &Quiet).unwrap();
    let runs = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let header: Vec<&str> = runs.lines().next().unwrap().split(',').collect();
    for name in [
        "body_acc_wk_rms_mps2",
        "body_acc_vdv_mps175",
        "dynamic_tyre_load_ratio",
        "suspension_deflection_p2p_m",
        "stop_contact_s.theta3",
        "air_free_lps",
        "comfort_band",
    ] {
        assert!(header.contains(&name), "{name} not in {header:?}");
    }
    let row: Vec<&str> = runs.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row.len(), header.len());
    let dist = std::fs::read_to_string(dir.join("distribution.csv")).unwrap();
    assert!(dist.contains(",body_acc_wk_rms_mps2,2,"), "{dist}");
    assert!(!dist.contains("comfort_band"));
    std::fs::remove_dir_all(&dir).unwrap();
}
