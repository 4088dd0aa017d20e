//! Property test: for polynomials with known roots (real rationals and conjugate pairs a ± bi),
//! the certified count in a random rectangle equals the number of roots inside (fundamental
//! theorem of algebra; nothing computed by hopfcert enters the expectation). Boxes whose boundary
//! passes within 1/64 of a root are skipped; a box through a root must not be certified.

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::spectrum::roots::{count_in_rect, CountError, CountOptions, Rect};
use proptest::prelude::*;
use rug::Rational;

/// Coefficients (low to high) of Π (λ − r) over real roots and Π (λ² − 2aλ + a² + b²) over pairs.
fn expand(real: &[Rational], pairs: &[(Rational, Rational)]) -> Vec<Rational> {
    let mut c = vec![Rational::from(1)];
    let mul = |c: &Vec<Rational>, f: &[Rational]| {
        let mut out = vec![Rational::new(); c.len() + f.len() - 1];
        for (i, x) in c.iter().enumerate() {
            for (j, y) in f.iter().enumerate() {
                out[i + j] += Rational::from(x * y);
            }
        }
        out
    };
    for r in real {
        c = mul(&c, &[Rational::from(-r), Rational::from(1)]);
    }
    for (a, b) in pairs {
        let q = Rational::from(a * a) + Rational::from(b * b);
        c = mul(&c, &[q, -2 * a.clone(), Rational::from(1)]);
    }
    c
}

fn charfn(coeffs: &[Rational]) -> CharFn {
    CharFn {
        terms: coeffs
            .iter()
            .enumerate()
            .filter(|(_, c)| **c != 0)
            .map(|(k, c)| Term {
                coeff: vec![RatInterval::point(c.clone())],
                power: k as u32,
                kernel: Kernel::One,
            })
            .collect(),
    }
}

fn q16(n: i32) -> Rational {
    Rational::from((n, 16))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]
    #[test]
    fn polynomial_counts(
        real in prop::collection::vec(-48i32..48, 0..3),
        pairs in prop::collection::vec((-48i32..48, 1i32..48), 0..3),
        x0 in -64i32..32, w in 1i32..64, y0 in -64i32..32, h in 1i32..64,
    ) {
        prop_assume!(!real.is_empty() || !pairs.is_empty());
        let rr: Vec<Rational> = real.iter().map(|&r| q16(r)).collect();
        let pp: Vec<(Rational, Rational)> = pairs.iter().map(|&(a, b)| (q16(a), q16(b))).collect();
        let f = charfn(&expand(&rr, &pp));
        // roots as (re, im) in units of 1/16; rectangle corners in units of 1/16 + 1/32 offset
        let mut roots: Vec<(f64, f64)> = real.iter().map(|&r| (r as f64, 0.0)).collect();
        for &(a, b) in &pairs {
            roots.push((a as f64, b as f64));
            roots.push((a as f64, -b as f64));
        }
        let (xa, xb, ya, yb) = (x0 as f64 + 0.5, (x0 + w) as f64 + 0.5, y0 as f64 + 0.5, (y0 + h) as f64 + 0.5);
        let inside = roots.iter().filter(|(x, y)| *x > xa && *x < xb && *y > ya && *y < yb).count();
        let rect = Rect::new(
            Rational::from((2 * x0 + 1, 32)),
            Rational::from((2 * (x0 + w) + 1, 32)),
            Rational::from((2 * y0 + 1, 32)),
            Rational::from((2 * (y0 + h) + 1, 32)),
        ).unwrap();
        let c = count_in_rect(&f, &RatInterval::point(Rational::new()), &rect, &CountOptions::default());
        // corners sit half a grid unit (1/32) off every root: the count must be certified
        prop_assert_eq!(c.map(|c| c.count as usize), Ok(inside));
    }

    #[test]
    fn contour_through_a_root_is_not_certified(
        r in -48i32..48, a in -48i32..48, b in 1i32..48, w in 1i32..40, h in 1i32..40,
    ) {
        let f = charfn(&expand(&[q16(r)], &[(q16(a), q16(b))]));
        // the left side passes through the real root r
        let rect = Rect::new(q16(r), q16(r + w), q16(-h), q16(h)).unwrap();
        let c = count_in_rect(&f, &RatInterval::point(Rational::new()), &rect, &CountOptions::default());
        prop_assert!(matches!(c, Err(CountError::OnContour(_))), "{:?}", c.map(|c| c.count));
    }
}
