//! Verified mode: the enclosures contain reference solutions; CAPD's Mackey–Glass setting.

use hopfcert::simulate::verified::{enclose, VerifiedOptions, VerifiedRun};
use hopfcert::simulate::{sample, Dde, FastOptions, History, Konst};

/// Szczelina & Zgliczyński's benchmark: β = 2, γ = 1, n = 8, τ = 2, x ≡ 1.1, h = τ/128,
/// t ∈ [0, 24], zero initial width (published maximal widths: 8.09e-7 with CAPD 2018, 1.39e-9
/// with CAPD 2023), with the given history order, largest order and noise symbols; checks that
/// the fast order-20 solution lies inside every enclosure (output every `dt`).
fn capd_run(order: usize, max_order: usize, pool: usize, dt: f64) -> VerifiedRun {
    let d = Dde::mackey_glass(Konst::exact(2.0), Konst::exact(1.0), 8, 2.0).unwrap();
    let hist = History::constant(vec![1.1]);
    let opts = VerifiedOptions {
        order,
        max_order,
        step: 2.0 / 128.0,
        pool,
        normalize: true,
    };
    let run = enclose(&d, &hist, 24.0, dt, &opts).unwrap();
    eprintln!(
        "CAPD setting, order {order} rising to {} (max {max_order}), {pool} symbols: max width {:e}",
        run.max_degree, run.max_width
    );
    let tr = sample(
        &d,
        &hist,
        24.0,
        dt,
        &FastOptions {
            order: 20,
            step: Some(1.0 / 64.0),
            tol: None,
        },
    )
    .unwrap();
    assert_eq!(tr.t.len(), run.t.len());
    for (r, (t, x)) in tr.t.iter().zip(&tr.x).enumerate() {
        let (lo, hi) = run.bounds[r][0];
        assert_eq!(run.t[r], *t);
        assert!(
            lo <= x[0] && x[0] <= hi,
            "t = {t}: {} not in [{lo}, {hi}]",
            x[0]
        );
    }
    run
}

#[test]
fn capd_mackey_glass_setting_width() {
    // CAPD's own order 4, kept fixed (the 2018-type algorithm)
    let run = capd_run(4, 4, 64, 0.5);
    assert_eq!(run.max_degree, 4);
    assert!(run.max_width < 1e-6, "max width {:e}", run.max_width);
}

#[test]
fn capd_mackey_glass_order_8_reaches_1e_10() {
    // same problem and step, fixed Taylor order 8
    let run = capd_run(8, 8, 16, 1.0);
    assert!(run.max_width <= 1e-10, "max width {:e}", run.max_width);
}

#[test]
fn capd_setting_order_4_with_smoothing_reaches_1e_10() {
    // order 4 history, the order raised by one per delay as the solution smooths (CAPD 2023's
    // idea), here up to 8: the target maximal width 1e-10 (CAPD 2023: 1.39e-9)
    let run = capd_run(4, 8, 64, 0.25);
    assert_eq!(run.max_degree, 8);
    assert!(run.max_width <= 1e-10, "max width {:e}", run.max_width);
    // and far below the fixed-order run's
    let fixed = capd_run(4, 4, 64, 0.25);
    assert!(fixed.max_width > 100.0 * run.max_width);
}

