//! Known values of the arithmetic core (published identities, not our own numbers).

use hopfcert::charfn::{kinds, CharFn, Kernel, RatInterval, Term};
use hopfcert::interval::*;
use rug::Rational;

fn ci(re: (f64, f64), im: (f64, f64)) -> CInterval {
    CInterval::new(
        Interval::from_f64_bounds(re.0, re.1, 53),
        Interval::from_f64_bounds(im.0, im.1, 53),
    )
}

fn pi_i() -> CInterval {
    CInterval::new(Interval::zero(53), Interval::PI)
}

#[test]
fn euler_identity() {
    // e^{iπ} = −1
    let z = pi_i().exp();
    assert!(z.re.contains(-1.0) && z.im.contains(0.0));
    assert!(z.width_f64() < 1e-15);
    let p = 200;
    let zm = MpCInterval::new(MpInterval::zero(p), MpInterval::pi(p)).exp();
    assert!(!zm.re.contains_zero());
    let one = MpInterval::one(p);
    assert!((zm.re.clone() + one).contains_zero());
    assert!(zm.im.contains_zero());
    assert!(zm.re.wid_f64() < 1e-55);
}

#[test]
fn phi_known_values() {
    // φ(0) = 1 exactly enclosed, φ(2πi) = 0, φ'(0) = −1/2, φ''(0) = 1/3
    let [v, d1, d2] = phi_jet(&CInterval::zero());
    assert!(v.re.contains(1.0) && v.im.contains(0.0) && v.width_f64() < 1e-14);
    assert!(d1.re.contains(-0.5) && d1.width_f64() < 1e-14);
    assert!((d2.re - Interval::from_rational(&Rational::from((1, 3)), 53)).contains(0.0));
    let two_pi_i = CInterval::new(Interval::zero(53), Interval::TAU);
    let v = phi(&two_pi_i);
    assert!(v.contains_zero());
    assert!(v.width_f64() < 1e-15);
    // straddling 0
    let z = ci((-1e-3, 1e-3), (-1e-3, 1e-3));
    let v = phi(&z);
    assert!(v.re.contains(1.0));
    assert!(v.width_f64() < 2.1e-3, "{:?}", v);
    // large |z|: φ(100i) = (1 − e^{−100i})/(100i)
    let z = CInterval::point(0.0, 100.0);
    let v = phi(&z);
    assert!(v.width_f64() < 1e-16);
}

#[test]
fn wright_hopf_point() {
    // λ + α e^{−λ} = 0 at α = π/2, λ = iπ/2 (Wright's equation, first Hopf point)
    let p = CharFn {
        terms: vec![
            Term {
                coeff: vec![RatInterval::point(Rational::from(1))],
                power: 1,
                kernel: Kernel::One,
            },
            Term {
                coeff: vec![
                    RatInterval::point(Rational::new()),
                    RatInterval::point(Rational::from(1)),
                ],
                power: 0,
                kernel: Kernel::Exp {
                    tau: Rational::from(1),
                },
            },
        ],
    };
    let half_pi = Interval::FRAC_PI_2;
    let lam = CInterval::new(Interval::zero(53), half_pi);
    let v = p.eval(&half_pi, &lam);
    assert!(v.contains_zero());
    assert!(v.width_f64() < 1e-14);
    let j = p.eval_jet(&half_pi, &lam);
    assert!(j.v.contains_zero());
    // ∂P/∂λ = 1 − α e^{−λ} = 1 − (π/2)(−i) = 1 + iπ/2
    assert!(
        j.d_l.re.contains(1.0)
            && j.d_l
                .im
                .subset(half_pi + Interval::from_f64_bounds(-1e-14, 1e-14, 53))
    );
    // ∂P/∂α = e^{−λ} = −i
    assert!(j.d_a.re.contains(0.0) && j.d_a.im.contains(-1.0));
    // Wright: the real 2×2 system F(α, β) = P(α, iβ) has Jacobian [[0, −π/2], [−1, 1]] there
    // (P_α = e^{−iπ/2} = −i, P_λ = 1 + iπ/2)
    let jac = j.jacobian_alpha_beta();
    assert!(jac[0][0].contains(0.0) && jac[1][0].contains(-1.0) && jac[1][1].contains(1.0));
    assert!(jac[0][1].subset(-half_pi + Interval::from_f64_bounds(-1e-14, 1e-14, 53)));
    // at 50 digits
    let prec = bits_for_digits(50);
    let hp = MpInterval::pi(prec) / MpInterval::from_i64(2, prec);
    let lam = MpCInterval::new(MpInterval::zero(prec), hp.clone());
    let v = p.eval(&hp, &lam);
    assert!(v.contains_zero());
    assert!(v.re.wid_f64() < 1e-50 && v.im.wid_f64() < 1e-50);
}

#[test]
fn uav_entire_at_zero() {
    // distributed kind: P(α, 0) = a_j + α b τ (removable singularity)
    let a = RatInterval::point(Rational::from((1, 2)));
    let b = RatInterval::point(Rational::from(1));
    let f = kinds::distributed(&a, &b, &Rational::from(1));
    let alpha = Interval::from_f64(2.0, 53);
    let v = f.eval(&alpha, &CInterval::zero());
    assert!(v.re.contains(2.5) && v.im.contains(0.0) && v.width_f64() < 1e-14);
    let c = Complex64::new(0.0, 0.0);
    let v = f.eval(&2.0, &c);
    assert!((v.re - 2.5).abs() < 1e-14);
}

#[test]
fn decimal_round_trip() {
    let p = 180;
    let x = MpInterval::pi(p);
    let [lo, hi] = x.to_decimal_pair();
    let l = parse_decimal(&lo).unwrap();
    let h = parse_decimal(&hi).unwrap();
    assert!(l <= x.lo().to_rational().unwrap());
    assert!(h >= x.hi().to_rational().unwrap());
    assert!(lo.starts_with("3.14159265358979323846264338327950288419716939937510"));
    let [lo, hi] = Interval::PI.to_decimal_pair();
    assert_eq!(lo.parse::<f64>().unwrap(), Interval::PI.inf());
    assert_eq!(hi.parse::<f64>().unwrap(), Interval::PI.sup());
    assert!(x.certified_to_digits(50));
    assert!(!Interval::PI.certified_to_digits(17));
    assert!(Interval::PI.certified_to_digits(15));
    assert_eq!(
        rational_decimal(&Rational::from((-1, 3)), 3, rug::float::Round::Down),
        "-0.334"
    );
    assert_eq!(
        rational_decimal(&Rational::from(12345), 2, rug::float::Round::Up),
        "13000"
    );
}
