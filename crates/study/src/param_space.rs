//! The parameter space of a design study (`tune`, `sensitivity`): model keys (the key space of
//! `--set`), each over a range or a set of choices, written `--param`:
//!
//! - `KEY=LO..HI`: uniform between LO and HI (rounded to whole numbers where the model's key
//!   takes an integer);
//! - `KEY=LO..HI:log`: log-uniform (0 < LO), for stiffnesses, gains and weights spanning decades;
//! - `KEY=a,b,c`: one of the choices (a variant, a stop law, a road method), as `--grid` takes.
//!
//! A point of the space is given in unit coordinates `u ∈ [0, 1]ⁿ`, one per parameter, which
//! is what samplers and optimisers work in; [`ParamSpace::sets`] turns it into `--set` strings.

use crate::error::StudyError;
use kangaroo_sim::Model;
use serde::Serialize;

/// How one parameter varies.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// A number between `lo` and `hi`.
    Range {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
        /// Log-uniform rather than uniform.
        log: bool,
        /// Rounded to whole numbers (the key takes an integer).
        integer: bool,
    },
    /// One of these TOML literals, as written.
    Choice(Vec<String>),
}

/// One parameter of the space.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Param {
    /// Dotted model key, as for `--set`.
    pub key: String,
    /// Its range or choices.
    pub axis: Axis,
}

/// The parameters of a study, in the order given.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamSpace {
    /// The parameters.
    pub params: Vec<Param>,
}

impl Param {
    /// Parses one `--param` value without checking its key against a model (for keys outside
    /// the model, such as a road's).
    pub fn parse(spec: &str) -> Result<Self, StudyError> {
        parse_one(spec)
    }

    /// The value at unit coordinate `u` (clamped to [0, 1]), as a TOML literal.
    pub fn value(&self, u: f64) -> String {
        let u = if u.is_nan() { 0.5 } else { u.clamp(0.0, 1.0) };
        match &self.axis {
            Axis::Range {
                lo,
                hi,
                log,
                integer,
            } => {
                let v = if *log {
                    (lo.ln() + u * (hi.ln() - lo.ln())).exp()
                } else {
                    lo + u * (hi - lo)
                };
                if *integer {
                    format!("{}", v.round() as i64)
                } else {
                    format!("{v:?}")
                }
            }
            Axis::Choice(c) => c[((u * c.len() as f64) as usize).min(c.len() - 1)].clone(),
        }
    }

    /// The number of distinct values (`None`: a continuum).
    pub fn levels(&self) -> Option<usize> {
        match &self.axis {
            Axis::Choice(c) => Some(c.len()),
            Axis::Range { .. } => None,
        }
    }
}

impl ParamSpace {
    /// Parses `--param` values and checks each key and each end of its range against the model
    /// given by `model_file` and `sets`, so that an error names the parameter at fault.
    pub fn parse(
        specs: &[String],
        model_file: Option<(&str, &str)>,
        sets: &[String],
    ) -> Result<Self, StudyError> {
        if specs.is_empty() {
            return Err(StudyError::input(
                "--param",
                "",
                "at least one `dotted.key=LO..HI` (or `=LO..HI:log`, or `=a,b,c`)",
            ));
        }
        let mut params: Vec<Param> = Vec::new();
        for spec in specs {
            let p = parse_one(spec)?;
            if params.iter().any(|q| q.key == p.key) {
                return Err(StudyError::input(
                    "--param",
                    spec,
                    "this key is already a parameter",
                ));
            }
            refuse_vehicle_key("--param", spec, &p.key, model_file, sets)?;
            let ends: Vec<String> = match &p.axis {
                Axis::Choice(c) => c.clone(),
                Axis::Range { .. } => vec![p.value(0.0), p.value(1.0)],
            };
            for v in ends {
                let mut all = sets.to_vec();
                all.push(format!("{}={v}", p.key));
                Model::resolve(model_file, &all)
                    .map_err(|e| StudyError::input("--param", spec, e))?;
            }
            params.push(p);
        }
        Ok(Self { params })
    }

    /// Number of parameters.
    pub fn dim(&self) -> usize {
        self.params.len()
    }

    /// The `--set` strings of the point at unit coordinates `u` (one per parameter).
    pub fn sets(&self, u: &[f64]) -> Vec<String> {
        debug_assert_eq!(u.len(), self.dim());
        self.params
            .iter()
            .zip(u)
            .map(|(p, &x)| format!("{}={}", p.key, p.value(x)))
            .collect()
    }

    /// The model at unit coordinates `u`: `model_file` and `sets`, then the parameters.
    pub fn model(
        &self,
        model_file: Option<(&str, &str)>,
        sets: &[String],
        u: &[f64],
    ) -> Result<Model, StudyError> {
        let mut all = sets.to_vec();
        let point = self.sets(u);
        all.extend(point.iter().cloned());
        Model::resolve(model_file, &all)
            .map_err(|e| StudyError::input("--param", point.join(" "), e))
    }
}

