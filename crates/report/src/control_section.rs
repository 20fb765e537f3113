//! The report's section "What control can do on this leg", from the rows of the control study
//! ([`crate::control_study`]), and its file `control.csv`.

use crate::document::Block;
use crate::report_tables as t;
use kangaroo_experiments::{
    BODY_ACC_RMS, CONTROL_CASES, CONTROL_FIRST_SEED, CONTROL_METRICS, ControlRow,
    ControlStudyConfig, WK_RMS, paper_table7,
};
use kangaroo_sim::Mode;

/// The report section: one table per case, each metric with its ratio to `passive` and, for
/// active modes, to `bias`; then the best mode by Wk on each case and whether it meets the
/// goal of 25 % below passive with dynamic tyre load ≤ 1.1 × and deflection ≤ passive.
pub fn control_section(rows: &[ControlRow], config: &ControlStudyConfig) -> Vec<Block> {
    let mut b = vec![
        Block::Heading(2, "What control can do on this leg".into()),
        Block::Para(format!(
            "Every controller mode, the paper's fuzzy and PID with their paper settings, and \
             after them each mode on its tuned model file (`kangaroo tune`, the command in the \
             file; tuned on class C at 60 km/h, seeds 1–4; the embedded `skyhook`, `hybrid` \
             and `lqr` settings are tuned the same way, and the LQR's cost is on the Wk-weighted \
             acceleration, the file `lqr-flat` its flat-cost counterpart), beside \
             `passive` (no muscles), `bias` (muscles fitted and held at their bias pressure, \
             never commanded: the hardware without a controller, the muscles' friction acting; \
             the baseline an active mode must beat to be worth its air) and `zero-command` (every \
             command zero, realised as the active modes' commands are, so that the valves hold \
             the bias tension against the muscles' friction: the plant a control law acts on, \
             at rest; its difference from `bias` is the realisation's own). ISO 8608 roads, `band={}`, \
             seeds {}–{} (held out from the tunings), {} s each; every number is the mean over the seeds. In brackets: the \
             ratio to passive, then to bias. `muscles saturated`: the fraction of samples at \
             which a muscle's command was clamped, mean over the three. The last two columns \
             are the distance above the LQR frontier of the case's road (`kangaroo frontier`, \
             linearised leg, deflection no worse than passive): the mode's linear closed \
             loop's body-acceleration RMS over the frontier's at the same tyre-load RMS, minus \
             one; then the same for the runs' means with both RMS values taken relative to \
             the runs' passive leg (the linear road model gives RMS values 15–20 % below a \
             run's). A negative distance is a point below the curve, which only a mode \
             with more deflection than passive, or a nonlinear effect, can reach. The \
             first is the frontier of the acceleration itself, the second that of its \
             Wk-weighted form a_w (`kangaroo frontier --acc-weighting wk`: the regulators' \
             cost on a_w, the leg augmented with the Wk filter), the measure the modes are \
             judged by.",
            config.band,
            CONTROL_FIRST_SEED,
            CONTROL_FIRST_SEED + config.seeds.max(1) - 1,
            config.duration_s
        )),
    ];
    let mut verdicts = Vec::new();
    for &(class, speed) in &CONTROL_CASES {
        let case: Vec<&ControlRow> = rows
            .iter()
            .filter(|r| r.class == class && r.speed_kmh == speed)
            .collect();
        let find = |m: Mode| {
            case.iter()
                .find(|r| r.mode == m && r.is_base())
                .map(|r| &r.means)
        };
        let (Some(passive), Some(bias)) = (find(Mode::Passive), find(Mode::Bias)) else {
            continue;
        };
        let mut header = vec!["mode".to_string()];
        header.extend(CONTROL_METRICS.iter().map(|(_, h)| h.to_string()));
        header.push("above LQR frontier, linear / runs".into());
        header.push("above Wk LQR frontier, linear / runs".into());
        let table = case
            .iter()
            .map(|r| {
                let mut cells = vec![label(r)];
                for (j, v) in r.means.iter().enumerate() {
                    let mut cell = t::num(*v);
                    if r.mode != Mode::Passive && passive[j] > 0.0 {
                        cell += &format!(" ({:.2}×", v / passive[j]);
                        if !matches!(r.mode, Mode::Passive | Mode::Bias) && bias[j] > 0.0 {
                            cell += &format!(", {:.2}×", v / bias[j]);
                        }
                        cell += ")";
                    }
                    cells.push(cell);
                }
                if r.failed > 0 {
                    cells[0] += &format!(" ({} runs failed)", r.failed);
                }
                let pct = |v: f64| {
                    if v.is_finite() {
                        format!("{:+.0} %", 100.0 * v)
                    } else {
                        "–".into()
                    }
                };
                cells.push(format!(
                    "{} / {}",
                    pct(r.frontier_linear),
                    pct(r.frontier_run)
                ));
                cells.push(format!(
                    "{} / {}",
                    pct(r.frontier_wk_linear),
                    pct(r.frontier_wk_run)
                ));
                cells
            })
            .collect();
        b.push(Block::Heading(3, format!("Class {class}, {speed} km/h")));
        b.push(Block::Table(header, table));
        verdicts.push(verdict(&case, passive, class, speed));
        let near = |distance: fn(&ControlRow) -> f64| -> String {
            let near: Vec<String> = case
                .iter()
                .filter(|r| r.mode != Mode::Passive && distance(r).abs() <= 0.1)
                .map(|r| label(r))
                .collect();
            if near.is_empty() {
                "none".to_string()
            } else {
                near.join(", ")
            }
        };
        verdicts.push(format!(
            "Class {class}, {speed} km/h: within 10 % of the frontier in the runs: {}; of the \
             Wk frontier: {}.",
            near(|r| r.frontier_run),
            near(|r| r.frontier_wk_run)
        ));
    }
    b.push(Block::List(verdicts));
    b.extend(paper_claim(rows));
    b
}

