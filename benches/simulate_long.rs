//! Long runs of the adaptive path with incommensurate delays (issue 12, item 2): the momentum
//! markets (examples/markets_momentum.toml) at the double-Hopf parameters γ = 0.7760643397,
//! τ1 = 0.1678667007, τ2 = 60, α = 0.405, history x ≡ X0 (a small asymmetric constant).
//! Prints per horizon T the wall time, the steps, steps/T and time/T (linear cost: steps/T
//! flat once the kept breaking points are passed), the breaking points kept against the full
//! lattice of delay sums (what the step count followed before), and the error |x(T) − ref|
//! against a run at tolerance 1e−15 (order 24). JiTCDDE is not run here (not installed on the
//! bench machine; see benches/simulate_jitcdde.py for the retarded problems).
//! Run: `cargo bench --bench simulate_long` (`LONG_T=1e5` sets the largest horizon).

use hopfcert::simulate::adaptive::{integrate_adaptive, AdaptiveOptions};
use hopfcert::simulate::breaks::{breakpoints, kept_breakpoints};
use hopfcert::simulate::{Dde, History, Konst, System};
use std::time::Instant;

const X0: [f64; 8] = [0.01, -0.002, 0.003, 0.001, -0.004, 0.002, 0.005, -0.003];
const TAU1: f64 = 0.1678667007;
const TAU2: f64 = 60.0;

fn markets() -> Dde {
    let path = format!(
        "{}/examples/markets_momentum.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let m = hopfcert::model::load(std::path::Path::new(&path)).expect("model");
    let mut sys = System::from_model(&m).expect("system");
    sys.gamma = Konst::near(0.7760643397);
    sys.tau1 = Konst::near(TAU1);
    sys.dde(Konst::near(0.405)).expect("dde")
}

/// x at each horizon in `ts` (ascending), the steps taken to each and the wall time to each.
fn run(dde: &Dde, ts: &[f64], opts: &AdaptiveOptions) -> Vec<(Vec<f64>, usize, f64)> {
    let hist = History::constant(X0.to_vec());
    let t_end = *ts.last().unwrap();
    let mut out = vec![];
    let start = Instant::now();
    integrate_adaptive(dde, &hist, t_end, opts, &mut |j| {
        while out.len() < ts.len() && j.t0 + j.h >= ts[out.len()] * (1.0 - 1e-13) {
            let s = ((ts[out.len()] - j.t0) / j.h).clamp(0.0, 1.0);
            let x = (0..dde.n).map(|i| j.eval(i, s)).collect();
            out.push((x, j.index + 1, start.elapsed().as_secs_f64()));
        }
        true
    })
    .expect("adaptive run");
    out
}

fn main() {
    let t_max: f64 = std::env::var("LONG_T")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1e5);
    let dde = markets();
    let ts: Vec<f64> = [1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6]
        .into_iter()
        .filter(|&t| t <= t_max)
        .collect();
    let fast = AdaptiveOptions::default();
    let reference = AdaptiveOptions {
        order: 24,
        tol: 1e-15,
        h_max: None,
    };
    println!("simulate_long: momentum markets, double-Hopf parameters, alpha = 0.405, adaptive path (release, this machine)");
    let kept = kept_breakpoints(&dde, t_max, fast.order + 2, fast.tol);
    let full = breakpoints(&[TAU2, TAU1], &[false, true], 4000.0, usize::MAX, None);
    println!(
        "breaking points kept: {} (all before t = {:.1}); full lattice of sums to t = 4000 alone: {} (ratio {:.0})",
        kept.len(),
        kept.last().copied().unwrap_or(0.0),
        full.len(),
        full.len() as f64 / kept.len() as f64
    );
    let a = run(&dde, &ts, &fast);
    let r = run(&dde, &ts, &reference);
    println!(
        "{:>9} {:>9} {:>10} {:>9} {:>12} {:>11} {:>10}",
        "T", "time s", "steps", "steps/T", "us per unit", "ref time s", "|x - ref|"
    );
    for (k, &t) in ts.iter().enumerate() {
        let ((x, steps, secs), (xr, _, rsecs)) = (&a[k], &r[k]);
        let err = x
            .iter()
            .zip(xr)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        println!(
            "{t:>9.0} {secs:>9.3} {steps:>10} {:>9.2} {:>12.2} {rsecs:>11.3} {err:>10.2e}",
            *steps as f64 / t,
            secs / t * 1e6
        );
    }
    let (first, last) = (&a[0], &a[a.len() - 1]);
    println!(
        "cost ratio (steps per unit time, last horizon / first): {:.3}; time ratio: {:.3}",
        (last.1 as f64 / ts[ts.len() - 1]) / (first.1 as f64 / ts[0]),
        (last.2 / ts[ts.len() - 1]) / (first.2 / ts[0])
    );
}
