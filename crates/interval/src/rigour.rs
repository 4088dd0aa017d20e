//! Rigour as a type: the sealed marker [`Rigorous`] is implemented only for the number types whose
//! every operation encloses the exact result (inari [`Interval`], [`MpInterval`] and their complex
//! rectangles [`CInterval`](crate::CInterval), [`MpCInterval`](crate::MpCInterval)). Code that
//! proves (Krawczyk existence and uniqueness, cover-piece exclusion, crossing signs, root counts,
//! bounds) takes [`RigorousReal`] or [`RigorousComplex`], so the compiler rejects `f64` and
//! `Complex64` there; those stay for search and starting guesses only.
//!
//! ```compile_fail
//! use hopfcert_interval::RigorousReal;
//! fn proves<R: RigorousReal>(x: &R) -> bool { x.sign() == Some(1) }
//! proves(&1.0_f64); // f64 is a search type: this does not compile
//! ```
//!
//! ```
//! use hopfcert_interval::{Interval, MpInterval, RealScalar, RigorousReal};
//! fn proves<R: RigorousReal>(x: &R) -> bool { x.sign() == Some(1) }
//! assert!(proves(&Interval::from_f64(1.0, 53)));
//! assert!(proves(&MpInterval::from_f64(1.0, 128)));
//! ```

use inari::Interval;

use crate::complex::CRect;
use crate::mp::MpInterval;
use crate::real::RealScalar;
use crate::scalar::ComplexScalar;

mod sealed {
    /// Not nameable outside this crate: no other crate can declare a type rigorous.
    pub trait Sealed {}
    impl Sealed for inari::Interval {}
    impl Sealed for crate::mp::MpInterval {}
    impl<R: Sealed> Sealed for crate::complex::CRect<R> {}
}

/// Marker: every operation of the type returns a set containing the exact result for all points
/// of its operands (and its `RIGOROUS` constant is `true`). Sealed; `f64`, `Complex64` and
/// `CRect<f64>` do not implement it.
pub trait Rigorous: sealed::Sealed {}

impl Rigorous for Interval {}
impl Rigorous for MpInterval {}
impl<R: Rigorous> Rigorous for CRect<R> {}

/// A rigorous real interval type: the bound of every real-valued proof.
pub trait RigorousReal: RealScalar + Rigorous {}
impl<R: RealScalar + Rigorous> RigorousReal for R {}

/// A rigorous complex rectangle type with a rigorous real type: the bound of every complex proof.
pub trait RigorousComplex: ComplexScalar<Real: RigorousReal> + Rigorous {}
impl<C: ComplexScalar<Real: RigorousReal> + Rigorous> RigorousComplex for C {}

#[cfg(test)]
mod tests {
    use super::*;

    fn rigorous_real<R: RigorousReal>() -> bool {
        R::RIGOROUS
    }
    fn rigorous_complex<C: RigorousComplex>() -> bool {
        C::RIGOROUS && <C::Real as RealScalar>::RIGOROUS
    }

    #[test]
    fn marker_agrees_with_the_constants() {
        assert!(rigorous_real::<Interval>() && rigorous_real::<MpInterval>());
        assert!(rigorous_complex::<crate::CInterval>() && rigorous_complex::<crate::MpCInterval>());
    }
}
