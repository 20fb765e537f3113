//! The controller modes of a run: passive, the paper's fuzzy controller and PID, the `bias`
//! baseline, skyhook, groundhook and hybrid damping, and the linear-quadratic regulator on the
//! full state or on an observer; one registry line each ([`REGISTRY`]).

use crate::error::ModelError;
use crate::leg::assemble::build_leg;
use crate::leg::pam_bank::PamBank;
use crate::model::model_file::Model;
use kangaroo_control::from_fis;
use kangaroo_control::{
    Bias, Commands, ControlError, Controller, FuzzyController, HybridDamper, HybridParams, Mamdani,
    PaperPid, Passive, Sensed, SensorOptions, Sensors, ZeroCommand, check_loop_shape, paper_spec,
};
use serde::{Deserialize, Serialize};

/// How the three PAM lines are commanded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// No muscles: the lines carry no actuator force.
    Passive,
    /// The Mamdani fuzzy controller of section 4.2, realised by the muscles.
    Fuzzy,
    /// One PID per line, section 4.3, realised by the muscles.
    Pid,
    /// Muscles fitted and held at their bias pressure, never commanded: the hardware without
    /// a controller, the muscles' friction acting.
    Bias,
    /// Every command zero, realised as every active mode's commands are (the bias tension
    /// held, the muscles' friction compensated): the plant a control law acts on, at rest.
    ZeroCommand,
    /// Skyhook damping of the body's absolute velocity (`[skyhook]`).
    Skyhook,
    /// Groundhook damping of the wheel's absolute velocity (`[skyhook]`).
    Groundhook,
    /// The blend of skyhook and groundhook (`[skyhook]`).
    Hybrid,
    /// The linear-quadratic regulator on the full state, ideally measured (`[lqr]`).
    Lqr,
    /// The linear-quadratic regulator on a Kalman observer of the body accelerometer and the
    /// deflection sensor (`[lqr]`).
    LqrObserver,
    /// The optimal linear preview regulator: full state and the road ahead (`[preview]`,
    /// `[preview_lqr]`).
    PreviewLqr,
    /// Constrained model predictive control: full state, the road ahead, the muscles' ranges
    /// (`[mpc]`).
    Mpc,
}

/// Builds a mode's controller with ideal sensors from the model.
type Build = fn(&Model) -> Result<Box<dyn Controller>, ModelError>;

/// Every mode: its name on the command line, what it is, and how its controller is built.
/// A new mode is a variant of [`Mode`] and one line here.
const REGISTRY: &[(Mode, &str, &str, Build)] = &[
    (
        Mode::Passive,
        "passive",
        "springs and dampers, no muscles",
        |_| Ok(Box::new(Passive)),
    ),
    (
        Mode::Fuzzy,
        "fuzzy",
        "the paper's fuzzy controller (section 4.2)",
        fuzzy_mode,
    ),
    (
        Mode::Pid,
        "pid",
        "the paper's PID controllers (section 4.3)",
        |m| Ok(Box::new(pid_controller(m)?)),
    ),
    (
        Mode::Bias,
        "bias",
        "muscles held at their bias pressure, no controller (the hardware's baseline)",
        |_| Ok(Box::new(Bias)),
    ),
    (
        Mode::ZeroCommand,
        "zero-command",
        "every command zero, realised like an active mode's (a control law's plant at rest)",
        |_| Ok(Box::new(ZeroCommand)),
    ),
    (
        Mode::Skyhook,
        "skyhook",
        "skyhook damping of the body velocity",
        |m| hybrid_mode(m, 1.0),
    ),
    (
        Mode::Groundhook,
        "groundhook",
        "groundhook damping of the wheel velocity",
        |m| hybrid_mode(m, 0.0),
    ),
    (
        Mode::Hybrid,
        "hybrid",
        "skyhook and groundhook blended by skyhook.blend",
        |m| hybrid_mode(m, m.skyhook.blend),
    ),
    (
        Mode::Lqr,
        "lqr",
        "linear-quadratic regulator on the full state (ideal measurement)",
        |m| Ok(Box::new(crate::linear::lqr_design::lqr_controller(m)?)),
    ),
    (
        Mode::LqrObserver,
        "lqr-observer",
        "linear-quadratic regulator on a Kalman observer (accelerometer, deflection)",
        |m| {
            Ok(Box::new(
                crate::linear::lqr_design::lqr_observer_controller(m)?,
            ))
        },
    ),
    (
        Mode::PreviewLqr,
        "preview-lqr",
        "discrete LQR with the road ahead fed forward (full state, [preview] sensor)",
        |m| {
            Ok(Box::new(
                crate::linear::preview_design::preview_lqr_controller(m)?,
            ))
        },
    ),
    (
        Mode::Mpc,
        "mpc",
        "constrained MPC: muscle ranges hard, stop travel and lift-off soft, the road ahead ([mpc])",
        |m| Ok(Box::new(crate::linear::mpc_design::mpc_controller(m)?)),
    ),
];

