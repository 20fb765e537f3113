//! The half car through the model file and a run: `[vehicle]` selects it, the quarter commands
//! refuse it, a run on a random road gives the vehicle's metrics, and bad vehicle data is an
//! error naming its key.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Model, Scenario, Seat, build_leg, build_vehicle, run_vehicle};

fn half_car(sets: &[&str]) -> Result<Model, kangaroo_sim::ModelError> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Model::resolve_vehicle(None, &sets, true)
}

#[test]
fn the_embedded_half_car_is_the_mechanics_default_and_balances_level() {
    let model = half_car(&[]).unwrap();
    let v = model.vehicle.clone().unwrap();
    let p = v.params(&model.leg).unwrap();
    let d = kangaroo_mechanics::HalfCarParams::kangaroo();
    assert_eq!(
        p, d,
        "models/half-car.toml and HalfCarParams::kangaroo() differ"
    );
    let build = build_vehicle(&model).unwrap();
    assert!(build.balance.residual.iter().all(|r| r.abs() < 1e-8));
    // The tyres carry the body and the legs, split by the CG.
    let [f, r] = build.preloads.tyre_forces();
    let legs = 2.0 * (6.0 + 8.0 + 4.0 + 40.0) * 9.81;
    assert!(((f + r) - (900.0 * 9.81 + legs)).abs() < 1e-6, "{f} + {r}");
    assert!(f > r);
}

#[test]
fn a_model_file_with_a_vehicle_section_selects_the_half_car_and_the_leg_refuses_it() {
    let m = Model::resolve(Some(("car.toml", "[vehicle]\nbody_mass = 1000.0\n")), &[]).unwrap();
    assert_eq!(m.vehicle.as_ref().unwrap().body_mass, 1000.0);
    let e = build_leg(&m).unwrap_err().to_string();
    assert!(e.contains("vehicle") && e.contains("vehicle-study"), "{e}");
    // Without one, the quarter leg as before.
    assert!(Model::resolve(None, &[]).unwrap().vehicle.is_none());
}

#[test]
fn bad_vehicle_data_is_an_error_naming_the_key() {
    for (set, key) in [
        ("vehicle.cg_to_front_m=3.0", "vehicle.cg_to_front_m"),
        ("vehicle.cg_to_front_m=-0.1", "vehicle.cg_to_front_m"),
        ("vehicle.pitch_inertia=-5", "vehicle.pitch_inertia"),
        ("vehicle.body_mass=nan", "vehicle.body_mass"),
        ("vehicle.wheelbase_m=0", "vehicle.wheelbase_m"),
        ("vehicle.rear.kind=conventional", ""),
        ("vehicle.rear.kind=strut", "vehicle.rear.kind"),
        // Checked on a kangaroo corner too, so that the model reads back.
        ("vehicle.front.stiffness=-1", "vehicle.front.stiffness"),
    ] {
        match half_car(&[set]) {
            Ok(_) => assert!(key.is_empty(), "{set} was accepted"),
            Err(e) => {
                let e = e.to_string();
                assert!(!key.is_empty() && e.contains(key), "{set}: {e}");
            }
        }
    }
    // A conventional corner's rates are checked once it is one.
    let e = half_car(&[
        "vehicle.rear.kind=conventional",
        "vehicle.rear.stiffness=-1",
    ])
    .unwrap_err()
    .to_string();
    assert!(e.contains("vehicle.rear.stiffness"), "{e}");
    // A tyre too soft to carry its share.
    let m = half_car(&["leg.tyre.stiffness=30000"]).unwrap();
    let e = build_vehicle(&m).unwrap_err().to_string();
    assert!(
        e.contains("`leg.tyre.stiffness`")
            && e.contains("front tyre")
            && e.contains("tyre stiffness"),
        "{e}"
    );
    // A corner's own tyre is named as such.
    let m = half_car(&["vehicle.rear.leg.tyre.stiffness=30000"]).unwrap();
    let e = build_vehicle(&m).unwrap_err().to_string();
    assert!(
        e.contains("`vehicle.rear.leg.tyre.stiffness`") && e.contains("rear tyre"),
        "{e}"
    );
}

