//! Known-answer tests of the Mamdani engine on a small two-input system.

use kangaroo_control::{
    Connective, ControlError, Defuzz, Mamdani, MamdaniSpec, MembershipFn, Rule, Term, Variable,
};

fn tri(name: &str, a: f64, b: f64, c: f64) -> Term {
    Term {
        name: name.into(),
        mf: MembershipFn::Triangular { a, b, c },
    }
}

fn var(name: &str) -> Variable {
    // low falls from 1 at 0 to 0 at 10; high rises from 0 at 0 to 1 at 10.
    Variable {
        name: name.into(),
        range: [0.0, 10.0],
        terms: vec![tri("low", 0.0, 0.0, 10.0), tri("high", 0.0, 10.0, 10.0)],
    }
}

/// Rule 1: x1 low AND x2 low → y small; rule 2: x1 high OR x2 high → y large.
fn tipper_like(resolution: usize, defuzz: Defuzz) -> Mamdani {
    let mut spec = MamdaniSpec::new("two_input");
    spec.inputs = vec![var("x1"), var("x2")];
    let mut y = var("y");
    y.terms = vec![tri("small", 0.0, 0.0, 10.0), tri("large", 0.0, 10.0, 10.0)];
    spec.outputs = vec![y];
    spec.rules = vec![
        Rule::and(&[1, 1], &[1]),
        Rule {
            connective: Connective::Or,
            ..Rule::and(&[2, 2], &[2])
        },
    ];
    spec.resolution = resolution;
    spec.defuzz = defuzz;
    Mamdani::new(spec).unwrap()
}

fn eval(m: &mut Mamdani, x: [f64; 2]) -> f64 {
    let mut y = [0.0];
    m.evaluate(&x, &mut y).unwrap();
    y[0]
}

// At (x1, x2) = (3, 4): low = 0.7, 0.6 and high = 0.3, 0.4, so rule 1 fires min(0.7, 0.6) = 0.6
// and rule 2 fires max(0.3, 0.4) = 0.4. With min implication and max aggregation:
//   μ(y) = 0.6 on [0, 4], 1 − y/10 on [4, 6], 0.4 on [6, 10].
// Area  A = 0.6·4 + ∫₄⁶ (1 − y/10) dy + 0.4·4 = 2.4 + 1 + 1.6 = 5.
// Moment M = 0.6·8 + ∫₄⁶ (y − y²/10) dy + 0.4·(100 − 36)/2 = 4.8 + (10 − 152/30) + 12.8.
// Centroid = M / A = 4.50667 (continuous). The 101-point sum differs by O(h) with h = 0.1.
const CENTROID: f64 = (4.8 + (10.0 - 152.0 / 30.0) + 12.8) / 5.0;

#[test]
fn centroid_matches_hand_computation() {
    let y = eval(&mut tipper_like(101, Defuzz::Centroid), [3.0, 4.0]);
    assert!((y - CENTROID).abs() < 1e-2, "{y} vs {CENTROID}");
    let fine = eval(&mut tipper_like(100_001, Defuzz::Centroid), [3.0, 4.0]);
    assert!((fine - CENTROID).abs() < 1e-4, "{fine} vs {CENTROID}");
}

// Bisector: half the area (2.5) is reached at 4 + d with 0.6 d − 0.05 d² = 0.1, d = 6 − √34.
// Maximum 0.6 on [0, 4]: mean 2, smallest |y| 0, largest 4.
#[test]
fn other_defuzzifiers_match_hand_computation() {
    let bis = 4.0 + 6.0 - 34f64.sqrt();
    let cases = [
        (Defuzz::Bisector, bis, 0.1),
        (Defuzz::MeanOfMaximum, 2.0, 0.06),
        (Defuzz::SmallestOfMaximum, 0.0, 1e-12),
        (Defuzz::LargestOfMaximum, 4.0, 0.1),
    ];
    for (d, want, tol) in cases {
        let y = eval(&mut tipper_like(101, d), [3.0, 4.0]);
        assert!((y - want).abs() <= tol, "{d:?}: {y} vs {want}");
    }
}

