//! The summary of one run: ride comfort, body travel, suspension travel, road holding and
//! events, computed from every recorded controller sample. The trajectory is dropped after.

use kangaroo_sim::RunOutput;

/// A metric's column name and what it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Metric {
    /// Column name in `runs.csv`, with its unit.
    pub name: &'static str,
    /// What it measures.
    pub what: &'static str,
}

/// Every metric, in column order.
pub const METRICS: [Metric; 9] = [
    Metric {
        name: "body_acc_rms_mps2",
        what: "RMS of the body's vertical acceleration [m/s²]",
    },
    Metric {
        name: "body_z_rms_m",
        what: "RMS of the body's vertical displacement from rest [m]",
    },
    Metric {
        name: "body_z_min_m",
        what: "lowest body displacement [m]",
    },
    Metric {
        name: "body_z_max_m",
        what: "highest body displacement [m]",
    },
    Metric {
        name: "suspension_deflection_rms_m",
        what: "RMS of body minus wheel displacement [m]",
    },
    Metric {
        name: "suspension_deflection_max_m",
        what: "largest |body − wheel displacement| [m]",
    },
    Metric {
        name: "tyre_force_min_n",
        what: "smallest tyre force (0: lift-off) [N]",
    },
    Metric {
        name: "lift_offs",
        what: "number of tyre lift-offs [-]",
    },
    Metric {
        name: "bump_stop_contacts",
        what: "contacts with any bump stop [-]",
    },
];

/// The metrics of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunMetrics {
    /// Body acceleration RMS [m/s²].
    pub body_acc_rms: f64,
    /// Body displacement RMS [m].
    pub body_z_rms: f64,
    /// Body displacement minimum [m].
    pub body_z_min: f64,
    /// Body displacement maximum [m].
    pub body_z_max: f64,
    /// Suspension deflection RMS [m].
    pub deflection_rms: f64,
    /// Largest absolute suspension deflection [m].
    pub deflection_max: f64,
    /// Smallest tyre force [N].
    pub tyre_force_min: f64,
    /// Tyre lift-offs.
    pub lift_offs: u64,
    /// Bump-stop contacts, all stops.
    pub bump_stop_contacts: u64,
}

impl RunMetrics {
    /// The metrics of a completed run.
    pub fn of(out: &RunOutput) -> Self {
        let stats = |name: &str| {
            let x = out.trajectory.channel(name).unwrap_or_default();
            let n = x.len().max(1) as f64;
            let (mut min, mut max, mut sq, mut abs) =
                (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0f64);
            for v in x {
                min = min.min(v);
                max = max.max(v);
                sq += v * v;
                abs = abs.max(v.abs());
            }
            (min, max, (sq / n).sqrt(), abs)
        };
        let acc = stats("body_acc_mps2");
        let z = stats("body_z_m");
        let d = stats("suspension_deflection_m");
        let tyre = stats("tyre_force_n");
        Self {
            body_acc_rms: acc.2,
            body_z_rms: z.2,
            body_z_min: z.0,
            body_z_max: z.1,
            deflection_rms: d.2,
            deflection_max: d.3,
            tyre_force_min: tyre.0,
            lift_offs: out.events.lift_offs,
            bump_stop_contacts: out.events.bump_stops.iter().map(|s| s.contacts).sum(),
        }
    }

    /// The values in [`METRICS`] order.
    pub fn values(&self) -> [f64; METRICS.len()] {
        [
            self.body_acc_rms,
            self.body_z_rms,
            self.body_z_min,
            self.body_z_max,
            self.deflection_rms,
            self.deflection_max,
            self.tyre_force_min,
            self.lift_offs as f64,
            self.bump_stop_contacts as f64,
        ]
    }
}
