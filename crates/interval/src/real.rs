//! The real scalar abstraction: inari `Interval` (rigorous, f64), `MpInterval` (rigorous, MPFR)
//! and plain `f64` (NON-rigorous, for search and guesses only).
//!
//! Semantics (written once here): for a rigorous type, every operation returns a set that
//! contains the exact result of the operation applied to every choice of points of its
//! operands. For `f64` the same functions return a floating-point approximation and guarantee
//! nothing; `RealScalar::RIGOROUS` tells them apart.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

use inari::Interval;
use rug::float::Round;
use rug::{Float, Rational};

use crate::RatInterval;

/// Real numbers or real intervals that the generic numerical methods run on.
pub trait RealScalar:
    'static
    + Clone
    + Debug
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `true` iff every operation encloses the exact result (false only for `f64`).
    const RIGOROUS: bool;

    /// Contains every rational of `q` (outward rounded at `prec` bits; `prec` ignored for f64 types).
    fn from_rat(q: &RatInterval, prec: u32) -> Self;
    /// Contains the exact rational `q` (outward rounded at `prec` bits).
    fn from_rational(q: &Rational, prec: u32) -> Self;
    /// Exactly the double `x` (every double is representable at `prec ≥ 53`); `x` must be finite.
    fn from_f64(x: f64, prec: u32) -> Self;
    /// Contains the integer `n`.
    fn from_i64(n: i64, prec: u32) -> Self;
    /// The hull of the doubles `lo` and `hi` (order irrelevant); finite inputs.
    fn from_f64_bounds(lo: f64, hi: f64, prec: u32) -> Self;
    /// Exactly 0.
    fn zero(prec: u32) -> Self {
        Self::from_f64(0.0, prec)
    }
    /// Exactly 1.
    fn one(prec: u32) -> Self {
        Self::from_f64(1.0, prec)
    }
    /// Contains π.
    fn pi(prec: u32) -> Self;
    /// The whole real line (for f64: NaN, "no information").
    fn entire(prec: u32) -> Self;
    /// The set `[-r, r]` (r ≥ 0, rounded up); for f64 just 0 (a search type has no width).
    fn symmetric(r: f64, prec: u32) -> Self;
    /// The working precision in bits (53 for the f64 types).
    fn prec(&self) -> u32;
    /// Contains `x·y` (by reference; avoids clones for MPFR types).
    fn mul_ref(&self, y: &Self) -> Self {
        self.clone() * y.clone()
    }
    /// Contains `x + y` (by reference).
    fn add_ref(&self, y: &Self) -> Self {
        self.clone() + y.clone()
    }
    /// Contains `x − y` (by reference).
    fn sub_ref(&self, y: &Self) -> Self {
        self.clone() - y.clone()
    }
    /// Contains `self + [−r, r]` (ε-inflation; for f64 the number itself).
    fn inflate(&self, r: f64) -> Self {
        self.clone() + Self::symmetric(r, self.prec())
    }

    /// A lower bound of the set (rounded down to a double).
    fn inf_f64(&self) -> f64;
    /// An upper bound of the set (rounded up to a double).
    fn sup_f64(&self) -> f64;
    /// A point of the set (its midpoint up to rounding), as an exact point interval.
    fn mid(&self) -> Self;
    /// A double near the midpoint (not a bound of anything).
    fn mid_f64(&self) -> f64;
    /// An upper bound of the radius (half width), rounded up.
    fn rad_f64(&self) -> f64;
    /// An upper bound of the width, rounded up.
    fn wid_f64(&self) -> f64 {
        let r = self.rad_f64();
        let w = r * 2.0;
        if w.is_finite() {
            w
        } else {
            f64::INFINITY
        }
    }
    /// An upper bound of `max |x|` over the set.
    fn mag_f64(&self) -> f64;
    /// A lower bound of `min |x|` over the set (0 when it contains 0).
    fn mig_f64(&self) -> f64;

    /// Contains both sets (their convex hull).
    fn hull(&self, other: &Self) -> Self;
    /// Contains every point common to both sets; `None` if the intersection is empty.
    fn intersect(&self, other: &Self) -> Option<Self>;
    /// `true` only if `self ⊆ other` is proven.
    fn subset(&self, other: &Self) -> bool;
    /// `true` only if `self` lies in the interior of `other` (proven).
    fn interior(&self, other: &Self) -> bool;
    /// `false` only if 0 is proven not to belong to the set.
    fn contains_zero(&self) -> bool;
    /// `Some(1)` if every point is proven > 0, `Some(-1)` if every point is proven < 0, `None` otherwise
    /// (for f64: the sign of the number, `None` for 0 — not a proof).
    fn sign(&self) -> Option<i8>;
    /// `true` if the set is a single point.
    fn is_point(&self) -> bool;

    /// Contains `x²` for every x in the set.
    fn sqr(&self) -> Self;
    /// Contains `|x|`.
    fn abs(&self) -> Self;
    /// Contains `√x` for every x ≥ 0 in the set (negative points are ignored).
    fn sqrt(&self) -> Self;
    /// Contains `eˣ`.
    fn exp(&self) -> Self;
    /// Contains `ln x` for every x > 0 in the set; the whole line if the set has no positive point.
    fn ln(&self) -> Self;
    /// Contains `sin x`.
    fn sin(&self) -> Self;
    /// Contains `cos x`.
    fn cos(&self) -> Self;
    /// Contains `(sin x, cos x)` (one evaluation where the type allows).
    fn sin_cos(&self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Contains `sinh x`.
    fn sinh(&self) -> Self;
    /// Contains `cosh x`.
    fn cosh(&self) -> Self;
    /// Contains `xⁿ`.
    fn powi(&self, n: u32) -> Self;
    /// Contains `1/x` (the whole line if the set contains 0).
    fn recip(&self) -> Self {
        Self::one(self.prec()) / self.clone()
    }

    /// Decimal strings `[LO, HI]` with `LO ≤ every point ≤ HI` read as exact rationals. For the
    /// f64 types each string also parses (as f64) back to exactly its endpoint; it is the
    /// shortest round-trip form when that lies on the safe side (see `f64_decimal_directed`).
    fn to_decimal_pair(&self) -> [String; 2];
    /// `true` only if the set is proven to determine its value to `digits` significant decimal
    /// digits: 0 is not in it and `hi − lo ≤ 10^(−digits) · min|x|`.
    fn certified_to_digits(&self, digits: u32) -> bool;
    /// The largest D ≤ 10 000 with `certified_to_digits(D)` (0 if not even one digit is certified).
    fn certified_digits(&self) -> u32 {
        if !self.certified_to_digits(0) {
            return 0;
        }
        let (w, m) = (self.wid_f64(), self.mig_f64());
        let est = if w > 0.0 && m > 0.0 {
            (m / w).log10().floor().clamp(0.0, 10_000.0) as u32
        } else {
            0
        };
        let mut d = est.saturating_sub(1);
        while d > 0 && !self.certified_to_digits(d) {
            d -= 1;
        }
        while d < 10_000 && self.certified_to_digits(d + 1) {
            d += 1;
        }
        d
    }
    /// `[LO, HI]` decimal strings with at most `sig` significant digits (at least 1), LO rounded
    /// down and HI rounded up, so `LO ≤ every point ≤ HI` as exact rationals.
    fn to_decimal_pair_sig(&self, sig: u32) -> [String; 2] {
        let _ = sig;
        self.to_decimal_pair()
    }
}

