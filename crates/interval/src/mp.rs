//! `MpInterval`: real intervals with MPFR endpoints and outward (directed) rounding.
//!
//! Every endpoint is computed with `Round::Down` (lower) or `Round::Up` (upper), so each operation
//! encloses the exact result. A NaN produced by an indeterminate form (0·∞, ∞−∞) widens the
//! result to the whole line, which is still an enclosure. Precision of a result: the larger of
//! the operands' precisions.

use std::cmp::Ordering;
use std::ops::{Add, Div, Mul, Neg, Sub};

use rug::float::{Constant, Round, Special};
use rug::ops::Pow;
use rug::{Float, Integer, Rational};

use super::real::{rel_width_ok, RealScalar};
use crate::RatInterval;

/// A closed real interval `[lo, hi]` with MPFR endpoints of a common precision (bits).
/// Invariant: `lo ≤ hi`, neither is NaN (`lo = −∞` or `hi = +∞` allowed).
#[derive(Clone, Debug, PartialEq)]
pub struct MpInterval {
    lo: Float,
    hi: Float,
}

/// Precision (bits) that `--digits D` asks for: `⌈D·log2 10⌉` plus 32 guard bits.
pub fn bits_for_digits(digits: u32) -> u32 {
    let b = (digits as f64 * std::f64::consts::LOG2_10).ceil() as u32;
    b.max(53) + 32
}

fn rnd<T>(prec: u32, v: T, r: Round) -> Float
where
    Float: rug::ops::AssignRound<T, Round = Round, Ordering = Ordering>,
{
    Float::with_val_round(prec, v, r).0
}

fn fmin(a: Float, b: Float) -> Float {
    if a <= b {
        a
    } else {
        b
    }
}

fn fmax(a: Float, b: Float) -> Float {
    if a >= b {
        a
    } else {
        b
    }
}

impl MpInterval {
    /// `[lo, hi]` at the larger precision of the two; `None` if `lo > hi` or either is NaN.
    pub fn new(lo: Float, hi: Float) -> Option<Self> {
        if lo.is_nan() || hi.is_nan() || lo > hi {
            return None;
        }
        let p = lo.prec().max(hi.prec());
        let lo = rnd(p, &lo, Round::Down);
        let hi = rnd(p, &hi, Round::Up);
        Some(MpInterval { lo, hi })
    }

    /// Builds from computed endpoints; NaN endpoints widen to ±∞ (keeps the enclosure).
    fn from_raw(mut lo: Float, mut hi: Float) -> Self {
        if lo.is_nan() {
            lo = Float::with_val(lo.prec(), Special::NegInfinity);
        }
        if hi.is_nan() {
            hi = Float::with_val(hi.prec(), Special::Infinity);
        }
        if lo > hi {
            // cannot happen for correct directed rounding; keep an enclosure anyway
            std::mem::swap(&mut lo, &mut hi);
        }
        MpInterval { lo, hi }
    }

    /// The whole real line at `prec` bits.
    pub fn entire(prec: u32) -> Self {
        MpInterval {
            lo: Float::with_val(prec, Special::NegInfinity),
            hi: Float::with_val(prec, Special::Infinity),
        }
    }

    /// Contains `x` (outward rounded from the f64 interval; exact at `prec ≥ 53`).
    pub fn from_interval(x: inari::Interval, prec: u32) -> Self {
        if x.is_empty() {
            return Self::entire(prec);
        }
        MpInterval::from_raw(
            rnd(prec, x.inf(), Round::Down),
            rnd(prec, x.sup(), Round::Up),
        )
    }

    /// Contains this interval (outward rounded to doubles).
    pub fn to_interval(&self) -> inari::Interval {
        super::real::ival(
            self.lo.to_f64_round(Round::Down),
            self.hi.to_f64_round(Round::Up),
        )
    }

