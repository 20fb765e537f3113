//! The half car's co-simulation (the plant of its FMU) against its run: fed each wheel's exact
//! road at every communication point, it follows the run of the same road; at rest it stays
//! put; its actuators follow their commands through the lag, clipped to the muscles' range; a
//! saved state goes on bit for bit.

use kangaroo_road::{Road, RoadSample, RoadSpec};
use kangaroo_sim::{Model, Scenario, Seat, VehicleCoSim, VehicleMode};

fn half_car(sets: &[&str]) -> Model {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Model::resolve_vehicle(None, &sets, true).unwrap()
}

fn column(sim: &VehicleCoSim, name: &str) -> usize {
    sim.channels().iter().position(|c| c == name).unwrap()
}

#[test]
fn fed_the_exact_roads_it_follows_the_run_of_the_road() {
    let model = half_car(&["solver.step=0.0005"]);
    let scenario = Scenario {
        road: RoadSpec::parse("iso8608:class=C,band=paper,fade=0.5,seed=4").unwrap(),
        speed_kmh: 60.0,
        duration: 2.0,
        record_every: 1,
    };
    let run = kangaroo_sim::run_vehicle(
        &model,
        &scenario,
        Seat::on(&model, None, None).unwrap(),
        VehicleMode::Passive,
    )
    .unwrap();
    let road = kangaroo_sim::build_vehicle_road(&model, &scenario).unwrap();
    let build = kangaroo_sim::build_vehicle(&model).unwrap();
    let lead = kangaroo_sim::wheelbase_lead(&build.params, &scenario);
    let rear = |t: f64| {
        if t < lead {
            RoadSample {
                z: road.sample(0.0).z,
                vz: 0.0,
                az: 0.0,
            }
        } else {
            road.sample(t - lead)
        }
    };
    let mut sim = VehicleCoSim::new(&model, 0.0).unwrap();
    let period = model.control.sample_period;
    let (pitch, front, rear_tyre) = (
        column(&sim, "pitch_deg"),
        column(&sim, "front_tyre_force_n"),
        column(&sim, "rear_tyre_force_n"),
    );
    // Each channel's excursion over the run, the scale of its error.
    let span = |c: usize| {
        let v = run.rows.iter().map(|r| r.values()[c]);
        v.clone().fold(f64::MIN, f64::max) - v.fold(f64::MAX, f64::min)
    };
    let channels = [pitch, front, rear_tyre];
    let scales = channels.map(span);
    let mut worst = [0.0_f64; 3];
    for (k, row) in run.rows.iter().enumerate() {
        let t = k as f64 * period;
        sim.set_road(0, road.sample(t));
        sim.set_road(1, rear(t));
        let out = sim.outputs().unwrap().to_vec();
        assert!(
            (out[0] - row.t).abs() < 1e-9,
            "time {} vs {}",
            out[0],
            row.t
        );
        let want = row.values();
        for ((w, c), scale) in worst.iter_mut().zip(channels).zip(scales) {
            *w = w.max((out[c] - want[c]).abs() / scale);
        }
        if k + 1 < run.rows.len() {
            sim.step(period).unwrap();
        }
    }
    // The polynomial of the inputs within a step against the exact road (this road reaches
    // 47 Hz; 1 ms steps): within 1e-4 of each channel's excursion over the run.
    eprintln!("worst error {worst:?} of the excursions {scales:?}");
    assert!(scales.iter().all(|s| *s > 0.0), "{scales:?}");
    assert!(worst.iter().all(|w| *w < 1e-4), "{worst:?} of {scales:?}");
}

#[test]
fn at_rest_it_stays_put_and_a_saved_state_goes_on_bit_for_bit() {
    let model = half_car(&[]);
    let mut sim = VehicleCoSim::new(&model, 0.0).unwrap();
    let body = column(&sim, "body_z_m");
    let start = sim.outputs().unwrap()[body];
    for _ in 0..1000 {
        sim.step(0.01).unwrap();
    }
    assert!((sim.time() - 10.0).abs() < 1e-9);
    let drift = (sim.outputs().unwrap()[body] - start).abs();
    assert!(drift < 1e-6, "drift {drift} m in 10 s");

    // A bump under the front, then a state saved and restored into another co-simulation.
    sim.set_road(
        0,
        RoadSample {
            z: 0.02,
            vz: 0.0,
            az: 0.0,
        },
    );
    sim.set_commands(&[100.0, -50.0, 20.0, 0.0, 0.0, 0.0]);
    sim.step(0.05).unwrap();
    let saved = sim.state();
    let mut other = VehicleCoSim::new(&model, 0.0).unwrap();
    other.set_state(saved).unwrap();
    for _ in 0..50 {
        sim.step(0.002).unwrap();
        other.step(0.002).unwrap();
    }
    assert_eq!(
        sim.outputs().unwrap().to_vec(),
        other.outputs().unwrap().to_vec()
    );
    let pitch = column(&sim, "pitch_deg");
    assert!(
        sim.outputs().unwrap()[pitch].abs() > 1e-3,
        "the bump pitches the body"
    );
}

#[test]
fn the_actuators_follow_their_commands_through_the_lag_within_the_muscles_range() {
    let model = half_car(&[]);
    let tau = model.pam.pressure_time_constant;
    let mut sim = VehicleCoSim::new(&model, 0.0).unwrap();
    assert_eq!(sim.actuators(), 6);
    let range = sim.command_range().to_vec();
    let foot = column(&sim, "front_foot_force_n");
    // Within range: after 5 τ the force is (1 − e⁻⁵) of the command; beyond: of the range's end.
    sim.set_commands(&[200.0, 0.0, 1e9, 0.0, 0.0, 0.0]);
    let steps = 100;
    for _ in 0..steps {
        sim.step(5.0 * tau / steps as f64).unwrap();
    }
    let out = sim.outputs().unwrap().to_vec();
    let expect = 1.0 - (-5.0_f64).exp();
    assert!(
        (out[foot] / 200.0 - expect).abs() < 1e-3,
        "{} of 200 N",
        out[foot]
    );
    let thigh = column(&sim, "front_thigh_force_n");
    assert!(
        (out[thigh] / range[2][1] - expect).abs() < 1e-3,
        "{} of the range's {} N",
        out[thigh],
        range[2][1]
    );
    // A strut's actuator is unlimited.
    let struts = half_car(&[
        "vehicle.front.kind=conventional",
        "vehicle.rear.kind=conventional",
    ]);
    let sim = VehicleCoSim::new(&struts, 0.0).unwrap();
    assert_eq!(sim.actuators(), 2);
    assert!(sim.command_range().iter().all(|r| r[1].is_infinite()));
    assert_eq!(sim.channels().last().unwrap(), "rear_strut_force_n");
}