/// The largest double `≤ q`.
pub fn rat_down(q: &Rational) -> f64 {
    Float::with_val_round(53, q, Round::Down)
        .0
        .to_f64_round(Round::Down)
}

/// The smallest double `≥ q`.
pub fn rat_up(q: &Rational) -> f64 {
    Float::with_val_round(53, q, Round::Up)
        .0
        .to_f64_round(Round::Up)
}

/// Exact point intervals of the constants the checkers use (built at compile time).
pub mod consts {
    use inari::{const_interval, Interval};
    /// Exactly 0.
    pub const ZERO: Interval = const_interval!(0.0, 0.0);
    /// Exactly 1.
    pub const ONE: Interval = const_interval!(1.0, 1.0);
    /// Exactly 1/2.
    pub const HALF: Interval = const_interval!(0.5, 0.5);
}

/// Exactly the double `x` when it is finite (the one checked constructor of a point interval);
/// never panics: NaN gives the whole line, ±∞ the half line beyond ±`f64::MAX`.
pub fn point(x: f64) -> Interval {
    ival(x, x)
}

/// The interval `[lo, hi]` of doubles; the whole line if either bound is NaN; panics never.
pub(crate) fn ival(lo: f64, hi: f64) -> Interval {
    let lo = if lo.is_nan() { f64::NEG_INFINITY } else { lo };
    let hi = if hi.is_nan() { f64::INFINITY } else { hi };
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    // inari rejects [+inf,+inf] and [-inf,-inf]; widen those to a half line.
    let lo = if lo == f64::INFINITY { f64::MAX } else { lo };
    let hi = if hi == f64::NEG_INFINITY {
        f64::MIN
    } else {
        hi
    };
    Interval::try_from((lo, hi)).unwrap_or(Interval::ENTIRE)
}

