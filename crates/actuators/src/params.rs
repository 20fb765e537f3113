//! Parameters of the Festo DMSP-20 pneumatic artificial muscle (section 4.1, Table 1): the
//! muscle type ([`MuscleParams`]) and one muscle of it ([`PamParams`]).

use serde::{Deserialize, Serialize};

use crate::ActuatorError;

/// One bar in pascal: pressures in this crate are gauge pressures in Pa.
pub const BAR: f64 = 1.0e5;

/// The parameters of the muscle type, shared by every muscle of that type (Eq. 8, Eq. 9,
/// Table 1; Festo DMSP-20): everything but the nominal length, which is per muscle
/// ([`PamParams`]). `Default` is the paper's DMSP-20.
///
/// The braid angle is the one place where the defaults depart from Table 1. The Chou–Hannaford
/// coefficients `a = 3/tan²θ0` and `b = 1/sin²θ0` need `θ0` measured from the muscle axis.
/// Table 1 prints `θ0 = 68°`, `a = 0.6523` and `b = 1.1632`: `b` fits 68°, `a` fits 65°, and
/// with `a < b` Eq. 8 would push at every contraction. 68° is the angle from the radial
/// direction; from the axis it is `90° − 68° = 22°`, which gives `a = 18.38`, `b = 7.126` and a
/// DMSP-20-like 1.69 kN at 6 bar and no contraction. `a` and `b` are therefore computed from
/// [`braid_angle_deg`](Self::braid_angle_deg) and are not parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MuscleParams {
    /// Inner radius r0 of the tube \[m\] (section 4.1: 10 mm, the DMSP-20's 20 mm bore).
    pub radius: f64,
    /// Initial braid angle θ0 from the muscle axis [°] (Table 1 prints 68° from the radial
    /// direction; we use 90° − 68° = 22°). Must be below the magic angle 54.74°, where `a = b`.
    pub braid_angle_deg: f64,
    /// Force correction factor k0 of Eq. 9 [-] (section 4.1: 0.7984).
    pub k0: f64,
    /// Contraction correction factor k1 of Eq. 9 [-] (section 4.1: 1.2942).
    pub k1: f64,
    /// Coulomb friction F_r of Eq. 9 \[N\] (Table 1: 54.5).
    pub friction: f64,
    /// Length rate at which the friction reaches 76 % (tanh 1) of F_r [m/s] (not in the paper:
    /// 1e-3). It smooths `sign(dε/dt)` for the integrator; 0 gives the exact sign.
    pub friction_velocity: f64,
    /// Rubber wall thickness t_p \[m\] (Table 1: 3 mm).
    pub wall_thickness: f64,
    /// Elastic modulus E_p of the rubber \[Pa\] (Table 1: 0.00784 GPa). 0 switches the wall term
    /// f_t of Eq. 9 off.
    pub wall_modulus: f64,
    /// Highest gauge pressure \[Pa\] (DMSP-20: 6 bar).
    pub max_pressure: f64,
    /// Smallest contraction ε the model is evaluated at [-] (datasheet: 0, no pre-stretch).
    /// Lengths above `(1 − min_contraction) l0` are clamped and flagged.
    pub min_contraction: f64,
    /// Largest contraction ε the model is evaluated at [-] (DMSP-20 datasheet: 0.25).
    /// Shorter lengths are clamped and flagged.
    pub max_contraction: f64,
}

impl Default for MuscleParams {
    fn default() -> Self {
        Self {
            radius: 0.010,
            braid_angle_deg: 22.0,
            k0: 0.7984,
            k1: 1.2942,
            friction: 54.5,
            friction_velocity: 1.0e-3,
            wall_thickness: 0.003,
            wall_modulus: 7.84e6,
            max_pressure: 6.0 * BAR,
            min_contraction: 0.0,
            max_contraction: 0.25,
        }
    }
}

/// One pneumatic artificial muscle: its type's parameters and its nominal length.
///
/// `Default` is the paper's DMSP-20 on the foot (gastrocnemius) line; [`PamParams::calf`] and
/// [`PamParams::thigh`] change only the nominal length, as section 4.1 says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PamParams {
    /// The muscle type.
    pub muscle: MuscleParams,
    /// Nominal (relaxed, unpressurised) length l0 \[m\] (section 4.1: foot 0.250, calf 0.220,
    /// thigh 0.120).
    pub nominal_length: f64,
}

impl Default for PamParams {
    fn default() -> Self {
        Self {
            muscle: MuscleParams::default(),
            nominal_length: 0.250,
        }
    }
}

