//! The three pneumatic artificial muscles (Festo DMSP-20) on the foot, calf and thigh lines:
//! their model-file parameters (`[pam]`) and the bank the plant uses to turn controller
//! commands into pressures (Eq. 9 inverted) and pressures into line tensions (Eq. 9).

use crate::error::ModelError;
use kangaroo_actuators::{
    ATMOSPHERE, ActuatorError, ForceLawKind, MuscleParams, Pam, PamParams, PneumaticMuscle,
    PneumaticParams, PressureLag, RealisationMode, SupplyParams, ValveParams,
};

/// Largest `step × rate` at which the classical RK4 is stable on a real eigenvalue −rate
/// (2.785; Hairer & Wanner, *Solving ODEs II*, IV.2), rounded down.
pub const RK4_STABLE: f64 = 2.78;
use serde::{Deserialize, Serialize};

/// Names of the three PAM lines, in actuator-index order.
pub const PAM_LINES: [&str; 3] = ["foot", "calf", "thigh"];

/// How a controller's force command becomes a pressure (`pam.realisation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RealisationKind {
    /// The muscle idles at `pam.bias_pressure`; a command is a change of tension around the
    /// bias tension, so negative commands are realised as less pull.
    Bias,
    /// The command is the tension itself; negative commands give 0 bar.
    PullOnly,
}

/// How the muscles' pressures follow the pressures their commands are realised as
/// (`pam.dynamics`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PamDynamics {
    /// Instant: the pressure is the commanded one, as in the paper.
    Ideal,
    /// A first-order lag of `pam.pressure_time_constant` (the default); a time constant of 0
    /// is `ideal`.
    Lag,
    /// Each muscle a chamber on its own 5/3 proportional valve, its pressure loop driving the
    /// spool to the commanded pressure as a set-point, all fed from one reservoir
    /// ([`kangaroo_actuators::PneumaticMuscle`], `pam.valve.*`, `pam.supply.*`).
    Valve,
}

impl PamDynamics {
    /// The level's name as a model file spells it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ideal => "ideal",
            Self::Lag => "lag",
            Self::Valve => "valve",
        }
    }
}

/// What differs between the three muscles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PamLineParams {
    /// Relaxed, unpressurised length l0 [m] (section 4.1: foot 0.250, calf 0.220, thigh 0.120).
    pub nominal_length: f64,
}

/// The `[pam]` section: the muscles and how commands are realised.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PamSettings {
    /// How a force command becomes a pressure (default `bias`).
    pub realisation: RealisationKind,
    /// Bias gauge pressure of the `bias` realisation [Pa] (default 3e5, mid-range).
    pub bias_pressure: f64,
    /// Time constant τ of the first-order valve and volume lag [s] (default 0.03, the
    /// [`PressureLag`] estimate for a DMSP-20 on a proportional valve); 0 is the paper's ideal,
    /// instant pressure.
    pub pressure_time_constant: f64,
    /// How the pressures follow their commands (default `lag`).
    pub dynamics: PamDynamics,
    /// The muscles' static force law (default `paper`, Eq. 9).
    pub force_law: ForceLawKind,
    /// Polytropic index n of the chamber air under `valve` [-].
    pub polytropic_index: f64,
    /// Dead volume of each muscle's fittings and tube under `valve` [m³].
    pub dead_volume: f64,
    /// Each muscle's valve under `valve` (`[pam.valve]`).
    pub valve: ValveParams,
    /// The reservoir and compressor (`[pam.supply]`): under `valve` the muscles draw from it;
    /// under every level its pressure and efficiency price the air the muscles use.
    pub supply: SupplyParams,
    /// DMSP-20 parameters shared by the three muscles (`[pam.muscle]`).
    pub muscle: MuscleParams,
    /// The foot (gastrocnemius) muscle.
    pub foot: PamLineParams,
    /// The calf muscle.
    pub calf: PamLineParams,
    /// The thigh muscle.
    pub thigh: PamLineParams,
}

