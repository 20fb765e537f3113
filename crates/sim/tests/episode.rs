//! The leg a learning agent steps ([`Episode`]) against a run of the same commands: the same
//! states, and a reward that adds up to the run's own metrics.

use kangaroo_analysis::{Weighting, WeightingFilter};
use kangaroo_control::{Commands, Controller, Sensors};
use kangaroo_road::RoadSpec;
use kangaroo_sim::{Episode, EpisodeSettings, Model, OBSERVATIONS, RunOutput, Scenario, run};

const DURATION: f64 = 0.5;
const SEED: u64 = 7;

fn model() -> Model {
    let mut m = Model::default();
    m.solver.step = 1e-3;
    m
}

fn settings() -> EpisodeSettings {
    EpisodeSettings {
        road: RoadSpec::parse("iso8608:class=D,fade=0.1").unwrap(),
        duration_s: DURATION,
        ..EpisodeSettings::default()
    }
}

/// The actions of the test: each muscle swept through most of its range.
fn action(t: f64) -> [f64; 3] {
    std::array::from_fn(|i| 0.9 * (std::f64::consts::TAU * (3.0 + 2.0 * i as f64) * t).sin())
}

/// A controller that commands what [`Episode::commands`] makes of [`action`].
struct Scripted<'a>(&'a Episode);

impl Controller for Scripted<'_> {
    fn update(&mut self, s: &Sensors<'_>) -> Commands {
        self.0.commands(action(s.t)).unwrap()
    }
}

fn reference(ep: &Episode, model: &Model) -> RunOutput {
    let mut road = settings().road;
    road.set_seed(SEED);
    let scenario = Scenario {
        road,
        speed_kmh: settings().speed_kmh,
        duration: DURATION,
        record_every: 1,
    };
    run(model, &scenario, &mut Scripted(ep)).unwrap()
}

#[test]
fn an_episode_makes_the_states_of_a_run_of_the_same_commands() {
    let model = model();
    let mut ep = Episode::new(&model, settings()).unwrap();
    let out = reference(&ep, &model);
    ep.reset(SEED).unwrap();
    let names = ["body_acc_mps2", "body_z_m", "suspension_deflection_m"];
    let cols: Vec<Vec<f64>> = names
        .iter()
        .map(|n| out.trajectory.channel(n).unwrap())
        .collect();
    let at = |name: &str| OBSERVATIONS.iter().position(|o| *o == name).unwrap();
    let mut worst = 0.0_f64;
    while ep.step_count() < ep.steps() {
        let k = ep.step_count() as usize;
        let obs = ep.observation().unwrap();
        for (j, name) in names.iter().enumerate() {
            let (a, b) = (obs[at(name)], cols[j][k]);
            worst = worst.max((a - b).abs() / b.abs().max(1e-3));
        }
        let t = ep.time();
        let o = ep.step(action(t)).unwrap();
        assert!(o.terminated.is_none(), "{:?}", o.terminated);
        assert_eq!(o.truncated, k + 1 == ep.steps() as usize);
    }
    // Not bit for bit: a run's sample starts its first stage from the last evaluation, whose
    // loop closure the step's own evaluation may solve again to its tolerance.
    assert!(worst <= 1e-9, "largest relative difference {worst:e}");
}

#[test]
fn the_reward_adds_up_to_the_run_metrics() {
    let model = model();
    let s = EpisodeSettings {
        tyre_weight: 0.3,
        deflection_weight: 2.0,
        ..settings()
    };
    let mut ep = Episode::new(&model, s.clone()).unwrap();
    let out = reference(&ep, &model);
    ep.reset(SEED).unwrap();
    let mut rewards = Vec::new();
    while ep.step_count() < ep.steps() {
        rewards.push(ep.step(action(ep.time())).unwrap().reward);
    }
    let n = rewards.len();
    assert_eq!(n as u64, ep.steps());
    // Per step, from the run's channels: the filter from t = 0, the tyre load against the
    // static one, the deflection against the travel to the stop on its side.
    let acc = out.trajectory.channel("body_acc_mps2").unwrap();
    let tyre = out.trajectory.channel("tyre_force_n").unwrap();
    let defl = out.trajectory.channel("suspension_deflection_m").unwrap();
    let f0 = out.equilibrium.preloads.tyre;
    let mut wk = WeightingFilter::new(Weighting::Wk, 1e-3).unwrap();
    let a_w0 = wk.step(acc[0]);
    let mut sum_aw2 = a_w0 * a_w0;
    for k in 1..=n {
        let a_w = wk.step(acc[k]);
        sum_aw2 += a_w * a_w;
        let travel = if defl[k] < 0.0 {
            model.mpc.deflection_min_m
        } else {
            model.mpc.deflection_max_m
        };
        let expected = -(a_w * a_w
            + s.tyre_weight * ((tyre[k] - f0) / f0).powi(2)
            + s.deflection_weight * (defl[k] / travel).powi(2));
        let r = rewards[k - 1];
        assert!(
            // The states agree to the loop closure's tolerance (the test above).
            (r - expected).abs() <= 1e-9 * expected.abs().max(1e-6),
            "step {k}: reward {r} against {expected}"
        );
    }
    let wk_rms = out.metrics.get("body_acc_wk_rms_mps2").unwrap();
    let from_metric = wk_rms * wk_rms * (n + 1) as f64;
    assert!(
        (sum_aw2 - from_metric).abs() <= 1e-9 * from_metric,
        "Σ a_w² {sum_aw2} against (N + 1) a_wk² {from_metric}"
    );
}

