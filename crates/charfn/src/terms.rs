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