/// `true` only if `hi − lo ≤ 10^(−digits) · min(|lo|, |hi|)` and `lo, hi` have the same strict sign
/// (exact rational check).
pub(crate) fn rel_width_ok(lo: &Rational, hi: &Rational, digits: u32) -> bool {
    let zero = Rational::new();
    if !((*lo > zero && *hi > zero) || (*lo < zero && *hi < zero)) {
        return false;
    }
    let mig = if *lo > zero {
        lo.clone()
    } else {
        Rational::from(-hi)
    };
    let w = Rational::from(hi - lo);
    let ten = rug::Integer::from(rug::Integer::u_pow_u(10, digits));
    w * Rational::from(ten) <= mig
}

impl RealScalar for Interval {
    const RIGOROUS: bool = true;

    fn from_rat(q: &RatInterval, _prec: u32) -> Self {
        ival(rat_down(&q.lo), rat_up(&q.hi))
    }
    fn from_rational(q: &Rational, _prec: u32) -> Self {
        ival(rat_down(q), rat_up(q))
    }
    fn from_f64(x: f64, _prec: u32) -> Self {
        ival(x, x)
    }
    fn from_i64(n: i64, _prec: u32) -> Self {
        if n.unsigned_abs() <= 1 << 53 {
            let x = n as f64; // exact
            return ival(x, x);
        }
        let q = Rational::from(n);
        ival(rat_down(&q), rat_up(&q))
    }
    fn from_f64_bounds(lo: f64, hi: f64, _prec: u32) -> Self {
        ival(lo, hi)
    }
    fn pi(_prec: u32) -> Self {
        Interval::PI
    }
    fn entire(_prec: u32) -> Self {
        Interval::ENTIRE
    }
    fn recip(&self) -> Self {
        if self.contains(0.0) {
            Interval::ENTIRE
        } else {
            Interval::recip(*self)
        }
    }
    fn symmetric(r: f64, _prec: u32) -> Self {
        let r = r.abs();
        ival(-r, r)
    }
    fn prec(&self) -> u32 {
        53
    }
    /// inari's product, without switching the rounding mode (`directed::mul`).
    #[inline]
    fn mul_ref(&self, y: &Self) -> Self {
        super::directed::mul(*self, *y)
    }
    /// inari's sum, without switching the rounding mode (`directed::add`).
    #[inline]
    fn add_ref(&self, y: &Self) -> Self {
        super::directed::add(*self, *y)
    }
    /// inari's difference, without switching the rounding mode (`directed::sub`).
    #[inline]
    fn sub_ref(&self, y: &Self) -> Self {
        super::directed::sub(*self, *y)
    }
    fn inf_f64(&self) -> f64 {
        self.inf()
    }
    fn sup_f64(&self) -> f64 {
        self.sup()
    }
    fn mid(&self) -> Self {
        let m = Interval::mid(*self);
        ival(m, m)
    }
    fn mid_f64(&self) -> f64 {
        Interval::mid(*self)
    }
    fn rad_f64(&self) -> f64 {
        super::directed::rad(*self)
    }
    fn mag_f64(&self) -> f64 {
        self.mag()
    }
    fn mig_f64(&self) -> f64 {
        self.mig()
    }
    fn hull(&self, other: &Self) -> Self {
        self.convex_hull(*other)
    }
    fn intersect(&self, other: &Self) -> Option<Self> {
        let x = self.intersection(*other);
        if x.is_empty() {
            None
        } else {
            Some(x)
        }
    }
    fn subset(&self, other: &Self) -> bool {
        Interval::subset(*self, *other)
    }
    fn interior(&self, other: &Self) -> bool {
        Interval::interior(*self, *other)
    }
    fn contains_zero(&self) -> bool {
        self.contains(0.0)
    }
    fn sign(&self) -> Option<i8> {
        if self.inf() > 0.0 {
            Some(1)
        } else if self.sup() < 0.0 {
            Some(-1)
        } else {
            None
        }
    }
    fn is_point(&self) -> bool {
        self.is_singleton()
    }
    fn sqr(&self) -> Self {
        super::directed::sqr(*self)
    }
    fn abs(&self) -> Self {
        Interval::abs(*self)
    }
    fn sqrt(&self) -> Self {
        if self.sup() < 0.0 {
            ival(0.0, 0.0)
        } else {
            Interval::sqrt(*self)
        }
    }
    fn exp(&self) -> Self {
        fast_exp(*self)
    }
    fn ln(&self) -> Self {
        if self.sup() <= 0.0 {
            Interval::ENTIRE
        } else {
            Interval::ln(*self)
        }
    }
    fn sin(&self) -> Self {
        fast_sin_cos(*self).0
    }
    fn cos(&self) -> Self {
        fast_sin_cos(*self).1
    }
    fn sin_cos(&self) -> (Self, Self) {
        fast_sin_cos(*self)
    }
    fn sinh(&self) -> Self {
        Interval::sinh(*self)
    }
    fn cosh(&self) -> Self {
        Interval::cosh(*self)
    }
    fn powi(&self, n: u32) -> Self {
        super::elementary::ipow(*self, n)
    }
    fn to_decimal_pair(&self) -> [String; 2] {
        [
            f64_decimal_directed(self.inf(), Round::Down),
            f64_decimal_directed(self.sup(), Round::Up),
        ]
    }
    fn to_decimal_pair_sig(&self, sig: u32) -> [String; 2] {
        match (
            Rational::from_f64(self.inf()),
            Rational::from_f64(self.sup()),
        ) {
            (Some(l), Some(h)) => [
                super::mp::rational_decimal(&l, sig, Round::Down),
                super::mp::rational_decimal(&h, sig, Round::Up),
            ],
            _ => self.to_decimal_pair(),
        }
    }
    fn certified_to_digits(&self, digits: u32) -> bool {
        let (lo, hi) = (self.inf(), self.sup());
        match (Rational::from_f64(lo), Rational::from_f64(hi)) {
            (Some(l), Some(h)) => rel_width_ok(&l, &h, digits),
            _ => false,
        }
    }
}

