//! Cost of one `eval_jet` of the UAV characteristic function (component V2 of the default model:
//! a_j = a + μ = 1 − 1/2, b = 1, τ = 1) near its first critical point, in f64 intervals and at
//! 30 and 50 digits; also the plain-double (non-rigorous) evaluation and φ alone.
//!
//! First prints the issue-11 ratios measured in the same run (median thread CPU time of 15
//! batches):
//! interval/f64 `eval_jet` (target ≤ 8×; 35× before the f64-core elementary functions), and
//! the rigorous exp and sin_cos (narrow, wide, point) against `f64::exp` / `f64::sin_cos`.

use criterion::{black_box, criterion_group, Criterion};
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
/// This thread's CPU time in seconds (immune to other processes sharing the cores).
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Median CPU nanoseconds per call of `f` over 15 batches of `n` calls.
fn ns_per_call(n: u32, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..15)
        .map(|_| {
            let s = thread_cpu();
            for _ in 0..n {
                f();
            }
            (thread_cpu() - s) * 1e9 / f64::from(n)
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[7]
}

/// The issue-11 ratios, printed before criterion's own report.
fn ratios() {
    let f = uav();
    let (alpha0, beta0, r) = (1.6, 2.1, 1e-10);
    let alpha = Interval::from_f64_bounds(alpha0 - r, alpha0 + r, 53);
    let lam = CInterval::new(
        Interval::from_f64_bounds(-r, r, 53),
        Interval::from_f64_bounds(beta0 - r, beta0 + r, 53),
    );
    let ci = f.compile::<Interval>(53);
    let cf = f.compile::<f64>(53);
    let lf = Complex64::new(0.0, beta0);
    let t_iv = ns_per_call(20_000, || {
        black_box(ci.eval_jet(black_box(&alpha), black_box(&lam)));
    });
    let t_f = ns_per_call(20_000, || {
        black_box(cf.eval_jet(black_box(&alpha0), black_box(&lf)));
    });
    println!(
        "ratio eval_jet uav: interval {t_iv:.0} ns / f64 {t_f:.0} ns = {:.1}x (target <= 8x)",
        t_iv / t_f
    );
    // one complex product: rectangles (inari bounds through `directed`) against Complex64
    let w = CInterval::new(
        Interval::from_f64_bounds(0.3 - r, 0.3 + r, 53),
        Interval::from_f64_bounds(-1.7 - r, -1.7 + r, 53),
    );
    let (zf, wf) = (Complex64::new(1e-3, beta0), Complex64::new(0.3, -1.7));
    let t_cm = ns_per_call(200_000, || {
        black_box(black_box(lam).mul_rect(black_box(&w)));
    });
    let t_fm = ns_per_call(200_000, || {
        black_box(black_box(zf) * black_box(wf));
    });
    // the same product with inari's own operators (what CRect computed before `directed`)
    let t_cm_inari = ns_per_call(200_000, || {
        let (z, v) = (black_box(lam), black_box(w));
        black_box((z.re * v.re - z.im * v.im, z.re * v.im + z.im * v.re));
    });
    let (iz, iw) = (black_box(lam.re), black_box(w.re));
    let t_inari = ns_per_call(200_000, || {
        black_box(black_box(iz) * black_box(iw));
    });
    let t_dir = ns_per_call(200_000, || {
        black_box(directed::mul(black_box(iz), black_box(iw)));
    });
    println!(
        "ratio complex mul: interval {t_cm:.1} ns / Complex64 {t_fm:.1} ns = {:.1}x (with inari's \
         own operators {t_cm_inari:.1} ns = {:.1}x); real interval mul: directed {t_dir:.1} ns, \
         inari's own {t_inari:.1} ns",
        t_cm / t_fm,
        t_cm_inari / t_fm
    );
    let x = black_box(1.6f64);
    let t_fexp = ns_per_call(200_000, || {
        black_box(black_box(x).exp());
    });
    let t_fsc = ns_per_call(200_000, || {
        black_box(black_box(x).sin_cos());
    });
    let wide = Interval::from_f64_bounds(0.3, 2.9, 53);
    let point = Interval::from_f64(x, 53);
    for (name, iv) in [
        ("point", point),
        ("radius 1e-10", alpha),
        ("width 2.6", wide),
    ] {
        let te = ns_per_call(100_000, || {
            black_box(RealScalar::exp(black_box(&iv)));
        });
        let ts = ns_per_call(100_000, || {
            black_box(RealScalar::sin_cos(black_box(&iv)));
        });
        println!(
            "ratio {name}: interval exp {te:.0} ns / f64 exp {t_fexp:.0} ns = {:.1}x; interval \
             sin_cos {ts:.0} ns / f64 sin_cos {t_fsc:.0} ns = {:.1}x",
            te / t_fexp,
            ts / t_fsc
        );
    }
    let ti = ns_per_call(20_000, || {
        black_box(black_box(wide).exp());
    });
    println!("inari's own exp (MPFR at both ends), width 2.6: {ti:.0} ns");
}

fn main() {
    ratios();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
