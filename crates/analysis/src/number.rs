//! Numbers as result files write them: computed values rounded to [`SIGNIFICANT_DIGITS`] and
//! written in their shortest form, so that `9 × 0.001` reads `0.009` and every machine writes
//! the same bytes.

/// Significant digits of a computed number written to a result file: twelve, well beyond any
/// model's accuracy, and few enough that 9 × 0.001 prints as `0.009`, not
/// `0.009000000000000001`.
pub const SIGNIFICANT_DIGITS: usize = 12;

/// `x` rounded to [`SIGNIFICANT_DIGITS`], for writing (`0.0249174`, not `0.024917400000000017`).
/// Non-finite values and zero pass unchanged.
pub fn rounded(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{x:.prec$e}", prec = SIGNIFICANT_DIGITS - 1)
        .parse()
        .unwrap_or(x)
}

/// `x` [`rounded`] and written shortest: plain decimals from 1e-5 to 1e15, exponent form
/// outside (`5.13216814769e-15`, not `0.00000000000000513216814769`), `0` for −0.
pub fn number(x: f64) -> String {
    let r = rounded(x);
    if r == 0.0 {
        return "0".into();
    }
    if r.is_finite() && !(1e-5..1e15).contains(&r.abs()) {
        format!("{r:e}")
    } else {
        r.to_string()
    }
}

/// Longest number an error message writes out in plain digits; a longer one (`1e308` is 309
/// digits, `1e-300` 302) is written in exponent form.
const LONGEST_PLAIN: usize = 24;

/// A value as an error message shows it: as given (`0.0001`, `18446744073709551615`, `abc`),
/// except a number too long to read in plain digits, which is written in exponent form with
/// all its digits (`1e308`, not 309 digits).
pub fn in_message(value: impl std::fmt::Display) -> String {
    let text = value.to_string();
    match text.parse::<f64>() {
        Ok(x) if text.len() > LONGEST_PLAIN && x.is_finite() => format!("{x:e}"),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computed_numbers_print_short_and_round_trip_their_digits() {
        assert_eq!(rounded(9.0 * 0.001).to_string(), "0.009");
        assert_eq!(rounded(4983.48 / 200_000.0).to_string(), "0.0249174");
        assert_eq!(rounded(-1.0 / 3.0).to_string(), "-0.333333333333");
        assert_eq!(rounded(1e-300), 1e-300);
        assert!(rounded(f64::NAN).is_nan());
        let x = 123_456.789_012_345_6;
        assert!((rounded(x) - x).abs() <= x * 5e-12);
        assert_eq!(number(5.132168147694e-15), "5.13216814769e-15");
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(0.009000000000000001), "0.009");
        assert_eq!(number(2.5e20), "2.5e20");
    }

    #[test]
    fn messages_write_huge_and_tiny_numbers_in_exponent_form_and_the_rest_as_given() {
        assert_eq!(in_message(1e308), "1e308");
        assert_eq!(in_message(-1e-300), "-1e-300");
        assert_eq!(
            in_message(1.2345678901234567e-200),
            "1.2345678901234567e-200"
        );
        assert_eq!(in_message(0.0001), "0.0001");
        assert_eq!(in_message(u64::MAX), "18446744073709551615");
        assert_eq!(in_message("3bar"), "3bar");
        assert_eq!(in_message(f64::NAN), "NaN");
    }
}