/// Up to this radius sin and cos use one point evaluation at the midpoint and a third-order
/// Taylor remainder (overestimation ≤ r³/3); wider intervals use monotone pieces
/// (`elementary::sin_cos_range`; inari's exact-range functions beyond 2^20).
const NARROW: f64 = 0.25;

thread_local! {
    static SCRATCH: std::cell::RefCell<(Float, Float)> =
        std::cell::RefCell::new((Float::new(53), Float::new(53)));
}

/// `[prev(v), next(v)]`: contains the exact value whose correct rounding (to nearest) is `v`.
fn ulp_hull(v: f64) -> Interval {
    if v.is_nan() {
        return Interval::ENTIRE;
    }
    ival(next_down(v), next_up(v))
}

/// The next double above `x` (`x` for +∞ and NaN; the least positive subnormal for ±0).
#[inline]
pub fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        x
    } else if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

/// The next double below `x` (`x` for −∞ and NaN).
#[inline]
pub fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// Contains `e^m` for the double `m` (f64 series with a proven error bound, see `elementary`;
/// beyond |m| > 700 MPFR correctly rounded to nearest, widened by one ulp).
fn point_exp(m: f64) -> Interval {
    if m == 0.0 {
        return ival(1.0, 1.0);
    }
    if let Some(e) = super::elementary::exp_point(m) {
        return e;
    }
    SCRATCH.with(|s| {
        let mut s = s.borrow_mut();
        let (a, _) = &mut *s;
        rug::Assign::assign(&mut *a, m);
        a.exp_mut();
        ulp_hull(a.to_f64())
    })
}

/// Contains `(sin m, cos m)` for the double `m` (f64 series with a proven error bound, see
/// `elementary`; beyond |m| > 2^20 one MPFR call, correctly rounded to nearest).
fn point_sin_cos(m: f64) -> (Interval, Interval) {
    if m == 0.0 {
        return (ival(0.0, 0.0), ival(1.0, 1.0));
    }
    if let Some(sc) = super::elementary::sin_cos_point(m) {
        return sc;
    }
    SCRATCH.with(|s| {
        let mut s = s.borrow_mut();
        let (a, b) = &mut *s;
        rug::Assign::assign(&mut *a, m);
        a.sin_cos_mut(b);
        (ulp_hull(a.to_f64()), ulp_hull(b.to_f64()))
    })
}

