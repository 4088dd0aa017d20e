//! Function histories (`fn:EXPR`) on every path, against exact solutions that are eigenfunctions
//! of linear equations: with the history x(t) = e^{λt} (or cos(ωt)) on [−τ, 0] and λ a root of
//! the characteristic equation, the solution is the same function for all t ≥ 0.
//!
//! - x' = −α x(t − 1), α = π/2: cos(πt/2) (−ω sin ωt = −α cos(ω(t−1)) iff cos ω = 0, α sin ω = ω);
//! - x' = −α ∫_0^1 x(t − s) ds, λ = −1/2: e^{−t/2} when α = −λ²/(1 − e^{−λ}) = 1/(4(e^{1/2} − 1))
//!   (exercises the memory integral of the history).
//!
//! α is enclosed with inari so the verified mode's claim is about the exact equation.

mod common;
use common::{bin, success, tmp, words};

use hopfcert::simulate::adaptive::{integrate_adaptive, AdaptiveOptions};
use hopfcert::simulate::rk::{integrate_rk, RkOptions};
use hopfcert::simulate::series::Expr;
use hopfcert::simulate::taylor::sample_steps;
use hopfcert::simulate::verified::{enclose, VerifiedOptions};
use hopfcert::simulate::{sample, Dde, FastOptions, History, Konst, Trajectory};
use inari::Interval;

fn konst(x: Interval) -> Konst {
    Konst::enclosed(x.mid(), x.inf(), x.sup())
}

fn delayed_linear() -> Dde {
    let alpha = Interval::PI / Interval::try_from((-2.0, -2.0)).unwrap();
    let mut e = Expr::default();
    let xd = e.delayed(0, 0);
    let r = e.scale(konst(alpha), xd);
    Dde::new(1, e, vec![r], vec![Konst::exact(1.0)], vec![], vec![]).unwrap()
}

fn memory_linear() -> Dde {
    let one = Interval::try_from((1.0, 1.0)).unwrap();
    let half = Interval::try_from((0.5, 0.5)).unwrap();
    let alpha = one / (Interval::try_from((4.0, 4.0)).unwrap() * (half.exp() - one));
    Dde::linear_distributed(Konst::exact(0.0), konst(alpha), 1.0).unwrap()
}

fn all_paths(d: &Dde, h: &History, t_end: f64) -> Vec<(&'static str, Trajectory)> {
    let fast = sample(
        d,
        h,
        t_end,
        0.25,
        &FastOptions {
            order: 16,
            step: Some(1.0 / 16.0),
            tol: None,
        },
    )
    .unwrap();
    let ao = AdaptiveOptions {
        order: 20,
        tol: 1e-14,
        h_max: None,
    };
    let adaptive = sample_steps(d.n, h, t_end, 0.25, &mut |_| {}, &mut |obs| {
        integrate_adaptive(d, h, t_end, &ao, obs)
    })
    .unwrap();
    let ro = RkOptions {
        rtol: 1e-11,
        atol: 1e-13,
        h_max: None,
    };
    let rk = sample_steps(d.n, h, t_end, 0.25, &mut |_| {}, &mut |obs| {
        integrate_rk(d, h, t_end, &ro, obs)
    })
    .unwrap();
    vec![("taylor", fast), ("adaptive", adaptive), ("rk", rk)]
}

fn check(d: &Dde, spec: &str, exact: impl Fn(f64) -> f64, tols: [f64; 3]) {
    let h = History::parse(spec, 1).unwrap();
    for ((name, tr), tol) in all_paths(d, &h, 20.0).into_iter().zip(tols) {
        let worst =
            tr.t.iter()
                .zip(&tr.x)
                .map(|(t, x)| (x[0] - exact(*t)).abs())
                .fold(0.0, f64::max);
        eprintln!("{spec}, {name}: max error {worst:e}");
        assert!(worst < tol, "{spec}, {name}: max error {worst:e}");
    }
    let run = enclose(
        d,
        &h,
        20.0,
        0.25,
        &VerifiedOptions {
            order: 8,
            max_order: 0,
            step: 1.0 / 32.0,
            pool: 16,
            normalize: true,
        },
    )
    .unwrap();
    for (t, b) in run.t.iter().zip(&run.bounds) {
        let v = exact(*t);
        assert!(
            b[0].0 <= v && v <= b[0].1,
            "{spec}: t = {t}: {v} not in {:?}",
            b[0]
        );
    }
    eprintln!("{spec}, verified: max width {:e}", run.max_width);
    assert!(
        run.max_width < 1e-10,
        "{spec}: max width {:e}",
        run.max_width
    );
}

#[test]
fn cosine_history_is_the_periodic_solution_on_every_path() {
    let w = std::f64::consts::FRAC_PI_2;
    check(
        &delayed_linear(),
        "fn:cos(pi*t/2)",
        |t| (w * t).cos(),
        [1e-13, 1e-12, 1e-9],
    );
}

