//! Affine dependence on α and the real functions of β on the imaginary axis.
//!
//! When `P(α, λ) = Q(λ) + α R(λ)`, a point `(α, β)` with `R(iβ) ≠ 0` is critical iff
//! `α = −Q(iβ)/R(iβ)` is real and positive, i.e. iff
//! `g(β) = Im(Q(iβ) · conj R(iβ)) = 0` and `Re(Q(iβ) · conj R(iβ)) < 0`
//! (then `α = −Re(Q conj R)/|R|²`). Every critical point is a zero of `g` (also when `R = 0`).

use hopfcert_interval::{next_down, next_up};
use rug::Rational;

use hopfcert_charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert_interval::{ComplexScalar, RealScalar};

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

// ---------------------------------------------------------------- fast evaluation on λ = iβ

type Iv = inari::Interval;
type Ci = hopfcert_interval::CInterval;
/// `(cos βτ, sin βτ)` per delay.
type Trig = Vec<(Iv, Iv)>;

/// One term `c · λ^k · K(λ)` of Q or R.
#[derive(Clone, Debug)]
struct FastTerm {
    c: Iv,
    k: u32,
    /// `None`: kernel 1; `Some((false, t))`: `e^{−λτ_t}`; `Some((true, t))`: `(1 − e^{−λτ_t})/λ`.
    kern: Option<(bool, usize)>,
}

/// Double-interval evaluation of Q, R and their λ-derivatives on `λ = iβ` that computes one sine
/// and one cosine per delay, at the midpoint of the piece only, and shares them between all terms;
/// the range over the piece follows from `sin(u + δ) = sin u cos δ + cos u sin δ` with
/// `|sin δ| ≤ |δ|` and `1 − δ²/2 ≤ cos δ ≤ 1`. Encloses the same quantities as
/// [`AffineSplit::axis_jet`] (rigorous), at a fraction of the cost. Near β = 0, where
/// `(1 − e^{−λτ})/λ` needs its series, [`FastAxis::jet`] returns `None`.
#[derive(Clone, Debug)]
pub struct FastAxis {
    q: Vec<FastTerm>,
    r: Vec<FastTerm>,
    taus: Vec<Iv>,
    /// Pieces starting below this β are left to the generic evaluation (0: never).
    beta_min: f64,
}

fn civ(re: Iv, im: Iv) -> Ci {
    Ci::new(re, im)
}

fn ci_zero() -> Ci {
    civ(Iv::zero(53), Iv::zero(53))
}

fn ci_scale(z: &Ci, r: Iv) -> Ci {
    civ(z.re * r, z.im * r)
}

impl FastAxis {
    /// Prepares the fast evaluator of `split`.
    pub fn new(split: &AffineSplit) -> FastAxis {
        let mut taus: Vec<RatInterval> = Vec::new();
        let mut phi_tau_min = f64::INFINITY;
        let mut conv = |f: &CharFn| -> Vec<FastTerm> {
            let mut out = Vec::new();
            for t in &f.terms {
                let c = <Iv as RealScalar>::from_rat(&t.coeff[0], 53);
                // a delay over an interval is one more enclosure: every formula of the fast
                // evaluation is a product of enclosures
                let mut idx = |tau: RatInterval| match taus.iter().position(|q| *q == tau) {
                    Some(i) => i,
                    None => {
                        taus.push(tau);
                        taus.len() - 1
                    }
                };
                let pt = |tau: &Rational| RatInterval::point(tau.clone());
                let kern = match &t.kernel {
                    Kernel::One => None,
                    Kernel::Exp { tau } => Some((false, idx(pt(tau)))),
                    Kernel::ExpOver { tau } => Some((false, idx(tau.clone()))),
                    Kernel::Phi { tau } => {
                        phi_tau_min = phi_tau_min.min(tau.to_f64());
                        Some((true, idx(pt(tau))))
                    }
                    Kernel::PhiOver { tau } => {
                        phi_tau_min = phi_tau_min.min(tau.lo.to_f64());
                        Some((true, idx(tau.clone())))
                    }
                };
                out.push(FastTerm {
                    c,
                    k: t.power,
                    kern,
                });
            }
            out
        };
        let q = conv(&split.q);
        let r = conv(&split.r);
        FastAxis {
            q,
            r,
            taus: taus
                .iter()
                .map(|t| <Iv as RealScalar>::from_rat(t, 53))
                .collect(),
            beta_min: if phi_tau_min.is_finite() {
                if phi_tau_min > 0.0 {
                    1.0 / phi_tau_min
                } else {
                    f64::INFINITY
                }
            } else {
                0.0
            },
        }
    }

