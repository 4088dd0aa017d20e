//! A-priori bounds on the modulus of characteristic roots in a right half-plane, and root counts
//! in whole half-planes built on them.
//!
//! For `P = λⁿ D(λ) + (lower-degree terms)` (see [`hopfcert_verify::roots::modulus_margin`]) with
//! the top-degree part D bounded away from 0 on `Re λ ≥ s` — always so for retarded kinds with a
//! non-zero leading coefficient; for the neutral kind `λ(1 − γe^{−λτ1})` it needs
//! `|γ| e^{−sτ1} < 1`, i.e. a stable difference operator with its essential spectrum
//! (`Re λ = ln|γ|/τ1`) left of `s` — every root with `Re λ ≥ s` has `|λ| < R` for a computable R.
//! The half-plane count is then the argument-principle count in `[s, R'] × [−R', R']`, R' ≥ R.
//! Where D is not proven bounded away from 0 (e.g. |γ| ≥ 1), no half-plane count is given.

use rug::Rational;

use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_charfn::{CharFn, RatInterval};
use hopfcert_model::exact_string;
use hopfcert_verify::roots::{alpha_interval, Margin, MarginError};

use super::roots::{count_in_rect, CertifiedCount, CountError, CountOptions, Rect};

/// Why no a-priori modulus bound was proven.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BoundError {
    /// The bound's test itself fails (e.g. an unstable difference operator).
    #[error(transparent)]
    Margin(#[from] MarginError),
    #[error("no finite modulus bound is proven")]
    NotFinite,
    #[error("modulus bound: rounding lost the proof")]
    Rounding,
    #[error("radius {0} is not finite")]
    Radius(f64),
}

/// An exact dyadic `R` such that every root λ of P(α, ·), for every α in `alpha`, with
/// `Re λ ≥ s` satisfies `|λ| < R`. An error (with the reason) if no such bound is proven, in
/// particular when the difference operator of a neutral equation is not stable on `Re λ ≥ s`.
pub fn modulus_bound(
    f: &CharFn,
    alpha: &RatInterval,
    s: &Rational,
) -> Result<Rational, BoundError> {
    let a = alpha_interval(alpha);
    // computed once; margin(r) is modulus_margin(f, a, s, r) for every r
    let data = Margin::new(f, &a, s)?;
    let margin = |r: f64| -> Result<f64, BoundError> {
        if !r.is_finite() {
            return Err(BoundError::Radius(r));
        }
        Ok(data.at(hopfcert_interval::point(r)))
    };
    // Bracket the smallest proven radius between lo (not proven) and hi (proven).
    let mut hi = 1.0f64;
    if margin(hi)? > 0.0 {
        let mut lo = hi / 2.0;
        while lo > 1e-9 && margin(lo)? > 0.0 {
            hi = lo;
            lo /= 2.0;
        }
        hi = bisect(lo, hi, &margin)?;
    } else {
        while margin(hi)? <= 0.0 {
            hi *= 2.0;
            if hi > 1e300 {
                return Err(BoundError::NotFinite);
            }
        }
        hi = bisect(hi / 2.0, hi, &margin)?;
    }
    // Round up to 8 significant bits (still proven: the margin increases with the radius).
    let e = hi.log2().floor() as i32 - 7;
    let unit = 2f64.powi(e);
    let r = (hi / unit).ceil() * unit;
    if margin(r)?.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(BoundError::Rounding);
    }
    Rational::from_f64(r).ok_or(BoundError::NotFinite)
}

fn bisect(
    mut lo: f64,
    mut hi: f64,
    margin: &dyn Fn(f64) -> Result<f64, BoundError>,
) -> Result<f64, BoundError> {
    for _ in 0..24 {
        let mid = 0.5 * (lo + hi);
        if margin(mid)? > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}

/// A certified count of the roots in a whole half-plane `Re λ ≥ s`.
#[derive(Clone, Debug, PartialEq)]
pub struct HalfPlaneCount {
    /// The number of roots with multiplicity and `Re λ ≥ s` (none has `Re λ = s`), for every α in
    /// the α-interval.
    pub count: u64,
    /// `s`.
    pub re_min: Rational,
    /// Every root with `Re λ ≥ s` has `|λ| < radius`.
    pub radius: Rational,
    /// The rectangle count `[s, R'] × [−R', R']` with `R' ≥ radius` that proves it.
    pub rect_count: CertifiedCount,
}

impl HalfPlaneCount {
    /// The certificate claim (a root count with `half_plane_radius`), re-checked by
    /// [`hopfcert_verify::roots::check_root_count`].
    pub fn to_claim(&self, component: &str) -> RootCountClaim {
        let mut c = self.rect_count.to_claim(component);
        c.half_plane_radius = Some(exact_string(&self.radius));
        c
    }
}

/// The number of roots of P(α, ·) with `Re λ ≥ s`, for every α in `alpha`. Not certified if a root
/// may lie on `Re λ = s` (`CountError::OnContour`) or if no modulus bound is proven on the
/// half-plane (`CountError::Invalid`, e.g. an unstable difference operator).
pub fn count_in_half_plane(
    f: &CharFn,
    alpha: &RatInterval,
    s: &Rational,
    opts: &CountOptions,
) -> Result<HalfPlaneCount, CountError> {
    let radius = modulus_bound(f, alpha, s).map_err(|e| {
        CountError::Invalid(format!(
            "no a-priori bound on the roots with Re λ ≥ {}: {e}",
            exact_string(s)
        ))
    })?;
    // R' = R·9/8 + 1/8 rounded up to a multiple of 1/64 gives the outer sides some room.
    let outer: Rational = radius.clone() * Rational::from((9, 8)) + Rational::from((1, 8));
    let outer = (outer * 64u32).ceil() / 64u32;
    let re_max = if outer > *s {
        outer.clone()
    } else {
        Rational::from(s + 1u32)
    };
    let rect = Rect::new(s.clone(), re_max, Rational::from(-&outer), outer)
        .map_err(|e| CountError::Invalid(e.to_string()))?;
    let rect_count = count_in_rect(f, alpha, &rect, opts)?;
    Ok(HalfPlaneCount {
        count: rect_count.count,
        re_min: s.clone(),
        radius,
        rect_count,
    })
}

/// The number of roots of P(α, ·) in the closed right half-plane `Re λ ≥ 0`, for every α in
/// `alpha`; not certified if a root may lie on the imaginary axis.
pub fn count_right_half_plane(
    f: &CharFn,
    alpha: &RatInterval,
    opts: &CountOptions,
) -> Result<HalfPlaneCount, CountError> {
    count_in_half_plane(f, alpha, &Rational::new(), opts)
}

/// The number of roots of P(α, ·) with `Re λ > −eps` (`eps ≥ 0`), for every α in `alpha`.
pub fn count_right_of_minus_eps(
    f: &CharFn,
    alpha: &RatInterval,
    eps: &Rational,
    opts: &CountOptions,
) -> Result<HalfPlaneCount, CountError> {
    if *eps < 0 {
        return Err(CountError::Invalid("eps must be ≥ 0".into()));
    }
    count_in_half_plane(f, alpha, &Rational::from(-eps), opts)
}
