//! The characteristic functions of the contract's three kinds (`charfn::kinds`) against their
//! closed forms differentiated by hand (no term language involved): for random parameters,
//! random boxes and a random point inside, the 320-bit value of P, P_λ, P_λλ, P_α, P_λα lies in
//! the f64 jet. 100 000 cases (`HOPFCERT_PROPTEST_CASES` for more).

mod interval_common;
use interval_common::*;

use hopfcert::charfn::{kinds, RatInterval};
use proptest::prelude::*;
use rug::{Complex, Float, Rational};

const W: u32 = 320;

fn cw(v: &Complex) -> Complex {
    Complex::with_val(W, v)
}

fn uav_like() -> impl Strategy<Value = (Rational, Rational, Rational, Rational, Rational)> {
    (
        (-8i64..=16).prop_map(|n| Rational::from((n, 4))),
        (1i64..=16).prop_map(|n| Rational::from((n, 4))),
        (-7i64..=7).prop_map(|n| Rational::from((n, 8))),
        (1i64..=8).prop_map(|n| Rational::from((n, 4))),
        (1i64..=16).prop_map(|n| Rational::from((n, 2))),
    )
}

proptest! {
    #![proptest_config(config())]

    /// The contract's closed forms, differentiated by hand (no term language involved):
    /// distributed, pseudoneutral, neutral.
    #[test]
    fn kinds_closed_forms(p in uav_like(), a in side(3.0), x in side(2.0), y in side(40.0), which in 0usize..3) {
        let (aj, b, g, t1, t2) = p;
        let f = match which {
            0 => kinds::distributed(&RatInterval::point(aj.clone()), &RatInterval::point(b.clone()), &t2),
            1 => kinds::pseudoneutral(&RatInterval::point(aj.clone()), &RatInterval::point(b.clone()), &RatInterval::point(g.clone()), &t1, &t2),
            _ => kinds::neutral(&RatInterval::point(aj.clone()), &RatInterval::point(b.clone()), &RatInterval::point(g.clone()), &t1, &t2),
        };
        let (alpha, al) = real_of(a);
        let (lam, l) = cbox(x, y);
        let l = cw(&l);
        if Float::with_val(W, l.abs_ref()) < 1e-6 {
            return Ok(()); // the closed forms divide by λ
        }
        let jet = f.eval_jet(&alpha, &lam);
        let (aj, b, g) = (Float::with_val(W, &aj), Float::with_val(W, &b), Float::with_val(W, &g));
        let (t1, t2) = (Float::with_val(W, &t1), Float::with_val(W, &t2));
        let al = Float::with_val(W, &al);
        let e2 = Complex::with_val(W, (-Complex::with_val(W, &l * &t2)).exp_ref());
        let one = Complex::with_val(W, 1);
        let l2 = Complex::with_val(W, l.square_ref());
        let l3 = Complex::with_val(W, &l2 * &l);
        // M = (1 − E)/λ, M′ = τE/λ − (1 − E)/λ², M″ = −τ²E/λ − 2τE/λ² + 2(1 − E)/λ³
        let ome = Complex::with_val(W, &one - &e2);
        let m0 = Complex::with_val(W, &ome / &l);
        let m1 = Complex::with_val(W, Complex::with_val(W, &e2 * &t2) / &l) - Complex::with_val(W, &ome / &l2);
        let m2 = -Complex::with_val(W, Complex::with_val(W, &e2 * Float::with_val(W, t2.square_ref())) / &l)
            - Complex::with_val(W, Complex::with_val(W, &e2 * &t2) / &l2) * 2u32
            + Complex::with_val(W, &ome / &l3) * 2u32;
        let ab = Float::with_val(W, &al * &b);
        let e1 = Complex::with_val(W, (-Complex::with_val(W, &l * &t1)).exp_ref());
        // Q(λ) part: value, first, second λ-derivative
        let (q0, q1, q2) = match which {
            0 => (Complex::with_val(W, &l + &aj), one.clone(), Complex::new(W)),
            1 => {
                // λ + γ(e^{−λτ1} − 1) + a_j
                let q0 = Complex::with_val(W, &l + &aj) + Complex::with_val(W, Complex::with_val(W, &e1 - &one) * &g);
                let q1 = one.clone() - Complex::with_val(W, &e1 * Float::with_val(W, &g * &t1));
                let q2 = Complex::with_val(W, &e1 * Float::with_val(W, Float::with_val(W, &g * &t1) * &t1));
                (q0, q1, q2)
            }
            _ => {
                // λ − γλe^{−λτ1} + a_j: d/dλ = 1 − γe + γτλe, d² = 2γτe − γτ²λe
                let ge = Complex::with_val(W, &e1 * &g);
                let q0 = Complex::with_val(W, &l + &aj) - Complex::with_val(W, &ge * &l);
                let gte = Complex::with_val(W, &ge * &t1);
                let q1 = one.clone() - &ge + Complex::with_val(W, &gte * &l);
                let q2 = Complex::with_val(W, &gte * 2u32) - Complex::with_val(W, Complex::with_val(W, &gte * &t1) * &l);
                (q0, q1, q2)
            }
        };
        let v = q0 + Complex::with_val(W, &m0 * &ab);
        let dl = q1 + Complex::with_val(W, &m1 * &ab);
        let dll = q2 + Complex::with_val(W, &m2 * &ab);
        let da = Complex::with_val(W, &m0 * &b);
        let dla = Complex::with_val(W, &m1 * &b);
        prop_assert!(in_c(&jet.v, &v), "v {:?} {}", jet.v, v);
        prop_assert!(in_c(&jet.d_l, &dl), "dl {:?} {}", jet.d_l, dl);
        prop_assert!(in_c(&jet.d_ll, &dll), "dll {:?} {}", jet.d_ll, dll);
        prop_assert!(in_c(&jet.d_a, &da), "da {:?} {}", jet.d_a, da);
        prop_assert!(in_c(&jet.d_la, &dla), "dla {:?} {}", jet.d_la, dla);
        prop_assert!(jet.d_aa.re.contains(0.0) && jet.d_aa.im.contains(0.0));
    }
}
