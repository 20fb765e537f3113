//! What a first user tripped over: help that left modes out, garbled "expected …" messages,
//! names without a suggestion, a `seed` refused on a road that is not random, values that had
//! to be typed in SI (`3bar` refused, `pam.bias_pressure=3` silently 3 Pa).

mod common;
use common::{kangaroo, scratch, stderr};

#[test]
fn simulate_help_lists_every_mode() {
    let o = kangaroo(&["simulate", "--help"]);
    let help = String::from_utf8_lossy(&o.stdout);
    for m in kangaroo_sim::Mode::EVERY {
        assert!(
            help.contains(&format!("{}: ", m.name())),
            "{} missing:\n{help}",
            m.name()
        );
    }
}

#[test]
fn misspelt_modes_and_systems_suggest_the_nearest_name() {
    let out = scratch("names");
    let out = out.to_str().unwrap();
    let o = kangaroo(&[
        "ensemble",
        "--modes",
        "passive,fuzy",
        "--count",
        "1",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    let m = stderr(&o);
    assert!(
        m.contains("did you mean `fuzzy`") && !m.contains("list of one of"),
        "{m}"
    );
    let o = kangaroo(&["compare", "--systems", "passive,lqr-obsever", "--out", out]);
    assert_eq!(o.status.code(), Some(2));
    let m = stderr(&o);
    assert!(
        m.contains("did you mean `lqr-observer`") && !m.contains("expected `"),
        "{m}"
    );
}

#[test]
fn a_reason_is_not_written_as_what_was_expected() {
    let out = scratch("expected");
    let o = kangaroo(&[
        "--set",
        "control.sample_period=0.005",
        "simulate",
        "--mode",
        "fuzzy",
        "--out",
        out.to_str().unwrap(),
    ]);
    let m = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{m}");
    assert!(
        m.contains("too long") && !m.contains("expected control."),
        "{m}"
    );
    let o = kangaroo(&["--set", "solver.step=-1", "modes"]);
    assert!(stderr(&o).contains("expected a step in"), "{}", stderr(&o));
}

#[test]
fn a_seed_on_a_road_that_is_not_random_is_ignored_with_a_note() {
    let out = scratch("seed");
    let o = kangaroo(&[
        "simulate",
        "--road",
        "sine:seed=3",
        "--duration",
        "0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("`seed` is ignored: a `sine` road is not random"));
}

#[test]
fn values_take_the_unit_a_user_types() {
    let model = |set: &str| {
        let o = kangaroo(&["--set", set, "model", "--format", "json"]);
        assert!(o.status.success(), "{set}: {}", stderr(&o));
        (String::from_utf8_lossy(&o.stdout).into_owned(), stderr(&o))
    };
    assert_eq!(
        model("pam.bias_pressure=3bar").0,
        model("pam.bias_pressure=300000").0
    );
    assert_eq!(
        model("pam.bias_pressure=300kPa").0,
        model("pam.bias_pressure=300000").0
    );
    assert_eq!(
        model("leg.foot.stiffness=26.88kN/m").0,
        model("leg.foot.stiffness=26880").0
    );
    assert_eq!(
        model("leg.femur.length=420mm").0,
        model("leg.femur.length=0.42").0
    );
    let (_, note) = model("pam.bias_pressure=3");
    assert!(
        note.contains("3bar"),
        "an implausible pressure gets a note: {note}"
    );
    let o = kangaroo(&["--set", "leg.foot.stiffness=3bar", "modes"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("pressure"), "{}", stderr(&o));
    let dir = scratch("speed");
    std::fs::create_dir_all(&dir).unwrap();
    let road = |speed: &str, name: &str| {
        let p = dir.join(name);
        let o = kangaroo(&[
            "road",
            "--road",
            "iso8608:class=C",
            "--speed",
            speed,
            "--duration",
            "2",
            "--out",
            p.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{speed}: {}", stderr(&o));
        std::fs::read(p).unwrap()
    };
    assert_eq!(road("60km/h", "a.csv"), road("60", "b.csv"));
}

#[test]
fn a_duration_takes_a_unit_too() {
    let dir = scratch("duration");
    let run = |d: &str| {
        let o = kangaroo(&[
            "simulate",
            "--road",
            "bump",
            "--duration",
            d,
            "--out",
            dir.to_str().unwrap(),
        ]);
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned(),
            stderr(&o),
        )
    };
    let (code, out, err) = run("500ms");
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("simulated 0.5 s"), "{out}");
    let (code, _, err) = run("5kg");
    assert_eq!(code, Some(2));
    assert!(err.contains("unit of mass, not of time"), "{err}");
}
