//! Property tests over measured-profile CSV text: generated, mutated and arbitrary files (unit
//! headers, every separator, a byte-order mark, NaN, 1e308, duplicate or decreasing distances)
//! never panic, and a profile that reads, driven within its length, samples finite heights,
//! slopes and curvatures. Inputs that once broke this live in `tests/corpus/` (`*.csv`) and
//! replay here.
//!
//! `PROPTEST_CASES=1000000 cargo test --release -p kangaroo-road --test fuzz_profile` for a long
//! run.

use kangaroo_road::{Extend, MeasuredProfile, Road};
use proptest::prelude::*;
use proptest::sample::Index;

/// Numbers that have broken parsers before.
const EXTREMES: &[&str] = &[
    "1e308",
    "-1e308",
    "1e309",
    "1e-300",
    "5e-324",
    "-0",
    "0",
    "NaN",
    "inf",
    "-inf",
    "1e-12",
    "1e150",
    "18446744073709551615",
    "+1",
    ".5",
    "1.",
    "0x10",
];

const HEADERS: &[&str] = &[
    "",
    "x_m,z_m",
    "x_m,z_mm",
    "distance [m],elevation [m]",
    "s_km;h_um",
    "x_mm\tz_cm",
    "t_s,x_m,z_m,vz_mps,az_mps2",
    "\"x_m\",\"z_m\"",
    "z_m,x_m",
    "x_m,z",
    "x_ft,z_m",
    "x_m,x_m,z_m",
];

/// Spacings and heights of generated profiles: ordinary, tiny, subnormal and huge.
const SCALES: &[f64] = &[1.0, 0.05, 1e-6, 1e-12, 1e-300, 5e-324, 1e150, 1e300, 1e308];

/// A profile file as a spreadsheet or `kangaroo road` would write it, of ordinary or extreme
/// spacing and height, with any header and separator.
fn profile() -> impl Strategy<Value = String> {
    (
        0..HEADERS.len(),
        prop::sample::select(vec![",", ";", "\t", " ", ", "]),
        any::<bool>(),
        0..SCALES.len(),
        0..SCALES.len(),
        prop::collection::vec((0.0..2.0f64, -1.0..1.0f64), 0..24),
    )
        .prop_map(|(h, sep, bom, dx, dz, steps)| {
            let header = HEADERS[h];
            let names: Vec<&str> = header.split([',', ';', '\t']).collect();
            let columns = if header.is_empty() { 2 } else { names.len() };
            // The distance goes where the header names it; every other column holds the height.
            let distance = names
                .iter()
                .position(|c| c.trim_matches('"').starts_with(['x', 'd', 's']))
                .unwrap_or(0);
            let mut text = String::new();
            if bom {
                text.push('\u{feff}');
            }
            if !header.is_empty() {
                text.push_str(header);
                text.push('\n');
            }
            let mut x = 0.0;
            for (step, z) in steps {
                x += step * SCALES[dx];
                let z = z * SCALES[dz];
                let row: Vec<String> = (0..columns)
                    .map(|c| format!("{:?}", if c == distance { x } else { z }))
                    .collect();
                text.push_str(&row.join(sep));
                text.push('\n');
            }
            text
        })
}

/// One edit of a profile text.
#[derive(Debug, Clone)]
enum Mutation {
    /// Replaces the k-th number by an extreme.
    Number(Index, usize),
    DeleteLine(Index),
    DuplicateLine(Index),
    SwapLines(Index, Index),
    Truncate(Index),
    /// Inserts a line of arbitrary text.
    Insert(Index, String),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => (any::<Index>(), 0..EXTREMES.len()).prop_map(|(i, k)| Mutation::Number(i, k)),
        1 => any::<Index>().prop_map(Mutation::DeleteLine),
        1 => any::<Index>().prop_map(Mutation::DuplicateLine),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        1 => any::<Index>().prop_map(Mutation::Truncate),
        1 => (any::<Index>(), "[ -~\t]{0,24}").prop_map(|(i, s)| Mutation::Insert(i, s)),
    ]
}

