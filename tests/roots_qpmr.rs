//! The QPmR benchmark (Vyhlídal & Zítek, "Mapping based algorithm for large-scale computation of
//! quasi-polynomial zeros", IEEE Trans. Automat. Control 54 (2009) 171–177):
//! h(s) = 1.5s³ + 0.2s² + 20.1 + (s³ − 2.1s)e^{−1.3s} + 3.2s e^{−3.5s} + 1.4e^{−4.3s} has 8, 71 and
//! 139 roots in [−2,7]×[0,9], [−10,7]×[0,100], [−10,7]×[0,200].
//!
//! The published boxes start at Im = 0, where h has two real roots (in (−1.7, −1.5) and
//! (−1.5, −1.3)): a contour through them cannot be certified. We count in the box offset to
//! Im ≥ −δ, δ = 1/128, instead, and prove that this is the published count: the strip
//! [−10,7]×[−δ,δ] holds exactly 2 roots (certified), and h changes sign (proven with intervals) on
//! −1.7 < −1.5 < −1.3, so both are real; hence no root has Im ∈ [−δ, 0) and the count in
//! [x0,x1]×[−δ,y1] equals the count in the closed [x0,x1]×[0,y1].

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::interval::{CInterval, Interval};
use hopfcert::spectrum::roots::{count_in_rect, CountError, CountOptions, Rect};
use rug::Rational;

fn q(s: &str) -> Rational {
    hopfcert::model::number::parse_exact(s).unwrap()
}

fn term(c: &str, power: u32, tau: Option<&str>) -> Term {
    Term {
        coeff: vec![RatInterval::point(q(c))],
        power,
        kernel: match tau {
            None => Kernel::One,
            Some(t) => Kernel::Exp { tau: q(t) },
        },
    }
}

/// h, written in the term language directly from the paper's formula.
fn qpmr() -> CharFn {
    CharFn {
        terms: vec![
            term("1.5", 3, None),
            term("0.2", 2, None),
            term("20.1", 0, None),
            term("1", 3, Some("1.3")),
            term("-2.1", 1, Some("1.3")),
            term("3.2", 1, Some("3.5")),
            term("1.4", 0, Some("4.3")),
        ],
    }
}

fn count(f: &CharFn, rect: &str) -> Result<u64, CountError> {
    count_in_rect(
        f,
        &RatInterval::point(Rational::new()),
        &Rect::parse(rect).unwrap(),
        &CountOptions::default(),
    )
    .map(|c| c.count)
}

/// The sign of h at the real point x, proven with interval arithmetic.
fn sign_at(f: &CharFn, x: f64) -> i8 {
    let z = CInterval {
        re: Interval::try_from((x, x)).unwrap(),
        im: Interval::try_from((0.0, 0.0)).unwrap(),
    };
    let v = f.eval::<CInterval>(&Interval::try_from((0.0, 0.0)).unwrap(), &z);
    if v.re.inf() > 0.0 {
        1
    } else if v.re.sup() < 0.0 {
        -1
    } else {
        panic!("sign of h({x}) not proven")
    }
}

#[test]
fn qpmr_offset_is_justified() {
    let f = qpmr();
    let s = [sign_at(&f, -1.7), sign_at(&f, -1.5), sign_at(&f, -1.3)];
    assert!(s[0] != s[1] && s[1] != s[2], "signs {s:?}");
    assert_eq!(count(&f, "-10,7,-1/128,1/128").unwrap(), 2);
    // the real roots sit on the published contour: not certifiable there
    assert!(matches!(
        count(&f, "-2,7,0,9"),
        Err(CountError::OnContour(_))
    ));
}

#[test]
fn qpmr_8_roots() {
    assert_eq!(count(&qpmr(), "-2,7,-1/128,9").unwrap(), 8);
}

#[test]
fn qpmr_71_roots() {
    assert_eq!(count(&qpmr(), "-10,7,-1/128,100").unwrap(), 71);
}

#[test]
fn qpmr_139_roots() {
    assert_eq!(count(&qpmr(), "-10,7,-1/128,200").unwrap(), 139);
}

#[test]
fn qpmr_model_file_agrees() {
    // The model engineer's example file must give the same function (same count).
    let m = hopfcert::model::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/qpmr_benchmark.toml"
    )))
    .unwrap();
    let f = m.charfn(&m.components[0]);
    assert_eq!(count(&f, "-2,7,-1/128,9").unwrap(), 8);
}

#[test]
fn qpmr_overflow_is_reported_not_guessed() {
    // |1.4 e^{−4.3 s}| ≥ 1.4 e^{1290} for Re s ≤ −300: beyond double precision.
    match count(&qpmr(), "-400,-300,1,2") {
        Err(e @ CountError::OnContour(_)) => {
            let CountError::OnContour(u) = &e else {
                unreachable!()
            };
            assert!(u.overflow, "{e}");
            assert!(e.to_string().contains("overflows"), "{e}");
        }
        other => panic!("expected an overflow failure, got {other:?}"),
    }
}
