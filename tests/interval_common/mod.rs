//! Shared helpers for the property tests: random boxes, a random point inside, and reference
//! values computed with MPFR at 256 bits (or more where cancellation needs it).
#![allow(dead_code)]

use hopfcert::interval::*;
use proptest::prelude::*;
use rug::float::Round;
use rug::{Complex, Float};

/// Reference precision.
pub const REF: u32 = 256;

/// Cases per property: 100 000 by default, `HOPFCERT_PROPTEST_CASES` overrides (long runs).
pub fn cases() -> u32 {
    std::env::var("HOPFCERT_PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

pub fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A random real "box spec": centre in [-r, r], radius 0, 10^-k (k in 1..15) or uniform in
/// [0.05, 0.6] (both sides of the 1/4 switch of the f64 elementary functions), fraction t.
pub fn side(r: f64) -> impl Strategy<Value = (f64, f64, f64)> {
    (
        -r..r,
        prop_oneof![
            1 => Just(0.0),
            4 => (1i32..15).prop_map(|k| 10f64.powi(-k)),
            1 => 0.05..0.6f64,
        ],
        0.0..=1.0f64,
    )
}

/// The inari interval of a side spec, and a point of it at `REF` bits.
pub fn real_of(s: (f64, f64, f64)) -> (Interval, Float) {
    let (c, r, t) = s;
    let x = Interval::from_f64_bounds(c - r, c + r, 53);
    (x, point_in(x.inf(), x.sup(), t))
}

/// `lo + t·(hi − lo)` at REF bits, clamped into [lo, hi].
pub fn point_in(lo: f64, hi: f64, t: f64) -> Float {
    let l = Float::with_val(REF, lo);
    let h = Float::with_val(REF, hi);
    let d = Float::with_val(REF, &h - &l);
    let p = Float::with_val(REF, &l + Float::with_val(REF, &d * t));
    p.clamp(&l, &h)
}

pub fn cbox(a: (f64, f64, f64), b: (f64, f64, f64)) -> (CInterval, Complex) {
    let (re, x) = real_of(a);
    let (im, y) = real_of(b);
    (CInterval::new(re, im), Complex::with_val(REF, (x, y)))
}

/// A random MP interval at precision `prec`: centre c, radius 2^-k (or 0), and a point at
/// `prec + 64` bits (more than the interval's precision).
pub fn mp_of(c: f64, k: u32, zero: bool, t: f64, prec: u32) -> (MpInterval, Float) {
    let cp = Float::with_val(prec, c);
    let r = if zero {
        Float::new(prec)
    } else {
        Float::with_val(prec, Float::u_exp(1, 0)) >> k
    };
    let lo = Float::with_val_round(prec, &cp - &r, Round::Down).0;
    let hi = Float::with_val_round(prec, &cp + &r, Round::Up).0;
    let x = MpInterval::new(lo.clone(), hi.clone()).unwrap();
    let w = REF.max(prec + 64);
    let d = Float::with_val(w, &hi - &lo);
    let p = Float::with_val(w, &lo + Float::with_val(w, &d * t));
    let l = Float::with_val(w, &lo);
    let h = Float::with_val(w, &hi);
    (x, p.clamp(&l, &h))
}

pub fn in_real(x: &Interval, v: &Float) -> bool {
    !v.is_nan() && *v >= x.inf() && *v <= x.sup()
}

pub fn in_mp(x: &MpInterval, v: &Float) -> bool {
    !v.is_nan() && v >= x.lo() && v <= x.hi()
}

pub fn in_c(z: &CInterval, v: &Complex) -> bool {
    in_real(&z.re, v.real()) && in_real(&z.im, v.imag())
}

pub fn in_mpc(z: &MpCInterval, v: &Complex) -> bool {
    in_mp(&z.re, v.real()) && in_mp(&z.im, v.imag())
}

/// φ⁽ʲ⁾(z) for j = 0..=3 at (at least) REF bits: the direct recurrence at 4·REF bits when
/// |z| ≥ 2^-40, else the series (40 terms, error < 2^-1000).
pub fn phi_ref(z: &Complex) -> [Complex; 4] {
    let w = 2 * REF;
    let z = Complex::with_val(w, z);
    let small = Float::with_val(w, z.abs_ref()) < Float::with_val(w, Float::u_exp(1, -40));
    if small {
        let mut out: Vec<Complex> = Vec::new();
        for j in 0..4u32 {
            let mut s = Complex::new(w);
            let mut zn = Complex::with_val(w, 1);
            let mut fact = Float::with_val(w, 1);
            for n in 0..40u32 {
                if n > 0 {
                    fact *= n;
                }
                let den = Float::with_val(w, &fact * (n + j + 1));
                let term = Complex::with_val(w, &zn / &den);
                if (n + j) % 2 == 1 {
                    s -= term;
                } else {
                    s += term;
                }
                zn *= &z;
            }
            out.push(s);
        }
        [
            out[0].clone(),
            out[1].clone(),
            out[2].clone(),
            out[3].clone(),
        ]
    } else {
        let e = Complex::with_val(w, (-z.clone()).exp_ref());
        let one = Complex::with_val(w, 1);
        let f0 = Complex::with_val(w, &one - &e) / &z;
        let f1 = Complex::with_val(w, &e - &f0) / &z;
        let f2 = Complex::with_val(w, -e.clone() - Complex::with_val(w, &f1 * 2u32)) / &z;
        let f3 = Complex::with_val(w, &e - Complex::with_val(w, &f2 * 3u32)) / &z;
        [f0, f1, f2, f3]
    }
}
