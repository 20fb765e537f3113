//! Property tests over user input: arbitrary `--set` overrides, model-file text and road specs
//! never panic; each either resolves to a valid model (which then builds its static balance and
//! runs) or gives an error. Inputs that once broke this live in `tests/corpus/` and replay here.
//!
//! `PROPTEST_CASES=1000000 cargo test --release -p kangaroo-sim --test fuzz_inputs` for a long run.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Model, Scenario, run};
use proptest::prelude::*;
use proptest::strategy::ValueTree;

/// Every dotted key of the default model.
fn keys() -> Vec<String> {
    fn walk(v: &toml::Value, path: &str, out: &mut Vec<String>) {
        if let toml::Value::Table(t) = v {
            for (k, v) in t {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                walk(v, &p, out);
            }
        } else {
            out.push(path.to_string());
        }
    }
    let mut out = Vec::new();
    walk(
        &toml::from_str(kangaroo_sim::model::PAPER_MODEL).unwrap(),
        "",
        &mut out,
    );
    out
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| v.to_string()),
        (-1.0e3..1.0e6f64).prop_map(|v| v.to_string()),
        (-5i64..5).prop_map(|v| v.to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("\"vertical\"".to_string()),
        Just("free_x".to_string()),
        Just("revolute".to_string()),
        Just("dopri5".to_string()),
        Just("least_squares".to_string()),
        Just("[1, 2]".to_string()),
        Just("{ a = 1 }".to_string()),
        Just("true".to_string()),
        "[ -~]{0,12}",
    ]
}

fn set() -> impl Strategy<Value = String> {
    let keys = keys();
    let n = keys.len();
    prop_oneof![
        8 => (0..n, value()).prop_map(move |(i, v)| format!("{}={v}", keys[i])),
        1 => "[a-z._=]{0,20}",
        1 => (value(), value()).prop_map(|(a, b)| format!("leg.{a}={b}")),
    ]
}

/// Resolves and, when valid, builds the static balance; a panic anywhere fails the property.
fn exercise_sets(sets: &[String]) {
    if let Ok(model) = Model::resolve(None, sets) {
        let _ = kangaroo_sim::run::build_leg(&model);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn overrides_never_panic(sets in proptest::collection::vec(set(), 0..4)) {
        exercise_sets(&sets);
    }

    #[test]
    fn model_text_never_panics(text in "[\\[\\]a-z_.=0-9 \"\n#-]{0,200}") {
        let _ = Model::resolve(Some(("fuzz.toml", &text)), &[]);
    }

    #[test]
    fn road_specs_never_panic(spec in "(flat|sine|sweep|bump|pothole|step|iso8608|measured|x)(:[a-z_0-9]{0,9}=[-0-9.eEa-zA-H]{0,8}(,[a-z_0-9]{0,9}=[-0-9.eEa-z]{0,8}){0,3})?",
                              speed in -1.0..60.0f64) {
        if let Ok(spec) = RoadSpec::parse(&spec)
            && let Ok(road) = spec.build_for(speed, 0.2)
        {
            for t in [0.0, 0.05, 0.1, 0.2, 1.0] {
                let _ = road.sample(t);
            }
        }
    }
}

#[test]
fn valid_overrides_run_without_panicking() {
    // A few hundred random, valid-looking models run for 20 ms each.
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strat = proptest::collection::vec(set(), 1..3);
    let mut ran = 0;
    for _ in 0..600 {
        let sets = strat.new_tree(&mut runner).unwrap().current();
        if let Ok(model) = Model::resolve(None, &sets) {
            let sc = Scenario {
                road: RoadSpec::parse("bump:height=0.05,start=0").unwrap(),
                duration: 0.02,
                ..Scenario::default()
            };
            let _ = run(&model, &sc, &mut kangaroo_control::Passive);
            ran += 1;
        }
    }
    assert!(ran >= 10, "too few valid models ({ran}) to mean anything");
}

#[test]
fn corpus_replays() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        match path.extension().and_then(|e| e.to_str()) {
            Some("set") => exercise_sets(&text.lines().map(str::to_string).collect::<Vec<_>>()),
            Some("toml") => {
                let _ = Model::resolve(Some(("corpus", &text)), &[]);
            }
            Some("road") => {
                for line in text.lines() {
                    if let Ok(spec) = RoadSpec::parse(line) {
                        let _ = spec.build_for(10.0, 0.1).map(|r| r.sample(0.05));
                    }
                }
            }
            _ => continue,
        }
        n += 1;
    }
    assert!(n >= 3, "corpus in {} holds {n} cases", dir.display());
}