/// A `vehicle.` key as a study's parameter or grid axis (`flag`, as given in `spec`) when the
/// base model (`model_file`, `sets`) is the quarter leg is an error: its points would be half
/// cars, while the study's metrics and modes are checked against the leg's.
pub(crate) fn refuse_vehicle_key(
    flag: &str,
    spec: &str,
    key: &str,
    model_file: Option<(&str, &str)>,
    sets: &[String],
) -> Result<(), StudyError> {
    let vehicle_key = key == "vehicle" || key.starts_with("vehicle.");
    if vehicle_key && Model::resolve(model_file, sets).is_ok_and(|m| m.vehicle.is_none()) {
        return Err(StudyError::input(
            flag,
            spec,
            "a key of the half car on the quarter leg: give --vehicle half-car (or a model file with a [vehicle] section, or a --set vehicle.…) to study the half car, whose metrics and modes are its own",
        ));
    }
    Ok(())
}

fn parse_one(spec: &str) -> Result<Param, StudyError> {
    let bad = |why: &str| StudyError::input("--param", spec, why);
    let (key, rest) = spec.split_once('=').ok_or_else(|| {
        bad("expected `dotted.key=LO..HI`, `dotted.key=LO..HI:log` or `dotted.key=a,b,c`")
    })?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|p| p.trim().is_empty()) {
        return Err(bad("the key has an empty part"));
    }
    let rest = rest.trim();
    let axis = if let Some((lo, hi)) = rest.split_once("..") {
        let (hi, log) = match hi.trim().strip_suffix(":log") {
            Some(h) => (h, true),
            None => (hi, false),
        };
        let (lo, hi) = (lo.trim(), hi.trim());
        let num = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
        let (Some(l), Some(h)) = (num(lo), num(hi)) else {
            return Err(bad(
                "LO and HI must be finite numbers, e.g. `leg.foot.stiffness=2e4..4e4`",
            ));
        };
        if l >= h {
            return Err(bad("LO must be less than HI"));
        }
        if log && l <= 0.0 {
            return Err(bad("a `:log` range needs 0 < LO"));
        }
        Axis::Range {
            lo: l,
            hi: h,
            log,
            integer: takes_integer(key),
        }
    } else {
        let c: Vec<String> = rest.split(',').map(|v| v.trim().to_string()).collect();
        if c.len() < 2 || c.iter().any(String::is_empty) {
            return Err(bad(
                "choices are two or more values `a,b,c`, none empty; a range is `LO..HI`",
            ));
        }
        if let Some(v) = c
            .iter()
            .enumerate()
            .find(|(i, v)| c[..*i].contains(v))
            .map(|(_, v)| v)
        {
            return Err(bad(&format!("the choice `{v}` is listed twice")));
        }
        Axis::Choice(c)
    };
    Ok(Param {
        key: key.into(),
        axis,
    })
}

/// Whether the embedded model's `key` holds an integer (a count, not a quantity).
fn takes_integer(key: &str) -> bool {
    let Ok(mut v) = toml::from_str::<toml::Value>(kangaroo_sim::PAPER_MODEL) else {
        return false;
    };
    for part in key.split('.') {
        match v.get(part.trim()) {
            Some(next) => v = next.clone(),
            None => return false,
        }
    }
    v.is_integer()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn space(specs: &[&str]) -> Result<ParamSpace, StudyError> {
        let specs: Vec<String> = specs.iter().map(|s| s.to_string()).collect();
        ParamSpace::parse(&specs, None, &[])
    }

    #[test]
    fn ranges_choices_and_logs_map_the_unit_cube() {
        let s = space(&[
            "leg.foot.stiffness=20000..40000",
            "leg.foot.damping=100..10000:log",
            "solver.method=rk4,dopri5",
        ])
        .unwrap();
        assert_eq!(
            s.sets(&[0.5, 0.5, 0.0]),
            vec![
                "leg.foot.stiffness=30000.0",
                "leg.foot.damping=1000.0000000000007",
                "solver.method=rk4"
            ]
        );
        assert_eq!(s.params[2].value(0.99), "dopri5");
        let counts = space(&["fuzzy.resolution=51..201"]).unwrap();
        assert_eq!(counts.params[0].value(0.5), "126");
        assert_eq!(s.params[0].value(2.0), "40000.0");
        let m = s.model(None, &[], &[0.25, 1.0, 1.0]).unwrap();
        assert_eq!(m.leg.foot.stiffness, 25000.0);
    }

    #[test]
    fn bad_params_name_the_flag_and_say_what_is_accepted() {
        for (spec, says) in [
            ("leg.foot.stiffness", "expected"),
            ("leg.foot.stiffness=4..2", "less than"),
            ("leg.foot.stiffness=0..2:log", "0 < LO"),
            ("leg.foot.stiffnes=1..2", "stiffness"),
            ("leg.foot.stiffness=a..b", "finite numbers"),
            ("solver.method=rk4", "two or more"),
            ("leg.foot.stiffness=-5..2", "leg.foot.stiffness"),
        ] {
            let e = space(&[spec]).unwrap_err().to_string();
            assert!(e.contains("--param") && e.contains(says), "{spec}: {e}");
        }
        let e = space(&["leg.foot.stiffness=1..2", "leg.foot.stiffness=3..4"]).unwrap_err();
        assert!(e.to_string().contains("already"), "{e}");
        assert!(space(&[]).unwrap_err().to_string().contains("at least one"));
    }
}
