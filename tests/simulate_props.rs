//! Property tests: affine forms enclose every admissible value; Taylor recurrences match
//! direct evaluation.

use hopfcert::simulate::affine::Aff;
use hopfcert::simulate::series::{shape_coef, Coeff, Shape};
use inari::Interval;
use proptest::prelude::*;

fn form(c: f64, a: [f64; 3], err: f64) -> Aff {
    let mut f = Aff::from_interval(Interval::try_from((c, c)).unwrap());
    f.terms = a
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(s, v)| (s as u32, Interval::try_from((*v, *v)).unwrap()))
        .collect();
    f.err = err.abs();
    f
}

fn value(c: f64, a: [f64; 3], err: f64, e: [f64; 3], d: f64) -> f64 {
    c + a[0] * e[0] + a[1] * e[1] + a[2] * e[2] + err.abs() * d
}

fn inside(x: f64, r: Interval) -> bool {
    let slack = 1e-12 * (1.0 + x.abs());
    r.inf() - slack <= x && x <= r.sup() + slack
}

proptest! {
    #[test]
    fn affine_operations_enclose(
        c1 in -2.0f64..2.0, a1 in prop::array::uniform3(-0.3f64..0.3), r1 in 0.0f64..0.1,
        c2 in 1.0f64..3.0, a2 in prop::array::uniform3(-0.3f64..0.3), r2 in 0.0f64..0.1,
        e in prop::array::uniform3(-1.0f64..1.0), d1 in -1.0f64..1.0, d2 in -1.0f64..1.0,
    ) {
        let (x, y) = (form(c1, a1, r1), form(c2, a2, r2));
        let (xv, yv) = (value(c1, a1, r1, e, d1), value(c2, a2, r2, e, d2));
        prop_assert!(inside(xv + yv, (x.clone() + y.clone()).range()));
        prop_assert!(inside(xv - yv, (x.clone() - y.clone()).range()));
        prop_assert!(inside(xv * yv, (x.clone() * y.clone()).range()));
        prop_assert!(inside(xv / yv, (x.clone() / y.clone()).range()));
        prop_assert!(inside(xv.tanh(), x.tanh().range()));
        prop_assert!(inside(xv.sin(), x.sin().range()));
        prop_assert!(inside(xv.cos(), x.cos().range()));
        prop_assert!(inside(xv.atan(), x.atan().range()));
        prop_assert!(inside(xv * 7.0 / 3.0, x.mul_int(7).div_int(3).range()));
        // symbolize and condense keep the enclosure
        let mut z = x.clone() * y.clone();
        z.symbolize(9);
        prop_assert!(inside(xv * yv, z.range()));
        let mut w = x.clone();
        w.condense(&|s| s == 1);
        prop_assert!(inside(xv, w.range()));
    }

    #[test]
    fn shape_series_match_direct_evaluation(
        u0 in -1.5f64..1.5, u1 in -1.0f64..1.0, u2 in -1.0f64..1.0, t in -0.05f64..0.05,
    ) {
        let mut u = vec![0.0; 16];
        u[0] = u0;
        u[1] = u1;
        u[2] = u2;
        let direct_u = u0 + u1 * t + u2 * t * t;
        for (shape, f) in [(Shape::Tanh, f64::tanh as fn(f64) -> f64), (Shape::Sin, f64::sin), (Shape::Atan, f64::atan), (Shape::Linear, |v| v)] {
            let mut y = vec![0.0; 16];
            let mut aux = vec![0.0; 16];
            for k in 0..16 {
                shape_coef(shape, &u, &mut y, &mut aux, k);
            }
            let sum: f64 = y.iter().enumerate().map(|(k, c)| c * t.powi(k as i32)).sum();
            prop_assert!((sum - f(direct_u)).abs() < 1e-13, "{:?}: {} vs {}", shape, sum, f(direct_u));
        }
    }
}
