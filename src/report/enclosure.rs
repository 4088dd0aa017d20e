//! The notation of a decimal enclosure: `["6.0109295818753", "6.0109295818754"]` is written
//! `6.01092958187[53, 54]` — the digits both endpoints share, then the two differing tails —
//! with the number of certified significant digits (here 13: every point of the interval
//! begins 6.010929581875).
//!
//! The tails are the endpoints rounded outward (low down, high up) one digit past the certified
//! ones, so the written interval always contains the recorded one. The sign of a negative
//! interval stands in front and applies to both tails (`-2.5[01, 03]` is [−2.503, −2.501]).
//! An interval containing 0, or whose endpoints differ in their leading digit, is written
//! `[LO, HI]` with 0 certified digits; equal endpoints are an exact value.

use rug::{Integer, Rational};

/// How many significant digits of an enclosure are certain.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Digits {
    /// The endpoints are equal: the value is exact.
    Exact,
    /// Every point of the interval, written in decimal at the high endpoint's exponent,
    /// begins with this many significant digits.
    Certified(u32),
}

impl std::fmt::Display for Digits {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Digits::Exact => f.write_str("exact"),
            Digits::Certified(d) => write!(f, "{d}"),
        }
    }
}

/// An enclosure as written in a report.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Notation {
    /// `6.01092958187[53, 54]`, `[-0.5, 0.25]`, `3.25` (exact), `1.2[34, 35]e-7`.
    pub text: String,
    pub digits: Digits,
}

/// The notation of the decimal interval `[lo, hi]`. The written interval contains `[lo, hi]`;
/// `Err` names the endpoint that is not a finite decimal, or says `LO > HI`.
pub fn notation(lo: &str, hi: &str) -> Result<Notation, String> {
    let parse = |s: &str| {
        hopfcert_interval::parse_decimal(s).ok_or_else(|| format!("{s:?} is not a finite decimal"))
    };
    let (a, b) = (parse(lo)?, parse(hi)?);
    if a > b {
        return Err(format!("[{lo}, {hi}] has LO > HI"));
    }
    if a == b {
        return Ok(Notation {
            text: lo.trim().to_string(),
            digits: Digits::Exact,
        });
    }
    let plain = || Notation {
        text: format!("[{}, {}]", lo.trim(), hi.trim()),
        digits: Digits::Certified(0),
    };
    if a.cmp0() != b.cmp0() || a.cmp0() == std::cmp::Ordering::Equal {
        return Ok(plain());
    }
    let negative = b.cmp0() == std::cmp::Ordering::Less;
    let (m_lo, m_hi) = if negative { (-b, -a) } else { (a, b) };
    Ok(positive(&m_lo, &m_hi)
        .map(|(text, k)| Notation {
            text: if negative { format!("-{text}") } else { text },
            digits: Digits::Certified(k),
        })
        .unwrap_or_else(plain))
}

/// The notation of `[lo, hi]` given as a recorded pair (see [`notation`]).
pub fn of_pair(iv: &[String; 2]) -> Result<Notation, String> {
    notation(&iv[0], &iv[1])
}

fn pow10(e: i64) -> Rational {
    let p = Integer::from(Integer::u_pow_u(10, e.unsigned_abs() as u32));
    if e >= 0 {
        Rational::from(p)
    } else {
        Rational::from((Integer::from(1), p))
    }
}

/// floor(log10 x) for x > 0, exactly.
fn exponent(x: &Rational) -> i64 {
    let bits = x.numer().significant_bits() as i64 - x.denom().significant_bits() as i64;
    let mut e = (bits as f64 * std::f64::consts::LOG10_2).floor() as i64;
    while pow10(e) > *x {
        e -= 1;
    }
    while pow10(e + 1) <= *x {
        e += 1;
    }
    e
}

/// The first `k` significant digits of x at exponent `e` (x·10^(k−1−e)), rounded down or up.
fn digits_at(x: &Rational, e: i64, k: u32, up: bool) -> Integer {
    let scaled = x * pow10(k as i64 - 1 - e);
    if up {
        Integer::from(scaled.ceil_ref())
    } else {
        Integer::from(scaled.floor_ref())
    }
}

/// Most certified digits looked for (endpoints are recorded with at most a few hundred).
const MAX_DIGITS: u32 = 2000;

/// `0 < lo < hi`: the text and the certified digit count, or `None` when no leading digit is
/// shared.
fn positive(lo: &Rational, hi: &Rational) -> Option<(String, u32)> {
    let e = exponent(hi);
    let mut k = 0;
    while k < MAX_DIGITS && digits_at(lo, e, k + 1, false) == digits_at(hi, e, k + 1, false) {
        k += 1;
    }
    if k == 0 {
        return None;
    }
    let width = k + 1;
    let (dl, dh) = (
        digits_at(lo, e, width, false).to_string(),
        digits_at(hi, e, width, true).to_string(),
    );
    if dl.len() != dh.len() || dl.len() != width as usize {
        return None;
    }
    let common = dl.chars().zip(dh.chars()).take_while(|(x, y)| x == y);
    let p = common.count().min(width as usize - 2);
    if p == 0 {
        return None;
    }
    Some((place(&dl, &dh, p, e), k))
}

