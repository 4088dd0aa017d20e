//! Property tests of `CharFn::eval` / `eval_jet`: for random characteristic functions (random
//! terms c(α)·λ^k·K(λ)), random boxes in (α, λ) and a random point inside, the exact value and
//! derivatives at that point (MPFR, 320 bits) lie in the enclosures. References: the term-wise
//! Leibniz rule at 320 bits (100 000 cases) and, independently of any derivative formula,
//! 320-bit central differences (2 000 cases); the closed forms of the three kinds are checked in
//! `charfn_kinds_props.rs`.

mod interval_common;
use interval_common::*;

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::interval::*;
use proptest::prelude::*;
use rug::{Complex, Float, Rational};

const W: u32 = 320;

fn rat_strategy() -> impl Strategy<Value = Rational> {
    (-20i64..=20, 1i64..=8).prop_map(|(n, d)| Rational::from((n, d)))
}

fn kernel_strategy() -> impl Strategy<Value = Kernel> {
    prop_oneof![
        Just(Kernel::One),
        (0i64..=12).prop_map(|k| Kernel::Exp {
            tau: Rational::from((k, 4))
        }),
        (1i64..=12).prop_map(|k| Kernel::Phi {
            tau: Rational::from((k, 4))
        }),
    ]
}

fn term_strategy() -> impl Strategy<Value = Term> {
    (
        prop::collection::vec(rat_strategy(), 0..=3),
        0u32..=3,
        kernel_strategy(),
    )
        .prop_map(|(c, power, kernel)| Term {
            coeff: c.into_iter().map(RatInterval::point).collect(),
            power,
            kernel,
        })
}

fn charfn_strategy() -> impl Strategy<Value = CharFn> {
    prop::collection::vec(term_strategy(), 1..=4).prop_map(|terms| CharFn { terms })
}

fn cw(v: &Complex) -> Complex {
    Complex::with_val(W, v)
}

/// Reference jet at the point (α, λ), term by term (Leibniz), at W bits:
/// [v, d_l, d_a, d_ll, d_la, d_aa].
fn ref_jet(f: &CharFn, alpha: &Float, lam: &Complex) -> [Complex; 6] {
    let mut out: [Complex; 6] = std::array::from_fn(|_| Complex::new(W));
    for t in &f.terms {
        // c, c', c'' at alpha
        let mut c = [Float::new(W), Float::new(W), Float::new(W)];
        for (m, q) in t.coeff.iter().enumerate() {
            let q = Float::with_val(W, &q.lo);
            let m = m as i32;
            c[0] += Float::with_val(W, &q * Float::with_val(W, rug::ops::Pow::pow(alpha, m)));
            if m >= 1 {
                c[1] +=
                    Float::with_val(W, &q * Float::with_val(W, rug::ops::Pow::pow(alpha, m - 1)))
                        * m;
            }
            if m >= 2 {
                c[2] +=
                    Float::with_val(W, &q * Float::with_val(W, rug::ops::Pow::pow(alpha, m - 2)))
                        * (m * (m - 1));
            }
        }
        // kernel derivatives K, K', K''
        let k: [Complex; 3] = match &t.kernel {
            Kernel::One => [Complex::with_val(W, 1), Complex::new(W), Complex::new(W)],
            Kernel::Exp { tau } => {
                let tau = Float::with_val(W, tau);
                let e = Complex::with_val(W, (-Complex::with_val(W, lam * &tau)).exp_ref());
                let e1 = Complex::with_val(W, &e * &tau) * -1i32;
                let e2 = Complex::with_val(W, &e * Float::with_val(W, tau.square_ref()));
                [e, e1, e2]
            }
            Kernel::Phi { tau } => {
                let tau = Float::with_val(W, tau);
                let d = phi_ref(&Complex::with_val(W, lam * &tau));
                let t2 = Float::with_val(W, tau.square_ref());
                let t3 = Float::with_val(W, &t2 * &tau);
                [
                    Complex::with_val(W, &d[0] * &tau),
                    Complex::with_val(W, &d[1] * &t2),
                    Complex::with_val(W, &d[2] * &t3),
                ]
            }
            Kernel::ExpOver { .. } | Kernel::PhiOver { .. } => {
                panic!("the reference evaluates exact delays only")
            }
        };
        // λ^k and derivatives
        let n = t.power as i32;
        let pw = |e: i32| -> Complex {
            if e < 0 {
                Complex::new(W)
            } else {
                Complex::with_val(W, rug::ops::Pow::pow(lam, e))
            }
        };
        let p0 = pw(n);
        let p1 = pw(n - 1) * n;
        let p2 = pw(n - 2) * (n * (n - 1));
        let g0 = Complex::with_val(W, &p0 * &k[0]);
        let g1 = Complex::with_val(W, &p1 * &k[0]) + Complex::with_val(W, &p0 * &k[1]);
        let g2 = Complex::with_val(W, &p2 * &k[0])
            + Complex::with_val(W, &p1 * &k[1]) * 2u32
            + Complex::with_val(W, &p0 * &k[2]);
        out[0] += Complex::with_val(W, &g0 * &c[0]);
        out[1] += Complex::with_val(W, &g1 * &c[0]);
        out[2] += Complex::with_val(W, &g0 * &c[1]);
        out[3] += Complex::with_val(W, &g2 * &c[0]);
        out[4] += Complex::with_val(W, &g1 * &c[1]);
        out[5] += Complex::with_val(W, &g0 * &c[2]);
    }
    out
}

