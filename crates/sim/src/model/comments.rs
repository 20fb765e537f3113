//! The comments of the embedded paper model (units, sources, meanings), by dotted key: what
//! `kangaroo model` appends to a resolved model and what a model description shows of each key.

use crate::model::paper::PAPER_MODEL;
use std::collections::HashMap;

/// The comment of each key and section of [`PAPER_MODEL`] (and of the half car's section) that has one, by dotted key
/// (`leg.tyre.stiffness` → `[N/m]`, `leg.tyre` → `not given in the paper`).
pub fn key_comments() -> HashMap<String, String> {
    let mut comments = HashMap::new();
    let mut section = String::new();
    let half_car = crate::model::vehicle_settings::HALF_CAR_MODEL;
    for line in PAPER_MODEL.lines().chain(half_car.lines()) {
        let (code, comment) = line.split_once('#').unwrap_or((line, ""));
        let code = code.trim();
        let key = if let Some(s) = code.strip_prefix('[').and_then(|c| c.strip_suffix(']')) {
            section = s.trim().to_string();
            section.clone()
        } else if let Some((k, _)) = code.split_once('=') {
            if section.is_empty() {
                k.trim().to_string()
            } else {
                format!("{section}.{}", k.trim())
            }
        } else {
            continue;
        };
        if !comment.trim().is_empty() {
            comments
                .entry(key)
                .or_insert_with(|| comment.trim().to_string());
        }
    }
    comments
}

/// A half car's corner's own leg key (`vehicle.rear.leg.tyre.stiffness`) as its axle and the
/// `[leg]` key it stands for (`rear`, `leg.tyre.stiffness`); `None` for another key.
pub fn corner_leg_key(key: &str) -> Option<(&'static str, String)> {
    ["front", "rear"].into_iter().find_map(|axle| {
        key.strip_prefix(&format!("vehicle.{axle}.leg."))
            .map(|rest| (axle, format!("leg.{rest}")))
    })
}

/// The unit of `key` in its comment (the first `[...]`), or that of the same key in a sibling
/// section (`leg.calf.stiffness` takes `leg.foot.stiffness`'s `N/m`), or one read from the key's
/// suffix (`_deg`); `None` if no comment gives one. A half car's corner's own leg key
/// (`vehicle.rear.leg.tyre.stiffness`) has the unit of the `[leg]` key it stands for.
pub fn key_unit(comments: &HashMap<String, String>, key: &str) -> Option<String> {
    if let Some((_, leg_key)) = corner_leg_key(key) {
        return key_unit(comments, &leg_key);
    }
    let bracket = |c: &str| {
        let start = c.find('[')?;
        let end = start + c[start..].find(']')?;
        Some(c[start + 1..end].trim().to_string())
    };
    if let Some(u) = comments.get(key).and_then(|c| bracket(c)) {
        return Some(u);
    }
    if key.ends_with("_deg") {
        return Some("deg".into());
    }
    let (parent, leaf) = key.rsplit_once('.')?;
    let grand = parent.rsplit_once('.').map_or("", |(g, _)| g);
    let mut siblings: Vec<&String> = comments
        .keys()
        .filter(|k| {
            k.rsplit_once('.').is_some_and(|(p, l)| {
                l == leaf && p.rsplit_once('.').map_or("", |(g, _)| g) == grand && p != parent
            })
        })
        .collect();
    siblings.sort();
    siblings.into_iter().find_map(|k| bracket(&comments[k]))
}
