//! The report's section "What the valves and the air cost", from the pneumatics study
//! ([`kangaroo_experiments::pneumatics_study`]): every controller on valve-fed muscles beside
//! its lagged-pressure row, and the comfort per watt, with its files `valve_control.csv`,
//! `comfort_per_watt.csv` and its figure.

use crate::control_section::label;
use crate::document::Block;
use crate::figures::panel::{Stroke, on_axis, scatter_axis};
use crate::figures::{Panel, Series};
use crate::report_tables as t;
use kangaroo_experiments::{
    CONTROL_CASES, CONTROL_METRICS, ControlRow, ControlStudyConfig, PneumaticsStudy, WATT_CASE,
    WATT_METRICS, WATT_POWER, WattPoint,
};
use kangaroo_sim::Mode;

/// Index in [`CONTROL_METRICS`] of a metric.
fn at(name: &str) -> usize {
    CONTROL_METRICS
        .iter()
        .position(|(n, _)| *n == name)
        .expect("a control metric")
}

/// A point's controller and the scale of its knob.
fn point_label(p: &WattPoint) -> String {
    match p.mode {
        Mode::Lqr => format!("`lqr`, force weight × {}", p.scale),
        Mode::Pid => format!("`pid`, gains × {}", p.scale),
        m => format!("`{}`", m.name()),
    }
}

/// The held-out seeds of `n` runs per case, from the control study's first.
fn seeds(n: u64) -> String {
    let first = kangaroo_experiments::CONTROL_FIRST_SEED;
    match n {
        1 => format!("seed {first}"),
        n => format!("seeds {first}–{}", first + n - 1),
    }
}

/// `v` and its ratio to `reference`.
fn with_ratio(v: f64, reference: f64) -> String {
    if reference > 0.0 && v.is_finite() {
        format!("{} ({:.2}×)", t::num(v), v / reference)
    } else {
        t::num(v)
    }
}

/// The report section: every controller on valve-fed muscles beside its row `lag` of the study
/// above (on the model's own pneumatics, named `lag_name`), then the comfort per watt.
pub fn section(
    study: &PneumaticsStudy,
    lag: &[ControlRow],
    lag_name: &str,
    config: &ControlStudyConfig,
    figure: Option<Block>,
) -> Vec<Block> {
    let mut b = vec![
        Block::Heading(2, "What the valves and the air cost".into()),
        Block::Para(format!(
            "Every controller of the study above again, on valve-fed muscles \
             (`pam.dynamics = \"valve\"`): each muscle a chamber on its own 5/3 proportional \
             valve (ISO 6358 flow, the MPYE-5-1/8-HF class), its pressure loop taking the \
             pressure the controller's command is realised as for its set-point, all three \
             drawing from one reservoir at {:.1} bar fed by a compressor of {} l/s of free air \
             ({:.0} W of shaft power at full delivery). `lqr` and `lqr-observer` are designed on \
             the first-order lag in place of the valves. Same roads, seeds and durations ({} s, \
             {}). In brackets the ratio to passive; `Wk on {lag_name}` is the mode's row \
             above, on the model's own pneumatics. Air is the free air drawn from the supply \
             (a muscle's venting not netted against another's filling), priced by the isothermal work to the supply pressure \
             over the compressor's efficiency; `valves saturated` is the largest fraction of \
             the run over the three muscles in which a pressure loop asked for more than its \
             valve can open.",
            study.supply_pressure_pa / 1e5,
            t::num(study.supply_delivery_lps),
            study.supply_power_w,
            config.duration_s,
            seeds(config.seeds)
        )),
    ];
    let (wk, tyre, defl) = (
        at("body_acc_wk_rms_mps2"),
        at("dynamic_tyre_load_rms_n"),
        at("suspension_deflection_rms_m"),
    );
    let (power, sat, supply) = (
        at("compressor_power_w"),
        at("valve_saturated_fraction"),
        at("supply_pressure_min_pa"),
    );
    for &(class, speed) in &CONTROL_CASES {
        let case: Vec<&ControlRow> = study
            .valve
            .iter()
            .filter(|r| r.class == class && r.speed_kmh == speed)
            .collect();
        let Some(passive) = case.iter().find(|r| r.mode == Mode::Passive && r.is_base()) else {
            continue;
        };
        let lag_passive = lag
            .iter()
            .find(|r| r.class == class && r.speed_kmh == speed && r.mode == Mode::Passive)
            .map_or(f64::NAN, |r| r.means[wk]);
        let rows = case
            .iter()
            .map(|r| {
                let on_lag = lag
                    .iter()
                    .find(|l| {
                        l.class == class
                            && l.speed_kmh == speed
                            && l.mode == r.mode
                            && l.tuned == r.tuned
                            && l.preview_m == r.preview_m
                    })
                    .map_or(f64::NAN, |l| l.means[wk]);
                let mut name = label(r);
                if r.failed > 0 {
                    name += &format!(" ({} runs failed)", r.failed);
                }
                vec![
                    name,
                    with_ratio(r.means[wk], passive.means[wk]),
                    with_ratio(on_lag, lag_passive),
                    with_ratio(r.means[tyre], passive.means[tyre]),
                    with_ratio(r.means[defl], passive.means[defl]),
                    t::num(r.means[power]),
                    t::num(r.means[sat]),
                    if r.means[supply].is_finite() {
                        format!("{:.2}", r.means[supply] / 1e5)
                    } else {
                        "—".into()
                    },
                ]
            })
            .collect();
        b.push(Block::Heading(
            3,
            format!("Valve-fed: class {class}, {speed} km/h"),
        ));
        b.push(Block::Table(
            [
                "mode",
                "Wk a_w [m/s²]",
                &format!("Wk on {lag_name} [m/s²]"),
                "dyn. tyre load RMS [N]",
                "deflection RMS [m]",
                "compressor [W]",
                "valves saturated [-]",
                "supply min [bar]",
            ]
            .map(String::from)
            .to_vec(),
            rows,
        ));
    }
    b.extend(watt_blocks(study, config, figure));
    b
}

