//! One valve-fed muscle as a state with a right-hand side: chamber pressure, spool position and
//! pressure-loop integrator, for an ODE integrator to carry.

use crate::chamber::chamber_pressure_rate;
use crate::pressure_loop::PressureLoop;
use crate::spool::{spool_openings, spool_rate};
use crate::volume::{braid_sin_cos, volume_rate_with, volume_with};
use crate::{ATMOSPHERE, ActuatorError, PamParams, PneumaticParams};

/// The fastest rates of one muscle's pneumatics [1/s] ([`PneumaticMuscle::rates`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PneumaticRates {
    /// The spool's corner, 2π `bandwidth_hz`.
    pub spool: f64,
    /// The chamber's in the laminar branch of a fully open path (`sonic_conductance`,
    /// `dead_volume`).
    pub chamber: f64,
    /// The pressure loop's through the chamber (`loop_kp`).
    pub pressure_loop: f64,
    /// The laminar slope `∂ṁ/∂p1` of a fully open path at the supply [kg/(s·Pa)].
    pub supply_slope: f64,
}

/// The state of one muscle's air and valve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirState {
    /// Absolute chamber pressure \[Pa\].
    pub pressure: f64,
    /// Spool position x in [−1, 1] (> 0 opens supply → chamber, < 0 chamber → exhaust).
    pub spool: f64,
    /// Integrator of the pressure loop, in spool units.
    pub integral: f64,
}

impl AirState {
    /// A chamber at gauge pressure `gauge` \[Pa\], the spool closed and the integrator empty.
    pub fn at_gauge(gauge: f64) -> Self {
        Self {
            pressure: gauge + ATMOSPHERE,
            spool: 0.0,
            integral: 0.0,
        }
    }

    /// The chamber's gauge pressure \[Pa\], the pressure the force law takes.
    pub fn gauge(&self) -> f64 {
        self.pressure - ATMOSPHERE
    }

    /// `self + h · rate`, the update an explicit integrator makes.
    pub fn advanced(&self, rate: &AirRate, h: f64) -> Self {
        Self {
            pressure: self.pressure + h * rate.pressure,
            spool: self.spool + h * rate.spool,
            integral: self.integral + h * rate.integral,
        }
    }
}

/// The time derivative of an [`AirState`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirRate {
    /// `dp/dt` [Pa/s].
    pub pressure: f64,
    /// `dx/dt` [1/s].
    pub spool: f64,
    /// `dI/dt` [1/s].
    pub integral: f64,
}

/// What drives the spool.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ValveDrive {
    /// A spool command in [−1, 1] (clamped), open loop.
    Spool(f64),
    /// A gauge pressure set-point \[Pa\] for the pressure loop (the realised pressure of
    /// [`crate::Realisation::pressure`]).
    Setpoint(f64),
}

/// The mass flows through the two paths of one valve [kg/s].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirFlows {
    /// Supply → chamber (negative if the chamber is above the supply).
    pub supply: f64,
    /// Chamber → exhaust.
    pub exhaust: f64,
}

impl AirFlows {
    /// Net flow into the chamber [kg/s].
    pub fn net_in(&self) -> f64 {
        self.supply - self.exhaust
    }
}

/// The right-hand side at one instant, with what it was made of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirStep {
    /// The derivative of the state.
    pub rate: AirRate,
    /// The flows through the valve.
    pub flows: AirFlows,
    /// The spool command in [−1, 1].
    pub command: f64,
    /// Whether the command was clamped (the loop asked for more than the valve can open).
    pub saturated: bool,
}

/// One muscle on its valve: the chamber of [`crate::chamber_pressure_rate`] with the braid's
/// volume ([`volume`](fn@crate::volume)) plus the dead volume, the ISO 6358 paths of
/// [`crate::Iso6358`], the spool of [`crate::spool_rate`] and the loop of [`PressureLoop`].
///
/// The supply's absolute pressure is an input, so that the muscles can share a reservoir whose
/// state the caller carries ([`crate::SupplyParams::reservoir_rate`]); the exhaust is the
/// atmosphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PneumaticMuscle {
    params: PamParams,
    pneumatics: PneumaticParams,
    /// `(sin θ0, cos θ0)` of the braid, which every chamber volume takes.
    braid: (f64, f64),
}

