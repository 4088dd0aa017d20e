//! Characteristic functions on the imaginary axis at large frequency, exactly (trusted base).
//!
//! On `λ = iβ` every term `c λ^k K(λ)` of the term language is a finite sum of monomials
//! `c · β^n · e^{−iσθ}` with `θ = β mod T` (`T` a common period of every `e^{−iβτ}`, so
//! `e^{−iβτ} = e^{−iθτ}` exactly): `λ^k = i^k β^k`, `e^{−λτ} = e^{−iθτ}`,
//! `(1 − e^{−λτ})/λ = −i β^{−1}(1 − e^{−iθτ})`. An [`AxisSeries`] is such a sum with exact
//! rational-interval coefficients (canonical: like monomials merged, exact zeros dropped; the
//! exponentials with distinct σ are linearly independent, so a series is identically zero iff it
//! has no monomial when its coefficients are exact). Products, conjugates, real and imaginary
//! parts and θ-derivatives stay in the class.
//!
//! Scaled by its leading power `β^top`, a series becomes `Σ_m ε^m C_m(θ)` with `ε = 1/β`,
//! a polynomial in ε with trigonometric-polynomial coefficients, smooth on `[0, T] × [0, ε₀]`
//! including ε = 0 ([`Scaled`]); its interval evaluation encloses the exact value.

use rug::Rational;

use super::terms::{CharFn, Kernel, RatInterval};
use hopfcert_interval::{CRect, RealScalar};

/// A complex number known by rational-interval real and imaginary parts.
#[derive(Clone, Debug, PartialEq)]
pub struct CRat {
    pub re: RatInterval,
    pub im: RatInterval,
}

fn rz() -> RatInterval {
    RatInterval::point(Rational::new())
}
fn r_is_zero(q: &RatInterval) -> bool {
    q.lo == 0 && q.hi == 0
}
fn r_add(a: &RatInterval, b: &RatInterval) -> RatInterval {
    RatInterval {
        lo: Rational::from(&a.lo + &b.lo),
        hi: Rational::from(&a.hi + &b.hi),
    }
}
fn r_neg(a: &RatInterval) -> RatInterval {
    RatInterval {
        lo: Rational::from(-&a.hi),
        hi: Rational::from(-&a.lo),
    }
}
fn r_mul(a: &RatInterval, b: &RatInterval) -> RatInterval {
    if a.is_point() && b.is_point() {
        return RatInterval::point(Rational::from(&a.lo * &b.lo));
    }
    let p = [
        Rational::from(&a.lo * &b.lo),
        Rational::from(&a.lo * &b.hi),
        Rational::from(&a.hi * &b.lo),
        Rational::from(&a.hi * &b.hi),
    ];
    let lo = p.iter().min().cloned().unwrap_or_default();
    let hi = p.iter().max().cloned().unwrap_or_default();
    RatInterval { lo, hi }
}
fn r_scale(a: &RatInterval, q: &Rational) -> RatInterval {
    r_mul(a, &RatInterval::point(q.clone()))
}

impl CRat {
    /// Exactly the rational `re + i·im`.
    pub fn new(re: Rational, im: Rational) -> CRat {
        CRat {
            re: RatInterval::point(re),
            im: RatInterval::point(im),
        }
    }
    /// The real set `q`.
    pub fn real(q: RatInterval) -> CRat {
        CRat { re: q, im: rz() }
    }
    /// `true` iff the number is exactly 0.
    pub fn is_zero(&self) -> bool {
        r_is_zero(&self.re) && r_is_zero(&self.im)
    }
    fn add(&self, o: &CRat) -> CRat {
        CRat {
            re: r_add(&self.re, &o.re),
            im: r_add(&self.im, &o.im),
        }
    }
    fn neg(&self) -> CRat {
        CRat {
            re: r_neg(&self.re),
            im: r_neg(&self.im),
        }
    }
    fn mul(&self, o: &CRat) -> CRat {
        CRat {
            re: r_add(&r_mul(&self.re, &o.re), &r_neg(&r_mul(&self.im, &o.im))),
            im: r_add(&r_mul(&self.re, &o.im), &r_mul(&self.im, &o.re)),
        }
    }
    fn conj(&self) -> CRat {
        CRat {
            re: self.re.clone(),
            im: r_neg(&self.im),
        }
    }
    fn scale(&self, q: &Rational) -> CRat {
        CRat {
            re: r_scale(&self.re, q),
            im: r_scale(&self.im, q),
        }
    }
}

