//! Taylor jets of history functions: the expression language itself ([`Expr`], its grammar and
//! parser) lives in the model crate, since model files name history functions; this module adds
//! the automatic-differentiation recurrences, generic over `f64` and [`Interval`], and a rigorous
//! Taylor enclosure of a function on a step ([`ExprJet::enclose_step`]).

use inari::Interval;
use std::ops::{Add, Div, Mul, Neg, Sub};

pub use hopfcert_model::expr::{Expr, ExprError, Func};

/// Evaluation of an [`Expr`] in time: values, scaled Taylor jets and step enclosures.
pub trait ExprJet {
    /// The value at time `t` for agent `i` of `n` (floating point).
    fn value(&self, t: f64, i: usize, n: usize) -> f64;
    /// Scaled Taylor coefficients c_k = f^{(k)}(t)·h^k/k!, k = 0..=order, at a time `t` (for
    /// intervals: every c_k encloses the coefficient at every point of `t`).
    fn jet<C: JetNum>(&self, t: C, h: C, i: usize, n: usize, order: usize) -> Vec<C>;
    /// A rigorous Taylor enclosure on [t0, t0 + h]: `c` encloses the scaled coefficients at t0,
    /// `rem` the scaled coefficient of order + 1 at every point of the step; `None` when an
    /// enclosure is not finite.
    fn enclose_step(
        &self,
        t0: f64,
        h: f64,
        i: usize,
        n: usize,
        order: usize,
    ) -> Option<(Vec<Interval>, Interval)>;
}

/// The scalar operations the jet recurrences need; `f64` (floating point) and [`Interval`]
/// (every operation encloses the exact result).
pub trait JetNum:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The literal `text` (value `v` rounded to nearest); intervals enclose the decimal.
    fn lit(v: f64, text: &str) -> Self;
    /// An exactly representable integer.
    fn int(k: i64) -> Self;
    fn pi() -> Self;
    fn sin(&self) -> Self;
    fn cos(&self) -> Self;
    fn exp(&self) -> Self;
    fn tanh(&self) -> Self;
}

impl JetNum for f64 {
    fn lit(v: f64, _: &str) -> f64 {
        v
    }
    fn int(k: i64) -> f64 {
        k as f64
    }
    fn pi() -> f64 {
        std::f64::consts::PI
    }
    fn sin(&self) -> f64 {
        f64::sin(*self)
    }
    fn cos(&self) -> f64 {
        f64::cos(*self)
    }
    fn exp(&self) -> f64 {
        f64::exp(*self)
    }
    fn tanh(&self) -> f64 {
        f64::tanh(*self)
    }
}

impl JetNum for Interval {
    fn lit(v: f64, text: &str) -> Interval {
        format!("[{text}]")
            .parse::<Interval>()
            .ok()
            .filter(|x| !x.is_empty())
            .unwrap_or_else(|| {
                // unreachable for lexed literals; widen the rounded value by one ulp each side
                let lo = v - v.abs() * f64::EPSILON - f64::MIN_POSITIVE;
                let hi = v + v.abs() * f64::EPSILON + f64::MIN_POSITIVE;
                Interval::try_from((lo, hi)).unwrap_or(Interval::ENTIRE)
            })
    }
    fn int(k: i64) -> Interval {
        // |k| ≤ 2^53 in every use (orders, agent indices), hence exact
        let v = k as f64;
        Interval::try_from((v, v)).unwrap_or(Interval::ENTIRE)
    }
    fn pi() -> Interval {
        Interval::PI
    }
    fn sin(&self) -> Interval {
        Interval::sin(*self)
    }
    fn cos(&self) -> Interval {
        Interval::cos(*self)
    }
    fn exp(&self) -> Interval {
        Interval::exp(*self)
    }
    fn tanh(&self) -> Interval {
        Interval::tanh(*self)
    }
}

fn jmul<C: JetNum>(a: &[C], b: &[C]) -> Vec<C> {
    (0..a.len())
        .map(|k| {
            let mut s = a[0].clone() * b[k].clone();
            for j in 1..=k {
                s = s + a[j].clone() * b[k - j].clone();
            }
            s
        })
        .collect()
}

