//! Crossing direction and crossing number at a critical point.
//!
//! On the box of a critical point, `dλ/dα = −P_α/P_λ` (implicit function theorem). Its real
//! part's sign is the direction in which the pair `±iβ` crosses the imaginary axis as α grows;
//! the crossing number is `t = t₋ − t₊ = −sign · m_j`.

use super::krawczyk::Box2;
use hopfcert_charfn::CharFn;
use hopfcert_interval::{RealScalar, RigorousComplex};
use rug::ops::Pow;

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
pub fn dlambda_dalpha<C: RigorousComplex>(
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

/// Encloses `dλ/dα = −R/(Q_λ + α R_λ)` on the box with the fast axis evaluation of an affine P
/// (see [`super::axis::FastAxis`]); `None` where it does not apply or `P_λ` may vanish.
pub fn dlambda_dalpha_fast(
    fast: &super::axis::FastAxis,
    bx: &Box2<inari::Interval>,
) -> Option<(inari::Interval, inari::Interval)> {
    let j = fast.jet(bx.beta)?;
    let pl = j.q1 + j.r1.scale(&bx.alpha);
    if pl.contains_zero() {
        return None;
    }
    let q = (-j.r).checked_div(&pl)?;
    Some((q.re, q.im))
}

/// The crossing at a critical point in `bx` (the box must hold it; see
/// [`super::krawczyk::krawczyk`]): certified sign of `Re dλ/dα` and `t = −sign·m_j`, or the
/// reason it could not be decided (never a guess).
pub fn crossing<C: RigorousComplex>(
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

/// Why the root-count cross-check of a crossing was not made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CrosscheckError {
    #[error("dλ/dα vanishes")]
    Vanishes,
    #[error(transparent)]
    Crossing(#[from] CrossingError),
    #[error(transparent)]
    Rect(#[from] super::roots::RectError),
    #[error(transparent)]
    Count(#[from] super::roots::CountError),
}

/// The root-count cross-check of a crossing at a critical point in `bx` with
/// `dλ/dα ≈ dl` (re, im): rigorous counts of the roots of `P(α∓δ, ·)` in a small rectangle
/// `[0, ε] × [β − ε, β + ε]`; returns the two counts (at α − δ, α + δ) and their claims, so that
/// `t₋ − t₊` can be compared with `−sign`. `Err` if a count cannot be certified.
pub fn root_count_crosscheck(
    p: &CharFn,
    bx: &Box2<inari::Interval>,
    dl: (f64, f64),
    component: &str,
) -> Result<
    (
        hopfcert_certificate::critical::RootCountCheck,
        Vec<hopfcert_certificate::roots::RootCountClaim>,
    ),
    CrosscheckError,
> {
    use super::roots::{count_in_rect, CountOptions, Rect};
    use hopfcert_charfn::RatInterval;
    use rug::Rational;
    let beta = bx.beta.mid();
    let alpha = bx.alpha.mid();
    let pow10 = |k: i32| -> Rational {
        if k >= 0 {
            Rational::from(rug::Integer::from(10u32).pow(k as u32))
        } else {
            Rational::from((1u32, rug::Integer::from(10u32).pow((-k) as u32)))
        }
    };
    // ε = 10^(⌊log10 β⌋ − 3); centre rounded to a multiple of ε/1000
    let ke = beta.log10().floor() as i32 - 3;
    let eps = pow10(ke);
    let snap = |x: f64, unit: &Rational| -> Rational {
        let q = Rational::from_f64(x).unwrap_or_default() / unit.clone();
        q.round() * unit.clone()
    };
    let bc = snap(beta, &pow10(ke - 3));
    let mag = (dl.0 * dl.0 + dl.1 * dl.1).sqrt();
    if mag.is_nan() || mag <= 0.0 || !mag.is_finite() {
        return Err(CrosscheckError::Vanishes);
    }
    let kd = (eps.to_f64() / (100.0 * mag)).log10().floor() as i32;
    let delta = pow10(kd);
    let ac = snap(alpha, &pow10(kd - 2));
    let am = Rational::from(&ac - &delta);
    let ap = Rational::from(&ac + &delta);
    let rect = Rect::new(
        Rational::new(),
        eps.clone(),
        Rational::from(&bc - &eps),
        Rational::from(&bc + &eps),
    )?;
    let opts = CountOptions {
        symmetry: false,
        parallel: false,
        ..CountOptions::default()
    };
    let count = |a: &Rational| count_in_rect(p, &RatInterval::point(a.clone()), &rect, &opts);
    let cm = count(&am)?;
    let cp = count(&ap)?;
    let check = hopfcert_certificate::critical::RootCountCheck {
        alpha_minus: hopfcert_model::exact_string(&am),
        alpha_plus: hopfcert_model::exact_string(&ap),
        rect: rect.to_record(),
        t_minus: cm.count,
        t_plus: cp.count,
    };
    Ok((check, vec![cm.to_claim(component), cp.to_claim(component)]))
}