/// One monomial `c · β^n · e^{−iσθ}`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mono {
    pub n: i32,
    pub sigma: Rational,
    pub c: CRat,
}

/// A finite sum of monomials (canonical: sorted by `(n, σ)`, no two alike, none exactly 0).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct AxisSeries {
    pub monos: Vec<Mono>,
}

impl AxisSeries {
    fn canonical(mut v: Vec<Mono>) -> AxisSeries {
        v.sort_by(|a, b| a.n.cmp(&b.n).then_with(|| a.sigma.cmp(&b.sigma)));
        let mut out: Vec<Mono> = Vec::with_capacity(v.len());
        for m in v {
            match out.last_mut() {
                Some(l) if l.n == m.n && l.sigma == m.sigma => l.c = l.c.add(&m.c),
                _ => out.push(m),
            }
        }
        out.retain(|m| !m.c.is_zero());
        AxisSeries { monos: out }
    }
    /// The single monomial `c β^n e^{−iσθ}`.
    pub fn mono(c: CRat, n: i32, sigma: Rational) -> AxisSeries {
        AxisSeries::canonical(vec![Mono { n, sigma, c }])
    }
    /// Exactly the constant `c`.
    pub fn constant(c: CRat) -> AxisSeries {
        AxisSeries::mono(c, 0, Rational::new())
    }
    /// `true` iff the series has no monomial (identically 0 when its coefficients are exact).
    pub fn is_empty(&self) -> bool {
        self.monos.is_empty()
    }
    /// The sum.
    pub fn add(&self, o: &AxisSeries) -> AxisSeries {
        AxisSeries::canonical(self.monos.iter().chain(o.monos.iter()).cloned().collect())
    }
    /// The negation.
    pub fn neg(&self) -> AxisSeries {
        AxisSeries::canonical(
            self.monos
                .iter()
                .map(|m| Mono {
                    n: m.n,
                    sigma: m.sigma.clone(),
                    c: m.c.neg(),
                })
                .collect(),
        )
    }
    /// The difference.
    pub fn sub(&self, o: &AxisSeries) -> AxisSeries {
        self.add(&o.neg())
    }
    /// The product (encloses the exact product of every choice of coefficients).
    pub fn mul(&self, o: &AxisSeries) -> AxisSeries {
        let mut v = Vec::with_capacity(self.monos.len() * o.monos.len());
        for a in &self.monos {
            for b in &o.monos {
                v.push(Mono {
                    n: a.n + b.n,
                    sigma: Rational::from(&a.sigma + &b.sigma),
                    c: a.c.mul(&b.c),
                });
            }
        }
        AxisSeries::canonical(v)
    }
    /// The complex conjugate (θ and β real): `conj(c β^n e^{−iσθ}) = c̄ β^n e^{+iσθ}`.
    pub fn conj(&self) -> AxisSeries {
        AxisSeries::canonical(
            self.monos
                .iter()
                .map(|m| Mono {
                    n: m.n,
                    sigma: Rational::from(-&m.sigma),
                    c: m.c.conj(),
                })
                .collect(),
        )
    }
    fn scale(&self, q: &Rational) -> AxisSeries {
        AxisSeries::canonical(
            self.monos
                .iter()
                .map(|m| Mono {
                    n: m.n,
                    sigma: m.sigma.clone(),
                    c: m.c.scale(q),
                })
                .collect(),
        )
    }
    /// The real part `(z + z̄)/2`.
    pub fn re_part(&self) -> AxisSeries {
        self.add(&self.conj()).scale(&Rational::from((1, 2)))
    }
    /// The imaginary part `(z − z̄)/(2i)`.
    pub fn im_part(&self) -> AxisSeries {
        // (z − z̄)/(2i) = −(i/2)(z − z̄)
        let c = AxisSeries::constant(CRat::new(Rational::new(), Rational::from((-1, 2))));
        self.sub(&self.conj()).mul(&c)
    }
    /// `∂/∂θ` at fixed β: `∂θ e^{−iσθ} = −iσ e^{−iσθ}`.
    pub fn d_theta(&self) -> AxisSeries {
        AxisSeries::canonical(
            self.monos
                .iter()
                .map(|m| Mono {
                    n: m.n,
                    sigma: m.sigma.clone(),
                    c: m.c
                        .mul(&CRat::new(Rational::new(), Rational::from(-&m.sigma))),
                })
                .collect(),
        )
    }
    /// The highest power of β with a monomial (`None` for the empty series).
    pub fn top(&self) -> Option<i32> {
        self.monos.iter().map(|m| m.n).max()
    }
    /// Every distinct σ (the θ-frequencies).
    pub fn sigmas(&self) -> Vec<Rational> {
        let mut s: Vec<Rational> = self.monos.iter().map(|m| m.sigma.clone()).collect();
        s.sort();
        s.dedup();
        s
    }
    /// `β^{−top} · self` as a polynomial in `ε = 1/β` (`None` for the empty series).
    pub fn scaled(&self) -> Option<Scaled> {
        let top = self.top()?;
        let deg = self.monos.iter().map(|m| top - m.n).max().unwrap_or(0) as usize;
        let mut coeffs: Vec<Vec<(Rational, CRat)>> = vec![Vec::new(); deg + 1];
        for m in &self.monos {
            coeffs[(top - m.n) as usize].push((m.sigma.clone(), m.c.clone()));
        }
        Some(Scaled { top, coeffs })
    }
}

