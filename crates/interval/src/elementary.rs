//! Enclosures of `e^x`, `sin x`, `cos x` in f64 arithmetic (no MPFR call on the hot path): at a
//! double (`exp_point`, `sin_cos_point`) and over whole intervals of any width (`exp_range`,
//! `sin_cos_range`, monotone pieces).
//!
//! Argument reduction with three-part constants: `π/2 = P1 + P2 + P3` and `ln 2 = L1 + L2 + L3`
//! where P1, P2, L1, L2 are doubles of at most 30 significant bits and P3, L3 are interval
//! enclosures of the exact remainders, computed once from MPFR enclosures of π and ln 2 at 320
//! bits with directed rounding. The reduced argument `r = m − k·(P1 + P2 + P3)` is an inari
//! interval, so any integer k gives an exact identity `m = k·π/2 + r` (or `k·ln 2 + r`); a poor
//! k only costs accuracy, never rigour.
//!
//! The series are then evaluated at the double `r0 = mid(r)` in plain f64 arithmetic (FMA
//! Horner) with a *running error bound* (see [`horner`]), and the result is widened outward by
//! the sum of every proven error term:
//! * rounding: `|ŷ − Σ aᵢxⁱ| ≤ u·Σ|ŷᵢ||x|ⁱ` for FMA Horner with computed partial values ŷᵢ
//!   (u = 2⁻⁵³), accumulated as it runs;
//! * coefficients: each double `aᵢ` is the rounding to nearest of the exact `cᵢ`, so
//!   `|aᵢ − cᵢ| ≤ u|cᵢ|`; bounded by `u·Σ|cᵢ||x|ⁱ ≤ u·B` with the constant B stated per series;
//! * the rounding of `z = fl(r0²)` (sin, cos): `|Q(ẑ) − Q(z)| ≤ sup|Q′|·u·z`;
//! * truncation: `|r|^19/19!` (sin), `|r|^20/20!` (cos) — alternating series with decreasing
//!   terms for |r| ≤ 1 — and `|r|^15/15!·1/(1 − |r|/16)` (exp);
//! * the reduction: `|f(r) − f(r0)| ≤ rad(r)` for sin and cos (|f′| ≤ 1), and
//!   `e^r ∈ e^{r0}·(1 ± ρ(1 + ρ))`, ρ = rad(r) ≤ 1.
//!
//! The error sum E is computed in round-to-nearest from non-negative terms (at most ten
//! operations, each with relative error ≤ u) and then used as `E·(1 + 2⁻⁴⁰) + 2⁻¹⁰²⁴`, which is
//! at least the exact sum including every underflow term (each ≤ 2⁻¹⁰⁷⁰). The final
//! `[v − E, v + E]` is formed with inari's outward rounding.

use std::sync::OnceLock;

use inari::Interval;
use rug::float::{Constant, Round};
use rug::{Float, Integer, Rational};

use super::directed::{add, mul, rad, sub};
use super::real::{ival, rat_up};

/// The unit roundoff of round-to-nearest doubles, 2⁻⁵³.
const U: f64 = f64::EPSILON / 2.0;

struct Consts {
    p1: f64,
    p2: f64,
    p3: Interval,
    l1: f64,
    l2: f64,
    l3: Interval,
    /// Doubles nearest to (−1)^j/(2j+1)!, j = 1..=8 (sin: `sin r = r + r·z·Q(z)`, z = r²)
    sin_a: [f64; 8],
    /// Doubles nearest to (−1)^j/(2j)!, j = 1..=9 (cos: `cos r = 1 + z·W(z)`)
    cos_a: [f64; 9],
    /// Doubles nearest to 1/n!, n = 0..=14 (exp)
    exp_a: [f64; 15],
    /// Upper bounds (doubles ≥) of 1/19!, 1/20!, 1/15! (the truncation terms).
    inv19: f64,
    inv20: f64,
    inv15: f64,
}

fn inv_fact_q(n: u32) -> Rational {
    let f = Integer::from(Integer::factorial(n));
    Rational::from((Integer::from(1), f))
}

/// The double nearest to `±1/n!` (round to nearest: relative error ≤ u).
fn nearest_inv_fact(n: u32, negative: bool) -> f64 {
    let v = inv_fact_q(n).to_f64();
    if negative {
        -v
    } else {
        v
    }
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
            sin_a: std::array::from_fn(|i| nearest_inv_fact(2 * i as u32 + 3, i % 2 == 0)),
            cos_a: std::array::from_fn(|i| nearest_inv_fact(2 * i as u32 + 2, i % 2 == 0)),
            exp_a: std::array::from_fn(|n| nearest_inv_fact(n as u32, false)),
            inv19: rat_up(&inv_fact_q(19)),
            inv20: rat_up(&inv_fact_q(20)),
            inv15: rat_up(&inv_fact_q(15)),
        }
    })
}

