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

/// Splits `'text'rest` (or `"text"rest`, MATLAB's string literal) into `text` and `rest`.
fn take_quoted<'a>(line: Line, v: &'a str) -> Result<(&'a str, &'a str), ControlError> {
    let quote = v
        .chars()
        .next()
        .filter(|&c| c == '\'' || c == '"')
        .ok_or_else(|| line.err("a quoted string like 'name'"))?;
    let body = &v[1..];
    let end = body
        .find(quote)
        .ok_or_else(|| line.err(format!("a closing quote {quote}")))?;
    Ok((&body[..end], &body[end + 1..]))
}

/// The text before a `%` comment that is not inside quotes (MATLAB's comment character).
pub(super) fn strip_comment(text: &str) -> &str {
    let mut quote = None;
    for (i, c) in text.char_indices() {
        match (quote, c) {
            (None, '\'' | '"') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            (None, '%') => return text[..i].trim_end(),
            _ => {}
        }
    }
    text
}

/// A number in MATLAB's literal syntax: `3`, `-2`, `1.000`, `.5`, `5.`, `+1e-3`, `2.5E2`,
/// `1d3` (MATLAB's `d` exponent), `Inf`, `-Inf`, `NaN`.
pub(super) fn matlab_number(token: &str) -> Option<f64> {
    let t = token.trim();
    let unsigned = t.strip_prefix(['+', '-']).unwrap_or(t);
    let negative = t.starts_with('-');
    if unsigned.eq_ignore_ascii_case("inf") {
        return Some(if negative {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        });
    }
    if unsigned.eq_ignore_ascii_case("nan") {
        return Some(f64::NAN);
    }
    let allowed =
        |c: char| c.is_ascii_digit() || matches!(c, '.' | '+' | '-' | 'e' | 'E' | 'd' | 'D');
    if !unsigned.starts_with(|c: char| c.is_ascii_digit() || c == '.') || !t.chars().all(allowed) {
        return None;
    }
    t.replace(['d', 'D'], "e").parse().ok()
}

/// A whole number in MATLAB's syntax (`3`, `3.000`, `-2`, `3e0`) within ±`limit`.
pub(super) fn whole_number(token: &str, limit: f64) -> Option<i64> {
    matlab_number(token)
        .filter(|x| x.fract() == 0.0 && x.abs() <= limit)
        .map(|x| x as i64)
}

/// A non-negative integer such as `NumMFs=7` (or `7.000`).
pub(super) fn count(line: Line, value: &str) -> Result<usize, ControlError> {
    whole_number(value, 1e9)
        .and_then(|n| usize::try_from(n).ok())
        .ok_or_else(|| line.err("a non-negative integer"))
}

/// `[1 2.5 -3]`, `[1,2.5,-3]` or `[1;2.5;-3]` → numbers in MATLAB's literal syntax.
pub(super) fn numbers(line: Line, value: &str) -> Result<Vec<f64>, ControlError> {
    let v = value.trim();
    let inner = v
        .strip_prefix('[')
        .and_then(|x| x.strip_suffix(']'))
        .ok_or_else(|| line.err("a bracketed list of numbers like [0 1]"))?;
    inner
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|t| !t.is_empty())
        .map(|t| {
            matlab_number(t).ok_or_else(|| line.err(format!("a number in the list, not `{t}`")))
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

/// A rule line in MATLAB's indexed form. As MATLAB's `readfis` does, the punctuation `,` `(`
/// `)` `:` `#` only separates: the line must hold `n_in` input MF indices, `n_out` output MF
/// indices, the weight and the connective, in this order (`1 2, 1 (1) : 1`, `1 2 1 1 1` and
/// fuzzylite's `1.000 2.000 , 1.000 (1.000) : 1` are the same rule). Index ranges are checked
/// later against the variables. A line of punctuation only is no rule (`None`), as in MATLAB.
pub(super) fn rule(line: Line, n_in: usize, n_out: usize) -> Result<Option<Rule>, ControlError> {
    let tokens: Vec<&str> = strip_comment(line.text)
        .split(|c: char| c.is_whitespace() || matches!(c, ',' | '(' | ')' | ':' | '#'))
        .filter(|t| !t.is_empty())
        .collect();
    let want = n_in + n_out + 2;
    if tokens.is_empty() {
        return Ok(None);
    }
    if tokens.len() != want {
        let example = |k: usize| vec!["1"; k].join(" ");
        return Err(line.err(format!(
            "{want} numbers: {n_in} input MF indices, {n_out} output MF indices, the weight and \
             the connective, e.g. `{}, {} (1) : 1` (this line has {})",
            example(n_in),
            example(n_out),
            tokens.len()
        )));
    }
    let index = |(k, t): (usize, &&str)| -> Result<i32, ControlError> {
        let role = if k < n_in {
            format!("input {}", k + 1)
        } else {
            format!("output {}", k - n_in + 1)
        };
        whole_number(t, f64::from(i32::MAX))
            .map(|n| n as i32)
            .ok_or_else(|| line.err(format!("an integer MF index for {role}, not `{t}`")))
    };
    let antecedents = tokens[..n_in]
        .iter()
        .enumerate()
        .map(index)
        .collect::<Result<_, _>>()?;
    let consequents = tokens[n_in..n_in + n_out]
        .iter()
        .enumerate()
        .map(|(k, t)| index((k + n_in, t)))
        .collect::<Result<_, _>>()?;
    let weight = matlab_number(tokens[want - 2]).ok_or_else(|| {
        line.err(format!(
            "a number as rule weight, not `{}`",
            tokens[want - 2]
        ))
    })?;
    let connective = match whole_number(tokens[want - 1], 2.0) {
        Some(1) => Connective::And,
        Some(2) => Connective::Or,
        _ => return Err(line.err("connective 1 (AND) or 2 (OR) as the last number")),
    };
    Ok(Some(Rule {
        antecedents,
        consequents,
        weight,
        connective,
    }))
}
