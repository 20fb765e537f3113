//! ISO 8608 random road as first-order filtered white noise in time (method (b)).
//!
//! The time-domain model common in vehicle dynamics (e.g. Yu Zhisheng, *Automobile Theory*):
//! `ż = −2π n₀₀ v z + 2π n₀ √(Gd(n₀) v) w(t)`, with `w` white noise of *one-sided* spectral
//! density 1 (`E[w(t) w(s)] = ½ δ(t − s)`), the convention under which the formula has ISO
//! 8608's level, and lower cut-off spatial frequency `n₀₀`.
//! It is an Ornstein–Uhlenbeck process with `a = 2π n₀₀ v` and `b = 2π n₀ √(Gd(n₀) v)`:
//!
//! * one-sided spatial spectrum `Gd(n₀) n₀²/(n² + n₀₀²)`: ISO 8608's `Gd(n)` for `n ≫ n₀₀`
//!   (`|H(f)|² = b²/(a² + (2πf)²)` in time, times v from time to space);
//! * stationary variance `σ² = b²/(4a) = π n₀² Gd(n₀)/(2 n₀₀)`, independent of the speed.
//!
//! With a fixed *temporal* cut-off `f₀` instead (`a = 2π f₀`, an option here) the variance
//! becomes `π n₀² Gd(n₀) v/(2 f₀)`, growing with speed as Table 6's RMS does.
//!
//! To be a deterministic function of `t`, the process is pre-generated on the grid `t_k = k Δt`
//! with its exact discretisation `z_{k+1} = e^{−aΔt} z_k + σ √(1 − e^{−2aΔt}) ξ_k`
//! (`ξ_k` standard normal, `z_0` drawn from the stationary law) and interpolated by a natural
//! cubic spline, which is C². The process has no derivative; `vz` and `az` are the spline's:
//! they are finite because the interpolant smooths at the grid spacing, and they grow as `Δt`
//! shrinks (`E[az²] ∝ b²/Δt³`). Beyond the generated duration the road holds its last value.

use serde::{Deserialize, Serialize};

use crate::error::check_speed;
use crate::iso8608::N0;
use crate::rng::Stream;
use crate::spline::CubicSpline;
use crate::{Road, RoadError, RoadPsd, RoadSample};

/// Parameters of the filtered-white-noise generator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilteredParams {
    /// Lower cut-off spatial frequency n₀₀ [cycles/m] (0.011, the common value).
    pub n00: f64,
    /// Fixed temporal cut-off f₀ [Hz] replacing `n₀₀ v` when set (none).
    pub f0: Option<f64>,
    /// Grid step Δt of the pre-generated process [s] (0.001).
    pub dt: f64,
}

impl Default for FilteredParams {
    fn default() -> Self {
        FilteredParams {
            n00: 0.011,
            f0: None,
            dt: 1e-3,
        }
    }
}

impl FilteredParams {
    /// Checks that every field is usable.
    pub fn validate(&self) -> Result<(), RoadError> {
        let low = crate::limits::MIN_WAVENUMBER;
        if !(self.n00.is_finite() && self.n00 >= low) {
            return Err(RoadError::bad_value(
                "n00",
                self.n00,
                &format!("a number of at least {low} (a 1 km wavelength)"),
                "cycles/m",
            ));
        }
        if let Some(f0) = self.f0.filter(|f| !(f.is_finite() && *f > 0.0)) {
            return Err(RoadError::bad_value("f0", f0, "a finite number > 0", "Hz"));
        }
        if !(self.dt.is_finite() && self.dt >= 1e-6 && self.dt <= 1.0) {
            return Err(RoadError::bad_value(
                "dt",
                self.dt,
                "a number in [1e-6, 1]",
                "s",
            ));
        }
        Ok(())
    }

    /// The filter pole `a` [1/s] at `speed` [m/s]: `2π n₀₀ v`, or `2π f₀` when `f0` is set.
    pub fn pole(&self, speed: f64) -> f64 {
        std::f64::consts::TAU * self.f0.unwrap_or(self.n00 * speed)
    }

    /// Closed-form stationary variance `b²/(4a)` [m²] for `psd` at `speed` [m/s] (noise of
    /// one-sided density 1): `π n₀² Gd(n₀)/(2 n₀₀)` (no speed dependence), or
    /// `π n₀² Gd(n₀) v/(2 f₀)` with a fixed `f₀`.
    pub fn stationary_variance(&self, psd: &RoadPsd, speed: f64) -> f64 {
        let b = std::f64::consts::TAU * N0 * (psd.gd_n0 * speed).sqrt();
        b * b / (4.0 * self.pole(speed))
    }
}

/// A pre-generated filtered-white-noise road met at a fixed speed.
#[derive(Debug, Clone, PartialEq)]
pub struct FilteredNoiseRoad {
    spline: CubicSpline,
}

/// Most grid points a filtered road may hold (memory guard on user input).
const MAX_POINTS: f64 = 5e7;

impl FilteredNoiseRoad {
    /// The road for `psd` (waviness must be 2), generated over `[0, duration]` [s] from `seed`.
    ///
    /// The same seed and `dt` give the same values on any shared part of two durations, except
    /// within a few grid steps of the shorter one's end (the spline's end condition).
    pub fn new(
        psd: &RoadPsd,
        params: &FilteredParams,
        seed: u64,
        speed: f64,
        duration: f64,
    ) -> Result<Self, RoadError> {
        psd.validate()?;
        params.validate()?;
        check_speed(speed)?;
        if psd.waviness != 2.0 {
            return Err(RoadError::bad_value(
                "w",
                psd.waviness,
                "2 (the first-order filter has waviness 2; use method=harmonic for others)",
                "-",
            ));
        }
        let steps = (duration / params.dt).ceil();
        if !(duration.is_finite() && duration > 0.0 && steps < MAX_POINTS) {
            return Err(RoadError::bad_value(
                "duration",
                duration,
                &format!("a number > 0 with duration/dt < {MAX_POINTS:e}"),
                "s",
            ));
        }
        let steps = (steps as usize).max(3);
        let sigma = params.stationary_variance(psd, speed).sqrt();
        let rho = (-params.pole(speed) * params.dt).exp();
        let kick = sigma * (1.0 - rho * rho).sqrt();
        let mut stream = Stream::new(seed);
        let mut z = Vec::with_capacity(steps + 1);
        z.push(sigma * stream.gaussian());
        for k in 0..steps {
            z.push(rho * z[k] + kick * stream.gaussian());
        }
        let t = (0..=steps).map(|k| k as f64 * params.dt).collect();
        Ok(FilteredNoiseRoad {
            spline: CubicSpline::new(t, z),
        })
    }

    /// The generated time span `[0, end]` [s].
    pub fn end(&self) -> f64 {
        self.spline.end() - self.spline.start()
    }
}

impl Road for FilteredNoiseRoad {
    fn sample(&self, t: f64) -> RoadSample {
        let (z, vz, az) = self.spline.eval(t);
        RoadSample { z, vz, az }
    }
}