/// Contains `xⁿ` (binary powering in inari arithmetic; no MPFR call).
pub(crate) fn ipow(x: Interval, n: u32) -> Interval {
    match n {
        0 => ival(1.0, 1.0),
        1 => x,
        _ if n % 2 == 0 => super::directed::sqr(ipow(x, n / 2)),
        _ => mul(ipow(x, n - 1), x),
    }
}

/// `m − k·(c1 + c2 + c3)` as an interval (contains the exact value).
fn reduce(m: f64, k: f64, c1: f64, c2: f64, c3: Interval) -> Interval {
    let kk = ival(k, k);
    let r = sub(ival(m, m), mul(kk, ival(c1, c1)));
    sub(sub(r, mul(kk, ival(c2, c2))), mul(kk, c3))
}

/// FMA Horner `ŷ = Σ aᵢ xⁱ` (`a[0]` the constant term) with its running error bound: returns
/// `(ŷ, μ)` with `|ŷ − Σ aᵢxⁱ| ≤ u·μ` up to underflow (each step adds at most 2⁻¹⁰⁷⁵), for
/// `|x| ≤ 1` and at most 20 coefficients.
///
/// Proof: `ŷₙ = aₙ`, `ŷᵢ = fl(ŷᵢ₊₁x + aᵢ) = ŷᵢ₊₁x + aᵢ + dᵢ` with `|dᵢ| ≤ u|ŷᵢ|` (round to
/// nearest, `fl(v) = v/(1 + δ)`, |δ| ≤ u); by induction `ŷ₀ = Σ aᵢxⁱ + Σ_{i<n} dᵢxⁱ`. The sum
/// `μ = Σ_{i<n} |ŷᵢ||x|ⁱ` is itself computed by Horner, with relative error ≤ 2n·u ≤ 2⁻⁴⁷, so
/// `μ·(1 + 2⁻⁴⁰)` bounds the exact sum.
fn horner(a: &[f64], x: f64) -> (f64, f64) {
    let n = a.len();
    let ax = x.abs();
    let mut y = a[n - 1];
    let mut mu = 0.0f64;
    for &c in a[..n - 1].iter().rev() {
        y = y.mul_add(x, c);
        mu = mu.mul_add(ax, y.abs());
    }
    (y, mu * (1.0 + 1.0 / (1u64 << 40) as f64))
}

/// 2⁻¹⁰²⁴: at least the sum of every underflow term of one evaluation (each ≤ 2⁻¹⁰⁷⁰).
const TINY: f64 = f64::MIN_POSITIVE / 4.0;

/// Contains `[v − E, v + E]` for every exact error sum E whose terms were added up in round to
/// nearest as `e ≥ 0` (see the module doc: `e·(1 + 2⁻⁴⁰) + 2⁻¹⁰²⁴ ≥ E`), outward rounded.
fn widen(v: f64, e: f64) -> Interval {
    let e = e * (1.0 + 1.0 / (1u64 << 40) as f64) + TINY;
    add(ival(v, v), ival(-e, e))
}

/// The reduction `m = k·π/2 + r` for `|m| ≤ 2^20`: `(k, r)` with `r` an interval containing
/// the exact remainder and `|r| ≤ 0.8`; `None` otherwise (the caller uses MPFR).
fn reduce_half_pi(m: f64) -> Option<(i64, Interval)> {
    if !m.is_finite() || m.abs() > 1_048_576.0 {
        return None;
    }
    let c = consts();
    let k = (m * std::f64::consts::FRAC_2_PI).round();
    let r = reduce(m, k, c.p1, c.p2, c.p3);
    (r.mag() <= 0.8).then_some((k as i64, r))
}

/// Contains `(sin r, cos r)` for every r in `r` (|r| ≤ 0.8), by the two series at the midpoint
/// (module doc). Constants: with `z ≤ 0.65`, `Σ_{j≥1} z^{j−1}/(2j+1)! ≤ 0.18` and `sup|Q′| ≤
/// 0.009` (sin), `Σ_{j≥1} z^{j−1}/(2j)! ≤ 0.53` and `sup|W′| ≤ 0.045` (cos).
fn sin_cos_small(r: Interval) -> (Interval, Interval) {
    let c = consts();
    let (r0, rho) = (r.mid(), rad(r));
    let z = r0 * r0;
    let az = r0.abs();
    // sin r0 = r0 + r0·t, t = z·Q(z)
    let (q, mu_q) = horner(&c.sin_a, z);
    let eq = U * (mu_q + 0.18 + 0.009 * z);
    let t = z * q;
    let s = r0.mul_add(t, r0);
    let et = U * t.abs() + 1.01 * z * (U * q.abs() + eq);
    let sin_trunc = trunc(az, 19, c.inv19);
    let es = U * s.abs() + az * et + sin_trunc + rho;
    // cos r0 = 1 + z·W(z)
    let (w, mu_w) = horner(&c.cos_a, z);
    let ew = U * (mu_w + 0.53 + 0.045 * z);
    let co = z.mul_add(w, 1.0);
    let cos_trunc = trunc(az, 20, c.inv20);
    let ec = U * co.abs() + 1.01 * z * (U * w.abs() + ew) + cos_trunc + rho;
    (widen(s, es), widen(co, ec))
}