/// The paper's claim beside ours: its fuzzy and PID controllers against its passive leg, by
/// the body-acceleration RMS of its Table 7 (`data/paper/table7.csv`, reference values only),
/// and ours on the same class and speed, by the same measure and by `Wk`; nothing when the
/// reference file cannot be read.
fn paper_claim(rows: &[ControlRow]) -> Vec<Block> {
    let Ok(paper) = paper_table7() else {
        return Vec::new();
    };
    let paper_rms = |class: char, speed: f64, mode: &str| {
        paper
            .iter()
            .find(|r| r.road == format!("class {class}") && r.speed_kmh == speed && r.mode == mode)
            .and_then(|r| r.a[2])
    };
    let ours = |class: char, speed: f64, mode: Mode, metric: usize| {
        rows.iter()
            .find(|r| r.class == class && r.speed_kmh == speed && r.mode == mode && r.is_base())
            .map(|r| r.means[metric])
    };
    let ratio = |v: Option<f64>, p: Option<f64>| match (v, p) {
        (Some(v), Some(p)) if p > 0.0 => format!("{:+.0} %", 100.0 * (v / p - 1.0)),
        _ => "–".into(),
    };
    let mut table = Vec::new();
    for &(class, speed) in &CONTROL_CASES {
        let Some(paper_passive) = paper_rms(class, speed, "passive") else {
            continue;
        };
        for mode in [Mode::Fuzzy, Mode::Pid] {
            table.push(vec![
                format!("class {class}, {speed} km/h"),
                format!("`{}`", mode.name()),
                ratio(paper_rms(class, speed, mode.name()), Some(paper_passive)),
                ratio(
                    ours(class, speed, mode, BODY_ACC_RMS),
                    ours(class, speed, Mode::Passive, BODY_ACC_RMS),
                ),
                ratio(
                    ours(class, speed, mode, WK_RMS),
                    ours(class, speed, Mode::Passive, WK_RMS),
                ),
            ]);
        }
    }
    if table.is_empty() {
        return Vec::new();
    }
    vec![
        Block::Heading(3, "The paper's claim beside ours".into()),
        Block::Para(
            "The paper concludes that \"the performances of the PAM bionic kangaroo leg \
             suspension under the fuzzy control mode and the PID control mode were both \
             better than that of the suspension under the passive mode\" (section 5, judged \
             by the RMS decrease against the road input). The body-acceleration RMS of its own \
             Table 7 (the paper's values, as printed) against ours, each controller with the \
             paper's settings against the passive leg of the same study, and ours by the Wk \
             a_w that judges comfort:"
                .into(),
        ),
        Block::Table(
            vec![
                "road".into(),
                "mode".into(),
                "paper: body acc. RMS vs passive (Table 7)".into(),
                "ours: body acc. RMS vs passive".into(),
                "ours: Wk a_w vs passive".into(),
            ],
            table,
        ),
    ]
}