    /// The lower endpoint.
    pub fn lo(&self) -> &Float {
        &self.lo
    }
    /// The upper endpoint.
    pub fn hi(&self) -> &Float {
        &self.hi
    }
    /// Precision of the endpoints in bits.
    pub fn precision(&self) -> u32 {
        self.lo.prec().max(self.hi.prec())
    }
    /// The same set at another precision (outward rounded if `prec` is lower).
    pub fn with_prec(&self, prec: u32) -> Self {
        MpInterval::from_raw(
            rnd(prec, &self.lo, Round::Down),
            rnd(prec, &self.hi, Round::Up),
        )
    }
    /// `true` if both endpoints are finite.
    pub fn is_bounded(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// The midpoint as an MPFR number (a point of the set; 0 for the whole line).
    pub fn mid_float(&self) -> Float {
        let p = self.precision();
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, true) => {
                let s = Float::with_val(p + 1, &self.lo + &self.hi);
                Float::with_val(p, s / 2u32)
            }
            (true, false) => self.lo.clone(),
            (false, true) => self.hi.clone(),
            (false, false) => Float::new(p),
        }
    }

    /// An upper bound of the radius (as an MPFR number, rounded up).
    pub fn rad_float(&self) -> Float {
        let p = self.precision();
        if !self.is_bounded() {
            return Float::with_val(p, Special::Infinity);
        }
        let m = self.mid_float();
        let a = rnd(p, &m - &self.lo, Round::Up);
        let b = rnd(p, &self.hi - &m, Round::Up);
        fmax(a, b)
    }

    fn mig_float(&self) -> Float {
        let p = self.precision();
        if self.lo > 0 {
            self.lo.clone()
        } else if self.hi < 0 {
            rnd(p, -&self.hi, Round::Down)
        } else {
            Float::new(p)
        }
    }

    fn mag_float(&self) -> Float {
        let p = self.precision();
        let a = rnd(p, self.lo.abs_ref(), Round::Up);
        let b = rnd(p, self.hi.abs_ref(), Round::Up);
        fmax(a, b)
    }

    /// Decimal strings `[LO, HI]` with `sig` significant digits, LO rounded down and HI rounded up,
    /// so `LO ≤ lo` and `hi ≤ HI`; each string is an exact decimal (no exponent).
    pub fn to_decimal_pair_digits(&self, sig: u32) -> [String; 2] {
        [
            float_decimal(&self.lo, sig, Round::Down),
            float_decimal(&self.hi, sig, Round::Up),
        ]
    }

    /// `[prev(v), next(v)]` at the precision of `v`: contains the exact value whose correct
    /// rounding to nearest is `v`.
    fn ulp_hull(v: Float) -> Self {
        if v.is_nan() {
            return MpInterval::entire(v.prec());
        }
        let mut lo = v.clone();
        let mut hi = v;
        lo.next_down();
        hi.next_up();
        MpInterval::from_raw(lo, hi)
    }

    /// Contains `(sin x, cos x)`: one correctly rounded MPFR `sin_cos` at the midpoint m and the
    /// Taylor bound `sin(m+h) ∈ sin m + h cos m + [−r²/2, r²/2]` (same for cos), `|h| ≤ r`;
    /// `[-1, 1]` for wide or unbounded sets.
    fn sin_cos_pair(&self) -> (Self, Self) {
        let p = self.precision();
        let one = Float::with_val(p, 1);
        let unit = MpInterval::from_raw(-one.clone(), one);
        if !self.is_bounded() {
            return (unit.clone(), unit);
        }
        let r = self.rad_float();
        if r > 4 {
            return (unit.clone(), unit);
        }
        let m = self.mid_float();
        let mut sv = Float::with_val(p, &m);
        let mut cv = Float::new(p);
        sv.sin_cos_mut(&mut cv);
        let (s, c) = (Self::ulp_hull(sv), Self::ulp_hull(cv));
        if r == 0 {
            return (s, c);
        }
        let h = MpInterval::from_raw(-r.clone(), r.clone());
        let q = rnd(p, rnd(p, r.square_ref(), Round::Up) / 2u32, Round::Up);
        let q = MpInterval::from_raw(-q.clone(), q);
        let sin = &(&s + &(&c * &h)) + &q;
        let cos = &(&c - &(&s * &h)) + &q;
        (
            sin.intersect(&unit).unwrap_or(unit.clone()),
            cos.intersect(&unit).unwrap_or(unit),
        )
    }

    /// Contains `eˣ`: for radius `r ≤ 2^-10` one correctly rounded MPFR `exp` at the midpoint
    /// times `[1 − r, 1 + r + r²]`; otherwise both endpoints with directed rounding.
    fn exp_impl(&self) -> Self {
        let p = self.precision();
        if self.is_bounded() {
            let r = self.rad_float();
            if r <= Float::with_val(p, Float::u_exp(1, -10)) {
                let m = self.mid_float();
                let e = Self::ulp_hull(Float::with_val(p, m.exp_ref()));
                if r == 0 {
                    return e;
                }
                let lo = rnd(p, 1 - &r, Round::Down);
                let r2 = rnd(p, r.square_ref(), Round::Up);
                let hi = rnd(p, rnd(p, 1 + &r, Round::Up) + &r2, Round::Up);
                return &e * &MpInterval::from_raw(lo, hi);
            }
        }
        MpInterval::from_raw(
            rnd(p, self.lo.exp_ref(), Round::Down),
            rnd(p, self.hi.exp_ref(), Round::Up),
        )
    }
}