/// An upper bound of `xⁿ·c` for `0 ≤ x ≤ 1` and the double `c ≥ 1/n!` (n ≤ 20), up to an
/// absolute 2⁻¹⁰⁷⁰ (underflow): `powi` takes at most 2·log₂n ≤ 10 rounded products and `c` one
/// more, each with relative error ≤ u, so the factor 1 + 2⁻⁴⁰ covers them.
fn trunc(x: f64, n: i32, c: f64) -> f64 {
    x.powi(n) * c * (1.0 + 1.0 / (1u64 << 40) as f64)
}

/// `(sin, cos)` of `k·π/2 + r` from those of r (exact sign changes and swaps).
fn quadrant(k: i64, sin_r: Interval, cos_r: Interval) -> (Interval, Interval) {
    let unit = ival(-1.0, 1.0);
    let (sn, cs) = match k.rem_euclid(4) {
        0 => (sin_r, cos_r),
        1 => (cos_r, -sin_r),
        2 => (-sin_r, -cos_r),
        _ => (-cos_r, sin_r),
    };
    (sn.intersection(unit), cs.intersection(unit))
}

/// Contains `(sin m, cos m)` for the double `m`; `None` when `|m| > 2^20` or m is not finite
/// (the caller uses MPFR). Width a few ulps (module doc).
pub(crate) fn sin_cos_point(m: f64) -> Option<(Interval, Interval)> {
    let (k, r) = reduce_half_pi(m)?;
    let (s, c) = sin_cos_small(r);
    Some(quadrant(k, s, c))
}

/// Contains `e^r` for every r in `r` (|r| ≤ 1/2) by the series at the midpoint (module doc):
/// `Σ_{n≥3} |x|ⁿ/n! ≤ 0.2·|x|³` bounds the coefficient error for |x| ≤ 1/2.
fn exp_small(r: Interval) -> Interval {
    let c = consts();
    let (r0, rho) = (r.mid(), rad(r));
    let (e, mu) = horner(&c.exp_a, r0);
    let ar = r0.abs();
    // 1/(1 − |r0|/16) ≤ 1.04 for |r0| ≤ 1/2
    let tail = trunc(ar, 15, c.inv15) * 1.04;
    let err = U * (mu + 0.2 * ar * ar * ar) + tail;
    let at_mid = widen(e, err);
    // e^{r} = e^{r0}·e^{r − r0}, |r − r0| ≤ ρ ≤ 1/2: e^{±ρ} ⊆ 1 ± ρ(1 + ρ)
    let rho = mul(ival(rho, rho), ival(1.0 + rho, 1.0 + rho)).sup();
    mul(at_mid, add(ival(1.0, 1.0), ival(-rho, rho)))
}

/// Contains `e^m` for the double `m`; `None` when `|m| > 700` or m is not finite (the caller
/// uses MPFR or the overflow bounds). Width a few ulps (module doc).
pub(crate) fn exp_point(m: f64) -> Option<Interval> {
    if !m.is_finite() || m.abs() > 700.0 {
        return None;
    }
    let c = consts();
    let k = (m * std::f64::consts::LOG2_E).round();
    let r = reduce(m, k, c.l1, c.l2, c.l3);
    if r.mag() > 0.5 {
        return None;
    }
    // 2^k exactly (|k| ≤ 1010 < 1023)
    let two_k = f64::from_bits(((k as i64 + 1023) as u64) << 52);
    Some(mul(exp_small(r), ival(two_k, two_k)))
}

/// Contains `e^x` for every x in `x`, of any width: e^x is increasing, so the range is
/// `[e^{inf x}, e^{sup x}]`, each end from `point` (an enclosure of e^m at a double m); 0 and
/// +∞ for infinite ends.
pub(crate) fn exp_range(x: Interval, point: impl Fn(f64) -> Interval) -> Interval {
    if x.is_empty() {
        return x;
    }
    let lo = if x.inf() == f64::NEG_INFINITY {
        0.0
    } else {
        point(x.inf()).inf().max(0.0)
    };
    let hi = if x.sup() == f64::INFINITY {
        f64::INFINITY
    } else {
        point(x.sup()).sup()
    };
    ival(lo, hi)
}