/// The comfort per watt: the points, the best within each budget and what they say.
fn watt_blocks(
    study: &PneumaticsStudy,
    config: &ControlStudyConfig,
    figure: Option<Block>,
) -> Vec<Block> {
    let (class, speed) = WATT_CASE;
    let Some(passive) = study.points.iter().find(|p| p.mode == Mode::Passive) else {
        return Vec::new();
    };
    let mut b = vec![
        Block::Heading(3, "Comfort per watt".into()),
        Block::Para(format!(
            "What each compressor-power budget per corner buys on class {class} at {speed} km/h \
             ({}, {} s): `lqr` with its force weight scaled up (it asks the \
             muscles for less) and `pid` with all its gains scaled down, on valve-fed muscles \
             whose compressor delivers {:.2} l/s (what the largest budget pays for at the \
             supply pressure, so that a point within a budget is fed by a compressor of that \
             budget), beside `passive` and `bias`. In brackets the ratio to passive. \
             `comfort_per_watt.csv` has every metric.",
            seeds(config.seeds),
            config.duration_s,
            study.watt_delivery_lps
        )),
    ];
    let rows = study
        .points
        .iter()
        .map(|p| {
            let mut cells = vec![point_label(p)];
            for (j, v) in p.means.iter().enumerate() {
                cells.push(match j {
                    0..=2 => with_ratio(*v, passive.means[j]),
                    6 if v.is_finite() => format!("{:.2}", v / 1e5),
                    _ => t::num(*v),
                });
            }
            cells
        })
        .collect();
    let mut header = vec!["controller".to_string()];
    header.extend(WATT_METRICS.iter().map(|(_, h)| h.replace("[Pa]", "[bar]")));
    b.push(Block::Table(header, rows));
    let budget_rows: Vec<Vec<String>> = study
        .budgets
        .iter()
        .map(|r| match r.best.map(|i| &study.points[i]) {
            Some(p) => vec![
                format!("{:.0}", r.budget_w),
                point_label(p),
                with_ratio(p.means[0], passive.means[0]),
                with_ratio(p.means[1], passive.means[1]),
                with_ratio(p.means[2], passive.means[2]),
                t::num(p.means[WATT_POWER]),
            ],
            None => vec![
                format!("{:.0}", r.budget_w),
                "none".into(),
                "—".into(),
                "—".into(),
                "—".into(),
                "—".into(),
            ],
        })
        .collect();
    b.push(Block::Table(
        [
            "budget [W]",
            "best within it",
            "Wk a_w [m/s²]",
            "dyn. tyre load RMS [N]",
            "deflection RMS [m]",
            "compressor [W]",
        ]
        .map(String::from)
        .to_vec(),
        budget_rows,
    ));
    if let Some(f) = figure {
        b.push(f);
    }
    b.push(Block::List(verdicts(study, passive)));
    b
}