fn jet_parts<C: Clone>(j: &Jet<C>) -> [C; 6] {
    [
        j.v.clone(),
        j.d_l.clone(),
        j.d_a.clone(),
        j.d_ll.clone(),
        j.d_la.clone(),
        j.d_aa.clone(),
    ]
}

/// `v ∈ z` with an absolute slack `eps` (for finite-difference references), compared at W bits.
fn in_c_slack(z: &CInterval, v: &Complex, eps: f64) -> bool {
    let e = Float::with_val(W, eps);
    let ok = |x: &Interval, y: &Float| {
        let lo = Float::with_val(W, x.inf()) - &e;
        let hi = Float::with_val(W, x.sup()) + &e;
        *y >= lo && *y <= hi
    };
    ok(&z.re, v.real()) && ok(&z.im, v.imag())
}

proptest! {
    #![proptest_config(config())]

    /// Every part of the f64 jet contains the 320-bit term-wise reference.
    #[test]
    fn jet_contains_reference(f in charfn_strategy(), a in side(3.0), x in side(4.0), y in side(30.0)) {
        let (alpha, av) = real_of(a);
        let (lam, lv) = cbox(x, y);
        let lv = cw(&lv);
        let jet = f.eval_jet(&alpha, &lam);
        let r = ref_jet(&f, &av, &lv);
        let parts = jet_parts(&jet);
        for i in 0..6 {
            prop_assert!(in_c(&parts[i], &r[i]), "part {} of {:?}: {:?} vs {}", i, f, parts[i], r[i]);
        }
        prop_assert!(in_c(&f.eval(&alpha, &lam), &r[0]));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: (cases() / 50).max(100), ..config() })]

    /// Central differences at 320 bits (h = 2^-100, error ~1e-60) of the 320-bit reference
    /// value: an independent check of the derivative formulas in `ref_jet` and `eval_jet`.
    #[test]
    fn jet_vs_central_differences(f in charfn_strategy(), a in side(3.0), x in side(4.0), y in side(20.0)) {
        let (alpha, av) = real_of(a);
        let (lam, lv) = cbox(x, y);
        let lv = cw(&lv);
        let av = Float::with_val(W, &av);
        let jet = f.eval_jet(&alpha, &lam);
        let h = Float::with_val(W, Float::u_exp(1, -100));
        let val = |al: &Float, l: &Complex| ref_jet(&f, al, l)[0].clone();
        let ap = Float::with_val(W, &av + &h);
        let am = Float::with_val(W, &av - &h);
        let lp = Complex::with_val(W, &lv + &h);
        let lm = Complex::with_val(W, &lv - &h);
        let two_h = Float::with_val(W, &h * 2u32);
        let d_l = Complex::with_val(W, val(&av, &lp) - val(&av, &lm)) / &two_h;
        let d_a = Complex::with_val(W, val(&ap, &lv) - val(&am, &lv)) / &two_h;
        let h2 = Float::with_val(W, h.square_ref());
        let c0 = Complex::with_val(W, val(&av, &lv) * 2u32);
        let d_ll = Complex::with_val(W, val(&av, &lp) + val(&av, &lm) - &c0) / &h2;
        let d_aa = Complex::with_val(W, val(&ap, &lv) + val(&am, &lv) - &c0) / &h2;
        let d_la = Complex::with_val(W, val(&ap, &lp) - val(&ap, &lm) - val(&am, &lp) + val(&am, &lm))
            / Float::with_val(W, &h2 * 4u32);
        let scale = 1.0 + jet.v.mag() + jet.d_l.mag() + jet.d_ll.mag();
        let eps = 1e-30 * scale;
        prop_assert!(in_c_slack(&jet.d_l, &d_l, eps), "d_l {:?} {}", jet.d_l, d_l);
        prop_assert!(in_c_slack(&jet.d_a, &d_a, eps), "d_a {:?} {}", jet.d_a, d_a);
        prop_assert!(in_c_slack(&jet.d_ll, &d_ll, eps), "d_ll {:?} {}", jet.d_ll, d_ll);
        prop_assert!(in_c_slack(&jet.d_aa, &d_aa, eps), "d_aa {:?} {}", jet.d_aa, d_aa);
        prop_assert!(in_c_slack(&jet.d_la, &d_la, eps), "d_la {:?} {}", jet.d_la, d_la);
    }

    /// The MPFR jet at 50 digits contains the reference and is certified to ≥ 40 digits on
    /// point inputs where the value is not near 0.
    #[test]
    fn mp_jet_contains_reference(f in charfn_strategy(), a in -3.0..3.0f64, x in -4.0..4.0f64, y in -30.0..30.0f64) {
        let prec = bits_for_digits(50);
        let alpha = MpInterval::from_f64(a, prec);
        let lam = MpCInterval::from_f64(x, y, prec);
        let jet = f.eval_jet(&alpha, &lam);
        let r = ref_jet(&f, &Float::with_val(W, a), &Complex::with_val(W, (x, y)));
        let parts = jet_parts(&jet);
        for i in 0..6 {
            prop_assert!(in_mpc(&parts[i], &r[i]), "part {} {:?} {:?} {}", i, f, parts[i], r[i]);
            prop_assert!(parts[i].re.wid_f64() <= 1e-45 * (1.0 + parts[i].re.mag_f64()));
        }
    }
}
