//! Bad flags are refused before anything runs, with the flag and its value in the message.

use kangaroo_study::{Plan, PlanArgs};

fn error(args: PlanArgs) -> String {
    let e = Plan::new(&args, None, &[]).unwrap_err();
    assert!(e.is_input());
    e.to_string()
}

#[test]
fn each_bad_flag_is_named_with_its_value() {
    let d = PlanArgs::default;
    let cases = [
        (
            PlanArgs {
                shard: Some("3/2".into()),
                ..d()
            },
            "--shard `3/2`",
        ),
        (
            PlanArgs {
                modes: "passive,skyhok".into(),
                ..d()
            },
            "--modes `passive,skyhok`",
        ),
        (
            PlanArgs {
                modes: "pid,pid".into(),
                ..d()
            },
            "listed twice",
        ),
        (
            PlanArgs {
                grid: vec!["leg.tyre.stifness=1,2".into()],
                ..d()
            },
            "--grid `leg.tyre.stifness=1,2`",
        ),
        (
            PlanArgs {
                grid: vec!["leg.tyre.stiffness=1e5,soft".into()],
                ..d()
            },
            "--grid `leg.tyre.stiffness=1e5,soft`",
        ),
        (
            PlanArgs {
                grid: vec!["leg.tyre.stiffness".into()],
                ..d()
            },
            "--grid",
        ),
        (
            PlanArgs {
                road: "sine:amplitude=0.01".into(),
                ..d()
            },
            "--road `sine:amplitude=0.01`",
        ),
        (
            PlanArgs {
                road: "iso8608:class=Q".into(),
                ..d()
            },
            "--road",
        ),
        (PlanArgs { count: 0, ..d() }, "--count `0`"),
        (
            PlanArgs {
                speed_kmh: -1.0,
                ..d()
            },
            "--speed `-1`",
        ),
        (
            PlanArgs {
                duration: 0.0,
                ..d()
            },
            "--duration `0`",
        ),
    ];
    for (args, expect) in cases {
        let e = error(args);
        assert!(e.contains(expect), "`{e}` does not contain `{expect}`");
    }
}

#[test]
fn runs_are_numbered_mode_fastest_then_seed_then_grid_point() {
    let args = PlanArgs {
        count: 2,
        seed_start: 10,
        modes: "fuzzy,passive".into(),
        grid: vec!["leg.tyre.stiffness=1.5e5,2.5e5".into()],
        shard: Some("1/3".into()),
        ..PlanArgs::default()
    };
    let plan = Plan::new(&args, None, &[]).unwrap();
    assert_eq!(plan.total_runs(), 8);
    assert_eq!(plan.shard_runs(), 3);
    let runs: Vec<_> = plan
        .runs()
        .map(|r| (r.index, r.point, r.seed, r.mode.name()))
        .collect();
    assert_eq!(
        runs,
        [
            (1, 0, 10, "passive"),
            (4, 1, 10, "fuzzy"),
            (7, 1, 11, "passive")
        ]
    );
    assert_eq!(plan.points[1].model.leg.tyre.stiffness, 2.5e5);
}