/// Contains `eˣ` for all x in `x`, of any width: `[e^{inf x}, e^{sup x}]` from the point
/// enclosures (`elementary::exp_range`; no MPFR call for |ends| ≤ 700).
fn fast_exp(x: Interval) -> Interval {
    if x.is_singleton() {
        return point_exp(x.inf());
    }
    super::elementary::exp_range(x, point_exp)
}

/// Contains `(sin x, cos x)` for all x in `x`. For radius `r ≤ 1/4`, Taylor at the midpoint with
/// Lagrange remainder: `sin(m+h) ∈ sin m + h cos m − (h²/2) sin m + [−r³/6, r³/6]`,
/// `cos(m+h) ∈ cos m − h sin m − (h²/2) cos m + [−r³/6, r³/6]`, `|h| ≤ r`.
fn fast_sin_cos(x: Interval) -> (Interval, Interval) {
    use super::directed::{add, mul, sqr, sub};
    if x.is_empty() {
        return (x, x);
    }
    let (m, r) = (Interval::mid(x), super::directed::rad(x));
    if r.is_nan() || r > NARROW {
        return super::elementary::sin_cos_range(x)
            .unwrap_or_else(|| (Interval::sin(x), Interval::cos(x)));
    }
    let (s, c) = point_sin_cos(m);
    if r == 0.0 {
        return (s, c);
    }
    let h = ival(-r, r);
    let h2 = mul(sqr(ival(r, r)), ival(0.5, 0.5));
    let h2 = ival(0.0, h2.sup()); // h²/2 ∈ [0, r²/2]
    let q = (super::elementary::ipow(ival(r, r), 3) / ival(6.0, 6.0)).sup();
    let q = ival(-q, q);
    let unit = ival(-1.0, 1.0);
    let sin = add(sub(add(s, mul(c, h)), mul(s, h2)), q).intersection(unit);
    let cos = add(sub(sub(c, mul(s, h)), mul(c, h2)), q).intersection(unit);
    (sin, cos)
}

/// The shortest decimal that parses back to exactly `x` (plain notation, no exponent);
/// `"inf"`/`"-inf"` for infinities. The string read as a rational may differ from `x`; use
/// `f64_decimal_directed` for interval endpoints.
pub fn f64_decimal(x: f64) -> String {
    if x.is_infinite() {
        if x > 0.0 {
            "inf".to_string()
        } else {
            "-inf".to_string()
        }
    } else if x == 0.0 {
        "0".to_string()
    } else {
        format!("{x}")
    }
}

/// A decimal string `s` for the double `x` that is safe as an interval endpoint both ways:
/// `s` parsed as an f64 gives exactly `x`, and `s` read as an exact rational is `≤ x`
/// (`Round::Down`) or `≥ x` (`Round::Up`). The shortest round-trip form when it qualifies,
/// else the shortest directed rounding (16..=20 significant digits) that still round-trips,
/// else the exact decimal of `x`.
pub fn f64_decimal_directed(x: f64, r: Round) -> String {
    let s = f64_decimal(x);
    let Some(q) = Rational::from_f64(x) else {
        return s;
    };
    if let Some(v) = super::mp::parse_decimal(&s) {
        let ok = match r {
            Round::Up => v >= q,
            _ => v <= q,
        };
        if ok {
            return s;
        }
    }
    for sig in 16..=20 {
        let d = super::mp::rational_decimal(&q, sig, r);
        if d.parse::<f64>().ok() == Some(x) {
            return d;
        }
    }
    super::mp::rational_decimal(&q, 800, r)
}

/// NON-rigorous: plain doubles, for exploration and starting guesses only. No function on this
/// impl guarantees anything; `sign` and `contains_zero` just look at the number.
impl RealScalar for f64 {
    const RIGOROUS: bool = false;

