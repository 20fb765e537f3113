//! ISO 8608 random road by harmonic superposition (method (a)).
//!
//! `z(x) = Σᵢ Aᵢ cos(2π nᵢ x + φᵢ)` with `x = v t` and seeded uniform phases `φᵢ ∈ [0, 2π)`.
//! The band `[n_min, n_max]` (or the temporal band `[f_min, f_max]` met at speed v, i.e.
//! `[f_min/v, f_max/v]`) is cut into `N` intervals; harmonic `i` sits in the middle of its
//! interval and carries that interval's exact variance, `Aᵢ²/2 = ∫ Gd(n) dn`
//! (ISO 8608:2016 Annex F; Cebon & Newland's sum of sinusoids). The derivatives in time are
//! exact: `ż = −Σ Aᵢ ωᵢ sin(·)`, `z̈ = −Σ Aᵢ ωᵢ² cos(·)`, `ωᵢ = 2π nᵢ v`.

use serde::{Deserialize, Serialize};

use crate::error::check_speed;
use crate::rng::Stream;
use crate::{Road, RoadError, RoadPsd, RoadSample};

/// How the harmonics are placed in the band.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Spacing {
    /// Equal ratios `e_{j+1}/e_j`, harmonic at the geometric centre. The default: every octave
    /// gets the same number of harmonics (200 over 0.011–2.83 cycles/m: 25 per octave).
    #[default]
    Log,
    /// Equal widths, harmonic at the arithmetic centre. With few harmonics the low octaves, which
    /// hold most of the displacement variance, get none or one.
    Linear,
}

impl Spacing {
    /// The spacing's name in road specs.
    pub fn name(self) -> &'static str {
        match self {
            Spacing::Log => "log",
            Spacing::Linear => "linear",
        }
    }

    /// The spacing named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        [Spacing::Log, Spacing::Linear]
            .into_iter()
            .find(|s| s.name() == name)
    }
}

/// The band and the number of harmonics of a [`HarmonicRoad`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HarmonicParams {
    /// Lowest spatial frequency [cycles/m] (0.011, the usual lower cut-off n₀₀).
    pub n_min: f64,
    /// Highest spatial frequency [cycles/m] (2.83, the upper end of ISO 8608's band).
    pub n_max: f64,
    /// Lowest temporal frequency [Hz]; with `f_max` it replaces `[n_min, n_max]` by
    /// `[f_min/v, f_max/v]` at speed v (none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f_min: Option<f64>,
    /// Highest temporal frequency [Hz], given together with `f_min` (none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f_max: Option<f64>,
    /// Number of harmonics N [-] (200).
    pub harmonics: usize,
    /// Placement of the harmonics.
    pub spacing: Spacing,
}

impl Default for HarmonicParams {
    fn default() -> Self {
        HarmonicParams {
            n_min: 0.011,
            n_max: 2.83,
            f_min: None,
            f_max: None,
            harmonics: 200,
            spacing: Spacing::Log,
        }
    }
}

impl HarmonicParams {
    /// Checks that every field is usable.
    pub fn validate(&self) -> Result<(), RoadError> {
        let low = crate::limits::MIN_WAVENUMBER;
        if !(self.n_min.is_finite() && self.n_min >= low) {
            return Err(RoadError::bad_value(
                "n_min",
                self.n_min,
                &format!("a number of at least {low} (a 1 km wavelength)"),
                "cycles/m",
            ));
        }
        let top = crate::limits::MAX_WAVENUMBER;
        if !(self.n_max.is_finite() && self.n_max > self.n_min && self.n_max <= top) {
            return Err(RoadError::bad_value(
                "n_max",
                self.n_max,
                &format!("a number > n_min = {} and at most {top}", self.n_min),
                "cycles/m",
            ));
        }
        match (self.f_min, self.f_max) {
            (None, None) => {}
            (Some(lo), Some(hi)) => {
                let low = crate::limits::MIN_FREQUENCY;
                if !(lo.is_finite() && lo >= low) {
                    return Err(RoadError::bad_value(
                        "f_min",
                        lo,
                        &format!("a number of at least {low}"),
                        "Hz",
                    ));
                }
                let top = crate::limits::MAX_FREQUENCY;
                if !(hi.is_finite() && hi > lo && hi <= top) {
                    return Err(RoadError::bad_value(
                        "f_max",
                        hi,
                        &format!("a number > f_min = {lo} and at most {top:e}"),
                        "Hz",
                    ));
                }
            }
            (Some(v), None) | (None, Some(v)) => {
                let (key, other) = if self.f_min.is_some() {
                    ("f_min", "f_max")
                } else {
                    ("f_max", "f_min")
                };
                return Err(RoadError::bad_value(
                    key,
                    v,
                    &format!("a temporal band: give {other} too (or band=paper)"),
                    "Hz",
                ));
            }
        }
        if !(1..=100_000).contains(&self.harmonics) {
            return Err(RoadError::bad_value(
                "harmonics",
                self.harmonics,
                "an integer in 1..=100000",
                "-",
            ));
        }
        Ok(())
    }

