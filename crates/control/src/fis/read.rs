//! Reading `.fis` text into a [`MamdaniSpec`].

use super::fields::{self, Line};
use crate::defuzz::Defuzz;
use crate::error::ControlError;
use crate::membership::{Term, Variable};
use crate::operators::{AggMethod, AndMethod, ImpMethod, OrMethod};
use crate::spec::MamdaniSpec;
use std::collections::BTreeMap;

/// Which section the reader is in.
#[derive(Clone, Copy, PartialEq)]
enum Section {
    Start,
    System,
    Input(usize),
    Output(usize),
    Rules,
}

/// A variable section as read, before its counts are checked.
#[derive(Default)]
struct RawVar<'a> {
    header: Option<Line<'a>>,
    name: Option<String>,
    range: Option<[f64; 2]>,
    num_mfs: Option<(Line<'a>, usize)>,
    mfs: BTreeMap<usize, (Line<'a>, Term)>,
}

/// Parses `.fis` text as MATLAB's `readfis` does, for Mamdani systems. Errors give the line
/// number and what was expected there. Blank lines, lines starting with `#` (fuzzylite's
/// header) and `%` comments (MATLAB's, to the end of the line, outside quotes) are ignored, as
/// are unknown keys such as `Version=`; spaces around `=` are allowed and numbers take MATLAB's
/// literal forms (`1.000`, `.5`, `1e-3`, `1d-3`). Missing `Type`, `Name` and method keys take
/// MATLAB's defaults (`mamdani`, `Untitled`, min, max, min, max, centroid); `Num…` counts are
/// optional but must match when present. Rule lines are read once the variables are known, in
/// MATLAB's indexed form.
pub fn from_fis(text: &str) -> Result<MamdaniSpec, ControlError> {
    let mut spec = MamdaniSpec::new("");
    let mut sys: BTreeMap<&str, (Line, &str)> = BTreeMap::new();
    let mut inputs: BTreeMap<usize, RawVar> = BTreeMap::new();
    let mut outputs: BTreeMap<usize, RawVar> = BTreeMap::new();
    let mut rule_lines: Vec<Line> = Vec::new();
    let mut section = Section::Start;
    // Old MATLAB versions separate lines with a bare carriage return.
    let lines: Box<dyn Iterator<Item = &str>> = if text.contains('\n') {
        Box::new(text.lines())
    } else {
        Box::new(text.split('\r'))
    };
    for (i, raw) in lines.enumerate() {
        let line = Line {
            no: i + 1,
            text: fields::strip_comment(raw.trim()),
        };
        if line.text.is_empty() || line.text.starts_with('#') {
            continue;
        }
        if line.text.starts_with('[') && !line.text.contains('=') {
            section = header(line)?;
            let (map, n) = match section {
                Section::Input(n) => (&mut inputs, n),
                Section::Output(n) => (&mut outputs, n),
                _ => continue,
            };
            if map
                .insert(
                    n,
                    RawVar {
                        header: Some(line),
                        ..RawVar::default()
                    },
                )
                .is_some()
            {
                return Err(line.err("each [InputN]/[OutputN] section only once"));
            }
            continue;
        }
        match section {
            Section::Start => return Err(line.err("the [System] section first")),
            Section::Rules => rule_lines.push(line),
            Section::System => {
                let (k, v) = key_value(line)?;
                sys.insert(k, (line, v));
            }
            Section::Input(n) | Section::Output(n) => {
                let (map, role) = match section {
                    Section::Input(_) => (&mut inputs, "input"),
                    _ => (&mut outputs, "output"),
                };
                if let Some(var) = map.get_mut(&n) {
                    var_line(line, role, var)?;
                }
            }
        }
    }
    let at = |k: &str| sys.get(k).copied();
    // MATLAB's defaults when the keys are left out: Type='mamdani', Name='Untitled'.
    if let Some((l, v)) = at("Type")
        && fields::quoted(l, v)? != "mamdani"
    {
        return Err(l.err("Type='mamdani' (other types are not supported)"));
    }
    spec.name = match at("Name") {
        Some((l, v)) => fields::quoted(l, v)?.to_string(),
        None => "Untitled".to_string(),
    };
    let method = |key: &str| -> Result<Option<(Line, &str)>, ControlError> {
        at(key)
            .map(|(l, v)| Ok((l, fields::quoted(l, v)?)))
            .transpose()
    };
    let wrap = |l: Line, e: ControlError| l.content(e);
    if let Some((l, m)) = method("AndMethod")? {
        spec.and_method = AndMethod::from_fis_name(m).map_err(|e| wrap(l, e))?;
    }
    if let Some((l, m)) = method("OrMethod")? {
        spec.or_method = OrMethod::from_fis_name(m).map_err(|e| wrap(l, e))?;
    }
    if let Some((l, m)) = method("ImpMethod")? {
        spec.imp_method = ImpMethod::from_fis_name(m).map_err(|e| wrap(l, e))?;
    }
    if let Some((l, m)) = method("AggMethod")? {
        spec.agg_method = AggMethod::from_fis_name(m).map_err(|e| wrap(l, e))?;
    }
    if let Some((l, m)) = method("DefuzzMethod")? {
        spec.defuzz = Defuzz::from_fis_name(m).map_err(|e| wrap(l, e))?;
    }
    spec.inputs = finish_vars("Input", inputs, at("NumInputs"))?;
    spec.outputs = finish_vars("Output", outputs, at("NumOutputs"))?;
    let (n_in, n_out) = (spec.inputs.len(), spec.outputs.len());
    let rules = rule_lines
        .into_iter()
        .filter_map(|l| {
            fields::rule(l, n_in, n_out)
                .map(|r| r.map(|r| (l, r)))
                .transpose()
        })
        .collect::<Result<Vec<_>, ControlError>>()?;
    if let Some((l, v)) = at("NumRules")
        && fields::count(l, v)? != rules.len()
    {
        return Err(l.err(format!("NumRules equal to the {} rule lines", rules.len())));
    }
    for (n, (line, rule)) in rules.iter().enumerate() {
        spec.validate_rule(n + 1, rule)
            .map_err(|e| line.content(e))?;
    }
    spec.rules = rules.into_iter().map(|(_, r)| r).collect();
    spec.validate()
        .map_err(|e| ControlError::fis_content(0, e))?;
    Ok(spec)
}

/// `[System]`, `[Input3]`, `[Output1]`, `[Rules]`.
fn header(line: Line) -> Result<Section, ControlError> {
    let name = line
        .text
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'));
    let expected = "a section header [System], [InputN], [OutputN] or [Rules]";
    let name = name.ok_or_else(|| line.err(expected))?.trim();
    let number = |rest: &str| match rest.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(line.err("a section number ≥ 1, e.g. [Input1]")),
    };
    match name {
        "System" => Ok(Section::System),
        "Rules" => Ok(Section::Rules),
        _ if name.starts_with("Input") => Ok(Section::Input(number(&name[5..])?)),
        _ if name.starts_with("Output") => Ok(Section::Output(number(&name[6..])?)),
        _ => Err(line.err(expected)),
    }
}

