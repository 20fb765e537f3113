//! Unweighted body motion: RMS and peak magnitude of the body's vertical acceleration, RMS and
//! extremes of its displacement from rest.

/// The body-motion accumulator.
#[derive(Debug, Clone)]
pub struct BodyMotion {
    n: u64,
    acc2: f64,
    acc_peak: f64,
    z2: f64,
    z_min: f64,
    z_max: f64,
}

impl Default for BodyMotion {
    fn default() -> Self {
        Self {
            n: 0,
            acc2: 0.0,
            acc_peak: 0.0,
            z2: 0.0,
            z_min: f64::INFINITY,
            z_max: f64::NEG_INFINITY,
        }
    }
}

impl BodyMotion {
    /// Takes one body acceleration [m/s²] and displacement from rest [m].
    pub fn push(&mut self, acc: f64, z: f64) {
        self.n += 1;
        self.acc2 += acc * acc;
        self.acc_peak = self.acc_peak.max(acc.abs());
        self.z2 += z * z;
        self.z_min = self.z_min.min(z);
        self.z_max = self.z_max.max(z);
    }

    /// The metrics so far, appended to `out`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let n = self.n.max(1) as f64;
        let (lo, hi) = if self.n > 0 {
            (self.z_min, self.z_max)
        } else {
            (0.0, 0.0)
        };
        for (name, v) in [
            ("body_acc_rms_mps2", (self.acc2 / n).sqrt()),
            ("body_acc_peak_mps2", self.acc_peak),
            ("body_z_rms_m", (self.z2 / n).sqrt()),
            ("body_z_min_m", lo),
            ("body_z_max_m", hi),
        ] {
            out.push((name.into(), v));
        }
    }
}