/// `β^{−top} · S(β, θ) = Σ_m ε^m C_m(θ)`, `C_m(θ) = Σ (σ, c) c e^{−iσθ}`, exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct Scaled {
    /// The leading power of β that was divided out.
    pub top: i32,
    /// `coeffs[m]`: the trigonometric coefficient of `ε^m`.
    pub coeffs: Vec<Vec<(Rational, CRat)>>,
}

impl Scaled {
    /// `d/dβ` of `S(θ = β − kT, ε = 1/β)` written again in the scaled form of `S`:
    /// `∂θ − ε² ∂ε`, i.e. the coefficient of `ε^m` is `C_m′ − (m − 1) C_{m−1}`. Its zeros along
    /// `β ↦ (β mod T, 1/β)` are the critical points of `β ↦ β^{−top} S`.
    pub fn line_derivative(&self) -> Scaled {
        let d = self.coeffs.len();
        let mut out: Vec<Vec<(Rational, CRat)>> = vec![Vec::new(); d + 1];
        for (m, c) in self.coeffs.iter().enumerate() {
            for (s, z) in c {
                out[m].push((
                    s.clone(),
                    z.mul(&CRat::new(Rational::new(), Rational::from(-s))),
                ));
                if m >= 1 {
                    out[m + 1].push((s.clone(), z.scale(&Rational::from(-(m as i64)))));
                }
            }
        }
        Scaled {
            top: self.top,
            coeffs: out.into_iter().map(merge).collect(),
        }
    }
    /// `∂/∂θ` at fixed ε.
    pub fn d_theta(&self) -> Scaled {
        Scaled {
            top: self.top,
            coeffs: self
                .coeffs
                .iter()
                .map(|c| {
                    merge(
                        c.iter()
                            .map(|(s, z)| {
                                (
                                    s.clone(),
                                    z.mul(&CRat::new(Rational::new(), Rational::from(-s))),
                                )
                            })
                            .collect(),
                    )
                })
                .collect(),
        }
    }
    /// The limit function `C_0(θ)` alone (ε = 0).
    pub fn limit(&self) -> Scaled {
        Scaled {
            top: self.top,
            coeffs: self.coeffs.iter().take(1).cloned().collect(),
        }
    }
    /// Converts the exact data to `R` at `prec` bits (outward rounded), for evaluation.
    pub fn compile<R: RealScalar>(&self, prec: u32) -> CompiledScaled<R> {
        CompiledScaled {
            coeffs: self
                .coeffs
                .iter()
                .map(|c| {
                    c.iter()
                        .map(|(s, z)| {
                            (
                                R::from_rational(s, prec),
                                R::from_rat(&z.re, prec),
                                R::from_rat(&z.im, prec),
                                *s == 0,
                            )
                        })
                        .collect()
                })
                .collect(),
            prec,
        }
    }
}

