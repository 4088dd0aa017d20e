//! The characteristic functions of the three contract kinds (contract §2.1), written in the
//! term language, each entire in λ (no spurious root at 0).
//!
//! Coefficients are exact rational intervals (a_j may be an enclosure of an irrational μ_j);
//! delays are exact rationals because kernels carry exact τ.

use rug::Rational;

use super::terms::{CharFn, Kernel, RatInterval, Term};

fn rat(n: i64) -> RatInterval {
    RatInterval::point(Rational::from(n))
}

fn zero() -> RatInterval {
    rat(0)
}

fn neg(q: &RatInterval) -> RatInterval {
    RatInterval {
        lo: Rational::from(-&q.hi),
        hi: Rational::from(-&q.lo),
    }
}

fn term(coeff: Vec<RatInterval>, power: u32, kernel: Kernel) -> Term {
    Term {
        coeff,
        power,
        kernel,
    }
}

/// `P(α, λ) = λ + a_j + α b (1 − e^{−λτ})/λ` exactly (distributed kind).
pub fn distributed(a_j: &RatInterval, b: &RatInterval, tau: &Rational) -> CharFn {
    CharFn {
        terms: vec![
            term(vec![rat(1)], 1, Kernel::One),
            term(vec![a_j.clone()], 0, Kernel::One),
            term(vec![zero(), b.clone()], 0, Kernel::Phi { tau: tau.clone() }),
        ],
    }
}

/// `P(α, λ) = λ + γ(e^{−λτ1} − 1) + a_j + α b (1 − e^{−λτ2})/λ` exactly (pseudoneutral kind).
pub fn pseudoneutral(
    a_j: &RatInterval,
    b: &RatInterval,
    gamma: &RatInterval,
    tau1: &Rational,
    tau2: &Rational,
) -> CharFn {
    CharFn {
        terms: vec![
            term(vec![rat(1)], 1, Kernel::One),
            term(vec![gamma.clone()], 0, Kernel::Exp { tau: tau1.clone() }),
            term(vec![neg(gamma)], 0, Kernel::One),
            term(vec![a_j.clone()], 0, Kernel::One),
            term(
                vec![zero(), b.clone()],
                0,
                Kernel::Phi { tau: tau2.clone() },
            ),
        ],
    }
}

/// `P(α, λ) = λ(1 − γ e^{−λτ1}) + a_j + α b (1 − e^{−λτ2})/λ` exactly (neutral kind).
pub fn neutral(
    a_j: &RatInterval,
    b: &RatInterval,
    gamma: &RatInterval,
    tau1: &Rational,
    tau2: &Rational,
) -> CharFn {
    CharFn {
        terms: vec![
            term(vec![rat(1)], 1, Kernel::One),
            term(vec![neg(gamma)], 1, Kernel::Exp { tau: tau1.clone() }),
            term(vec![a_j.clone()], 0, Kernel::One),
            term(
                vec![zero(), b.clone()],
                0,
                Kernel::Phi { tau: tau2.clone() },
            ),
        ],
    }
}