/// The exact decimal string of `q` rounded (in direction `r`: Down or Up) to `sig ≥ 1`
/// significant digits. Plain notation, no exponent.
pub fn rational_decimal(q: &Rational, sig: u32, r: Round) -> String {
    if *q == 0 {
        return "0".to_string();
    }
    let sig = sig.max(1) as i64;
    // e = floor(log10 |q|): estimate, then correct exactly.
    let aq = Rational::from(q.abs_ref());
    let est = Float::with_val(64, &aq).log10().to_f64().floor() as i64;
    let mut e = est;
    let pow10 = |k: i64| -> Rational {
        if k >= 0 {
            Rational::from(Integer::from(10).pow(k as u32))
        } else {
            Rational::from((Integer::from(1), Integer::from(10).pow((-k) as u32)))
        }
    };
    while pow10(e) > aq {
        e -= 1;
    }
    while pow10(e + 1) <= aq {
        e += 1;
    }
    // k digits after the decimal point
    let k = sig - 1 - e;
    let scaled: Rational = q * pow10(k);
    let n = match r {
        Round::Up => scaled.ceil().numer().clone(),
        Round::Down => scaled.floor().numer().clone(),
        _ => scaled.round().numer().clone(),
    };
    format_scaled(&n, k)
}

/// `n · 10^(−k)` as a plain decimal string with trailing zeros after the point removed.
fn format_scaled(n: &Integer, k: i64) -> String {
    let neg = *n < 0;
    let digits = Integer::from(n.abs_ref()).to_string();
    let mut s = if k <= 0 {
        let mut d = digits;
        if d != "0" {
            d.extend(std::iter::repeat_n('0', (-k) as usize));
        }
        d
    } else {
        let k = k as usize;
        let d = if digits.len() <= k {
            let mut z = "0".repeat(k + 1 - digits.len());
            z.push_str(&digits);
            z
        } else {
            digits
        };
        let (int, frac) = d.split_at(d.len() - k);
        let frac = frac.trim_end_matches('0');
        if frac.is_empty() {
            int.to_string()
        } else {
            format!("{int}.{frac}")
        }
    };
    if neg && s != "0" {
        s.insert(0, '-');
    }
    s
}