fn key_value<'a>(line: Line<'a>) -> Result<(&'a str, &'a str), ControlError> {
    let (k, v) = line
        .text
        .split_once('=')
        .ok_or_else(|| line.err("a `Key=value` line"))?;
    Ok((k.trim(), v.trim()))
}

/// One line of an `[InputN]`/`[OutputN]` section.
fn var_line<'a>(line: Line<'a>, role: &str, var: &mut RawVar<'a>) -> Result<(), ControlError> {
    let (k, v) = key_value(line)?;
    match k {
        "Name" => var.name = Some(fields::quoted(line, v)?.to_string()),
        "Range" => match fields::numbers(line, v)?.as_slice() {
            &[lo, hi] if lo.is_finite() && hi.is_finite() && lo < hi => var.range = Some([lo, hi]),
            _ => return Err(line.err("Range=[min max] with finite min < max")),
        },
        "NumMFs" => var.num_mfs = Some((line, fields::count(line, v)?)),
        _ if k.starts_with("MF") => {
            let n = k[2..].parse::<usize>().ok().filter(|&n| n >= 1);
            let n = n.ok_or_else(|| line.err("a key MFk with k ≥ 1"))?;
            let owner = match &var.name {
                Some(name) => format!("{role} '{name}'"),
                None => role.to_string(),
            };
            let term = fields::membership(line, v, &owner)?;
            if var.mfs.insert(n, (line, term)).is_some() {
                return Err(line.err(format!("MF{n} defined only once")));
            }
        }
        _ => {}
    }
    Ok(())
}

/// Checks that sections are numbered 1..=N and complete, and turns them into variables.
fn finish_vars(
    role: &str,
    raw: BTreeMap<usize, RawVar<'_>>,
    declared: Option<(Line, &str)>,
) -> Result<Vec<Variable>, ControlError> {
    if let Some((l, v)) = declared
        && fields::count(l, v)? != raw.len()
    {
        return Err(l.err(format!(
            "Num{role}s equal to the {} [{role}N] sections",
            raw.len()
        )));
    }
    let mut vars = Vec::with_capacity(raw.len());
    for (i, (n, var)) in raw.into_iter().enumerate() {
        let at = var.header.unwrap_or(Line { no: 0, text: "" });
        if n != i + 1 {
            return Err(at.err(format!(
                "[{role}{}] (sections numbered from 1 without gaps)",
                i + 1
            )));
        }
        let name = var
            .name
            .ok_or_else(|| at.err(format!("Name='…' in [{role}{n}]")))?;
        let range = var
            .range
            .ok_or_else(|| at.err(format!("Range=[min max] in [{role}{n}]")))?;
        let count = var.mfs.len();
        if let Some((l, k)) = var.num_mfs
            && k != count
        {
            return Err(l.err(format!(
                "NumMFs equal to the {count} MF lines of [{role}{n}]"
            )));
        }
        let mut terms = Vec::with_capacity(count);
        for (k, (key, (l, term))) in var.mfs.into_iter().enumerate() {
            if key != k + 1 {
                return Err(l.err(format!(
                    "MF{} (MF lines numbered from 1 without gaps)",
                    k + 1
                )));
            }
            terms.push(term);
        }
        vars.push(Variable { name, range, terms });
    }
    Ok(vars)
}
