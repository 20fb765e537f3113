//! Parsers for the value syntax of `.fis` lines.

use crate::error::ControlError;
use crate::membership::{MembershipFn, Term};
use crate::operators::Connective;
use crate::rule::Rule;

/// A line being parsed: its number and text, for error messages.
#[derive(Clone, Copy)]
pub(super) struct Line<'a> {
    pub no: usize,
    pub text: &'a str,
}

impl Line<'_> {
    pub fn err(&self, expected: impl Into<String>) -> ControlError {
        ControlError::fis(self.no, expected, self.text)
    }

    pub fn content(&self, e: ControlError) -> ControlError {
        ControlError::fis_content(self.no, e)
    }
}

/// `'text'` → `text` (the whole value must be one quoted string).
pub(super) fn quoted<'a>(line: Line, value: &'a str) -> Result<&'a str, ControlError> {
    let (s, rest) = take_quoted(line, value.trim())?;
    if rest.trim().is_empty() {
        Ok(s)
    } else {
        Err(line.err("nothing after the closing quote"))
    }
}

/// Splits `'text'rest` into `text` and `rest`.
fn take_quoted<'a>(line: Line, v: &'a str) -> Result<(&'a str, &'a str), ControlError> {
    let body = v
        .strip_prefix('\'')
        .ok_or_else(|| line.err("a quoted string like 'name'"))?;
    let end = body
        .find('\'')
        .ok_or_else(|| line.err("a closing quote '"))?;
    Ok((&body[..end], &body[end + 1..]))
}

/// A non-negative integer such as `NumMFs=7`.
pub(super) fn count(line: Line, value: &str) -> Result<usize, ControlError> {
    value
        .trim()
        .parse()
        .map_err(|_| line.err("a non-negative integer"))
}

/// `[1 2.5 -3]` or `[1,2.5,-3]` → numbers.
pub(super) fn numbers(line: Line, value: &str) -> Result<Vec<f64>, ControlError> {
    let v = value.trim();
    let inner = v
        .strip_prefix('[')
        .and_then(|x| x.strip_suffix(']'))
        .ok_or_else(|| line.err("a bracketed list of numbers like [0 1]"))?;
    inner
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| {
            t.parse::<f64>()
                .map_err(|_| line.err(format!("a number in the list, not `{t}`")))
        })
        .collect()
}

/// `'NB':'gaussmf',[0.42 -3]` → a validated term; `owner` names its variable for errors.
pub(super) fn membership(line: Line, value: &str, owner: &str) -> Result<Term, ControlError> {
    let (name, rest) = take_quoted(line, value.trim())?;
    let rest = rest
        .trim_start()
        .strip_prefix(':')
        .ok_or_else(|| line.err("':' after the MF name"))?;
    let (kind, rest) = take_quoted(line, rest.trim_start())?;
    let rest = rest
        .trim_start()
        .strip_prefix(',')
        .ok_or_else(|| line.err("',' before the MF parameters"))?;
    let params = numbers(line, rest)?;
    let mf = MembershipFn::from_matlab(kind, &params).map_err(|e| line.content(e))?;
    if name.is_empty() {
        return Err(line.err("a non-empty MF name"));
    }
    mf.validate(&format!("{owner} MF '{name}'"))
        .map_err(|e| line.content(e))?;
    Ok(Term {
        name: name.to_string(),
        mf,
    })
}

/// `1 2, 3 4 5 (1) : 1` → a rule (index ranges are checked later against the variables).
pub(super) fn rule(line: Line) -> Result<Rule, ControlError> {
    let t = line.text;
    let (lists, rest) = t
        .split_once('(')
        .ok_or_else(|| line.err("'(weight)' after the indices"))?;
    let (weight, rest) = rest
        .split_once(')')
        .ok_or_else(|| line.err("')' after the weight"))?;
    let conn = rest
        .trim()
        .strip_prefix(':')
        .ok_or_else(|| line.err("': connective' after the weight"))?;
    let (ante, cons) = lists
        .split_once(',')
        .ok_or_else(|| line.err("',' between antecedents and consequents"))?;
    let ints = |s: &str| -> Result<Vec<i32>, ControlError> {
        s.split_whitespace()
            .map(|x| {
                x.parse::<i32>()
                    .map_err(|_| line.err(format!("an integer MF index, not `{x}`")))
            })
            .collect()
    };
    let weight = weight
        .trim()
        .parse::<f64>()
        .map_err(|_| line.err("a number as rule weight"))?;
    let connective = match conn.trim() {
        "1" => Connective::And,
        "2" => Connective::Or,
        _ => return Err(line.err("connective 1 (AND) or 2 (OR) after ':'")),
    };
    Ok(Rule {
        antecedents: ints(ante)?,
        consequents: ints(cons)?,
        weight,
        connective,
    })
}