impl PamParams {
    /// The foot (gastrocnemius) muscle, heel to tibia midpoint: l0 = 0.250 m (section 4.1).
    pub fn foot() -> Self {
        Self::default().with_nominal_length(0.250)
    }

    /// The calf muscle, tibia midpoint to femur midpoint: l0 = 0.220 m (section 4.1).
    pub fn calf() -> Self {
        Self::default().with_nominal_length(0.220)
    }

    /// The thigh muscle, knee to the front of the body: l0 = 0.120 m (section 4.1).
    pub fn thigh() -> Self {
        Self::default().with_nominal_length(0.120)
    }

    /// The same muscle with another nominal length l0 \[m\].
    pub fn with_nominal_length(self, nominal_length: f64) -> Self {
        Self {
            nominal_length,
            ..self
        }
    }

    /// Checks every field; the error names the field, its value, unit, range and a fix.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        ActuatorError::check(
            "nominal_length",
            self.nominal_length,
            "m",
            (0.0, 10.0),
            false,
            "give the relaxed muscle length: 0.250, 0.220 or 0.120 m on foot, calf, thigh",
        )?;
        self.muscle.validate()
    }
}

impl MuscleParams {
    /// Chou–Hannaford coefficient `a = 3/tan²θ0` [-] (Eq. 8).
    pub fn a(&self) -> f64 {
        3.0 / self.braid_angle_deg.to_radians().tan().powi(2)
    }

    /// Chou–Hannaford coefficient `b = 1/sin²θ0` [-] (Eq. 8).
    pub fn b(&self) -> f64 {
        1.0 / self.braid_angle_deg.to_radians().sin().powi(2)
    }

    /// Contraction at which pressure stops producing force, `ε* = (1 − √(b/a))/k1` [-]
    /// (Eq. 9 with `a(1 − k1 ε)² = b`). 0.2915 for the defaults.
    pub fn pressure_free_contraction(&self) -> f64 {
        (1.0 - (self.b() / self.a()).sqrt()) / self.k1
    }

    /// Checks every field; the error names the field, its value, unit, range and a fix.
    ///
    /// NaN and infinite values are rejected. A validated muscle delivers a force that rises
    /// with pressure over the whole contraction range.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        use ActuatorError as E;
        E::check(
            "radius",
            self.radius,
            "m",
            (0.0, 0.1),
            false,
            "give the inner tube radius, 0.010 m for a DMSP-20",
        )?;
        E::check(
            "braid_angle_deg",
            self.braid_angle_deg,
            "deg",
            (0.0, 54.7),
            false,
            "measure the braid angle from the muscle axis (22 deg, not Table 1's 68 deg)",
        )?;
        E::check(
            "k0",
            self.k0,
            "-",
            (0.0, 10.0),
            false,
            "use the paper's 0.7984",
        )?;
        E::check(
            "k1",
            self.k1,
            "-",
            (0.0, 10.0),
            false,
            "use the paper's 1.2942",
        )?;
        E::check(
            "friction",
            self.friction,
            "N",
            (0.0, 1.0e4),
            true,
            "use Table 1's 54.5 N, or 0 for no friction",
        )?;
        E::check(
            "friction_velocity",
            self.friction_velocity,
            "m/s",
            (0.0, 10.0),
            true,
            "use 1e-3 m/s, or 0 for the exact sign function",
        )?;
        E::check(
            "wall_thickness",
            self.wall_thickness,
            "m",
            (0.0, 0.1),
            true,
            "use Table 1's 0.003 m",
        )?;
        E::check(
            "wall_modulus",
            self.wall_modulus,
            "Pa",
            (0.0, 1.0e10),
            true,
            "use Table 1's 7.84e6 Pa (0.00784 GPa), or 0 for no wall term",
        )?;
        E::check(
            "max_pressure",
            self.max_pressure,
            "Pa",
            (0.0, 6.0 * BAR),
            false,
            "the DMSP-20 is rated 0 to 6 bar: use 6e5 Pa or less",
        )?;
        E::check(
            "min_contraction",
            self.min_contraction,
            "-",
            (-0.1, 0.0),
            true,
            "use 0 (no pre-stretch) or a small negative pre-stretch such as -0.03",
        )?;
        let upper = self.pressure_free_contraction();
        E::check(
            "max_contraction",
            self.max_contraction,
            "-",
            (0.0, upper),
            false,
            "use the DMSP-20 datasheet's 0.25; it must stay below (1 - sqrt(b/a))/k1",
        )?;
        Ok(())
    }
}
