//! The `[preview]` section of the model file, the road ahead as a look-ahead sensor reports it
//! to the controller, and the cost weights of the sampled designs (`[preview_lqr]`,
//! `[mpc.weights]`).

use crate::model::lqr_settings::{AccWeighting, LqrSettings};
use serde::{Deserialize, Serialize};

/// Most heights one preview reading holds (4 m at 1 mm… 16.7 mm spacing is 240).
pub const MAX_PREVIEW_SAMPLES: usize = 4096;

/// The `[preview]` section: a sensor of the road heights ahead of the tyre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PreviewSettings {
    /// How far ahead of the tyre the sensor sees [m]; 0 = no preview.
    pub distance_m: f64,
    /// Distance between two heights [m]; 0 = the vehicle's travel in one controller sample
    /// (16.7 mm at 60 km/h and 1 ms), so that the heights shift by exactly one each sample.
    pub spacing_m: f64,
    /// Standard deviation of each height's noise [m] (white, seeded by
    /// `control.sensors.seed`).
    pub height_noise_m: f64,
    /// Age of a reading when the controller gets it [s]: the look-ahead left is
    /// `distance_m − v · delay_s`.
    pub delay_s: f64,
}

impl Default for PreviewSettings {
    fn default() -> Self {
        Self {
            distance_m: 0.0,
            spacing_m: 0.0,
            height_noise_m: 0.0,
            delay_s: 0.0,
        }
    }
}

impl PreviewSettings {
    /// `true` when the controller sees the road ahead.
    pub fn is_on(&self) -> bool {
        self.distance_m > 0.0
    }

    /// The spacing at `speed` [m/s] and sample period `ts` [s].
    pub fn spacing(&self, speed: f64, ts: f64) -> f64 {
        if self.spacing_m > 0.0 {
            self.spacing_m
        } else {
            speed * ts
        }
    }

    /// Number of heights per reading at `speed` and `ts`: `0, s, 2s, …` up to the distance.
    pub fn samples(&self, speed: f64, ts: f64) -> usize {
        if !self.is_on() {
            return 0;
        }
        (self.distance_m / self.spacing(speed, ts) + 1e-9).floor() as usize + 1
    }

    /// How far beyond the tyre the last reading of a run reaches in time [s]: what the road
    /// must cover after the run's end.
    pub fn lookahead_time(&self, speed: f64) -> f64 {
        if self.is_on() && speed > 0.0 {
            (self.distance_m / speed - self.delay_s).max(0.0)
        } else {
            0.0
        }
    }

    /// The road velocities a controller sampled every `ts` at `speed` can take from a reading:
    /// one per sample of the look-ahead left after the delay.
    pub fn velocity_samples(&self, speed: f64, ts: f64) -> usize {
        if !self.is_on() || speed <= 0.0 {
            return 0;
        }
        let reach = self.distance_m - speed * self.delay_s;
        if reach <= 0.0 {
            return 0;
        }
        (reach / (speed * ts) + 1e-9).floor() as usize
    }
}

/// The cost weights of a sampled design (`[preview_lqr]`, `[mpc.weights]`), in `[lqr]`'s
/// units: `acc_weight a² + tyre_load_weight F_t² + deflection_weight s² + force_weight Σ u²`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LqWeights {
    /// Weight on the body acceleration squared [s⁴/m²], ≥ 0.
    pub acc_weight: f64,
    /// The acceleration weighted: `"flat"` or `"wk"` (ISO 2631-1).
    pub acc_weighting: AccWeighting,
    /// Weight on the dynamic tyre load squared [1/N²], ≥ 0.
    pub tyre_load_weight: f64,
    /// Weight on the suspension deflection squared [1/m²], ≥ 0.
    pub deflection_weight: f64,
    /// Weight on each force command squared [1/N²], > 0.
    pub force_weight: f64,
}

/// `[lqr]`'s weights (the embedded `[preview_lqr]` ones are tuned apart, `Model::default`).
impl Default for LqWeights {
    fn default() -> Self {
        let l = LqrSettings::default();
        Self {
            acc_weight: l.acc_weight,
            acc_weighting: l.acc_weighting,
            tyre_load_weight: l.tyre_load_weight,
            deflection_weight: l.deflection_weight,
            force_weight: l.force_weight,
        }
    }
}

impl LqWeights {
    /// These weights as `[lqr]`'s, the observer's keys from `base`.
    pub fn lqr(&self, base: &LqrSettings) -> LqrSettings {
        LqrSettings {
            acc_weight: self.acc_weight,
            acc_weighting: self.acc_weighting,
            tyre_load_weight: self.tyre_load_weight,
            deflection_weight: self.deflection_weight,
            force_weight: self.force_weight,
            ..*base
        }
    }
}

impl std::fmt::Display for LqWeights {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "acc_weight {:e}, tyre_load_weight {:e}, deflection_weight {:e}, force_weight {:e}",
            self.acc_weight, self.tyre_load_weight, self.deflection_weight, self.force_weight
        )
    }
}

impl LqWeights {
    /// The keys with their values under `section`, and a check of each: every weight ≥ 0,
    /// the force weight > 0, and some output weighted.
    pub(crate) fn problems(&self, section: &str) -> Vec<(String, f64, &'static str)> {
        let mut out = Vec::new();
        for (key, v) in [
            ("acc_weight", self.acc_weight),
            ("tyre_load_weight", self.tyre_load_weight),
            ("deflection_weight", self.deflection_weight),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                out.push((format!("{section}.{key}"), v, "zero or more (see [lqr])"));
            }
        }
        if !(self.force_weight > 0.0 && self.force_weight.is_finite()) {
            out.push((
                format!("{section}.force_weight"),
                self.force_weight,
                "a positive number [1/N²]",
            ));
        }
        if self.acc_weight + self.tyre_load_weight + self.deflection_weight <= 0.0 {
            out.push((
                format!("{section}.acc_weight"),
                self.acc_weight,
                "a weight > 0 on at least one of body acceleration, tyre load and deflection",
            ));
        }
        out
    }
}
