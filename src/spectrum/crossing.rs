//! Crossing direction and crossing number at a critical point.
//!
//! On the box of a critical point, `dλ/dα = −P_α/P_λ` (implicit function theorem). Its real
//! part's sign is the direction in which the pair `±iβ` crosses the imaginary axis as α grows;
//! the crossing number is `t = t₋ − t₊ = −sign · m_j`.

use super::krawczyk::Box2;
use crate::charfn::CharFn;
use crate::interval::{ComplexScalar, RealScalar};

/// A certified crossing.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossing<R> {
    /// Contains `Re dλ/dα` at every point of the box.
    pub re_dlambda_dalpha: R,
    /// Contains `Im dλ/dα` at every point of the box.
    pub im_dlambda_dalpha: R,
    /// The proven sign of `Re dλ/dα` (±1).
    pub sign: i8,
    /// `t = −sign · m_j`.
    pub crossing_number: i64,
}

/// Why a crossing was not certified.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CrossingError {
    #[error("not certified: multiple root (P_λ may vanish on the box)")]
    MultipleRoot,
    #[error("not certified: tangential or undecided (the enclosure of Re dλ/dα contains 0)")]
    Undecided,
}

/// Encloses `dλ/dα = −P_α/P_λ` on the box (real and imaginary parts); `Err` if `P_λ` may
/// vanish there.
pub fn dlambda_dalpha<C: ComplexScalar>(
    p: &CharFn,
    bx: &Box2<C::Real>,
) -> Result<(C::Real, C::Real), CrossingError> {
    let prec = bx.beta.prec();
    let lam = C::new(C::Real::zero(prec), bx.beta.clone());
    let j = p.eval_jet::<C>(&bx.alpha, &lam);
    if j.d_l.contains_zero() {
        return Err(CrossingError::MultipleRoot);
    }
    let q = (-j.d_a)
        .checked_div(&j.d_l)
        .ok_or(CrossingError::MultipleRoot)?;
    Ok((q.re(), q.im()))
}

/// The crossing at a critical point in `bx` (the box must hold it; see
/// [`super::krawczyk::krawczyk`]): certified sign of `Re dλ/dα` and `t = −sign·m_j`, or the
/// reason it could not be decided (never a guess).
pub fn crossing<C: ComplexScalar>(
    p: &CharFn,
    bx: &Box2<C::Real>,
    multiplicity: usize,
) -> Result<Crossing<C::Real>, CrossingError> {
    let (re, im) = dlambda_dalpha::<C>(p, bx)?;
    let sign = re.sign().ok_or(CrossingError::Undecided)?;
    Ok(Crossing {
        re_dlambda_dalpha: re,
        im_dlambda_dalpha: im,
        sign,
        crossing_number: -(sign as i64) * multiplicity as i64,
    })
}
