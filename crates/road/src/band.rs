//! Named readings of the random road's band: the ISO spatial band or the paper's fixed
//! temporal band.
//!
//! A harmonic ISO 8608 road covers either a spatial band `[n_min, n_max]` (cycles/m), the same
//! at every speed, or a temporal band `[f_min, f_max]` (Hz), which at speed `v` is the spatial
//! band `[f_min/v, f_max/v]`. For waviness 2 the temporal band gives, in closed form,
//! `σz² = Gd(n₀) n₀² v (1/f₁ − 1/f₂)` and `σa² = (2π)⁴ Gd(n₀) n₀² v (f₂³ − f₁³)/3`
//! ([`crate::Iso8608::variance`], [`crate::Iso8608::acceleration_variance`]), so the RMS grows
//! as `√v` at a fixed class, as the paper's Table 6 does.

use serde::{Deserialize, Serialize};

use crate::HarmonicParams;

/// The paper's frequency range (Fig. 13), read as the random roads' temporal band [Hz].
pub const PAPER_BAND_HZ: [f64; 2] = [0.5, 25.0];

/// A named band of the harmonic ISO 8608 road (the spec key `band`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Band {
    /// `band=iso`: the spatial band 0.011–2.83 cycles/m at every speed (the default).
    #[default]
    Iso,
    /// `band=paper`: the fixed temporal band 0.5–25 Hz ([`PAPER_BAND_HZ`]).
    Paper,
}

impl Band {
    /// Both readings, the paper's first.
    pub const ALL: [Band; 2] = [Band::Paper, Band::Iso];

    /// The reading's name in road specs.
    pub fn name(self) -> &'static str {
        match self {
            Band::Iso => "iso",
            Band::Paper => "paper",
        }
    }

    /// The reading named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|b| b.name() == name)
    }

    /// A one-line description with the band's edges and unit.
    pub fn describe(self) -> String {
        let d = HarmonicParams::default();
        match self {
            Band::Iso => format!("ISO spatial band {}–{} cycles/m", d.n_min, d.n_max),
            Band::Paper => format!(
                "fixed temporal band {}–{} Hz",
                PAPER_BAND_HZ[0], PAPER_BAND_HZ[1]
            ),
        }
    }

    /// `params` with this reading's band (harmonic count and spacing kept).
    pub fn apply(self, params: &HarmonicParams) -> HarmonicParams {
        let d = HarmonicParams::default();
        let (f_min, f_max) = match self {
            Band::Iso => (None, None),
            Band::Paper => (Some(PAPER_BAND_HZ[0]), Some(PAPER_BAND_HZ[1])),
        };
        HarmonicParams {
            n_min: d.n_min,
            n_max: d.n_max,
            f_min,
            f_max,
            ..*params
        }
    }

    /// The reading `params` are exactly in, if any.
    pub fn of(params: &HarmonicParams) -> Option<Self> {
        Self::ALL.into_iter().find(|b| b.apply(params) == *params)
    }
}
