//! The Krawczyk test for critical points: the real 2×2 system
//! `F(α, β) = (Re P, Im P)(α, iβ)` with Jacobian columns `P_α` and `∂_β P = i·P_λ`.
//!
//! If `K(X) = x̃ − Y F(x̃) + (I − Y J(X))(X − x̃) ⊂ int X` for some matrix Y, the box X holds exactly
//! one zero of F, and every Jacobian in J(X) is nonsingular. Written once over [`ComplexScalar`]:
//! double intervals for proofs, MPFR for `--digits`, `Complex64` only for Newton guesses.

use hopfcert_charfn::CharFn;
use hopfcert_interval::{ComplexScalar, RealScalar, RigorousComplex};

/// A box `alpha × beta` in the (α, β) plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Box2<R> {
    pub alpha: R,
    pub beta: R,
}

/// Contains `F(α, β) = (Re P, Im P)(α, iβ)` for all points of the box.
pub fn residual<C: ComplexScalar>(
    p: &CharFn,
    alpha: &C::Real,
    beta: &C::Real,
) -> (C::Real, C::Real) {
    let prec = beta.prec();
    let lam = C::new(C::Real::zero(prec), beta.clone());
    let v = p.eval::<C>(alpha, &lam);
    (v.re(), v.im())
}

/// Contains the Jacobian `[[∂_α Re P, ∂_β Re P], [∂_α Im P, ∂_β Im P]]` over the box.
pub fn jacobian<C: ComplexScalar>(p: &CharFn, x: &Box2<C::Real>) -> [[C::Real; 2]; 2] {
    let prec = x.beta.prec();
    let lam = C::new(C::Real::zero(prec), x.beta.clone());
    let j = p.eval_jet::<C>(&x.alpha, &lam);
    let pa = j.d_a;
    let pb = j.d_l.mul_i();
    [[pa.re(), pb.re()], [pa.im(), pb.im()]]
}

/// The approximate inverse (in doubles) of the midpoint of `j`; `None` if it is singular.
fn approx_inverse<R: RealScalar>(j: &[[R; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    let a = j[0][0].mid_f64();
    let b = j[0][1].mid_f64();
    let c = j[1][0].mid_f64();
    let d = j[1][1].mid_f64();
    let det = a * d - b * c;
    if !det.is_finite() || det == 0.0 {
        return None;
    }
    let y = [[d / det, -b / det], [-c / det, a / det]];
    if y.iter().flatten().all(|v| v.is_finite()) {
        Some(y)
    } else {
        None
    }
}

/// The Krawczyk image `K(X)` (midpoint `x̃` of X, `Y` the double inverse of mid J(X)).
/// Returns `Some(K(X))` only if `K(X) ⊂ int X` is proven: then X holds exactly one zero of F,
/// and it lies in `K(X)`. `None` if the test fails (which proves nothing). Only rigorous types:
///
/// ```compile_fail
/// # use hopfcert_spectrum::krawczyk::{krawczyk, Box2};
/// # let p = hopfcert_charfn::CharFn::default();
/// // Complex64 is a search type: a proof cannot be instantiated with it
/// krawczyk::<num_complex::Complex64>(&p, &Box2 { alpha: 1.0, beta: 1.0 });
/// ```
pub fn krawczyk<C: RigorousComplex>(p: &CharFn, x: &Box2<C::Real>) -> Option<Box2<C::Real>> {
    let prec = x.beta.prec().max(x.alpha.prec());
    let xa = x.alpha.mid();
    let xb = x.beta.mid();
    let (fr, fi) = residual::<C>(p, &xa, &xb);
    let j = jacobian::<C>(p, x);
    let y = approx_inverse(&j)?;
    let yr = |i: usize, k: usize| C::Real::from_f64(y[i][k], prec);
    // Y F(x̃)
    let yf0 = yr(0, 0) * fr.clone() + yr(0, 1) * fi.clone();
    let yf1 = yr(1, 0) * fr + yr(1, 1) * fi;
    // M = I − Y J(X)
    let one = C::Real::one(prec);
    let mut m: [[C::Real; 2]; 2] = [
        [C::Real::zero(prec), C::Real::zero(prec)],
        [C::Real::zero(prec), C::Real::zero(prec)],
    ];
    for (i, row) in m.iter_mut().enumerate() {
        for (k, e) in row.iter_mut().enumerate() {
            let yj = yr(i, 0) * j[0][k].clone() + yr(i, 1) * j[1][k].clone();
            *e = if i == k { one.clone() - yj } else { -yj };
        }
    }
    let da = x.alpha.clone() - xa.clone();
    let db = x.beta.clone() - xb.clone();
    let ka = xa - yf0 + m[0][0].clone() * da.clone() + m[0][1].clone() * db.clone();
    let kb = xb - yf1 + m[1][0].clone() * da + m[1][1].clone() * db;
    if ka.interior(&x.alpha) && kb.interior(&x.beta) {
        Some(Box2 {
            alpha: ka,
            beta: kb,
        })
    } else {
        None
    }
}

/// One Newton step for F at the point `(alpha, beta)`, evaluated in `C` and returned as points
/// (midpoints); a search step only, it proves nothing. `None` if the Jacobian looks singular.
pub fn newton_step<C: ComplexScalar>(
    p: &CharFn,
    alpha: &C::Real,
    beta: &C::Real,
) -> Option<(C::Real, C::Real)> {
    // one jet at the point gives both F and its Jacobian
    let prec = beta.prec();
    let lam = C::new(C::Real::zero(prec), beta.clone());
    let jet = p.eval_jet::<C>(alpha, &lam);
    let (fr, fi) = (jet.v.re(), jet.v.im());
    let (pa, pb) = (jet.d_a, jet.d_l.mul_i());
    let (a, b, c, d) = (pa.re(), pb.re(), pa.im(), pb.im());
    let det = a.clone() * d.clone() - b.clone() * c.clone();
    let dm = det.mid_f64();
    if dm == 0.0 || !dm.is_finite() {
        return None;
    }
    let det = det.mid();
    // δ = J⁻¹ F (Cramer), evaluated at the midpoints
    let da = (d.mid() * fr.clone() - b.mid() * fi.clone()) / det.clone();
    let db = (a.mid() * fi - c.mid() * fr) / det;
    let na = (alpha.clone() - da).mid();
    let nb = (beta.clone() - db).mid();
    if na.mid_f64().is_finite() && nb.mid_f64().is_finite() {
        Some((na, nb))
    } else {
        None
    }
}

/// Newton's method in doubles from `(alpha, beta)`; a guess only.
pub fn newton_f64(p: &CharFn, alpha: f64, beta: f64, iters: usize) -> Option<(f64, f64)> {
    let (mut a, mut b) = (alpha, beta);
    for _ in 0..iters {
        let (na, nb) = newton_step::<num_complex::Complex64>(p, &a, &b)?;
        let done = (na - a).abs() <= 1e-15 * na.abs() && (nb - b).abs() <= 1e-15 * nb.abs();
        a = na;
        b = nb;
        if done {
            break;
        }
    }
    Some((a, b))
}
