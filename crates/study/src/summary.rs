//! The console table of a study over road seeds (`kangaroo compare --seeds`, `kangaroo
//! ensemble`): per metric and group (a system or a mode), the mean, sample standard deviation,
//! 5th and 95th percentiles over the seeds ([`Stats`]), and the paired ratio to the group's
//! reference (the first system or mode): the mean of the group's values over the mean of the
//! reference's values on the same seeds, seeds where either has no value left out.

use crate::distribution::Stats;
use crate::error::StudyError;
use crate::objective::metric_name;
use crate::table::RunsFile;
use std::fmt::Write as _;
use std::path::Path;

/// The metrics a study's console table shows unless told otherwise: the ISO 2631-1
/// `Wk`-weighted acceleration a_w and the vibration dose value, road holding (dynamic tyre
/// load RMS), working space (suspension deflection RMS), the air drawn from the supply and
/// the compressor power it costs.
pub const COMPACT_METRICS: [&str; 6] = [
    "body_acc_wk_rms_mps2",
    "body_acc_vdv_mps175",
    "dynamic_tyre_load_rms_n",
    "suspension_deflection_rms_m",
    "air_drawn_lps",
    "compressor_power_w",
];

/// The half car's compact set: the seat's vibration total value and its vertical Wk, the
/// pitch acceleration with We, both tyres' dynamic load, and the actuators' mean power (none
/// when passive).
pub const VEHICLE_COMPACT_METRICS: [&str; 6] = [
    crate::measure::VEHICLE_COMFORT_METRIC,
    "seat_acc_wk_rms_mps2",
    "pitch_acc_we_rms_radps2",
    "front_dynamic_tyre_load_rms_n",
    "rear_dynamic_tyre_load_rms_n",
    "actuator_power_mean_w",
];

/// The footer line that says what the ratio column is, `of` naming the groups (`system`,
/// `mode`).
pub fn ratio_note(of: &str) -> String {
    format!(
        "ratio: paired by seed, the mean of the {of}'s values over the mean of the first \
         {of}'s on the same seeds\n       (a seed without a value in either left out); sd: \
         sample standard deviation; p5, p95: 5th and 95th percentiles"
    )
}

/// The metrics to show: `given` (each checked against `known`, the numeric metric names, with
/// a suggestion for a misspelt one, as `flag`), or when `given` is empty the compact set of the
/// system `known` is of: [`VEHICLE_COMPACT_METRICS`] for a half car's runs (which have
/// [`crate::VEHICLE_COMFORT_METRIC`]), [`COMPACT_METRICS`] for the leg's.
pub fn select_metrics(
    flag: &str,
    given: &[String],
    known: &[String],
) -> Result<Vec<String>, StudyError> {
    if given.is_empty() {
        let half_car = known
            .iter()
            .any(|k| k == crate::measure::VEHICLE_COMFORT_METRIC);
        let compact: &[&str] = match half_car {
            true => &VEHICLE_COMPACT_METRICS,
            false => &COMPACT_METRICS,
        };
        return Ok(compact.iter().map(|m| m.to_string()).collect());
    }
    given
        .iter()
        .map(|m| metric_name(flag, m.trim(), known))
        .collect()
}

/// One group's values of one metric, by seed.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupValues {
    /// The group's name (a system, a mode, a mode at a grid point).
    pub group: String,
    /// Index of its reference group, the one its ratio is to (itself for a reference).
    pub reference: usize,
    /// `(seed, value)`; NaN for a run without a value.
    pub by_seed: Vec<(u64, f64)>,
}

/// One row of a metric's block.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryRow {
    /// The group.
    pub group: String,
    /// Statistics of its finite values.
    pub stats: Stats,
    /// The paired ratio to its reference ([`paired_ratio`]); `None` for a reference itself.
    pub ratio: Option<f64>,
}

/// One metric's block of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricBlock {
    /// The metric's name.
    pub metric: String,
    /// One row per group, in the groups' order.
    pub rows: Vec<SummaryRow>,
}

impl MetricBlock {
    /// The block of `metric` over `groups`.
    pub fn new(metric: &str, groups: &[GroupValues]) -> Self {
        let rows = groups
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let mut finite: Vec<f64> = g
                    .by_seed
                    .iter()
                    .map(|(_, v)| *v)
                    .filter(|v| v.is_finite())
                    .collect();
                let reference = &groups[g.reference];
                SummaryRow {
                    group: g.group.clone(),
                    stats: Stats::of(&mut finite),
                    ratio: (g.reference != i).then(|| paired_ratio(&g.by_seed, &reference.by_seed)),
                }
            })
            .collect();
        Self {
            metric: metric.into(),
            rows,
        }
    }
}

/// The mean of `values` over the mean of `reference` on the seeds where both have a finite
/// value (NaN when there is none, or the reference's mean is zero).
pub fn paired_ratio(values: &[(u64, f64)], reference: &[(u64, f64)]) -> f64 {
    let (mut sum, mut sum_ref, mut n) = (0.0, 0.0, 0usize);
    for (seed, v) in values.iter().filter(|(_, v)| v.is_finite()) {
        if let Some((_, r)) = reference.iter().find(|(s, r)| s == seed && r.is_finite()) {
            sum += v;
            sum_ref += r;
            n += 1;
        }
    }
    if n == 0 || sum_ref == 0.0 {
        return f64::NAN;
    }
    (sum / n as f64) / (sum_ref / n as f64)
}

