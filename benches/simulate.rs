//! Work–precision of the fast Taylor integrator against JiTCDDE, printed in one run:
//! `cargo bench --bench simulate`.
//!
//! Problems: Mackey–Glass τ = 17 on [0, 1000] (x ≡ 0.5 history) and the 6-agent UAV octahedron
//! at α = 6.2 on [0, 200] on the delay-aligned grid; for incommensurate delays (the adaptive
//! Taylor and Dormand–Prince paths) Mackey–Glass with a second delay 17/√2 on [0, 300]. The error is |x(T) − reference|, the reference a high-order run on a
//! fine grid (checked against a second one). JiTCDDE (benches/simulate_jitcdde.py, C compiled,
//! compilation excluded) runs at atol/rtol 1e−10/1e−8 and 1e−12/1e−10; the ratio is JiTCDDE's
//! time over hopfcert's cheapest setting reaching at least the same accuracy. Skipped with a
//! message when Python or JiTCDDE is absent.

use hopfcert::simulate::taylor::integrate;
use hopfcert::simulate::{Dde, FastOptions, History, Konst, System};
use std::time::Instant;

const X0: [f64; 6] = [0.01, -0.002, 0.003, 0.001, -0.004, 0.002];

struct Problem {
    name: &'static str,
    dde: Dde,
    hist: History,
    t_end: f64,
    settings: Vec<FastOptions>,
    reference: [FastOptions; 2],
}

fn final_state(p: &Problem, o: &FastOptions) -> Vec<f64> {
    let mut last = vec![];
    integrate(&p.dde, &p.hist, p.t_end, o, &mut |j| {
        if j.t0 + j.h >= p.t_end * (1.0 - 1e-13) {
            let s = ((p.t_end - j.t0) / j.h).clamp(0.0, 1.0);
            last = (0..p.dde.n).map(|i| j.eval(i, s)).collect();
        }
        true
    })
    .unwrap();
    last
}

