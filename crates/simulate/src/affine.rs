//! First-order Taylor models (affine forms) over inari intervals, for the verified integrator.
//!
//! A form is c + Σ_s a_s e_s + [−r, r]: the e_s ∈ [−1, 1] are noise symbols shared between
//! forms (so correlations survive, which controls the wrapping effect), the private error
//! [−r, r] is independent of everything. Every operation encloses: for all values of the shared
//! symbols and all admissible private errors of the operands, the exact result is represented
//! by the result for the same shared symbols and some admissible private error. Coefficients are
//! intervals, so rounding is absorbed by inari's outward rounding.

use super::series::{Coeff, Konst};
use inari::Interval;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// An affine form with interval coefficients.
#[derive(Clone, Debug)]
pub struct Aff {
    pub c: Interval,
    /// (symbol, coefficient), sorted by symbol.
    pub terms: Vec<(u32, Interval)>,
    /// Radius of the private error (≥ 0, an upper bound).
    pub err: f64,
}

/// The point interval x; the whole line for a non-finite x (so a blow-up stays an enclosure
/// instead of a panic).
fn pt(x: f64) -> Interval {
    Interval::try_from((x, x)).unwrap_or(Interval::ENTIRE)
}

/// Upper bound of a + b for non-negative doubles (+∞ if either is not finite).
fn up_add(a: f64, b: f64) -> f64 {
    if !(a.is_finite() && b.is_finite()) {
        return f64::INFINITY;
    }
    (pt(a) + pt(b)).sup()
}

/// Upper bound of a·b for non-negative doubles (+∞ if either is not finite).
fn up_mul(a: f64, b: f64) -> f64 {
    if !(a.is_finite() && b.is_finite()) {
        return f64::INFINITY;
    }
    (pt(a) * pt(b)).sup()
}

impl Aff {
    /// The interval `x`, exactly, with no symbols.
    pub fn from_interval(x: Interval) -> Aff {
        Aff {
            c: x,
            terms: vec![],
            err: 0.0,
        }
    }
    /// The whole line: a sound stand-in for a coefficient that is not known.
    pub fn unknown() -> Aff {
        Aff::from_interval(Interval::ENTIRE)
    }
    pub fn point(x: f64) -> Aff {
        Aff::from_interval(pt(x))
    }
    /// mid(x) + rad(x)·e_sym: encloses x with a new shared symbol.
    pub fn with_symbol(x: Interval, sym: u32) -> Aff {
        let m = x.mid();
        let r = (x - pt(m)).mag();
        let mut a = Aff::from_interval(pt(m));
        if !r.is_finite() {
            a.err = f64::INFINITY;
        } else if r > 0.0 {
            a.terms.push((sym, pt(r)));
        }
        a
    }
    /// Σ |a_s| + r, an upper bound of the deviation from the centre.
    pub fn radius(&self) -> f64 {
        let mut s = self.err;
        for (_, a) in &self.terms {
            s = up_add(s, a.mag());
        }
        s
    }
    /// Replaces every symbol's interval coefficient by its midpoint, moving the radius into the
    /// private error (sound: (m + δ)e with |δ| ≤ r, |e| ≤ 1 differs from m·e by at most r).
    pub fn midpoint_terms(&mut self) {
        let mut e = self.err;
        for (_, a) in self.terms.iter_mut() {
            let m = a.mid();
            e = up_add(e, (*a - pt(m)).mag());
            *a = pt(m);
        }
        self.err = e;
    }
    /// An upper bound of the private part: the private error plus the centre's radius.
    pub fn private_radius(&self) -> f64 {
        up_add(self.err, (self.c - pt(self.c.mid())).mag())
    }
    /// An interval containing every value the form represents.
    pub fn range(&self) -> Interval {
        let r = self.radius();
        self.c + Interval::try_from((-r, r)).unwrap_or(Interval::ENTIRE)
    }
    /// Moves the private error and the centre's width into a new shared symbol.
    pub fn symbolize(&mut self, sym: u32) {
        let m = self.c.mid();
        let r = up_add(self.err, (self.c - pt(m)).mag());
        self.c = pt(m);
        self.err = 0.0;
        if !r.is_finite() {
            self.err = f64::INFINITY;
        } else if r > 0.0 {
            self.terms.push((sym, pt(r)));
        }
    }
    /// Drops the symbols for which `drop(sym)` holds, moving their magnitude into the private
    /// error (sound: the private error may take any value in its range).
    pub fn condense(&mut self, drop: &dyn Fn(u32) -> bool) {
        let mut e = self.err;
        self.terms.retain(|(s, a)| {
            if drop(*s) {
                e = up_add(e, a.mag());
                false
            } else {
                true
            }
        });
        self.err = e;
    }
    fn scale_iv(&self, k: Interval) -> Aff {
        Aff {
            c: self.c * k,
            terms: self.terms.iter().map(|(s, a)| (*s, *a * k)).collect(),
            err: up_mul(self.err, k.mag()),
        }
    }
    fn combine(&self, o: &Aff, sign: f64) -> Aff {
        let sg = pt(sign);
        let mut terms = Vec::with_capacity(self.terms.len() + o.terms.len());
        let (mut i, mut j) = (0, 0);
        while i < self.terms.len() || j < o.terms.len() {
            if j == o.terms.len() || (i < self.terms.len() && self.terms[i].0 < o.terms[j].0) {
                terms.push(self.terms[i]);
                i += 1;
            } else if i == self.terms.len() || o.terms[j].0 < self.terms[i].0 {
                terms.push((o.terms[j].0, o.terms[j].1 * sg));
                j += 1;
            } else {
                terms.push((self.terms[i].0, self.terms[i].1 + o.terms[j].1 * sg));
                i += 1;
                j += 1;
            }
        }
        Aff {
            c: self.c + o.c * sg,
            terms,
            err: up_add(self.err, o.err),
        }
    }
    /// f(self) for a C¹ function by the mean-value linearisation at the centre's midpoint y0:
    /// f(y) ∈ f(y0) + f'(y0)(y − y0) + (f'(Y) − f'(y0))(Y − y0), Y the range.
    fn unary(&self, f: &dyn Fn(Interval) -> Interval, df: &dyn Fn(Interval) -> Interval) -> Aff {
        let y0 = pt(self.c.mid());
        let yr = self.range();
        let fy0 = f(y0);
        let d0 = df(y0);
        if self.terms.is_empty() && self.err == 0.0 {
            return Aff::from_interval(f(self.c));
        }
        let rem = (df(yr) - d0) * (yr - y0);
        let mut out = Aff {
            c: fy0 + d0 * (self.c - y0),
            terms: self.terms.iter().map(|(s, a)| (*s, *a * d0)).collect(),
            err: up_mul(self.err, d0.mag()),
        };
        out.err = up_add(out.err, rem.mag());
        out
    }
    /// 1/self (the range must not contain 0; otherwise the result is unbounded and the caller's
    /// checks fail).
    pub fn recip(&self) -> Aff {
        self.unary(&|y| y.recip(), &|y| -(y.sqr().recip()))
    }
}

