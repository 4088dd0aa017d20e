//! The scalar linear distributed-delay equation x' = −a x − α ∫_0^τ x(t−s) ds with constant
//! history x ≡ x0 on [−τ, 0], against its exact method-of-steps solution.
//!
//! On [kτ, (k+1)τ] (local time s) the solution satisfies x'' + a x' + α x = α x_{k−1}(s) (the
//! derivative of the equation, since M' = x(t) − x(t−τ)), with x(kτ) continuous and
//! x'(kτ+) = −a x(kτ) − α M(kτ). Each piece is c + Σ_r e^{λ_r s} P_r(s), λ_r the roots of
//! λ² + aλ + α; the pieces are built here symbolically and evaluated with 256-bit MPFR.

use hopfcert::simulate::verified::{enclose, VerifiedOptions};
use hopfcert::simulate::{sample, Dde, FastOptions, History, Konst};
use rug::{Complex, Float};

const PREC: u32 = 256;

fn c(re: f64) -> Complex {
    Complex::with_val(PREC, (re, 0.0))
}

#[derive(Clone)]
struct Piece {
    cst: Complex,
    polys: [Vec<Complex>; 2],
}

struct Exact {
    a: Complex,
    alpha: Complex,
    tau: f64,
    lam: [Complex; 2],
    pieces: Vec<Piece>,
}

fn peval(p: &[Complex], s: &Complex) -> Complex {
    let mut acc = c(0.0);
    for ck in p.iter().rev() {
        acc = Complex::with_val(PREC, &acc * s) + ck;
    }
    acc
}

impl Exact {
    fn new(a: f64, alpha: f64, tau: f64, x0: f64, intervals: usize) -> Exact {
        let a_c = c(a);
        let al = c(alpha);
        // λ = (−a ± sqrt(a² − 4α)) / 2
        let disc = Complex::with_val(PREC, &a_c * &a_c) - Complex::with_val(PREC, &al * 4u32);
        let sq = disc.sqrt();
        let l1 = (Complex::with_val(PREC, -&a_c) + &sq) / 2u32;
        let l2 = (Complex::with_val(PREC, -&a_c) - &sq) / 2u32;
        let mut ex = Exact {
            a: a_c,
            alpha: al,
            tau,
            lam: [l1, l2],
            pieces: vec![],
        };
        // piece −1: the history
        let mut prev = Piece {
            cst: c(x0),
            polys: [vec![], vec![]],
        };
        for _ in 0..intervals {
            let x_start = ex.eval_piece(&prev, tau);
            let m_start = ex.integral_piece(&prev);
            let v_start = -(Complex::with_val(PREC, &ex.a * &x_start)
                + Complex::with_val(PREC, &ex.alpha * &m_start));
            let next = ex.solve(&prev, x_start, v_start);
            ex.pieces.push(next.clone());
            prev = next;
        }
        ex
    }

    fn eval_piece(&self, p: &Piece, s: f64) -> Complex {
        let sc = c(s);
        let mut v = p.cst.clone();
        for r in 0..2 {
            if p.polys[r].is_empty() {
                continue;
            }
            let e = Complex::with_val(PREC, &self.lam[r] * &sc).exp();
            v += e * peval(&p.polys[r], &sc);
        }
        v
    }

    /// ∫_0^τ of a piece.
    fn integral_piece(&self, p: &Piece) -> Complex {
        let tau = c(self.tau);
        let mut v = Complex::with_val(PREC, &p.cst * &tau);
        for r in 0..2 {
            let lam = &self.lam[r];
            let e = Complex::with_val(PREC, lam * &tau).exp();
            // I_m = e^{λτ} τ^m / λ − (m/λ) I_{m−1}, I_0 = (e^{λτ} − 1)/λ
            let mut im = Complex::with_val(PREC, &e - 1u32) / lam;
            let mut taum = c(1.0);
            for (m, coef) in p.polys[r].iter().enumerate() {
                if m > 0 {
                    taum *= &tau;
                    im = Complex::with_val(PREC, &e * &taum) / lam
                        - Complex::with_val(PREC, &im * (m as u32)) / lam;
                }
                v += Complex::with_val(PREC, coef * &im);
            }
        }
        v
    }

