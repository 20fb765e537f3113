//! MATLAB Fuzzy Logic Toolbox `.fis` text files (format version 2.0), Mamdani type only.
//!
//! ```text
//! [System]
//! Name='tipper'
//! Type='mamdani'
//! Version=2.0
//! NumInputs=2
//! NumOutputs=1
//! NumRules=3
//! AndMethod='min'
//! OrMethod='max'
//! ImpMethod='min'
//! AggMethod='max'
//! DefuzzMethod='centroid'
//!
//! [Input1]
//! Name='service'
//! Range=[0 10]
//! NumMFs=3
//! MF1='poor':'gaussmf',[1.5 0]
//! ...
//!
//! [Output1]
//! ...
//!
//! [Rules]
//! 1 1, 1 (1) : 2
//! ```
//!
//! A rule line lists one membership-function index per input, a comma, one per output, the
//! weight in parentheses and the connective after the colon (1 = AND, 2 = OR). Index 0 is
//! "don't care", a negative index is NOT. The reader takes what MATLAB's `readfis` takes: the
//! punctuation of a rule line only separates numbers, numbers may be written `1.000`, `.5`,
//! `1e-3` or `1d-3`, `%` starts a comment, `Version=` and other unknown keys are skipped, and
//! parameter vectors may carry MATLAB's trailing zero padding. Membership functions: `trimf`,
//! `trapmf`, `gaussmf`, `gauss2mf`, `gbellmf`, `sigmf`, `dsigmf`, `psigmf`, `smf`, `zmf`,
//! `pimf`. Numbers are written with Rust's shortest round-trip
//! formatting, so export followed by import reproduces the system bit for bit. The defuzzification
//! resolution is not part of the format: import uses [`DEFAULT_RESOLUTION`](crate::DEFAULT_RESOLUTION).

mod fields;
mod read;

pub use read::from_fis;

use crate::spec::MamdaniSpec;
use std::fmt::Write;

/// Writes `spec` as `.fis` text.
pub fn to_fis(spec: &MamdaniSpec) -> String {
    let mut s = String::new();
    // Writing into a String cannot fail.
    let _ = write_fis(spec, &mut s);
    s
}

fn write_fis(spec: &MamdaniSpec, s: &mut String) -> std::fmt::Result {
    writeln!(s, "[System]")?;
    writeln!(s, "Name='{}'", spec.name)?;
    writeln!(s, "Type='mamdani'")?;
    writeln!(s, "Version=2.0")?;
    writeln!(s, "NumInputs={}", spec.inputs.len())?;
    writeln!(s, "NumOutputs={}", spec.outputs.len())?;
    writeln!(s, "NumRules={}", spec.rules.len())?;
    writeln!(s, "AndMethod='{}'", spec.and_method.fis_name())?;
    writeln!(s, "OrMethod='{}'", spec.or_method.fis_name())?;
    writeln!(s, "ImpMethod='{}'", spec.imp_method.fis_name())?;
    writeln!(s, "AggMethod='{}'", spec.agg_method.fis_name())?;
    writeln!(s, "DefuzzMethod='{}'", spec.defuzz.fis_name())?;
    for (role, vars) in [("Input", &spec.inputs), ("Output", &spec.outputs)] {
        for (i, v) in vars.iter().enumerate() {
            writeln!(s, "\n[{role}{}]", i + 1)?;
            writeln!(s, "Name='{}'", v.name)?;
            writeln!(s, "Range=[{} {}]", v.range[0], v.range[1])?;
            writeln!(s, "NumMFs={}", v.terms.len())?;
            for (k, t) in v.terms.iter().enumerate() {
                let (p, n) = t.mf.params();
                let p: Vec<String> = p[..n].iter().map(|x| x.to_string()).collect();
                let kind = t.mf.matlab_name();
                writeln!(s, "MF{}='{}':'{kind}',[{}]", k + 1, t.name, p.join(" "))?;
            }
        }
    }
    writeln!(s, "\n[Rules]")?;
    for r in &spec.rules {
        let join = |v: &[i32]| {
            v.iter()
                .map(|k| k.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        };
        let (a, c) = (join(&r.antecedents), join(&r.consequents));
        writeln!(s, "{a}, {c} ({}) : {}", r.weight, r.connective.fis_code())?;
    }
    Ok(())
}
