//! The 6-agent UAV octahedron (default model: distributed, a = b = τ = 1, C = adjacency/4):
//! the consensus is stable below α̂ ≈ 6.0109295 and a V2 oscillation with frequency
//! β₀ ≈ 3.4310143 appears above it (seed-errata "Holds": values reproduced to every digit).

use hopfcert::model::default_model;
use hopfcert::simulate::taylor::sample;
use hopfcert::simulate::{FastOptions, History, Konst, System};

const BETA0: f64 = 3.4310143;

fn run(alpha: f64, t_end: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let sys = System::from_model(&default_model()).unwrap();
    assert_eq!(sys.n, 6);
    let dde = sys.dde(Konst::near(alpha)).unwrap();
    let mut h = History::constant(vec![0.0; 6]);
    h.perturb("noise:1e-3:1").unwrap();
    let tr = sample(
        &dde,
        &h,
        t_end,
        0.01,
        &FastOptions {
            order: 14,
            step: Some(0.1),
            tol: None,
        },
    )
    .unwrap();
    (tr.t, tr.x)
}

fn max_abs(x: &[Vec<f64>], from: usize, to: usize) -> f64 {
    x[from..to]
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Mean period of upward zero crossings of agent i on the rows [from, len).
fn period(t: &[f64], x: &[Vec<f64>], i: usize, from: usize) -> f64 {
    let mut ups = vec![];
    for r in from + 1..t.len() {
        let (a, b) = (x[r - 1][i], x[r][i]);
        if a < 0.0 && b >= 0.0 {
            ups.push(t[r - 1] + (t[r] - t[r - 1]) * a / (a - b));
        }
    }
    assert!(ups.len() > 5, "too few oscillations");
    (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64
}

#[test]
fn uav_matches_default_system() {
    let a = System::from_model(&default_model()).unwrap();
    let b = System::uav_octahedron();
    assert_eq!(a.coupling, b.coupling);
    assert_eq!((a.a, a.b, a.tau), (b.a, b.b, b.tau));
}

#[test]
fn consensus_decays_below_critical_alpha() {
    let (_, x) = run(5.9, 200.0);
    let early = max_abs(&x, 0, 500);
    let late = max_abs(&x, 19_000, 20_001);
    assert!(late < 0.05 * early, "early {early:e}, late {late:e}");
}

#[test]
fn oscillation_above_critical_alpha_has_predicted_period() {
    let (t, x) = run(6.1, 400.0);
    let late = max_abs(&x, 35_000, 40_001);
    assert!(late > 1e-3, "no oscillation: late amplitude {late:e}");
    let p = period(&t, &x, 4, 30_000);
    let want = 2.0 * std::f64::consts::PI / BETA0;
    assert!(
        (p - want).abs() < 0.01 * want,
        "period {p} vs 2π/β₀ = {want}"
    );
    // the oscillation lives in V2: the consensus (mean of the agents) stays at zero
    let mean_late = x[35_000..]
        .iter()
        .map(|r| r.iter().sum::<f64>().abs() / 6.0)
        .fold(0.0, f64::max);
    assert!(mean_late < 1e-3 * late, "mean {mean_late:e}");
}
