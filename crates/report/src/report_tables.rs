//! The report's tables: ours beside the paper's, with the differences.

use crate::claims::ClaimCheck;
use crate::document::Block;
use crate::reproduction::Reproduction;
use crate::response::FrequencyResponse;
use crate::table7::{BASELINE, LEG, Table7Row};

/// A number with about four significant digits; `—` for NaN.
pub fn num(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        "—".into()
    } else if a >= 100.0 {
        format!("{x:.1}")
    } else if a >= 10.0 {
        format!("{x:.2}")
    } else if a >= 1.0 {
        format!("{x:.3}")
    } else {
        format!("{x:.4}")
    }
}

/// A paper value, `*` where the paper prints none.
pub fn paper(x: Option<f64>) -> String {
    x.map_or("*".into(), num)
}

fn ratio(ours: f64, p: Option<f64>) -> String {
    p.filter(|v| *v != 0.0)
        .map_or("—".into(), |v| format!("{:.2}", ours / v))
}

/// Table 6: road statistics, ours / paper.
pub fn table6(rep: &Reproduction) -> Block {
    let h = [
        "road",
        "km/h",
        "z min [m]",
        "z max [m]",
        "z RMS [m]",
        "a min [m/s²]",
        "a max [m/s²]",
        "a RMS [m/s²]",
    ];
    let rows = rep
        .table6
        .iter()
        .map(|r| {
            let mut row = vec![r.road.clone(), num(r.speed_kmh)];
            for i in 0..3 {
                row.push(format!("{} / {}", num(r.z[i]), paper(r.paper_z[i])));
            }
            for i in 0..3 {
                row.push(format!("{} / {}", num(r.a[i]), paper(r.paper_a[i])));
            }
            row
        })
        .collect();
    Block::Table(h.iter().map(|s| s.to_string()).collect(), rows)
}

/// Table 7 for the leg, one quantity (`acc`: acceleration, else displacement).
pub fn table7(rep: &Reproduction, acc: bool) -> Block {
    let u = if acc { "m/s²" } else { "m" };
    let h = vec![
        "road".to_string(),
        "mode".into(),
        format!("min [{u}]"),
        "paper".into(),
        format!("max [{u}]"),
        "paper".into(),
        format!("RMS [{u}]"),
        "paper".into(),
        "RMS ours/paper".into(),
        "decrease [%]".into(),
        "paper".into(),
        "stop contacts / lift-offs".into(),
    ];
    let rows = rep
        .table7
        .iter()
        .filter(|r| r.model == LEG)
        .map(|r: &Table7Row| {
            let (v, p) = if acc {
                (r.a, r.paper.as_ref().map(|p| p.a))
            } else {
                (r.z, r.paper.as_ref().map(|p| p.z))
            };
            let p = p.unwrap_or([None; 4]);
            vec![
                format!("{} {} km/h", r.road, num(r.speed_kmh)),
                r.mode.clone(),
                num(v[0]),
                paper(p[0]),
                num(v[1]),
                paper(p[1]),
                num(v[2]),
                paper(p[2]),
                ratio(v[2], p[2]),
                num(v[3]),
                paper(p[3]),
                format!("{} / {}", r.stop_contacts, r.lift_offs),
            ]
        })
        .collect();
    Block::Table(h, rows)
}

