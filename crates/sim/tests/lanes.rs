//! Runs in lanes are the scalar runs bit for bit: every mode, several variants, roads that
//! reach the bump stops, a run that fails beside runs that do not, and the solvers that are
//! not batched (dopri5) made alone; groups of every size (pairs are two lanes, a single run is
//! made alone).

use kangaroo_mechanics::Variant;
use kangaroo_mechanics::{BodyGuide, Metatarsal, StopLawKind, WheelGuide};
use kangaroo_road::RoadSpec;
use kangaroo_sim::Method;
use kangaroo_sim::{LaneRun, run_lanes};
use kangaroo_sim::{Mode, Model, Scenario, run};

fn scenario(road: &str, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        speed_kmh: 60.0,
        duration,
        record_every: 1,
    }
}

/// Every run of `cases` made alone and in lanes; the outputs (trajectory, events, metrics,
/// counters, or the error) must print the same, i.e. be the same bits.
fn check(
    cases: &[(Model, Scenario, Mode)],
) -> Vec<Result<kangaroo_sim::RunOutput, kangaroo_sim::RunError>> {
    let mut ctls: Vec<_> = cases
        .iter()
        .map(|(m, _, mode)| mode.controller(m).unwrap())
        .collect();
    let lanes = run_lanes(
        cases
            .iter()
            .zip(&mut ctls)
            .map(|((model, scenario, _), c)| LaneRun {
                model,
                scenario,
                controller: c.as_mut(),
                start: None,
            })
            .collect(),
    );
    for ((m, sc, mode), lane) in cases.iter().zip(&lanes) {
        let alone = run(m, sc, mode.controller(m).unwrap().as_mut());
        assert_eq!(
            format!("{alone:?}"),
            format!("{lane:?}"),
            "{mode:?} on {} in {:?}",
            sc.road,
            m.variant
        );
    }
    lanes
}

fn model(variant: Variant) -> Model {
    let mut m = Model {
        variant,
        ..Model::default()
    };
    m.solver.step = 1e-3;
    m
}

#[test]
fn every_mode_in_lanes_is_its_scalar_run() {
    let m = model(Variant::default());
    let mut cases = Vec::new();
    for seed in 1..=5 {
        for mode in Mode::EVERY {
            let road = format!("iso8608:class=D,seed={seed}");
            cases.push((m.clone(), scenario(&road, 0.5), mode));
        }
    }
    check(&cases);
}

/// The modes that look ahead read the road ahead of their own lane's tyre, each lane its
/// scalar run bit for bit.
#[test]
fn look_ahead_modes_in_lanes_are_their_scalar_runs() {
    let mut m = model(Variant::default());
    m.preview.distance_m = 0.5;
    let mut cases = Vec::new();
    for seed in 1..=3 {
        let road = format!("iso8608:class=D,seed={seed}");
        for mode in [Mode::PreviewLqr, Mode::Mpc] {
            cases.push((m.clone(), scenario(&road, 0.3), mode));
        }
    }
    check(&cases);
}

/// Valve-fed muscles (`pam.dynamics = "valve"`) carry their chambers, spools, loops and
/// reservoir in the lanes, each lane its scalar run bit for bit; an ideal pressure beside.
#[test]
fn valve_fed_and_ideal_muscles_in_lanes_are_their_scalar_runs() {
    let mut valve = model(Variant::default());
    valve.pam.dynamics = kangaroo_sim::PamDynamics::Valve;
    // The valves' fastest rate, 3.0e3 1/s, needs a step under 0.91 ms.
    valve.solver.step = 5e-4;
    let mut ideal = valve.clone();
    ideal.pam.dynamics = kangaroo_sim::PamDynamics::Ideal;
    let mut cases = Vec::new();
    for seed in 1..=3 {
        let road = format!("iso8608:class=D,seed={seed}");
        for mode in [Mode::Lqr, Mode::Pid, Mode::Bias, Mode::Fuzzy] {
            cases.push((valve.clone(), scenario(&road, 0.5), mode));
        }
    }
    cases.push((ideal, scenario("iso8608:class=D,seed=1", 0.5), Mode::Pid));
    let outputs = check(&cases);
    let supply_min = outputs[0]
        .as_ref()
        .unwrap()
        .metrics
        .get("supply_pressure_min_pa")
        .unwrap();
    assert!(supply_min < valve.pam.supply.pressure, "{supply_min}");
}