#[test]
fn exponential_history_through_the_memory_integral() {
    check(
        &memory_linear(),
        "fn:exp(-0.5*t)",
        |t| (-0.5 * t).exp(),
        [1e-13, 1e-12, 1e-9],
    );
}

#[test]
fn agent_index_and_errors() {
    let h = History::parse("fn:0.1*sin(2*t)+0.01*i", 4).unwrap();
    for i in 0..4 {
        assert!((h.value(i, -0.3) - (0.1 * (-0.6f64).sin() + 0.01 * i as f64)).abs() < 1e-16);
    }
    let e = History::parse("fn:0.1*sinn(t)", 4).unwrap_err().to_string();
    assert!(e.contains("column 5") && e.contains("sinn"), "{e}");
    // a pole inside the history interval: the verified mode refuses, saying where
    let e = enclose(
        &delayed_linear(),
        &History::parse("fn:1/(t+0.5)", 1).unwrap(),
        1.0,
        0.25,
        &VerifiedOptions {
            order: 8,
            max_order: 0,
            step: 1.0 / 32.0,
            pool: 16,
            normalize: true,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("no finite Taylor enclosure"), "{e}");
}

/// The first CSV row (t = 0) of a run, as numbers.
fn first_row(csv: &std::path::Path) -> Vec<f64> {
    let text = std::fs::read_to_string(csv).unwrap();
    let row = text.lines().nth(1).unwrap();
    row.split(',').map(|s| s.parse().unwrap()).collect()
}

#[test]
fn cli_function_history_fast_and_verified() {
    for verified in [false, true] {
        let out = tmp(&format!("fn-{verified}.csv"));
        let mut cmd = bin();
        cmd.args(words(
            "simulate --alpha 6.2 --t-end 1 --dt 0.5 --history fn:0.1*sin(2*t)+0.01*i",
        ))
        .arg("-o")
        .arg(&out);
        if verified {
            cmd.arg("--verified");
        }
        let st = cmd.output().unwrap();
        assert!(
            st.status.success(),
            "{}",
            String::from_utf8_lossy(&st.stderr)
        );
        let r = first_row(&out);
        assert_eq!(r[0], 0.0);
        for i in 0..6 {
            assert!((r[1 + i] - 0.01 * i as f64).abs() < 1e-15, "{r:?}");
            if verified {
                let (lo, hi) = (r[7 + 2 * i], r[8 + 2 * i]);
                assert!(lo <= 0.01 * i as f64 && 0.01 * i as f64 <= hi, "{r:?}");
            }
        }
    }
    let st = bin()
        .args(words("simulate --alpha 6.2 --t-end 1 --history fn:sin(t"))
        .output()
        .unwrap();
    assert_eq!(st.status.code(), Some(2));
    let err = String::from_utf8_lossy(&st.stderr);
    assert!(err.contains("column 6") && err.contains("')'"), "{err}");
}

#[test]
fn model_history_table() {
    let base = hopfcert::model::DEFAULT_MODEL_TOML;
    let good = format!("{base}\n[history]\nx = \"0.05*cos(t) - 0.01*i\"\n");
    let m = hopfcert::model::parse_str(&good, "good.toml").unwrap();
    assert_eq!(m.history.as_deref(), Some("0.05*cos(t) - 0.01*i"));
    assert_eq!(
        hopfcert::model::parse_str(base, "base.toml")
            .unwrap()
            .history,
        None
    );
    let lines = base.lines().count();
    for (tail, want) in [
        ("[history]\nx = \"0.05*cos(t\"\n", "column 11"),
        ("[history]\nx = \"2 t\"\n", "unexpected 't'"),
        ("[history]\nx = 3\n", "expected a string"),
        ("[history]\ny = \"t\"\n", "unknown key `y`"),
        ("[history]\ndescription = \"a\"\n", "missing key `x`"),
    ] {
        let text = format!("{base}\n{tail}");
        let e = hopfcert::model::parse_str(&text, "bad.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(want) && e.contains("bad.toml") && e.contains("history"),
            "{e}"
        );
        if want != "missing key `x`" {
            assert!(e.contains(&format!("{}", lines + 3)), "line: {e}");
        }
    }
    // the CLI uses the table when --history is absent
    let path = tmp("with-history.toml");
    std::fs::write(&path, &good).unwrap();
    let out = tmp("model-history.csv");
    success(
        bin()
            .arg("simulate")
            .arg(&path)
            .args(words("--alpha 6.2 --t-end 1 --dt 0.5"))
            .arg("-o")
            .arg(&out),
    );
    let r = first_row(&out);
    for i in 0..6 {
        assert!((r[1 + i] - (0.05 - 0.01 * i as f64)).abs() < 1e-15, "{r:?}");
    }
}
