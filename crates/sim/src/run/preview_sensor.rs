//! The look-ahead sensor of a run (`[preview]`): at each controller sample, the heights of the
//! road the run drives at `0, s, 2s, …` up to `preview.distance_m` ahead of the tyre, as read
//! `preview.delay_s` ago, each with seeded white noise of `preview.height_noise_m`.
//!
//! The road is a function of time at the run's constant speed `v`, so a point `d` ahead of
//! where the tyre was `δ` ago is under the tyre at `t − δ + d / v`: the heights are the road's
//! at those instants (at 0 for a point the tyre had passed before the run began).

use crate::error::ModelError;
use crate::model::preview_settings::{MAX_PREVIEW_SAMPLES, PreviewSettings};
use kangaroo_control::{RoadPreview, SplitMix64};
use kangaroo_road::Road;

/// The sensor and its reading's buffer.
#[derive(Debug, Clone)]
pub(crate) struct PreviewSensor {
    heights: Vec<f64>,
    spacing: f64,
    speed: f64,
    delay: f64,
    noise: f64,
    rng: SplitMix64,
}

impl PreviewSensor {
    /// The sensor of `settings` on `road` at `speed` [m/s] for a controller sampled every `ts`
    /// [s], its noise seeded by `seed`; `None` when the preview is off. A spacing finer than
    /// the road's own data, or a reading of more than [`MAX_PREVIEW_SAMPLES`] heights, is an
    /// error that names its key.
    pub(crate) fn new(
        settings: &PreviewSettings,
        road: &dyn Road,
        speed: f64,
        ts: f64,
        seed: u64,
    ) -> Result<Option<Self>, ModelError> {
        if !settings.is_on() {
            return Ok(None);
        }
        if speed.is_nan() || speed <= 0.0 {
            return Err(ModelError::Invalid {
                key: "preview.distance_m".into(),
                value: settings.distance_m.to_string(),
                allowed: format!(
                    "0 at a speed of {speed} m/s: a vehicle that does not move sees no road ahead"
                ),
            });
        }
        let spacing = settings.spacing(speed, ts);
        if let Some(own) = road.data_spacing()
            && settings.spacing_m > 0.0
            && spacing < own * (1.0 - 1e-9)
        {
            return Err(ModelError::Invalid {
                key: "preview.spacing_m".into(),
                value: spacing.to_string(),
                allowed: format!(
                    "a spacing of at least the road's own, {own:.4} m between its measured points \
                     (finer would only interpolate its spline), or 0 for one sample's travel"
                ),
            });
        }
        let n = settings.samples(speed, ts);
        if n > MAX_PREVIEW_SAMPLES && settings.spacing_m == 0.0 {
            return Err(ModelError::Invalid {
                key: "preview.distance_m".into(),
                value: settings.distance_m.to_string(),
                allowed: format!(
                    "at most {MAX_PREVIEW_SAMPLES} heights: at {speed} m/s one sample's travel, the \
                     default spacing, is {spacing:.3e} m, so at most {:.4} m ahead; see less far, \
                     or give preview.spacing_m",
                    spacing * (MAX_PREVIEW_SAMPLES - 1) as f64
                ),
            });
        }
        if n > MAX_PREVIEW_SAMPLES {
            return Err(ModelError::Invalid {
                key: "preview.spacing_m".into(),
                value: spacing.to_string(),
                allowed: format!(
                    "at most {MAX_PREVIEW_SAMPLES} heights over preview.distance_m = {} m: a \
                     spacing of at least {:.4} m, or a shorter distance",
                    settings.distance_m,
                    settings.distance_m / (MAX_PREVIEW_SAMPLES - 1) as f64
                ),
            });
        }
        Ok(Some(Self {
            heights: vec![0.0; n],
            spacing,
            speed,
            delay: settings.delay_s,
            noise: settings.height_noise_m,
            rng: SplitMix64::new(seed ^ PREVIEW_SEED),
        }))
    }

    /// The reading at time `t` [s].
    pub(crate) fn read(&mut self, road: &dyn Road, t: f64) -> RoadPreview<'_> {
        let seen = t - self.delay;
        let mut pair = None;
        for (j, h) in self.heights.iter_mut().enumerate() {
            let at = (seen + j as f64 * self.spacing / self.speed).max(0.0);
            *h = road.sample(at).z;
            if self.noise > 0.0 {
                let n = match pair.take() {
                    Some(n) => n,
                    None => {
                        let (a, b) = self.rng.normal_pair();
                        pair = Some(b);
                        a
                    }
                };
                *h += self.noise * n;
            }
        }
        RoadPreview {
            heights: &self.heights,
            start: -self.speed * self.delay,
            spacing: self.spacing,
            speed: self.speed,
        }
    }
}

/// Mixed into `control.sensors.seed` so that the heights' noise is not the other sensors'.
const PREVIEW_SEED: u64 = 0x5EE_A4EA_D000_0001;
