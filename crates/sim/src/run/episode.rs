//! The leg stepped one controller sample at a time by a learning agent (the plant of
//! `kangaroo.gym.LegEnv`): the leg with its muscles on a seeded random road, each step's action
//! scaled to the muscles' command ranges, and a reward of ride comfort, road holding and travel.
//!
//! - **Step:** one controller sample (`control.sample_period`), the action held over it and
//!   realised by the muscles as an active mode's commands (`pam.realisation`), the road sampled
//!   exactly ([`CoSim::on_road`]). With the same commands a run of `kangaroo simulate` makes the
//!   same states (a test).
//! - **Action:** `a ∈ [−1, 1]³`, clipped to it, each mapped linearly on either side of 0 to that
//!   muscle's command range at rest, `[F_min, F_max]` ([`PamBank::command_range`]): `a = 0` is
//!   the bias at the static posture (the passive leg's tension), `a = 1` the command of the
//!   largest pressure there, `a = −1` that of zero gauge pressure. Commands the state cannot
//!   realise saturate, as in the built-in modes.
//! - **Reward:** per step `r = −(a_w² + w_t (ΔF_t / F_t,static)² + w_d (s / s_stop)²)`, with `a_w`
//!   the body acceleration through ISO 2631-1 `Wk` ([`WeightingFilter`], the filter of the
//!   `body_acc_wk_rms_mps2` metric, at the sample period), `ΔF_t` the dynamic tyre load, `s` the
//!   suspension deflection and `s_stop` the travel to the bump stop on its side (`[mpc]`
//!   `deflection_min_m`, `deflection_max_m`). The filter starts with the sample at t = 0, as
//!   the run's metric does: the sum of `a_w²` over an episode and that sample's is the number
//!   of samples times the square of the run's `Wk` RMS.
//! - **End:** truncated after `duration` of road; terminated when the run's guard stops it
//!   (divergence, a state that is not a number, the mechanics failing) or when the deflection
//!   leaves the stops' range by more than `stop_margin` of it. The terminating step's reward
//!   charges every step left as much as the episode's worst step so far, and at least
//!   `termination_penalty`: ending early costs more than driving on at that worst.
//! - **Road:** the default fades in over its first 0.5 s (`fade=0.5`): the leg starts at
//!   rest on a level road, not on a step of the random road's height at t = 0.
//!
//! [`PamBank::command_range`]: crate::leg::pam_bank::PamBank::command_range

use crate::error::{ModelError, RunError};
use crate::io::trajectory::column;
use crate::leg::assemble::build_road;
use crate::leg::pam_bank::PAMS;
use crate::model::model_file::Model;
use crate::model::scenario::Scenario;
use crate::run::actuation::Actuation;
use crate::run::cosim::CoSim;
use kangaroo_analysis::{Weighting, WeightingFilter};
use kangaroo_control::{PlantState, Sensors};
use kangaroo_road::RoadSpec;
use std::sync::Arc;

/// What a controller's sensors read, by name, in the order of `Sensors` (SI units): the body's
/// and wheel's motion, each muscle's actual gauge pressure and the supply's
/// (`kangaroo.MEASUREMENTS`, the keys a Python controller's `update` gets).
pub const MEASUREMENTS: [&str; 9] = [
    "body_acc_mps2",
    "body_vel_mps",
    "body_z_m",
    "suspension_deflection_m",
    "wheel_vel_mps",
    "foot_pam_pressure_pa",
    "calf_pam_pressure_pa",
    "thigh_pam_pressure_pa",
    "supply_pressure_pa",
];

/// The values of [`MEASUREMENTS`] in `s`, in their order.
pub fn measurements(s: &Sensors<'_>) -> [f64; MEASUREMENTS.len()] {
    [
        s.body_acc,
        s.body_vel,
        s.body_z,
        s.suspension_deflection,
        s.wheel_vel,
        s.pam_pressure[0],
        s.pam_pressure[1],
        s.pam_pressure[2],
        s.supply_pressure,
    ]
}