    /// The spatial band `[n_lo, n_hi]` [cycles/m] met at `speed` [m/s]: `[f_min/v, f_max/v]`
    /// for a temporal band, else `[n_min, n_max]`.
    pub fn band(&self, speed: f64) -> (f64, f64) {
        match (self.f_min, self.f_max) {
            (Some(lo), Some(hi)) => (lo / speed, hi / speed),
            _ => (self.n_min, self.n_max),
        }
    }
}

/// A sum-of-cosines random road met at a fixed speed.
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicRoad {
    /// Amplitudes Aᵢ [m].
    amplitudes: Vec<f64>,
    /// Temporal angular frequencies ωᵢ = 2π nᵢ v [rad/s].
    omegas: Vec<f64>,
    /// Phases φᵢ [rad].
    phases: Vec<f64>,
}

impl HarmonicRoad {
    /// The road with spectrum `psd` over `params`' band, phases from `seed`, at `speed` [m/s].
    pub fn new(
        psd: &RoadPsd,
        params: &HarmonicParams,
        seed: u64,
        speed: f64,
    ) -> Result<Self, RoadError> {
        psd.validate()?;
        params.validate()?;
        check_speed(speed)?;
        let n = params.harmonics;
        let (lo, hi) = params.band(speed);
        let edge = |j: usize| match params.spacing {
            Spacing::Log => lo * (hi / lo).powf(j as f64 / n as f64),
            Spacing::Linear => lo + (hi - lo) * j as f64 / n as f64,
        };
        let mut stream = Stream::new(seed);
        let mut road = HarmonicRoad {
            amplitudes: Vec::with_capacity(n),
            omegas: Vec::with_capacity(n),
            phases: Vec::with_capacity(n),
        };
        for j in 0..n {
            let (a, b) = (edge(j), edge(j + 1));
            let centre = match params.spacing {
                Spacing::Log => (a * b).sqrt(),
                Spacing::Linear => 0.5 * (a + b),
            };
            road.amplitudes.push((2.0 * psd.band_variance(a, b)).sqrt());
            road.omegas.push(std::f64::consts::TAU * centre * speed);
            road.phases.push(std::f64::consts::TAU * stream.uniform());
        }
        let sum = |f: &dyn Fn(f64, f64) -> f64| -> f64 {
            (road.amplitudes.iter().zip(&road.omegas))
                .map(|(&a, &w)| f(a, w).abs())
                .sum()
        };
        crate::error::check_peaks(
            "n_min, n_max, f_min, f_max, gd_n0",
            format!(
                "band {lo:?}–{hi:?} cycles/m at {speed:?} m/s, Gd(n0)={:?} m³",
                psd.gd_n0
            ),
            &[sum(&|a, _| a), sum(&|a, w| a * w), sum(&|a, w| a * w * w)],
        )?;
        Ok(road)
    }

    /// The exact variance of the profile, `Σ Aᵢ²/2` [m²].
    pub fn variance(&self) -> f64 {
        self.amplitudes.iter().map(|a| a * a / 2.0).sum()
    }
}

/// Steps between exact re-evaluations of the phasors in [`HarmonicRoad::grid`].
const REANCHOR: usize = 1024;

