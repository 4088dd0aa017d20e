//! Exact numbers: parsing decimal and rational strings into `rug::Rational`, and writing
//! rationals back as decimal strings (exact, or outward-rounded enclosures).

use hopfcert_charfn::RatInterval;
use hopfcert_interval::Decimal;
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// Largest decimal exponent accepted in a written number (`1e4000` is refused, not computed).
pub const MAX_EXPONENT: i64 = 4000;
/// Largest number of digits accepted in one written number.
pub const MAX_DIGITS: usize = 10_000;

fn pow10(k: u32) -> Integer {
    Integer::from(Integer::u_pow_u(10, k))
}

fn all_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// Why a written number was refused (the text is the number as written, trimmed).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NumberError {
    #[error("empty number")]
    Empty,
    #[error("number longer than {MAX_DIGITS} characters")]
    TooLong,
    #[error("`{text}`: the numerator `{part}` is not an integer")]
    Numerator { text: String, part: String },
    #[error("`{text}`: the denominator `{part}` is not an integer")]
    Denominator { text: String, part: String },
    #[error("`{text}`: zero denominator")]
    ZeroDenominator { text: String },
    #[error(
        "`{text}` is not a number (write a decimal like \"0.15\" or \"-2.1e-3\", or a rational like \"1/4\")"
    )]
    NotANumber { text: String },
    #[error("{0} is not a finite number")]
    NotFinite(f64),
}

/// Parses a decimal (`"0.15"`, `"-2.1e-3"`, `"+3"`, `".5"`) or a rational (`"1/4"`, `"-7/3"`) into the
/// exact rational it denotes. Surrounding blanks are ignored; anything else is an error.
pub fn parse_exact(text: &str) -> Result<Rational, NumberError> {
    let s = text.trim();
    if s.is_empty() {
        return Err(NumberError::Empty);
    }
    if s.len() > MAX_DIGITS {
        return Err(NumberError::TooLong);
    }
    if let Some((num, den)) = s.split_once('/') {
        let (num, den) = (num.trim(), den.trim());
        let n = parse_integer(num).ok_or_else(|| NumberError::Numerator {
            text: s.to_owned(),
            part: num.to_owned(),
        })?;
        let d = parse_integer(den).ok_or_else(|| NumberError::Denominator {
            text: s.to_owned(),
            part: den.to_owned(),
        })?;
        if d.cmp0() == Ordering::Equal {
            return Err(NumberError::ZeroDenominator { text: s.to_owned() });
        }
        return Ok(Rational::from((n, d)));
    }
    parse_decimal(s).ok_or_else(|| NumberError::NotANumber { text: s.to_owned() })
}

fn parse_integer(s: &str) -> Option<Integer> {
    let (neg, digits) = match s.as_bytes().first()? {
        b'-' => (true, &s[1..]),
        b'+' => (false, &s[1..]),
        _ => (false, s),
    };
    if !all_digits(digits) {
        return None;
    }
    let i = Integer::from_str_radix(digits, 10).ok()?;
    Some(if neg { -i } else { i })
}

/// A decimal of a model file: the trusted path's one grammar ([`Decimal`]), with an exponent of
/// at most 6 digits and at most [`MAX_EXPONENT`] in size.
fn parse_decimal(s: &str) -> Option<Rational> {
    let d = Decimal::parse(s)?;
    if d.exponent_digits > 6 || d.exponent.abs() > MAX_EXPONENT {
        return None;
    }
    Some(d.value())
}

/// The exact rational value of a TOML float, taken as the decimal it is written as: Rust's shortest
/// round-trip representation (`format!("{x}")`). Refuses NaN and infinities.
pub fn from_f64_decimal(x: f64) -> Result<Rational, NumberError> {
    if !x.is_finite() {
        return Err(NumberError::NotFinite(x));
    }
    parse_exact(&format!("{x}"))
}

/// The exact decimal expansion of `q` if it is finite (the denominator is 2^a·5^b), else `None`.
/// Positional notation, no exponent; `"-0.5"`, `"3"`, `"0.0625"`.
pub fn exact_decimal(q: &Rational) -> Option<String> {
    let mut den = q.denom().clone();
    let mut twos = 0u32;
    let mut fives = 0u32;
    while den.is_divisible_u(2) {
        den /= 2u32;
        twos += 1;
    }
    while den.is_divisible_u(5) {
        den /= 5u32;
        fives += 1;
    }
    if den != 1 {
        return None;
    }
    let k = twos.max(fives);
    let scaled = (q.numer() * pow10(k)) / q.denom();
    Some(place_point(&scaled, k as i64))
}