impl Default for PamSettings {
    fn default() -> Self {
        let line = |p: PamParams| PamLineParams {
            nominal_length: p.nominal_length,
        };
        let air = PneumaticParams::default();
        Self {
            realisation: RealisationKind::Bias,
            bias_pressure: 3.0e5,
            pressure_time_constant: PressureLag::default().time_constant,
            dynamics: PamDynamics::Lag,
            force_law: ForceLawKind::Paper,
            polytropic_index: air.polytropic_index,
            dead_volume: air.dead_volume,
            valve: air.valve,
            supply: air.supply,
            muscle: MuscleParams::default(),
            foot: line(PamParams::foot()),
            calf: line(PamParams::calf()),
            thigh: line(PamParams::thigh()),
        }
    }
}

impl PamSettings {
    /// The full parameters of the muscle on line `i` (0 foot, 1 calf, 2 thigh).
    pub fn params(&self, i: usize) -> PamParams {
        PamParams {
            muscle: self.muscle,
            nominal_length: [self.foot, self.calf, self.thigh][i.min(2)].nominal_length,
        }
    }

    /// The realisation mode of the actuator layer.
    pub fn mode(&self) -> RealisationMode {
        match self.realisation {
            RealisationKind::Bias => RealisationMode::Bias {
                pressure: self.bias_pressure,
            },
            RealisationKind::PullOnly => RealisationMode::PullOnly,
        }
    }

    /// The valve lag: `pam.pressure_time_constant` under `lag`, instant under `ideal`. Under
    /// `valve` it is the lag the linearisation of `lqr` and the frontier keeps in place of the
    /// valve.
    pub fn lag(&self) -> PressureLag {
        match self.dynamics {
            PamDynamics::Ideal => PressureLag::instant(),
            PamDynamics::Lag | PamDynamics::Valve => PressureLag {
                time_constant: self.pressure_time_constant,
            },
        }
    }

    /// `self` with the pneumatics of `other`: its dynamics, force law, chambers, valves and
    /// supply (what a study on another level of pneumatics carries over to a model file
    /// tuned on the default one).
    pub fn with_pneumatics_of(self, other: &PamSettings) -> Self {
        Self {
            dynamics: other.dynamics,
            force_law: other.force_law,
            polytropic_index: other.polytropic_index,
            dead_volume: other.dead_volume,
            valve: other.valve,
            supply: other.supply,
            ..self
        }
    }

    /// The fastest rate [1/s] of the valve-fed muscles' pneumatics under `valve` (`None` under
    /// the other levels), with the key that sets it: each muscle's spool, chamber and pressure
    /// loop at its smallest chamber (the braid at `min_contraction` plus the dead volume) on a
    /// full supply ([`PneumaticMuscle::rates`]), and the reservoir's
    /// ([`SupplyParams::fastest_rate`]).
    pub fn fastest_rate(&self) -> Option<(f64, &'static str)> {
        if self.dynamics != PamDynamics::Valve {
            return None;
        }
        let pneumatics = self.pneumatics();
        let supply = self.supply.pressure + ATMOSPHERE;
        let mut fastest = (0.0, "pam.valve.bandwidth_hz");
        let mut slope = 0.0;
        for i in 0..PAM_LINES.len() {
            let p = self.params(i);
            let muscle = PneumaticMuscle::new(p, pneumatics).ok()?;
            let shortest = p.nominal_length * (1.0 - p.muscle.min_contraction);
            let r = muscle.rates(shortest, supply);
            slope += r.supply_slope;
            for (rate, key) in [
                (r.spool, "pam.valve.bandwidth_hz"),
                (r.chamber, "pam.valve.sonic_conductance"),
                (r.pressure_loop, "pam.valve.loop_kp"),
            ] {
                if rate > fastest.0 {
                    fastest = (rate, key);
                }
            }
        }
        let reservoir = self.supply.fastest_rate(slope);
        if reservoir > fastest.0 {
            fastest = (reservoir, "pam.supply.volume");
        }
        Some(fastest)
    }