impl HarmonicRoad {
    /// The road at `t_k = k · step`, `k = 0 … count − 1`, by rotating each harmonic's phasor
    /// `e^{i(ωt + φ)}` by `e^{iωΔt}` from one grid point to the next (two complex products per
    /// harmonic instead of a `sin_cos`), re-anchored exactly every 1024 points so that rounding
    /// cannot accumulate beyond ~1e-13 relative. Pure arithmetic: the same on every platform.
    ///
    /// Between two anchors the harmonics are taken [`GRID_GROUP`] at a time over every point,
    /// their phasors rotated side by side (independent recurrences the compiler puts in
    /// vector registers), and added to each point in harmonic order: the same operations in
    /// the same order as one point at a time, so the same bits.
    ///
    /// On an x86-64 processor with AVX2 the same code runs compiled for AVX2 (the same
    /// operations on wider registers, nothing fused: the same bits).
    pub fn grid(&self, step: f64, count: usize) -> Vec<RoadSample> {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2, the only feature the function is compiled for.
            return unsafe { self.grid_avx2(step, count) };
        }
        self.grid_here(step, count)
    }

    /// [`HarmonicRoad::grid`] compiled for AVX2.
    ///
    /// # Safety
    /// The processor must have AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn grid_avx2(&self, step: f64, count: usize) -> Vec<RoadSample> {
        self.grid_here(step, count)
    }

    /// [`HarmonicRoad::grid`] for the instruction set it is compiled into.
    #[inline(always)]
    fn grid_here(&self, step: f64, count: usize) -> Vec<RoadSample> {
        let n = self.amplitudes.len();
        let rot: Vec<(f64, f64)> = self.omegas.iter().map(|w| (w * step).sin_cos()).collect();
        // `a · ω · s` is `(a · ω) · s`: the products once per harmonic, the same bits.
        let aw: Vec<f64> = self
            .amplitudes
            .iter()
            .zip(&self.omegas)
            .map(|(a, w)| a * w)
            .collect();
        let aww: Vec<f64> = aw.iter().zip(&self.omegas).map(|(a, w)| a * w).collect();
        let mut out = vec![RoadSample::default(); count];
        for (c, points) in out.chunks_mut(REANCHOR).enumerate() {
            let t = (c * REANCHOR) as f64 * step;
            let mut i = 0;
            while i < n {
                let g = GRID_GROUP.min(n - i);
                let h = Harmonics {
                    a: &self.amplitudes[i..i + g],
                    aw: &aw[i..i + g],
                    aww: &aww[i..i + g],
                    rot: &rot[i..i + g],
                };
                let anchor = |j: usize| (self.omegas[i + j] * t + self.phases[i + j]).sin_cos();
                if g == GRID_GROUP {
                    h.add_group::<GRID_GROUP>(std::array::from_fn(anchor), points);
                } else {
                    for j in 0..g {
                        h.at(j).add_group::<1>([anchor(j)], points);
                    }
                }
                i += g;
            }
        }
        out
    }
}

/// Harmonics added to a table side by side by [`HarmonicRoad::grid`].
pub const GRID_GROUP: usize = 8;

/// Consecutive harmonics of a [`HarmonicRoad`] with their per-harmonic products.
struct Harmonics<'a> {
    a: &'a [f64],
    aw: &'a [f64],
    aww: &'a [f64],
    rot: &'a [(f64, f64)],
}

impl Harmonics<'_> {
    /// Harmonic `j` alone.
    fn at(&self, j: usize) -> Self {
        Harmonics {
            a: &self.a[j..=j],
            aw: &self.aw[j..=j],
            aww: &self.aww[j..=j],
            rot: &self.rot[j..=j],
        }
    }

    /// Adds the `G` harmonics, phasors `(sin, cos)` at the first point `ph`, to `points`.
    #[inline(always)]
    fn add_group<const G: usize>(&self, mut ph: [(f64, f64); G], points: &mut [RoadSample]) {
        let a: [f64; G] = std::array::from_fn(|j| self.a[j]);
        let aw: [f64; G] = std::array::from_fn(|j| self.aw[j]);
        let aww: [f64; G] = std::array::from_fn(|j| self.aww[j]);
        let rot: [(f64, f64); G] = std::array::from_fn(|j| self.rot[j]);
        for r in points {
            for j in 0..G {
                let (s, c) = ph[j];
                r.z += a[j] * c;
                r.vz -= aw[j] * s;
                r.az -= aww[j] * c;
                let (sr, cr) = rot[j];
                ph[j] = (s * cr + c * sr, c * cr - s * sr);
            }
        }
    }
}

