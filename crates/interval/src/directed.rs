//! Interval `+`, `−`, `×`, `x²` and the radius on `inari::Interval` without switching the
//! processor's rounding mode: the same sets inari returns, faster.
//!
//! inari rounds each bound upward by loading MXCSR before and after every instruction; on the
//! hot paths (complex jets, contour pieces) those loads cost more than the arithmetic. Here
//! each bound is computed in round-to-nearest together with its exact rounding error, and
//! moved one ulp outward only when the error points outward:
//! * sums: `s = fl(a + b)` and Knuth's TwoSum error `e = (a + b) − s`, exact for finite a, b
//!   when neither s nor a step of TwoSum overflows (such an overflow makes e infinite or NaN,
//!   and inari is asked instead; underflow is no issue: sums of doubles are exact multiples
//!   of the least subnormal);
//! * products: `p = fl(a·b)` and `e = fma(a, b, −p)`, which is exactly `a·b − p` whenever
//!   `|p| ≥ 2⁻⁹⁶⁰` (then `|a·b| > 2⁻⁹⁶¹`, so the exponents satisfy `e_a + e_b ≥ −962`, above
//!   Boldo–Muller's condition `e_a + e_b ≥ e_min + 52 = −970` for the error to be a double);
//!   a product with a zero factor is exactly 0.
//!
//! Then `RD(x) = p` if `e ≥ 0` else `pred(p)`, and `RU(x) = p` if `e ≤ 0` else `succ(p)`:
//! the directed roundings of the exact value, because `p` is one of the two doubles around it.
//! A product of intervals is `[min RD(x_i), max RU(x_i)]` over the four endpoint products
//! (RD and RU are monotone, so this is `[RD(min), RU(max)]`, the tightest double interval —
//! inari's result). Every case outside these conditions (a non-finite bound or result, the
//! empty set, a tiny non-zero product) is handed to inari's own operation, so the result is
//! always the set inari computes: bounds bit for bit equal as `inf()`/`sup()` report them.

use inari::Interval;

/// `2⁻⁹⁶⁰` (a power of two, exactly): products of at least this magnitude have an exactly
/// representable FMA error (module doc).
#[inline(always)]
fn exact_product_threshold() -> f64 {
    f64::from_bits((1023 - 960) << 52)
}

/// The rounding error of `s = fl(a + b)` (TwoSum): exactly `(a + b) − s` for finite a, b with
/// s finite.
#[inline(always)]
fn two_sum_err(a: f64, b: f64, s: f64) -> f64 {
    let bb = s - a;
    (a - (s - bb)) + (b - bb)
}

/// `(RD(a + b), RU(a + b))`, or `None` if the sum or a TwoSum step overflows or an argument is
/// not finite.
#[inline(always)]
fn sum_down_up(a: f64, b: f64) -> Option<(f64, f64)> {
    let s = a + b;
    if !s.is_finite() {
        return None;
    }
    let e = two_sum_err(a, b, s);
    // an intermediate overflow in TwoSum shows as a non-finite error: no claim then
    e.is_finite().then(|| outward(s, e))
}

/// `(RD, RU)` of `p + e` for the nearest double `p` and the exact error `e` (`p ≠ 0` whenever
/// `e ≠ 0`: a sum or product that rounds to 0 here is exact). Without branches (the signs of
/// the errors are unpredictable): one step of the bit pattern, down for `RD` when `e < 0`, up
/// for `RU` when `e > 0` (on a negative double "down" is +1 in the bits; `MAX` steps to ∞).
#[inline(always)]
fn outward(p: f64, e: f64) -> (f64, f64) {
    let bits = p.to_bits() as i64;
    let up = if p > 0.0 { 1i64 } else { -1 };
    let lo = bits.wrapping_sub(i64::from(e < 0.0) * up);
    let hi = bits.wrapping_add(i64::from(e > 0.0) * up);
    (f64::from_bits(lo as u64), f64::from_bits(hi as u64))
}

/// `(RD(a·b), RU(a·b))`, or `None` outside the exact-error conditions (module doc).
#[inline(always)]
fn product_down_up(a: f64, b: f64) -> Option<(f64, f64)> {
    let p = a * b;
    if a == 0.0 || b == 0.0 {
        return Some((0.0, 0.0));
    }
    if !p.is_finite() || p.abs() < exact_product_threshold() {
        return None;
    }
    Some(outward(p, a.mul_add(b, -p)))
}

/// Finite bounds of a non-empty interval, or `None`.
#[inline(always)]
fn bounds(x: Interval) -> Option<(f64, f64)> {
    let (a, b) = (x.inf(), x.sup());
    (a.is_finite() && b.is_finite()).then_some((a, b))
}

#[inline(always)]
fn make(lo: f64, hi: f64) -> Interval {
    // lo ≤ hi and both finite here, so the constructor cannot fail
    Interval::try_from((lo, hi)).unwrap_or(Interval::ENTIRE)
}

/// Contains `x + y` for all x ∈ `x`, y ∈ `y`: the same set as inari's `x + y`.
#[inline(always)]
pub fn add(x: Interval, y: Interval) -> Interval {
    let (a, b, c, d) = (x.inf(), x.sup(), y.inf(), y.sup());
    let (lo, hi) = (a + c, b + d);
    if lo.is_finite() && hi.is_finite() {
        // finite sums of finite bounds (an infinite bound gives an infinite sum or NaN)
        let (e_lo, e_hi) = (two_sum_err(a, c, lo), two_sum_err(b, d, hi));
        // an intermediate overflow in TwoSum would show as a non-finite error: inari then
        if e_lo.is_finite() && e_hi.is_finite() {
            return make(outward(lo, e_lo).0, outward(hi, e_hi).1);
        }
    }
    x + y
}