#[test]
fn a_seeded_reset_is_reproducible_and_seeds_differ() {
    let mut ep = Episode::new(&model(), settings()).unwrap();
    let mut play = |seed| {
        ep.reset(seed).unwrap();
        let mut total = 0.0;
        for _ in 0..100 {
            total += ep.step([0.0; 3]).unwrap().reward;
        }
        (total, ep.observation().unwrap())
    };
    let (a, b, c) = (play(1), play(1), play(2));
    assert_eq!(a.0.to_bits(), b.0.to_bits());
    assert_eq!(a.1, b.1);
    assert_ne!(a.0, c.0);
}

#[test]
fn misuse_is_an_error_naming_what_to_do() {
    let mut ep = Episode::new(&model(), settings()).unwrap();
    let e = ep.step([0.0; 3]).unwrap_err().to_string();
    assert!(
        e.contains("before the first reset") && e.contains("reset()"),
        "{e}"
    );
    ep.reset(1).unwrap();
    let e = ep.step([f64::NAN, 0.0, 0.0]).unwrap_err().to_string();
    assert!(e.contains("action[0]") && e.contains("NaN"), "{e}");
    while !ep.step([0.0; 3]).unwrap().truncated {}
    let e = ep.step([0.0; 3]).unwrap_err().to_string();
    assert!(e.contains("after the episode ended"), "{e}");
    // Beyond the box is clipped.
    assert_eq!(
        ep.commands([5.0, -5.0, 0.0]).unwrap(),
        ep.commands([1.0, -1.0, 0.0]).unwrap()
    );
    let range = ep.command_range();
    assert_eq!(
        ep.commands([1.0, -1.0, 0.0]).unwrap(),
        [range[0][1], range[1][0], 0.0]
    );
    let not_random = EpisodeSettings {
        road: RoadSpec::parse("bump:height=0.05").unwrap(),
        ..settings()
    };
    let e = Episode::new(&model(), not_random)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("iso8608"), "{e}");
    let bad = EpisodeSettings {
        tyre_weight: -1.0,
        ..settings()
    };
    let e = Episode::new(&model(), bad).err().unwrap().to_string();
    assert!(e.contains("tyre_weight") && e.contains("-1"), "{e}");
}

#[test]
fn a_deflection_past_a_stop_terminates_with_the_penalty_of_the_steps_left() {
    let s = EpisodeSettings {
        stop_margin: 0.0,
        road: RoadSpec::parse("iso8608:class=H,fade=0.05").unwrap(),
        termination_penalty: 3.0,
        ..settings()
    };
    let mut ep = Episode::new(&model(), s.clone()).unwrap();
    ep.reset(3).unwrap();
    let (mut last, mut worst) = (None, 0.0_f64);
    for _ in 0..ep.steps() {
        let o = ep.step([-1.0, 1.0, -1.0]).unwrap();
        if o.terminated.is_some() {
            last = Some((ep.step_count(), o));
            break;
        }
        worst = worst.max(-o.reward);
    }
    let (k, o) = last.expect("a rough road and full commands reach a stop");
    let why = o.terminated.unwrap();
    assert!(why.contains("past the bump stop"), "{why}");
    // Every step left costs the worst step's cost so far, at least the penalty.
    let left = (ep.steps() - k + 1) as f64;
    let worst = worst.max(o.terms[0] + o.terms[1] + o.terms[2]);
    assert_eq!(o.reward, -left * worst.max(s.termination_penalty));
    assert!(
        worst > s.termination_penalty,
        "a rough road's worst step {worst}"
    );
    assert!(ep.step([0.0; 3]).is_err());
}