impl Mode {
    /// The paper's modes, in its order: what `reproduce` runs.
    pub const ALL: [Mode; 3] = [Mode::Passive, Mode::Fuzzy, Mode::Pid];

    /// Every mode the project has, the paper's first.
    pub const EVERY: [Mode; 12] = [
        Mode::Passive,
        Mode::Fuzzy,
        Mode::Pid,
        Mode::Bias,
        Mode::ZeroCommand,
        Mode::Skyhook,
        Mode::Groundhook,
        Mode::Hybrid,
        Mode::Lqr,
        Mode::LqrObserver,
        Mode::PreviewLqr,
        Mode::Mpc,
    ];

    fn entry(self) -> &'static (Mode, &'static str, &'static str, Build) {
        REGISTRY
            .iter()
            .find(|e| e.0 == self)
            .expect("every mode is registered")
    }

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        self.entry().1
    }

    /// What the mode is, in a few words.
    pub fn description(self) -> &'static str {
        self.entry().2
    }

    /// Every mode with what it is, one per line, for a command's help.
    pub fn help_list() -> String {
        Self::EVERY
            .iter()
            .map(|m| format!("  {}: {}", m.name(), m.description()))
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// Parses a `--mode` value, ignoring case (`Fuzzy` is `fuzzy`); an unknown name is an error
    /// that lists the modes and suggests the nearest one.
    pub fn parse(s: &str) -> Result<Self, ModelError> {
        let given = s.trim().to_ascii_lowercase();
        Self::EVERY
            .into_iter()
            .find(|m| m.name() == given)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::EVERY.iter().map(|m| m.name()).collect();
                let hint = names
                    .iter()
                    .min_by_key(|n| kangaroo_road::edit_distance(&given, n))
                    .filter(|n| kangaroo_road::edit_distance(&given, n) <= 2)
                    .map(|n| format!(" (did you mean `{n}`?)"))
                    .unwrap_or_default();
                ModelError::Invalid {
                    key: "--mode".into(),
                    value: s.into(),
                    allowed: format!("one of {}{hint}", names.join(", ")),
                }
            })
    }

    /// A fresh controller for this mode, sampled at the model's period, behind the model's
    /// sensor noise and delay (`control.sensors`) when any is set.
    pub fn controller(self, model: &Model) -> Result<Box<dyn Controller>, ModelError> {
        let controller = self.ideal_controller(model)?;
        let sensors = model.control.sensors;
        if self == Mode::Passive || ideal_sensors(&sensors) {
            return Ok(controller);
        }
        let sensed = Sensed::new(controller, sensors).map_err(|e| ModelError::Invalid {
            key: "control.sensors".into(),
            value: format!("{sensors:?}"),
            allowed: e.to_string(),
        })?;
        Ok(Box::new(sensed))
    }

    /// This mode's controller with ideal sensors.
    fn ideal_controller(self, model: &Model) -> Result<Box<dyn Controller>, ModelError> {
        (self.entry().3)(model)
    }
}

/// The fuzzy mode: the model's fuzzy controller, its output at rest subtracted if
/// `fuzzy.zero_at_rest`.
fn fuzzy_mode(model: &Model) -> Result<Box<dyn Controller>, ModelError> {
    let fuzzy = fuzzy_controller(model)?;
    Ok(if model.fuzzy.zero_at_rest {
        Box::new(ZeroAtRest::new(fuzzy))
    } else {
        Box::new(fuzzy)
    })
}

