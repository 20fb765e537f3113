//! Our statistics of the Table 6 road inputs beside the paper's: one definition, used by
//! `kangaroo road --table6` and by every report.
//!
//! Each row is sampled every `dt` over the record a reproduction simulates (events 3 s, random
//! roads 10 s), the random rows once per seed (1–10), the statistics of each record taken
//! (the events of a row pooled) and given as mean ± standard deviation over the records, with
//! the closed-form RMS of the random roads beside them.

use crate::{
    Band, IsoMethod, PaperTable6Row, RoadError, RoadKind, RoadStats, Table6Case, paper_table6,
    road_record, table6_cases,
};

/// How [`table6_comparison`] samples the roads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table6Options {
    /// Band reading of the random rows (the paper's fixed temporal band).
    pub band: Band,
    /// Method for the random rows (harmonic, the crate default).
    pub method: IsoMethod,
    /// First seed of the random rows (1).
    pub first_seed: u64,
    /// Number of seeds, `first_seed, first_seed + 1, …` (10).
    pub seeds: u64,
    /// Record length of the random rows [s] (10, as `kangaroo reproduce` simulates).
    pub random_duration_s: f64,
    /// Record length of the event rows [s] (3: the event at 0.5 s and the rest after, as
    /// `kangaroo reproduce` simulates).
    pub event_duration_s: f64,
    /// Sampling step [s] (0.001).
    pub dt_s: f64,
}

impl Default for Table6Options {
    fn default() -> Self {
        Table6Options {
            band: Band::Paper,
            method: IsoMethod::Harmonic,
            first_seed: 1,
            seeds: 10,
            random_duration_s: 10.0,
            event_duration_s: 3.0,
            dt_s: 1e-3,
        }
    }
}

impl Table6Options {
    /// One line saying how the rows were made (band, record lengths, seeds, step).
    pub fn describe(&self) -> String {
        format!(
            "random roads: {}, {} method; {}",
            self.band.describe(),
            self.method.name(),
            self.records()
        )
    }

    /// How the records are taken (lengths, seeds, step), whatever the band.
    pub fn records(&self) -> String {
        format!(
            "random rows: {} s records sampled every {} ms, seeds {}–{}, mean ± sd over the seeds; events: one {} s record per road, both signs pooled",
            self.random_duration_s,
            self.dt_s * 1e3,
            self.first_seed,
            self.first_seed + self.seeds.max(1) - 1,
            self.event_duration_s
        )
    }
}

/// Our statistics of one Table 6 row beside the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct Table6Row {
    /// The row's roads and speed (random roads with the chosen band, method and first seed).
    pub case: Table6Case,
    /// The paper's printed values.
    pub paper: PaperTable6Row,
    /// Ours: the mean over the records of each record's statistics.
    pub ours: RoadStats,
    /// Standard deviation over the records (n − 1; zero for the single event record).
    pub sd: RoadStats,
    /// Closed-form RMS of displacement [m] and acceleration [m/s²] of the random rows
    /// ([`crate::Iso8608::variance`], [`crate::Iso8608::acceleration_variance`]); `None` for
    /// events, and for the acceleration of the filtered road.
    pub expected_rms: Option<[Option<f64>; 2]>,
    /// Length of each record [s].
    pub record_s: f64,
    /// Number of records (seeds) behind the mean.
    pub records: usize,
}

/// Every Table 6 row: our min/max/RMS of road displacement and acceleration beside the paper's.
pub fn table6_comparison(opts: &Table6Options) -> Result<Vec<Table6Row>, RoadError> {
    let paper = paper_table6()?;
    let mut out = Vec::new();
    for (case, paper) in table6_cases(opts.band).into_iter().zip(paper) {
        let v = case.speed_mps();
        let random = case.is_random();
        let seeds: Vec<u64> = if random {
            (0..opts.seeds.max(1))
                .map(|k| opts.first_seed + k)
                .collect()
        } else {
            vec![opts.first_seed]
        };
        let duration = if random {
            opts.random_duration_s
        } else {
            opts.event_duration_s
        };
        let mut stats = Vec::with_capacity(seeds.len());
        let mut shown = case.clone();
        let mut expected = None;
        for &seed in &seeds {
            let mut samples = Vec::new();
            for spec in &case.roads {
                let mut spec = spec.clone();
                if let RoadKind::Iso8608(r) = &mut spec.kind {
                    r.method = opts.method;
                    r.seed = seed;
                    expected = Some([
                        Some(r.variance(v).sqrt()),
                        r.acceleration_variance(v).map(f64::sqrt),
                    ]);
                }
                samples.extend(road_record(&spec, v, duration, opts.dt_s)?);
            }
            stats.push(RoadStats::of(&samples));
        }
        for spec in &mut shown.roads {
            if let RoadKind::Iso8608(r) = &mut spec.kind {
                r.method = opts.method;
                r.seed = opts.first_seed;
            }
        }
        let (ours, sd) = RoadStats::spread(&stats);
        out.push(Table6Row {
            case: shown,
            paper,
            ours,
            sd,
            expected_rms: expected,
            record_s: duration,
            records: stats.len(),
        });
    }
    Ok(out)
}
