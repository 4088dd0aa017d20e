//! Rectangular complex intervals `re + i·im` over any rigorous real interval type:
//! `CInterval` (inari, f64) and `MpCInterval` (MPFR).
//!
//! Each operation returns a rectangle containing the exact result for every point of the
//! operand rectangles (the real and imaginary parts are enclosed separately).

use std::ops::{Add, Div, Mul, Neg, Sub};

use inari::Interval;
use num_complex::Complex64;

use super::mp::MpInterval;
use super::real::{ival, RealScalar};

/// A rectangle `{x + iy : x ∈ re, y ∈ im}` of the complex plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CRect<R> {
    pub re: R,
    pub im: R,
}

/// Rectangular complex interval with inari (f64) parts.
pub type CInterval = CRect<Interval>;
/// Rectangular complex interval with MPFR parts (outward rounding).
pub type MpCInterval = CRect<MpInterval>;

impl<R: RealScalar> CRect<R> {
    /// The rectangle `re × im`.
    pub fn new(re: R, im: R) -> Self {
        CRect { re, im }
    }
    /// The real set `re` (imaginary part exactly 0).
    pub fn from_real(re: R) -> Self {
        let p = re.prec();
        CRect { re, im: R::zero(p) }
    }
    /// Working precision (bits) of the parts.
    pub fn precision(&self) -> u32 {
        self.re.prec().max(self.im.prec())
    }
    /// Exactly the conjugate `z̄`.
    pub fn conj(&self) -> Self {
        CRect {
            re: self.re.clone(),
            im: -self.im.clone(),
        }
    }
    /// Exactly `i·z`.
    pub fn mul_i(&self) -> Self {
        CRect {
            re: -self.im.clone(),
            im: self.re.clone(),
        }
    }
    /// Contains `r·z` for all r in `r`, z in `self`.
    pub fn scale(&self, r: &R) -> Self {
        CRect {
            re: self.re.mul_ref(r),
            im: self.im.mul_ref(r),
        }
    }
    /// Contains `z²` (tighter than `z·z`: uses x² − y² and 2xy).
    pub fn sqr(&self) -> Self {
        let p = self.precision();
        let two = R::from_i64(2, p);
        CRect {
            re: self.re.sqr().sub_ref(&self.im.sqr()),
            im: two.mul_ref(&self.re).mul_ref(&self.im),
        }
    }
    /// Contains `zⁿ` (binary powering; `z⁰ = 1` exactly).
    pub fn powi(&self, n: u32) -> Self {
        let p = self.precision();
        match n {
            0 => CRect {
                re: R::one(p),
                im: R::zero(p),
            },
            1 => self.clone(),
            2 => self.sqr(),
            _ => {
                let h = self.powi(n / 2).sqr();
                if n % 2 == 1 {
                    h * self.clone()
                } else {
                    h
                }
            }
        }
    }
    /// Contains `e^z` (`e^x cos y + i e^x sin y`; each part is the exact range up to rounding).
    pub fn exp(&self) -> Self {
        let e = self.re.exp();
        let (s, c) = self.im.sin_cos();
        CRect {
            re: e.mul_ref(&c),
            im: e.mul_ref(&s),
        }
    }
    /// Contains `sin z = sin x cosh y + i cos x sinh y`.
    pub fn sin(&self) -> Self {
        let (s, c) = self.re.sin_cos();
        CRect {
            re: s * self.im.cosh(),
            im: c * self.im.sinh(),
        }
    }
    /// Contains `cos z = cos x cosh y − i sin x sinh y`.
    pub fn cos(&self) -> Self {
        let (s, c) = self.re.sin_cos();
        CRect {
            re: c * self.im.cosh(),
            im: -(s * self.im.sinh()),
        }
    }
    /// Contains `|z|²`.
    pub fn norm_sqr(&self) -> R {
        self.re.sqr().add_ref(&self.im.sqr())
    }
    /// Contains `|z|`.
    pub fn abs(&self) -> R {
        self.norm_sqr().sqrt()
    }
    /// Upper bound of `|z|` over the rectangle.
    pub fn mag_f64(&self) -> f64 {
        self.abs().sup_f64()
    }
    /// Lower bound of `|z|` over the rectangle (0 if it contains 0).
    pub fn mig_f64(&self) -> f64 {
        let a = self.re.mig_f64();
        let b = self.im.mig_f64();
        let s = R::from_f64(a, 53).sqr() + R::from_f64(b, 53).sqr();
        s.sqrt().inf_f64().max(0.0)
    }
    /// `false` only if 0 is proven outside the rectangle.
    pub fn contains_zero(&self) -> bool {
        self.re.contains_zero() && self.im.contains_zero()
    }
    /// Contains `1/z`; `None` if the rectangle contains 0.
    pub fn checked_recip(&self) -> Option<Self> {
        if self.contains_zero() {
            return None;
        }
        let d = self.norm_sqr();
        Some(CRect {
            re: self.re.clone() / d.clone(),
            im: -(self.im.clone() / d),
        })
    }
    /// Contains `self / rhs` for all points; `None` if `rhs` contains 0.
    pub fn checked_div(&self, rhs: &Self) -> Option<Self> {
        if rhs.contains_zero() {
            return None;
        }
        let (a, b, c, d) = (&self.re, &self.im, &rhs.re, &rhs.im);
        let den = rhs.norm_sqr();
        let re = a.mul_ref(c).add_ref(&b.mul_ref(d)) / den.clone();
        let im = b.mul_ref(c).sub_ref(&a.mul_ref(d)) / den;
        Some(CRect { re, im })
    }
    /// The rectangle containing both (componentwise hull).
    pub fn hull(&self, other: &Self) -> Self {
        CRect {
            re: self.re.hull(&other.re),
            im: self.im.hull(&other.im),
        }
    }
    /// Contains every common point; `None` if the rectangles are disjoint.
    pub fn intersect(&self, other: &Self) -> Option<Self> {
        Some(CRect {
            re: self.re.intersect(&other.re)?,
            im: self.im.intersect(&other.im)?,
        })
    }
    /// `true` only if `self ⊆ other` is proven.
    pub fn subset(&self, other: &Self) -> bool {
        self.re.subset(&other.re) && self.im.subset(&other.im)
    }
    /// `true` only if `self` lies in the interior of `other` (proven).
    pub fn interior(&self, other: &Self) -> bool {
        self.re.interior(&other.re) && self.im.interior(&other.im)
    }
    /// The midpoint as an exact point rectangle (a point of the set).
    pub fn mid(&self) -> Self {
        CRect {
            re: self.re.mid(),
            im: self.im.mid(),
        }
    }
    /// A double approximation of the midpoint (not a bound).
    pub fn mid_c64(&self) -> Complex64 {
        Complex64::new(self.re.mid_f64(), self.im.mid_f64())
    }
    /// Upper bound of the larger of the widths of the real and imaginary parts.
    pub fn width_f64(&self) -> f64 {
        self.re.wid_f64().max(self.im.wid_f64())
    }
    /// Upper bound of the larger of the radii of the real and imaginary parts.
    pub fn rad_f64(&self) -> f64 {
        self.re.rad_f64().max(self.im.rad_f64())
    }
    /// The whole complex plane: an enclosure of anything.
    pub fn entire(prec: u32) -> Self {
        let e = R::entire(prec);
        CRect {
            re: e.clone(),
            im: e,
        }
    }
}

