//! Property tests of the MPFR twin: random MP intervals (precision 53..=220 bits, radius 2^-k or
//! 0) and a random point inside; the exact value (MPFR at ≥ 256 bits, at least 64 bits above
//! the interval's precision) lies in the enclosure. 100 000 cases per operation.

mod interval_common;
use interval_common::*;

use hopfcert::interval::*;
use proptest::prelude::*;
use rug::{Complex, Float};

/// (centre, k, radius-is-zero, t): an MP interval spec.
fn mp_side(r: f64) -> impl Strategy<Value = (f64, u32, bool, f64)> {
    (-r..r, 4u32..200, prop::bool::weighted(0.1), 0.0..=1.0f64)
}

fn mk(s: (f64, u32, bool, f64), prec: u32) -> (MpInterval, Float) {
    mp_of(s.0, s.1.min(prec + 8), s.2, s.3, prec)
}

fn w(prec: u32) -> u32 {
    REF.max(prec + 64)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mp_add_sub_mul(a in mp_side(1e3), b in mp_side(1e3), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let p = w(prec);
        prop_assert!(in_mp(&(x.clone() + y.clone()), &Float::with_val(p, &xv + &yv)));
        prop_assert!(in_mp(&(x.clone() - y.clone()), &Float::with_val(p, &xv - &yv)));
        prop_assert!(in_mp(&(x.clone() * y.clone()), &Float::with_val(p, &xv * &yv)));
        prop_assert!(in_mp(&(-x.clone()), &Float::with_val(p, -&xv)));
        prop_assert!(in_mp(&x.sqr(), &Float::with_val(p, xv.square_ref())));
        prop_assert!(in_mp(&RealScalar::abs(&x), &Float::with_val(p, xv.abs_ref())));
    }

    /// All nine sign classes of the product (intervals straddling 0 are frequent here).
    #[test]
    fn mp_mul_sign_cases(a in (-1.5..1.5f64, 0u32..6, prop::bool::weighted(0.1), 0.0..=1.0f64),
                         b in (-1.5..1.5f64, 0u32..6, prop::bool::weighted(0.1), 0.0..=1.0f64),
                         prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let p = w(prec);
        let prod = x.clone() * y.clone();
        prop_assert!(in_mp(&prod, &Float::with_val(p, &xv * &yv)));
        // optimal: the product's endpoints are attained at endpoint products (up to rounding)
        let ends = [x.lo() * y.lo(), x.lo() * y.hi(), x.hi() * y.lo(), x.hi() * y.hi()]
            .map(|e| Float::with_val(p, e));
        let lo = ends.iter().min_by(|u, v| u.partial_cmp(v).unwrap()).unwrap();
        let hi = ends.iter().max_by(|u, v| u.partial_cmp(v).unwrap()).unwrap();
        prop_assert!(prod.lo() <= lo && prod.hi() >= hi);
        let ulp = Float::with_val(p, Float::u_exp(1, 4 - prec as i32));
        prop_assert!(Float::with_val(p, lo - prod.lo()) <= ulp && Float::with_val(p, prod.hi() - hi) <= ulp);
        prop_assert!(in_mp(&(x.clone() / y.clone()), &Float::with_val(p, &xv / &yv)) || y.contains_zero());
    }

    #[test]
    fn mp_div(a in mp_side(1e3), b in mp_side(10.0), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let q = x.clone() / y.clone();
        if y.contains_zero() {
            prop_assert!(!q.is_bounded());
        } else {
            prop_assert!(in_mp(&q, &Float::with_val(w(prec), &xv / &yv)));
            prop_assert!(in_mp(&y.recip(), &Float::with_val(w(prec), yv.recip_ref())));
        }
    }

    #[test]
    fn mp_exp_ln_sqrt(a in mp_side(60.0), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let p = w(prec);
        prop_assert!(in_mp(&x.exp(), &Float::with_val(p, xv.exp_ref())));
        if xv > 0 {
            prop_assert!(in_mp(&x.ln(), &Float::with_val(p, xv.ln_ref())));
            prop_assert!(in_mp(&x.sqrt(), &Float::with_val(p, xv.sqrt_ref())));
        }
    }

    #[test]
    fn mp_sin_cos(a in mp_side(1e3), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let p = w(prec);
        prop_assert!(in_mp(&x.sin(), &Float::with_val(p, xv.sin_ref())));
        prop_assert!(in_mp(&x.cos(), &Float::with_val(p, xv.cos_ref())));
        prop_assert!(in_mp(&x.sinh().with_prec(prec), &Float::with_val(p, xv.sinh_ref())) || xv.clone().abs() > 700);
        prop_assert!(in_mp(&x.cosh(), &Float::with_val(p, xv.cosh_ref())) || xv.clone().abs() > 700);
    }

    #[test]
    fn mp_powi(a in mp_side(4.0), n in 0u32..15, prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let exact = Float::with_val(w(prec), rug::ops::Pow::pow(&xv, n));
        prop_assert!(in_mp(&x.powi(n), &exact));
    }

    #[test]
    fn mpc_mul_div(a in mp_side(1e2), b in mp_side(1e2), c in mp_side(10.0), d in mp_side(10.0), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let (u, uv) = mk(c, prec);
        let (v, vv) = mk(d, prec);
        let p = w(prec);
        let z = MpCInterval::new(x, y);
        let q = MpCInterval::new(u, v);
        let zv = Complex::with_val(p, (xv, yv));
        let qv = Complex::with_val(p, (uv, vv));
        prop_assert!(in_mpc(&(z.clone() * q.clone()), &Complex::with_val(p, &zv * &qv)));
        prop_assert!(in_mpc(&(z.clone() + q.clone()), &Complex::with_val(p, &zv + &qv)));
        prop_assert!(in_mpc(&z.powi(3), &Complex::with_val(p, rug::ops::Pow::pow(&zv, 3u32))));
        if !q.contains_zero() {
            prop_assert!(in_mpc(&(z / q), &Complex::with_val(p, &zv / &qv)));
        }
    }

    #[test]
    fn mpc_exp_sin_cos(a in mp_side(40.0), b in mp_side(1e3), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let p = w(prec);
        let z = MpCInterval::new(x, y);
        let zv = Complex::with_val(p, (xv, yv));
        prop_assert!(in_mpc(&z.exp(), &Complex::with_val(p, zv.exp_ref())));
        prop_assert!(in_mpc(&z.sin(), &Complex::with_val(p, zv.sin_ref())));
        prop_assert!(in_mpc(&z.cos(), &Complex::with_val(p, zv.cos_ref())));
    }

    #[test]
    fn mpc_phi_jet(a in mp_side(10.0), b in mp_side(40.0), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let z = MpCInterval::new(x, y);
        let zv = Complex::with_val(w(prec), (xv, yv));
        let r = phi_ref(&zv);
        let [v, d1, d2] = phi_jet(&z);
        prop_assert!(in_mpc(&v, &r[0]), "{:?} {:?} {}", z, v, r[0]);
        prop_assert!(in_mpc(&d1, &r[1]));
        prop_assert!(in_mpc(&d2, &r[2]));
    }

    #[test]
    fn mp_from_rat_and_decimal(n in -10_000i64..10_000, d in 1i64..10_000, prec in 53u32..=220, sig in 1u32..70) {
        let q = rug::Rational::from((n, d));
        let x = MpInterval::from_rational(&q, prec);
        prop_assert!(x.lo().to_rational().unwrap() <= q && q <= x.hi().to_rational().unwrap());
        let f = Interval::from_rational(&q, 53);
        prop_assert!(rug::Rational::from_f64(f.inf()).unwrap() <= q);
        prop_assert!(rug::Rational::from_f64(f.sup()).unwrap() >= q);
        let [lo, hi] = x.to_decimal_pair_digits(sig);
        let (l, h) = (parse_decimal(&lo).unwrap(), parse_decimal(&hi).unwrap());
        prop_assert!(l <= q && q <= h, "{} {} {}", lo, hi, q);
        let [lo, hi] = f.to_decimal_pair();
        prop_assert_eq!(lo.parse::<f64>().unwrap(), f.inf());
        prop_assert_eq!(hi.parse::<f64>().unwrap(), f.sup());
        prop_assert!(parse_decimal(&lo).unwrap() <= q && parse_decimal(&hi).unwrap() >= q);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: (cases() / 5).max(100), ..config() })]

    /// Boxes near 0 at high precision: the series path with its remainder bound (a fifth of
    /// the cases: ~0.3 ms each at 220 bits; φ on MP boxes is also in `mpc_phi_jet`).
    #[test]
    fn mpc_phi_near_zero(a in mp_side(1.2), b in mp_side(1.2), prec in 53u32..=220) {
        let (x, xv) = mk(a, prec);
        let (y, yv) = mk(b, prec);
        let z = MpCInterval::new(x, y);
        let zv = Complex::with_val(w(prec), (xv, yv));
        let r = phi_ref(&zv);
        let [v, d1, d2] = phi_jet(&z);
        prop_assert!(in_mpc(&v, &r[0]), "{:?} {:?} {}", z, v, r[0]);
        prop_assert!(in_mpc(&d1, &r[1]));
        prop_assert!(in_mpc(&d2, &r[2]));
        // tight at high precision: width ≤ 2·(input width)·max(1, e^{−Re z}) + 2^(−prec+8)
        let bound = (-z.re.inf_f64()).exp().max(1.0);
        let slack = 2f64.powi(-(prec as i32) + 8);
        prop_assert!(v.rad_f64() <= 2.0 * z.rad_f64() * bound + slack, "{} {}", v.rad_f64(), z.rad_f64());
    }
}
