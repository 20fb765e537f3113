//! The controller modes of a run: passive, the paper's fuzzy controller, the paper's PID.

use crate::error::ModelError;
use crate::model::Model;
use kangaroo_control::{Controller, PaperFuzzy, PaperFuzzyParams, PaperPid, Passive, PidParams};
use serde::{Deserialize, Serialize};

/// How the three PAM lines are commanded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// No actuator force.
    Passive,
    /// The Mamdani fuzzy controller of section 4.2.
    Fuzzy,
    /// One PID per line, section 4.3.
    Pid,
}

impl Mode {
    /// Every mode, in the paper's order.
    pub const ALL: [Mode; 3] = [Mode::Passive, Mode::Fuzzy, Mode::Pid];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Passive => "passive",
            Mode::Fuzzy => "fuzzy",
            Mode::Pid => "pid",
        }
    }

    /// Parses a `--mode` value.
    pub fn parse(s: &str) -> Result<Self, ModelError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| ModelError::Invalid {
                key: "--mode".into(),
                value: s.into(),
                allowed: "one of passive, fuzzy, pid".into(),
            })
    }

    /// A fresh controller for this mode, sampled at the model's period.
    pub fn controller(self, model: &Model) -> Result<Box<dyn Controller>, ModelError> {
        let ts = model.control.sample_period;
        let bad = |e: kangaroo_control::ControlError| ModelError::Invalid {
            key: "control".into(),
            value: self.name().into(),
            allowed: e.to_string(),
        };
        Ok(match self {
            Mode::Passive => Box::new(Passive),
            Mode::Fuzzy => {
                let mut p = PaperFuzzyParams::default();
                p.scaling.sample_period = ts;
                Box::new(PaperFuzzy::new(p).map_err(bad)?)
            }
            Mode::Pid => Box::new(
                PaperPid::new(PidParams {
                    sample_period: ts,
                    ..PidParams::default()
                })
                .map_err(bad)?,
            ),
        })
    }
}