/// The jet of f(x) from the jet `x` (scaled coefficients): the recurrences of exp, sin/cos
/// and tanh through t·(f∘x)' = f'(x)·t·x'.
fn call_jet<C: JetNum>(f: Func, x: &[C]) -> Vec<C> {
    let len = x.len();
    // j·x_j, the coefficients of t·x'(t) (scaled)
    let dx: Vec<C> = (0..len).map(|j| C::int(j as i64) * x[j].clone()).collect();
    let conv = |u: &[C], k: usize| {
        let mut s = dx[1].clone() * u[k - 1].clone();
        for j in 2..=k {
            s = s + dx[j].clone() * u[k - j].clone();
        }
        s / C::int(k as i64)
    };
    match f {
        Func::Exp => {
            let mut e = vec![x[0].exp()];
            for k in 1..len {
                let v = conv(&e, k);
                e.push(v);
            }
            e
        }
        Func::Sin | Func::Cos => {
            let mut s = vec![x[0].sin()];
            let mut c = vec![x[0].cos()];
            for k in 1..len {
                let sk = conv(&c, k);
                let ck = -conv(&s, k);
                s.push(sk);
                c.push(ck);
            }
            if f == Func::Sin {
                s
            } else {
                c
            }
        }
        Func::Tanh => {
            // y' = u x' with u = 1 − y²
            let y0 = x[0].tanh();
            let mut y = vec![y0.clone()];
            let mut u = vec![C::int(1) - y0.clone() * y0];
            for k in 1..len {
                let yk = conv(&u, k);
                y.push(yk);
                let mut sq = y[0].clone() * y[k].clone();
                for j in 1..=k {
                    sq = sq + y[j].clone() * y[k - j].clone();
                }
                u.push(-sq);
            }
            y
        }
    }
}

fn jdiv<C: JetNum>(a: &[C], b: &[C]) -> Vec<C> {
    let mut q: Vec<C> = Vec::with_capacity(a.len());
    for k in 0..a.len() {
        let mut s = a[k].clone();
        for j in 1..=k {
            s = s - b[j].clone() * q[k - j].clone();
        }
        q.push(s / b[0].clone());
    }
    q
}

impl ExprJet for Expr {
    /// The value at time `t` for agent `i` of `n` (floating point).
    fn value(&self, t: f64, i: usize, n: usize) -> f64 {
        self.jet::<f64>(t, 1.0, i, n, 0)[0]
    }

    /// Scaled Taylor coefficients c_k = f^{(k)}(t)·h^k/k!, k = 0..=order, at a time `t` (for
    /// intervals: every c_k encloses the coefficient at every point of `t`).
    fn jet<C: JetNum>(&self, t: C, h: C, i: usize, n: usize, order: usize) -> Vec<C> {
        let len = order + 1;
        let zero = C::int(0);
        let konst = |v: C| {
            let mut c = vec![zero.clone(); len];
            c[0] = v;
            c
        };
        match self {
            Expr::Num(v, s) => konst(C::lit(*v, s)),
            Expr::I => konst(C::int(i as i64)),
            Expr::N => konst(C::int(n as i64)),
            Expr::Pi => konst(C::pi()),
            Expr::T => {
                let mut c = konst(t);
                if len > 1 {
                    c[1] = h;
                }
                c
            }
            Expr::Neg(a) => a.jet(t, h, i, n, order).into_iter().map(|x| -x).collect(),
            Expr::Add(a, b) | Expr::Sub(a, b) => {
                let x = a.jet(t.clone(), h.clone(), i, n, order);
                let y = b.jet(t, h, i, n, order);
                let add = matches!(self, Expr::Add(..));
                x.into_iter()
                    .zip(y)
                    .map(|(p, q)| if add { p + q } else { p - q })
                    .collect()
            }
            Expr::Mul(a, b) => jmul(
                &a.jet(t.clone(), h.clone(), i, n, order),
                &b.jet(t, h, i, n, order),
            ),
            Expr::Div(a, b) => jdiv(
                &a.jet(t.clone(), h.clone(), i, n, order),
                &b.jet(t, h, i, n, order),
            ),
            Expr::Pow(a, k) => {
                let x = a.jet(t, h, i, n, order);
                let mut p = konst(C::int(1));
                for _ in 0..k.unsigned_abs() {
                    p = jmul(&p, &x);
                }
                if *k < 0 {
                    p = jdiv(&konst(C::int(1)), &p);
                }
                p
            }
            Expr::Call(f, a) => call_jet(*f, &a.jet(t, h, i, n, order)),
        }
    }

