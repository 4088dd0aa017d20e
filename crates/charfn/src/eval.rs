//! Evaluation of characteristic functions, generic over `ComplexScalar`.
//!
//! `CharFn::eval` / `eval_jet` convert the exact coefficients at the precision of λ and evaluate;
//! `CharFn::compile` does the conversion once, for loops that evaluate many times.

use rug::Rational;

use super::terms::{CharFn, Kernel, RatInterval, Term};
use hopfcert_interval::{phi_derivs, ComplexScalar, Jet, RealScalar};

/// A characteristic function with its exact data converted (outward rounded) to the real type
/// `R` at one precision. Evaluations enclose the exact P for all parameters in their sets.
#[derive(Clone, Debug)]
pub struct Compiled<R> {
    prec: u32,
    terms: Vec<CTerm<R>>,
    /// distinct non-trivial kernels (each evaluated once per call)
    kernels: Vec<CKernel<R>>,
    max_power: u32,
}

#[derive(Clone, Debug)]
struct CTerm<R> {
    /// c(α) coefficients, c′(α) coefficients (m·c_m), c″(α) coefficients (m(m−1)·c_m)
    c0: Vec<R>,
    c1: Vec<R>,
    c2: Vec<R>,
    power: u32,
    /// index into `Compiled::kernels`; `None` for the kernel 1
    kernel: Option<usize>,
}

#[derive(Clone, Debug)]
enum CKernel<R> {
    One,
    Exp(R),
    Phi(R),
}

fn rat_times(q: &RatInterval, m: u32) -> RatInterval {
    let f = Rational::from(m);
    RatInterval {
        lo: Rational::from(&q.lo * &f),
        hi: Rational::from(&q.hi * &f),
    }
}

/// Horner: contains Σ c[m] α^m for all α in `alpha` (0 for an empty list).
fn horner<R: RealScalar>(c: &[R], alpha: &R, prec: u32) -> Option<R> {
    let (last, rest) = c.split_last()?;
    let mut s = last.clone();
    for cm in rest.iter().rev() {
        s = s.mul_ref(alpha).add_ref(cm);
    }
    let _ = prec;
    Some(s)
}

impl CharFn {
    /// Converts the exact data to `R` at `prec` bits (outward rounded), for repeated evaluation.
    pub fn compile<R: RealScalar>(&self, prec: u32) -> Compiled<R> {
        let mut exact: Vec<Kernel> = Vec::new();
        let mut kernels: Vec<CKernel<R>> = Vec::new();
        let mut kernel_index = |k: &Kernel| -> Option<usize> {
            if matches!(k, Kernel::One) {
                return None;
            }
            if let Some(i) = exact.iter().position(|e| e == k) {
                return Some(i);
            }
            exact.push(k.clone());
            kernels.push(match k {
                Kernel::Exp { tau } => CKernel::Exp(R::from_rational(tau, prec)),
                Kernel::Phi { tau } => CKernel::Phi(R::from_rational(tau, prec)),
                // an interval delay: every kernel formula below is a product of enclosures,
                // so it holds for every τ of the interval
                Kernel::ExpOver { tau } => CKernel::Exp(R::from_rat(tau, prec)),
                Kernel::PhiOver { tau } => CKernel::Phi(R::from_rat(tau, prec)),
                Kernel::One => CKernel::One,
            });
            Some(exact.len() - 1)
        };
        let terms: Vec<CTerm<R>> = self
            .terms
            .iter()
            .map(|t| {
                let conv = |v: Vec<RatInterval>| -> Vec<R> {
                    v.iter().map(|q| R::from_rat(q, prec)).collect()
                };
                let c0 = conv(t.coeff.clone());
                let c1 = conv(
                    t.coeff
                        .iter()
                        .enumerate()
                        .skip(1)
                        .map(|(m, q)| rat_times(q, m as u32))
                        .collect(),
                );
                let c2 = conv(
                    t.coeff
                        .iter()
                        .enumerate()
                        .skip(2)
                        .map(|(m, q)| rat_times(q, (m * (m - 1)) as u32))
                        .collect(),
                );
                let kernel = kernel_index(&t.kernel);
                CTerm {
                    c0,
                    c1,
                    c2,
                    power: t.power,
                    kernel,
                }
            })
            .collect();
        let max_power = terms.iter().map(|t| t.power).max().unwrap_or(0);
        Compiled {
            prec,
            terms,
            kernels,
            max_power,
        }
    }