fn err(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn time_it(p: &Problem, o: &FastOptions) -> (f64, Vec<f64>) {
    let mut best = f64::INFINITY;
    let mut x = vec![];
    for _ in 0..5 {
        let t = Instant::now();
        x = final_state(p, o);
        best = best.min(t.elapsed().as_secs_f64());
    }
    (best, x)
}

fn opts(step: f64, order: usize, tol: Option<f64>) -> FastOptions {
    FastOptions {
        order,
        step: Some(step),
        tol,
    }
}

fn main() {
    let mg = Problem {
        name: "mg",
        dde: Dde::mackey_glass(Konst::near(0.2), Konst::near(0.1), 10, 17.0).unwrap(),
        hist: History::constant(vec![0.5]),
        t_end: 1000.0,
        settings: vec![
            opts(17.0 / 34.0, 30, Some(1e-7)),
            opts(17.0 / 34.0, 30, Some(1e-9)),
            opts(17.0 / 34.0, 30, Some(1e-11)),
            opts(17.0 / 34.0, 30, Some(1e-13)),
            opts(1.0, 40, Some(1e-10)),
            opts(1.0, 40, Some(1e-13)),
        ],
        reference: [opts(17.0 / 68.0, 30, None), opts(17.0 / 102.0, 24, None)],
    };
    let sys = System::uav_octahedron();
    let uav = Problem {
        name: "uav",
        dde: sys.dde(Konst::near(6.2)).unwrap(),
        hist: History::constant(X0.to_vec()),
        t_end: 200.0,
        settings: vec![
            opts(1.0 / 8.0, 30, Some(1e-7)),
            opts(1.0 / 8.0, 30, Some(1e-9)),
            opts(1.0 / 8.0, 30, Some(1e-11)),
            opts(1.0 / 8.0, 30, Some(1e-13)),
            opts(1.0 / 4.0, 30, Some(1e-10)),
            opts(1.0 / 16.0, 20, Some(1e-13)),
        ],
        reference: [opts(1.0 / 32.0, 24, None), opts(1.0 / 48.0, 20, None)],
    };
    verified_figures();
    let jitc = run_jitcdde();
    for p in [&mg, &uav] {
        let r1 = final_state(p, &p.reference[0]);
        let r2 = final_state(p, &p.reference[1]);
        let rerr = err(&r1, &r2);
        println!(
            "\n== {} (T = {}): reference agreement {:.1e}",
            p.name, p.t_end, rerr
        );
        println!(
            "{:>10} {:>6} {:>8} {:>12} {:>10}",
            "h", "order", "tol", "seconds", "error"
        );
        let mut curve = vec![];
        for o in &p.settings {
            let (s, x) = time_it(p, o);
            let e = err(&x, &r1);
            println!(
                "{:>10.5} {:>6} {:>8.0e} {:>12.6} {:>10.2e}",
                o.step.unwrap(),
                o.order,
                o.tol.unwrap_or(0.0),
                s,
                e
            );
            curve.push((s, e));
        }
        // the UAV JiTCDDE state carries the memory states too; compare the agents
        compare_jitcdde(&jitc, p.name, &curve, "hopfcert", &|state| {
            err(&state[..p.dde.n], &r1)
        });
    }
    incommensurate_figures(&jitc);
}

type JRow = (&'static str, f64, f64, f64, Vec<f64>);

fn run_jitcdde() -> Result<Vec<JRow>, String> {
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/simulate_jitcdde.py");
    let ok = std::process::Command::new("python3")
        .args(["-c", "import jitcdde"])
        .output();
    match ok {
        Ok(o) if o.status.success() => {}
        Ok(_) => return Err("python3 has no jitcdde module (pip install jitcdde)".into()),
        Err(e) => return Err(format!("python3 not runnable: {e}")),
    }
    let out = std::process::Command::new("python3")
        .arg(script)
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "JiTCDDE script failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let mut rows = vec![];
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let v: serde_json::Value = serde_json::from_str(line).map_err(|e| e.to_string())?;
        let name = match v["problem"].as_str() {
            Some("mg") => "mg",
            Some("mg2") => "mg2",
            _ => "uav",
        };
        let st: Vec<f64> = v["state"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        rows.push((
            name,
            v["atol"].as_f64().unwrap(),
            v["rtol"].as_f64().unwrap(),
            v["seconds"].as_f64().unwrap(),
            st,
        ));
    }
    Ok(rows)
}

/// Verified mode in CAPD's Mackey–Glass setting (β = 2, γ = 1, n = 8, τ = 2, x ≡ 1.1,
/// h = τ/128, T = 24, zero initial width): maximal enclosure width and time.
fn verified_figures() {
    use hopfcert::simulate::verified::{enclose, VerifiedOptions};
    let d = Dde::mackey_glass(Konst::exact(2.0), Konst::exact(1.0), 8, 2.0).unwrap();
    let hist = History::constant(vec![1.1]);
    println!("== verified, CAPD Mackey-Glass setting (h = 1/64, T = 24); CAPD: 8.09e-7 (2018), 1.39e-9 (2023)");
    println!(
        "{:>6} {:>6} {:>6} {:>12} {:>10}",
        "order", "max", "pool", "max width", "seconds"
    );
    // (initial order, largest order the smoothing may raise it to, noise symbols); max = order
    // keeps the order fixed (the 2018-type algorithm); CAPD 2023 raises it by one per delay
    for (order, max_order, pool) in [
        (4, 4, 16),
        (4, 4, 64),
        (4, 4, 0),
        (6, 6, 64),
        (8, 8, 16),
        (8, 8, 64),
        (4, 8, 16),
        (4, 8, 64),
        (4, 16, 64),
        (4, 16, 128),
    ] {
        let t = Instant::now();
        let run = enclose(
            &d,
            &hist,
            24.0,
            1.0,
            &VerifiedOptions {
                order,
                max_order,
                step: 2.0 / 128.0,
                pool,
                normalize: true,
            },
        )
        .unwrap();
        let pool_s = if pool == 0 {
            "516".to_string()
        } else {
            pool.to_string()
        };
        println!(
            "{order:>6} {max_order:>6} {pool_s:>6} {:>12.3e} {:>10.3}",
            run.max_width,
            t.elapsed().as_secs_f64()
        );
    }
}

/// x' = 0.2 x(t−17)/(1 + x(t−17)^10) − 0.1 x − 0.02 x(t − 17/√2): no grid divides both delays.
fn mackey_glass_two_delays() -> Dde {
    use hopfcert::simulate::series::Expr;
    let mut e = Expr::default();
    let x = e.var(0);
    let xd = e.delayed(0, 0);
    let x2 = e.delayed(0, 1);
    let p = e.powi(xd, 10);
    let one = e.konst(Konst::exact(1.0));
    let den = e.add(one, p);
    let q = e.div(xd, den);
    let r = e.lin(vec![
        (Konst::near(0.2), q),
        (Konst::near(-0.1), x),
        (Konst::near(-0.02), x2),
    ]);
    let tau2 = 17.0 / std::f64::consts::SQRT_2;
    Dde::new(
        1,
        e,
        vec![r],
        vec![Konst::exact(17.0), Konst::near(tau2)],
        vec![],
        vec![],
    )
    .unwrap()
}

type Observer<'a> = dyn FnMut(&hopfcert::simulate::taylor::StepJet) -> bool + 'a;

/// The value at `t_end` of a path reporting its steps through an observer.
fn final_of(t_end: f64, run: &mut dyn FnMut(&mut Observer)) -> f64 {
    let mut last = f64::NAN;
    run(&mut |j| {
        if j.t0 + j.h >= t_end * (1.0 - 1e-13) {
            last = j.eval(0, ((t_end - j.t0) / j.h).clamp(0.0, 1.0));
        }
        true
    });
    last
}

/// Work–precision of the adaptive Taylor and Dormand–Prince 5(4) paths on incommensurate
/// delays, against JiTCDDE on the same problem.
fn incommensurate_figures(jitc: &Result<Vec<JRow>, String>) {
    use hopfcert::simulate::adaptive::{integrate_adaptive, AdaptiveOptions};
    use hopfcert::simulate::rk::{integrate_rk, RkOptions};
    let d = mackey_glass_two_delays();
    let hist = History::constant(vec![0.5]);
    let t_end = 300.0;
    let taylor = |order: usize, tol: f64| {
        let o = AdaptiveOptions {
            order,
            tol,
            h_max: None,
        };
        final_of(t_end, &mut |obs| {
            integrate_adaptive(&d, &hist, t_end, &o, obs).unwrap();
        })
    };
    let rk = |rtol: f64| {
        let o = RkOptions {
            rtol,
            atol: rtol * 1e-2,
            h_max: None,
        };
        final_of(t_end, &mut |obs| {
            integrate_rk(&d, &hist, t_end, &o, obs).unwrap();
        })
    };
    let best_of = |f: &dyn Fn() -> f64| {
        let mut best = f64::INFINITY;
        let mut x = f64::NAN;
        for _ in 0..3 {
            let t = Instant::now();
            x = f();
            best = best.min(t.elapsed().as_secs_f64());
        }
        (best, x)
    };
    let r1 = taylor(24, 1e-16);
    let r2 = taylor(30, 1e-17);
    println!(
        "\n== mg2, incommensurate delays 17 and 17/sqrt 2 (T = {t_end}): reference agreement {:.1e}",
        (r1 - r2).abs()
    );
    println!(
        "{:>16} {:>6} {:>8} {:>12} {:>10}",
        "path", "order", "tol", "seconds", "error"
    );
    let mut curve = vec![];
    for (order, tol) in [(12, 1e-8), (16, 1e-10), (16, 1e-12), (20, 1e-14)] {
        let (s, x) = best_of(&|| taylor(order, tol));
        let e = (x - r1).abs();
        println!(
            "{:>16} {order:>6} {tol:>8.0e} {s:>12.6} {e:>10.2e}",
            "adaptive Taylor"
        );
        curve.push((s, e));
    }
    for rtol in [1e-6, 1e-8, 1e-10] {
        let (s, x) = best_of(&|| rk(rtol));
        let e = (x - r1).abs();
        println!(
            "{:>16} {:>6} {rtol:>8.0e} {s:>12.6} {e:>10.2e}",
            "Dormand-Prince", 5
        );
    }
    compare_jitcdde(jitc, "mg2", &curve, "adaptive Taylor", &|state| {
        (state[0] - r1).abs()
    });
}

/// Prints, for each JiTCDDE run of `problem`, its time and error (`error` of its final state)
/// and the ratio to the cheapest of hopfcert's `curve` (seconds, error) at no larger an error.
fn compare_jitcdde(
    jitc: &Result<Vec<JRow>, String>,
    problem: &str,
    curve: &[(f64, f64)],
    ours_name: &str,
    error: &dyn Fn(&[f64]) -> f64,
) {
    let rows = match jitc {
        Err(msg) => {
            println!("JiTCDDE: skipped ({msg}); hopfcert figures above");
            return;
        }
        Ok(rows) => rows,
    };
    for (_, atol, rtol, secs, state) in rows.iter().filter(|r| r.0 == problem) {
        let e = error(state);
        let ours = curve
            .iter()
            .filter(|c| c.1 <= e)
            .map(|c| c.0)
            .fold(f64::INFINITY, f64::min);
        println!(
            "JiTCDDE atol {atol:.0e} rtol {rtol:.0e}: {secs:.6} s, error {e:.2e}; {ours_name} at <= that error: {ours:.6} s; ratio {:.1}x",
            secs / ours
        );
    }
}