    fn from_rat(q: &RatInterval, _prec: u32) -> Self {
        let m: Rational = Rational::from(&q.lo + &q.hi) / 2u32;
        m.to_f64()
    }
    fn from_rational(q: &Rational, _prec: u32) -> Self {
        q.to_f64()
    }
    fn from_f64(x: f64, _prec: u32) -> Self {
        x
    }
    fn from_i64(n: i64, _prec: u32) -> Self {
        n as f64
    }
    fn from_f64_bounds(lo: f64, hi: f64, _prec: u32) -> Self {
        0.5 * (lo + hi)
    }
    fn pi(_prec: u32) -> Self {
        std::f64::consts::PI
    }
    fn entire(_prec: u32) -> Self {
        f64::NAN
    }
    fn symmetric(_r: f64, _prec: u32) -> Self {
        0.0
    }
    fn prec(&self) -> u32 {
        53
    }
    fn inf_f64(&self) -> f64 {
        *self
    }
    fn sup_f64(&self) -> f64 {
        *self
    }
    fn mid(&self) -> Self {
        *self
    }
    fn mid_f64(&self) -> f64 {
        *self
    }
    fn rad_f64(&self) -> f64 {
        0.0
    }
    fn mag_f64(&self) -> f64 {
        f64::abs(*self)
    }
    fn mig_f64(&self) -> f64 {
        f64::abs(*self)
    }
    fn hull(&self, other: &Self) -> Self {
        0.5 * (self + other)
    }
    fn intersect(&self, _other: &Self) -> Option<Self> {
        Some(*self)
    }
    fn subset(&self, _other: &Self) -> bool {
        false
    }
    fn interior(&self, _other: &Self) -> bool {
        false
    }
    fn contains_zero(&self) -> bool {
        *self == 0.0
    }
    fn sign(&self) -> Option<i8> {
        if *self > 0.0 {
            Some(1)
        } else if *self < 0.0 {
            Some(-1)
        } else {
            None
        }
    }
    fn is_point(&self) -> bool {
        true
    }
    fn sqr(&self) -> Self {
        self * self
    }
    fn abs(&self) -> Self {
        f64::abs(*self)
    }
    fn sqrt(&self) -> Self {
        f64::sqrt(f64::max(*self, 0.0))
    }
    fn exp(&self) -> Self {
        f64::exp(*self)
    }
    fn ln(&self) -> Self {
        f64::ln(*self)
    }
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn sinh(&self) -> Self {
        f64::sinh(*self)
    }
    fn cosh(&self) -> Self {
        f64::cosh(*self)
    }
    fn powi(&self, n: u32) -> Self {
        f64::powf(*self, n as f64)
    }
    fn to_decimal_pair(&self) -> [String; 2] {
        [f64_decimal(*self), f64_decimal(*self)]
    }
    fn certified_to_digits(&self, _digits: u32) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn next_up_down() {
        assert!(next_up(1.0) > 1.0 && next_down(1.0) < 1.0);
        assert_eq!(next_up(0.0), f64::from_bits(1));
        assert_eq!(next_down(0.0), -f64::from_bits(1));
        assert_eq!(next_up(-1.0), -next_down(1.0));
        assert_eq!(next_up(f64::INFINITY), f64::INFINITY);
    }

    #[test]
    fn directed_rational_conversion() {
        let q = Rational::from((1, 10));
        assert!(rat_down(&q) < rat_up(&q));
        assert_eq!(
            Rational::from_f64(rat_down(&q)).unwrap().cmp(&q),
            std::cmp::Ordering::Less
        );
        let h = Rational::from((1, 2));
        assert_eq!(rat_down(&h), 0.5);
        assert_eq!(rat_up(&h), 0.5);
    }

    #[test]
    fn directed_f64_decimals() {
        let x = 0.1f64; // 0.1000000000000000055511151231257827…
        let up = f64_decimal_directed(x, Round::Up);
        assert_eq!(up, "0.10000000000000001");
        assert!(super::super::mp::parse_decimal(&up).unwrap() >= Rational::from_f64(x).unwrap());
        let lo = f64_decimal_directed(x, Round::Down);
        assert_eq!(lo, "0.1");
        for s in [f64_decimal_directed(x, Round::Up), lo] {
            assert_eq!(s.parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn rel_width() {
        let one = Rational::from(1);
        let a = Rational::from((1001, 1000));
        assert!(rel_width_ok(&one, &a, 3) && !rel_width_ok(&one, &a, 4));
        assert!(!rel_width_ok(&Rational::from(-1), &one, 0));
    }

    #[test]
    fn ival_never_panics() {
        assert!(ival(f64::NAN, 1.0).is_entire() || ival(f64::NAN, 1.0).inf() == f64::NEG_INFINITY);
        assert!(!ival(f64::INFINITY, f64::INFINITY).is_empty());
        assert!(ival(2.0, 1.0).contains(1.5));
    }
}
