//! ISO 8608 road roughness: classes A–H and the displacement spectral density `Gd(n)`.
//!
//! ISO 8608:2016 §5 and Annex C: `Gd(n) = Gd(n₀) (n/n₀)^−w` with reference spatial frequency
//! `n₀ = 0.1` cycles/m, waviness `w = 2`, and class geometric means `Gd(n₀) = 16 · 4^k · 10⁻⁶ m³`
//! for k = 0 (class A) … 7 (class H). Two ways of turning the spectrum into a road are provided
//! ([`IsoMethod`]): [`crate::HarmonicRoad`] and [`crate::FilteredNoiseRoad`].

use serde::{Deserialize, Serialize};

use crate::RoadError;

/// ISO 8608 reference spatial frequency n₀ [cycles/m].
pub const N0: f64 = 0.1;

/// An ISO 8608 road class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub enum IsoClass {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl IsoClass {
    /// Every class, best road first.
    pub const ALL: [IsoClass; 8] = [
        IsoClass::A,
        IsoClass::B,
        IsoClass::C,
        IsoClass::D,
        IsoClass::E,
        IsoClass::F,
        IsoClass::G,
        IsoClass::H,
    ];

    /// The class letter.
    pub fn letter(self) -> char {
        b"ABCDEFGH"[self as usize] as char
    }

    /// The class for a letter (either case).
    pub fn from_letter(s: &str) -> Option<Self> {
        let mut chars = s.chars();
        let c = chars.next()?.to_ascii_uppercase();
        if chars.next().is_some() {
            return None;
        }
        Self::ALL.into_iter().find(|k| k.letter() == c)
    }

    /// Geometric-mean `Gd(n₀)` of the class [m³]: `16 · 4^k · 10⁻⁶` (ISO 8608 Table C.1).
    pub fn gd_n0(self) -> f64 {
        16.0 * 4f64.powi(self as i32) * 1e-6
    }

    /// The class whose geometric mean is exactly `gd_n0`, if any.
    pub fn from_gd_n0(gd_n0: f64) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.gd_n0() == gd_n0)
    }
}

/// How a random road is generated from its spectrum.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IsoMethod {
    /// Sum of cosines over a spatial band ([`crate::HarmonicRoad`]). The default: it reproduces
    /// Table 6 better than the filtered noise (see the crate documentation).
    #[default]
    Harmonic,
    /// First-order filtered white noise in time ([`crate::FilteredNoiseRoad`]).
    Filtered,
}

impl IsoMethod {
    /// The method's name in road specs.
    pub fn name(self) -> &'static str {
        match self {
            IsoMethod::Harmonic => "harmonic",
            IsoMethod::Filtered => "filtered",
        }
    }

    /// The method named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        [IsoMethod::Harmonic, IsoMethod::Filtered]
            .into_iter()
            .find(|m| m.name() == name)
    }
}

/// A displacement power spectral density `Gd(n) = Gd(n₀) (n/n₀)^−w` (one-sided, in space).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoadPsd {
    /// `Gd(n₀)` at n₀ = 0.1 cycles/m [m³] (class C, the paper's first random road: 256e-6).
    pub gd_n0: f64,
    /// Waviness w [-] (ISO 8608: 2).
    pub waviness: f64,
}

impl Default for RoadPsd {
    fn default() -> Self {
        RoadPsd::class(IsoClass::C)
    }
}

impl RoadPsd {
    /// The geometric mean spectrum of `class` with w = 2.
    pub fn class(class: IsoClass) -> Self {
        RoadPsd {
            gd_n0: class.gd_n0(),
            waviness: 2.0,
        }
    }

    /// Checks that both fields are usable.
    pub fn validate(&self) -> Result<(), RoadError> {
        let top = crate::limits::MAX_GD_N0;
        if !(self.gd_n0.is_finite() && self.gd_n0 > 0.0 && self.gd_n0 <= top) {
            return Err(RoadError::bad_value(
                "gd_n0",
                self.gd_n0,
                &format!("a number in (0, {top}] (class H is 0.016384)"),
                "m^3",
            ));
        }
        if !(self.waviness.is_finite() && self.waviness > 0.0 && self.waviness <= 5.0) {
            return Err(RoadError::bad_value(
                "w",
                self.waviness,
                "a number in (0, 5]",
                "-",
            ));
        }
        Ok(())
    }

    /// `Gd(n)` [m³] at spatial frequency `n` [cycles/m].
    pub fn gd(&self, n: f64) -> f64 {
        self.gd_n0 * (n / N0).powf(-self.waviness)
    }

    /// `∫ Gd(n) dn` over `[n_lo, n_hi]` [m²], in closed form: the variance in that band.
    pub fn band_variance(&self, n_lo: f64, n_hi: f64) -> f64 {
        self.band_moment(n_lo, n_hi, 0)
    }

    /// `∫ nᵏ Gd(n) dn` over `[n_lo, n_hi]` [m² (cycles/m)ᵏ], in closed form. With `k = 4` and
    /// `n = f/v` it gives the acceleration variance of a profile met at speed v:
    /// `σa² = (2π v)⁴ ∫ n⁴ Gd(n) dn` (each harmonic's acceleration is `ω²` times its height).
    pub fn band_moment(&self, n_lo: f64, n_hi: f64, k: i32) -> f64 {
        let p = k as f64 - self.waviness;
        let c = self.gd_n0 * N0.powf(self.waviness);
        if (p + 1.0).abs() < 1e-12 {
            c * (n_hi / n_lo).ln()
        } else {
            c * (n_hi.powf(p + 1.0) - n_lo.powf(p + 1.0)) / (p + 1.0)
        }
    }
}