/// Contains `x − y` for all x ∈ `x`, y ∈ `y`: the same set as inari's `x − y`.
#[inline(always)]
pub fn sub(x: Interval, y: Interval) -> Interval {
    let (a, b, c, d) = (x.inf(), x.sup(), -y.sup(), -y.inf());
    let (lo, hi) = (a + c, b + d);
    if lo.is_finite() && hi.is_finite() {
        let (e_lo, e_hi) = (two_sum_err(a, c, lo), two_sum_err(b, d, hi));
        // an intermediate overflow in TwoSum would show as a non-finite error: inari then
        if e_lo.is_finite() && e_hi.is_finite() {
            return make(outward(lo, e_lo).0, outward(hi, e_hi).1);
        }
    }
    x - y
}

/// `true` when the FMA error of `p = fl(a·b)` is exact and p finite (module doc), for finite
/// a, b.
#[inline(always)]
fn exact_err(p: f64, a: f64, b: f64) -> bool {
    let m = p.abs();
    (m >= exact_product_threshold() && m < f64::INFINITY) || a == 0.0 || b == 0.0
}

/// Contains `x·y` for all x ∈ `x`, y ∈ `y`: the same set as inari's `x * y`.
#[inline(always)]
pub fn mul(x: Interval, y: Interval) -> Interval {
    let (a, b, c, d) = (x.inf(), x.sup(), y.inf(), y.sup());
    if a.is_finite() && b.is_finite() && c.is_finite() && d.is_finite() {
        let (p1, p2, p3, p4) = (a * c, a * d, b * c, b * d);
        if exact_err(p1, a, c) && exact_err(p2, a, d) && exact_err(p3, b, c) && exact_err(p4, b, d)
        {
            let q1 = outward(p1, a.mul_add(c, -p1));
            let q2 = outward(p2, a.mul_add(d, -p2));
            let q3 = outward(p3, b.mul_add(c, -p3));
            let q4 = outward(p4, b.mul_add(d, -p4));
            let lo = q1.0.min(q2.0).min(q3.0.min(q4.0));
            let hi = q1.1.max(q2.1).max(q3.1.max(q4.1));
            return make(lo, hi);
        }
    }
    x * y
}

/// Contains `x²` for all x ∈ `x`: the same set as inari's `x.sqr()`.
#[inline]
pub fn sqr(x: Interval) -> Interval {
    let fast = || {
        let (a, b) = bounds(x)?;
        let (lo_abs, hi_abs) = if a >= 0.0 {
            (a, b)
        } else if b <= 0.0 {
            (-b, -a)
        } else {
            (0.0, a.abs().max(b))
        };
        Some(make(
            product_down_up(lo_abs, lo_abs)?.0,
            product_down_up(hi_abs, hi_abs)?.1,
        ))
    };
    fast().unwrap_or_else(|| x.sqr())
}

/// inari's radius: the least double r with `x ⊆ [m − r, m + r]`, m = `x.mid()` (the same double
/// inari's `rad` returns).
#[inline]
pub fn rad(x: Interval) -> f64 {
    let fast = || {
        let (a, b) = bounds(x)?;
        let m = x.mid();
        Some(sum_down_up(m, -a)?.1.max(sum_down_up(b, -m)?.1))
    };
    fast().unwrap_or_else(|| x.rad())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::next_up;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::try_from((a, b)).unwrap()
    }

    fn same(x: Interval, y: Interval) -> bool {
        x.inf().to_bits() == y.inf().to_bits() && x.sup().to_bits() == y.sup().to_bits()
    }

    #[test]
    fn threshold_is_two_to_minus_960() {
        assert_eq!(exact_product_threshold(), 2f64.powi(-960));
    }

    #[test]
    fn inexact_sums_and_products_round_outward_like_inari() {
        // 1 + 2⁻⁶⁰ is not a double: the upper bound must move one ulp up
        let x = iv(1.0, 1.0);
        let y = iv(2f64.powi(-60), 2f64.powi(-60));
        assert!(same(add(x, y), x + y));
        assert_eq!(add(x, y).sup(), next_up(1.0));
        assert_eq!(add(x, y).inf(), 1.0);
        // 0.1·0.1 is inexact
        let t = iv(0.1, 0.1);
        assert!(same(mul(t, t), t * t));
        assert!(mul(t, t).inf() < mul(t, t).sup());
    }

    #[test]
    fn special_cases_fall_back_to_inari() {
        let big = iv(f64::MAX, f64::MAX);
        assert!(same(add(big, big), big + big));
        assert!(same(mul(big, big), big * big));
        let tiny = iv(1e-300, 1e-300);
        assert!(same(mul(tiny, tiny), tiny * tiny));
        let e = Interval::ENTIRE;
        assert!(same(mul(e, iv(0.0, 0.0)), e * iv(0.0, 0.0)));
        assert!(mul(Interval::EMPTY, x1()).is_empty());
        assert!(same(sqr(iv(-3.0, 2.0)), iv(-3.0, 2.0).sqr()));
        assert_eq!(rad(iv(-2.0, 3.0)), 2.5);
    }

    fn x1() -> Interval {
        iv(1.0, 2.0)
    }
}