/// Writes the integer `m · 10^(−k)` positionally.
fn place_point(m: &Integer, k: i64) -> String {
    let neg = m.cmp0() == Ordering::Less;
    let digits = Integer::from(m.abs_ref()).to_string();
    let body = if k <= 0 {
        let mut s = digits;
        if s != "0" {
            s.extend(std::iter::repeat_n('0', (-k) as usize));
        }
        s
    } else {
        let k = k as usize;
        let padded = if digits.len() <= k {
            format!("{}{}", "0".repeat(k + 1 - digits.len()), digits)
        } else {
            digits
        };
        let (i, f) = padded.split_at(padded.len() - k);
        let f = f.trim_end_matches('0');
        if f.is_empty() {
            i.to_string()
        } else {
            format!("{i}.{f}")
        }
    };
    if neg && body != "0" {
        format!("-{body}")
    } else {
        body
    }
}

/// Decimal strings `(lo, hi)` with `lo ≤ q ≤ hi`: both equal to the exact decimal when `q` has a
/// finite one, else `q` rounded down and up to `digits` significant digits.
pub fn enclose_decimal(q: &Rational, digits: u32) -> (String, String) {
    if let Some(s) = exact_decimal(q) {
        return (s.clone(), s);
    }
    let digits = digits.max(1);
    // e = floor(log10 |q|), found exactly: 10^e ≤ |q| < 10^(e+1).
    let a = Rational::from(q.abs_ref());
    // Start from the bit lengths (off by at most one or two), then correct exactly.
    let bits = a.numer().significant_bits() as i64 - a.denom().significant_bits() as i64;
    let mut e: i64 = (bits as f64 * std::f64::consts::LOG10_2).floor() as i64;
    let ten_pow = |e: i64| -> Rational {
        if e >= 0 {
            Rational::from(pow10(e as u32))
        } else {
            Rational::from((Integer::from(1), pow10((-e) as u32)))
        }
    };
    while ten_pow(e) > a {
        e -= 1;
    }
    while ten_pow(e + 1) <= a {
        e += 1;
    }
    // Scale so that `digits` significant digits sit left of the point.
    let k = digits as i64 - 1 - e;
    let scaled = q * ten_pow(k);
    let (fl, ce) = (
        Integer::from(scaled.floor_ref()),
        Integer::from(scaled.ceil_ref()),
    );
    (place_point(&fl, k), place_point(&ce, k))
}

/// `[lo, hi]` of a rational interval as decimal strings per [`enclose_decimal`] (lo rounded down,
/// hi rounded up), so that the written interval contains the exact one.
pub fn interval_decimal(x: &RatInterval, digits: u32) -> [String; 2] {
    [
        enclose_decimal(&x.lo, digits).0,
        enclose_decimal(&x.hi, digits).1,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn parses_decimals_and_rationals() {
        assert_eq!(parse_exact("0.15").unwrap(), q(3, 20));
        assert_eq!(parse_exact("-2.1e-3").unwrap(), q(-21, 10000));
        assert_eq!(parse_exact("1/4").unwrap(), q(1, 4));
        assert_eq!(parse_exact(" -7/3 ").unwrap(), q(-7, 3));
        assert_eq!(parse_exact(".5").unwrap(), q(1, 2));
        assert_eq!(parse_exact("5.").unwrap(), q(5, 1));
        assert_eq!(parse_exact("1E2").unwrap(), q(100, 1));
        assert_eq!(parse_exact("+3").unwrap(), q(3, 1));
        for bad in [
            "",
            ".",
            "1/0",
            "abc",
            "1..2",
            "1e",
            "e5",
            "--1",
            "1/2/3",
            "0x10",
            "1e99999999",
            "nan",
        ] {
            assert!(parse_exact(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn floats_are_their_written_decimal() {
        assert_eq!(from_f64_decimal(0.15).unwrap(), q(3, 20));
        assert_eq!(from_f64_decimal(-2.1e-3).unwrap(), q(-21, 10000));
        assert_eq!(from_f64_decimal(60.0).unwrap(), q(60, 1));
        assert!(from_f64_decimal(f64::NAN).is_err());
    }

    #[test]
    fn decimals_written_back() {
        assert_eq!(exact_decimal(&q(-1, 2)).unwrap(), "-0.5");
        assert_eq!(exact_decimal(&q(1, 16)).unwrap(), "0.0625");
        assert_eq!(exact_decimal(&q(300, 1)).unwrap(), "300");
        assert_eq!(exact_decimal(&q(0, 1)).unwrap(), "0");
        assert!(exact_decimal(&q(1, 3)).is_none());
        let (lo, hi) = enclose_decimal(&q(1, 3), 20);
        assert_eq!(lo, "0.33333333333333333333");
        assert_eq!(hi, "0.33333333333333333334");
        let (lo, hi) = enclose_decimal(&q(-200, 3), 5);
        assert_eq!((lo.as_str(), hi.as_str()), ("-66.667", "-66.666"));
        let (lo, hi) = enclose_decimal(&q(1, 30000), 3);
        assert_eq!((lo.as_str(), hi.as_str()), ("0.0000333", "0.0000334"));
    }
}