    /// The next piece: particular solution of x'' + a x' + α x = α·prev, plus the homogeneous
    /// part matching x(0) = x_start, x'(0) = v_start.
    fn solve(&self, prev: &Piece, x_start: Complex, v_start: Complex) -> Piece {
        let mut polys: [Vec<Complex>; 2] = [vec![], vec![]];
        let mut dp0 = c(0.0); // particular x_p'(0)
        for (r, out) in polys.iter_mut().enumerate() {
            let p = &prev.polys[r];
            let d = Complex::with_val(PREC, &self.lam[r] * 2u32) + &self.a;
            // R = Σ_m p_m Σ_i α (−1)^i m!/(m−i)! s^{m−i} / D^{i+1};  Q = ∫_0^s R
            let deg = p.len();
            let mut rpoly = vec![c(0.0); deg.max(1)];
            for (m, pm) in p.iter().enumerate() {
                let mut fall = c(1.0); // m!/(m−i)!
                let mut dpow = d.clone(); // D^{i+1}
                for i in 0..=m {
                    let mut term = Complex::with_val(PREC, &self.alpha * pm) * &fall / &dpow;
                    if i % 2 == 1 {
                        term = -term;
                    }
                    rpoly[m - i] += term;
                    fall *= (m - i) as u32;
                    dpow *= &d;
                }
            }
            let mut q = vec![c(0.0); deg + 1];
            for (j, rj) in rpoly.iter().enumerate() {
                if j < deg {
                    q[j + 1] = Complex::with_val(PREC, rj / ((j + 1) as u32));
                }
            }
            if deg > 0 {
                dp0 += &rpoly[0];
            }
            *out = q;
        }
        // x_p(0) = cst; homogeneous A1 + A2 = x_start − cst, λ1 A1 + λ2 A2 = v_start − dp0
        let rhs1 = Complex::with_val(PREC, &x_start - &prev.cst);
        let rhs2 = Complex::with_val(PREC, &v_start - &dp0);
        let det = Complex::with_val(PREC, &self.lam[1] - &self.lam[0]);
        let a1 = (Complex::with_val(PREC, &self.lam[1] * &rhs1) - &rhs2) / &det;
        let a2 = Complex::with_val(PREC, &rhs1 - &a1);
        for (r, ar) in [a1, a2].into_iter().enumerate() {
            if polys[r].is_empty() {
                polys[r].push(c(0.0));
            }
            polys[r][0] += ar;
        }
        Piece {
            cst: prev.cst.clone(),
            polys,
        }
    }

    fn value(&self, t: f64) -> f64 {
        let k = ((t / self.tau).floor() as usize).min(self.pieces.len() - 1);
        let s = t - k as f64 * self.tau;
        let v = self.eval_piece(&self.pieces[k], s);
        Float::with_val(53, v.real()).to_f64()
    }
}

fn check(a: f64, alpha: f64, tau: f64, x0: f64, t_end: f64, tol: f64) {
    let ex = Exact::new(a, alpha, tau, x0, (t_end / tau).ceil() as usize + 1);
    // the exact solution satisfies the equation at t = 0 and is continuous at τ
    let d = Dde::linear_distributed(Konst::exact(a), Konst::exact(alpha), tau).unwrap();
    let hist = History::constant(vec![x0]);
    let opts = FastOptions {
        order: 16,
        step: Some(tau / 16.0),
        tol: None,
    };
    let tr = sample(&d, &hist, t_end, 0.37, &opts).unwrap();
    assert_eq!(*tr.t.last().unwrap(), t_end);
    let mut worst: f64 = 0.0;
    for (t, x) in tr.t.iter().zip(&tr.x) {
        let e = (x[0] - ex.value(*t)).abs();
        worst = worst.max(e);
    }
    assert!(
        worst < tol,
        "a = {a}, α = {alpha}, τ = {tau}: max error {worst:e}"
    );
}