#[test]
fn a_run_on_a_random_road_gives_the_vehicles_metrics() {
    let model = half_car(&["solver.step=0.001"]).unwrap();
    let scenario = Scenario {
        road: RoadSpec::parse("iso8608:class=C,band=paper,seed=3").unwrap(),
        speed_kmh: 60.0,
        duration: 3.0,
        record_every: 10,
    };
    let run = run_vehicle(
        &model,
        &scenario,
        Seat::default(),
        kangaroo_sim::VehicleMode::Passive,
    )
    .unwrap();
    for (k, v) in &run.metrics {
        eprintln!("{k:>34} {v:.5}");
    }
    let get = |k: &str| run.metric(k).unwrap();
    assert!(get("body_acc_wk_rms_mps2") > 0.05);
    assert!(get("pitch_acc_we_rms_radps2") > 0.01);
    // The seat ahead of and above the CG feels pitch too: fore-aft from the seat height.
    assert!(get("seat_fore_aft_wd_rms_mps2") > 0.0);
    assert!(
        get("front_dynamic_tyre_load_rms_n") > 10.0 && get("rear_dynamic_tyre_load_rms_n") > 10.0
    );
    assert_eq!(run.rows.len(), 301);
    // The rear wheel meets what the front met a wheelbase earlier.
    let lead = 2.6 / (60.0 / 3.6);
    let at = |t: f64| {
        run.rows
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
            .unwrap()
    };
    let (a, b) = (at(0.5), at(0.5 + lead));
    assert!((a.road_z_m[0] - b.road_z_m[1]).abs() < 2e-3, "{a:?} {b:?}");
}

fn scenario(road: &str, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        speed_kmh: 60.0,
        duration,
        record_every: 10,
    }
}

#[test]
fn the_linearised_half_car_rises_with_its_road_and_the_preview_lowers_its_cost() {
    use kangaroo_sim::{VehicleLinear, VehicleMode, VehiclePlant, VehicleRegulator};
    // Two struts, their wheels' mass at the wheel centres, and the CG at the wheel centres'
    // height: a pitched body then shifts no weight between the axles, and the road's static
    // solution is the rigid shift alone.
    let struts = half_car(&[
        "vehicle.cg_height_m=0",
        "vehicle.front.kind=conventional",
        "vehicle.rear.kind=conventional",
    ])
    .unwrap();
    let build = build_vehicle(&struts).unwrap();
    let road = RoadSpec::parse("flat").unwrap().build(60.0 / 3.6).unwrap();
    let lead = 2.6 / (60.0 / 3.6);
    let mut plant = VehiclePlant::new(&build.car, road.as_ref(), lead).with_actuators(0.03);
    let lin = VehicleLinear::of(&mut plant, Seat::default()).unwrap();
    // A road height is a rigid shift: the body at the CG rises by (b z_f + a z_r)/L and pitches
    // by (z_f − z_r)/L; the legs keep their posture and the forces stay.
    let (a, b, l) = (1.17, 1.43, 2.6);
    let names: Vec<&str> = build
        .car
        .system
        .independent()
        .iter()
        .map(|&k| build.car.system.coords[k].name.as_str())
        .collect();
    for (j, name) in names.iter().enumerate() {
        let want = match *name {
            "z_body" => [b / l, a / l],
            "pitch" => [1.0 / l, -1.0 / l],
            _ => [0.0, 0.0],
        };
        for (w, want) in want.iter().enumerate() {
            assert!((lin.t[(j, w)] - want).abs() < 1e-6, "{name} {w}: {}", lin.t);
        }
    }
    assert!(lin.t.rows(names.len(), lin.nx() - names.len()).amax() < 1e-6);
    // The regulator of the paper's legs.
    let model = half_car(&[]).unwrap();
    let build = build_vehicle(&model).unwrap();
    let mut plant = VehiclePlant::new(&build.car, road.as_ref(), lead).with_actuators(0.03);
    let lqr = VehicleRegulator::design(
        &model,
        &build,
        &mut plant,
        VehicleMode::Lqr,
        Seat::default(),
    )
    .unwrap();
    let pre = VehicleRegulator::design(
        &model,
        &build,
        &mut plant,
        VehicleMode::PreviewLqr,
        Seat::default(),
    )
    .unwrap();
    assert_eq!(lqr.preview_samples(), 0);
    assert_eq!(pre.preview_samples(), (lead / 1e-3).floor() as usize);
    assert!(
        (&lqr.k - &pre.k).amax() < 1e-9 * lqr.k.amax(),
        "the preview leaves the feedback as it is"
    );
    assert!(
        pre.previewed_cost < 0.9 * pre.blind_cost,
        "{} {}",
        pre.previewed_cost,
        pre.blind_cost
    );
    // A kangaroo corner's muscles are limited to their range at rest.
    assert!(
        pre.range
            .iter()
            .all(|r| r[0] < 0.0 && r[1] > 0.0 && r[1].is_finite())
    );
}

