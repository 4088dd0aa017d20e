//! Equivariant degree engine: the Burnside ring A(Γ), basic degrees, twisted subgroups of
//! Γ × S¹ and the module A₁ᵗ(Γ × S¹), twisted basic degrees, local bifurcation invariants and the
//! symmetric classification of bifurcating branches.
//!
//! Every integer here is exact (checked `i64` arithmetic; an overflow is an error, never a wrap) and
//! every division in a recurrence is checked to be exact: a non-integral quotient is reported as
//! [`DegreeError::NotIntegral`], never rounded.
//!
//! # Map (flat modules)
//! - [`burnside`]: `LatticeData` (orders, Weyl orders, n(L,H)) → `BurnsideRing` (`marks`,
//!   `from_marks`, `mul`, `add`, `scale`, `pow`, `unit`, `basis`), elements `BurnsideElement`.
//! - [`basic`]: `basic_degree(ring, dim_R V^H)`, `basic_degree_of_character(ring, indicator, dims)`.
//! - [`table`]: `GroupTable` (from `groups::PermGroup`, same element numbering), `Subgroup`.
//! - [`lattice`]: `SubgroupClasses` (representatives, normalizers, conjugates, `n_lh`,
//!   `lattice_data`, `class_of`).
//! - [`cyclo`]: `Cyclo`, exact `Z[ζ_n]` with integrality and sign decisions.
//! - [`twisted`]: twisted classes (K, θ) of Γ × S¹ (`TwistedLattice`: classes, n(·,·),
//!   |W/S¹|, `class_of`), the module `TwistedModule` (`marks`, `from_marks`, `twisted_degree`,
//!   `act` = A(Γ)-action, `psi` = Ψ_k), `twisted_fixed_dim`, `fixed_dim`.
//! - [`engine`]: `DegreeEngine` (all of the above for one group; `from_lattice`, `character`,
//!   `basic_degree`, `twisted_degree`).
//! - [`names`]: `Names` (canonical unique names; amalgamated notation for Γ0 × Z2),
//!   `detect_antipodal`.
//! - [`report`]: `GroupDegrees` (spec → group, lattice, characters, engine, names; JSON terms).
//! - [`invariant`]: crossing-number input (`CriticalPointCrossings`), `local_invariant` (ω_G),
//!   `reduced_invariant`, `zero_mode_factor`, `zero_mode_sign` (exact, from the characteristic
//!   function at λ = 0).
//! - [`classify`]: `SymmetricSystem` (Γ0 × Z2 of a network), `classify` (orbit types, maximal
//!   ones, fixed dimensions, oscillation patterns).
//! - [`at_point`]: `degree_at_point` — certified resonances and crossings at a critical point
//!   (from `spectrum::resonance`), the claim and the classification, end to end.
//! - [`claim`]: the certificate's `DegreeClaim`: `degree_claim` builds it, `check_claim`
//!   re-checks it through twisted marks.

pub mod basic;
pub mod burnside;
pub mod claim;
pub mod classify;
pub mod cyclo;
pub mod engine;
pub mod invariant;
pub mod lattice;
pub mod names;
pub mod report;
pub mod table;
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
