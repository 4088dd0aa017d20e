//! Structure of characteristic functions: affine split, degree information, builders.

use hopfcert::charfn::{kinds, CharFn, Kernel, Principal, RatInterval, Term};
use hopfcert::interval::*;
use proptest::prelude::*;
use rug::Rational;

fn pt(n: i64, d: i64) -> RatInterval {
    RatInterval::point(Rational::from((n, d)))
}

fn uav() -> CharFn {
    kinds::distributed(&pt(1, 2), &pt(1, 1), &Rational::from(1))
}

fn neutral() -> CharFn {
    kinds::neutral(
        &pt(19, 100),
        &pt(1, 5),
        &pt(1, 5),
        &Rational::from((1, 2)),
        &Rational::from(60),
    )
}

fn pseudo() -> CharFn {
    kinds::pseudoneutral(
        &pt(19, 100),
        &pt(1, 5),
        &pt(1, 25),
        &Rational::from(20),
        &Rational::from(60),
    )
}

#[test]
fn degree_info_classifies_kinds() {
    let d = uav().degree_info();
    assert_eq!((d.one, d.exp, d.phi), (Some(1), None, Some(0)));
    assert_eq!(d.principal(), Principal::Retarded);
    assert_eq!(pseudo().degree_info().principal(), Principal::Retarded);
    let n = neutral().degree_info();
    assert_eq!((n.one, n.exp, n.phi), (Some(1), Some(1), Some(0)));
    assert_eq!(n.principal(), Principal::Neutral);
    assert_eq!(neutral().max_delay(), Rational::from(60));
    // an advanced term
    let mut f = uav();
    f.terms.push(Term {
        coeff: vec![pt(1, 1)],
        power: 2,
        kernel: Kernel::Exp {
            tau: Rational::from(1),
        },
    });
    assert_eq!(f.degree_info().principal(), Principal::Other);
}

#[test]
fn affine_split_of_kinds() {
    for f in [uav(), pseudo(), neutral()] {
        assert!(f.is_affine_in_alpha());
        let (q, r) = f.split_affine().unwrap();
        assert!(r
            .terms
            .iter()
            .all(|t| matches!(t.kernel, Kernel::Phi { .. })));
        assert!(q
            .terms
            .iter()
            .all(|t| !matches!(t.kernel, Kernel::Phi { .. })));
    }
    let mut f = uav();
    f.terms[2].coeff.push(pt(1, 3)); // α² term
    assert!(!f.is_affine_in_alpha());
    assert!(f.split_affine().is_none());
    f.terms[2].coeff[2] = pt(0, 1); // exactly zero α² coefficient is still affine
    assert!(f.is_affine_in_alpha());
}

#[test]
fn entire_at_zero_all_kinds() {
    // P(α, 0) = a_j + α b τ for every kind (the γ terms vanish at λ = 0)
    let alpha = Interval::from_f64(3.0, 53);
    for (f, expect) in [
        (uav(), 0.5 + 3.0),
        (pseudo(), 0.19 + 3.0 * 0.2 * 60.0),
        (neutral(), 0.19 + 3.0 * 0.2 * 60.0),
    ] {
        let v = f.eval(&alpha, &CInterval::zero());
        assert!((v.re.mid() - expect).abs() < 1e-12, "{:?} vs {}", v, expect);
        assert!(v.im.contains(0.0));
    }
}

#[test]
fn decimal_pairs_parse_back() {
    let x = MpInterval::pi(200);
    let [lo, hi] = x.to_decimal_pair();
    let r = parse_decimal_pair(&lo, &hi).unwrap();
    assert!(MpInterval::from_rat(&r, 200).subset(&MpInterval::from_rat(&r, 300).with_prec(200)));
    assert!(parse_decimal_pair("2", "1").is_none());
    assert!(parse_decimal_pair("1e", "2").is_none());
    assert_eq!(parse_decimal("-1.25e1"), Some(Rational::from((-25, 2))));
    assert_eq!(parse_decimal(".5"), Some(Rational::from((1, 2))));
    assert!(
        parse_decimal("inf").is_none()
            && parse_decimal("").is_none()
            && parse_decimal("-").is_none()
    );
}

#[test]
fn certified_digits() {
    assert_eq!(bits_for_digits(50), 199);
    let p = bits_for_digits(50);
    let third = MpInterval::from_rational(&Rational::from((1, 3)), p);
    assert!(third.certified_to_digits(50));
    assert!(!(third.clone() - third.clone()).certified_to_digits(1)); // contains 0
    let wide = MpInterval::from_f64_bounds(1.0, 1.0 + 1e-10, p);
    assert!(wide.certified_to_digits(9) && !wide.certified_to_digits(11));
    assert_eq!(wide.certified_digits(), 9);
    assert!(third.certified_digits() >= 55);
    assert_eq!(Interval::PI.certified_digits(), 15);
    assert_eq!((third.clone() - third.clone()).certified_digits(), 0);
    let [lo, hi] = Interval::PI.to_decimal_pair_sig(5);
    assert_eq!((lo.as_str(), hi.as_str()), ("3.1415", "3.1416"));
    let [lo, hi] = MpInterval::pi(p).to_decimal_pair_sig(40);
    assert_eq!(lo, "3.141592653589793238462643383279502884197");
    assert_eq!(hi, "3.141592653589793238462643383279502884198");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Q(λ) + α R(λ) and P(α, λ) are enclosures of the same number, so they overlap.
    #[test]
    fn affine_split_consistent(a in 0.0..5.0f64, x in -3.0..3.0f64, y in -50.0..50.0f64, which in 0usize..3) {
        let f = [uav(), pseudo(), neutral()][which].clone();
        let (q, r) = f.split_affine().unwrap();
        let alpha = Interval::from_f64(a, 53);
        let lam = CInterval::point(x, y);
        let p = f.eval(&alpha, &lam);
        let s = q.eval(&alpha, &lam) + r.eval(&alpha, &lam).scale(&alpha);
        prop_assert!(p.intersect(&s).is_some());
        let j = f.eval_jet(&alpha, &lam);
        prop_assert!(j.d_a.intersect(&r.eval(&alpha, &lam)).is_some());
        // Complex64 (non-rigorous) agrees with the interval midpoint
        let c = f.eval(&a, &num_complex::Complex64::new(x, y));
        prop_assert!((c - p.mid_c64()).norm() <= 1e-9 * (1.0 + c.norm()));
    }
}