impl Add for Aff {
    type Output = Aff;
    fn add(self, o: Aff) -> Aff {
        self.combine(&o, 1.0)
    }
}
impl Sub for Aff {
    type Output = Aff;
    fn sub(self, o: Aff) -> Aff {
        self.combine(&o, -1.0)
    }
}
impl Neg for Aff {
    type Output = Aff;
    fn neg(self) -> Aff {
        self.scale_iv(pt(-1.0))
    }
}
impl Mul for Aff {
    type Output = Aff;
    fn mul(self, o: Aff) -> Aff {
        if self.terms.is_empty() && self.err == 0.0 {
            return o.scale_iv(self.c);
        }
        if o.terms.is_empty() && o.err == 0.0 {
            return self.scale_iv(o.c);
        }
        // (c1 + A + δ1)(c2 + B + δ2) = c1c2 + c1B + c2A + [c1δ2 + c2δ1 + (A+δ1)(B+δ2)]
        let (c1, c2) = (self.c, o.c);
        let mut terms = Vec::with_capacity(self.terms.len() + o.terms.len());
        let (mut i, mut j) = (0, 0);
        while i < self.terms.len() || j < o.terms.len() {
            if j == o.terms.len() || (i < self.terms.len() && self.terms[i].0 < o.terms[j].0) {
                terms.push((self.terms[i].0, self.terms[i].1 * c2));
                i += 1;
            } else if i == self.terms.len() || o.terms[j].0 < self.terms[i].0 {
                terms.push((o.terms[j].0, o.terms[j].1 * c1));
                j += 1;
            } else {
                terms.push((self.terms[i].0, self.terms[i].1 * c2 + o.terms[j].1 * c1));
                i += 1;
                j += 1;
            }
        }
        let mut err = up_add(up_mul(self.err, c2.mag()), up_mul(o.err, c1.mag()));
        err = up_add(err, up_mul(self.radius(), o.radius()));
        Aff {
            c: c1 * c2,
            terms,
            err,
        }
    }
}
impl Div for Aff {
    type Output = Aff;
    fn div(self, o: Aff) -> Aff {
        if o.terms.is_empty() && o.err == 0.0 {
            return self.scale_iv(o.c.recip());
        }
        self * o.recip()
    }
}