impl PneumaticMuscle {
    /// The muscle `params` on the valve and chamber of `pneumatics`, both validated.
    pub fn new(params: PamParams, pneumatics: PneumaticParams) -> Result<Self, ActuatorError> {
        params.validate()?;
        pneumatics.validate(None)?;
        Ok(Self {
            params,
            pneumatics,
            braid: braid_sin_cos(&params),
        })
    }

    /// The muscle's parameters.
    pub fn params(&self) -> &PamParams {
        &self.params
    }

    /// The pneumatic parameters.
    pub fn pneumatics(&self) -> &PneumaticParams {
        &self.pneumatics
    }

    /// Chamber volume [m³] at `length` \[m\]: braid plus dead volume. The braid's volume is
    /// taken at the length clamped to the working stroke ([`PneumaticMuscle::working_length`]).
    pub fn chamber_volume(&self, length: f64) -> f64 {
        volume_with(&self.params, self.braid, self.working_length(length, 0.0).0)
            + self.pneumatics.dead_volume
    }

    /// `length` \[m\] and its `rate` [m/s] clamped to the muscle's working stroke
    /// (`min_contraction` … `max_contraction`), the rate 0 outside it. The force law is clamped
    /// there too ([`crate::Pam::contraction`]); the braid's volume formula would go on to a
    /// volume of 0 at a stretch of 1/cos θ0 (a contraction of −7.9 % for the DMSP-20), which
    /// a braid cannot reach.
    pub fn working_length(&self, length: f64, rate: f64) -> (f64, f64) {
        let (l0, m) = (self.params.nominal_length, &self.params.muscle);
        let (shortest, longest) = (
            l0 * (1.0 - m.max_contraction),
            l0 * (1.0 - m.min_contraction),
        );
        if length < shortest {
            (shortest, 0.0)
        } else if length > longest {
            (longest, 0.0)
        } else {
            (length, rate)
        }
    }

    /// The fastest rate of the muscle's pneumatics at `length` \[m\] and a supply at the
    /// absolute pressure `supply` \[Pa\], in 1/s: the spool's corner 2π f, or the chamber's rate
    /// in the laminar branch of a fully open path, n R T0 k_lam / V, where k_lam = ∂ṁ/∂p is that
    /// branch's slope ([`crate::Iso6358`]) and V the chamber's volume (linearising
    /// dp/dt = n R T0 ṁ / V of [`crate::chamber_pressure_rate`]). An explicit Runge–Kutta step h
    /// is stable for h · rate below about 2.8 (RK4 on the real axis; Hairer & Wanner, *Solving
    /// ODEs II*, IV.2).
    pub fn fastest_rate(&self, length: f64, supply: f64) -> f64 {
        let r = self.rates(length, supply);
        r.spool.max(r.chamber).max(r.pressure_loop)
    }

    /// The rates [`PneumaticMuscle::fastest_rate`] takes the largest of, each set by its own
    /// keys, and the laminar slope `∂ṁ/∂p1` of a fully open path at the supply [kg/(s·Pa)] (what
    /// the muscle's draw adds to the reservoir's rate, [`crate::SupplyParams::fastest_rate`]).
    ///
    /// The pressure loop's rate is its gain through the chamber: `kp` times the choked flow of a
    /// fully open path per unit spool, `C ρ0 p_s`, times `n R T0 / V`.
    pub fn rates(&self, length: f64, supply: f64) -> PneumaticRates {
        let path = self.pneumatics.valve.path(1.0);
        let delta = 0.5 * (1.0 - path.laminar_ratio);
        let k_lam = path.mass_flow(supply, supply * (1.0 - delta)) / (supply * delta);
        let n = self.pneumatics.polytropic_index;
        let per_mass = n * crate::R_AIR * crate::T0 / self.chamber_volume(length);
        let choked = path.mass_flow(supply, 0.0);
        PneumaticRates {
            spool: 2.0 * std::f64::consts::PI * self.pneumatics.valve.bandwidth_hz,
            chamber: per_mass * k_lam,
            pressure_loop: self.pneumatics.valve.loop_kp * choked * per_mass,
            supply_slope: k_lam,
        }
    }

