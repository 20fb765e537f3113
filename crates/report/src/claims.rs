//! Our values for the statements section 5 makes about Figs. 12 and 13, whose images the text
//! does not carry. Band statements are checked on band means of the swept transmissibility,
//! active over passive: "reduces" when the ratio is below 0.95, "equivalent" within ±10 %.

use crate::error::ReportError;
use crate::figures::fig12::{JOINTS, joint_changes};
use crate::paper::{PaperClaim, paper_claims};
use crate::reproduction::Reproduction;
use crate::response::FrequencyResponse;
use crate::sweep::SweepPoint;
use kangaroo_road::RoadKind;
use serde::Serialize;

/// A statement of the paper beside our value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimCheck {
    /// The paper's statement.
    pub paper: PaperClaim,
    /// Our value or finding.
    pub ours: String,
}

fn largest(values: &[f64], names: &[&str]) -> String {
    let i = (0..values.len())
        .max_by(|&a, &b| values[a].total_cmp(&values[b]))
        .unwrap_or(0);
    let list: Vec<String> = names
        .iter()
        .zip(values)
        .map(|(n, v)| format!("{n} {v:.4}"))
        .collect();
    format!("{} (peak |change|: {})", names[i], list.join(", "))
}

fn band(r: &FrequencyResponse, lo: f64, hi: f64, v: fn(&SweepPoint) -> f64) -> String {
    let mean = |m: usize| FrequencyResponse::band_mean(&r.leg[m], lo, hi, v);
    let (p, f, d) = (mean(0), mean(1), mean(2));
    let word = |x: f64| {
        if x < 0.95 {
            "reduces"
        } else if (x - 1.0).abs() <= 0.1 {
            "equivalent"
        } else if x > 1.0 {
            "increases"
        } else {
            "slightly reduces"
        }
    };
    format!(
        "band mean over passive: fuzzy {:.3} ({}), PID {:.3} ({})",
        f / p,
        word(f / p),
        d / p,
        word(d / p)
    )
}

/// Our value for each claim of `data/paper/section5_claims.csv`.
pub fn claims(rep: &Reproduction) -> Result<Vec<ClaimCheck>, ReportError> {
    let imp = rep.cases.iter().position(|c| c.key == "impulse");
    let height = |r: usize| {
        imp.and_then(|c| match &rep.cases[c].runs.get(r)?.1.kind {
            RoadKind::Bump(b) => Some(b.height.abs()),
            _ => None,
        })
        .unwrap_or(f64::NAN)
    };
    let run = |r: usize| imp.and_then(|c| rep.leg[c].get(r)).map(|m| &m[0]);
    let ext = |x: &[f64], max: bool| {
        x.iter().copied().fold(
            if max {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            },
            |a, b| {
                if max { a.max(b) } else { a.min(b) }
            },
        )
    };
    let peak_abs = |x: &[f64]| x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let (up, down) = (run(0), run(1));
    let r = &rep.response;
    let mut out = Vec::new();
    for c in paper_claims()? {
        let ours = match (c.id.as_str(), up, down) {
            ("impulse_up_reduction", Some(u), _) => {
                format!("{:.1} %", 100.0 * (1.0 - ext(&u.body_z, true) / height(0)))
            }
            ("impulse_down_reduction", _, Some(d)) => {
                format!("{:.1} %", 100.0 * (1.0 + ext(&d.body_z, false) / height(1)))
            }
            ("impulse_acc_max_ratio", Some(u), Some(d)) => {
                format!("{:.3}", ext(&u.body_acc, true) / ext(&d.body_acc, true))
            }
            ("impulse_acc_min_ratio", Some(u), Some(d)) => {
                format!("{:.3}", ext(&u.body_acc, false) / ext(&d.body_acc, false))
            }
            ("largest_spring", Some(u), _) => {
                let v: Vec<f64> = u.springs.iter().map(|s| peak_abs(s)).collect();
                largest(&v, &["foot", "calf", "thigh"])
            }
            ("largest_joint", Some(u), _) => {
                let v: Vec<f64> = joint_changes(u).iter().map(|s| peak_abs(s)).collect();
                largest(&v, &JOINTS)
            }
            ("low_band", ..) => band(r, 0.0, 1.0, |p| p.body_acc),
            ("mid_band_acc", ..) => band(r, 1.0, 10.0, |p| p.body_acc),
            ("mid_band_defl", ..) => band(r, 1.0, 10.0, |p| p.deflection),
            ("high_band", ..) => band(r, 10.0, 25.0 + 1e-9, |p| p.body_acc),
            _ => "not computed".into(),
        };
        out.push(ClaimCheck { paper: c, ours });
    }
    Ok(out)
}