impl Coeff for Aff {
    fn zero() -> Aff {
        Aff::point(0.0)
    }
    fn konst(k: &Konst) -> Aff {
        Aff::from_interval(Interval::try_from((k.lo, k.hi)).unwrap_or(Interval::ENTIRE))
    }
    fn mul_int(&self, m: i64) -> Aff {
        self.scale_iv(pt(m as f64))
    }
    fn div_int(&self, m: i64) -> Aff {
        self.scale_iv(pt(m as f64).recip())
    }
    fn tanh(&self) -> Aff {
        self.unary(&|y| y.tanh(), &|y| pt(1.0) - y.tanh().sqr())
    }
    fn sin(&self) -> Aff {
        self.unary(&|y| y.sin(), &|y| y.cos())
    }
    fn cos(&self) -> Aff {
        self.unary(&|y| y.cos(), &|y| -y.sin())
    }
    fn atan(&self) -> Aff {
        self.unary(&|y| y.atan(), &|y| (pt(1.0) + y.sqr()).recip())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blow_up_gives_unbounded_enclosure_not_panic() {
        let x = Aff::with_symbol(Interval::try_from((-1.0, 1.0)).unwrap(), 0);
        let y = Aff::point(1.0) / x.clone();
        let z = y.clone() * y + Aff::point(1e308) * Aff::point(1e308);
        let mut w = z.clone();
        w.symbolize(5);
        assert!(
            w.range().sup() == f64::INFINITY
                || w.range().is_empty()
                || w.range().wid().is_infinite()
        );
    }

    fn sample(a: &Aff, e: &[f64], d: f64) -> f64 {
        // a representative value: centre midpoint, shared symbols at e, private error d·r
        let mut v = a.c.mid();
        for (s, c) in &a.terms {
            v += c.mid() * e[*s as usize];
        }
        v + d * a.err
    }

    #[test]
    fn midpoint_terms_keeps_every_value() {
        // x = 1 + [0.5, 0.75]·e0 − [0.1, 0.3]·e1: every value with a coefficient in its
        // interval must stay representable once the coefficients are points
        let mut x = Aff::point(1.0);
        x.terms = vec![
            (0, Interval::try_from((0.5, 0.75)).unwrap()),
            (1, Interval::try_from((-0.3, -0.1)).unwrap()),
        ];
        let before = x.range();
        let mut y = x.clone();
        y.midpoint_terms();
        assert!(y.terms.iter().all(|(_, a)| a.wid() == 0.0));
        assert!((y.err - 0.225).abs() < 1e-15, "private error {}", y.err);
        assert!(before.subset(y.range()));
        for (a0, a1, e0, e1) in [
            (0.5, -0.3, 1.0, 1.0),
            (0.75, -0.1, -1.0, 1.0),
            (0.6, -0.2, 0.3, -0.7),
        ] {
            let v: f64 = 1.0 + a0 * e0 + a1 * e1;
            let m = 1.0 + 0.625 * e0 - 0.2 * e1;
            assert!(
                (v - m).abs() <= y.err + 1e-15,
                "{v} not within {} of {m}",
                y.err
            );
        }
    }

    #[test]
    fn correlations_cancel_and_products_enclose() {
        let x = Aff::with_symbol(Interval::try_from((0.9, 1.1)).unwrap(), 0);
        let y = Aff::with_symbol(Interval::try_from((-0.2, 0.4)).unwrap(), 1);
        let d = x.clone() - x.clone();
        assert!(d.range().mag() < 1e-15);
        let p =
            x.clone() * y.clone() + x.clone().tanh() - (y.clone() / (x.clone() + Aff::point(1.0)));
        for &ex in &[-1.0, -0.3, 0.5, 1.0] {
            for &ey in &[-1.0, 0.0, 0.7, 1.0] {
                let xv = 1.0 + 0.1 * ex;
                let yv = 0.1 + 0.3 * ey;
                let want = xv * yv + xv.tanh() - yv / (xv + 1.0);
                assert!(p.range().contains(want), "{want} not in {:?}", p.range());
                let _ = sample(&p, &[ex, ey], 0.0);
            }
        }
        // the linear part is tight: width well below the naive interval evaluation's
        assert!(p.range().wid() < 0.9);
        let s = x.sin() * y.cos() + y.atan();
        let want = 1.05f64.sin() * 0.25f64.cos() + 0.25f64.atan();
        assert!(s.range().contains(want));
    }
}