#[test]
fn variants_stop_contacts_and_failures_in_lanes_are_their_scalar_runs() {
    let free = Variant {
        body: BodyGuide::VerticalPitch,
        wheel: WheelGuide::FreeX,
        metatarsal: Metatarsal::Revolute,
    };
    let mut impact = model(Variant::default());
    impact.leg.stops.law = StopLawKind::Impact;
    let mut cases = Vec::new();
    for v in [Variant::PAPER, free, Variant::BALANCE] {
        for seed in 1..=3 {
            for mode in [Mode::Passive, Mode::Pid] {
                let road = format!("iso8608:class=E,seed={seed}");
                cases.push((model(v), scenario(&road, 0.4), mode));
            }
        }
    }
    // Stops reached (both laws), and a bump that throws the leg beyond what it can take,
    // beside runs that go on.
    for (m, road) in [
        (impact.clone(), "bump:height=0.08"),
        (model(Variant::default()), "bump:height=0.08"),
        (impact.clone(), "bump:height=0.6"),
        (impact, "iso8608:class=D,seed=9"),
    ] {
        for mode in [Mode::Passive, Mode::Fuzzy] {
            cases.push((m.clone(), scenario(road, 1.5), mode));
        }
    }
    let mut adaptive = model(Variant::default());
    adaptive.solver.method = Method::Dopri5;
    cases.push((adaptive, scenario("iso8608:class=D", 0.3), Mode::Pid));
    let out = check(&cases);
    // The cases reach what they are meant to: stop contacts, and a run that fails.
    let contacts = |r: &Result<kangaroo_sim::RunOutput, _>| {
        r.as_ref()
            .map_or(0.0, |o| o.metrics.get("bump_stop_contacts").unwrap_or(0.0))
    };
    assert!(
        out.iter().any(|r| contacts(r) > 0.0),
        "no run reached a stop"
    );
    assert!(out.iter().any(|r| r.is_err()), "no run failed");
    assert!(out.iter().filter(|r| r.is_ok()).count() > out.len() / 2);
}

/// Models of one structure and their own parameters (masses, inertia, springs, dampers, tyre,
/// stops, muscles' bias pressure, a controller gain) share lanes: each lane is its model's
/// scalar run.
#[test]
fn models_of_other_parameters_in_lanes_are_their_scalar_runs() {
    let mut cases = Vec::new();
    for k in 0..8 {
        let mut m = model(Variant::default());
        let s = 1.0 + 0.05 * k as f64;
        m.leg.body.mass *= s;
        m.leg.tibia.inertia *= 2.0 - s;
        m.leg.calf.stiffness *= s;
        m.leg.thigh.damping *= 2.0 - s;
        m.leg.tyre.stiffness *= s;
        m.leg.tyre.damping = 50.0 * k as f64 + 1.0;
        m.leg.stops.stiffness *= s;
        m.pam.bias_pressure *= 2.0 - s;
        m.pid.foot.kp *= s;
        let road = format!("iso8608:class=E,seed={}", k % 3 + 1);
        cases.push((m, scenario(&road, 0.5), [Mode::Passive, Mode::Pid][k % 2]));
    }
    check(&cases);
}

#[test]
fn a_pair_in_two_lanes_three_in_four_and_a_single_run_alone_are_their_scalar_runs() {
    let m = model(Variant::default());
    for n in 1..=3 {
        let cases: Vec<_> = (1..=n)
            .map(|seed| {
                let road = format!("iso8608:class=D,seed={seed}");
                (m.clone(), scenario(&road, 0.5), Mode::Pid)
            })
            .collect();
        check(&cases);
    }
}

