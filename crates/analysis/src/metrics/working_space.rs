//! Working space: the suspension deflection (body minus wheel displacement from rest) — its
//! RMS, its peak-to-peak range, its largest magnitude — and the time spent on each bump stop.

/// One bump stop's record.
#[derive(Debug, Clone)]
struct Stop {
    name: String,
    time_s: f64,
    contacts: u64,
    touching: bool,
}

/// The working-space accumulator.
#[derive(Debug, Clone)]
pub struct WorkingSpace {
    dt: f64,
    n: u64,
    sum2: f64,
    min: f64,
    max: f64,
    stops: Vec<Stop>,
}

impl WorkingSpace {
    /// An accumulator for the bump stops named `stops` (joint names) and samples `dt_s` apart.
    pub fn new(stops: &[String], dt_s: f64) -> Self {
        Self {
            dt: dt_s,
            n: 0,
            sum2: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            stops: stops
                .iter()
                .map(|name| Stop {
                    name: name.clone(),
                    time_s: 0.0,
                    contacts: 0,
                    touching: false,
                })
                .collect(),
        }
    }

    /// Takes one deflection [m] and, per stop in the order given to [`WorkingSpace::new`],
    /// whether it is in contact; `first` marks the sample at t = 0, which carries no time.
    pub fn push(&mut self, deflection: f64, touching: impl IntoIterator<Item = bool>, first: bool) {
        self.n += 1;
        self.sum2 += deflection * deflection;
        self.min = self.min.min(deflection);
        self.max = self.max.max(deflection);
        for (s, on) in self.stops.iter_mut().zip(touching) {
            if on && !s.touching {
                s.contacts += 1;
            }
            if on && !first {
                s.time_s += self.dt;
            }
            s.touching = on;
        }
    }

    /// The metrics so far, appended to `out`; the stops as `stop_contact_s.<joint>`.
    pub fn write(&self, out: &mut Vec<(String, f64)>) {
        let (min, max) = if self.n > 0 {
            (self.min, self.max)
        } else {
            (0.0, 0.0)
        };
        for (name, v) in [
            (
                "suspension_deflection_rms_m",
                (self.sum2 / self.n.max(1) as f64).sqrt(),
            ),
            ("suspension_deflection_p2p_m", max - min),
            ("suspension_deflection_max_m", min.abs().max(max.abs())),
            (
                "bump_stop_contacts",
                self.stops.iter().map(|s| s.contacts).sum::<u64>() as f64,
            ),
        ] {
            out.push((name.into(), v));
        }
        for s in &self.stops {
            out.push((format!("{STOP_PREFIX}{}", s.name), s.time_s));
        }
    }
}

/// Prefix of the per-joint bump-stop time columns, `stop_contact_s.<joint>`.
pub const STOP_PREFIX: &str = "stop_contact_s.";