// NOT and don't care: "if x1 is NOT low then y small" at x1 = 3 fires 0.3, so μ(y) = 0.3 on
// [0, 7] and 1 − y/10 on [7, 10]: A = 2.1 + 0.45 = 2.55, M = 7.35 + (51/2 − 657/30) = 10.95.
#[test]
fn negated_and_dont_care_antecedents() {
    let mut spec = tipper_like(100_001, Defuzz::Centroid).spec().clone();
    spec.rules = vec![Rule::and(&[-1, 0], &[1])];
    let mut m = Mamdani::new(spec).unwrap();
    let y = eval(&mut m, [3.0, 9.0]);
    assert!((y - 10.95 / 2.55).abs() < 1e-4, "{y}");
}

#[test]
fn inputs_outside_the_universe_are_clamped() {
    let mut m = tipper_like(101, Defuzz::Centroid);
    assert_eq!(eval(&mut m, [-5.0, 4.0]), eval(&mut m, [0.0, 4.0]));
    assert_eq!(eval(&mut m, [3.0, 1e9]), eval(&mut m, [3.0, 10.0]));
    assert_eq!(
        eval(&mut m, [f64::NEG_INFINITY, 4.0]),
        eval(&mut m, [0.0, 4.0])
    );
}

#[test]
fn no_rule_firing_gives_the_midpoint_not_nan() {
    let mut spec = tipper_like(101, Defuzz::Centroid).spec().clone();
    spec.inputs[0].terms[0] = tri("low", 0.0, 0.0, 5.0);
    spec.rules = vec![Rule::and(&[1, 0], &[1])];
    for d in [
        Defuzz::Centroid,
        Defuzz::Bisector,
        Defuzz::MeanOfMaximum,
        Defuzz::LargestOfMaximum,
    ] {
        let mut m = Mamdani::new(MamdaniSpec {
            defuzz: d,
            ..spec.clone()
        })
        .unwrap();
        assert_eq!(eval(&mut m, [8.0, 0.0]), 5.0, "{d:?}");
    }
}

#[test]
fn nan_input_and_wrong_lengths_are_errors() {
    let mut m = tipper_like(101, Defuzz::Centroid);
    let mut y = [0.0];
    assert!(m.evaluate(&[f64::NAN, 1.0], &mut y).is_err());
    assert!(m.evaluate(&[1.0], &mut y).is_err());
    assert!(m.evaluate(&[1.0, 2.0], &mut [0.0, 0.0]).is_err());
}

fn message(spec: MamdaniSpec) -> String {
    match Mamdani::new(spec) {
        Err(e @ ControlError::Invalid { .. }) => e.to_string(),
        other => panic!("expected a validation error, got {other:?}"),
    }
}

#[test]
fn validation_errors_name_the_offender() {
    let good = tipper_like(101, Defuzz::Centroid).spec().clone();
    let mut s = good.clone();
    s.inputs[1].terms[1].mf = MembershipFn::Gaussian {
        sigma: -1.0,
        c: 0.0,
    };
    let m = message(s);
    assert!(
        m.contains("input 'x2' MF 'high'") && m.contains("sigma > 0"),
        "{m}"
    );
    let mut s = good.clone();
    s.outputs[0].range = [10.0, 0.0];
    assert!(message(s).contains("output 'y' range"));
    let mut s = good.clone();
    s.rules[1].consequents = vec![3];
    let m = message(s);
    assert!(
        m.contains("rule 2 consequent for output 'y'") && m.contains("= 3"),
        "{m}"
    );
    let mut s = good.clone();
    s.rules[0].weight = 1.5;
    assert!(message(s).contains("rule 1 weight"));
    let mut s = good;
    s.resolution = 1;
    assert!(message(s).contains("resolution"));
}