#[test]
fn exact_pieces_are_continuous_and_solve_the_equation() {
    // independent sanity check of the reference itself: continuity at the breaking points
    let ex = Exact::new(1.0, 3.0, 1.0, 1.0, 4);
    for k in 1..4 {
        let left = ex.eval_piece(&ex.pieces[k - 1], 1.0);
        let right = ex.eval_piece(&ex.pieces[k], 0.0);
        let d = Complex::with_val(PREC, &left - &right);
        assert!(Float::with_val(53, d.abs().real()).to_f64() < 1e-60);
    }
    // x'(0+) = −(a + ατ) x0 = −4, from the polynomial form of the first piece
    let p = &ex.pieces[0];
    let mut v = c(0.0);
    for r in 0..2 {
        v += Complex::with_val(PREC, &ex.lam[r] * &p.polys[r][0]);
        if let Some(p1) = p.polys[r].get(1) {
            v += p1;
        }
    }
    assert!((Float::with_val(53, v.real()).to_f64() + 4.0).abs() < 1e-40);
}

#[test]
fn oscillatory_case_matches_method_of_steps() {
    // λ² + λ + 3 has complex roots: damped oscillation with delayed feedback
    check(1.0, 3.0, 1.0, 1.0, 12.0, 1e-12);
}

#[test]
fn real_roots_case_matches_method_of_steps() {
    check(3.0, 2.0, 0.75, -0.5, 9.0, 1e-12);
}

#[test]
fn near_instability_matches_method_of_steps() {
    // a = 0.5, α = 4, τ = 1.5: growing oscillation
    check(0.5, 4.0, 1.5, 0.2, 15.0, 1e-10);
}

#[test]
fn exact_solution_inside_verified_enclosure() {
    let (a, alpha, tau, x0) = (1.0, 3.0, 1.0, 1.0);
    let ex = Exact::new(a, alpha, tau, x0, 11);
    let d = Dde::linear_distributed(Konst::exact(a), Konst::exact(alpha), tau).unwrap();
    let opts = VerifiedOptions {
        order: 8,
        max_order: 0,
        step: 1.0 / 32.0,
        pool: 16,
        normalize: true,
    };
    let run = enclose(&d, &History::constant(vec![x0]), 10.0, 0.25, &opts).unwrap();
    for (t, b) in run.t.iter().zip(&run.bounds) {
        let v = ex.value(*t);
        assert!(b[0].0 <= v && v <= b[0].1, "t = {t}: {v} not in {:?}", b[0]);
    }
    assert!(run.max_width < 1e-9, "max width {:e}", run.max_width);
}

#[test]
fn exact_solution_inside_enclosure_as_the_order_rises() {
    // the degree rises from 3 (one per delay, memory term included) while the truncation error
    // matters: every enclosure still holds the exact method-of-steps solution, and the run is
    // far tighter than the fixed-degree one
    let (a, alpha, tau, x0) = (1.0, 3.0, 1.0, 1.0);
    let ex = Exact::new(a, alpha, tau, x0, 11);
    let d = Dde::linear_distributed(Konst::exact(a), Konst::exact(alpha), tau).unwrap();
    let opts = VerifiedOptions {
        order: 3,
        max_order: 12,
        step: 1.0 / 32.0,
        pool: 16,
        normalize: true,
    };
    let run = enclose(&d, &History::constant(vec![x0]), 10.0, 0.125, &opts).unwrap();
    for (t, b) in run.t.iter().zip(&run.bounds) {
        let v = ex.value(*t);
        assert!(b[0].0 <= v && v <= b[0].1, "t = {t}: {v} not in {:?}", b[0]);
    }
    let fixed = enclose(
        &d,
        &History::constant(vec![x0]),
        10.0,
        0.125,
        &VerifiedOptions {
            max_order: 3,
            ..opts.clone()
        },
    )
    .unwrap();
    let last = |r: &hopfcert::simulate::verified::VerifiedRun| r.step_widths.last().unwrap().1;
    eprintln!(
        "linear distributed: degree 3 rising to {}: max width {:e}, final {:e}; fixed 3: {:e}, {:e}",
        run.max_degree,
        run.max_width,
        last(&run),
        fixed.max_width,
        last(&fixed)
    );
    assert!(run.max_degree > 3);
    assert!(run.max_width < 1e-2 * fixed.max_width);
    assert!(last(&run) < 1e-2 * last(&fixed));
}
