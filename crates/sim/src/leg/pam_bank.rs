//! The three muscles fitted to a leg: command realisation at the sampling instants and the line
//! tensions between them.
//!
//! At each sampling instant the controller's command `ΔF_i` (tension positive) is realised as
//! the pressure that Eq. 9 needs at the line's current length and rate ([`Pam::realise`]). That
//! commanded pressure is held until the next instant (zero-order hold). The actual pressure is
//! the commanded one (τ = 0) or follows it through a first-order lag (τ > 0, integrated by the
//! plant as three extra states). Between instants the line tension is Eq. 9 at the actual
//! pressure and the current length and rate, so a muscle's own stiffness and friction act
//! continuously.
//!
//! With valve-fed muscles (`pam.dynamics = "valve"`, [`ValveBank`]) the commanded pressure is
//! instead the set-point of each muscle's pressure loop, and the actual pressure is a state of
//! its chamber.
//!
//! In the `bias` realisation every muscle pulls with its bias tension `F_bias(l_s)` at the static
//! length `l_s`. Fitting the muscles takes that tension off the spring preloads of their lines, so
//! the Table 4 posture stays the static equilibrium.

use crate::error::ModelError;
use crate::leg::valve_bank::ValveBank;
use crate::model::pam_settings::{PAM_LINES, PamDynamics, PamSettings};
use kangaroo_actuators::{Pam, PressureLag, Realisation};
use kangaroo_mechanics::{System, Workspace};

/// Number of muscles (foot, calf, thigh).
pub const PAMS: usize = 3;

/// The muscles on the leg's three actuated lines.
#[derive(Debug, Clone)]
pub struct PamBank {
    /// The muscles, by actuator index (0 foot, 1 calf, 2 thigh).
    pub pams: [Pam; PAMS],
    /// Valve lag from commanded to actual pressure (without [`PamBank::valves`]; with them,
    /// the lag a linearisation keeps in their place).
    pub lag: PressureLag,
    /// The valve-fed pneumatics, under `pam.dynamics = "valve"`.
    pub valves: Option<ValveBank>,
    /// Index in `System::lines` of the line each muscle acts on.
    pub lines: [usize; PAMS],
    /// Line lengths at the static posture [m].
    pub static_length: [f64; PAMS],
    /// Tension at the static length and the initial pressure, taken off the spring preloads [N].
    pub static_force: [f64; PAMS],
    /// Commanded gauge pressure held since the last sampling instant [Pa].
    pub pressure_cmd: [f64; PAMS],
}

impl PamBank {
    /// Fits the muscles of `settings` to `system`, at rest at its reference posture: finds the
    /// actuated lines, starts every muscle at its realisation of a zero command and subtracts the
    /// resulting static tension from the spring preloads of the lines.
    pub fn fit(settings: &PamSettings, system: &mut System) -> Result<Self, ModelError> {
        let pams = settings.pams()?;
        let mut lines = [0; PAMS];
        for (i, slot) in lines.iter_mut().enumerate() {
            *slot = system
                .lines
                .iter()
                .position(|l| l.actuator == Some(i))
                .ok_or_else(|| ModelError::Invalid {
                    key: "pam".into(),
                    value: PAM_LINES[i].into(),
                    allowed: format!("a leg with an actuated {} line", PAM_LINES[i]),
                })?;
        }
        let lengths = lines.map(|k| system.lines[k].reference_length);
        for i in 0..PAMS {
            let p = pams[i].params();
            let eps = (p.nominal_length - lengths[i]) / p.nominal_length;
            if !(p.muscle.min_contraction..=p.muscle.max_contraction).contains(&eps) {
                return Err(ModelError::Invalid {
                    key: format!("pam.{}.nominal_length", PAM_LINES[i]),
                    value: p.nominal_length.to_string(),
                    allowed: format!(
                        "a nominal length in [{:.4}, {:.4}] m: the {} line is {:.4} m long at the static posture, so this muscle would rest at a contraction of {:.1} %, outside its working range [{}, {}] %",
                        lengths[i] / (1.0 - p.muscle.min_contraction),
                        lengths[i] / (1.0 - p.muscle.max_contraction),
                        PAM_LINES[i],
                        lengths[i],
                        100.0 * eps,
                        100.0 * p.muscle.min_contraction,
                        100.0 * p.muscle.max_contraction
                    ),
                });
            }
        }
        let mut static_force = [0.0; PAMS];
        let mut pressure_cmd = [0.0; PAMS];
        for i in 0..PAMS {
            let r = pams[i].realise(0.0, lengths[i], 0.0);
            pressure_cmd[i] = r.pressure;
            static_force[i] = pams[i].force(lengths[i], 0.0, r.pressure);
            system.lines[lines[i]].preload -= static_force[i];
        }
        let valves = match settings.dynamics {
            PamDynamics::Valve => Some(
                ValveBank::new(&pams, settings.pneumatics())
                    .map_err(|e| settings.key_error(e, None))?,
            ),
            PamDynamics::Ideal | PamDynamics::Lag => None,
        };
        Ok(Self {
            pams,
            lag: settings.lag(),
            valves,
            lines,
            static_length: lengths,
            static_force,
            pressure_cmd,
        })
    }

    /// The same muscles with the first-order lag [`PamBank::lag`] in place of their valves:
    /// what a linearisation takes.
    pub fn without_valves(&self) -> Self {
        Self {
            valves: None,
            ..self.clone()
        }
    }

    /// The commands [min, max] each muscle can deliver at rest at its static length [N].
    pub fn command_range(&self) -> [[f64; 2]; PAMS] {
        std::array::from_fn(|i| {
            let r = self.pams[i].realise(0.0, self.static_length[i], 0.0);
            [r.command_min, r.command_max]
        })
    }

    /// Realises `commands` [N] at the line lengths and rates of the last evaluation in `ws` and
    /// holds the resulting pressures until the next call.
    pub fn command(&mut self, commands: &[f64; PAMS], ws: &Workspace) -> [Realisation; PAMS] {
        std::array::from_fn(|i| {
            let st = &ws.lines[self.lines[i]];
            let r = self.pams[i].realise(commands[i], st.length, st.rate);
            self.pressure_cmd[i] = r.pressure;
            r
        })
    }
}
