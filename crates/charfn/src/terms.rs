//! The term language of characteristic functions (data only).
//!
//! A characteristic function is `P(α, λ) = Σ_i c_i(α) · λ^{k_i} · K_i(λ)` where each coefficient
//! `c_i` is a polynomial in α with rational-interval coefficients and each kernel `K_i` is one of
//! `1`, `e^{−λτ}` or the entire distributed kernel `(1 − e^{−λτ})/λ`. Every model kind is written in
//! it, so a new kind is data, not code.

use rug::Rational;

pub use hopfcert_interval::RatInterval;

/// The λ-dependent factor of a term.
#[derive(Clone, Debug, PartialEq)]
pub enum Kernel {
    /// `1`
    One,
    /// `e^{−λτ}`, τ ≥ 0 exact.
    Exp { tau: Rational },
    /// `(1 − e^{−λτ})/λ`, τ > 0 exact; entire, equal to τ at λ = 0.
    Phi { tau: Rational },
    /// `e^{−λτ}` for a delay τ ranging over an exact interval (`0 ≤ lo ≤ hi`): a chart cell's
    /// delay axis. Evaluations enclose the kernel for every τ of the interval.
    ExpOver { tau: RatInterval },
    /// `(1 − e^{−λτ})/λ` for a window τ ranging over an exact interval (`0 ≤ lo ≤ hi`).
    PhiOver { tau: RatInterval },
}

impl Kernel {
    /// The largest delay or window the kernel may have (0 for `One`): for an interval, its `hi`.
    pub fn tau_sup(&self) -> Rational {
        match self {
            Kernel::One => Rational::new(),
            Kernel::Exp { tau } | Kernel::Phi { tau } => tau.clone(),
            Kernel::ExpOver { tau } | Kernel::PhiOver { tau } => tau.hi.clone(),
        }
    }

    /// `true` for the kernels whose delay ranges over an interval (`ExpOver`, `PhiOver`).
    pub fn is_over(&self) -> bool {
        matches!(self, Kernel::ExpOver { .. } | Kernel::PhiOver { .. })
    }
}

/// One term `c(α) · λ^power · kernel(λ)` with `c(α) = Σ_m coeff[m] α^m`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    pub coeff: Vec<RatInterval>,
    pub power: u32,
    pub kernel: Kernel,
}

/// A characteristic function: the sum of its terms. Entire in λ by construction.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct CharFn {
    pub terms: Vec<Term>,
}