/// Runs of different lengths, from a start off rest and ended early by their `done`, share
/// one group of lanes: each is its scalar run from the same start (`run_on_road_from`).
#[test]
fn runs_of_different_lengths_and_starts_in_one_group_are_their_scalar_runs() {
    use kangaroo_sim::{RunStart, run_on_road_from};
    use kangaroo_sim::{build_leg, build_road};
    let m = model(Variant::default());
    let dof = build_leg(&m).unwrap().0.system.dof();
    // (duration, offset, end after this time): a shorter run, two from an offset, one ended
    // by its `done`.
    let mut offset = vec![0.0; 2 * dof];
    offset[0] = 2e-3;
    offset[dof] = -0.05;
    let runs: Vec<(f64, Vec<f64>, f64)> = vec![
        (0.5, Vec::new(), f64::INFINITY),
        (0.3, offset.clone(), f64::INFINITY),
        (0.5, offset, 0.21),
        (0.4, Vec::new(), 0.105),
    ];
    let scenarios: Vec<Scenario> = (0..runs.len())
        .map(|i| scenario(&format!("iso8608:class=D,seed={}", i + 1), runs[i].0))
        .collect();
    let outputs = |lanes: bool| {
        let mut ctls: Vec<_> = runs
            .iter()
            .map(|_| Mode::Fuzzy.controller(&m).unwrap())
            .collect();
        let mut dones: Vec<_> = runs
            .iter()
            .map(|&(_, _, end)| move |t: f64, _: &_| t >= end)
            .collect();
        let starts = runs
            .iter()
            .zip(&mut dones)
            .map(|((_, offset, _), done)| RunStart { offset, done });
        if lanes {
            let lanes: Vec<LaneRun> = scenarios
                .iter()
                .zip(&mut ctls)
                .zip(starts)
                .map(|((scenario, c), start)| LaneRun {
                    model: &m,
                    scenario,
                    controller: c.as_mut(),
                    start: Some(start),
                })
                .collect();
            return run_lanes(lanes)
                .into_iter()
                .map(|r| format!("{r:?}"))
                .collect::<Vec<_>>();
        }
        scenarios
            .iter()
            .zip(&mut ctls)
            .zip(starts)
            .map(|((sc, c), start)| {
                let road = build_road(&m, sc).unwrap();
                format!(
                    "{:?}",
                    run_on_road_from(&m, sc, road.as_ref(), c.as_mut(), start)
                )
            })
            .collect()
    };
    let (alone, lanes) = (outputs(false), outputs(true));
    for (i, (a, l)) in alone.iter().zip(&lanes).enumerate() {
        assert!(a.starts_with("Ok("), "run {i}: {a}");
        assert_eq!(a, l, "run {i}");
    }
    // The runs did end at their own times: the one ended at 0.105 s recorded about a fifth of
    // the 0.5 s run's rows, the 0.3 s one about three fifths.
    let ratio = |i: usize| alone[i].len() as f64 / alone[0].len() as f64;
    assert!(
        ratio(3) < 0.3 && (0.45..0.75).contains(&ratio(1)),
        "{} {}",
        ratio(3),
        ratio(1)
    );
}

/// With instant valves a controller's update changes the mechanics (the commanded pressures
/// are the muscles'), so a sample's first stage is evaluated again unless the commands stayed
/// as they were; a lane's counters are still its run's made alone, whatever its partners did.
#[test]
fn instant_valves_in_lanes_are_their_scalar_runs_counters_included() {
    let mut m = model(Variant::default());
    m.pam.pressure_time_constant = 0.0;
    let mut cases = Vec::new();
    for (seed, mode) in [
        (1, Mode::Fuzzy),
        (2, Mode::Pid),
        (3, Mode::Skyhook),
        (4, Mode::Bias),
    ] {
        let road = format!("iso8608:class=D,seed={seed}");
        cases.push((m.clone(), scenario(&road, 0.4), mode));
    }
    let out = check(&cases);
    let rhs = |i: usize| out[i].as_ref().unwrap().stats.rhs_evaluations;
    // The bias holds its commands: every sample's first stage reused, where the fuzzy
    // controller's changing commands had the group evaluate it again.
    assert!(rhs(3) < rhs(0), "bias {} against fuzzy {}", rhs(3), rhs(0));
}