fn merge(v: Vec<(Rational, CRat)>) -> Vec<(Rational, CRat)> {
    let s = AxisSeries::canonical(
        v.into_iter()
            .map(|(sigma, c)| Mono { n: 0, sigma, c })
            .collect(),
    );
    s.monos.into_iter().map(|m| (m.sigma, m.c)).collect()
}

/// A [`Scaled`] series with its data rounded outward to `R`.
#[derive(Clone, Debug)]
pub struct CompiledScaled<R> {
    /// per power of ε: `(σ, Re c, Im c, σ == 0)`
    coeffs: Vec<Vec<(R, R, R, bool)>>,
    prec: u32,
}

impl<R: RealScalar> CompiledScaled<R> {
    /// Contains `Σ_m ε^m C_m(θ)` for every θ in `theta` and ε in `eps` (ε ≥ 0 is not required).
    pub fn eval(&self, theta: &R, eps: &R) -> CRect<R> {
        let p = self.prec;
        let mut acc = CRect::new(R::zero(p), R::zero(p));
        for c in self.coeffs.iter().rev() {
            acc = CRect::new(acc.re.mul_ref(eps), acc.im.mul_ref(eps));
            for (s, a, b, zero) in c {
                if *zero {
                    acc = CRect::new(acc.re.add_ref(a), acc.im.add_ref(b));
                    continue;
                }
                // (a + ib)(cos σθ − i sin σθ)
                let (sn, cs) = s.mul_ref(theta).sin_cos();
                let re = a.mul_ref(&cs) + b.mul_ref(&sn);
                let im = b.mul_ref(&cs) - a.mul_ref(&sn);
                acc = CRect::new(acc.re.add_ref(&re), acc.im.add_ref(&im));
            }
        }
        acc
    }
}

/// The value of one term's kernel factor and its λ-derivative on the axis; `None` for a delay
/// ranging over a proper interval (no exact series).
fn kernel_on_axis(k: &Kernel) -> Option<(AxisSeries, AxisSeries)> {
    let one = AxisSeries::constant(CRat::new(Rational::from(1), Rational::new()));
    // 1/λ = −i β^{−1}
    let inv_lam = AxisSeries::mono(
        CRat::new(Rational::new(), Rational::from(-1)),
        -1,
        Rational::new(),
    );
    let point = |t: &RatInterval| (t.lo == t.hi).then(|| t.lo.clone());
    let k = match k {
        Kernel::ExpOver { tau } => Kernel::Exp { tau: point(tau)? },
        Kernel::PhiOver { tau } => Kernel::Phi { tau: point(tau)? },
        other => other.clone(),
    };
    Some(match &k {
        Kernel::One => (one, AxisSeries::default()),
        Kernel::Exp { tau } => {
            let e = AxisSeries::mono(
                CRat::new(Rational::from(1), Rational::new()),
                0,
                tau.clone(),
            );
            let d = e.scale(&Rational::from(-tau));
            (e, d)
        }
        Kernel::Phi { tau } => {
            let e = AxisSeries::mono(
                CRat::new(Rational::from(1), Rational::new()),
                0,
                tau.clone(),
            );
            let phi = one.sub(&e).mul(&inv_lam);
            // Φ′ = (τE − Φ)/λ
            let d = e.scale(tau).sub(&phi).mul(&inv_lam);
            (phi, d)
        }
        Kernel::ExpOver { .. } | Kernel::PhiOver { .. } => return None,
    })
}