#[test]
fn the_regulated_half_car_rests_on_a_flat_road_and_the_preview_helps_the_rear() {
    use kangaroo_sim::VehicleMode;
    let model = half_car(&["solver.step=0.001"]).unwrap();
    let flat = run_vehicle(
        &model,
        &scenario("flat", 2.0),
        Seat::default(),
        VehicleMode::Lqr,
    )
    .unwrap();
    assert!(
        flat.rows
            .iter()
            .all(|r| r.body_z_m.abs() < 1e-9 && r.pitch_rad.abs() < 1e-9),
        "the regulated half car drifts at rest"
    );
    assert!(flat.metric("actuator_force_peak_n").unwrap() < 1e-6);
    let road = "iso8608:class=C,fade=0.5,seed=3";
    let run = |mode| run_vehicle(&model, &scenario(road, 4.0), Seat::default(), mode).unwrap();
    let (passive, lqr, pre) = (
        run(VehicleMode::Passive),
        run(VehicleMode::Lqr),
        run(VehicleMode::PreviewLqr),
    );
    let m = |r: &kangaroo_sim::VehicleRun, k: &str| r.metric(k).unwrap();
    assert_eq!(passive.metric("actuator_force_rms_n"), None);
    assert!(m(&lqr, "seat_acc_wk_rms_mps2") < 0.9 * m(&passive, "seat_acc_wk_rms_mps2"));
    assert!(
        m(&pre, "rear_dynamic_tyre_load_rms_n") < 0.9 * m(&lqr, "rear_dynamic_tyre_load_rms_n"),
        "the preview does not help the rear tyre"
    );
    assert!(m(&pre, "pitch_acc_we_rms_radps2") < m(&lqr, "pitch_acc_we_rms_radps2"));
    assert!(
        m(&pre, "actuator_force_peak_n") <= 823.7,
        "a muscle beyond its range"
    );
    let e = VehicleMode::of(kangaroo_sim::Mode::Mpc)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--mode") && e.contains("preview-lqr"), "{e}");
}

#[test]
fn the_wheelbase_filters_the_bounce_and_the_pitch_of_a_half_car_whose_ends_decouple() {
    // Two equal struts under a body with its CG mid-wheelbase and a dynamic index of 1: each
    // end is a quarter car of half the body, so the heave is |cos(ωτ/2)| times an end's
    // response and the pitch |sin(ωτ/2)| times it over the half wheelbase.
    let (l, mass) = (2.6, 900.0);
    let model = half_car(&[
        "vehicle.front.kind=conventional",
        "vehicle.rear.kind=conventional",
        "vehicle.cg_to_front_m=1.3",
        "vehicle.cg_height_m=0",
        &format!("vehicle.pitch_inertia={}", mass * 1.3 * 1.3),
    ])
    .unwrap();
    let v = 60.0 / 3.6;
    let tau = l / v;
    let null_heave = 1.0 / (2.0 * tau);
    let null_pitch = 1.0 / tau;
    let freqs = [0.01, null_heave, null_pitch, 1.3, 7.0];
    let rows = kangaroo_sim::vehicle_response(&model, v, Seat::default(), &freqs).unwrap();
    let col = |i: usize, name: &str| {
        rows[i].0[kangaroo_sim::VEHICLE_RESPONSE_COLUMNS
            .iter()
            .position(|c| *c == name)
            .unwrap()]
    };
    // At rest the body follows the road.
    assert!(
        (col(0, "heave_m_per_m") - 1.0).abs() < 1e-3,
        "{}",
        col(0, "heave_m_per_m")
    );
    assert!(
        col(1, "heave_m_per_m") < 1e-9,
        "heave at its null: {}",
        col(1, "heave_m_per_m")
    );
    assert!(
        col(2, "pitch_rad_per_m") < 1e-9,
        "pitch at its null: {}",
        col(2, "pitch_rad_per_m")
    );
    for i in [3, 4] {
        let w = std::f64::consts::TAU * freqs[i];
        // Each end's own response, the same at both ends: the front road alone moves the body
        // by half of it at the CG.
        let end = 2.0 * col(i, "heave_front_road_m_per_m");
        assert!((col(i, "heave_rear_road_m_per_m") * 2.0 - end).abs() < 1e-9 * end);
        let heave = end * (w * tau / 2.0).cos().abs();
        let pitch = end * (w * tau / 2.0).sin().abs() / (l / 2.0);
        assert!((col(i, "heave_m_per_m") - heave).abs() < 1e-9 * end, "{i}");
        assert!(
            (col(i, "pitch_rad_per_m") - pitch).abs() < 1e-9 * end,
            "{i}"
        );
    }
}