/// Writes digits `dl`/`dh` (same length, shared prefix of length `p`) with the leading digit
/// at exponent `e`: positional when the point falls inside the prefix (`6.01[53, 54]`), inside
/// or after the tails (`1234[5.1, 5.9]`, `12[34, 35]`) or shortly before the digits
/// (`0.00123[45, 46]`); otherwise `d.ddd[tl, th]eE`.
fn place(dl: &str, dh: &str, p: usize, e: i64) -> String {
    let (prefix, tl, th) = (&dl[..p], &dl[p..], &dh[p..]);
    let int_len = e + 1;
    if (1..=p as i64).contains(&int_len) {
        let (i, f) = prefix.split_at(int_len as usize);
        return format!("{i}.{f}[{tl}, {th}]");
    }
    if int_len > p as i64 && int_len <= dl.len() as i64 {
        let at = int_len as usize - p;
        let point = |t: &str| {
            let (a, b) = t.split_at(at);
            if b.is_empty() {
                a.to_string()
            } else {
                format!("{a}.{b}")
            }
        };
        return format!("{prefix}[{}, {}]", point(tl), point(th));
    }
    if (-3..=0).contains(&int_len) {
        let zeros = "0".repeat((-int_len) as usize);
        return format!("0.{zeros}{prefix}[{tl}, {th}]");
    }
    let (i, f) = prefix.split_at(1);
    format!("{i}.{f}[{tl}, {th}]e{e}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(lo: &str, hi: &str) -> (String, String) {
        let x = notation(lo, hi).unwrap();
        (x.text, x.digits.to_string())
    }

    #[test]
    fn the_issue_example() {
        assert_eq!(
            n("6.0109295818753", "6.0109295818754"),
            ("6.01092958187[53, 54]".into(), "13".into())
        );
    }

    #[test]
    fn endpoints_of_different_lengths_round_outward() {
        // certified: 6.010929581875; tails one digit further, low down and high up
        assert_eq!(
            n("6.010929581875284", "6.0109295818754065"),
            ("6.01092958187[52, 55]".into(), "13".into())
        );
    }

    #[test]
    fn equal_endpoints_are_exact() {
        assert_eq!(n("3.25", "3.25"), ("3.25".into(), "exact".into()));
        assert_eq!(n("0", "0"), ("0".into(), "exact".into()));
        assert_eq!(n("-1.5", "-1.5"), ("-1.5".into(), "exact".into()));
    }

    #[test]
    fn intervals_containing_zero_are_plain() {
        assert_eq!(n("-0.5", "0.25"), ("[-0.5, 0.25]".into(), "0".into()));
        assert_eq!(n("0", "1e-3"), ("[0, 1e-3]".into(), "0".into()));
        assert_eq!(n("-2", "0"), ("[-2, 0]".into(), "0".into()));
    }

    #[test]
    fn negative_intervals_carry_the_sign_in_front() {
        assert_eq!(
            n("-2.50301", "-2.50299"),
            ("-2.5[02, 04]".into(), "3".into())
        );
        assert_eq!(
            n("-0.1234567", "-0.1234561"),
            ("-0.12345[61, 67]".into(), "6".into())
        );
    }

    #[test]
    fn different_exponents_share_no_digit() {
        assert_eq!(n("0.99", "1.01"), ("[0.99, 1.01]".into(), "0".into()));
        assert_eq!(n("9.99", "10.01"), ("[9.99, 10.01]".into(), "0".into()));
    }

    #[test]
    fn exponent_forms_and_small_and_large_numbers() {
        assert_eq!(
            n("1.2345e-7", "1.2346e-7"),
            ("1.23[45, 46]e-7".into(), "4".into())
        );
        assert_eq!(
            n("0.00123451", "0.00123459"),
            ("0.001234[51, 59]".into(), "5".into())
        );
        assert_eq!(
            n("12345.1", "12345.9"),
            ("1234[5.1, 5.9]".into(), "5".into())
        );
        assert_eq!(n("123400", "123500"), ("1.2[34, 35]e5".into(), "3".into()));
    }

    #[test]
    fn a_carry_lengthens_the_tails_instead_of_breaking_the_prefix() {
        // certified 6.099999999999; the high tail rounded up carries into 6.1
        let x = notation("6.0999999999991", "6.09999999999999").unwrap();
        assert_eq!(x.digits, Digits::Certified(13));
        assert_eq!(x.text, "6.[0999999999991, 1000000000000]");
    }

    #[test]
    fn bad_input_is_named() {
        assert!(notation("x", "1").unwrap_err().contains("\"x\""));
        assert!(notation("2", "1").unwrap_err().contains("LO > HI"));
    }

    /// The written interval contains the recorded one (checked by reading the notation back).
    #[test]
    fn the_notation_encloses_its_interval() {
        let cases = [
            ("6.010929581875284", "6.0109295818754065"),
            ("-2.50301", "-2.50299"),
            ("1.2345e-7", "1.2346e-7"),
            ("123400", "123500"),
            ("12345.1", "12345.9"),
            ("6.0999999999991", "6.09999999999999"),
            ("0.00123451", "0.00123459"),
        ];
        for (lo, hi) in cases {
            let t = notation(lo, hi).unwrap().text;
            let (back_lo, back_hi) = read_back(&t);
            let q = |s: &str| hopfcert_interval::parse_decimal(s).unwrap();
            assert!(
                q(&back_lo) <= q(lo) && q(hi) <= q(&back_hi),
                "{t} for [{lo}, {hi}]"
            );
        }
    }

    fn read_back(t: &str) -> (String, String) {
        let (sign, t) = t.strip_prefix('-').map(|r| ("-", r)).unwrap_or(("", t));
        let (prefix, rest) = t.split_once('[').unwrap();
        let (tails, exp) = rest.split_once(']').unwrap();
        let (a, b) = tails.split_once(", ").unwrap();
        let join = |tail: &str| format!("{sign}{prefix}{tail}{exp}");
        if sign == "-" {
            (join(b), join(a))
        } else {
            (join(a), join(b))
        }
    }
}
