//! Equivariant degree engine: the Burnside ring A(Γ), basic degrees, twisted subgroups of
//! Γ × S¹ and the module A₁ᵗ(Γ × S¹), twisted basic degrees, local bifurcation invariants and the
//! symmetric classification of bifurcating branches.
//!
//! Every integer here is exact (checked `i64` arithmetic; an overflow is an error, never a wrap) and
//! every division in a recurrence is checked to be exact: a non-integral quotient is reported as
//! [`DegreeError::NotIntegral`], never rounded.
//!
//! # Map (flat modules)
//! - [`burnside`]: `LatticeData` (orders, Weyl orders, n(L,H), read from a `groups::Lattice`) →
//!   `BurnsideRing` (`marks`,
//!   `from_marks`, `mul`, `add`, `scale`, `pow`, `unit`, `basis`), elements `BurnsideElement`.
//! - [`basic`]: `basic_degree(ring, dim_R V^H)`, `basic_degree_of_character(ring, indicator, dims)`.
//! - The group, its subgroup lattice and the cyclotomic values are the groups stage's own types,
//!   read directly (one copy of group theory): `groups::PermGroup` (elements, multiplication
//!   table), `groups::Lattice` (classes, normalizers, conjugates with a transversal, n(L,H)),
//!   `groups::Cyclotomic` / `groups::CycField` (character values, exact sums and signs).
//! - [`twisted`]: twisted classes (K, θ) of Γ × S¹ (`TwistedLattice`: classes, n(·,·),
//!   |W/S¹|, `class_of`), the module `TwistedModule` (`marks`, `from_marks`, `twisted_degree`,
//!   `act` = A(Γ)-action, `psi` = Ψ_k), `twisted_fixed_dim`, `fixed_dim`.
//! - [`engine`]: `DegreeEngine` (all of the above for one group; `new(group, lattice)`,
//!   `from_representatives`, `character`, `basic_degree`, `twisted_degree`).
//! - [`names`]: `Names` (canonical unique names; amalgamated notation for Γ0 × Z2),
//!   `detect_antipodal`.
//! - [`report`]: `GroupDegrees` (spec → group, lattice, characters, engine, names; JSON terms).
//! - [`invariant`]: crossing-number input (`CriticalPointCrossings`), `local_invariant` (ω_G),
//!   `reduced_invariant`, `zero_mode_factor`, `zero_mode_sign` (exact, from the characteristic
//!   function at λ = 0).
//! - [`classify`]: `SymmetricSystem` (Γ0 × Z2 of a network), `classify` (orbit types, maximal
//!   ones, fixed dimensions, oscillation patterns).
//! - (`degree_at_point`, which joins the spectral stage's resonances to this engine, lives in the
//!   orchestration layer, `hopfcert::workflow`.)
//! - [`claim`]: the certificate's `DegreeClaim`: `degree_claim` builds it, `check_claim`
//!   re-checks it through twisted marks (`ClaimError` names the first mismatch).

pub mod basic;
pub mod burnside;
pub mod claim;
pub mod classify;
pub mod engine;
pub mod invariant;
pub mod names;
pub mod report;
pub mod twisted;

use thiserror::Error;

/// Errors of the degree engine.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum DegreeError {
    /// The lattice description is inconsistent.
    #[error("inconsistent subgroup lattice: {0}")]
    Lattice(String),
    /// Vectors of the wrong length, or an out-of-range index.
    #[error("shape mismatch: {0}")]
    Shape(String),
    /// A division that must be exact was not (a bug or inconsistent input).
    #[error("non-integral quotient (inconsistent data): {0}")]
    NotIntegral(String),
    /// An exact integer left the 64-bit range.
    #[error("integer overflow in exact arithmetic")]
    Overflow,
    /// Bad user input (group, representation index, fold, ...).
    #[error("{0}")]
    Input(String),
}
