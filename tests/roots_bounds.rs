//! A-priori modulus bounds and half-plane counts.
//!
//! Checked against facts not derived here: the closed-form roots of Hayes' equation (Lambert W,
//! see tests/roots_hayes.rs for the source) must all obey the bound; the distributed kind's bound
//! must be at least the reference data's R0 = (|a_j| + sqrt(a_j² + 8αb))/2
//! (/work/shared/reference/constants/uav_octahedron_distributed.json, methods.rhp_count_acb);
//! the neutral kind with |γ| ≥ 1 (unstable difference operator) must be refused.

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::model::{default_model, number::parse_exact, parse_str};
use hopfcert::spectrum::bounds::{
    count_in_half_plane, count_right_half_plane, count_right_of_minus_eps, modulus_bound,
};
use hopfcert::spectrum::roots::{CountError, CountOptions};
use hopfcert::verify::roots::check_root_count;
use num_complex::Complex64;
use rug::Rational;

fn q(s: &str) -> Rational {
    parse_exact(s).unwrap()
}

fn point(s: &str) -> RatInterval {
    RatInterval::point(q(s))
}

#[test]
fn distributed_bound_is_valid_and_tight() {
    let m = default_model();
    for c in &m.components {
        let f = m.charfn(c);
        let aj = m.a_j(c).lo.to_f64();
        for alpha in ["0", "1", "6", "30.5", "400"] {
            let r = modulus_bound(&f, &point(alpha), &Rational::new())
                .unwrap()
                .to_f64();
            let a = q(alpha).to_f64();
            let r0 = (aj.abs() + (aj * aj + 8.0 * a).sqrt()) / 2.0; // b = 1
            assert!(
                r >= r0 * (1.0 - 1e-12),
                "{} α={alpha}: R {r} < R0 {r0}",
                c.name
            );
            assert!(
                r <= r0 * 1.02 + 1e-6,
                "{} α={alpha}: R {r} not tight ({r0})",
                c.name
            );
        }
    }
}

/// λ − a − b e^{−λτ}
fn hayes(a: &str, b: &str, tau: &str) -> CharFn {
    let neg = |s: &str| RatInterval::point(-q(s));
    CharFn {
        terms: vec![
            Term {
                coeff: vec![point("1")],
                power: 1,
                kernel: Kernel::One,
            },
            Term {
                coeff: vec![neg(a)],
                power: 0,
                kernel: Kernel::One,
            },
            Term {
                coeff: vec![neg(b)],
                power: 0,
                kernel: Kernel::Exp { tau: q(tau) },
            },
        ],
    }
}

fn lambert_w(k: i64, z: Complex64) -> Complex64 {
    let l1 = z.ln() + Complex64::new(0.0, std::f64::consts::TAU * k as f64);
    let mut w = if k == 0 && z.norm() < 1.0 && z.re > -0.3 {
        (z + 1.0).ln()
    } else {
        l1 - l1.ln()
    };
    for _ in 0..100 {
        let ew = w.exp();
        let f = w * ew - z;
        let step = f / (ew * (w + 1.0) - (w + 2.0) * f / (2.0 * w + 2.0));
        w -= step;
        if step.norm() < 1e-15 * (1.0 + w.norm()) {
            break;
        }
    }
    w
}

#[test]
fn hayes_roots_obey_the_bound() {
    for (a, b, tau, s) in [
        ("-1", "-2", "1", "-1"),
        ("0.5", "-1", "2", "-0.25"),
        ("-1", "0.5", "1", "-2"),
        ("1/3", "3/2", "1/2", "0"),
    ] {
        let f = hayes(a, b, tau);
        let r = modulus_bound(&f, &point("0"), &q(s)).unwrap().to_f64();
        let (af, bf, tf, sf) = (q(a).to_f64(), q(b).to_f64(), q(tau).to_f64(), q(s).to_f64());
        let z = Complex64::new(bf * tf * (-af * tf).exp(), 0.0);
        let mut seen = 0;
        for k in -200..=200 {
            let lam = af + lambert_w(k, z) / tf;
            assert!((lam - af - bf * (-lam * tf).exp()).norm() < 1e-8 * (1.0 + lam.norm()));
            if lam.re >= sf {
                seen += 1;
                assert!(
                    lam.norm() < r,
                    "a={a} b={b} τ={tau}: root {lam} beyond R = {r}"
                );
            }
        }
        assert!(seen >= 1, "a={a}: no root right of {s}");
    }
}