impl Road for HarmonicRoad {
    fn sample(&self, t: f64) -> RoadSample {
        let mut out = RoadSample::default();
        for ((a, w), p) in self.amplitudes.iter().zip(&self.omegas).zip(&self.phases) {
            let (s, c) = (w * t + p).sin_cos();
            out.z += a * c;
            out.vz -= a * w * s;
            out.az -= a * w * w * c;
        }
        out
    }
}

#[cfg(test)]
mod grid_tests {
    use super::*;

    /// The table one point at a time, every harmonic in turn: what [`HarmonicRoad::grid`]
    /// must equal bit for bit.
    fn grid_point_by_point(road: &HarmonicRoad, step: f64, count: usize) -> Vec<RoadSample> {
        let n = road.amplitudes.len();
        let rot: Vec<(f64, f64)> = road.omegas.iter().map(|w| (w * step).sin_cos()).collect();
        let mut ph = vec![(0.0, 0.0); n];
        let mut out = Vec::with_capacity(count);
        for k in 0..count {
            if k % REANCHOR == 0 {
                let t = k as f64 * step;
                for (i, p) in ph.iter_mut().enumerate() {
                    *p = (road.omegas[i] * t + road.phases[i]).sin_cos();
                }
            }
            let mut r = RoadSample::default();
            for i in 0..n {
                let (s, c) = ph[i];
                let (a, w) = (road.amplitudes[i], road.omegas[i]);
                r.z += a * c;
                r.vz -= a * w * s;
                r.az -= a * w * w * c;
                let (sr, cr) = rot[i];
                ph[i] = (s * cr + c * sr, c * cr - s * sr);
            }
            out.push(r);
        }
        out
    }

    #[test]
    fn grid_is_the_point_by_point_sum_bit_for_bit() {
        let psd = RoadPsd::class(crate::IsoClass::C);
        // 200 harmonics (groups only), 13 (groups and a remainder), 3 (remainder only); counts
        // across re-anchors and not a multiple of them.
        for (harmonics, count) in [(200, 2500), (13, 1025), (3, 7), (5, 0)] {
            let params = HarmonicParams {
                harmonics,
                ..HarmonicParams::default()
            };
            let road = HarmonicRoad::new(&psd, &params, 3, 16.7).unwrap();
            let bits = |g: &[RoadSample]| -> Vec<[u64; 3]> {
                g.iter()
                    .map(|r| [r.z.to_bits(), r.vz.to_bits(), r.az.to_bits()])
                    .collect()
            };
            let got = road.grid(2.5e-4, count);
            assert_eq!(got.len(), count);
            assert!(
                bits(&got) == bits(&grid_point_by_point(&road, 2.5e-4, count)),
                "{harmonics} harmonics, {count} points"
            );
        }
    }

    #[test]
    fn grid_matches_direct_sampling() {
        let psd = RoadPsd::class(crate::IsoClass::D);
        let road = HarmonicRoad::new(&psd, &HarmonicParams::default(), 7, 25.0).unwrap();
        let step = 2.5e-4;
        let grid = road.grid(step, 5000);
        let (mut ez, mut ea, mut sz, mut sa) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for (k, g) in grid.iter().enumerate() {
            let e = road.sample(k as f64 * step);
            ez = ez.max((e.z - g.z).abs());
            ea = ea.max((e.az - g.az).abs());
            sz = sz.max(e.z.abs());
            sa = sa.max(e.az.abs());
        }
        assert!(
            ez < 1e-12 * sz && ea < 1e-12 * sa,
            "{ez} of {sz}, {ea} of {sa}"
        );
    }
}
