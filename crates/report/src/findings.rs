//! The report's findings, before its contents: a few lines generated from the results, so
//! that a reader has the answer before the tables. Whether each statement of the paper about
//! its figures holds in our runs ([`ClaimCheck::holds`]), the best mode on each road of the
//! control study with its ratios to passive, and for each of the paper's tables whether it is
//! reproduced and, where not, why in one line.

use kangaroo_experiments::{
    CONTROL_CASES, CONTROL_METRICS, ClaimCheck, ControlRow, Reproduction, Verdict,
};
use kangaroo_sim::Mode;

/// Relative distance of the random rows of Table 6 within which the table is reproduced.
pub const TABLE6_AGREEMENT: f64 = 0.05;

/// The findings, one line each.
pub fn findings(rep: &Reproduction, checks: &[ClaimCheck]) -> Vec<String> {
    let mut out = Vec::new();
    if rep.config.quick {
        out.push(format!(
            "{}: these lines are a quick look, not the reproduction's results.",
            rep.config.describe()
        ));
    }
    out.push(claims_line(checks));
    out.extend(best_modes(&rep.control));
    out.extend(rep.pneumatics.as_ref().and_then(pneumatics_line));
    out.push(table6_line(rep));
    out.push(table7_line(rep));
    out
}

/// What the valve-fed muscles cost: the least compressor power at which a controller of the
/// comfort-per-watt families rides better than passive.
fn pneumatics_line(p: &kangaroo_experiments::PneumaticsStudy) -> Option<String> {
    let passive = p.points.iter().find(|q| q.mode == Mode::Passive)?;
    let (class, speed) = kangaroo_experiments::WATT_CASE;
    let power = kangaroo_experiments::WATT_POWER;
    let better = p
        .points
        .iter()
        .filter(|q| matches!(q.mode, Mode::Lqr | Mode::Pid) && q.failed == 0)
        .filter(|q| q.means[0] < passive.means[0])
        .min_by(|a, b| a.means[power].total_cmp(&b.means[power]));
    Some(match better {
        Some(q) => format!(
            "On valve-fed muscles (class {class} at {speed} km/h), riding better than passive \
             costs at least {:.0} W of compressor power per corner (`{}`, Wk a_w {:.2}× \
             passive); the model's own compressor gives {:.0} W.",
            q.means[power],
            q.mode.name(),
            q.means[0] / passive.means[0],
            p.supply_power_w
        ),
        None => format!(
            "On valve-fed muscles (class {class} at {speed} km/h) no controller of the \
             comfort-per-watt families rides better than passive."
        ),
    })
}

/// Which of the paper's statements about its figures hold.
fn claims_line(checks: &[ClaimCheck]) -> String {
    let name = |c: &ClaimCheck| format!("Fig. {} {}", c.paper.figure, c.paper.id);
    let holds: Vec<String> = checks
        .iter()
        .filter(|c| c.holds == Some(true))
        .map(name)
        .collect();
    let fails: Vec<String> = checks
        .iter()
        .filter(|c| c.holds == Some(false))
        .map(|c| format!("{} (ours: {})", name(c), c.ours))
        .collect();
    let mut s = format!(
        "The paper's statements about Figs. 12 and 13: {} of {} hold in our runs",
        holds.len(),
        checks.len()
    );
    if !holds.is_empty() {
        s += &format!(" ({})", holds.join(", "));
    }
    if !fails.is_empty() {
        s += &format!("; these do not: {}", fails.join("; "));
    }
    s + "."
}