/// A row's mode, and the tuned file it ran on or how far ahead it saw the road.
pub(crate) fn label(r: &ControlRow) -> String {
    match (r.tuned, r.preview_m) {
        (Some(file), _) => format!("`{}`, tuned (`{file}`)", r.mode.name()),
        (None, d) if d > 0.0 => format!("`{}`, {d} m ahead", r.mode.name()),
        (None, _) => format!("`{}`", r.mode.name()),
    }
}

/// The best mode by Wk on one case against the goal (−25 % against passive, tyre load ≤ 1.1 ×
/// passive, deflection ≤ passive).
fn verdict(case: &[&ControlRow], passive: &[f64], class: char, speed: f64) -> String {
    let ok = |r: &ControlRow| r.means[2] <= 1.1 * passive[2] && r.means[3] <= passive[3];
    let best = case
        .iter()
        .filter(|r| r.mode != Mode::Passive && r.means[0].is_finite())
        .min_by(|a, b| a.means[0].total_cmp(&b.means[0]));
    let best_ok = case
        .iter()
        .filter(|r| r.mode != Mode::Passive && r.means[0].is_finite() && ok(r))
        .min_by(|a, b| a.means[0].total_cmp(&b.means[0]));
    let pct = |r: &ControlRow| 100.0 * (r.means[0] / passive[0] - 1.0);
    let mut s = format!("Class {class}, {speed} km/h: ");
    match best {
        Some(r) => {
            s += &format!(
                "lowest Wk a_w {}, {:+.0} % against passive",
                label(r),
                pct(r)
            )
        }
        None => s += "no mode completed",
    }
    match best_ok {
        Some(r) => {
            s += &format!(
                "; within the tyre-load and travel limits {}, {:+.0} % — the goal of −25 % is {}",
                label(r),
                pct(r),
                if pct(r) <= -25.0 { "met" } else { "missed" }
            )
        }
        None => s += "; no mode keeps tyre load ≤ 1.1 × and deflection ≤ passive",
    }
    s + "."
}

/// `control.csv`: `class,speed_kmh,mode,tuned_file,preview_m,failed_runs` and the mean of each [`CONTROL_METRICS`]
/// entry, named as in `summary.json` (`stop_contact_s` summed over the stops); an empty cell
/// where there is no value (the valve metrics without valves, a frontier distance out of range).
pub fn control_csv(rows: &[ControlRow]) -> String {
    let mut s = String::from("class,speed_kmh,mode,tuned_file,preview_m,failed_runs");
    for (name, _) in CONTROL_METRICS {
        s += ",";
        s += name;
    }
    s += ",above_frontier_linear,above_frontier_runs,above_wk_frontier_linear,above_wk_frontier_runs\n";
    for r in rows {
        s += &format!(
            "{},{},{},{},{},{}",
            r.class,
            r.speed_kmh,
            r.mode.name(),
            r.tuned.unwrap_or(""),
            r.preview_m,
            r.failed
        );
        let distances = [
            &r.frontier_linear,
            &r.frontier_run,
            &r.frontier_wk_linear,
            &r.frontier_wk_run,
        ];
        for v in r.means.iter().chain(distances) {
            s += ",";
            if !v.is_nan() {
                s += &kangaroo_sim::number(*v);
            }
        }
        s += "\n";
    }
    s
}
