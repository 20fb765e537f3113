//! The default solver (RK4 at 0.1 ms) resolves valve-fed muscles (`pam.dynamics = "valve"`):
//! on a short class-D run its chamber pressures stay closer to a run at a tenth of the step
//! than the pressure the valve's own loop leaves uncorrected, and every chamber's fastest rate
//! is well inside RK4's stability bound at that step.
//!
//! The valve's right-hand side is not smooth (the loop's anti-windup switches its integrator
//! off, the braid's volume rate stops at the ends of the working stroke, the spool's overlap and
//! the laminar branch of the flow have corners), so RK4 converges at first order in the step
//! here, not fourth: the error at the default step is about ten times that at a tenth of it.
//! `docs/performance.md` ("Valve-fed muscles: cost and accuracy") has the figures.

use kangaroo_actuators::{ATMOSPHERE, PneumaticMuscle};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Mode, Model, RunOutput, Scenario, SolverParams, run};

/// Simulated time [s]: before the first time the runs of two steps take different sides of a
/// switch (a contact, a saturation) that a finer step would place elsewhere again; past it the
/// difference is that switch's, not the step's.
const SECONDS: f64 = 0.3;

/// The chamber pressures' channels [bar].
const PRESSURES: [&str; 3] = [
    "foot_pam_pressure_bar",
    "calf_pam_pressure_bar",
    "thigh_pam_pressure_bar",
];

/// RK4's stability interval on the negative real axis, `h λ ≥ −2.785` (Hairer & Wanner,
/// *Solving ODEs II*, IV.2).
const RK4_REAL_BOUND: f64 = 2.785;

fn valve_model(step: f64) -> Model {
    let mut model = Model::resolve(None, &["pam.dynamics=valve".to_string()]).unwrap();
    model.solver.step = step;
    model
}

fn pid_run(model: &Model) -> RunOutput {
    let scenario = Scenario {
        road: RoadSpec::parse("iso8608:class=D").unwrap(),
        speed_kmh: 60.0,
        duration: SECONDS,
        record_every: 1,
    };
    run(
        model,
        &scenario,
        Mode::Pid.controller(model).unwrap().as_mut(),
    )
    .unwrap()
}

/// The pressure [Pa] of the bound: an error of `dead_band / loop_kp` in the chamber's
/// pressure moves the loop's command no further than the spool's overlap, where no path
/// opens, so the modelled valve itself does not hold its chamber closer than that (1 kPa with
/// the default valve).
fn loop_resolution(model: &Model) -> f64 {
    model.pam.valve.dead_band / model.pam.valve.loop_kp
}

/// At the default step the largest chamber-pressure difference from a run at a tenth of the
/// step (which is itself within about a tenth of it of finer runs) is below the loop's
/// resolution: 3.4e-3 bar against 0.01 bar on this road when the test was written; 1.2e-2
/// bar at twice the default step, 8.3e-2 bar at 1 ms.
#[test]
fn default_step_resolves_the_valve_fed_chambers() {
    let default = SolverParams::default().step;
    let (coarse, fine) = (valve_model(default), valve_model(0.1 * default));
    let (a, b) = (pid_run(&coarse), pid_run(&fine));
    assert_eq!(a.trajectory.len(), b.trajectory.len());
    let mut worst = (0.0f64, "", 0);
    for name in PRESSURES {
        let (x, y) = (
            a.trajectory.channel(name).unwrap(),
            b.trajectory.channel(name).unwrap(),
        );
        for (k, (p, q)) in x.iter().zip(&y).enumerate() {
            let d = 1e5 * (p - q).abs();
            if d > worst.0 {
                worst = (d, name, k);
            }
        }
    }
    let bound = loop_resolution(&coarse);
    println!(
        "largest chamber-pressure difference, RK4 {default} s against {} s over {SECONDS} s: \
         {:.1} Pa ({}, sample {}); bound {bound:.0} Pa",
        0.1 * default,
        worst.0,
        worst.1,
        worst.2
    );
    assert!(
        worst.0 < bound,
        "{} differs by {:.1} Pa at sample {} between RK4 at {default} s and at {} s, more \
         than the loop's resolution {bound:.0} Pa",
        worst.1,
        worst.0,
        worst.2,
        0.1 * default
    );
}

/// The fastest rate of each chamber (the laminar branch of a fully open valve at the
/// supply's pressure, or the spool) at either end of its working stroke times the default
/// step is at most a third of RK4's real stability bound: the step is set by accuracy, not
/// stability (≈ 0.30 for the thigh's muscle, the shortest, when the test was written).
#[test]
fn default_step_is_well_inside_rk4s_stability_bound_for_every_chamber() {
    let model = valve_model(SolverParams::default().step);
    let pneumatics = model.pam.pneumatics();
    let supply = pneumatics.supply.pressure + ATMOSPHERE;
    for i in 0..3 {
        let params = model.pam.params(i);
        let muscle = PneumaticMuscle::new(params, pneumatics).unwrap();
        let (l0, m) = (params.nominal_length, params.muscle);
        for length in [
            l0 * (1.0 - m.min_contraction),
            l0 * (1.0 - m.max_contraction),
        ] {
            let rate = muscle.fastest_rate(length, supply);
            let h_lambda = model.solver.step * rate;
            println!(
                "muscle {i} at {length:.4} m ({:.0} cm3): fastest rate {rate:.0} 1/s, h λ = {h_lambda:.3}",
                1e6 * muscle.chamber_volume(length)
            );
            assert!(
                h_lambda < RK4_REAL_BOUND / 3.0,
                "muscle {i} at {length} m: h λ = {h_lambda:.3}"
            );
        }
    }
}