#[test]
fn the_papers_controllers_run_at_each_corner_and_rest_on_a_flat_road() {
    use kangaroo_sim::{Mode, VehicleMode};
    let model = half_car(&["solver.step=0.001"]).unwrap();
    for mode in kangaroo_sim::CORNER_MODES {
        let flat = run_vehicle(
            &model,
            &scenario("flat", 1.0),
            Seat::default(),
            VehicleMode::Corners(mode),
        )
        .unwrap();
        assert!(
            flat.rows
                .iter()
                .all(|r| r.body_z_m.abs() < 1e-7 && r.pitch_rad.abs() < 1e-7),
            "{} drifts at rest",
            mode.name()
        );
    }
    let road = "iso8608:class=C,fade=0.5,seed=3";
    let run = |mode| run_vehicle(&model, &scenario(road, 4.0), Seat::default(), mode).unwrap();
    let passive = run(VehicleMode::Passive);
    let pid = run(VehicleMode::Corners(Mode::Pid));
    let m = |r: &kangaroo_sim::VehicleRun, k: &str| r.metric(k).unwrap();
    assert!(m(&pid, "actuator_force_rms_n") > 10.0);
    assert!(m(&pid, "seat_acc_wk_rms_mps2") < 0.9 * m(&passive, "seat_acc_wk_rms_mps2"));
    // A quarter mode commands a leg's muscles: a strut corner is refused, naming its key.
    let struts = half_car(&["vehicle.rear.kind=conventional"]).unwrap();
    let e = run_vehicle(
        &struts,
        &scenario("flat", 0.1),
        Seat::default(),
        VehicleMode::Corners(Mode::Fuzzy),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("vehicle.rear.kind"), "{e}");
    assert_eq!(
        VehicleMode::of(Mode::Skyhook).unwrap(),
        VehicleMode::Corners(Mode::Skyhook)
    );
    assert!(VehicleMode::of(Mode::Mpc).is_err());
}

#[test]
fn a_key_the_half_car_ignores_is_refused_naming_what_to_set() {
    for (set, key, instead) in [
        ("leg.body.mass=500", "leg.body.mass", "vehicle.body_mass"),
        (
            "leg.body.inertia=1",
            "leg.body.inertia",
            "vehicle.pitch_inertia",
        ),
        (
            "variant.metatarsal=revolute",
            "variant.metatarsal",
            "vehicle.front.metatarsal",
        ),
        (
            "vehicle.rear.damping=900",
            "vehicle.rear.damping",
            "vehicle.rear.kind",
        ),
        (
            "preview_lqr.force_weight=1e-3",
            "preview_lqr.force_weight",
            "[lqr]",
        ),
        ("preview.delay_s=0.1", "preview.delay_s", "front wheel"),
        ("lqr.acc_weighting=flat", "lqr.acc_weighting", "flat"),
    ] {
        let e = half_car(&[set]).unwrap_err().to_string();
        assert!(e.contains(key) && e.contains(instead), "{set}: {e}");
    }
    let e = half_car(&[
        "vehicle.rear.kind=conventional",
        "vehicle.rear.wheel=free_x",
    ])
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("vehicle.rear.wheel") && e.contains("kangaroo"),
        "{e}"
    );
    // What a half car reads is taken; the quarter leg is unchanged.
    half_car(&["vehicle.rear.kind=conventional", "vehicle.rear.damping=900"]).unwrap();
    half_car(&["leg.body.length=0.3", "vehicle.front.wheel=free_x"]).unwrap();
    Model::resolve(None, &["leg.body.mass=500".into()]).unwrap();
    // A resolved half car reads back.
    let m = half_car(&[]).unwrap();
    Model::resolve(Some(("car.toml", &m.to_toml())), &[]).unwrap();
}

