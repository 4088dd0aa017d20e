//! Root counts for Hayes' equation λ = a + b e^{−λτ} against its closed-form roots.
//!
//! Published fact (Hayes 1950; Corless, Gonnet, Hare, Jeffrey, Knuth, "On the Lambert W function",
//! Adv. Comput. Math. 5 (1996), §5): every root is λ_k = a + W_k(bτe^{−aτ})/τ, k ∈ Z, the branches
//! of Lambert's W, with Im W_k in ((2k−2)π, (2k+1)π) for k ≥ 1 (mirror for k ≤ −1). The branch
//! values are computed here in f64 by Newton's method on w e^w = z from the asymptotic series, and
//! each λ_k is checked against the equation; the certified count in a box must equal the number of
//! λ_k inside.

use hopfcert::charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert::spectrum::roots::{count_in_rect, CountError, CountOptions, Rect};
use num_complex::Complex64;
use rand::{Rng, SeedableRng};
use rug::Rational;

fn q(s: &str) -> Rational {
    hopfcert::model::number::parse_exact(s).unwrap()
}

fn pt(s: &str) -> Vec<RatInterval> {
    vec![RatInterval::point(q(s))]
}

fn neg(s: &str) -> String {
    if let Some(t) = s.strip_prefix('-') {
        t.to_string()
    } else {
        format!("-{s}")
    }
}

/// P(λ) = λ − a − b e^{−λτ}, built directly from the term language.
fn hayes(a: &str, b: &str, tau: &str) -> CharFn {
    CharFn {
        terms: vec![
            Term {
                coeff: pt("1"),
                power: 1,
                kernel: Kernel::One,
            },
            Term {
                coeff: pt(&neg(a)),
                power: 0,
                kernel: Kernel::One,
            },
            Term {
                coeff: pt(&neg(b)),
                power: 0,
                kernel: Kernel::Exp { tau: q(tau) },
            },
        ],
    }
}