    /// Contains `P(α, λ)` for every α in `alpha` and λ in `lambda` (for rigorous `C`); the data
    /// are rounded outward at the precision of `lambda`.
    pub fn eval<C: ComplexScalar>(&self, alpha: &C::Real, lambda: &C) -> C {
        self.compile::<C::Real>(lambda.prec()).eval(alpha, lambda)
    }

    /// Contains the jet (P and its partial derivatives in λ and α up to order 2) for every α in
    /// `alpha` and λ in `lambda` (for rigorous `C`).
    pub fn eval_jet<C: ComplexScalar>(&self, alpha: &C::Real, lambda: &C) -> Jet<C> {
        self.compile::<C::Real>(lambda.prec())
            .eval_jet(alpha, lambda)
    }
}

impl<R: RealScalar> Compiled<R> {
    /// The precision (bits) the data were rounded at.
    pub fn prec(&self) -> u32 {
        self.prec
    }

    /// Kernel value and derivatives `K, K′, K″` at λ (only up to `k`), each an enclosure.
    fn kernel<C: ComplexScalar<Real = R>>(kern: &CKernel<R>, lambda: &C, k: usize) -> Vec<C> {
        let p = lambda.prec();
        match kern {
            CKernel::One => {
                let mut v = vec![C::one(p)];
                v.extend((0..k).map(|_| C::zero(p)));
                v
            }
            CKernel::Exp(tau) => {
                // E = e^{−λτ}, E′ = −τE, E″ = τ²E
                let e = (-lambda.scale(tau)).exp();
                let mut v = vec![e.clone()];
                if k >= 1 {
                    v.push(-e.scale(tau));
                }
                if k >= 2 {
                    v.push(e.scale(&tau.sqr()));
                }
                v
            }
            CKernel::Phi(tau) => {
                // K = τφ(λτ), K′ = τ²φ′(λτ), K″ = τ³φ″(λτ)
                let d = phi_derivs(&lambda.scale(tau), k);
                let mut f = tau.clone();
                d.into_iter()
                    .map(|x| {
                        let y = x.scale(&f);
                        f = f.mul_ref(tau);
                        y
                    })
                    .collect()
            }
        }
    }

    /// `[1, λ, λ², …, λ^n]`, each an enclosure (products in sequence).
    fn powers<C: ComplexScalar<Real = R>>(lambda: &C, n: u32, p: u32) -> Vec<C> {
        let mut v = Vec::with_capacity(n as usize + 1);
        v.push(C::one(p));
        for j in 1..=n as usize {
            let next = if j == 1 {
                lambda.clone()
            } else {
                v[j - 1].mul_ref(lambda)
            };
            v.push(next);
        }
        v
    }

    /// Contains `P(α, λ)` for every α in `alpha`, λ in `lambda`.
    pub fn eval<C: ComplexScalar<Real = R>>(&self, alpha: &R, lambda: &C) -> C {
        let p = self.prec.max(lambda.prec());
        let pw = Self::powers(lambda, self.max_power, p);
        let kv: Vec<C> = self
            .kernels
            .iter()
            .map(|k| Self::kernel(k, lambda, 0).swap_remove(0))
            .collect();
        let mut sum = C::zero(p);
        for t in &self.terms {
            let Some(c) = horner(&t.c0, alpha, p) else {
                continue;
            };
            let k = t.power as usize;
            sum = match (t.kernel, k) {
                (None, 0) => sum.add_real(&c),
                (None, _) => sum + pw[k].scale(&c),
                (Some(i), 0) => sum + kv[i].scale(&c),
                (Some(i), _) => sum + pw[k].mul_ref(&kv[i]).scale(&c),
            };
        }
        sum
    }

