//! The air supply the muscles share: a reservoir fed by a compressor, and what the compressor
//! costs.

use serde::{Deserialize, Serialize};

use crate::gas::{R_AIR, T0, free_air_density};
use crate::{ATMOSPHERE, ActuatorError, BAR};

/// The band below its set pressure over which the compressor unloads \[Pa\], 0.1 bar: it
/// delivers in full at `p_set − band` and below, nothing at `p_set` and above, and in proportion
/// between (a pressure switch smoothed so that an ODE integrator can step through it).
pub const UNLOADER_BAND: f64 = 0.1 * BAR;

/// The reservoir and its compressor (`pam.supply.*`).
///
/// `Default`: 8 bar gauge, 2 bar above the DMSP-20's 6 bar, so that a muscle fills to 6 bar in
/// finite time through a subsonic valve; it is the maximum pressure of the common 8 bar class of
/// workshop and vehicle compressors, and above the 7 bar (100 psig) at which compressor
/// datasheets (CAGI) rate their specific power. A 10 l reservoir; 1 l/s of free air, what a 12 V
/// vehicle compressor of about 250 W delivers (the order of that class; not one datasheet's
/// figure). The efficiency 0.58 is the isothermal
/// efficiency of a compressor of typical specific power: CAGI datasheets give 5 to 7 kW per
/// m³/min of free air at 7 bar, and the isothermal work `p_atm ln(8.01/1.01)` is 3.5 kW per
/// m³/min, so 3.5/6 = 0.58 (blue-cas.com, *specific energy consumption*, citing CAGI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SupplyParams {
    /// Set pressure of the reservoir, gauge \[Pa\] (8e5).
    pub pressure: f64,
    /// Volume of the reservoir [m³] (0.01).
    pub volume: f64,
    /// Free-air delivery of the compressor [l/s] (1.0).
    pub delivery_lps: f64,
    /// Isothermal efficiency of the compressor [-]: ideal isothermal power over shaft power
    /// (0.58).
    pub compressor_efficiency: f64,
}

impl Default for SupplyParams {
    fn default() -> Self {
        Self {
            pressure: 8.0 * BAR,
            volume: 0.01,
            delivery_lps: 1.0,
            compressor_efficiency: 0.58,
        }
    }
}

impl SupplyParams {
    /// Checks every field; the error names the field (`supply.…`), its value, unit, range and a
    /// fix. The supply against the muscles' bias pressure is
    /// `PneumaticParams::validate`'s.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        use ActuatorError as E;
        E::check(
            "supply.pressure",
            self.pressure,
            "Pa",
            (0.0, 20.0 * BAR),
            false,
            "give the reservoir's gauge pressure, 8e5 Pa (8 bar), above the muscles' pressures",
        )?;
        E::check(
            "supply.volume",
            self.volume,
            "m3",
            (0.0, 10.0),
            false,
            "give the reservoir volume, 0.01 m3 (10 l)",
        )?;
        E::check(
            "supply.delivery_lps",
            self.delivery_lps,
            "l/s",
            (0.0, 1000.0),
            true,
            "give the compressor's free-air delivery, 1 l/s for a 12 V vehicle compressor",
        )?;
        E::check(
            "supply.compressor_efficiency",
            self.compressor_efficiency,
            "-",
            (0.0, 1.0),
            false,
            "give the isothermal efficiency, 0.58 for a compressor of 6 kW per m3/min at 7 bar",
        )
    }

    /// Mass flow [kg/s] the compressor delivers into the reservoir at absolute pressure `p`
    /// \[Pa\]: its free-air delivery as mass, unloaded over [`UNLOADER_BAND`] below the set
    /// pressure.
    pub fn compressor_mass_flow(&self, p: f64) -> f64 {
        let full = self.delivery_lps / 1000.0 * free_air_density();
        let set = self.pressure + ATMOSPHERE;
        full * ((set - p) / UNLOADER_BAND).clamp(0.0, 1.0)
    }

    /// `dp/dt` [Pa/s] of the reservoir's absolute pressure `p` \[Pa\] while the muscles draw
    /// `drawn` [kg/s] from it: isothermal (a steel reservoir holds its air at the ambient
    /// temperature), `dp/dt = R T0 / V (ṁ_compressor − ṁ_drawn)`.
    pub fn reservoir_rate(&self, p: f64, drawn: f64) -> f64 {
        R_AIR * T0 / self.volume * (self.compressor_mass_flow(p) - drawn)
    }

    /// The reservoir's fastest rate [1/s] while valves whose supply paths have the laminar
    /// slope `drawn_slope` [kg/(s·Pa)] in all draw from it: `R T0 / V` times that slope plus the
    /// compressor's unloader slope (full delivery over [`UNLOADER_BAND`]), linearising
    /// [`SupplyParams::reservoir_rate`].
    pub fn fastest_rate(&self, drawn_slope: f64) -> f64 {
        let full = self.delivery_lps / 1000.0 * free_air_density();
        R_AIR * T0 / self.volume * (drawn_slope + full / UNLOADER_BAND)
    }

    /// Ideal (isothermal) compressor power [W] to deliver `free_air_m3ps` [m³/s of free air] at
    /// this supply's pressure: `p_atm Q_free ln((p_s + p_atm)/p_atm)`, the isothermal work of
    /// compressing the free air from `p_atm` to the supply's absolute pressure.
    pub fn isothermal_power(&self, free_air_m3ps: f64) -> f64 {
        ATMOSPHERE * free_air_m3ps * ((self.pressure + ATMOSPHERE) / ATMOSPHERE).ln()
    }

    /// Shaft power [W] of the compressor for `free_air_m3ps`: the isothermal power divided by
    /// the efficiency.
    pub fn compressor_power(&self, free_air_m3ps: f64) -> f64 {
        self.isothermal_power(free_air_m3ps) / self.compressor_efficiency
    }
}

/// Free-air volume [m³] of `mass` [kg] of air: at the standard atmosphere and T0.
pub fn free_air_volume(mass: f64) -> f64 {
    mass / free_air_density()
}
