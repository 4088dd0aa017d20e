//! Exact numbers: decimal/rational strings parse to the rational they denote, and the decimal
//! enclosures written to JSON contain the exact value and parse back exactly.

use hopfcert::model::number::{enclose_decimal, exact_decimal, parse_exact};
use proptest::prelude::*;
use rug::{Integer, Rational};

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, .. ProptestConfig::default() })]

    /// `n/d` written as a string is exactly n/d.
    #[test]
    fn rationals_exact(n in any::<i64>(), d in 1i64..i64::MAX) {
        prop_assert_eq!(parse_exact(&format!("{n}/{d}")).unwrap(), Rational::from((n, d)));
    }

    /// `m e k` written as a decimal is exactly m·10^k.
    #[test]
    fn decimals_exact(m in any::<i64>(), k in -40i32..40) {
        let want = if k >= 0 {
            Rational::from(Integer::from(m) * Integer::from(Integer::u_pow_u(10, k as u32)))
        } else {
            Rational::from((Integer::from(m), Integer::from(Integer::u_pow_u(10, (-k) as u32))))
        };
        prop_assert_eq!(parse_exact(&format!("{m}e{k}")).unwrap(), want.clone());
        // Written back positionally, it parses to itself.
        let s = exact_decimal(&want).unwrap();
        prop_assert_eq!(parse_exact(&s).unwrap(), want);
    }

    /// The enclosure of n/d: lo ≤ n/d ≤ hi, both parse exactly, and hi − lo is one unit in the
    /// `digits`-th significant digit (or zero when n/d is a finite decimal).
    #[test]
    fn enclosures_contain(n in any::<i64>(), d in 1i64..i64::MAX, digits in 1u32..40) {
        let x = Rational::from((n, d));
        let (lo, hi) = enclose_decimal(&x, digits);
        let (l, h) = (parse_exact(&lo).unwrap(), parse_exact(&hi).unwrap());
        prop_assert!(l <= x && x <= h, "{} not in [{}, {}]", x, lo, hi);
        if exact_decimal(&x).is_some() {
            prop_assert_eq!(&l, &h);
        } else {
            let w = Rational::from(&h - &l);
            let rel = &w / Rational::from(x.abs_ref());
            prop_assert!(rel.to_f64() <= 10f64.powi(1 - digits as i32) * 1.000001, "{} {} {}", lo, hi, digits);
            let sig = lo.trim_start_matches('-').trim_start_matches(['0', '.']).replace('.', "");
            prop_assert!(sig.trim_end_matches('0').len() <= digits as usize, "{}", lo);
        }
    }
}

#[test]
fn tiny_and_huge_enclosures() {
    let tiny = Rational::from((1, 3)) / Rational::from(Integer::from(Integer::u_pow_u(10, 300)));
    let (lo, hi) = enclose_decimal(&tiny, 20);
    assert!(parse_exact(&lo).unwrap() <= tiny && tiny <= parse_exact(&hi).unwrap());
    let huge = Rational::from(Integer::from(Integer::u_pow_u(10, 300))) / Rational::from(7);
    let (lo, hi) = enclose_decimal(&huge, 20);
    assert!(parse_exact(&lo).unwrap() <= huge && huge <= parse_exact(&hi).unwrap());
    assert!(
        lo.starts_with("14285714285714285714") && lo.len() == 300,
        "{lo}"
    );
}