/// The exact decimal of the finite MPFR number `x` rounded in direction `r` to `sig` significant
/// digits; `"inf"`/`"-inf"` for infinities.
pub fn float_decimal(x: &Float, sig: u32, r: Round) -> String {
    if x.is_infinite() {
        return if x.is_sign_positive() {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    match x.to_rational() {
        Some(q) => rational_decimal(&q, sig, r),
        None => "nan".into(),
    }
}

/// A written decimal `[+|-]I[.F][(e|E)[+|-]X]` (I, F, X ASCII digits, I and F not both empty,
/// no blanks), read exactly: its value is `mantissa · 10^scale`. The one decimal grammar of the
/// trusted path: certificates ([`parse_decimal`]) and model files (`hopfcert_model::number`)
/// read numbers through it, each with its own size limits.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decimal {
    /// The digits `IF` with the sign.
    pub mantissa: Integer,
    /// The written exponent `X` (0 when absent).
    pub exponent: i64,
    /// How many digits `X` was written with (0 when absent).
    pub exponent_digits: usize,
    /// `exponent − len(F)`.
    pub scale: i64,
}

impl Decimal {
    /// Reads `s` by the grammar above; `None` if it does not match (or the exponent does not
    /// fit an `i64`).
    pub fn parse(s: &str) -> Option<Decimal> {
        let (neg, rest) = match s.as_bytes().first()? {
            b'-' => (true, &s[1..]),
            b'+' => (false, &s[1..]),
            _ => (false, s),
        };
        let (mant, exponent, exponent_digits) = match rest.find(['e', 'E']) {
            Some(i) => {
                let e = &rest[i + 1..];
                let digits = e.strip_prefix(['-', '+']).unwrap_or(e);
                if !all_digits(digits) {
                    return None;
                }
                (&rest[..i], e.parse::<i64>().ok()?, digits.len())
            }
            None => (rest, 0, 0),
        };
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        if int.is_empty() && frac.is_empty() {
            return None;
        }
        if !(int.is_empty() || all_digits(int)) || !(frac.is_empty() || all_digits(frac)) {
            return None;
        }
        let scale = exponent.checked_sub(i64::try_from(frac.len()).ok()?)?;
        let digits = format!("{int}{frac}");
        let n = Integer::from_str_radix(&digits, 10).ok()?;
        Some(Decimal {
            mantissa: if neg { -n } else { n },
            exponent,
            exponent_digits,
            scale,
        })
    }

    /// The exact value `mantissa · 10^scale` (the caller bounds `scale`).
    pub fn value(&self) -> Rational {
        let p = Integer::from(10).pow(u32::try_from(self.scale.unsigned_abs()).unwrap_or(u32::MAX));
        if self.scale >= 0 {
            Rational::from(&self.mantissa * p)
        } else {
            Rational::from((self.mantissa.clone(), p))
        }
    }
}

fn all_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// Largest `|scale|` of a [`Decimal`] that [`parse_decimal`] evaluates.
pub const MAX_DECIMAL_SCALE: u64 = 100_000;

/// Parses a decimal string (`-12.5`, `3`, `.5`, `1.5e-3`; surrounding blanks ignored; `"inf"`,
/// `"nan"` rejected) into the exact rational it denotes; `None` if it is not a finite
/// [`Decimal`] or its scale exceeds [`MAX_DECIMAL_SCALE`].
pub fn parse_decimal(s: &str) -> Option<Rational> {
    let d = Decimal::parse(s.trim())?;
    if d.scale.unsigned_abs() > MAX_DECIMAL_SCALE {
        return None;
    }
    Some(d.value())
}

/// Parses a contract interval `["LO", "HI"]` into the exact rational interval it denotes;
/// `None` if either string is not a finite decimal or `LO > HI`.
pub fn parse_decimal_pair(lo: &str, hi: &str) -> Option<RatInterval> {
    let (l, h) = (parse_decimal(lo)?, parse_decimal(hi)?);
    if l > h {
        return None;
    }
    Some(RatInterval { lo: l, hi: h })
}

impl Add for MpInterval {
    type Output = MpInterval;
    /// Contains `x + y` for all x in `self`, y in `rhs`.
    fn add(self, rhs: MpInterval) -> MpInterval {
        &self + &rhs
    }
}
impl<'a> Add<&'a MpInterval> for &'a MpInterval {
    type Output = MpInterval;
    fn add(self, rhs: &MpInterval) -> MpInterval {
        let p = self.precision().max(rhs.precision());
        MpInterval::from_raw(
            rnd(p, &self.lo + &rhs.lo, Round::Down),
            rnd(p, &self.hi + &rhs.hi, Round::Up),
        )
    }
}
impl Sub for MpInterval {
    type Output = MpInterval;
    /// Contains `x − y`.
    fn sub(self, rhs: MpInterval) -> MpInterval {
        &self - &rhs
    }
}
impl<'a> Sub<&'a MpInterval> for &'a MpInterval {
    type Output = MpInterval;
    fn sub(self, rhs: &MpInterval) -> MpInterval {
        let p = self.precision().max(rhs.precision());
        MpInterval::from_raw(
            rnd(p, &self.lo - &rhs.hi, Round::Down),
            rnd(p, &self.hi - &rhs.lo, Round::Up),
        )
    }
}
impl Neg for MpInterval {
    type Output = MpInterval;
    /// Exactly `−x`.
    fn neg(self) -> MpInterval {
        MpInterval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}
impl Mul for MpInterval {
    type Output = MpInterval;
    /// Contains `x · y`.
    fn mul(self, rhs: MpInterval) -> MpInterval {
        &self * &rhs
    }
}
impl<'a> Mul<&'a MpInterval> for &'a MpInterval {
    type Output = MpInterval;
    fn mul(self, rhs: &MpInterval) -> MpInterval {
        let p = self.precision().max(rhs.precision());
        let (a, b, c, d) = (&self.lo, &self.hi, &rhs.lo, &rhs.hi);
        // sign classes: P (lo ≥ 0), N (hi ≤ 0), M (straddles 0); the 9-case table needs two
        // products except for M·M. NaN from 0·∞ widens to ±∞ in `from_raw`.
        let class = |lo: &Float, hi: &Float| -> u8 {
            if *lo >= 0 {
                0
            } else if *hi <= 0 {
                1
            } else {
                2
            }
        };
        let prod = |x: &Float, y: &Float, r: Round| rnd(p, x * y, r);
        let (lo_pair, hi_pair) = match (class(a, b), class(c, d)) {
            (0, 0) => ((a, c), (b, d)),
            (0, 1) => ((b, c), (a, d)),
            (0, _) => ((b, c), (b, d)),
            (1, 0) => ((a, d), (b, c)),
            (1, 1) => ((b, d), (a, c)),
            (1, _) => ((a, d), (a, c)),
            (_, 0) => ((a, d), (b, d)),
            (_, 1) => ((b, c), (a, c)),
            _ => {
                let lo = fmin(prod(a, d, Round::Down), prod(b, c, Round::Down));
                let hi = fmax(prod(a, c, Round::Up), prod(b, d, Round::Up));
                if lo.is_nan() || hi.is_nan() {
                    return MpInterval::entire(p);
                }
                return MpInterval::from_raw(lo, hi);
            }
        };
        MpInterval::from_raw(
            prod(lo_pair.0, lo_pair.1, Round::Down),
            prod(hi_pair.0, hi_pair.1, Round::Up),
        )
    }
}
impl Div for MpInterval {
    type Output = MpInterval;
    /// Contains `x / y`; the whole line when `y` contains 0.
    fn div(self, rhs: MpInterval) -> MpInterval {
        &self / &rhs
    }
}
impl<'a> Div<&'a MpInterval> for &'a MpInterval {
    type Output = MpInterval;
    fn div(self, rhs: &MpInterval) -> MpInterval {
        let p = self.precision().max(rhs.precision());
        if rhs.contains_zero() {
            return MpInterval::entire(p);
        }
        let (a, b, c, d) = (&self.lo, &self.hi, &rhs.lo, &rhs.hi);
        // 0 ∉ [c, d]: two quotients. For y > 0: lo = a/d (a ≥ 0) or a/c, hi = b/c (b ≥ 0) or
        // b/d; for y < 0: lo = b/d (b ≥ 0) or b/c, hi = a/c (a ≥ 0) or a/d.
        let (lo_pair, hi_pair) = if *c > 0 {
            (
                if *a >= 0 { (a, d) } else { (a, c) },
                if *b >= 0 { (b, c) } else { (b, d) },
            )
        } else {
            (
                if *b >= 0 { (b, d) } else { (b, c) },
                if *a >= 0 { (a, c) } else { (a, d) },
            )
        };
        MpInterval::from_raw(
            rnd(p, lo_pair.0 / lo_pair.1, Round::Down),
            rnd(p, hi_pair.0 / hi_pair.1, Round::Up),
        )
    }
}

