//! Physics faults stop a run with an error that says when and where, never a silent result.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Model, RunError, Scenario, run};

fn resolve(sets: &[&str]) -> Model {
    Model::resolve(
        None,
        &sets.iter().map(|s| s.to_string()).collect::<Vec<_>>(),
    )
    .unwrap()
}

#[test]
fn a_folding_leg_is_reported_with_time_and_coordinate() {
    // The paper's Eq. 2 reading folds under the body once no bump stop holds it.
    let model = resolve(&[
        "variant.body=free",
        "variant.metatarsal=revolute",
        "leg.stops.stiffness=0",
    ]);
    let sc = Scenario {
        road: RoadSpec::parse("flat").unwrap(),
        duration: 5.0,
        ..Scenario::default()
    };
    match run(&model, &sc, &mut kangaroo_control::Passive) {
        Err(RunError::Diverged { t, coord, .. }) => {
            assert!(t > 0.0 && t < 5.0);
            assert!(coord.starts_with("theta"), "{coord}");
        }
        other => panic!(
            "expected a divergence error, got {:?}",
            other.map(|o| o.trajectory.len())
        ),
    }
}

#[test]
fn an_adaptive_step_below_its_minimum_is_an_error() {
    let model = resolve(&[
        "solver.method=dopri5",
        "solver.min_step=1e-3",
        "solver.max_step=2e-3",
        "solver.rtol=1e-12",
        "solver.atol=1e-14",
    ]);
    let sc = Scenario {
        road: RoadSpec::parse("bump").unwrap(),
        duration: 1.0,
        ..Scenario::default()
    };
    let e = run(&model, &sc, &mut kangaroo_control::Passive).unwrap_err();
    assert!(matches!(e, RunError::StepTooSmall { .. }), "{e}");
    assert!(e.to_string().contains("solver.min_step"));
}

#[test]
fn bump_stop_contacts_and_lift_off_are_counted() {
    let sc = Scenario {
        road: RoadSpec::parse("bump").unwrap(),
        duration: 2.0,
        ..Scenario::default()
    };
    let out = run(&Model::default(), &sc, &mut kangaroo_control::Passive).unwrap();
    let contacts: u64 = out.events.bump_stops.iter().map(|c| c.contacts).sum();
    assert!(
        contacts > 0,
        "the 0.1 m impulse drives a joint to its Table 5 limit"
    );
    assert!(out.events.lift_offs > 0 && out.events.airborne_time_s > 0.0);
    // None on a flat road.
    let flat = Scenario {
        road: RoadSpec::parse("flat").unwrap(),
        ..sc
    };
    let out = run(&Model::default(), &flat, &mut kangaroo_control::Passive).unwrap();
    assert_eq!(
        out.events
            .bump_stops
            .iter()
            .map(|c| c.contacts)
            .sum::<u64>(),
        0
    );
    assert_eq!(out.events.lift_offs, 0);
}