/// The mode with the lowest Wk a_w on each road of the control study, with its Wk, tyre-load
/// and deflection ratios to passive and the air it uses.
fn best_modes(rows: &[ControlRow]) -> Vec<String> {
    let mut out = Vec::new();
    for &(class, speed) in &CONTROL_CASES {
        let case: Vec<&ControlRow> = rows
            .iter()
            .filter(|r| r.class == class && r.speed_kmh == speed)
            .collect();
        let Some(passive) = case.iter().find(|r| r.mode == Mode::Passive && r.is_base()) else {
            continue;
        };
        let best = case
            .iter()
            .filter(|r| r.mode != Mode::Passive && r.means[0].is_finite())
            .min_by(|a, b| a.means[0].total_cmp(&b.means[0]));
        let Some(best) = best else { continue };
        let ratio = |j: usize| best.means[j] / passive.means[j];
        let at = |metric: &str| {
            CONTROL_METRICS
                .iter()
                .position(|(name, _)| *name == metric)
                .map_or(f64::NAN, |j| best.means[j])
        };
        let file = best
            .tuned
            .map(|f| format!(" on its tuned model file `{f}`"))
            .unwrap_or_default();
        out.push(format!(
            "Class {class} at {speed} km/h: the lowest Wk a_w is `{}`'s{file}, {:.2}× passive's, \
             with {:.2}× passive's dynamic tyre load and {:.2}× its deflection RMS, for {} l/s of \
             free air drawn from the supply ({:.0} W of compressor power at its pressure).",
            best.mode.name(),
            ratio(0),
            ratio(2),
            ratio(3),
            crate::report_tables::num(at("air_drawn_lps")),
            at("compressor_power_w")
        ));
    }
    out
}

/// Whether Table 6 is reproduced: the seed means of its random rows against the paper's.
fn table6_line(rep: &Reproduction) -> String {
    let band = rep.config.bands.first().map_or("", |b| b.name());
    let ratios: Vec<f64> = rep
        .table6
        .iter()
        .filter(|r| r.band == band)
        .flat_map(|r| {
            [
                r.paper_z[2].map(|p| r.z[2] / p),
                r.paper_a[2].map(|p| r.a[2] / p),
            ]
        })
        .flatten()
        .collect();
    let worst = ratios.iter().fold(0.0f64, |w, x| w.max((x - 1.0).abs()));
    if ratios.is_empty() {
        "Table 6: no random row to compare.".into()
    } else if worst <= TABLE6_AGREEMENT {
        format!(
            "Table 6 (road excitations) is reproduced: the random rows' RMS values are within \
             {:.1} % of the paper's (`band={band}`).",
            100.0 * worst
        )
    } else {
        format!(
            "Table 6 (road excitations) is not reproduced: a random row's RMS is {:.1} % from \
             the paper's (`band={band}`); the paper does not say how its roads were made.",
            100.0 * worst
        )
    }
}

/// Whether Table 7 is reproduced: its cells inside the band the paper's unknowns span, or,
/// without that sample, the simulated passive rows against the paper's.
fn table7_line(rep: &Reproduction) -> String {
    let cells = match (&rep.reach, kangaroo_experiments::paper_table7()) {
        (Some(reach), Ok(paper)) => kangaroo_experiments::cells(reach, &paper),
        _ => Vec::new(),
    };
    if cells.is_empty() {
        return "Table 7 (body response): not compared with the paper's unknowns here \
                (`--reach-points 0`); the section \"Why the numbers differ\" gives the measured \
                causes."
            .into();
    }
    let inside = cells
        .iter()
        .filter(|c| matches!(c.verdict, Verdict::Inside))
        .count();
    // The statistics whose values the sample does not reach, with their counts.
    let names = kangaroo_experiments::STAT_NAMES;
    let outside: Vec<String> = (0..names.len())
        .filter_map(|s| {
            let n = cells
                .iter()
                .filter(|c| c.stat == s && !matches!(c.verdict, Verdict::Inside))
                .count();
            (n > 0).then(|| format!("{n} of {}", names[s]))
        })
        .collect();
    let reason = if outside.is_empty() {
        String::new()
    } else {
        format!(
            "; outside it: {} (\"Can the paper's values be reached?\" gives the unknowns that \
             move each, and \"Why the numbers differ\" the measured causes)",
            outside.join(", ")
        )
    };
    format!(
        "Table 7 (body response) is {}reproduced: {inside} of {} of the paper's values lie in \
         the band its unknowns span{reason}.",
        if inside == cells.len() {
            ""
        } else {
            "not fully "
        },
        cells.len()
    )
}