/// Contains `(sin x, cos x)` for every x in `x`, of any width, by monotone pieces: with
/// `a = kₐπ/2 + rₐ`, `b = k_bπ/2 + r_b` (|r| ≤ 0.8 < π/2), every multiple jπ/2 in [a, b] has
/// kₐ ≤ j ≤ k_b, and j = kₐ only if rₐ may be ≤ 0, j = k_b only if r_b may be ≥ 0. Between
/// consecutive multiples sin and cos are monotone, so each range is the hull of the values at
/// a and b and of the extremum ±1 at every candidate j (sin: 1 at j ≡ 1, −1 at j ≡ 3 mod 4;
/// cos: 1 at j ≡ 0, −1 at j ≡ 2); a candidate that is not in [a, b] only widens the hull.
/// `None` when an end is beyond 2^20 in modulus or not finite (the caller uses inari).
pub(crate) fn sin_cos_range(x: Interval) -> Option<(Interval, Interval)> {
    if x.is_empty() {
        return Some((x, x));
    }
    let (ka, ra) = reduce_half_pi(x.inf())?;
    let (kb, rb) = reduce_half_pi(x.sup())?;
    let unit = ival(-1.0, 1.0);
    let first = if ra.inf() > 0.0 { ka + 1 } else { ka };
    let last = if rb.sup() < 0.0 { kb - 1 } else { kb };
    if last - first >= 3 {
        return Some((unit, unit));
    }
    let ends = |k: i64, r: Interval| {
        let (s, c) = sin_cos_small(r);
        quadrant(k, s, c)
    };
    let ((sa, ca), (sb, cb)) = (ends(ka, ra), ends(kb, rb));
    let (mut s, mut c) = (sa.convex_hull(sb), ca.convex_hull(cb));
    for j in first..=last {
        let (sj, cj) = match j.rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        };
        s = s.convex_hull(ival(sj, sj));
        c = c.convex_hull(ival(cj, cj));
    }
    Some((s.intersection(unit), c.intersection(unit)))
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

    fn mp_in(x: Interval, v: &Float) -> bool {
        *v >= x.inf() && *v <= x.sup()
    }

    /// A deterministic sweep against MPFR at 200 bits (the proptests in tests/interval_props.rs
    /// draw many more): points incl. near multiples of π/2 and wide intervals.
    #[test]
    fn sweep_against_mpfr() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 0..8_000 {
            let m = match i % 4 {
                0 => (next() - 0.5) * 1400.0,
                1 => (next() - 0.5) * 2.0e6,
                2 => ((next() - 0.5) * 1.2e6).round() * std::f64::consts::FRAC_PI_2,
                _ => (next() - 0.5) * 1e-3,
            };
            let x = Float::with_val(200, m);
            if let Some((s, c)) = sin_cos_point(m) {
                assert!(
                    mp_in(s, &Float::with_val(200, x.sin_ref())),
                    "sin {m} {s:?}"
                );
                assert!(
                    mp_in(c, &Float::with_val(200, x.cos_ref())),
                    "cos {m} {c:?}"
                );
                assert!(s.wid() <= 2e-15 && c.wid() <= 2e-15, "{m} {s:?} {c:?}");
            }
            if let Some(e) = exp_point(m) {
                assert!(
                    mp_in(e, &Float::with_val(200, x.exp_ref())),
                    "exp {m} {e:?}"
                );
                assert!(e.wid() <= 8.0 * f64::EPSILON * e.sup(), "{m} {e:?}");
            }
            let w = ival(m, m + next() * 12.0 + 0.5);
            let t = Float::with_val(200, w.inf()) + Float::with_val(200, w.wid() * next());
            if let Some((s, c)) = sin_cos_range(w) {
                assert!(
                    mp_in(s, &Float::with_val(200, t.sin_ref())),
                    "sin {w:?} {s:?}"
                );
                assert!(
                    mp_in(c, &Float::with_val(200, t.cos_ref())),
                    "cos {w:?} {c:?}"
                );
                let (si, ci) = (w.sin(), w.cos());
                assert!(
                    s.inf() >= si.inf() - 1e-15 && s.sup() <= si.sup() + 1e-15,
                    "{w:?} {s:?}"
                );
                assert!(
                    c.inf() >= ci.inf() - 1e-15 && c.sup() <= ci.sup() + 1e-15,
                    "{w:?} {c:?}"
                );
            }
        }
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