fn load(name: &str) -> Vec<(f64, f64)> {
    let path = format!("{}/tests/data/simulate/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect()
}

#[test]
fn mackey_glass_a1_reference_inside_enclosure() {
    // DDETST A1 (τ = 14): the RK4/Richardson reference (tests/data/simulate) at t = 0, 10, …, 150
    let data = load("mackey_glass_a1.csv");
    let d = Dde::mackey_glass(Konst::near(0.2), Konst::near(0.1), 10, 14.0).unwrap();
    let opts = VerifiedOptions {
        order: 8,
        max_order: 0,
        step: 14.0 / 64.0,
        pool: 12,
        normalize: true,
    };
    let run = enclose(&d, &History::constant(vec![0.5]), 150.0, 10.0, &opts).unwrap();
    let mut n = 0;
    for (t, x) in data.iter().filter(|(t, _)| *t <= 150.0) {
        let r = run.t.iter().position(|s| s == t).unwrap();
        let (lo, hi) = run.bounds[r][0];
        assert!(lo <= *x && *x <= hi, "t = {t}: {x} not in [{lo}, {hi}]");
        n += 1;
    }
    assert_eq!(n, 16);
    eprintln!("A1 on [0, 150]: max width {:e}", run.max_width);
    assert!(run.max_width < 1e-6);
}

#[test]
fn verified_rejects_inexact_grid() {
    let d = Dde::wright(Konst::exact(1.5)).unwrap();
    let e = enclose(
        &d,
        &History::constant(vec![0.5]),
        1.0,
        0.1,
        &VerifiedOptions {
            order: 4,
            max_order: 0,
            step: 0.3,
            pool: 8,
            normalize: true,
        },
    );
    assert!(e.unwrap_err().to_string().contains("does not divide"));
}

/// Exploration (ignored): `VER_ORDER=4 VER_MAX=16 VER_POOL=64 cargo test --test simulate_verified explore -- --ignored --nocapture`.
#[test]
#[ignore]
fn explore_capd_setting() {
    let env = |k: &str, d: usize| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let d = Dde::mackey_glass(Konst::exact(2.0), Konst::exact(1.0), 8, 2.0).unwrap();
    let hist = History::constant(vec![1.1]);
    let opts = VerifiedOptions {
        order: env("VER_ORDER", 4),
        max_order: env("VER_MAX", 0),
        step: 2.0 / env("VER_P", 128) as f64,
        pool: env("VER_POOL", 0),
        normalize: true,
    };
    let t = std::time::Instant::now();
    let run = enclose(&d, &hist, 24.0, 0.5, &opts).unwrap();
    eprintln!(
        "order {} p {} pool {}: max width {:e} in {:?}",
        opts.order,
        2.0 / opts.step,
        opts.pool,
        run.max_width,
        t.elapsed()
    );
}

#[test]
fn neutral_and_pseudoneutral_enclosures_contain_fast_solution() {
    for (file, alpha) in [
        ("markets_momentum.toml", 0.15),
        ("markets_chartists.toml", 0.3),
    ] {
        let path = format!("{}/examples/{file}", env!("CARGO_MANIFEST_DIR"));
        let m = hopfcert::model::load(std::path::Path::new(&path)).unwrap();
        let sys = hopfcert::simulate::System::from_model(&m).unwrap();
        let dde = sys.dde(Konst::near(alpha)).unwrap();
        let mut h = History::constant(vec![0.0; sys.n]);
        h.add_noise(0.05, 2);
        let step = hopfcert::simulate::verified::default_step(&dde).unwrap();
        let run = enclose(
            &dde,
            &h,
            1.0,
            0.25,
            &VerifiedOptions {
                order: 8,
                max_order: 12,
                step,
                pool: 32,
                normalize: true,
            },
        )
        .unwrap();
        // the neutral term x'(t − τ1) needs the delayed coefficient one order up: no smoothing,
        // the degree stays at 8; the pseudoneutral (retarded) system rises to 9 on [0, τ]
        let want = if file == "markets_momentum.toml" {
            8
        } else {
            9
        };
        assert_eq!(run.max_degree, want, "{file}");
        let tr = sample(
            &dde,
            &h,
            1.0,
            0.25,
            &FastOptions {
                order: 16,
                step: Some(step),
                tol: None,
            },
        )
        .unwrap();
        for (r, x) in tr.x.iter().enumerate() {
            for (i, xi) in x.iter().enumerate() {
                let (lo, hi) = run.bounds[r][i];
                assert!(
                    lo <= *xi && *xi <= hi,
                    "{file} t = {}: x{} = {xi} not in [{lo}, {hi}]",
                    tr.t[r],
                    i + 1
                );
            }
        }
        assert!(run.max_width < 1e-10, "{file}: width {:e}", run.max_width);
    }
}
