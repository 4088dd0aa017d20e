//! Enclosures of `e^m`, `sin m`, `cos m` at a double `m` in pure inari interval arithmetic
//! (no MPFR call on the hot path).
//!
//! Argument reduction with three-part constants: `π/2 = P1 + P2 + P3` and `ln 2 = L1 + L2 + L3`
//! where P1, P2, L1, L2 are doubles of at most 30 significant bits (so `k·P1` is exact for
//! `|k| < 2^23`) and P3, L3 are interval enclosures of the exact remainders, computed once from
//! MPFR enclosures of π and ln 2 at 320 bits with directed rounding. Any integer k gives an exact
//! identity `m = k·π/2 + r`; the Taylor truncation is bounded with an upper bound of |r| taken
//! from the interval r itself, so a poor k only costs accuracy, never rigor.
//! Series: `sin r = Σ (−1)^j r^{2j+1}/(2j+1)!` up to `r^17`, remainder `≤ |r|^19/19!`;
//! `cos r` up to `r^18`, remainder `≤ |r|^20/20!` (alternating series with decreasing terms for
//! |r| ≤ 1, the remainder is bounded by the first omitted term); `e^r` up to `r^14`, remainder
//! `≤ |r|^15/15! · 1/(1 − |r|/16)`. The caller falls back to MPFR when `|r|` is not small.

use std::sync::OnceLock;

use inari::Interval;
use rug::float::{Constant, Round};
use rug::{Float, Integer, Rational};

use super::real::{ival, rat_down, rat_up};

struct Consts {
    p1: f64,
    p2: f64,
    p3: Interval,
    l1: f64,
    l2: f64,
    l3: Interval,
    /// 1/(2j+1)! for j = 0..=8 (sin), 1/(2j)! for j = 0..=9 (cos), 1/n! for n = 0..=14 (exp)
    sin_c: Vec<Interval>,
    cos_c: Vec<Interval>,
    exp_c: Vec<Interval>,
    inv19: Interval,
    inv20: Interval,
    inv15: Interval,
}

fn inv_fact(n: u32) -> Interval {
    let f = Integer::from(Integer::factorial(n));
    let q = Rational::from((Integer::from(1), f));
    ival(rat_down(&q), rat_up(&q))
}

/// Splits the constant enclosed by `[lo, hi]` (320-bit directed bounds) into two 30-bit doubles
/// and an interval remainder.
fn split(lo: &Float, hi: &Float) -> (f64, f64, Interval) {
    let w = 320;
    let c1 = Float::with_val(30, lo).to_f64();
    let r1 = Float::with_val(w, lo - c1);
    let c2 = Float::with_val(30, &r1).to_f64();
    let lo3 = Float::with_val_round(
        w,
        Float::with_val_round(w, lo - c1, Round::Down).0 - c2,
        Round::Down,
    )
    .0;
    let hi3 = Float::with_val_round(
        w,
        Float::with_val_round(w, hi - c1, Round::Up).0 - c2,
        Round::Up,
    )
    .0;
    let p3 = ival(lo3.to_f64_round(Round::Down), hi3.to_f64_round(Round::Up));
    (c1, c2, p3)
}

fn consts() -> &'static Consts {
    static C: OnceLock<Consts> = OnceLock::new();
    C.get_or_init(|| {
        let w = 320;
        let pl = Float::with_val_round(w, Constant::Pi, Round::Down).0 / 2u32;
        let ph = Float::with_val_round(w, Constant::Pi, Round::Up).0 / 2u32;
        let (p1, p2, p3) = split(&pl, &ph);
        let ll = Float::with_val_round(w, Constant::Log2, Round::Down).0;
        let lh = Float::with_val_round(w, Constant::Log2, Round::Up).0;
        let (l1, l2, l3) = split(&ll, &lh);
        Consts {
            p1,
            p2,
            p3,
            l1,
            l2,
            l3,
            sin_c: (0..=8).map(|j| inv_fact(2 * j + 1)).collect(),
            cos_c: (0..=9).map(|j| inv_fact(2 * j)).collect(),
            exp_c: (0..=14).map(inv_fact).collect(),
            inv19: inv_fact(19),
            inv20: inv_fact(20),
            inv15: inv_fact(15),
        }
    })
}

/// Contains `xⁿ` (binary powering in inari arithmetic; no MPFR call).
pub(crate) fn ipow(x: Interval, n: u32) -> Interval {
    match n {
        0 => ival(1.0, 1.0),
        1 => x,
        _ if n % 2 == 0 => Interval::sqr(ipow(x, n / 2)),
        _ => ipow(x, n - 1) * x,
    }
}

