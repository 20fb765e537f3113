//! Minimum, maximum and RMS of a road record, and their mean and spread over records.

use crate::{HarmonicRoad, IsoMethod, Road, RoadError, RoadKind, RoadSample, RoadSpec};

/// Minimum, maximum and RMS (about zero) of road displacement and acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadStats {
    /// Displacement minimum, maximum, RMS [m].
    pub z: [f64; 3],
    /// Acceleration minimum, maximum, RMS [m/s²].
    pub a: [f64; 3],
    /// Number of samples pooled.
    pub samples: usize,
}

impl RoadStats {
    /// The statistics of `samples` pooled.
    pub fn of(samples: &[RoadSample]) -> Self {
        let mut z = [f64::INFINITY, f64::NEG_INFINITY, 0.0];
        let mut a = z;
        for s in samples {
            for (acc, v) in [(&mut z, s.z), (&mut a, s.az)] {
                acc[0] = acc[0].min(v);
                acc[1] = acc[1].max(v);
                acc[2] += v * v;
            }
        }
        for acc in [&mut z, &mut a] {
            acc[2] = (acc[2] / samples.len().max(1) as f64).sqrt();
        }
        RoadStats {
            z,
            a,
            samples: samples.len(),
        }
    }

    /// Mean and sample standard deviation (n − 1; 0 for one record) of each statistic over
    /// `records`; `samples` is that of the first record.
    pub fn spread(records: &[RoadStats]) -> (RoadStats, RoadStats) {
        let n = records.len().max(1) as f64;
        let mut mean = RoadStats {
            z: [0.0; 3],
            a: [0.0; 3],
            samples: records.first().map_or(0, |r| r.samples),
        };
        let mut sd = mean;
        for i in 0..3 {
            mean.z[i] = records.iter().map(|r| r.z[i]).sum::<f64>() / n;
            mean.a[i] = records.iter().map(|r| r.a[i]).sum::<f64>() / n;
            if records.len() > 1 {
                let var = |f: &dyn Fn(&RoadStats) -> f64, m: f64| {
                    records.iter().map(|r| (f(r) - m).powi(2)).sum::<f64>() / (n - 1.0)
                };
                sd.z[i] = var(&|r| r.z[i], mean.z[i]).sqrt();
                sd.a[i] = var(&|r| r.a[i], mean.a[i]).sqrt();
            }
        }
        (mean, sd)
    }
}

/// Checks `duration_s / dt_s` and returns the number of samples `t = k dt < duration`.
fn sample_count(duration_s: f64, dt_s: f64) -> Result<usize, RoadError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(RoadError::bad_value("dt", dt_s, "a finite number > 0", "s"));
    }
    let n = duration_s / dt_s;
    if !(1.0..=1e9).contains(&n) {
        return Err(RoadError::bad_value(
            "duration",
            duration_s,
            "a number with 1 <= duration/dt <= 1e9",
            "s",
        ));
    }
    Ok(n as usize)
}

/// Statistics of `roads` pooled, each sampled at `t = k dt` for `0 ≤ t < duration` [s].
pub fn road_stats(roads: &[&dyn Road], duration_s: f64, dt_s: f64) -> Result<RoadStats, RoadError> {
    let n = sample_count(duration_s, dt_s)?;
    let all: Vec<RoadSample> = roads
        .iter()
        .flat_map(|r| (0..n).map(move |k| r.sample(k as f64 * dt_s)))
        .collect();
    Ok(RoadStats::of(&all))
}

/// The road of `spec` at `speed_mps` [m/s] sampled at `t = k dt` for `0 ≤ t < duration` [s]:
/// a harmonic road without fade-in through [`HarmonicRoad::grid`] (the same values, far
/// cheaper), every other road through [`Road::sample`].
pub fn road_record(
    spec: &RoadSpec,
    speed_mps: f64,
    duration_s: f64,
    dt_s: f64,
) -> Result<Vec<RoadSample>, RoadError> {
    let n = sample_count(duration_s, dt_s)?;
    match &spec.kind {
        RoadKind::Iso8608(r) if r.method == IsoMethod::Harmonic && r.fade == 0.0 => {
            r.validate()?;
            Ok(HarmonicRoad::new(&r.psd, &r.harmonic, r.seed, speed_mps)?.grid(dt_s, n))
        }
        _ => {
            let road = spec.build_for(speed_mps, duration_s)?;
            Ok((0..n).map(|k| road.sample(k as f64 * dt_s)).collect())
        }
    }
}
