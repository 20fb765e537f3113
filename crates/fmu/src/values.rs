//! Getting and setting an instance's variables by value reference, with the checks that name
//! the variable: finite inputs, parameters only before initialisation ends (their values are
//! checked together when the model is built).

use crate::instance::{FmuError, Instance, State, err};
use crate::variables::{DYNAMICS, DYNAMICS_LEVELS, Slot, actuation_value, dynamics_value};
use kangaroo_sim::Actuation;

impl Instance {
    /// Sets the float variable `vr` to `value`.
    pub fn set_f64(&mut self, vr: u32, value: f64) -> Result<(), FmuError> {
        if !value.is_finite() {
            return err(format!(
                "{} = {value}: the value must be a finite number",
                self.vars.name(vr)
            ));
        }
        match self.vars.slot(vr) {
            Some(Slot::Road(i)) => {
                self.road[i] = value;
                if let Some(sim) = &mut self.sim {
                    sim.set_roads(&self.road);
                }
            }
            Some(Slot::Command(i)) => {
                self.commands[i] = value;
                self.push_commands();
            }
            Some(Slot::Pressure(i)) => {
                if value < 0.0 {
                    return err(format!(
                        "{} = {value} bar: a gauge pressure must be >= 0 bar",
                        self.vars.name(vr)
                    ));
                }
                self.pressures_bar[i] = value;
                self.push_commands();
            }
            Some(Slot::Parameter(i)) => {
                // Checked with the others when the model is built (at the end of
                // initialisation): a host sets parameters in its own order, and a value may be
                // valid only with another's new value (a CG behind the old wheelbase).
                self.settable_parameter(vr)?;
                self.params[i] = value;
                self.sim = None;
            }
            _ => {
                return err(format!(
                    "{}: not a settable Float64 variable",
                    self.vars.name(vr)
                ));
            }
        }
        Ok(())
    }

    /// The float variable `vr`.
    pub fn get_f64(&mut self, vr: u32) -> Result<f64, FmuError> {
        match self.vars.slot(vr) {
            Some(Slot::Time) => Ok(self.time()),
            Some(Slot::Road(i)) => Ok(self.road[i]),
            Some(Slot::Command(i)) => Ok(self.commands[i]),
            Some(Slot::Pressure(i)) => Ok(self.pressures_bar[i]),
            Some(Slot::Parameter(i)) => Ok(self.params[i]),
            Some(Slot::Channel(c)) => {
                if self.state == State::Instantiated {
                    return err(format!(
                        "{}: outputs are known from initialization mode on",
                        self.vars.name(vr)
                    ));
                }
                let sim = self.sim()?;
                sim.output(c).map_err(|e| FmuError(e.to_string()))
            }
            _ => err(format!("{}: not a Float64 variable", self.vars.name(vr))),
        }
    }

    /// The Boolean variable `vr` (a bump stop's contact flag).
    pub fn get_bool(&mut self, vr: u32) -> Result<bool, FmuError> {
        match self.vars.slot(vr) {
            Some(Slot::StopContact(i)) => {
                if self.state == State::Instantiated {
                    return err(format!(
                        "{}: outputs are known from initialization mode on",
                        self.vars.name(vr)
                    ));
                }
                self.sim()?
                    .stop_contact(i)
                    .map_err(|e| FmuError(e.to_string()))
            }
            _ => err(format!("{}: not a Boolean variable", self.vars.name(vr))),
        }
    }

    /// The enumeration `vr` (the actuation or the muscles' dynamics, 1-based as in the model
    /// description).
    pub fn get_enum(&self, vr: u32) -> Result<i64, FmuError> {
        match self.vars.slot(vr) {
            Some(Slot::Actuation) => Ok(actuation_value(self.actuation)),
            Some(Slot::Dynamics) => Ok(dynamics_value(self.dynamics).unwrap_or(0)),
            _ => err(format!(
                "{}: not an Enumeration variable",
                self.vars.name(vr)
            )),
        }
    }

    /// Sets the enumeration `vr` (the actuation or the muscles' dynamics) to `value`.
    pub fn set_enum(&mut self, vr: u32, value: i64) -> Result<(), FmuError> {
        match self.vars.slot(vr) {
            Some(Slot::Actuation) => {
                self.settable_parameter(vr)?;
                let Some(a) = Actuation::ALL
                    .into_iter()
                    .find(|a| actuation_value(*a) == value)
                else {
                    let names: Vec<String> = Actuation::ALL
                        .iter()
                        .map(|a| format!("{} ({})", actuation_value(*a), a.name()))
                        .collect();
                    return err(format!(
                        "actuation = {value}: must be one of {}",
                        names.join(", ")
                    ));
                };
                self.actuation = a;
                self.sim = None;
                Ok(())
            }
            Some(Slot::Dynamics) => {
                self.settable_parameter(vr)?;
                let Some(&(level, _)) = usize::try_from(value)
                    .ok()
                    .and_then(|v| v.checked_sub(1))
                    .and_then(|i| DYNAMICS_LEVELS.get(i))
                else {
                    let names: Vec<String> = DYNAMICS_LEVELS
                        .iter()
                        .zip(1..)
                        .map(|((n, _), v)| format!("{v} ({n})"))
                        .collect();
                    return err(format!(
                        "{DYNAMICS} = {value}: must be one of {}",
                        names.join(", ")
                    ));
                };
                self.dynamics = level;
                self.sim = None;
                Ok(())
            }
            _ => err(format!(
                "{}: not an Enumeration variable",
                self.vars.name(vr)
            )),
        }
    }
}