impl RealScalar for MpInterval {
    const RIGOROUS: bool = true;

    fn from_rat(q: &RatInterval, prec: u32) -> Self {
        MpInterval::from_raw(rnd(prec, &q.lo, Round::Down), rnd(prec, &q.hi, Round::Up))
    }
    fn from_rational(q: &Rational, prec: u32) -> Self {
        MpInterval::from_raw(rnd(prec, q, Round::Down), rnd(prec, q, Round::Up))
    }
    fn from_f64(x: f64, prec: u32) -> Self {
        MpInterval::from_raw(rnd(prec, x, Round::Down), rnd(prec, x, Round::Up))
    }
    fn from_i64(n: i64, prec: u32) -> Self {
        MpInterval::from_raw(rnd(prec, n, Round::Down), rnd(prec, n, Round::Up))
    }
    fn from_f64_bounds(lo: f64, hi: f64, prec: u32) -> Self {
        let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        MpInterval::from_raw(rnd(prec, lo, Round::Down), rnd(prec, hi, Round::Up))
    }
    fn pi(prec: u32) -> Self {
        MpInterval::from_raw(
            rnd(prec, Constant::Pi, Round::Down),
            rnd(prec, Constant::Pi, Round::Up),
        )
    }
    fn symmetric(r: f64, prec: u32) -> Self {
        let r = r.abs();
        MpInterval::from_raw(rnd(prec, -r, Round::Down), rnd(prec, r, Round::Up))
    }
    fn prec(&self) -> u32 {
        self.precision()
    }
    fn entire(prec: u32) -> Self {
        MpInterval::entire(prec)
    }
    fn mul_ref(&self, y: &Self) -> Self {
        self * y
    }
    fn add_ref(&self, y: &Self) -> Self {
        self + y
    }
    fn sub_ref(&self, y: &Self) -> Self {
        self - y
    }
    fn inf_f64(&self) -> f64 {
        self.lo.to_f64_round(Round::Down)
    }
    fn sup_f64(&self) -> f64 {
        self.hi.to_f64_round(Round::Up)
    }
    fn mid(&self) -> Self {
        let m = self.mid_float();
        MpInterval {
            lo: m.clone(),
            hi: m,
        }
    }
    fn mid_f64(&self) -> f64 {
        self.mid_float().to_f64()
    }
    fn rad_f64(&self) -> f64 {
        self.rad_float().to_f64_round(Round::Up)
    }
    fn mag_f64(&self) -> f64 {
        self.mag_float().to_f64_round(Round::Up)
    }
    fn mig_f64(&self) -> f64 {
        self.mig_float().to_f64_round(Round::Down)
    }
    fn hull(&self, other: &Self) -> Self {
        let p = self.precision().max(other.precision());
        MpInterval::from_raw(
            rnd(p, fmin(self.lo.clone(), other.lo.clone()), Round::Down),
            rnd(p, fmax(self.hi.clone(), other.hi.clone()), Round::Up),
        )
    }
    fn intersect(&self, other: &Self) -> Option<Self> {
        let lo = fmax(self.lo.clone(), other.lo.clone());
        let hi = fmin(self.hi.clone(), other.hi.clone());
        if lo > hi {
            None
        } else {
            Some(MpInterval { lo, hi })
        }
    }
    fn subset(&self, other: &Self) -> bool {
        other.lo <= self.lo && self.hi <= other.hi
    }
    fn interior(&self, other: &Self) -> bool {
        let lo_ok = other.lo < self.lo || (other.lo.is_infinite() && self.lo.is_infinite());
        let hi_ok = self.hi < other.hi || (other.hi.is_infinite() && self.hi.is_infinite());
        lo_ok && hi_ok
    }
    fn contains_zero(&self) -> bool {
        self.lo <= 0 && self.hi >= 0
    }
    fn sign(&self) -> Option<i8> {
        if self.lo > 0 {
            Some(1)
        } else if self.hi < 0 {
            Some(-1)
        } else {
            None
        }
    }
    fn is_point(&self) -> bool {
        self.lo == self.hi
    }
    fn sqr(&self) -> Self {
        let p = self.precision();
        let lo = self.mig_float();
        let hi = self.mag_float();
        MpInterval::from_raw(
            rnd(p, lo.square_ref(), Round::Down),
            rnd(p, hi.square_ref(), Round::Up),
        )
    }
    fn abs(&self) -> Self {
        MpInterval::from_raw(self.mig_float(), self.mag_float())
    }
    fn sqrt(&self) -> Self {
        let p = self.precision();
        if self.hi < 0 {
            return MpInterval::from_raw(Float::new(p), Float::new(p));
        }
        let lo = if self.lo < 0 {
            Float::new(p)
        } else {
            rnd(p, self.lo.sqrt_ref(), Round::Down)
        };
        MpInterval::from_raw(lo, rnd(p, self.hi.sqrt_ref(), Round::Up))
    }
    fn exp(&self) -> Self {
        self.exp_impl()
    }
    fn ln(&self) -> Self {
        let p = self.precision();
        if self.hi <= 0 {
            return MpInterval::entire(p);
        }
        let lo = if self.lo <= 0 {
            Float::with_val(p, Special::NegInfinity)
        } else {
            rnd(p, self.lo.ln_ref(), Round::Down)
        };
        MpInterval::from_raw(lo, rnd(p, self.hi.ln_ref(), Round::Up))
    }
    fn sin(&self) -> Self {
        self.sin_cos_pair().0
    }
    fn cos(&self) -> Self {
        self.sin_cos_pair().1
    }
    fn sin_cos(&self) -> (Self, Self) {
        self.sin_cos_pair()
    }
    fn sinh(&self) -> Self {
        let p = self.precision();
        MpInterval::from_raw(
            rnd(p, self.lo.sinh_ref(), Round::Down),
            rnd(p, self.hi.sinh_ref(), Round::Up),
        )
    }
    fn cosh(&self) -> Self {
        let p = self.precision();
        let m = self.mig_float();
        let g = self.mag_float();
        MpInterval::from_raw(
            rnd(p, m.cosh_ref(), Round::Down),
            rnd(p, g.cosh_ref(), Round::Up),
        )
    }
    fn powi(&self, n: u32) -> Self {
        let p = self.precision();
        if n == 0 {
            return MpInterval::one(p);
        }
        if n % 2 == 0 {
            let lo = self.mig_float();
            let hi = self.mag_float();
            MpInterval::from_raw(
                rnd(p, (&lo).pow(n), Round::Down),
                rnd(p, (&hi).pow(n), Round::Up),
            )
        } else {
            MpInterval::from_raw(
                rnd(p, (&self.lo).pow(n), Round::Down),
                rnd(p, (&self.hi).pow(n), Round::Up),
            )
        }
    }
    /// Exact decimals rounded outward with `⌈prec·log10 2⌉ + 2` significant digits.
    fn to_decimal_pair(&self) -> [String; 2] {
        let sig = (self.precision() as f64 * std::f64::consts::LOG10_2).ceil() as u32 + 2;
        self.to_decimal_pair_digits(sig)
    }
    fn to_decimal_pair_sig(&self, sig: u32) -> [String; 2] {
        self.to_decimal_pair_digits(sig)
    }
    fn certified_to_digits(&self, digits: u32) -> bool {
        match (self.lo.to_rational(), self.hi.to_rational()) {
            (Some(l), Some(h)) => rel_width_ok(&l, &h, digits),
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_decimal_grammar() {
        let d = Decimal::parse("-1.25e+3").unwrap();
        assert_eq!((d.exponent, d.exponent_digits, d.scale), (3, 1, 1));
        assert_eq!(d.value(), Rational::from(-1250));
        assert_eq!(Decimal::parse("5.").unwrap().value(), Rational::from(5));
        for bad in [
            "", "+", ".", "1e", "e5", "1e+", "--1", "1.2.3", " 1", "0x1", "1e5.0",
        ] {
            assert!(Decimal::parse(bad).is_none(), "{bad:?}");
        }
        // the scale is exponent − fraction digits, computed without overflow
        assert!(Decimal::parse(".5e-9223372036854775808").is_none());
        assert!(parse_decimal("1e100001").is_none());
        assert_eq!(parse_decimal(" 1e100000 ").map(|q| q > 0), Some(true));
    }

    #[test]
    fn format_scaled_cases() {
        assert_eq!(format_scaled(&Integer::from(12345), 2), "123.45");
        assert_eq!(format_scaled(&Integer::from(-5), 3), "-0.005");
        assert_eq!(format_scaled(&Integer::from(120), 1), "12");
        assert_eq!(format_scaled(&Integer::from(7), -3), "7000");
        assert_eq!(format_scaled(&Integer::from(0), 4), "0");
    }

    #[test]
    fn rational_decimal_directed() {
        let q = Rational::from((2, 3));
        assert_eq!(rational_decimal(&q, 5, Round::Down), "0.66666");
        assert_eq!(rational_decimal(&q, 5, Round::Up), "0.66667");
        let m = Rational::from((-2, 3));
        assert_eq!(rational_decimal(&m, 5, Round::Down), "-0.66667");
        assert_eq!(rational_decimal(&m, 5, Round::Up), "-0.66666");
        // exact powers of ten sit on the boundary of the exponent estimate
        assert_eq!(
            rational_decimal(&Rational::from(1000), 3, Round::Down),
            "1000"
        );
        assert_eq!(
            rational_decimal(&Rational::from((1, 1000)), 3, Round::Up),
            "0.001"
        );
        assert_eq!(rational_decimal(&Rational::from(999), 2, Round::Up), "1000");
    }

    #[test]
    fn mid_and_rad_enclose() {
        let x = MpInterval::from_f64_bounds(1.0, 1.0 + 1e-15, 64);
        let m = x.mid_float();
        assert!(&m >= x.lo() && &m <= x.hi());
        let r = x.rad_float();
        assert!(Float::with_val(200, &m - &r) <= *x.lo());
        assert!(Float::with_val(200, &m + &r) >= *x.hi());
        assert_eq!(MpInterval::entire(64).mid_float(), 0);
    }

    #[test]
    fn nan_widens_to_entire() {
        let e = MpInterval::entire(64);
        let z = MpInterval::zero(64);
        let p = &e * &z; // 0·∞ forms
        assert!(p.contains_zero());
        assert!(!(&e / &z).is_bounded());
    }
}