    /// `(cos βτ, sin βτ)` over `b` and at the midpoint of `b`, for every delay τ.
    fn trig(&self, b: Iv) -> (Trig, Trig) {
        let m = b.mid();
        let mi = Iv::from_f64(m, 53);
        let d = b - mi;
        let unit = <Iv as RealScalar>::from_f64_bounds(-1.0, 1.0, 53);
        let mut over = Vec::with_capacity(self.taus.len());
        let mut at = Vec::with_capacity(self.taus.len());
        for &t in &self.taus {
            let (cu, su) = sin_cos_enclosure(t * mi);
            at.push((cu, su));
            let r = (t * d).mag();
            let sd = <Iv as RealScalar>::from_f64_bounds(-r, r, 53);
            let ri = Iv::from_f64(r, 53);
            let cd = (Iv::one(53) - Iv::from_f64(0.5, 53) * ri * ri).convex_hull(Iv::one(53));
            let s = (su * cd + cu * sd).intersection(unit);
            let c = (cu * cd - su * sd).intersection(unit);
            over.push((c, s));
        }
        (over, at)
    }

    /// Value and first two λ-derivatives of a sum of terms.
    fn sum(&self, terms: &[FastTerm], lam: &Ci, inv_lam: &Ci, trig: &[(Iv, Iv)]) -> [Ci; 3] {
        let mut acc = [ci_zero(), ci_zero(), ci_zero()];
        let one = Iv::one(53);
        for t in terms {
            let (kv, k1, k2) = match t.kern {
                None => (civ(one, Iv::zero(53)), ci_zero(), ci_zero()),
                Some((phi, i)) => {
                    let (c, s) = trig[i];
                    let tau = self.taus[i];
                    let e = civ(c, -s);
                    if !phi {
                        (e, ci_scale(&e, -tau), ci_scale(&e, tau * tau))
                    } else {
                        // Φ λ = 1 − E  ⇒  Φ' = (τE − Φ)/λ,  Φ'' = (−τ²E − 2Φ')/λ
                        let f0 = (civ(one, Iv::zero(53)) - e) * *inv_lam;
                        let f1 = (ci_scale(&e, tau) - f0) * *inv_lam;
                        let f2 = (ci_scale(&e, -(tau * tau))
                            - ci_scale(&f1, Iv::from_f64(2.0, 53)))
                            * *inv_lam;
                        (f0, f1, f2)
                    }
                }
            };
            let k = t.k;
            // λ^j = (iβ)^j by repeated products (exact enclosures, cheaper than powi)
            let pw = |j: u32| -> Ci {
                let mut z = civ(one, Iv::zero(53));
                for _ in 0..j {
                    z = z * *lam;
                }
                z
            };
            let p0 = pw(k);
            let p1 = if k >= 1 {
                ci_scale(&pw(k - 1), Iv::from_f64(k as f64, 53))
            } else {
                ci_zero()
            };
            let p2 = if k >= 2 {
                ci_scale(&pw(k - 2), Iv::from_f64((k * (k - 1)) as f64, 53))
            } else {
                ci_zero()
            };
            let two = Iv::from_f64(2.0, 53);
            let t0 = p0 * kv;
            let t1 = p1 * kv + p0 * k1;
            let t2 = p2 * kv + ci_scale(&(p1 * k1), two) + p0 * k2;
            acc[0] = acc[0] + ci_scale(&t0, t.c);
            acc[1] = acc[1] + ci_scale(&t1, t.c);
            acc[2] = acc[2] + ci_scale(&t2, t.c);
        }
        acc
    }

