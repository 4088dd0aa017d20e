//! The principal part of a characteristic function: retarded or neutral, and whether the
//! difference operator of a neutral equation is strongly stable.

use super::{add, exact_string, neg};
use hopfcert_charfn::{CharFn, Kernel, RatInterval, Term};
use rug::Rational;

/// The terms of highest effective λ-degree `d` (a `phi` kernel counts one less than its power):
/// `λ^d (c0 + Σ_k c_k e^{−λ τ_k})`, with the delayed coefficients summed per delay `τ_k > 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct PrincipalPart {
    pub degree: i64,
    /// The non-delayed coefficient (an enclosure when built from enclosures).
    pub c0: RatInterval,
    /// `(τ_k, c_k)`, τ_k > 0 distinct, in order of first appearance.
    pub delayed: Vec<(Rational, RatInterval)>,
}

/// Upper bound of |x| over a rational interval.
pub fn mag(x: &RatInterval) -> Rational {
    let a = Rational::from(x.lo.abs_ref());
    let b = Rational::from(x.hi.abs_ref());
    if a > b {
        a
    } else {
        b
    }
}

/// Lower bound of |x| over a rational interval (0 if it contains 0).
pub fn mig(x: &RatInterval) -> Rational {
    if x.lo <= 0 && x.hi >= 0 {
        Rational::new()
    } else {
        let a = Rational::from(x.lo.abs_ref());
        let b = Rational::from(x.hi.abs_ref());
        if a < b {
            a
        } else {
            b
        }
    }
}

impl PrincipalPart {
    /// True if some delayed coefficient may be non-zero: the equation is of neutral type.
    pub fn is_neutral(&self) -> bool {
        self.delayed.iter().any(|(_, c)| !(c.lo == 0 && c.hi == 0))
    }

    /// An upper bound of `Σ_k |c_k|` over the delayed principal coefficients.
    pub fn delayed_mag_sum(&self) -> Rational {
        self.delayed
            .iter()
            .map(|(_, c)| mag(c))
            .fold(Rational::new(), |acc, x| acc + x)
    }

    /// `Ok` if `c0 ≠ 0` and `Σ|c_k| < |c0|` for every coefficient in the enclosures: the difference
    /// operator is then strongly stable (Hale), so for some ε > 0 no root chain accumulates in
    /// Re λ ≥ −ε. Otherwise an explanation (the condition is sufficient, not necessary).
    pub fn check_stable(&self) -> Result<(), PrincipalError> {
        let degree = self.degree;
        let m0 = mig(&self.c0);
        if m0 == 0 {
            return Err(PrincipalError::NoUndelayedPart { degree });
        }
        let s = self.delayed_mag_sum();
        if s >= m0 {
            return Err(PrincipalError::NotStronglyStable {
                degree,
                delayed: exact_string(&s),
                undelayed: exact_string(&m0),
            });
        }
        Ok(())
    }
}

/// Why a characteristic function has no usable principal part, or its difference operator is
/// not proven strongly stable.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PrincipalError {
    #[error("the characteristic function is identically zero")]
    Zero,
    #[error(
        "the coefficient of the highest power λ^{degree} depends on α; hopfcert needs it constant \
         (so that the type — retarded or neutral — and the difference operator do not change with α)"
    )]
    DependsOnAlpha { degree: i64 },
    #[error(
        "the highest power λ^{degree} has no non-delayed part (advanced type, or its coefficient may vanish): \
         the equation must be retarded or neutral"
    )]
    NoUndelayedPart { degree: i64 },
    #[error(
        "the difference operator is not strongly stable: for the λ^{degree} terms, Σ|c_k| over the delayed parts = {delayed} ≥ |c0| = {undelayed} \
         (neutral equations need Σ|c_k| < |c0|, e.g. |gamma| < 1)"
    )]
    NotStronglyStable {
        degree: i64,
        delayed: String,
        undelayed: String,
    },
}

/// The principal part of `f`; an error if `f` has no terms or a principal coefficient depends on α
/// (then the type could change with α, which hopfcert does not handle).
pub fn principal_part(f: &CharFn) -> Result<PrincipalPart, PrincipalError> {
    let eff = |t: &Term| -> i64 {
        t.power as i64
            - if matches!(t.kernel, Kernel::Phi { .. } | Kernel::PhiOver { .. }) {
                1
            } else {
                0
            }
    };
    let Some(degree) = f.terms.iter().map(eff).max() else {
        return Err(PrincipalError::Zero);
    };
    let mut c0 = RatInterval::point(Rational::new());
    let mut delayed: Vec<(Rational, RatInterval)> = Vec::new();
    let put = |delayed: &mut Vec<(Rational, RatInterval)>,
               tau: &Rational,
               c: RatInterval,
               c0: &mut RatInterval| {
        if *tau == 0 {
            *c0 = add(c0, &c);
            return;
        }
        match delayed.iter_mut().find(|(t, _)| t == tau) {
            Some(e) => e.1 = add(&e.1, &c),
            None => delayed.push((tau.clone(), c)),
        }
    };
    for t in f.terms.iter().filter(|t| eff(t) == degree) {
        if t.coeff.len() > 1 {
            return Err(PrincipalError::DependsOnAlpha { degree });
        }
        // an empty coefficient list is the zero polynomial: nothing to add
        let Some(c) = t.coeff.first().cloned() else {
            continue;
        };
        match &t.kernel {
            Kernel::One => c0 = add(&c0, &c),
            Kernel::Exp { tau } => put(&mut delayed, tau, c, &mut c0),
            Kernel::Phi { tau } => {
                // λ^d (1 − e^{−λτ}) c
                c0 = add(&c0, &c);
                put(&mut delayed, tau, neg(&c), &mut c0);
            }
            // a delay over an interval: its own entry (never merged with another delay's
            // coefficient, which could cancel), listed at the interval's upper end
            Kernel::ExpOver { tau } => delayed.push((tau.hi.clone(), c)),
            Kernel::PhiOver { tau } => {
                c0 = add(&c0, &c);
                delayed.push((tau.hi.clone(), neg(&c)));
            }
        }
    }
    Ok(PrincipalPart {
        degree,
        c0,
        delayed,
    })
}