/// The blocks as a console table: per metric a header line, then one line per group with n,
/// mean, sd, p5, p95 and the ratio (1 for a reference); `note` closes it (see
/// [`ratio_note`]).
pub fn summary_text(blocks: &[MetricBlock], note: &str) -> String {
    let group_w = blocks
        .iter()
        .flat_map(|b| b.rows.iter().map(|r| r.group.chars().count()))
        .chain(blocks.iter().map(|b| b.metric.len()))
        .max()
        .unwrap_or(6);
    let cells = |r: &SummaryRow| {
        let s = &r.stats;
        [
            s.n.to_string(),
            short_number(s.mean),
            short_number(s.std),
            short_number(s.p5),
            short_number(s.p95),
            r.ratio.map_or_else(
                || "1".into(),
                |x| {
                    if x.is_finite() {
                        format!("{x:.3}")
                    } else {
                        "—".into()
                    }
                },
            ),
        ]
    };
    let heads = ["n", "mean", "sd", "p5", "p95", "ratio"];
    let mut w = heads.map(str::len);
    for r in blocks.iter().flat_map(|b| &b.rows) {
        for (w, c) in w.iter_mut().zip(cells(r)) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut out = String::new();
    for b in blocks {
        let _ = write!(out, "{:<group_w$}", b.metric);
        for (h, w) in heads.iter().zip(w) {
            let _ = write!(out, "  {h:>w$}");
        }
        out.push('\n');
        for r in &b.rows {
            let _ = write!(out, "{:<group_w$}", r.group);
            for (c, w) in cells(r).iter().zip(w) {
                let _ = write!(out, "  {c:>w$}");
            }
            out.push('\n');
        }
        out.push('\n');
    }
    out.push_str(note);
    out.push('\n');
    out
}

/// The numeric metric columns of an ensemble's `runs.csv` at `runs`, in order.
pub fn run_metrics(runs: &Path) -> Result<Vec<String>, StudyError> {
    Ok(RunsFile::open(runs)?
        .metrics()
        .iter()
        .filter(|c| !crate::metrics::is_text_metric(c))
        .cloned()
        .collect())
}

/// The blocks of `metrics` (columns of `runs.csv` at `runs`) over an ensemble's runs, the
/// groups of [`values_of_runs`].
pub fn blocks_of_runs(runs: &Path, metrics: &[String]) -> Result<Vec<MetricBlock>, StudyError> {
    Ok(values_of_runs(runs, metrics)?
        .iter()
        .map(|(name, groups)| MetricBlock::new(name, groups))
        .collect())
}

/// The values of each of `metrics` (columns of `runs.csv` at `runs`) over an ensemble's runs:
/// a group per mode at each grid point, in order of first appearance, named `mode` (or
/// `mode key=value ...` with a grid) and paired with the first mode at its grid point. One
/// pass over the file per metric ([`RunsFile::groups`]).
pub fn values_of_runs(
    runs: &Path,
    metrics: &[String],
) -> Result<Vec<(String, Vec<GroupValues>)>, StudyError> {
    let file = RunsFile::open(runs)?;
    let mut blocks = Vec::with_capacity(metrics.len());
    for name in metrics {
        let Some(col) = file.metrics().iter().position(|c| c == name) else {
            return Err(StudyError::input(
                "--metric",
                name,
                format!("not a column of {}", runs.display()),
            ));
        };
        let groups = file
            .groups(col)?
            .into_iter()
            .map(|g| {
                let mut group = g.mode;
                for (k, v) in file.keys().iter().zip(&g.point) {
                    let _ = write!(group, " {k}={v}");
                }
                GroupValues {
                    group,
                    reference: g.first_at_point,
                    by_seed: g
                        .cells
                        .into_iter()
                        .map(|(seed, v)| (seed, v.unwrap_or(f64::NAN)))
                        .collect(),
                }
            })
            .collect();
        blocks.push((name.clone(), groups));
    }
    Ok(blocks)
}

/// A number for the console: four significant digits, `—` for none, no `-0`.
pub fn short_number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_nan() {
            "—".into()
        } else {
            format!("{}", v.abs())
        };
    }
    if v.fract() == 0.0 && v.abs() < 1e6 {
        return format!("{v}");
    }
    let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
    let s = format!("{v:.digits$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ratio_pairs_seeds_and_leaves_out_missing_ones() {
        let reference = [(1, 2.0), (2, 4.0), (3, f64::NAN)];
        let values = [(1, 1.0), (2, 3.0), (3, 100.0), (4, 7.0)];
        // Seeds 1 and 2 pair: (1 + 3) / (2 + 4).
        assert!((paired_ratio(&values, &reference) - 4.0 / 6.0).abs() < 1e-15);
        assert!(paired_ratio(&[(9, 1.0)], &reference).is_nan());
        let groups = vec![
            GroupValues {
                group: "passive".into(),
                reference: 0,
                by_seed: reference.to_vec(),
            },
            GroupValues {
                group: "pid".into(),
                reference: 0,
                by_seed: values.to_vec(),
            },
        ];
        let b = MetricBlock::new("m", &groups);
        assert_eq!(b.rows[0].ratio, None);
        assert_eq!(b.rows[1].stats.n, 4);
        let t = summary_text(&[b], &ratio_note("system"));
        assert!(t.contains("0.667") && t.contains("paired by seed"), "{t}");
    }

    #[test]
    fn metrics_default_to_the_compact_set_and_misspelt_ones_get_a_suggestion() {
        let known = crate::objective::metric_names(&[]);
        for m in COMPACT_METRICS {
            assert!(known.iter().any(|k| k == m), "{m}");
        }
        assert_eq!(
            select_metrics("--metric", &[], &known).unwrap().len(),
            COMPACT_METRICS.len()
        );
        let e = select_metrics("--metric", &["body_acc_wk_rms".into()], &known).unwrap_err();
        assert!(
            e.to_string().contains("--metric")
                && e.to_string()
                    .contains("did you mean `body_acc_wk_rms_mps2`"),
            "{e}"
        );
    }
}