/// The observation's entries, in order: [`MEASUREMENTS`], then the muscles' tensions minus
/// their tensions at rest.
pub const OBSERVATIONS: [&str; 12] = {
    let tensions = [
        "foot_pam_tension_n",
        "calf_pam_tension_n",
        "thigh_pam_tension_n",
    ];
    let mut out = [""; 12];
    let mut i = 0;
    while i < 12 {
        out[i] = if i < 9 {
            MEASUREMENTS[i]
        } else {
            tensions[i - 9]
        };
        i += 1;
    }
    out
};

/// The default road of an episode: ISO 8608 class C, faded in over 0.5 s.
pub const DEFAULT_ROAD: &str = "iso8608:class=C,fade=0.5";

/// Longest episode [s]: its road is tabulated whole at each reset (about 90 MB per 1000 s of
/// the default road).
pub const MAX_EPISODE_S: f64 = 1000.0;

/// Largest weight or penalty [-]: beyond it a reward overflows before it informs.
pub const MAX_REWARD_WEIGHT: f64 = 1.0e6;

/// What an episode is: its road, speed and length, and the reward's weights.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeSettings {
    /// The road, an ISO 8608 random road; each reset sets its seed.
    pub road: RoadSpec,
    /// Vehicle speed [km/h].
    pub speed_kmh: f64,
    /// Length of an episode [s]: it is truncated there.
    pub duration_s: f64,
    /// `w_t`, the weight on the relative dynamic tyre load squared [-].
    pub tyre_weight: f64,
    /// `w_d`, the weight on the deflection relative to the travel squared [-].
    pub deflection_weight: f64,
    /// How far the deflection may go past a bump stop before the episode is terminated, a
    /// fraction of the travel to that stop [-].
    pub stop_margin: f64,
    /// The least cost charged per step left by a terminating step (its reward is minus the
    /// steps left times the larger of this and the episode's worst step so far) [-].
    pub termination_penalty: f64,
}

impl Default for EpisodeSettings {
    fn default() -> Self {
        Self {
            road: RoadSpec::parse(DEFAULT_ROAD).expect("a valid spec"),
            speed_kmh: 60.0,
            duration_s: 10.0,
            tyre_weight: 1.0,
            deflection_weight: 1.0,
            stop_margin: 0.5,
            termination_penalty: 10.0,
        }
    }
}

impl EpisodeSettings {
    fn validate(&self) -> Result<(), ModelError> {
        let bad = |key: &str, value: f64, allowed: &str| {
            Err(ModelError::Invalid {
                key: key.into(),
                value: kangaroo_analysis::in_message(value),
                allowed: allowed.into(),
            })
        };
        if self.road.seed().is_none() {
            return Err(ModelError::Invalid {
                key: "road".into(),
                value: self.road.to_string(),
                allowed: "an ISO 8608 random road (iso8608:class=…): each episode is a seed of it"
                    .into(),
            });
        }
        for (key, v) in [
            ("tyre_weight", self.tyre_weight),
            ("deflection_weight", self.deflection_weight),
            ("termination_penalty", self.termination_penalty),
        ] {
            if !(v.is_finite() && (0.0..=MAX_REWARD_WEIGHT).contains(&v)) {
                return bad(key, v, "a weight in [0, 1e6]");
            }
        }
        if !(self.stop_margin.is_finite() && (0.0..=100.0).contains(&self.stop_margin)) {
            return bad(
                "stop_margin",
                self.stop_margin,
                "a fraction of the travel in [0, 100] (0: terminate at the stops)",
            );
        }
        if !(self.duration_s.is_finite() && self.duration_s <= MAX_EPISODE_S) {
            return bad(
                "duration",
                self.duration_s,
                "an episode of at most 1000 s (its road is tabulated whole at each reset)",
            );
        }
        Ok(())
    }
}

/// What one step gave.
#[derive(Debug)]
pub struct StepOutcome {
    /// The step's reward.
    pub reward: f64,
    /// Why the episode was terminated at this step, if it was: the run's error, or the
    /// deflection past a stop.
    pub terminated: Option<String>,
    /// The episode reached its duration.
    pub truncated: bool,
    /// The reward's terms, unweighted: `a_w²` [m²/s⁴], `(ΔF_t / F_t,static)²` and
    /// `(s / s_stop)²` (NaN where the step failed).
    pub terms: [f64; 3],
}