    /// Contains the jet of P at every α in `alpha`, λ in `lambda`.
    pub fn eval_jet<C: ComplexScalar<Real = R>>(&self, alpha: &R, lambda: &C) -> Jet<C> {
        let p = self.prec.max(lambda.prec());
        let pw = Self::powers(lambda, self.max_power, p);
        let kd: Vec<Vec<C>> = self
            .kernels
            .iter()
            .map(|k| Self::kernel(k, lambda, 2))
            .collect();
        let mut jet = Jet::<C>::zero(p);
        for t in &self.terms {
            let Some(c) = horner(&t.c0, alpha, p) else {
                continue;
            };
            let ca = horner(&t.c1, alpha, p);
            let caa = horner(&t.c2, alpha, p);
            let k = t.power as usize;
            let kr = |m: usize| R::from_i64(m as i64, p);
            // g = λ^k K, g′ = kλ^{k−1}K + λ^k K′, g″ = k(k−1)λ^{k−2}K + 2kλ^{k−1}K′ + λ^k K″
            let (g, g1, g2) = match (t.kernel, k) {
                (None, 0) => {
                    // a constant c(α): only the real parts of v, d_a, d_aa change
                    jet.v = jet.v.add_real(&c);
                    if let Some(ca) = ca {
                        jet.d_a = jet.d_a.add_real(&ca);
                    }
                    if let Some(caa) = caa {
                        jet.d_aa = jet.d_aa.add_real(&caa);
                    }
                    continue;
                }
                (None, _) => {
                    let g2 = if k >= 2 {
                        pw[k - 2].scale(&kr(k * (k - 1)))
                    } else {
                        C::zero(p)
                    };
                    (pw[k].clone(), pw[k - 1].scale(&kr(k)), g2)
                }
                (Some(i), 0) => (kd[i][0].clone(), kd[i][1].clone(), kd[i][2].clone()),
                (Some(i), _) => {
                    let d = &kd[i];
                    let g = pw[k].mul_ref(&d[0]);
                    let g1 = pw[k - 1].scale(&kr(k)).mul_ref(&d[0]) + pw[k].mul_ref(&d[1]);
                    let mut g2 = pw[k - 1].scale(&kr(2 * k)).mul_ref(&d[1]) + pw[k].mul_ref(&d[2]);
                    if k >= 2 {
                        g2 = g2 + pw[k - 2].scale(&kr(k * (k - 1))).mul_ref(&d[0]);
                    }
                    (g, g1, g2)
                }
            };
            jet.v = jet.v + g.scale(&c);
            jet.d_l = jet.d_l + g1.scale(&c);
            jet.d_ll = jet.d_ll + g2.scale(&c);
            if let Some(ca) = ca {
                jet.d_a = jet.d_a + g.scale(&ca);
                jet.d_la = jet.d_la + g1.scale(&ca);
            }
            if let Some(caa) = caa {
                jet.d_aa = jet.d_aa + g.scale(&caa);
            }
        }
        jet
    }
}

/// Growth data of a characteristic function for a-priori root bounds: the highest power of λ
/// among terms of each kernel (ignoring terms whose coefficient polynomial is exactly zero).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DegreeInfo {
    /// Highest power of λ among kernel-`One` terms.
    pub one: Option<u32>,
    /// Highest power of λ among `Exp` terms.
    pub exp: Option<u32>,
    /// Highest power of λ among `Phi` terms (`Phi` decays like 1/λ for Re λ ≥ 0).
    pub phi: Option<u32>,
}