    /// The pressure loop of the valve.
    pub fn pressure_loop(&self) -> PressureLoop {
        PressureLoop {
            kp: self.pneumatics.valve.loop_kp,
            ki: self.pneumatics.valve.loop_ki,
        }
    }

    /// The flows through the valve at spool position `spool`, chamber pressure `chamber` and
    /// supply pressure `supply` (both absolute \[Pa\]).
    pub fn flows(&self, spool: f64, chamber: f64, supply: f64) -> AirFlows {
        let valve = &self.pneumatics.valve;
        let (to_chamber, to_exhaust) = spool_openings(valve.dead_band, spool);
        let zero = |opening: f64| opening <= 0.0;
        AirFlows {
            supply: if zero(to_chamber) {
                0.0
            } else {
                valve.path(to_chamber).mass_flow(supply, chamber)
            },
            exhaust: if zero(to_exhaust) {
                0.0
            } else {
                valve.path(to_exhaust).mass_flow(chamber, ATMOSPHERE)
            },
        }
    }

    /// The right-hand side at `state`, with the spool driven by `drive`, the muscle at `length`
    /// \[m\] changing at `length_rate` [m/s] (both clamped to the working stroke,
    /// [`PneumaticMuscle::working_length`]) and the supply at absolute pressure `supply` \[Pa\].
    pub fn derivative(
        &self,
        state: &AirState,
        drive: ValveDrive,
        length: f64,
        length_rate: f64,
        supply: f64,
    ) -> AirStep {
        let valve = &self.pneumatics.valve;
        let (command, saturated, integral) = match drive {
            ValveDrive::Spool(u) => (u.clamp(-1.0, 1.0), !(-1.0..=1.0).contains(&u), 0.0),
            ValveDrive::Setpoint(p_set) => {
                let pi = self.pressure_loop();
                let error = p_set - state.gauge();
                let (u, sat) = pi.command(state.integral, error);
                (u, sat, pi.integral_rate(state.integral, error))
            }
        };
        let flows = self.flows(state.spool, state.pressure, supply);
        let (length, length_rate) = self.working_length(length, length_rate);
        let v = volume_with(&self.params, self.braid, length) + self.pneumatics.dead_volume;
        let dv = volume_rate_with(&self.params, self.braid, length, length_rate);
        AirStep {
            rate: AirRate {
                pressure: chamber_pressure_rate(
                    self.pneumatics.polytropic_index,
                    state.pressure,
                    v,
                    dv,
                    flows.net_in(),
                ),
                spool: spool_rate(valve.bandwidth_hz, state.spool, command),
                integral,
            },
            flows,
            command,
            saturated,
        }
    }

    /// One classical fourth-order Runge–Kutta step of `h` \[s\] with the drive, length, length
    /// rate and supply held; returns the new state and the right-hand side at the start.
    pub fn rk4_step(
        &self,
        state: &AirState,
        drive: ValveDrive,
        length: f64,
        length_rate: f64,
        supply: f64,
        h: f64,
    ) -> (AirState, AirStep) {
        let f = |s: &AirState| self.derivative(s, drive, length, length_rate, supply);
        let k1 = f(state);
        let k2 = f(&state.advanced(&k1.rate, 0.5 * h)).rate;
        let k3 = f(&state.advanced(&k2, 0.5 * h)).rate;
        let k4 = f(&state.advanced(&k3, h)).rate;
        let sum = |a: f64, b: f64, c: f64, d: f64| (a + 2.0 * b + 2.0 * c + d) / 6.0;
        let rate = AirRate {
            pressure: sum(k1.rate.pressure, k2.pressure, k3.pressure, k4.pressure),
            spool: sum(k1.rate.spool, k2.spool, k3.spool, k4.spool),
            integral: sum(k1.rate.integral, k2.integral, k3.integral, k4.integral),
        };
        (state.advanced(&rate, h), k1)
    }
}