/// The leg stepped by an agent; see the module's documentation.
#[derive(Clone)]
pub struct Episode {
    model: Model,
    settings: EpisodeSettings,
    /// The leg at rest, put on each episode's road.
    rest: CoSim,
    leg: CoSim,
    wk_rest: WeightingFilter,
    wk: WeightingFilter,
    range: [[f64; 2]; PAMS],
    static_tyre: f64,
    /// Travel to the stops [m]: below (negative) and above.
    travel: [f64; 2],
    ts: f64,
    cols: Cols,
    /// Steps of an episode.
    steps: u64,
    /// Steps taken in this episode.
    k: u64,
    over: bool,
    /// Run an episode started yet.
    started: bool,
    /// The largest cost (−reward) of a step in this episode.
    worst: f64,
}

/// Indices in the outputs' row of what the reward takes.
#[derive(Debug, Clone, Copy)]
struct Cols {
    acc: usize,
    tyre: usize,
    deflection: usize,
}

impl Cols {
    fn new() -> Self {
        let at = |name| column(name).expect("a trajectory column");
        Self {
            acc: at("body_acc_mps2"),
            tyre: at("tyre_force_n"),
            deflection: at("suspension_deflection_m"),
        }
    }
}

impl Episode {
    /// The leg of `model` with its muscles, for episodes of `settings`.
    pub fn new(model: &Model, settings: EpisodeSettings) -> Result<Self, ModelError> {
        model.validate()?;
        settings.validate()?;
        let ts = model.control.sample_period;
        Scenario {
            road: settings.road.clone(),
            speed_kmh: settings.speed_kmh,
            duration: settings.duration_s,
            // An episode records nothing; its length is bounded by MAX_EPISODE_S.
            record_every: Scenario::RECORD_START_ONLY,
        }
        .validate(ts)?;
        crate::solver::work::check_run(&model.solver, ts, settings.duration_s, "duration")?;
        let rest = CoSim::new(model, Actuation::PamForce, 0.0)?;
        let range = rest.command_range().expect("muscles are fitted");
        let static_tyre = rest.static_tyre_load();
        let wk_rest = WeightingFilter::new(Weighting::Wk, ts).map_err(|e| ModelError::Invalid {
            key: "control.sample_period".into(),
            value: ts.to_string(),
            allowed: e.to_string(),
        })?;
        let travel = [model.mpc.deflection_min_m, model.mpc.deflection_max_m];
        Ok(Self {
            model: model.clone(),
            steps: (settings.duration_s / ts).round() as u64,
            settings,
            leg: rest.clone(),
            rest,
            wk: wk_rest.clone(),
            wk_rest,
            range,
            static_tyre,
            travel,
            ts,
            cols: Cols::new(),
            k: 0,
            over: true,
            started: false,
            worst: 0.0,
        })
    }

    /// Starts an episode on the road of seed `seed`, the leg at rest at time 0.
    pub fn reset(&mut self, seed: u64) -> Result<(), RunError> {
        let mut road = self.settings.road.clone();
        road.set_seed(seed);
        let scenario = Scenario {
            road,
            speed_kmh: self.settings.speed_kmh,
            duration: self.settings.duration_s,
            record_every: 1,
        };
        let road: Arc<dyn kangaroo_road::Road> = Arc::from(build_road(&self.model, &scenario)?);
        self.leg = self.rest.clone().with_road(road)?;
        self.wk = self.wk_rest.clone();
        // The filter takes the sample at t = 0 as the run's metric does, so the two agree.
        self.wk.step(self.leg.outputs()?[self.cols.acc]);
        self.k = 0;
        self.over = false;
        self.started = true;
        self.worst = 0.0;
        Ok(())
    }