/// How the principal (highest-power) part of P behaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Principal {
    /// The highest power of λ occurs only in `One` terms (and `Phi` terms are at most as high,
    /// so they are dominated): retarded.
    Retarded,
    /// An `Exp` term has the same highest power as the `One` terms: neutral.
    Neutral,
    /// An `Exp` or `Phi` term has a higher power than every `One` term (advanced, or no
    /// polynomial part): the a-priori bounds of this project do not apply.
    Other,
}

impl DegreeInfo {
    /// Classifies the principal part (from the powers only; whether a neutral difference
    /// operator is stable is a separate question about the coefficients).
    pub fn principal(&self) -> Principal {
        let Some(n) = self.one else {
            return Principal::Other;
        };
        if let Some(e) = self.exp {
            if e > n {
                return Principal::Other;
            }
            if e == n {
                return Principal::Neutral;
            }
        }
        if let Some(f) = self.phi {
            if f > n + 1 {
                return Principal::Other;
            }
        }
        Principal::Retarded
    }
}

fn is_zero_poly(c: &[RatInterval]) -> bool {
    c.iter().all(|q| q.lo == 0 && q.hi == 0)
}

impl CharFn {
    /// `true` iff every coefficient polynomial has degree ≤ 1 in α (exact check), i.e.
    /// `P = Q(λ) + α R(λ)`.
    pub fn is_affine_in_alpha(&self) -> bool {
        self.terms
            .iter()
            .all(|t| t.coeff.len() <= 2 || is_zero_poly(&t.coeff[2..]))
    }

    /// `Some((Q, R))` with `P(α, λ) = Q(λ) + α R(λ)` exactly (terms with zero coefficient
    /// dropped) when P is affine in α; `None` otherwise.
    pub fn split_affine(&self) -> Option<(CharFn, CharFn)> {
        if !self.is_affine_in_alpha() {
            return None;
        }
        let mut q = CharFn::default();
        let mut r = CharFn::default();
        for t in &self.terms {
            if let Some(c0) = t.coeff.first() {
                if !(c0.lo == 0 && c0.hi == 0) {
                    q.terms.push(Term {
                        coeff: vec![c0.clone()],
                        power: t.power,
                        kernel: t.kernel.clone(),
                    });
                }
            }
            if let Some(c1) = t.coeff.get(1) {
                if !(c1.lo == 0 && c1.hi == 0) {
                    r.terms.push(Term {
                        coeff: vec![c1.clone()],
                        power: t.power,
                        kernel: t.kernel.clone(),
                    });
                }
            }
        }
        Some((q, r))
    }

    /// The highest power of λ per kernel kind (terms with an exactly zero coefficient ignored).
    pub fn degree_info(&self) -> DegreeInfo {
        let mut d = DegreeInfo {
            one: None,
            exp: None,
            phi: None,
        };
        for t in &self.terms {
            if is_zero_poly(&t.coeff) {
                continue;
            }
            let slot = match t.kernel {
                Kernel::One => &mut d.one,
                Kernel::Exp { .. } | Kernel::ExpOver { .. } => &mut d.exp,
                Kernel::Phi { .. } | Kernel::PhiOver { .. } => &mut d.phi,
            };
            *slot = Some(slot.map_or(t.power, |x: u32| x.max(t.power)));
        }
        d
    }

    /// The largest delay τ among the kernels (0 if there is none; an interval delay counts
    /// with its upper end).
    pub fn max_delay(&self) -> Rational {
        let mut m = Rational::new();
        for t in &self.terms {
            let tau = t.kernel.tau_sup();
            if tau > m {
                m = tau;
            }
        }
        m
    }

    /// `true` iff some kernel's delay ranges over an interval (built for a chart cell): the
    /// point-only stages (critical sets, tails) refuse such functions.
    pub fn has_interval_delays(&self) -> bool {
        self.terms.iter().any(|t| t.kernel.is_over())
    }
}
