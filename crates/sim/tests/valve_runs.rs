//! Runs of the leg on valve-fed muscles (`pam.dynamics = "valve"`): known answers.
//!
//! - At rest on a flat road the valves stay shut: the leg does not move, no air is drawn and
//!   the reservoir holds its pressure.
//! - The air drawn is the reservoir's loss: with no compressor, the free air of the mass the
//!   isothermal reservoir lost, `Δp V / (R T0 ρ_free)`, equals `air_drawn_l`.
//! - The compressor power is the isothermal work of the air drawn.
//! - A fast valve with a large conductance follows the ideal pressure.
//! - The metrics of the valve level are absent under the others.

use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, PamDynamics, Scenario, run_mode};

fn scenario(road: &str, duration: f64) -> Scenario {
    Scenario {
        road: RoadSpec::parse(road).unwrap(),
        speed_kmh: 60.0,
        duration,
        record_every: 1,
    }
}

fn valve() -> Model {
    let mut m = Model::default();
    m.pam.dynamics = PamDynamics::Valve;
    m
}

#[test]
fn at_rest_the_valves_stay_shut_and_nothing_moves() {
    for mode in [Mode::Bias, Mode::Lqr, Mode::Pid, Mode::Fuzzy] {
        let out = run_mode(&valve(), &scenario("flat", 2.0), mode).unwrap();
        let m = &out.metrics;
        let name = mode.name();
        assert!(m.get("dynamic_tyre_load_rms_n").unwrap() < 1e-6, "{name}");
        assert!(m.get("air_drawn_l").unwrap() < 1e-9, "{name}");
        assert_eq!(m.get("valve_saturated_fraction"), Some(0.0), "{name}");
        let supply = out.trajectory.channel("supply_pressure_bar").unwrap();
        assert!(supply.iter().all(|p| (p - 8.0).abs() < 1e-9), "{name}");
        let z = out.trajectory.channel("body_z_m").unwrap();
        assert!(z.iter().all(|z| z.abs() < 1e-6), "{name}");
    }
}

#[test]
fn the_air_drawn_is_what_the_reservoir_lost() {
    let mut m = valve();
    m.pam.supply.delivery_lps = 0.0;
    let out = run_mode(&m, &scenario("iso8608:class=C,seed=2", 2.0), Mode::Lqr).unwrap();
    let supply = out.trajectory.channel("supply_pressure_bar").unwrap();
    let lost_pa = (supply[0] - supply[supply.len() - 1]) * 1e5;
    assert!(lost_pa > 1e4, "the run draws air: {lost_pa} Pa");
    // Isothermal reservoir: m = p V / (R T0); free air at p_atm and T0 has ρ = p_atm / (R T0),
    // so the free volume of the mass lost is Δp V / p_atm.
    let free_l = 1e3 * lost_pa * m.pam.supply.volume / 101_325.0;
    let drawn = out.metrics.get("air_drawn_l").unwrap();
    assert!(
        (drawn / free_l - 1.0).abs() < 1e-6,
        "{drawn} l drawn, {free_l} l lost"
    );
}

#[test]
fn the_compressor_power_is_the_isothermal_work_of_the_air_drawn() {
    for dynamics in [PamDynamics::Valve, PamDynamics::Lag, PamDynamics::Ideal] {
        let mut m = Model::default();
        m.pam.dynamics = dynamics;
        let out = run_mode(&m, &scenario("iso8608:class=C,seed=3", 1.0), Mode::Pid).unwrap();
        let g = |k: &str| out.metrics.get(k).unwrap();
        let (p_atm, p_s) = (101_325.0f64, m.pam.supply.pressure);
        let ideal = p_atm * 1e-3 * g("air_drawn_lps") * ((p_s + p_atm) / p_atm).ln();
        assert!(g("air_drawn_lps") > 0.1, "{dynamics:?}");
        assert!((g("compressor_power_ideal_w") / ideal - 1.0).abs() < 1e-12);
        assert!((g("compressor_power_w") * 0.58 / ideal - 1.0).abs() < 1e-12);
        assert!((g("energy_per_km_wh") * 60.0 / g("compressor_power_w") - 1.0).abs() < 1e-12);
        let absent = kangaroo_analysis::ABSENT_WITHOUT_VALVES
            .iter()
            .filter(|k| g(k).is_nan())
            .count();
        let expected = if dynamics == PamDynamics::Valve { 0 } else { 6 };
        assert_eq!(absent, expected, "{dynamics:?}");
    }
}

#[test]
fn air_one_muscle_vents_is_not_netted_against_another_filling() {
    // The netted estimate (`air_free_lps`, the total content's increases) is at most the
    // per-muscle one (`air_drawn_lps`), and well below it when the muscles work against each
    // other.
    let out = run_mode(
        &Model::default(),
        &scenario("iso8608:class=C,seed=4", 2.0),
        Mode::Lqr,
    )
    .unwrap();
    let (netted, drawn) = (
        out.metrics.get("air_free_lps").unwrap(),
        out.metrics.get("air_drawn_lps").unwrap(),
    );
    assert!(
        netted <= drawn * (1.0 + 1e-12) && netted < 0.9 * drawn,
        "{netted} {drawn}"
    );
}

/// Ten times the conductance, the spool's bandwidth and the loop's integral gain (no dead
/// band, an unlimited supply): the ride is the ideal pressure's within 1 %, where the default
/// valve is 10 % off. (The pressures themselves are compared at the actuator level, where the
/// set-point is the same for both: the trajectories of two closed loops part.)
#[test]
fn a_fast_wide_valve_rides_as_the_ideal_pressure() {
    let road = scenario("iso8608:class=C,seed=1", 1.0);
    let mut ideal = Model::default();
    ideal.pam.dynamics = PamDynamics::Ideal;
    ideal.solver.step = 1e-5;
    let wk = |m: &Model| {
        let out = run_mode(m, &road, Mode::Lqr).unwrap();
        out.metrics.get("body_acc_wk_rms_mps2").unwrap()
    };
    let wk_ideal = wk(&ideal);
    let errors: Vec<f64> = [1.0, 10.0]
        .iter()
        .map(|speed_up| {
            let mut m = ideal.clone();
            m.pam.dynamics = PamDynamics::Valve;
            m.pam.valve.sonic_conductance *= speed_up;
            m.pam.valve.bandwidth_hz *= speed_up;
            m.pam.valve.loop_ki *= speed_up;
            m.pam.valve.dead_band = 0.0;
            m.pam.supply.volume = 1.0;
            m.pam.supply.delivery_lps = 100.0;
            (wk(&m) / wk_ideal - 1.0).abs()
        })
        .collect();
    assert!(
        errors[1] < 0.01 && errors[0] > 5.0 * errors[1],
        "{errors:?}"
    );
}
