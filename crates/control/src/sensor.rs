//! Sensor imperfections: seeded Gaussian noise and a measurement delay, as a controller wrapper.

use crate::error::{ControlError, finite};
use crate::{Commands, Controller, Sensors};
use serde::{Deserialize, Serialize};

/// Largest accepted delay in samples (keeps a malformed configuration from allocating gigabytes).
pub const MAX_DELAY_SAMPLES: usize = 1_000_000;

/// SplitMix64 pseudo-random generator (Steele, Lea & Flood 2014): tiny, seedable, deterministic.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator with the given seed.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), from the top 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A pair of independent standard normal samples (Box–Muller).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        let u1 = 1.0 - self.next_f64(); // (0, 1]: ln is finite
        let u2 = self.next_f64();
        let r = (-2.0 * u1.ln()).sqrt();
        let a = std::f64::consts::TAU * u2;
        (r * a.cos(), r * a.sin())
    }
}

/// Noise and delay applied to the measured signals; `Default` is ideal sensors.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct SensorOptions {
    /// Seed of the noise generator.
    pub seed: u64,
    /// Standard deviation of the body-acceleration noise [m/s²].
    pub body_acc_std: f64,
    /// Standard deviation of the body-velocity noise [m/s].
    pub body_vel_std: f64,
    /// Standard deviation of the body-displacement noise [m].
    pub body_z_std: f64,
    /// Standard deviation of the suspension-deflection noise [m].
    pub deflection_std: f64,
    /// Measurement delay in whole samples (0 = none).
    pub delay_samples: usize,
}

/// A controller that sees noisy, delayed measurements.
///
/// At each sample, white Gaussian noise (four normal draws per sample, always, so the sequence
/// depends only on the seed) is added to the true signals, and the controller receives the noisy
/// signals of `delay_samples` samples earlier. Until that many samples have passed it receives
/// the first sample. The time stamp `t` is not delayed.
#[derive(Debug, Clone)]
pub struct Sensed<C> {
    inner: C,
    options: SensorOptions,
    rng: SplitMix64,
    /// Past measurements, their road preview left out (it has a delay of its own).
    ring: Vec<Sensors<'static>>,
    head: usize,
    started: bool,
}

impl<C: Controller> Sensed<C> {
    /// Wraps `inner`; the delay buffer is allocated here, once.
    pub fn new(inner: C, options: SensorOptions) -> Result<Self, ControlError> {
        let o = &options;
        for (f, v) in [
            ("SensorOptions.body_acc_std", o.body_acc_std),
            ("SensorOptions.body_vel_std", o.body_vel_std),
            ("SensorOptions.body_z_std", o.body_z_std),
            ("SensorOptions.deflection_std", o.deflection_std),
        ] {
            if finite(f, v)? < 0.0 {
                return Err(ControlError::invalid(
                    f,
                    v,
                    "≥ 0",
                    "give a standard deviation ≥ 0",
                ));
            }
        }
        if o.delay_samples > MAX_DELAY_SAMPLES {
            let f = "SensorOptions.delay_samples";
            let allowed = format!("0 ..= {MAX_DELAY_SAMPLES}");
            return Err(ControlError::invalid(
                f,
                o.delay_samples,
                allowed,
                "use a shorter delay",
            ));
        }
        Ok(Self {
            inner,
            rng: SplitMix64::new(o.seed),
            ring: vec![Sensors::default(); o.delay_samples],
            head: 0,
            started: false,
            options,
        })
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }

    /// The noisy, delayed measurement the controller receives for the true `s`.
    fn measure<'a>(&mut self, s: &Sensors<'a>) -> Sensors<'a> {
        let o = self.options;
        let (n1, n2) = self.rng.normal_pair();
        let (n3, n4) = self.rng.normal_pair();
        let noisy = Sensors {
            t: s.t,
            body_acc: s.body_acc + o.body_acc_std * n1,
            body_vel: s.body_vel + o.body_vel_std * n2,
            body_z: s.body_z + o.body_z_std * n3,
            suspension_deflection: s.suspension_deflection + o.deflection_std * n4,
            wheel_vel: s.wheel_vel,
            muscle_tension: s.muscle_tension,
            pam_pressure: s.pam_pressure,
            supply_pressure: s.supply_pressure,
            state: s.state,
            preview: crate::RoadPreview::default(),
        };
        if self.ring.is_empty() {
            return Sensors {
                preview: s.preview,
                ..noisy
            };
        }
        if !self.started {
            self.ring.fill(noisy);
            self.started = true;
        }
        let out: Sensors<'a> = std::mem::replace(&mut self.ring[self.head], noisy);
        self.head = (self.head + 1) % self.ring.len();
        Sensors {
            t: s.t,
            preview: s.preview,
            ..out
        }
    }
}

impl<C: Controller> Controller for Sensed<C> {
    fn update(&mut self, sensors: &Sensors) -> Commands {
        let measured = self.measure(sensors);
        self.inner.update(&measured)
    }

    fn observe_delivered(&mut self, delivered: &Commands) {
        self.inner.observe_delivered(delivered);
    }

    fn reset(&mut self) {
        self.rng = SplitMix64::new(self.options.seed);
        self.head = 0;
        self.started = false;
        self.inner.reset();
    }

    fn sample_period(&self) -> Option<f64> {
        self.inner.sample_period()
    }

    fn is_active(&self) -> bool {
        self.inner.is_active()
    }
    fn holds_pressure(&self) -> bool {
        self.inner.holds_pressure()
    }
    fn fell_back(&self) -> Option<bool> {
        self.inner.fell_back()
    }
}
