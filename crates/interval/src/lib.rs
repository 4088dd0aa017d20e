//! The arithmetic core (trusted base): real and complex intervals in double precision (inari)
//! and multi-precision (MPFR with outward rounding), one generic scalar interface for
//! exploration (`Complex64`, NON-rigorous), proof (`CInterval`) and `--digits` (`MpCInterval`),
//! second-order jets, and the pole-free kernel `φ(z) = (1 − e^{−z})/z`.
//!
//! Semantics, once: a function on a rigorous type returns a set that contains the exact result
//! for every choice of points in its arguments (IEEE 1788 containment). Predicates answer `true`
//! only when proven (`subset`, `interior`, `sign() == Some(..)`), and `contains_zero()` answers
//! `false` only when 0 is proven absent. Division by a complex set that may contain 0 gives the
//! whole plane (`/`) or `None` (`checked_div`).
//!
//! f64 elementary functions (`RealScalar` for `inari::Interval`): exp of any interval from its
//! two ends; sin and cos of radius ≤ 1/4 by one shared point evaluation at the midpoint plus a
//! third-order Taylor remainder, wider by monotone pieces between multiples of π/2. The point
//! values come from a three-part argument reduction in inari arithmetic and Taylor series in
//! plain f64 with a running error bound, widened by every proven error term (`elementary.rs`);
//! MPFR (correctly rounded, widened by one ulp) only beyond |m| > 2^20 (sin, cos) or 700 (exp),
//! inari's exact-range functions for wide intervals beyond 2^20. Note that the inherent
//! `inari::Interval::exp` etc. (what `x.exp()` calls on a concrete `Interval`) are inari's own,
//! equally rigorous but slower; generic code gets these through the trait.
//!
//! Constants without a precision argument: `CInterval::zero()/one()/i()/point(re, im)`; in
//! generic code use `C::zero(prec)` etc. from `ComplexScalar`.
//!
//! Caveat for the raw inari type: `inari::Interval`'s own `/` follows IEEE 1788 (division by
//! exactly `[0, 0]` is empty); the generic code here never divides by such a set, and
//! `RealScalar::recip` returns the whole line instead.

pub mod complex;
pub mod directed;
mod elementary;
pub mod jet;
pub mod kernel;
pub mod mp;
pub mod rational;
pub mod real;
pub mod rigour;
pub mod scalar;

pub use complex::{CInterval, CRect, MpCInterval};
pub use inari::Interval;
pub use jet::Jet;
pub use kernel::{phi, phi_derivs, phi_jet};
pub use mp::{
    bits_for_digits, float_decimal, parse_decimal, parse_decimal_pair, rational_decimal, Decimal,
    MpInterval, MAX_DECIMAL_SCALE,
};
pub use num_complex::Complex64;
pub use rational::RatInterval;
pub use real::{
    consts, f64_decimal, f64_decimal_directed, next_down, next_up, point, rat_down, rat_up,
    RealScalar,
};
pub use rigour::{Rigorous, RigorousComplex, RigorousReal};
pub use scalar::ComplexScalar;