/// The skyhook family at blend `alpha` (1 skyhook, 0 groundhook), its body force shared
/// between the lines by their leverage ([`crate::modes::allocation`]).
fn hybrid_mode(model: &Model, alpha: f64) -> Result<Box<dyn Controller>, ModelError> {
    let s = &model.skyhook;
    let params = HybridParams {
        c_sky: s.c_sky,
        c_ground: s.c_ground,
        blend: alpha,
        allocation: crate::modes::allocation::body_force_allocation(model)?,
        velocity: s.velocity_estimate(),
        sample_period: model.control.sample_period,
    };
    HybridDamper::new(params)
        .map(|c| Box::new(c) as Box<dyn Controller>)
        .map_err(|e| ModelError::Invalid {
            key: "skyhook".into(),
            value: format!("{s:?}"),
            allowed: e.to_string(),
        })
}

/// The model's fuzzy controller: the paper's Table 2 system, or the `.fis` file named by
/// `fuzzy.fis_file`, with the `[fuzzy]` scaling factors and resolution.
pub fn fuzzy_controller(model: &Model) -> Result<FuzzyController, ModelError> {
    let f = &model.fuzzy;
    let bad = |key: &str, value: &str, e: ControlError| ModelError::Invalid {
        key: key.into(),
        value: value.into(),
        allowed: e.to_string(),
    };
    let spec = if f.fis_file.is_empty() {
        paper_spec(f.resolution).map_err(|e| bad("fuzzy.resolution", "", e))?
    } else {
        let text =
            kangaroo_analysis::read_text(std::path::Path::new(&f.fis_file)).map_err(|e| {
                ModelError::Invalid {
                    key: "fuzzy.fis_file".into(),
                    value: f.fis_file.clone(),
                    allowed: format!("a readable MATLAB .fis file ({e})"),
                }
            })?;
        let mut spec = from_fis(&text).map_err(|e| bad("fuzzy.fis_file", &f.fis_file, e))?;
        check_loop_shape(&spec).map_err(|e| bad("fuzzy.fis_file", &f.fis_file, e))?;
        spec.resolution = f.resolution;
        spec
    };
    let engine = Mamdani::new(spec).map_err(|e| bad("fuzzy", &f.fis_file, e))?;
    let params = f.params(model.control.sample_period);
    FuzzyController::new(engine, params.scaling).map_err(|e| bad("fuzzy", "", e))
}

/// A fuzzy controller with its output at `E = EC = 0` subtracted, so that it commands no force
/// at rest (`fuzzy.zero_at_rest`).
///
/// Table 2 is not odd-symmetric: with the paper's sets the centroid at `E = EC = 0` is about
/// +21.6 N on the foot line, a standing command that would move the leg off the Table 4 posture.
#[derive(Debug, Clone)]
pub struct ZeroAtRest {
    inner: FuzzyController,
    offset: [f64; 3],
}

impl ZeroAtRest {
    /// Wraps `inner`, taking its output at `E = EC = 0` as the offset.
    pub fn new(mut inner: FuzzyController) -> Self {
        let offset = inner.forces(0.0, 0.0);
        Self { inner, offset }
    }

    /// The subtracted output [N] (foot, calf, thigh).
    pub fn offset(&self) -> [f64; 3] {
        self.offset
    }
}

impl Controller for ZeroAtRest {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        let u = self.inner.update(sensors);
        std::array::from_fn(|i| u[i] - self.offset[i])
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
    fn sample_period(&self) -> Option<f64> {
        self.inner.sample_period()
    }
}

/// The model's PID controller, its output limits from the muscles if `pid.limits_from_pam`.
pub fn pid_controller(model: &Model) -> Result<PaperPid, ModelError> {
    let limits = if model.pid.limits_from_pam {
        pam_command_range(model)?
    } else {
        model.pid.output_limits
    };
    let params = model.pid.params(model.control.sample_period, limits);
    PaperPid::new(params).map_err(|e| ModelError::Invalid {
        key: "pid".into(),
        value: "".into(),
        allowed: e.to_string(),
    })
}

/// The force commands [min, max] each muscle can deliver at rest at the static posture [N]
/// (foot, calf, thigh).
pub fn pam_command_range(model: &Model) -> Result<[[f64; 2]; 3], ModelError> {
    let (mut leg, _) = build_leg(model)?;
    Ok(PamBank::fit(&model.pam, &mut leg.system)?.command_range())
}

/// `true` when `s` adds neither noise nor delay (its seed then does not matter).
fn ideal_sensors(s: &SensorOptions) -> bool {
    *s == SensorOptions {
        seed: s.seed,
        ..SensorOptions::default()
    }
}