impl CInterval {
    /// Exactly the point `re + i·im` (finite doubles).
    pub fn point(re: f64, im: f64) -> Self {
        CRect {
            re: ival(re, re),
            im: ival(im, im),
        }
    }
    /// Exactly 0.
    pub fn zero() -> Self {
        Self::point(0.0, 0.0)
    }
    /// Exactly 1.
    pub fn one() -> Self {
        Self::point(1.0, 0.0)
    }
    /// Exactly i.
    pub fn i() -> Self {
        Self::point(0.0, 1.0)
    }
    /// Upper bound of |z| over the rectangle.
    pub fn mag(&self) -> f64 {
        self.mag_f64()
    }
    /// Lower bound of |z| over the rectangle.
    pub fn mig(&self) -> f64 {
        self.mig_f64()
    }
}

impl MpCInterval {
    /// Contains the f64 rectangle `z` at `prec` bits (exact for finite endpoints).
    pub fn from_cinterval(z: &CInterval, prec: u32) -> Self {
        CRect {
            re: MpInterval::from_interval(z.re, prec),
            im: MpInterval::from_interval(z.im, prec),
        }
    }
    /// Contains this rectangle, outward rounded to doubles.
    pub fn to_cinterval(&self) -> CInterval {
        CRect {
            re: self.re.to_interval(),
            im: self.im.to_interval(),
        }
    }
}

