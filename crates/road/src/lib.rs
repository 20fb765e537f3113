//! Road excitations for the quarter-vehicle models: the vertical displacement of the road
//! under the tyre and its first two time derivatives, at a given vehicle speed.
//!
//! Every road gives `z`, `ż` and `z̈` in closed form (per harmonic, per event flank or per spline
//! segment), never by finite differences. Roads are built from a spec string, the CLI's
//! `--road` argument:
//!
//! ```
//! use kangaroo_road::{Road, RoadSpec};
//!
//! let spec = RoadSpec::parse("bump:height=0.1").unwrap();
//! let road = spec.build(10.0).unwrap(); // 36 km/h
//! let crest = road.sample(0.5 + 1.5707963267948966 / 2.0 / 10.0);
//! assert!((crest.z - 0.1).abs() < 1e-12);
//! assert!((crest.az + 80.0).abs() < 1e-9); // Table 6: ±80 m/s²
//! assert_eq!(spec.to_string(), "bump");
//! ```
//!
//! Kinds: [`Flat`], [`Sine`], [`Sweep`], [`Bump`] (and potholes), [`Step`], ISO 8608 random
//! roads ([`Iso8608`]: [`HarmonicRoad`] or [`FilteredNoiseRoad`]) and [`MeasuredProfile`]s.
//! [`grammar_help`] lists every key with unit and default. [`table6_comparison`] puts our
//! statistics of the paper's Table 6 inputs beside the printed ones.
//!
//! # Which random-road model is the default, against Table 6
//!
//! Sampled at 1 ms over 20 s, seed 1 (`cargo run -p kangaroo-road --example table6`), RMS of
//! road displacement [m] / acceleration [m/s²]:
//!
//! | row | paper | harmonic (default) | filtered, Δt = 1 ms |
//! | --- | --- | --- | --- |
//! | class C, 60 km/h | 0.0093 / 18.5 | 0.0170 / 48.2 | 0.0339 / 4219 |
//! | class D, 60 km/h | 0.0186 / 37.0 | 0.0340 / 96.3 | 0.0679 / 8439 |
//! | class D, 90 km/h | 0.0228 / 45.3 | 0.0305 / 216.9 | 0.0652 / 10335 |
//!
//! In closed form the harmonic road has `σ_z² = ∫ Gd dn` over 0.011–2.83 cycles/m
//! (C: 0.0152 m) and `σ_a² = Gd(n₀) n₀² (2πv)⁴ (n_max³ − n_min³)/3` (C, 60 km/h: 48.2 m/s²);
//! the filtered road has `σ_z² = π n₀² Gd(n₀)/n₀₀` (C: 0.0270 m) and an acceleration that only
//! exists through its interpolant and scales as `Δt^−3/2`. Both give a displacement RMS that does
//! not depend on speed, and both overestimate the paper's; the harmonic road is closer in
//! displacement and far closer in acceleration, so it is the default. The paper's class D rows
//! at 60 and 90 km/h differ by √(90/60) in all six statistics, minima and maxima included: its
//! generator produced one time history scaled by `√(Gd v)`, as a filter with a fixed temporal
//! cut-off does ([`FilteredParams::f0`], variance `π n₀² Gd(n₀) v/f₀`).
//!
//! Random roads are reproducible: the same seed gives the same random numbers bit for bit
//! (ChaCha8 seeded with `seed_from_u64`, uniforms and Box–Muller Gaussians made here).
#![warn(missing_docs)]

mod bump;
mod error;
mod fade;
mod filtered;
mod flat;
mod harmonic;
mod iso8608;
mod iso8608_road;
mod keys;
mod measured;
mod profile_columns;
mod rng;
mod shape;
mod sine;
mod spec;
mod spec_parse;
mod spline;
mod step;
mod sweep;
mod table6;
mod tabulated;

pub use bump::{Bump, BumpRoad};
pub use error::RoadError;
pub use fade::FadeIn;
pub use filtered::{FilteredNoiseRoad, FilteredParams};
pub use flat::Flat;
pub use harmonic::{HarmonicParams, HarmonicRoad, Spacing};
pub use iso8608::{IsoClass, IsoMethod, N0, RoadPsd};
pub use iso8608_road::Iso8608;
pub use keys::{KINDS, KeyDoc, edit_distance, grammar_help};
pub use measured::{Extend, MIN_POINTS, MeasuredProfile, MeasuredRoad};
pub use shape::EventShape;
pub use sine::Sine;
pub use spec::{MAX_TABLE_CELLS, RoadKind, RoadSpec, iso8608_spec};
pub use step::{Step, StepRoad};
pub use sweep::{Sweep, SweepLaw};
pub use table6::{
    PaperTable6Row, RoadStats, Table6Case, Table6Options, Table6Row, paper_table6, road_stats,
    table6_cases, table6_comparison,
};
pub use tabulated::Tabulated;

/// The road under the tyre at one instant: displacement and its exact time derivatives.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RoadSample {
    /// Vertical displacement [m].
    pub z: f64,
    /// Vertical velocity dz/dt [m/s].
    pub vz: f64,
    /// Vertical acceleration d²z/dt² [m/s²].
    pub az: f64,
}

/// A road profile as seen in time by a vehicle moving at a fixed speed.
pub trait Road: Send + Sync {
    /// The road under the tyre at time `t` [s].
    fn sample(&self, t: f64) -> RoadSample;
}

impl<R: Road + ?Sized> Road for Box<R> {
    fn sample(&self, t: f64) -> RoadSample {
        (**self).sample(t)
    }
}