    /// The largest fixed RK4 step [s] on which the valve-fed muscles are stable
    /// ([`RK4_STABLE`] over [`PamSettings::fastest_rate`]; `None` when there are no valves).
    pub fn largest_rk4_step(&self) -> Option<f64> {
        self.fastest_rate().map(|(rate, _)| RK4_STABLE / rate)
    }

    /// Checks that a fixed RK4 step `step` [s] is stable on the valve-fed muscles; the error
    /// names the key that sets the fastest rate, and the fixes.
    pub fn check_rk4_step(&self, step: f64) -> Result<(), ModelError> {
        let Some((rate, key)) = self.fastest_rate() else {
            return Ok(());
        };
        if step * rate <= RK4_STABLE {
            return Ok(());
        }
        let value = match key {
            "pam.valve.bandwidth_hz" => self.valve.bandwidth_hz,
            "pam.valve.sonic_conductance" => self.valve.sonic_conductance,
            "pam.valve.loop_kp" => self.valve.loop_kp,
            _ => self.supply.volume,
        };
        Err(ModelError::Invalid {
            key: key.into(),
            value: kangaroo_analysis::in_message(value),
            allowed: format!(
                "a value the solver can integrate: with it the valve-fed muscles' fastest rate is {rate:.4e} 1/s, and RK4 at solver.step = {step} s is stable only up to {:.4e} 1/s; give solver.step ≤ {:.3e} s, solver.method = \"dopri5\", or a {} {key}",
                RK4_STABLE / step,
                RK4_STABLE / rate,
                if key == "pam.supply.volume" {
                    "larger"
                } else {
                    "smaller"
                }
            ),
        })
    }

    /// The chambers, valves and supply of the valve-fed muscles.
    pub fn pneumatics(&self) -> PneumaticParams {
        PneumaticParams {
            polytropic_index: self.polytropic_index,
            dead_volume: self.dead_volume,
            valve: self.valve,
            supply: self.supply,
        }
    }

    /// The three muscles with their force law, validated; errors name the model key.
    pub fn pams(&self) -> Result<[Pam; 3], ModelError> {
        let one = |i: usize| {
            Pam::new(self.params(i), self.mode())
                .map(|p| p.with_force_law(self.force_law))
                .map_err(|e| self.key_error(e, Some(i)))
        };
        Ok([one(0)?, one(1)?, one(2)?])
    }

    /// Checks every `[pam]` key. The pneumatic keys are checked under every level: the supply
    /// prices the air of each, and it must be above the bias pressure, which the muscles reach
    /// through their valves.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.pams()?;
        PressureLag {
            time_constant: self.pressure_time_constant,
        }
        .validate()
        .map_err(|e| self.key_error(e, None))?;
        let bias = match self.mode() {
            RealisationMode::Bias { pressure } => Some(pressure),
            RealisationMode::PullOnly => None,
        };
        self.pneumatics()
            .validate(bias)
            .map_err(|e| self.key_error(e, None))
    }

    /// Maps an actuator error onto the model key it came from.
    pub(crate) fn key_error(&self, e: ActuatorError, line: Option<usize>) -> ModelError {
        let ActuatorError::OutOfRange {
            field,
            value,
            unit,
            range,
            fix,
        } = e;
        let key = match (field, line) {
            ("nominal_length", Some(i)) => format!("pam.{}.nominal_length", PAM_LINES[i]),
            ("pressure", _) => "pam.bias_pressure".into(),
            ("time_constant", _) => "pam.pressure_time_constant".into(),
            (f, None)
                if ["polytropic_index", "dead_volume"].contains(&f)
                    || f.starts_with("valve.")
                    || f.starts_with("supply.") =>
            {
                format!("pam.{f}")
            }
            (f, _) => format!("pam.muscle.{f}"),
        };
        ModelError::Invalid {
            key,
            value: kangaroo_analysis::in_message(value),
            allowed: format!("a value in {range} [{unit}] ({fix})"),
        }
    }
}