    /// A rigorous Taylor enclosure of the function on the step [t0, t0 + h]: coefficients
    /// c_0..c_order enclosing the scaled Taylor coefficients at t0 and `rem` enclosing the scaled
    /// coefficient of order + 1 at every point of the step, so that f(t0 + σh) ∈ Σ c_k σ^k +
    /// rem·σ^{order+1} for σ ∈ [0, 1] (Taylor's theorem, Lagrange remainder). Returns None when
    /// an enclosure is not finite (e.g. a division by an interval containing 0).
    fn enclose_step(
        &self,
        t0: f64,
        h: f64,
        i: usize,
        n: usize,
        order: usize,
    ) -> Option<(Vec<Interval>, Interval)> {
        let p = |x: f64| Interval::try_from((x, x)).ok();
        let (ti, hi) = (p(t0)?, p(h)?);
        let tr = p(t0)?.convex_hull(p(t0)? + hi);
        let c = self.jet(ti, hi, i, n, order);
        let r = self.jet(tr, hi, i, n, order + 1)[order + 1];
        let fin = |x: &Interval| !x.is_empty() && x.inf().is_finite() && x.sup().is_finite();
        if c.iter().all(fin) && fin(&r) {
            Some((c, r))
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_evaluates() {
        let e = Expr::parse("0.1*sin(2*t)+0.01*i").unwrap();
        assert!((e.value(0.3, 2, 6) - (0.1 * (0.6f64).sin() + 0.02)).abs() < 1e-16);
        let e = Expr::parse(" -t^2 / (1 + t^2) + exp(-t) * cos(pi*i/n) - tanh(t)^-1 ").unwrap();
        let t = 0.7f64;
        let v = -t * t / (1.0 + t * t) + (-t).exp() * (std::f64::consts::PI * 1.0 / 3.0).cos()
            - 1.0 / t.tanh();
        assert!((e.value(t, 1, 3) - v).abs() < 1e-14);
        assert!((Expr::parse("2e-1").unwrap().value(0.0, 0, 1) - 0.2).abs() == 0.0);
    }

    #[test]
    fn errors_say_where() {
        for (s, col, word) in [
            ("", 1, "empty"),
            ("0.1*sinx(t)", 5, "unknown name 'sinx'"),
            ("1 +", 4, "end"),
            ("(t", 3, "')'"),
            ("t^0.5", 3, "exponent"),
            ("t^99", 3, "exponent"),
            ("2 t", 3, "unexpected 't'"),
            ("t # 1", 3, "unexpected"),
            ("1e", 3, "exponent"),
            ("sin t", 5, "'('"),
            ("1e999", 1, "not finite"),
        ] {
            let e = Expr::parse(s).unwrap_err();
            assert!(
                e.message.contains(word) && e.column == col,
                "{s:?}: {e} (column {})",
                e.column
            );
        }
        let deep = "(".repeat(500) + "t" + &")".repeat(500);
        assert!(Expr::parse(&deep).unwrap_err().message.contains("nested"));
        let long = "t+".repeat(3000) + "t";
        assert!(Expr::parse(&long).is_err());
    }

    /// The jets are the Taylor coefficients: compare with a finite difference-free check,
    /// the polynomial against the function, and with known series.
    #[test]
    fn jets_are_taylor_coefficients() {
        let e = Expr::parse("exp(sin(t)) * tanh(0.5*t) / (2 + cos(3*t)) + t^3").unwrap();
        let (t0, h) = (-0.4, 0.05);
        let c = e.jet::<f64>(t0, h, 0, 1, 24);
        for s in [0.0, 0.25, 0.5, 1.0] {
            let p: f64 = c.iter().rev().fold(0.0, |a, ck| a * s + ck);
            assert!((p - e.value(t0 + s * h, 0, 1)).abs() < 1e-15, "{s}");
        }
        // exp(t): 1/k!
        let c = Expr::parse("exp(t)")
            .unwrap()
            .jet::<f64>(0.0, 1.0, 0, 1, 10);
        let mut f = 1.0;
        for (k, ck) in c.iter().enumerate() {
            if k > 0 {
                f *= k as f64;
            }
            assert!((ck - 1.0 / f).abs() < 1e-16);
        }
        // tanh(t) = t − t³/3 + 2t⁵/15 − …
        let c = Expr::parse("tanh(t)")
            .unwrap()
            .jet::<f64>(0.0, 1.0, 0, 1, 5);
        assert!((c[1] - 1.0).abs() < 1e-16 && (c[3] + 1.0 / 3.0).abs() < 1e-16);
        assert!((c[5] - 2.0 / 15.0).abs() < 1e-16 && c[2].abs() < 1e-16);
    }

    #[test]
    fn step_enclosure_contains_the_function() {
        let e = Expr::parse("0.1*sin(2*t) + 0.01*i + exp(-t)/(3+t)").unwrap();
        let (t0, h, order) = (-1.0, 0.25, 6);
        let (c, r) = e.enclose_step(t0, h, 2, 4, order).unwrap();
        for k in 0..=64 {
            let s = k as f64 / 64.0;
            let si = Interval::try_from((s, s)).unwrap();
            let mut acc = r;
            for ck in c.iter().rev() {
                acc = acc * si + *ck;
            }
            // the exact value, computed with the interval jet at the point
            let ti =
                Interval::try_from((t0, t0)).unwrap() + Interval::try_from((s * h, s * h)).unwrap();
            let v = e.jet(ti, Interval::try_from((1.0, 1.0)).unwrap(), 2, 4, 0)[0];
            assert!(
                !(acc.inf() > v.sup() || acc.sup() < v.inf()),
                "{s}: {acc:?} vs {v:?}"
            );
        }
        assert!(r.wid() < 1e-5 && r.mag() > 0.0);
        // a pole on the step: no enclosure
        assert!(Expr::parse("1/t")
            .unwrap()
            .enclose_step(-0.1, 0.25, 0, 1, 4)
            .is_none());
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// The step enclosure contains the function (its rigorous point value) on the whole step,
        /// and its polynomial matches the floating-point jet.
        #[test]
        fn step_enclosure_contains_random_functions(
            a in -3.0f64..3.0, b in -4.0f64..4.0, c in -1.0f64..1.0,
            t0 in -5.0f64..0.0, h in 0.01f64..0.5, order in 1usize..12,
        ) {
            let text = format!("{a}*sin({b}*t) + exp({c}*t)/(2+cos(t)) - tanh({a}*t)^2*i");
            let e = Expr::parse(&text).unwrap();
            let (cs, r) = e.enclose_step(t0, h, 1, 3, order).unwrap();
            let pt = |x: f64| Interval::try_from((x, x)).unwrap();
            for k in 0..=16 {
                let s = k as f64 / 16.0;
                let mut acc = r;
                for ck in cs.iter().rev() {
                    acc = acc * pt(s) + *ck;
                }
                let v = e.jet(pt(t0) + pt(s) * pt(h), pt(1.0), 1, 3, 0)[0];
                proptest::prop_assert!(acc.inf() <= v.sup() && v.inf() <= acc.sup(),
                    "{text} at s = {s}: {acc:?} vs {v:?}");
            }
            let f = e.jet::<f64>(t0, h, 1, 3, order);
            for (ck, fk) in cs.iter().zip(&f) {
                proptest::prop_assert!(ck.inf() - 1e-12 * (1.0 + fk.abs()) <= *fk && *fk <= ck.sup() + 1e-12 * (1.0 + fk.abs()));
            }
        }
    }
}