#[test]
fn a_half_car_that_runs_away_or_a_lag_too_short_to_integrate_is_an_error() {
    use kangaroo_sim::{RunError, VehicleMode};
    // Class H at 60 km/h throws the kangaroo half car off its legs: the run says where.
    let model = half_car(&["solver.step=0.001"]).unwrap();
    let e = run_vehicle(
        &model,
        &scenario("iso8608:class=H,fade=0.5,seed=1", 3.0),
        Seat::default(),
        VehicleMode::Passive,
    )
    .unwrap_err();
    assert!(
        matches!(&e, RunError::Diverged { coord, .. } if coord == "pitch" || coord == "z_body"),
        "{e}"
    );
    let fast = half_car(&["pam.pressure_time_constant=1e-5"]).unwrap();
    for mode in [
        VehicleMode::Lqr,
        VehicleMode::Corners(kangaroo_sim::Mode::Pid),
    ] {
        let e = run_vehicle(&fast, &scenario("flat", 0.1), Seat::default(), mode)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("pam.pressure_time_constant") && e.contains("0.0003"),
            "{e}"
        );
    }
    // An instant actuator is one: no lag states.
    let instant = half_car(&["pam.pressure_time_constant=0", "solver.step=0.001"]).unwrap();
    run_vehicle(
        &instant,
        &scenario("iso8608:class=C,fade=0.5,seed=1", 1.0),
        Seat::default(),
        VehicleMode::PreviewLqr,
    )
    .unwrap();
}

/// The leg of a kangaroo corner of `model`.
fn corner_leg(model: &Model, rear: bool) -> kangaroo_mechanics::LegParams {
    let p = model.vehicle.as_ref().unwrap().params(&model.leg).unwrap();
    match if rear { p.rear } else { p.front } {
        kangaroo_mechanics::Corner::Kangaroo(k) => k.leg,
        c => panic!("not a kangaroo corner: {c:?}"),
    }
}

#[test]
fn a_corners_own_leg_keys_change_that_corner_alone_over_the_legs_of_leg() {
    let plain = half_car(&[]).unwrap();
    // A corner's key at [leg]'s value is the half car without it.
    let same = half_car(&["vehicle.front.leg.tyre.stiffness=200000"]).unwrap();
    assert_eq!(corner_leg(&same, false), corner_leg(&plain, false));
    assert_eq!(
        build_vehicle(&same).unwrap().preloads,
        build_vehicle(&plain).unwrap().preloads
    );
    // The rear's own foot damper; the tyre of [leg] under both.
    let m = half_car(&[
        "leg.tyre.stiffness=250000",
        "vehicle.rear.leg.foot.damping=2000",
    ])
    .unwrap();
    let (front, rear) = (corner_leg(&m, false), corner_leg(&m, true));
    assert_eq!(rear.foot.damping, 2000.0);
    assert_eq!(front.foot.damping, plain.leg.foot.damping);
    assert_eq!(
        (front.tyre.stiffness, rear.tyre.stiffness),
        (250000.0, 250000.0)
    );
    // A stiffer rear tyre raises the rear wheel hop and leaves the front's.
    let stiff = half_car(&["vehicle.rear.leg.tyre.stiffness=300000"]).unwrap();
    let hop = |m: &Model| {
        let b = build_vehicle(m).unwrap();
        let modes = kangaroo_mechanics::modes(&b.car.system).unwrap();
        let kinds = kangaroo_mechanics::mode_kinds(&b.car, &b.params, &modes);
        let f = |k: kangaroo_mechanics::ModeKind| {
            modes
                .modes
                .iter()
                .zip(&kinds)
                .find(|(_, kind)| **kind == k)
                .map(|(m, _)| m.frequency_hz)
                .unwrap()
        };
        use kangaroo_mechanics::{Axle, ModeKind};
        (
            f(ModeKind::WheelHop(Axle::Front)),
            f(ModeKind::WheelHop(Axle::Rear)),
        )
    };
    let (base, stiffer) = (hop(&plain), hop(&stiff));
    assert!(
        (stiffer.0 - base.0).abs() < 0.01 * base.0,
        "front hop {base:?} → {stiffer:?}"
    );
    assert!(stiffer.1 > 1.1 * base.1, "rear hop {base:?} → {stiffer:?}");
    // Written out, the model reads back the same.
    let text = stiff.to_toml();
    assert!(text.contains("[vehicle.rear.leg.tyre]"), "{text}");
    let back = Model::resolve(Some(("written", &text)), &[]).unwrap();
    assert_eq!(corner_leg(&back, true), corner_leg(&stiff, true));
    assert_eq!(back.to_toml(), text);
}

