//! `--digits D`: polishing a double Krawczyk box with the MPFR twin until every interval is
//! certified to D significant digits.

use inari::Interval;

use super::krawczyk::{krawczyk, newton_step, Box2};
use hopfcert_certificate::critical::DecInterval;
use hopfcert_certificate::{dec_pair, parse_dec};
use hopfcert_charfn::CharFn;
use hopfcert_interval::{bits_for_digits, RealScalar, RigorousComplex};

/// The working precision (bits) used for `--digits D`: `bits_for_digits(D)` plus 32 more guard bits.
pub fn precision_for_digits(digits: u32) -> u32 {
    bits_for_digits(digits) + 32
}

/// Significant digits written for each endpoint of a `--digits D` box.
pub fn written_digits(digits: u32) -> u32 {
    digits + 8
}

/// The decimal record of `x` (outward, `sig` digits or exact/directed for doubles) and the set it
/// stands for when read back at `prec` bits: exactly what a certificate records and `verify` reads.
pub fn record<R: RealScalar>(
    x: &R,
    sig: Option<u32>,
    prec: u32,
) -> Result<(R, DecInterval), PolishError> {
    let s = dec_pair(x, sig);
    Ok((parse_dec::<R>(&s, prec).map_err(PolishError::Record)?, s))
}

/// Why a box was not polished to the requested digits.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PolishError {
    /// The written record does not read back (the certificate reader's message).
    #[error("{0}")]
    Record(String),
    #[error("the Jacobian is singular")]
    Singular,
    #[error("could not certify the box to {digits} digits at {prec} bits (Krawczyk failed)")]
    NotCertified { digits: u32, prec: u32 },
}

/// A box as recorded: the sets and their decimal strings.
#[derive(Clone, Debug)]
pub struct Recorded<R> {
    pub bx: Box2<R>,
    pub alpha: DecInterval,
    pub beta: DecInterval,
}

/// A box inside `start` (which must hold exactly one zero, e.g. a Krawczyk box), proven by
/// Krawczyk at `precision_for_digits(digits)` bits to hold that zero, with both α and β certified
/// to `digits` significant digits, as recorded (decimal endpoints). `Err` says why not.
pub fn polish<C: RigorousComplex>(
    p: &CharFn,
    start: &Box2<Interval>,
    digits: u32,
) -> Result<Recorded<C::Real>, PolishError> {
    let prec = precision_for_digits(digits);
    let mut a = C::Real::from_f64(start.alpha.mid(), prec);
    let mut b = C::Real::from_f64(start.beta.mid(), prec);
    let tol = 10f64.powi(-(digits as i32) - 12);
    for _ in 0..30 {
        let (na, nb) = newton_step::<C>(p, &a, &b).ok_or(PolishError::Singular)?;
        let da = (na.clone() - a.clone()).mag_f64();
        let db = (nb.clone() - b.clone()).mag_f64();
        a = na;
        b = nb;
        if da <= tol * a.mag_f64() && db <= tol * b.mag_f64() {
            break;
        }
    }
    let sig = written_digits(digits);
    for extra in [2i32, 1, 3, 4] {
        let rel = 10f64.powi(-(digits as i32) - extra);
        let ra = C::Real::symmetric(rel * a.mag_f64(), prec);
        let rb = C::Real::symmetric(rel * b.mag_f64(), prec);
        let (ax, a_txt) = record(&(a.clone() + ra), Some(sig), prec)?;
        let (bx_, b_txt) = record(&(b.clone() + rb), Some(sig), prec)?;
        let x = Box2 {
            alpha: ax,
            beta: bx_,
        };
        let inside = x.alpha.inf_f64() >= start.alpha.inf()
            && x.alpha.sup_f64() <= start.alpha.sup()
            && x.beta.inf_f64() >= start.beta.inf()
            && x.beta.sup_f64() <= start.beta.sup();
        if !inside {
            continue;
        }
        if !(x.alpha.certified_to_digits(digits) && x.beta.certified_to_digits(digits)) {
            continue;
        }
        if krawczyk::<C>(p, &x).is_some() {
            return Ok(Recorded {
                bx: x,
                alpha: a_txt,
                beta: b_txt,
            });
        }
    }
    Err(PolishError::NotCertified { digits, prec })
}