/// What the comfort per watt says, in words.
fn verdicts(study: &PneumaticsStudy, passive: &WattPoint) -> Vec<String> {
    let active = |p: &&WattPoint| matches!(p.mode, Mode::Lqr | Mode::Pid) && p.failed == 0;
    let mut out = Vec::new();
    let cheapest = study
        .points
        .iter()
        .filter(active)
        .min_by(|a, b| a.means[WATT_POWER].total_cmp(&b.means[WATT_POWER]));
    if let Some(c) = cheapest {
        out.push(format!(
            "The cheapest controller of the families, {}, draws {:.0} W and gives Wk a_w {:.2}× \
             passive.",
            point_label(c),
            c.means[WATT_POWER],
            c.means[0] / passive.means[0]
        ));
    }
    let first_better = study
        .points
        .iter()
        .filter(active)
        .filter(|p| p.means[0] < passive.means[0])
        .min_by(|a, b| a.means[WATT_POWER].total_cmp(&b.means[WATT_POWER]));
    match first_better {
        Some(p) => out.push(format!(
            "The least power at which a controller of the families rides better than passive: \
             {:.0} W ({}, Wk a_w {:.2}× passive).",
            p.means[WATT_POWER],
            point_label(p),
            p.means[0] / passive.means[0]
        )),
        None => out.push("No controller of the families rides better than passive.".into()),
    }
    let best_active = study
        .budgets
        .iter()
        .filter_map(|r| r.best.map(|i| (r.budget_w, &study.points[i])))
        .filter(|(_, p)| matches!(p.mode, Mode::Lqr | Mode::Pid))
        .count();
    if best_active == 0 {
        out.push(format!(
            "So within {:.0} W per corner no controller of the families beats the passive leg: \
             the model's own supply, a compressor of {:.0} W, buys no comfort on this leg with \
             these valves. The floor is the realisation itself: the valves keep re-filling \
             and venting the muscles as their lengths change (`bias` and `zero-command` in the \
             tables above).",
            study.budgets.iter().map(|r| r.budget_w).fold(0.0, f64::max),
            study.supply_power_w
        ));
    }
    out
}

/// `comfort_per_watt.csv`: `mode,scale,failed_runs` and the mean of each [`WATT_METRICS`]
/// entry; then a line per budget with the index of its best point.
pub fn watt_csv(study: &PneumaticsStudy) -> String {
    let mut s = String::from("mode,scale,failed_runs");
    for (name, _) in WATT_METRICS {
        s += ",";
        s += name;
    }
    s += ",best_within_w\n";
    for (i, p) in study.points.iter().enumerate() {
        s += &format!(
            "{},{},{}",
            p.mode.name(),
            kangaroo_sim::number(p.scale),
            p.failed
        );
        for v in &p.means {
            s += ",";
            if v.is_finite() {
                s += &kangaroo_sim::number(*v);
            }
        }
        let budgets: Vec<String> = study
            .budgets
            .iter()
            .filter(|b| b.best == Some(i))
            .map(|b| kangaroo_sim::number(b.budget_w))
            .collect();
        s += &format!(",{}\n", budgets.join(" "));
    }
    s
}

/// The figure: Wk a_w over passive against the compressor power, each family a line.
pub fn watt_panel(study: &PneumaticsStudy) -> Panel {
    let passive_wk = study
        .points
        .iter()
        .find(|p| p.mode == Mode::Passive)
        .map_or(f64::NAN, |p| p.means[0]);
    let of = |m: Mode| -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = study
            .points
            .iter()
            .filter(|p| p.mode == m && p.failed == 0)
            .map(|p| (p.means[WATT_POWER], p.means[0] / passive_wk))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    };
    let families = [
        (Mode::Lqr, "lqr, force weight scaled", 0, Stroke::Solid),
        (Mode::Pid, "pid, gains scaled", 2, Stroke::Solid),
        (Mode::Passive, "passive", 1, Stroke::Ring),
        (Mode::Bias, "bias", 3, Stroke::Ring),
    ];
    let all: Vec<(f64, f64)> = families.iter().flat_map(|f| of(f.0)).collect();
    let xs = scatter_axis(all.iter().map(|p| p.0));
    let series = families
        .iter()
        .map(|&(m, name, colour, stroke)| Series {
            name: format!("{}_wk_vs_passive", m.name().replace('-', "_")),
            label: name.into(),
            y: on_axis(&xs, &of(m)),
            colour,
            stroke,
        })
        .collect();
    Panel {
        id: "comfort_per_watt".into(),
        title: format!(
            "Comfort per watt, class {} at {} km/h: Wk a_w over passive against compressor power",
            WATT_CASE.0, WATT_CASE.1
        ),
        x_name: "compressor_power_w".into(),
        x_label: "compressor power per corner [W]".into(),
        y_label: "Wk a_w / passive [-]".into(),
        x: xs,
        series,
        y_cap: None,
        spans: Vec::new(),
    }
}
