//! Affine dependence on α and the real functions of β on the imaginary axis.
//!
//! When `P(α, λ) = Q(λ) + α R(λ)`, a point `(α, β)` with `R(iβ) ≠ 0` is critical iff
//! `α = −Q(iβ)/R(iβ)` is real and positive, i.e. iff
//! `g(β) = Im(Q(iβ) · conj R(iβ)) = 0` and `Re(Q(iβ) · conj R(iβ)) < 0`
//! (then `α = −Re(Q conj R)/|R|²`). Every critical point is a zero of `g` (also when `R = 0`).

use rug::Rational;

use crate::charfn::{CharFn, Kernel, RatInterval, Term};
use crate::interval::{ComplexScalar, RealScalar};

/// `P = Q + α R` with `Q`, `R` free of α.
#[derive(Clone, Debug, PartialEq)]
pub struct AffineSplit {
    pub q: CharFn,
    pub r: CharFn,
    /// `Some(τ)` when every term of R has the kernel `(1 − e^{−λτ})/λ` with this one τ: then
    /// `R(iβ) = 0` exactly at `β = 2πk/τ`, k = 1, 2, …
    pub r_zero_tau: Option<Rational>,
}

fn is_zero(q: &RatInterval) -> bool {
    q.lo == 0 && q.hi == 0
}

/// Splits `p` as `Q + α R`; `None` if some coefficient has a nonzero α² (or higher) part.
pub fn split_affine(p: &CharFn) -> Option<AffineSplit> {
    let mut q = CharFn::default();
    let mut r = CharFn::default();
    for t in &p.terms {
        if t.coeff.iter().skip(2).any(|c| !is_zero(c)) {
            return None;
        }
        if let Some(c0) = t.coeff.first() {
            if !is_zero(c0) {
                q.terms.push(Term {
                    coeff: vec![c0.clone()],
                    power: t.power,
                    kernel: t.kernel.clone(),
                });
            }
        }
        if let Some(c1) = t.coeff.get(1) {
            if !is_zero(c1) {
                r.terms.push(Term {
                    coeff: vec![c1.clone()],
                    power: t.power,
                    kernel: t.kernel.clone(),
                });
            }
        }
    }
    let mut tau: Option<Rational> = None;
    let mut all_phi = !r.terms.is_empty();
    for t in &r.terms {
        match &t.kernel {
            Kernel::Phi { tau: s } if *s > 0 => match &tau {
                None => tau = Some(s.clone()),
                Some(t0) if t0 == s => {}
                Some(_) => all_phi = false,
            },
            _ => all_phi = false,
        }
    }
    Some(AffineSplit {
        q,
        r,
        r_zero_tau: if all_phi { tau } else { None },
    })
}

/// Values of `Q`, `R` and their λ-derivatives (up to order 2) on `λ = i·β`.
#[derive(Clone, Debug)]
pub struct AxisJet<C: ComplexScalar> {
    pub q: C,
    pub q1: C,
    pub q2: C,
    pub r: C,
    pub r1: C,
    pub r2: C,
}

/// `Im(a · conj b)`.
fn im_conj<C: ComplexScalar>(a: &C, b: &C) -> C::Real {
    a.im() * b.re() - a.re() * b.im()
}

/// `Re(a · conj b)`.
fn re_conj<C: ComplexScalar>(a: &C, b: &C) -> C::Real {
    a.re() * b.re() + a.im() * b.im()
}

impl AffineSplit {
    /// Contains the values and λ-derivatives of Q and R at every `λ = iβ`, β ∈ `beta`.
    pub fn axis_jet<C: ComplexScalar>(&self, beta: &C::Real) -> AxisJet<C> {
        let p = beta.prec();
        let lam = C::new(C::Real::zero(p), beta.clone());
        let a = C::Real::zero(p);
        let jq = self.q.eval_jet::<C>(&a, &lam);
        let jr = self.r.eval_jet::<C>(&a, &lam);
        AxisJet {
            q: jq.v,
            q1: jq.d_l,
            q2: jq.d_ll,
            r: jr.v,
            r1: jr.d_l,
            r2: jr.d_ll,
        }
    }
}

impl<C: ComplexScalar> AxisJet<C> {
    /// Contains `g = Im(Q conj R)`.
    pub fn g(&self) -> C::Real {
        im_conj(&self.q, &self.r)
    }
    /// Contains `g'(β) = Re(Q_λ conj R − Q conj R_λ)`.
    pub fn dg(&self) -> C::Real {
        re_conj(&self.q1, &self.r) - re_conj(&self.q, &self.r1)
    }
    /// Contains `g''(β) = −Im(Q_λλ conj R − 2 Q_λ conj R_λ + Q conj R_λλ)`.
    pub fn ddg(&self) -> C::Real {
        let p = self.q.prec();
        let two = C::Real::from_i64(2, p);
        -(im_conj(&self.q2, &self.r) - two * im_conj(&self.q1, &self.r1)
            + im_conj(&self.q, &self.r2))
    }
    /// Contains `Re(Q conj R)` (negative at every critical point with `R ≠ 0`).
    pub fn re_qr(&self) -> C::Real {
        re_conj(&self.q, &self.r)
    }
    /// Contains `|R|²`.
    pub fn r_norm2(&self) -> C::Real {
        self.r.re().sqr() + self.r.im().sqr()
    }
    /// Contains `α(β) = −Re(Q conj R)/|R|²` (the whole line if R may vanish).
    pub fn alpha(&self) -> C::Real {
        let n = self.r_norm2();
        if n.contains_zero() {
            return C::Real::entire(self.q.prec());
        }
        -(self.re_qr() / n)
    }
}

/// `β_k = 2πk/τ` (enclosure).
pub fn r_zero_beta<R: RealScalar>(k: u64, tau: &Rational, prec: u32) -> R {
    let two_pi = R::pi(prec) * R::from_i64(2, prec);
    two_pi * R::from_i64(k as i64, prec) / R::from_rational(tau, prec)
}