/// The baseline's tuning: the leg's modes and the quarter car's.
pub fn baseline_tuning(rep: &Reproduction) -> Block {
    let b = &rep.baseline;
    let mode = |m: Option<&crate::baseline::ModeMatch>| {
        m.map_or("—".into(), |m| {
            format!("{:.4} Hz, ζ = {:.4}", m.frequency_hz, m.damping_ratio)
        })
    };
    let rows = vec![
        vec![
            "first (body) mode".into(),
            mode(b.leg_modes.first()),
            mode(b.quarter_car_modes.first()),
        ],
        vec![
            "second (wheel) mode".into(),
            mode(b.leg_modes.get(1)),
            mode(b.quarter_car_modes.get(1)),
        ],
        vec![
            "sprung / unsprung mass [kg]".into(),
            format!(
                "{} / {} (wheel) + rods",
                b.params.sprung_mass, b.params.unsprung_mass
            ),
            format!("{} / {}", b.params.sprung_mass, b.params.unsprung_mass),
        ],
        vec![
            "spring k [N/m], damper c [N·s/m]".into(),
            "three lines (Table 4)".into(),
            format!("{:.1}, {:.1}", b.params.stiffness, b.params.damping),
        ],
        vec![
            "tyre k [N/m], c [N·s/m]".into(),
            format!("{}, {}", b.params.tyre_stiffness, b.params.tyre_damping),
            format!("{}, {}", b.params.tyre_stiffness, b.params.tyre_damping),
        ],
    ];
    Block::Table(
        vec!["".into(), "kangaroo leg".into(), "quarter car".into()],
        rows,
    )
}

/// The leg (passive) against the baseline in each case, and in each band of the sweep.
pub fn baseline_comparison(rep: &Reproduction) -> Block {
    let leg = |case: &str| {
        rep.table7
            .iter()
            .find(|r| r.model == LEG && r.case == case && r.mode == "passive")
    };
    let qc = |case: &str| {
        rep.table7
            .iter()
            .find(|r| r.model == BASELINE && r.case == case)
    };
    let mut rows = Vec::new();
    for c in &rep.cases {
        if let (Some(l), Some(q)) = (leg(&c.key), qc(&c.key)) {
            let peak = |r: &Table7Row| r.a[0].abs().max(r.a[1].abs());
            rows.push(vec![
                format!("{} {} km/h", c.label, num(c.speed_kmh)),
                format!("{} / {} ({:.2})", num(l.z[2]), num(q.z[2]), l.z[2] / q.z[2]),
                format!("{} / {} ({:.2})", num(l.a[2]), num(q.a[2]), l.a[2] / q.a[2]),
                format!(
                    "{} / {} ({:.2})",
                    num(peak(l)),
                    num(peak(q)),
                    peak(l) / peak(q)
                ),
            ]);
        }
    }
    let r = &rep.response;
    for (lo, hi) in [(0.0, 1.0), (1.0, 10.0), (10.0, 25.0 + 1e-9)] {
        let m = |p: &[crate::sweep::SweepPoint], v: fn(&crate::sweep::SweepPoint) -> f64| {
            FrequencyResponse::band_mean(p, lo, hi, v)
        };
        let (la, qa) = (m(&r.leg[0], |p| p.body_acc), m(&r.baseline, |p| p.body_acc));
        let (ld, qd) = (
            m(&r.leg[0], |p| p.deflection),
            m(&r.baseline, |p| p.deflection),
        );
        rows.push(vec![
            format!("sweep {lo}–{} Hz, band mean", hi.round()),
            format!("H_d {} / {} ({:.2})", num(ld), num(qd), ld / qd),
            format!("H_a {} / {} ({:.2})", num(la), num(qa), la / qa),
            "".into(),
        ]);
    }
    Block::Table(
        vec![
            "case".into(),
            "body displacement RMS [m], leg / quarter car (ratio)".into(),
            "body acceleration RMS [m/s²], leg / quarter car (ratio)".into(),
            "peak |body acceleration| [m/s²]".into(),
        ],
        rows,
    )
}

/// The claims about the figures, with our values.
pub fn claims(checks: &[ClaimCheck]) -> Block {
    let rows = checks
        .iter()
        .map(|c| {
            let v = if c.paper.value == "*" {
                String::new()
            } else {
                format!("{} {}", c.paper.value, c.paper.unit)
            };
            vec![
                format!("Fig. {}", c.paper.figure),
                c.paper.claim.clone(),
                v,
                c.ours.clone(),
            ]
        })
        .collect();
    Block::Table(
        vec![
            "figure".into(),
            "paper says".into(),
            "paper value".into(),
            "ours".into(),
        ],
        rows,
    )
}