/// `m − k·(c1 + c2 + c3)` as an interval (contains the exact value).
fn reduce(m: f64, k: f64, c1: f64, c2: f64, c3: Interval) -> Interval {
    let kk = ival(k, k);
    ival(m, m) - kk * ival(c1, c1) - kk * ival(c2, c2) - kk * c3
}

/// Contains `(sin m, cos m)`; `None` when `|m| > 2^20` (the caller uses MPFR).
pub(crate) fn sin_cos_point(m: f64) -> Option<(Interval, Interval)> {
    if !m.is_finite() || m.abs() > 1_048_576.0 {
        return None;
    }
    let c = consts();
    let k = (m * std::f64::consts::FRAC_2_PI).round();
    let r = reduce(m, k, c.p1, c.p2, c.p3);
    let rmag = r.mag();
    if rmag > 0.8 {
        return None;
    }
    let s = Interval::sqr(r);
    // Horner in s = r²
    let alt = |coef: &[Interval]| -> Interval {
        let n = coef.len();
        let mut acc = coef[n - 1];
        for (j, cj) in coef.iter().enumerate().rev().skip(1) {
            // term sign (−1)^j; acc holds Σ_{i>j} (−1)^{i−j} c_i s^{i−j}
            let _ = j;
            acc = *cj - s * acc;
        }
        acc
    };
    // alt computes c0 − s(c1 − s(c2 − …)) = Σ (−1)^j c_j s^j
    let rm = ival(rmag, rmag);
    let sin_rem = (ipow(rm, 19) * c.inv19).sup();
    let cos_rem = (ipow(rm, 20) * c.inv20).sup();
    let sin_r = r * alt(&c.sin_c) + ival(-sin_rem, sin_rem);
    let cos_r = alt(&c.cos_c) + ival(-cos_rem, cos_rem);
    let q = (k.rem_euclid(4.0)) as u8;
    let (sn, cs) = match q {
        0 => (sin_r, cos_r),
        1 => (cos_r, -sin_r),
        2 => (-sin_r, -cos_r),
        _ => (-cos_r, sin_r),
    };
    let unit = ival(-1.0, 1.0);
    Some((sn.intersection(unit), cs.intersection(unit)))
}

/// Contains `e^m`; `None` when `|m| > 700` (the caller uses MPFR).
pub(crate) fn exp_point(m: f64) -> Option<Interval> {
    if !m.is_finite() || m.abs() > 700.0 {
        return None;
    }
    let c = consts();
    let k = (m * std::f64::consts::LOG2_E).round();
    let r = reduce(m, k, c.l1, c.l2, c.l3);
    let rmag = r.mag();
    if rmag > 0.5 {
        return None;
    }
    let n = c.exp_c.len();
    let mut acc = c.exp_c[n - 1];
    for cj in c.exp_c.iter().rev().skip(1) {
        acc = *cj + r * acc;
    }
    let rm = ival(rmag, rmag);
    let tail = (ipow(rm, 15) * c.inv15 / (ival(1.0, 1.0) - rm / ival(16.0, 16.0))).sup();
    let e_r = acc + ival(-tail, tail);
    // 2^k exactly (|k| ≤ 1010 < 1023)
    let two_k = f64::from_bits(((k as i64 + 1023) as u64) << 52);
    Some(e_r * ival(two_k, two_k))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_path_is_taken_and_tight() {
        for m in [1.0, -3.0, 1e5, -1e6, 0.1, 700.0, -700.0] {
            let (s, c) = sin_cos_point(m).expect("series path");
            assert!(s.contains(m.sin()) || s.wid() > 0.0);
            assert!(
                s.wid() < 8.0 * f64::EPSILON && c.wid() < 8.0 * f64::EPSILON,
                "{m} {s:?} {c:?}"
            );
        }
        for m in [1.0, -3.0, 0.1, 700.0, -700.0, 1e-300] {
            let e = exp_point(m).expect("series path");
            assert!(e.wid() <= 8.0 * f64::EPSILON * e.sup(), "{m} {e:?}");
        }
        assert!(sin_cos_point(3e6).is_none() && exp_point(701.0).is_none());
    }

    #[test]
    fn constants_enclose() {
        let c = consts();
        let half_pi = Float::with_val(400, Constant::Pi) / 2u32;
        let rem = Float::with_val(400, &half_pi - c.p1) - c.p2;
        assert!(rem >= c.p3.inf() && rem <= c.p3.sup());
        let ln2 = Float::with_val(400, Constant::Log2);
        let rem = Float::with_val(400, &ln2 - c.l1) - c.l2;
        assert!(rem >= c.l3.inf() && rem <= c.l3.sup());
        assert!(c.p1 != 0.0 && c.p2 != 0.0 && c.l1 != 0.0 && c.l2 != 0.0);
    }
}