/// W_k(z) by Newton on w e^w − z from the asymptotic start ln z + 2πik − ln(ln z + 2πik).
fn lambert_w(k: i64, z: Complex64) -> Complex64 {
    let two_pi_i = Complex64::new(0.0, 2.0 * std::f64::consts::PI);
    let l1 = z.ln() + two_pi_i * k as f64;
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

/// All roots λ_k with |k| ≤ K, where K covers |Im λ| ≤ im_bound; checked to be roots and distinct.
fn hayes_roots(a: f64, b: f64, tau: f64, im_bound: f64) -> Vec<Complex64> {
    let z = Complex64::new(b * tau * (-a * tau).exp(), 0.0);
    let kmax = (tau * im_bound / (2.0 * std::f64::consts::PI)).ceil() as i64 + 3;
    let mut roots = Vec::new();
    for k in -kmax..=kmax {
        let w = lambert_w(k, z);
        let lam = a + w / tau;
        let res = lam - a - b * (-lam * tau).exp();
        assert!(
            res.norm() < 1e-9 * (1.0 + lam.norm()),
            "branch {k}: residual {res}"
        );
        if k >= 1 {
            let lo = (2 * k - 2) as f64 * std::f64::consts::PI;
            let hi = (2 * k + 1) as f64 * std::f64::consts::PI;
            assert!(w.im > lo && w.im < hi, "branch {k}: Im W = {}", w.im);
        }
        roots.push(lam);
    }
    for i in 0..roots.len() {
        for j in 0..i {
            assert!(
                (roots[i] - roots[j]).norm() > 1e-6,
                "duplicate roots {} {}",
                roots[i],
                roots[j]
            );
        }
    }
    roots
}

/// Certified count in the box, and the number of closed-form roots inside.
fn check_box(f: &CharFn, roots: &[Complex64], rect: [f64; 4]) -> (u64, usize) {
    let r = Rect::new(
        Rational::from_f64(rect[0]).unwrap(),
        Rational::from_f64(rect[1]).unwrap(),
        Rational::from_f64(rect[2]).unwrap(),
        Rational::from_f64(rect[3]).unwrap(),
    )
    .unwrap();
    let c = count_in_rect(
        f,
        &RatInterval::point(Rational::new()),
        &r,
        &CountOptions::default(),
    )
    .unwrap_or_else(|e| panic!("box {rect:?}: {e}"));
    let inside = roots
        .iter()
        .filter(|l| l.re > rect[0] && l.re < rect[1] && l.im > rect[2] && l.im < rect[3])
        .count();
    (c.count, inside)
}

/// Distance from λ to the boundary of the box.
fn boundary_distance(l: Complex64, r: [f64; 4]) -> f64 {
    let inside_x = l.re >= r[0] && l.re <= r[1];
    let inside_y = l.im >= r[2] && l.im <= r[3];
    let dx = if inside_x {
        (l.re - r[0]).min(r[1] - l.re)
    } else {
        0.0
    };
    let dy = if inside_y {
        (l.im - r[2]).min(r[3] - l.im)
    } else {
        0.0
    };
    let ox = (r[0] - l.re).max(l.re - r[1]).max(0.0);
    let oy = (r[2] - l.im).max(l.im - r[3]).max(0.0);
    if inside_x && inside_y {
        dx.min(dy)
    } else {
        (ox * ox + oy * oy).sqrt()
    }
}

const CASES: [(&str, &str, &str); 4] = [
    ("-1", "-2", "1"),
    ("0.5", "-1", "2"),
    ("-1", "0.5", "1"),
    ("1/3", "3/2", "1/2"),
];

fn f64_of(s: &str) -> f64 {
    q(s).to_f64()
}

#[test]
fn hayes_fixed_boxes_match_lambert_w() {
    for (a, b, tau) in CASES {
        let f = hayes(a, b, tau);
        let roots = hayes_roots(f64_of(a), f64_of(b), f64_of(tau), 60.0);
        for rect in [
            [-4.0, 2.0, -20.0, 20.0],
            [-3.0, 1.5, 0.5, 35.0],
            [-6.25, 3.0, -40.0, -1.0],
        ] {
            let (n, expect) = check_box(&f, &roots, rect);
            assert_eq!(n as usize, expect, "a={a} b={b} tau={tau} box {rect:?}");
        }
    }
}

#[test]
fn hayes_random_boxes_match_lambert_w() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(20261212);
    let mut checked = 0;
    let mut nonzero = 0;
    while checked < 24 {
        let (a, b, tau) = CASES[checked % CASES.len()];
        let f = hayes(a, b, tau);
        let roots = hayes_roots(f64_of(a), f64_of(b), f64_of(tau), 80.0);
        // dyadic corners (exact), a box of random size near the rightmost roots
        let d = |x: f64| (x * 64.0).round() / 64.0;
        let (cx, cy) = if rng.gen_bool(0.5) {
            // around a random root
            let near: Vec<_> = roots.iter().filter(|l| l.im.abs() < 40.0).collect();
            let l = near[rng.gen_range(0..near.len())];
            (l.re, l.im)
        } else {
            (rng.gen_range(-5.0..1.0), rng.gen_range(-40.0..40.0))
        };
        let x0 = d(cx - rng.gen_range(0.05..3.0));
        let x1 = d(cx + rng.gen_range(0.05..3.0));
        let y0 = d(cy - rng.gen_range(0.05..15.0));
        let y1 = d(cy + rng.gen_range(0.05..15.0));
        let rect = [x0, x1, y0, y1];
        if roots.iter().any(|l| boundary_distance(*l, rect) < 0.02) {
            continue;
        }
        let (n, expect) = check_box(&f, &roots, rect);
        assert_eq!(n as usize, expect, "a={a} b={b} tau={tau} box {rect:?}");
        checked += 1;
        nonzero += usize::from(expect > 0);
    }
    assert!(nonzero >= 8, "too few boxes with roots ({nonzero})");
}

#[test]
fn hayes_contour_through_root_is_not_certified() {
    // a = 2, b = −2, τ = 1: P(λ) = λ − 2 + 2e^{−λ} has the exact simple root λ = 0
    // (P(0) = 0, P'(0) = 1 − 2 = −1).
    let f = hayes("2", "-2", "1");
    for rect in ["0,1,-1,1", "-1,0,-1,1", "-1,1,0,1", "0,1,0,1"] {
        let r = Rect::parse(rect).unwrap();
        match count_in_rect(
            &f,
            &RatInterval::point(Rational::new()),
            &r,
            &CountOptions::default(),
        ) {
            Err(CountError::OnContour(u)) => {
                assert!(u.re[0] <= 0.0 && u.re[1] >= 0.0 && u.im[0] <= 0.0 && u.im[1] >= 0.0)
            }
            other => panic!("rect {rect}: expected a contour failure, got {other:?}"),
        }
    }
    // A box around the root, off it, is certified and agrees with the closed form.
    let roots = hayes_roots(2.0, -2.0, 1.0, 20.0);
    assert!(roots.iter().any(|l| l.norm() < 1e-12));
    let (n, expect) = check_box(&f, &roots, [-0.5, 0.5, -0.5, 0.5]);
    assert_eq!((n, expect), (1, 1));
}