impl<R: RealScalar> Add for CRect<R> {
    type Output = Self;
    /// Contains `z + w`.
    fn add(self, rhs: Self) -> Self {
        CRect {
            re: self.re.add_ref(&rhs.re),
            im: self.im.add_ref(&rhs.im),
        }
    }
}
impl<R: RealScalar> Sub for CRect<R> {
    type Output = Self;
    /// Contains `z − w`.
    fn sub(self, rhs: Self) -> Self {
        CRect {
            re: self.re.sub_ref(&rhs.re),
            im: self.im.sub_ref(&rhs.im),
        }
    }
}
impl<R: RealScalar> Neg for CRect<R> {
    type Output = Self;
    /// Exactly `−z`.
    fn neg(self) -> Self {
        CRect {
            re: -self.re,
            im: -self.im,
        }
    }
}
impl<R: RealScalar> Mul for CRect<R> {
    type Output = Self;
    /// Contains `z·w = (ac − bd) + i(ad + bc)`.
    fn mul(self, rhs: Self) -> Self {
        self.mul_rect(&rhs)
    }
}

impl<R: RealScalar> CRect<R> {
    /// Contains `z·w` (by reference).
    pub fn mul_rect(&self, rhs: &Self) -> Self {
        let (a, b, c, d) = (&self.re, &self.im, &rhs.re, &rhs.im);
        CRect {
            re: a.mul_ref(c).sub_ref(&b.mul_ref(d)),
            im: a.mul_ref(d).add_ref(&b.mul_ref(c)),
        }
    }
}
impl<R: RealScalar> Div for CRect<R> {
    type Output = Self;
    /// Contains `z / w`; the WHOLE PLANE when `w` contains 0 (use `checked_div` to detect that).
    fn div(self, rhs: Self) -> Self {
        let p = self.precision().max(rhs.precision());
        self.checked_div(&rhs).unwrap_or_else(|| Self::entire(p))
    }
}

macro_rules! ref_ops {
    ($($tr:ident $f:ident),*) => {$(
        impl<'a, R: RealScalar> $tr<&'a CRect<R>> for &'a CRect<R> {
            type Output = CRect<R>;
            fn $f(self, rhs: &'a CRect<R>) -> CRect<R> {
                $tr::$f(self.clone(), rhs.clone())
            }
        }
        impl<'a, R: RealScalar> $tr<&'a CRect<R>> for CRect<R> {
            type Output = CRect<R>;
            fn $f(self, rhs: &'a CRect<R>) -> CRect<R> {
                $tr::$f(self, rhs.clone())
            }
        }
    )*};
}
ref_ops!(Add add, Sub sub, Div div);

impl<'a, R: RealScalar> Mul<&'a CRect<R>> for &'a CRect<R> {
    type Output = CRect<R>;
    fn mul(self, rhs: &'a CRect<R>) -> CRect<R> {
        self.mul_rect(rhs)
    }
}
impl<'a, R: RealScalar> Mul<&'a CRect<R>> for CRect<R> {
    type Output = CRect<R>;
    fn mul(self, rhs: &'a CRect<R>) -> CRect<R> {
        self.mul_rect(rhs)
    }
}

impl<R: RealScalar> Neg for &CRect<R> {
    type Output = CRect<R>;
    fn neg(self) -> CRect<R> {
        -(self.clone())
    }
}
