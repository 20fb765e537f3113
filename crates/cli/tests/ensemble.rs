//! `kangaroo ensemble` end to end: bad flags exit with code 2 naming the flag, and shards run
//! from the binary merge into the unsharded study's `runs.csv`.

mod common;
use common::{kangaroo, scratch};

#[test]
fn bad_flags_exit_with_code_2_naming_the_flag() {
    let out = scratch("bad");
    let out = out.to_str().unwrap();
    for (flag, value) in [
        ("--shard", "3/2"),
        ("--modes", "passive,skyhok"),
        ("--grid", "leg.tyre.stifness=1,2"),
    ] {
        let o = kangaroo(&[
            "ensemble",
            "--count",
            "1",
            "--duration",
            "0.1",
            flag,
            value,
            "--out",
            out,
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.contains(flag) && err.contains(value), "{err}");
    }
}

#[test]
fn shards_merge_into_the_unsharded_runs() {
    let (all, a, b, merged) = (
        scratch("all"),
        scratch("a"),
        scratch("b"),
        scratch("merged"),
    );
    let common = [
        "ensemble",
        "--count",
        "2",
        "--modes",
        "passive,fuzzy",
        "--duration",
        "0.2",
        "--quiet",
        "--set",
        "solver.method=dopri5",
    ];
    let run = |extra: &[&str]| {
        let o = kangaroo(&[&common[..], extra].concat());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run(&["--out", all.to_str().unwrap()]);
    run(&["--shard", "0/2", "--out", a.to_str().unwrap()]);
    run(&["--shard", "1/2", "--out", b.to_str().unwrap()]);
    let o = kangaroo(&[
        "ensemble",
        "--merge",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["runs.csv", "distribution.csv", "distribution.json"] {
        assert_eq!(
            std::fs::read(all.join(f)).unwrap(),
            std::fs::read(merged.join(f)).unwrap(),
            "{f}"
        );
    }
    for d in [all, a, b, merged] {
        let _ = std::fs::remove_dir_all(d);
    }
}
