//! `hopfcert_interval::directed` (round-to-nearest with exact error terms instead of switching
//! the rounding mode) against two independent references: inari's own operations, which it
//! must reproduce bound for bound, and the exact results in MPFR (200 bits; a product or sum of
//! two doubles is exact there), whose directed roundings to doubles are the expected bounds.
//! Doubles are drawn over the whole exponent range: zeros, subnormals, products near the
//! underflow and overflow thresholds, exact and inexact cases.

mod interval_common;
use interval_common::config;

use hopfcert::interval::directed;
use hopfcert::interval::Interval;
use proptest::prelude::*;
use rug::float::Round;
use rug::Float;

/// A double with a random sign, significand and exponent (2^−1074 … 2^1023), or a zero, or a
/// small integer (exact cases).
fn double() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        2 => (-64i32..64).prop_map(f64::from),
        2 => any::<u64>().prop_map(|b| f64::from_bits(b & !(0x7ffu64 << 52) | (0x3ffu64 << 52)) * 3.0 - 4.5),
        4 => (any::<u64>(), -1074i32..1000).prop_map(|(b, e)| {
            let m = f64::from_bits(b & ((1u64 << 52) - 1) | (0x3ffu64 << 52)); // [1, 2)
            let s = if b >> 63 == 1 { -m } else { m };
            s * 2f64.powi(e.max(-1022)) * if e < -1022 { 2f64.powi(e + 1022) } else { 1.0 }
        }),
    ]
}

fn interval() -> impl Strategy<Value = Interval> {
    (double(), double()).prop_map(|(a, b)| {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        Interval::try_from((lo, hi)).unwrap()
    })
}

fn same(x: Interval, y: Interval) -> bool {
    (x.is_empty() && y.is_empty())
        || (x.inf().to_bits() == y.inf().to_bits() && x.sup().to_bits() == y.sup().to_bits())
}

/// The directed roundings of an exact MPFR value (overflow to ±∞ as directed rounding does).
fn down_up(v: &Float) -> (f64, f64) {
    (v.to_f64_round(Round::Down), v.to_f64_round(Round::Up))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn equals_inari(x in interval(), y in interval()) {
        prop_assert!(same(directed::add(x, y), x + y), "{x:?} + {y:?}");
        prop_assert!(same(directed::sub(x, y), x - y), "{x:?} - {y:?}");
        prop_assert!(same(directed::mul(x, y), x * y), "{x:?} * {y:?}");
        prop_assert!(same(directed::sqr(x), x.sqr()), "{x:?}^2");
        prop_assert_eq!(directed::rad(x).to_bits(), x.rad().to_bits());
    }

    #[test]
    fn point_bounds_are_the_directed_roundings_of_the_exact_result(a in double(), b in double()) {
        let (x, y) = (Interval::try_from((a, a)).unwrap(), Interval::try_from((b, b)).unwrap());
        let (fa, fb) = (Float::with_val(200, a), Float::with_val(200, b));
        let sum = Float::with_val(2200, &fa + &fb);
        let prod = Float::with_val(200, &fa * &fb);
        let (s, p) = (directed::add(x, y), directed::mul(x, y));
        let (sd, su) = down_up(&sum);
        let (pd, pu) = down_up(&prod);
        // zeros compare equal whatever their sign
        prop_assert!(s.inf() == sd && s.sup() == su, "{a} + {b}: {s:?}");
        prop_assert!(p.inf() == pd && p.sup() == pu, "{a} * {b}: {p:?}");
    }
}

#[test]
fn near_the_thresholds() {
    // products just below and above 2^-960, subnormal results, overflow
    let cases = [
        (2f64.powi(-480), 2f64.powi(-480) * (1.0 + f64::EPSILON)),
        (2f64.powi(-481) * 1.1, 2f64.powi(-480) * 0.7),
        (1e-160, 1e-160),
        (3e-300, 7e-20),
        (1e154, 1e155),
        (f64::MAX, 1.0 + f64::EPSILON),
        (f64::from_bits(1), 0.75),
    ];
    for (a, b) in cases {
        let (x, y) = (
            Interval::try_from((a, a)).unwrap(),
            Interval::try_from((b, b)).unwrap(),
        );
        assert!(same(directed::mul(x, y), x * y), "{a} * {b}");
        assert!(same(directed::add(x, y), x + y), "{a} + {b}");
        let exact = Float::with_val(200, Float::with_val(200, a) * b);
        let p = directed::mul(x, y);
        assert!(exact >= p.inf() && exact <= p.sup(), "{a} * {b}");
    }
    let e = Interval::ENTIRE;
    assert!(same(directed::mul(e, e), e * e));
    assert!(directed::add(Interval::EMPTY, e).is_empty());
}
