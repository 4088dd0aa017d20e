//! Equivariant degree engine: the Burnside ring A(Γ), basic degrees, twisted subgroups of
//! Γ × S¹ and the module A₁ᵗ(Γ × S¹), twisted basic degrees, local bifurcation invariants and the
//! symmetric classification of bifurcating branches.
//!
//! Every integer here is exact (checked `i64` arithmetic; an overflow is an error, never a wrap) and
//! every division in a recurrence is checked to be exact: a non-integral quotient is reported as
//! [`DegreeError::NotIntegral`], never rounded.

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
