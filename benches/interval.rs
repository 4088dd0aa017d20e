//! Cost of one `eval_jet` of the UAV characteristic function (component V2 of the default model:
//! a_j = a + μ = 1 − 1/2, b = 1, τ = 1) near its first critical point, in f64 intervals and at
//! 30 and 50 digits; also the plain-double (non-rigorous) evaluation and φ alone.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hopfcert::charfn::{kinds, CharFn, Kernel, RatInterval, Term};
use hopfcert::interval::*;
use num_complex::Complex64;
use rug::Rational;

fn uav() -> hopfcert::charfn::CharFn {
    let a_j = RatInterval::point(Rational::from((1, 2)));
    let b = RatInterval::point(Rational::from(1));
    kinds::distributed(&a_j, &b, &Rational::from(1))
}

fn bench(c: &mut Criterion) {
    let f = uav();
    let (alpha0, beta0) = (1.6, 2.1);
    let r = 1e-10;

    let alpha = Interval::from_f64_bounds(alpha0 - r, alpha0 + r, 53);
    let lam = CInterval::new(
        Interval::from_f64_bounds(-r, r, 53),
        Interval::from_f64_bounds(beta0 - r, beta0 + r, 53),
    );
    c.bench_function("eval_jet uav f64 interval (compile each call)", |bch| {
        bch.iter(|| f.eval_jet(black_box(&alpha), black_box(&lam)))
    });
    let comp = f.compile::<Interval>(53);
    c.bench_function("eval_jet uav f64 interval (compiled)", |bch| {
        bch.iter(|| comp.eval_jet(black_box(&alpha), black_box(&lam)))
    });
    c.bench_function("eval uav f64 interval (compiled)", |bch| {
        bch.iter(|| comp.eval(black_box(&alpha), black_box(&lam)))
    });
    let compf = f.compile::<f64>(53);
    let lf = Complex64::new(0.0, beta0);
    c.bench_function("eval_jet uav Complex64 (compiled, non-rigorous)", |bch| {
        bch.iter(|| compf.eval_jet(black_box(&alpha0), black_box(&lf)))
    });
    c.bench_function("f64 interval: complex exp", |bch| {
        bch.iter(|| black_box(&lam).exp())
    });
    c.bench_function("f64 interval: real exp (RealScalar)", |bch| {
        bch.iter(|| RealScalar::exp(black_box(&alpha)))
    });
    c.bench_function("f64 interval: real sin (RealScalar)", |bch| {
        bch.iter(|| RealScalar::sin(black_box(&alpha)))
    });
    c.bench_function("f64 interval: real exp (inari, MPFR endpoints)", |bch| {
        bch.iter(|| black_box(alpha).exp())
    });
    c.bench_function("f64 interval: complex div", |bch| {
        bch.iter(|| black_box(&lam).checked_div(black_box(&lam)))
    });
    c.bench_function("phi_jet f64 interval |z|~2", |bch| {
        bch.iter(|| phi_jet(black_box(&lam)))
    });
    let small = CInterval::new(
        Interval::from_f64_bounds(-r, r, 53),
        Interval::from_f64_bounds(0.3 - r, 0.3 + r, 53),
    );
    c.bench_function("phi_jet f64 interval |z|~0.3 (series)", |bch| {
        bch.iter(|| phi_jet(black_box(&small)))
    });

    // QPmR benchmark h(s) = 1.5s³ + 0.2s² + 20.1 + (s³ − 2.1s)e^{−1.3s} + 3.2s e^{−3.5s} + 1.4e^{−4.3s}
    let t = |c: (i64, i64), power: u32, kernel: Kernel| Term {
        coeff: vec![RatInterval::point(Rational::from(c))],
        power,
        kernel,
    };
    let e = |n: i64| Kernel::Exp {
        tau: Rational::from((n, 10)),
    };
    let qpmr = CharFn {
        terms: vec![
            t((3, 2), 3, Kernel::One),
            t((1, 5), 2, Kernel::One),
            t((201, 10), 0, Kernel::One),
            t((1, 1), 3, e(13)),
            t((-21, 10), 1, e(13)),
            t((16, 5), 1, e(35)),
            t((7, 5), 0, e(43)),
        ],
    };
    let qc = qpmr.compile::<Interval>(53);
    let zero = Interval::zero(53);
    let edge = CInterval::new(
        Interval::from_f64_bounds(-2.0, -1.9, 53),
        Interval::from_f64_bounds(3.0, 3.1, 53),
    );
    c.bench_function("eval QPmR f64 interval, 0.1-wide box", |bch| {
        bch.iter(|| qc.eval(black_box(&zero), black_box(&edge)))
    });

    for digits in [30u32, 50] {
        let p = bits_for_digits(digits);
        let rr = 10f64.powi(-(digits as i32) - 2);
        let mk = |m: f64| MpInterval::from_f64(m, p) + MpInterval::symmetric(rr, p);
        let alpha = mk(alpha0);
        let lam = MpCInterval::new(mk(0.0), mk(beta0));
        let comp = f.compile::<MpInterval>(p);
        c.bench_function(&format!("eval_jet uav {digits} digits (compiled)"), |bch| {
            bch.iter(|| comp.eval_jet(black_box(&alpha), black_box(&lam)))
        });
        c.bench_function(
            &format!("eval_jet uav {digits} digits (compile each call)"),
            |bch| bch.iter(|| f.eval_jet(black_box(&alpha), black_box(&lam))),
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