    fn jet_with(&self, b: Iv, trig: &[(Iv, Iv)]) -> AxisJet<Ci> {
        let lam = civ(Iv::zero(53), b);
        let inv = if self.beta_min > 0.0 {
            civ(Iv::zero(53), -(Iv::one(53) / b))
        } else {
            ci_zero()
        };
        let [q, q1, q2] = self.sum(&self.q, &lam, &inv, trig);
        let [r, r1, r2] = self.sum(&self.r, &lam, &inv, trig);
        AxisJet {
            q,
            q1,
            q2,
            r,
            r1,
            r2,
        }
    }

    /// The trigonometry of the piece `b`, from which [`FastPiece::jet`] and
    /// [`FastPiece::mid_jet`] follow; `None` near β = 0.
    pub fn piece(&self, b: Iv) -> Option<FastPiece<'_>> {
        if b.inf() < self.beta_min || b.sup().is_nan() || b.sup() >= 1e300 {
            return None;
        }
        let (over, at) = self.trig(b);
        Some(FastPiece {
            ax: self,
            b,
            over,
            at,
        })
    }

    /// Encloses the values and λ-derivatives of Q and R at every `λ = iβ`, β ∈ `b`, and (second)
    /// at the midpoint `b.mid()`; `None` near β = 0 (use [`AffineSplit::axis_jet`] there).
    pub fn jets(&self, b: Iv) -> Option<(AxisJet<Ci>, AxisJet<Ci>)> {
        if b.inf() < self.beta_min || b.sup().is_nan() || b.sup() >= 1e300 {
            return None;
        }
        let (over, at) = self.trig(b);
        let mi = Iv::from_f64(b.mid(), 53);
        Some((self.jet_with(b, &over), self.jet_with(mi, &at)))
    }

    /// Encloses the values and λ-derivatives of Q and R at every `λ = iβ`, β ∈ `b`; `None` near
    /// β = 0 (use [`AffineSplit::axis_jet`] there).
    pub fn jet(&self, b: Iv) -> Option<AxisJet<Ci>> {
        if b.inf() < self.beta_min || b.sup().is_nan() || b.sup() >= 1e300 {
            return None;
        }
        let (over, _) = self.trig(b);
        Some(self.jet_with(b, &over))
    }
}

/// A piece with its trigonometry computed (see [`FastAxis::piece`]).
pub struct FastPiece<'a> {
    ax: &'a FastAxis,
    b: Iv,
    over: Vec<(Iv, Iv)>,
    at: Vec<(Iv, Iv)>,
}

impl FastPiece<'_> {
    /// Encloses Q, R and their λ-derivatives over the piece.
    pub fn jet(&self) -> AxisJet<Ci> {
        self.ax.jet_with(self.b, &self.over)
    }
    /// The same at the midpoint `b.mid()`.
    pub fn mid_jet(&self) -> AxisJet<Ci> {
        self.ax.jet_with(Iv::from_f64(self.b.mid(), 53), &self.at)
    }
}

/// Encloses `(cos u, sin u)` for every u in the (narrow) interval `u`: MPFR's correctly rounded
/// `sin_cos` at the lower end (error ≤ ½ ulp, widened by one ulp each way) plus the Lipschitz
/// bound `|sin u − sin u₀| ≤ |u − u₀|`; falls back to inari for wide or huge arguments.
pub fn sin_cos_enclosure(u: Iv) -> (Iv, Iv) {
    let (lo, hi) = (u.inf(), u.sup());
    let du = (Iv::from_f64(hi, 53) - Iv::from_f64(lo, 53)).sup();
    if !(lo.is_finite() && hi.is_finite()) || lo.abs() > 1e15 || du.is_nan() || du >= 1e-3 {
        return (u.cos(), u.sin());
    }
    let mut s = rug::Float::with_val(53, lo);
    let mut c = rug::Float::new(53);
    s.sin_cos_mut(&mut c);
    let widen = |v: f64| {
        let unit = <Iv as RealScalar>::from_f64_bounds(-1.0, 1.0, 53);
        let x = <Iv as RealScalar>::from_f64_bounds(next_down(v), next_up(v), 53)
            + <Iv as RealScalar>::from_f64_bounds(-du, du, 53);
        x.intersection(unit)
    };
    (widen(c.to_f64()), widen(s.to_f64()))
}
