//! The characteristic functions of the three kinds against independently computed critical
//! points (tests/data/charfn_reference_critical_points.json, copied from
//! /work/shared/reference/constants/*.json: 40 correctly rounded digits, mpmath + Arb).
//!
//! A box of relative radius 10^-38 around a reference point contains the true critical point,
//! so `P(box)` must contain 0 — at 50 digits (MPFR) and, with radius 10^-13, in f64 intervals.
//! Negative control: the box moved by 10^-33 (resp. 10^-9) relative must exclude 0.

use hopfcert::charfn::{kinds, CharFn, RatInterval};
use hopfcert::interval::*;
use rug::Rational;
use serde_json::Value;

const DATA: &str = include_str!("data/charfn_reference_critical_points.json");

fn q(s: &str) -> Rational {
    parse_decimal(s).unwrap_or_else(|| panic!("bad decimal {s}"))
}

fn pt(s: &str) -> RatInterval {
    RatInterval::point(q(s))
}

/// (kind, label, P_j, [(beta, alpha)])
type Case = (String, String, CharFn, Vec<(Rational, Rational)>);

/// Every component of every application.
fn cases() -> Vec<Case> {
    let v: Value = serde_json::from_str(DATA).unwrap();
    let mut out = Vec::new();
    for app in v["apps"].as_array().unwrap() {
        let kind = app["kind"].as_str().unwrap().to_string();
        let par = &app["parameters"];
        let s = |k: &str| par[k].as_str().unwrap().to_string();
        for c in app["components"].as_array().unwrap() {
            let a_j = pt(c["a_j"].as_str().unwrap());
            let f = match kind.as_str() {
                "distributed" => kinds::distributed(&a_j, &pt(&s("b")), &q(&s("tau"))),
                "pseudoneutral" => kinds::pseudoneutral(
                    &a_j,
                    &pt(&s("b")),
                    &pt(&s("gamma")),
                    &q(&s("tau1")),
                    &q(&s("tau2")),
                ),
                _ => kinds::neutral(
                    &a_j,
                    &pt(&s("b")),
                    &pt(&s("gamma")),
                    &q(&s("tau1")),
                    &q(&s("tau2")),
                ),
            };
            let pts = c["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| (q(p[0].as_str().unwrap()), q(p[1].as_str().unwrap())))
                .collect();
            out.push((
                kind.clone(),
                c["label"].as_str().unwrap().to_string(),
                f,
                pts,
            ));
        }
    }
    out
}

/// The rational interval `x·(1 + shift ± rad)` (exact).
fn around(x: &Rational, shift: &Rational, rad: &Rational) -> RatInterval {
    let lo: Rational = x * (1 + Rational::from(shift - rad));
    let hi: Rational = x * (1 + Rational::from(shift + rad));
    RatInterval::new(lo, hi)
}

fn ten_pow(k: i32) -> Rational {
    Rational::from((
        1,
        rug::Integer::from(rug::Integer::u_pow_u(10, k.unsigned_abs())),
    ))
}

#[test]
fn reference_points_are_zeros_at_50_digits() {
    let prec = bits_for_digits(50);
    let rad = ten_pow(38);
    let zero = Rational::new();
    let mut n = 0;
    for (kind, label, f, pts) in cases() {
        let comp = f.compile::<MpInterval>(prec);
        for (i, (beta, alpha)) in pts.iter().enumerate() {
            let a = MpInterval::from_rat(&around(alpha, &zero, &rad), prec);
            let b = MpInterval::from_rat(&around(beta, &zero, &rad), prec);
            let lam = MpCInterval::new(MpInterval::zero(prec), b);
            let v = comp.eval(&a, &lam);
            assert!(
                v.contains_zero(),
                "{kind} {label} point {}: P(box) = {:?}",
                i + 1,
                v
            );
            // the jet is consistent: the value part equals eval's enclosure up to overlap
            let j = comp.eval_jet(&a, &lam);
            assert!(j.v.contains_zero());
            n += 1;
        }
    }
    assert_eq!(n, 12 * 11);
}

#[test]
fn moved_boxes_exclude_zero_at_50_digits() {
    let prec = bits_for_digits(50);
    let rad = ten_pow(38);
    let shift = ten_pow(33);
    for (kind, label, f, pts) in cases() {
        for (i, (beta, alpha)) in pts.iter().enumerate() {
            let a = MpInterval::from_rat(&around(alpha, &Rational::new(), &rad), prec);
            let b = MpInterval::from_rat(&around(beta, &shift, &rad), prec);
            let lam = MpCInterval::new(MpInterval::zero(prec), b);
            let v = f.eval(&a, &lam);
            assert!(
                !v.contains_zero(),
                "{kind} {label} point {}: {:?}",
                i + 1,
                v
            );
        }
    }
}

#[test]
fn reference_points_in_f64_intervals() {
    let rad = ten_pow(13);
    let shift = ten_pow(9);
    let zero = Rational::new();
    for (kind, label, f, pts) in cases() {
        let comp = f.compile::<Interval>(53);
        for (i, (beta, alpha)) in pts.iter().enumerate() {
            let a = Interval::from_rat(&around(alpha, &zero, &rad), 53);
            let b = Interval::from_rat(&around(beta, &zero, &rad), 53);
            let lam = CInterval::new(Interval::zero(53), b);
            let j = comp.eval_jet(&a, &lam);
            assert!(
                j.v.contains_zero(),
                "{kind} {label} point {}: {:?}",
                i + 1,
                j.v
            );
            // P_λ must be bounded away from 0 at a simple root (Krawczyk needs it)
            assert!(!j.d_l.contains_zero(), "{kind} {label} point {}", i + 1);
            let b2 = Interval::from_rat(&around(beta, &shift, &rad), 53);
            let v = comp.eval(&a, &CInterval::new(Interval::zero(53), b2));
            assert!(
                !v.contains_zero(),
                "{kind} {label} point {} moved: {:?}",
                i + 1,
                v
            );
        }
    }
}