/// `(λ^k, k λ^{k−1})` on the axis.
fn power_on_axis(k: u32) -> (AxisSeries, AxisSeries) {
    // λ^k = i^k β^k
    let ik = |k: u32| match k % 4 {
        0 => CRat::new(Rational::from(1), Rational::new()),
        1 => CRat::new(Rational::new(), Rational::from(1)),
        2 => CRat::new(Rational::from(-1), Rational::new()),
        _ => CRat::new(Rational::new(), Rational::from(-1)),
    };
    let p = AxisSeries::mono(ik(k), k as i32, Rational::new());
    let d = if k == 0 {
        AxisSeries::default()
    } else {
        AxisSeries::mono(ik(k - 1), k as i32 - 1, Rational::new()).scale(&Rational::from(k))
    };
    (p, d)
}

/// `(F(iβ), F_λ(iβ))` as exact series for a function `f` free of α (each term's coefficient
/// polynomial is read at its constant part `coeff[0]`; use it on the parts Q and R of
/// `P = Q + αR`). Exact identities for every β > 0 with `θ ≡ β (mod T)`, provided every delay
/// divides T. `None` if a delay ranges over a proper interval.
pub fn on_axis(f: &CharFn) -> Option<(AxisSeries, AxisSeries)> {
    let mut v = AxisSeries::default();
    let mut d = AxisSeries::default();
    for t in &f.terms {
        let Some(c) = t.coeff.first() else { continue };
        let c = AxisSeries::constant(CRat::real(c.clone()));
        let (pk, dpk) = power_on_axis(t.power);
        let (kv, dk) = kernel_on_axis(&t.kernel)?;
        v = v.add(&c.mul(&pk).mul(&kv));
        d = d.add(&c.mul(&dpk.mul(&kv).add(&pk.mul(&dk))));
    }
    Some((v, d))
}

/// The functions of the tail proof for `P = Q + αR` on `λ = iβ`, as exact series:
/// `g = Im(Q R̄)` (every critical point is a zero), `a = Re(Q R̄)` (`α = −a/|R|²` at a zero of g
/// with R ≠ 0), `q = Q`, and `d = Re(−R · conj(Q_λ|R|² − a R_λ))`, which at a critical point
/// equals `|R|²·|P_λ|²·Re(dλ/dα)` with `dλ/dα = −P_α/P_λ` (so has its sign).
#[derive(Clone, Debug, PartialEq)]
pub struct TailFunctions {
    pub g: AxisSeries,
    pub a: AxisSeries,
    pub q: AxisSeries,
    pub d: AxisSeries,
}

/// Builds [`TailFunctions`] from the parts Q and R (exact); `None` if a delay ranges over a
/// proper interval.
pub fn tail_functions(q: &CharFn, r: &CharFn) -> Option<TailFunctions> {
    let (qv, q1) = on_axis(q)?;
    let (rv, r1) = on_axis(r)?;
    let qr = qv.mul(&rv.conj());
    let g = qr.im_part();
    let a = qr.re_part();
    let n = rv.mul(&rv.conj()).re_part();
    let pl = q1.mul(&n).sub(&a.mul(&r1));
    let d = rv.mul(&pl.conj()).re_part().neg();
    Some(TailFunctions { g, a, q: qv, d })
}

/// The largest `g > 0` of which every delay (τ of an `Exp` or `Phi` kernel, τ > 0) is an integer
/// multiple, exactly (`None` without a positive delay, or if a delay ranges over an interval).
/// The common period is `T = 2π/g`.
pub fn delay_gcd(f: &CharFn) -> Option<Rational> {
    if f.has_interval_delays() {
        return None;
    }
    let mut g: Option<Rational> = None;
    for t in &f.terms {
        let tau = match &t.kernel {
            Kernel::Exp { tau } | Kernel::Phi { tau } if *tau > 0 => tau.clone(),
            _ => continue,
        };
        g = Some(match g {
            None => tau,
            Some(x) => rat_gcd(&x, &tau),
        });
    }
    g
}

fn rat_gcd(a: &Rational, b: &Rational) -> Rational {
    // gcd(p1/q1, p2/q2) = gcd(p1 q2, p2 q1)/(q1 q2)
    let (p1, q1) = (a.numer().clone(), a.denom().clone());
    let (p2, q2) = (b.numer().clone(), b.denom().clone());
    let n = rug::Integer::from(&p1 * &q2).gcd(&rug::Integer::from(&p2 * &q1));
    Rational::from((n, rug::Integer::from(&q1 * &q2)))
}