    /// The observation now, in the order of [`OBSERVATIONS`].
    pub fn observation(&mut self) -> Result<[f64; OBSERVATIONS.len()], RunError> {
        let s = self.leg.sensors()?;
        let (m, t) = (measurements(&s), s.muscle_tension);
        Ok(std::array::from_fn(|i| {
            if i < m.len() { m[i] } else { t[i - m.len()] }
        }))
    }

    /// The plant's state as a full-state controller reads it (`lqr`, [`PlantState`]).
    pub fn plant_state(&mut self) -> Result<PlantState, RunError> {
        Ok(self.leg.sensors()?.state)
    }

    /// The commands [N] of `action`, clipped to `[−1, 1]`; a NaN is an error naming it.
    pub fn commands(&self, action: [f64; PAMS]) -> Result<[f64; PAMS], ModelError> {
        let mut c = [0.0; PAMS];
        for i in 0..PAMS {
            let a = action[i];
            if a.is_nan() {
                return Err(ModelError::Invalid {
                    key: format!("action[{i}]"),
                    value: "NaN".into(),
                    allowed: "a number in [−1, 1] (beyond it is clipped)".into(),
                });
            }
            let a = a.clamp(-1.0, 1.0);
            let [lo, hi] = self.range[i];
            c[i] = if a >= 0.0 { a * hi } else { -a * lo };
        }
        Ok(c)
    }

    /// The muscles' command ranges at rest, [min, max] per muscle [N].
    pub fn command_range(&self) -> [[f64; 2]; PAMS] {
        self.range
    }

    /// Steps of an episode.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Steps taken in this episode.
    pub fn step_count(&self) -> u64 {
        self.k
    }

    /// The time of the current step's start [s].
    pub fn time(&self) -> f64 {
        self.leg.time()
    }

    /// Holds `action` over one controller sample. An episode must have been started
    /// ([`Episode::reset`]) and not be over.
    pub fn step(&mut self, action: [f64; PAMS]) -> Result<StepOutcome, ModelError> {
        if self.over {
            return Err(ModelError::Invalid {
                key: "step()".into(),
                value: if self.started {
                    "a call after the episode ended".into()
                } else {
                    "a call before the first reset()".into()
                },
                allowed: "a step of a running episode: call reset() to start one".into(),
            });
        }
        let commands = self.commands(action)?;
        self.leg.set_commands(commands);
        self.k += 1;
        let left = (self.steps - self.k) as f64 + 1.0;
        let outputs = match self.leg.step(self.ts).and_then(|()| self.leg.outputs()) {
            Ok(row) => *row,
            Err(e) => {
                self.over = true;
                return Ok(StepOutcome {
                    reward: -left * self.worst.max(self.settings.termination_penalty),
                    terminated: Some(e.to_string()),
                    truncated: false,
                    terms: [f64::NAN; 3],
                });
            }
        };
        let c = self.cols;
        let a_w = self.wk.step(outputs[c.acc]);
        let tyre = (outputs[c.tyre] - self.static_tyre) / self.static_tyre;
        let s = outputs[c.deflection];
        let stop = if s < 0.0 {
            self.travel[0]
        } else {
            self.travel[1]
        };
        let travel = s / stop;
        let terms = [a_w * a_w, tyre * tyre, travel * travel];
        let cost = terms[0]
            + self.settings.tyre_weight * terms[1]
            + self.settings.deflection_weight * terms[2];
        self.worst = self.worst.max(cost);
        if travel.abs() > 1.0 + self.settings.stop_margin {
            self.over = true;
            return Ok(StepOutcome {
                reward: -left * self.worst.max(self.settings.termination_penalty),
                terminated: Some(format!(
                    "the suspension deflection {} m at t = {:.3} s is past the bump stop at {stop} m by more than stop_margin = {} of the travel",
                    kangaroo_analysis::number(s),
                    self.leg.time(),
                    self.settings.stop_margin
                )),
                truncated: false,
                terms,
            });
        }
        let truncated = self.k >= self.steps;
        self.over = truncated;
        Ok(StepOutcome {
            reward: -cost,
            terminated: None,
            truncated,
            terms,
        })
    }
}
