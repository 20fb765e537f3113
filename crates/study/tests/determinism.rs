//! A study's files do not depend on the thread count, and shards merge into exactly the
//! files of the unsharded study.

use kangaroo_study::{Plan, PlanArgs, Quiet, StudyError, merge, run_study};
use std::path::{Path, PathBuf};

/// The files that must be identical (`timing.csv` holds wall times and is left out).
const FILES: [&str; 4] = [
    "runs.csv",
    "distribution.csv",
    "distribution.json",
    "plan.json",
];

fn args(shard: Option<&str>) -> PlanArgs {
    PlanArgs {
        count: 3,
        seed_start: 7,
        modes: "passive,pid".into(),
        grid: vec!["leg.tyre.stiffness=150000,250000".into()],
        duration: 0.3,
        shard: shard.map(String::from),
        ..PlanArgs::default()
    }
}

fn sets() -> Vec<String> {
    vec!["solver.method=dopri5".into()]
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("kangaroo-study-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn study(dir: &Path, shard: Option<&str>, threads: usize) {
    let plan = Plan::new(&args(shard), None, &sets()).unwrap();
    let done = run_study(&plan, dir, threads, &Quiet).unwrap();
    assert_eq!(done.failed, 0);
}

fn assert_same(a: &Path, b: &Path) {
    for f in FILES {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            x == y,
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

#[test]
fn same_bytes_with_one_or_two_threads_and_sharded_then_merged() {
    let one = scratch("one");
    let two = scratch("two");
    study(&one, None, 1);
    study(&two, None, 2);
    assert_same(&one, &two);
    let runs = std::fs::read_to_string(one.join("runs.csv")).unwrap();
    assert_eq!(runs.lines().count(), 1 + 3 * 2 * 2);
    assert!(runs.starts_with("run,seed,mode,leg.tyre.stiffness,status,body_acc_rms_mps2"));
    assert!(
        runs.lines()
            .nth(1)
            .unwrap()
            .starts_with("0,7,passive,150000,ok,")
    );

    let shards: Vec<PathBuf> = (0..3).map(|i| scratch(&format!("shard{i}"))).collect();
    for (i, d) in shards.iter().enumerate() {
        study(d, Some(&format!("{i}/3")), 1);
    }
    let merged = scratch("merged");
    // Any order of the shard directories gives the same result.
    let order = [shards[2].clone(), shards[0].clone(), shards[1].clone()];
    assert_eq!(merge(&order, &merged).unwrap().runs, 12);
    assert_same(&one, &merged);

    // A missing shard or a shard of another study is refused.
    let e = merge(&shards[..2], &scratch("partial")).unwrap_err();
    assert!(
        matches!(e, StudyError::Merge { .. }) && e.to_string().contains("2/3 is missing"),
        "{e}"
    );
    let e = merge(&[one.clone(), shards[0].clone()], &scratch("mixed")).unwrap_err();
    assert!(e.to_string().contains("differs"), "{e}");
    for d in shards.iter().chain([&one, &two, &merged]) {
        let _ = std::fs::remove_dir_all(d);
    }
}