#[test]
fn a_corners_own_leg_key_that_is_bad_or_ignored_is_refused_naming_it() {
    for (set, names) in [
        (
            "vehicle.rear.leg.tyre.stiffness=-5",
            "`vehicle.rear.leg.tyre.stiffness` = -5",
        ),
        ("vehicle.front.leg.body.mass=500", "vehicle.body_mass"),
        ("vehicle.front.leg.gravity=9", "leg.gravity"),
        ("vehicle.rear.leg.tyer.stiffness=1", "vehicle.rear.leg.tyre"),
        (
            "vehicle.front.leg.stops.theta1.min_deg=200",
            "vehicle.front.leg.stops.theta1.max_deg",
        ),
    ] {
        let e = half_car(&[set]).unwrap_err().to_string();
        assert!(e.contains(names), "{set}: {e}");
    }
    // A corner's leg has no gravity of its own, whatever its value; a strut has no leg.
    let e = half_car(&["leg.gravity=9.5", "vehicle.rear.leg.gravity=9.81"])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`vehicle.rear.leg.gravity`") && e.contains("leg.gravity"),
        "{e}"
    );
    let e = half_car(&[
        "vehicle.front.kind=\"conventional\"",
        "vehicle.front.leg.tyre.stiffness=200000",
    ])
    .unwrap_err()
    .to_string();
    assert!(e.contains("vehicle.front.leg"), "{e}");
    // A unit suffix is read in the [leg] key's unit.
    let m = half_car(&["vehicle.rear.leg.tyre.stiffness=300kN/m"]).unwrap();
    assert_eq!(corner_leg(&m, true).tyre.stiffness, 300000.0);
    // A corner geometry that its muscles (one [pam] for both corners) do not fit names the
    // corner.
    let m = half_car(&["vehicle.rear.leg.tibia.length=0.6"]).unwrap();
    let e = kangaroo_sim::VehicleCoSim::new(&m, 0.0)
        .err()
        .expect("the rear's muscles do not fit")
        .to_string();
    assert!(e.contains("at the rear corner"), "{e}");
    let e = half_car(&[
        "vehicle.rear.kind=\"conventional\"",
        "vehicle.rear.leg.tyre.stiffness=300000",
    ])
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("`vehicle.rear.leg`") && e.contains("a strut corner has no leg"),
        "{e}"
    );
}

#[test]
fn a_wheel_hops_damping_is_its_own_corners_when_the_two_hops_are_near() {
    // The hops are 0.04 Hz apart: paired by frequency alone, the damped modes crossed, and a
    // damper at one corner showed at the other's hop.
    use kangaroo_mechanics::{Axle, ModeKind};
    let zeta = |sets: &[&str]| {
        let b = build_vehicle(&half_car(sets).unwrap()).unwrap();
        let modes = kangaroo_mechanics::modes(&b.car.system).unwrap();
        let kinds = kangaroo_mechanics::mode_kinds(&b.car, &b.params, &modes);
        let of = |axle| {
            modes
                .modes
                .iter()
                .zip(&kinds)
                .find(|(_, k)| **k == ModeKind::WheelHop(axle))
                .map(|(m, _)| m.damping_ratio)
                .unwrap()
        };
        (of(Axle::Front), of(Axle::Rear))
    };
    let base = zeta(&[]);
    let rear = zeta(&["vehicle.rear.leg.tyre.damping=3000"]);
    let front = zeta(&["vehicle.front.leg.tyre.damping=3000"]);
    assert!(
        (rear.0 - base.0).abs() < 0.01 && rear.1 > base.1 + 0.2,
        "{base:?} → {rear:?}"
    );
    assert!(
        (front.1 - base.1).abs() < 0.01 && front.0 > base.0 + 0.2,
        "{base:?} → {front:?}"
    );
}