#[test]
fn half_plane_counts_and_claims() {
    // Hayes a = −1, b = −2, τ = 1: every root has Re λ < 0 (the example file's comment, from
    // the stability condition τ < arccos(−a/b)/sqrt(b² − a²)); the rightmost pair is at
    // Re λ ≈ −0.0925 (Lambert W_0, W_{−1}), so exactly 2 roots have Re λ > −0.1.
    let f = hayes("-1", "-2", "1");
    let opts = CountOptions::default();
    assert_eq!(
        count_right_half_plane(&f, &point("0"), &opts)
            .unwrap()
            .count,
        0
    );
    assert_eq!(
        count_right_of_minus_eps(&f, &point("0"), &q("0.1"), &opts)
            .unwrap()
            .count,
        2
    );
    assert_eq!(
        count_right_of_minus_eps(&f, &point("0"), &q("0.05"), &opts)
            .unwrap()
            .count,
        0
    );
    // The UAV's V2 component (a_j = 1/2) right of its first critical α ≈ 6.0109: one pair.
    let m = default_model();
    let v2 = m.component("V2").unwrap();
    let c = count_right_half_plane(&m.charfn(v2), &point("6.5"), &opts).unwrap();
    assert_eq!(c.count, 2);
    let claim = c.to_claim("V2");
    check_root_count(&claim, &m).unwrap();
    // tampering with the radius: a radius too small is not proven
    let mut t = claim.clone();
    t.half_plane_radius = Some("0.5".into());
    assert!(check_root_count(&t, &m).is_err());
    // a radius larger than the rectangle is not covered
    let mut t = claim.clone();
    t.half_plane_radius = Some("1000".into());
    assert!(check_root_count(&t, &m).is_err());
    // an α interval straddling the first critical value: a root crosses the axis, not certified
    let straddle = RatInterval::new(q("5.9"), q("6.1"));
    assert!(matches!(
        count_right_half_plane(&m.charfn(v2), &straddle, &opts),
        Err(CountError::OnContour(_))
    ));
    // an α interval inside a gap is certified for all α in it
    let gap = RatInterval::new(q("6.2"), q("6.3"));
    assert_eq!(
        count_right_half_plane(&m.charfn(v2), &gap, &opts)
            .unwrap()
            .count,
        2
    );
}

fn neutral_text(gamma: &str) -> String {
    format!(
        "name = \"neutral\"\nkind = \"neutral\"\n[parameters]\na = \"0.5\"\nb = \"0.2\"\n\
         gamma = \"{gamma}\"\ntau1 = \"0.5\"\ntau2 = \"60\"\n[[component]]\nname = \"V1\"\n\
         mu = \"-0.31\"\n"
    )
}

fn neutral(gamma: &str) -> hopfcert::model::Model {
    parse_str(&neutral_text(gamma), "test").unwrap()
}

#[test]
fn neutral_difference_operator_must_be_stable() {
    let opts = CountOptions::default();
    let ok = neutral("0.2");
    let f = ok.charfn(&ok.components[0]);
    assert_eq!(
        count_right_half_plane(&f, &point("0"), &opts)
            .unwrap()
            .count,
        0
    );
    // |γ| e^{ετ1} < 1 needs ε < ln(5)/0.5 ≈ 3.2: fine for ε = 1, refused for ε = 4
    assert!(count_in_half_plane(&f, &point("0"), &q("-1"), &opts).is_ok());
    assert!(matches!(
        count_in_half_plane(&f, &point("0"), &q("-4"), &opts),
        Err(CountError::Invalid(_))
    ));
    // The model stage refuses |γ| ≥ 1 already; the root counter refuses it on its own, for any
    // characteristic function of that shape: λ(1 − γe^{−λτ1}) + a_j + αbφ(τ2).
    for gamma in ["1", "1.5", "-1"] {
        assert!(parse_str(&neutral_text(gamma), "test").is_err());
        let f = CharFn {
            terms: vec![
                Term {
                    coeff: vec![point("1")],
                    power: 1,
                    kernel: Kernel::One,
                },
                Term {
                    coeff: vec![RatInterval::point(-q(gamma))],
                    power: 1,
                    kernel: Kernel::Exp { tau: q("0.5") },
                },
                Term {
                    coeff: vec![point("0.19")],
                    power: 0,
                    kernel: Kernel::One,
                },
                Term {
                    coeff: vec![point("0"), point("0.2")],
                    power: 0,
                    kernel: Kernel::Phi { tau: q("60") },
                },
            ],
        };
        match count_right_half_plane(&f, &point("0"), &opts) {
            Err(CountError::Invalid(msg)) => assert!(msg.contains("difference operator"), "{msg}"),
            other => panic!("γ = {gamma}: expected a refusal, got {other:?}"),
        }
    }
}