/// Byte ranges of the numbers in `text`: runs of digits, signs, dots and exponents.
fn numbers(text: &str) -> Vec<std::ops::Range<usize>> {
    let b = text.as_bytes();
    let part = |c: u8| c.is_ascii_digit() || matches!(c, b'.' | b'-' | b'+' | b'e' | b'E');
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let mut s = i;
            while s > 0 && matches!(b[s - 1], b'-' | b'+' | b'.') {
                s -= 1;
            }
            let mut e = i;
            while e < b.len() && part(b[e]) {
                e += 1;
            }
            out.push(s..e);
            i = e;
        } else {
            i += 1;
        }
    }
    out
}

fn apply(text: String, m: &Mutation) -> String {
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    let n = lines.len();
    match m {
        Mutation::Number(i, k) => match numbers(&text) {
            v if v.is_empty() => text,
            v => {
                let r = v[i.index(v.len())].clone();
                format!("{}{}{}", &text[..r.start], EXTREMES[*k], &text[r.end..])
            }
        },
        Mutation::DeleteLine(i) if n > 0 => {
            lines.remove(i.index(n));
            lines.concat()
        }
        Mutation::DuplicateLine(i) if n > 0 => {
            let k = i.index(n);
            let l = lines[k];
            lines.insert(k, l);
            lines.concat()
        }
        Mutation::SwapLines(a, b) if n > 0 => {
            lines.swap(a.index(n), b.index(n));
            lines.concat()
        }
        Mutation::Truncate(i) if !text.is_empty() => {
            let mut k = i.index(text.len());
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            text[..k].to_string()
        }
        Mutation::Insert(i, s) => {
            let k = i.index(n + 1);
            format!("{}{s}\n{}", lines[..k].concat(), lines[k..].concat())
        }
        _ => text,
    }
}

/// Reads `text`; a profile that reads is driven within its length at a few speeds (and past
/// its end with `hold` and `repeat`), and every sample must be finite.
fn exercise(text: &str) {
    let Ok(profile) = MeasuredProfile::from_csv(text, "fuzz.csv") else {
        return;
    };
    let length = profile.length();
    assert!(
        length.is_finite() && length > 0.0,
        "length {length} of\n{text}"
    );
    for speed in [0.5, 10.0, 60.0] {
        for (extend, laps) in [
            (Extend::Error, 1.0),
            (Extend::Hold, 1.5),
            (Extend::Repeat, 2.5),
        ] {
            let duration = laps * length / speed;
            if !duration.is_finite() || (extend == Extend::Error && speed * duration > length) {
                // A profile too long to drive in a number of seconds, or one so short
                // (subnormal) that the rounded duration drives past its end.
                continue;
            }
            let road = match profile.clone().drive(speed, extend, duration) {
                Ok(road) => road,
                // A profile so steep that the speed makes its rates overflow.
                Err(e) if e.to_string().contains("`speed`") => continue,
                Err(e) => panic!("{extend:?} at {speed} m/s for {duration} s: {e}, for\n{text}"),
            };
            for k in 0..=64 {
                let t = duration * (f64::from(k) / 64.0);
                let s = road.sample(t);
                assert!(
                    s.z.is_finite() && s.vz.is_finite() && s.az.is_finite(),
                    "{s:?} at t = {t:e} s, {speed} m/s, {extend:?}, for\n{text}"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn generated_profiles_never_panic(text in profile()) {
        exercise(&text);
    }

    #[test]
    fn mutated_profiles_never_panic(
        text in profile(),
        edits in prop::collection::vec(mutation(), 1..4),
    ) {
        exercise(&edits.iter().fold(text, apply));
    }

    #[test]
    fn arbitrary_text_never_panics(text in "[0-9a-z_.,;\t eE+\\-\\[\\]\"#\u{feff}\r\n]{0,200}") {
        exercise(&text);
    }
}

#[test]
fn corpus_replays() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "csv") {
            exercise(&std::fs::read_to_string(&path).unwrap());
            n += 1;
        }
    }
    assert!(n >= 1, "corpus in {} holds {n} cases", dir.display());
}
