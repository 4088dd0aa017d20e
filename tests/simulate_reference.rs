//! Wright's equation and Mackey–Glass (DDETST A1) against references generated once by
//! `tests/data/simulate/gen_reference.py` (RK4 with Hermite dense output, Richardson-extrapolated
//! over seven step halvings — a method unrelated to hopfcert's Taylor integrator).

use hopfcert::simulate::{sample, Dde, FastOptions, History, Konst};

fn load(name: &str) -> Vec<(f64, f64, f64)> {
    let path = format!("{}/tests/data/simulate/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

fn compare(
    dde: &Dde,
    hist: f64,
    data: &[(f64, f64, f64)],
    dt: f64,
    opts: &FastOptions,
    tol: f64,
) -> f64 {
    let t_end = data.last().unwrap().0;
    let tr = sample(dde, &History::constant(vec![hist]), t_end, dt, opts).unwrap();
    let mut worst: f64 = 0.0;
    for &(t, x, err) in data {
        assert!(
            err < tol / 10.0,
            "reference error estimate {err} at t = {t} too large for the test"
        );
        let j = (t / dt).round() as usize;
        assert!((tr.t[j] - t).abs() < 1e-9);
        worst = worst.max((tr.x[j][0] - x).abs());
    }
    assert!(worst < tol, "max deviation {worst:e} ≥ {tol:e}");
    worst
}

#[test]
fn wright_equation_matches_reference() {
    let data = load("wright.csv");
    let d = Dde::wright(Konst::exact(1.5)).unwrap();
    compare(
        &d,
        0.5,
        &data,
        0.5,
        &FastOptions {
            order: 16,
            step: Some(1.0 / 16.0),
            tol: None,
        },
        1e-12,
    );
}

#[test]
fn mackey_glass_a1_matches_reference() {
    let data = load("mackey_glass_a1.csv");
    let d = Dde::mackey_glass(Konst::near(0.2), Konst::near(0.1), 10, 14.0).unwrap();
    let w = compare(
        &d,
        0.5,
        &data,
        10.0,
        &FastOptions {
            order: 16,
            step: Some(0.25),
            tol: None,
        },
        1e-9,
    );
    eprintln!("Mackey-Glass A1, h = 0.25, order 16: max deviation {w:e}");
    // a coarse run is still accurate to 1e-6
    compare(
        &d,
        0.5,
        &data,
        10.0,
        &FastOptions {
            order: 10,
            step: Some(0.5),
            tol: None,
        },
        1e-6,
    );
}

#[test]
fn variable_order_reaches_its_tolerance_on_mackey_glass() {
    let data = load("mackey_glass_a1.csv");
    let d = Dde::mackey_glass(Konst::near(0.2), Konst::near(0.1), 10, 14.0).unwrap();
    // h = 0.5 with the degree chosen per step from the coefficients (at most 30)
    let o = FastOptions {
        order: 30,
        step: Some(0.5),
        tol: Some(1e-12),
    };
    let w = compare(&d, 0.5, &data, 10.0, &o, 1e-9);
    eprintln!("variable order, tol 1e-12, h = 0.5: max deviation {w:e}");
    let tr = sample(&d, &History::constant(vec![0.5]), 500.0, 10.0, &o).unwrap();
    let md = tr.stats.unwrap().mean_degree;
    assert!(md < 30.0 && md > 4.0, "mean degree {md}");
}
