//! Unweighted body motion: RMS, peak magnitude and extremes of the body's vertical
//! acceleration, RMS and extremes of its displacement from rest (Table 7's statistics).

/// The body-motion accumulator.
#[derive(Debug, Clone)]
pub struct BodyMotion {
    n: u64,
    acc2: f64,
    acc_peak: f64,
    acc_min: f64,
    acc_max: f64,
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
            acc_min: f64::INFINITY,
            acc_max: f64::NEG_INFINITY,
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
        self.acc_min = self.acc_min.min(acc);
        self.acc_max = self.acc_max.max(acc);
        self.z2 += z * z;
        self.z_min = self.z_min.min(z);
        self.z_max = self.z_max.max(z);
    }

    /// The metrics so far, appended to `out`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let n = self.n.max(1) as f64;
        let extremes = |lo: f64, hi: f64| if self.n > 0 { (lo, hi) } else { (0.0, 0.0) };
        let (lo, hi) = extremes(self.z_min, self.z_max);
        let (acc_lo, acc_hi) = extremes(self.acc_min, self.acc_max);
        for (name, v) in [
            ("body_acc_rms_mps2", (self.acc2 / n).sqrt()),
            ("body_acc_peak_mps2", self.acc_peak),
            ("body_acc_min_mps2", acc_lo),
            ("body_acc_max_mps2", acc_hi),
            ("body_z_rms_m", (self.z2 / n).sqrt()),
            ("body_z_min_m", lo),
            ("body_z_max_m", hi),
        ] {
            out.push((name.into(), v));
        }
    }
}
