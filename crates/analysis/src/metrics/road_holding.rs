//! Road holding: the dynamic tyre load `F_dyn = F_tyre − F_static` (the tyre force minus its
//! static value), its RMS in N and as a fraction of the static load, the least tyre force and
//! the time with the tyre off the ground (force ≤ 0).

/// The road-holding accumulator.
#[derive(Debug, Clone)]
pub struct RoadHolding {
    static_load: f64,
    dt: f64,
    n: u64,
    sum2: f64,
    min: f64,
    off_s: f64,
    lift_offs: u64,
    airborne: bool,
}

impl RoadHolding {
    /// An accumulator for a static tyre load `static_load_n` [N] and samples `dt_s` apart [s].
    pub fn new(static_load_n: f64, dt_s: f64) -> Self {
        Self {
            static_load: static_load_n,
            dt: dt_s,
            n: 0,
            sum2: 0.0,
            min: f64::INFINITY,
            off_s: 0.0,
            lift_offs: 0,
            airborne: false,
        }
    }

    /// Takes one tyre force [N]; `first` marks the sample at t = 0, which carries no time.
    pub fn push(&mut self, tyre_force: f64, first: bool) {
        let d = tyre_force - self.static_load;
        self.n += 1;
        self.sum2 += d * d;
        self.min = self.min.min(tyre_force);
        let off = tyre_force <= 0.0;
        if off && !self.airborne {
            self.lift_offs += 1;
        }
        if off && !first {
            self.off_s += self.dt;
        }
        self.airborne = off;
    }

    /// The metrics so far, appended to `out`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let rms = (self.sum2 / self.n.max(1) as f64).sqrt();
        let ratio = if self.static_load > 0.0 {
            rms / self.static_load
        } else {
            0.0
        };
        let min = if self.n > 0 { self.min } else { 0.0 };
        for (name, v) in [
            ("dynamic_tyre_load_rms_n", rms),
            ("dynamic_tyre_load_ratio", ratio),
            ("tyre_load_min_n", min),
            ("lift_off_s", self.off_s),
            ("lift_offs", self.lift_offs as f64),
        ] {
            out.push((name.into(), v));
        }
    }
}
