//! `experiment branches` says what it knows (issue 12, item 4): the verdict on a run's last
//! windows — settled on a pattern, decays to the consensus, a steady oscillation off the
//! patterns, or not settled with the reason — numeric periods (never NaN), and a warning when
//! α is far above the first Hopf point. On synthetic windows (exact trends), on the 5-ring
//! (tests/data/simulate/ring5.toml) and on the two market models.

mod common;
use common::{bin, root};
use hopfcert::simulate::System;
use hopfcert::workflow::experiment::{self as exp, BranchSettings};
use hopfcert::workflow::settle::{verdict, Verdict, WindowMeasure};
use num_complex::Complex64;

fn windows(amps: &[f64], period: Option<f64>, sims: &[(&str, f64)]) -> Vec<WindowMeasure> {
    amps.iter()
        .zip(sims)
        .enumerate()
        .map(|(k, (&a, &(p, s)))| WindowMeasure {
            end: 10.0 * (k + 1) as f64,
            pattern: p.into(),
            similarity: s,
            amplitude: a,
            period,
        })
        .collect()
}

const SAME: [(&str, f64); 5] = [("P1", 0.9999); 5];

#[test]
fn geometric_decay_is_decay_with_its_rate() {
    let r: f64 = 0.8;
    let amps: Vec<f64> = (0..5).map(|k| 0.3 * r.powi(k)).collect();
    match verdict(&windows(&amps, Some(2.0), &SAME), 10.0) {
        Verdict::DecaysToConsensus { rate } => {
            assert!((rate - (1.0 / r).ln() / 10.0).abs() < 1e-12, "{rate}")
        }
        v => panic!("{v:?}"),
    }
}

#[test]
fn convergence_to_a_new_level_is_not_settled_with_an_estimate() {
    // a_k = 0.5 + 0.2·0.5^k: the limit 0.5, the change per window halves
    let amps: Vec<f64> = (0..4).map(|k| 0.5 + 0.2 * 0.5f64.powi(k)).collect();
    match verdict(&windows(&amps, Some(2.0), &SAME), 10.0) {
        Verdict::NotSettled {
            reason,
            t_end_needed: Some(t),
        } => {
            assert!(
                reason.contains("falling") && reason.contains("5.0000e-1"),
                "{reason}"
            );
            // the change 0.2·0.5^k falls below 1e-3·0.5 at k = 9: t = 90 plus 3 windows
            assert!((t - 120.0).abs() <= 10.0, "{t}");
        }
        v => panic!("{v:?}"),
    }
}

#[test]
fn growth_unmeasured_periods_and_short_runs_are_not_settled() {
    let grow = windows(&[0.1, 0.2, 0.4], Some(2.0), &SAME);
    let steady = windows(&[0.4, 0.4, 0.4], None, &SAME);
    let short = windows(&[0.4, 0.4], Some(2.0), &SAME);
    for (w, word) in [
        (grow, "growing"),
        (steady, "period not measurable"),
        (short, "only 2"),
    ] {
        match verdict(&w, 10.0) {
            Verdict::NotSettled { reason, .. } => assert!(reason.contains(word), "{reason}"),
            v => panic!("{word}: {v:?}"),
        }
    }
}

#[test]
fn steady_windows_name_the_pattern_or_none() {
    let amps = [0.4; 3];
    let on = windows(&amps, Some(2.0), &SAME);
    assert_eq!(
        verdict(&on, 10.0),
        Verdict::Settled {
            pattern: "P1".into()
        }
    );
    let off = windows(&amps, Some(2.0), &[("P2", 0.01); 3]);
    assert!(matches!(
        verdict(&off, 10.0),
        Verdict::OtherOscillation { .. }
    ));
    // 1 − similarity ×10 per window: leaving P1, not settled on it
    let leaving = windows(
        &amps,
        Some(2.0),
        &[("P1", 1.0 - 1e-6), ("P1", 0.99999), ("P1", 0.9999)],
    );
    match verdict(&leaving, 10.0) {
        Verdict::NotSettled { reason, .. } => assert!(reason.contains("leaving P1"), "{reason}"),
        v => panic!("{v:?}"),
    }
    let switching = windows(
        &amps,
        Some(2.0),
        &[("P1", 0.999), ("P3", 0.999), ("P3", 0.999)],
    );
    assert!(matches!(
        verdict(&switching, 10.0),
        Verdict::NotSettled { .. }
    ));
}

fn ring() -> (hopfcert::model::Model, System) {
    let m = hopfcert::model::load(std::path::Path::new(&root(
        "tests/data/simulate/ring5.toml",
    )))
    .unwrap();
    let sys = System::from_model(&m).unwrap();
    (m, sys)
}

fn ring_runs(alpha: Option<&str>, t_end: f64, seeds: u64) -> Vec<exp::BranchRun> {
    let (m, sys) = ring();
    let d = exp::branch_defaults(&m, &sys, "V2", alpha, None).unwrap();
    let pats = exp::component_patterns(&m, &sys, "V2", &d.alpha_text).unwrap();
    let group = exp::network_group(&m, sys.n);
    let alpha = exp::parse_konst("alpha", &d.alpha_text).unwrap();
    let span = exp::branch_span(d.beta0, Some(t_end), None);
    let s = BranchSettings::new(&sys, (alpha, d.beta0), (0.01, 1e-4), seeds, span).unwrap();
    exp::run_branches(&sys, &pats, &group, &s).unwrap()
}

/// The rightmost root near iβ of V2's P(λ) = λ + a₂ + α(1 − e^{−λ})/λ, a₂ = 1 − (1+√5)/8
/// (Newton's method in complex floating point, independent of the spectral core).
fn v2_root(alpha: f64, guess: Complex64) -> Complex64 {
    let a2 = 1.0 - (1.0 + 5f64.sqrt()) / 8.0;
    let p = |l: Complex64| l + a2 + alpha * (1.0 - (-l).exp()) / l;
    let mut l = guess;
    for _ in 0..50 {
        let h = 1e-7;
        let dp = (p(l + h) - p(l - h)) / (2.0 * h);
        l -= p(l) / dp;
    }
    assert!(p(l).norm() < 1e-12);
    l
}

#[test]
fn ring_below_critical_decays_at_the_rate_of_the_leading_root() {
    let alpha = 5.9;
    let lambda = v2_root(alpha, Complex64::new(-0.04, 3.48));
    for r in ring_runs(Some("5.9"), 300.0, 1) {
        match r.verdict {
            Verdict::DecaysToConsensus { rate } => assert!(
                (rate + lambda.re).abs() < 0.05 * lambda.re.abs(),
                "{}: rate {rate} against -Re λ = {}",
                r.start,
                -lambda.re
            ),
            v => panic!("{}: {v:?}", r.start),
        }
        // the decaying oscillation's period is that of the leading root
        let p = r.last.period.expect("a measured period");
        let p_root = 2.0 * std::f64::consts::PI / lambda.im;
        assert!((p - p_root).abs() < 1e-3 * p_root, "{p} against {p_root}");
        assert!(r.period_ratio.is_some());
    }
}

#[test]
fn ring_short_run_is_not_settled_long_run_settles_on_the_travelling_wave() {
    let short = ring_runs(None, 120.0, 1);
    assert!(
        short
            .iter()
            .all(|r| matches!(r.verdict, Verdict::NotSettled { .. })),
        "{short:?}"
    );
    for r in ring_runs(None, 1000.0, 1) {
        // the travelling wave Z5^p: neighbours 144° (= 2·72°) apart
        assert_eq!(
            r.verdict,
            Verdict::Settled {
                pattern: "P3".into()
            },
            "{}",
            r.start
        );
        let d = (r.last.phase_deg[1].abs() - 144.0).abs();
        assert!(d < 1.0, "{:?}", r.last.phase_deg);
    }
}

fn branches_json(args: &[&str]) -> serde_json::Value {
    let o = bin()
        .args(["experiment", "branches"])
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn markets_periods_are_numbers_and_the_window_covers_periods() {
    let doc = branches_json(&[
        "examples/markets_chartists.toml",
        "--component",
        "V1",
        "--seeds",
        "1",
        "--t-end",
        "2100",
    ]);
    let period0 = doc["period_reference"].as_f64().unwrap();
    assert!(doc["window"].as_f64().unwrap() >= 10.0 * period0 - 1e-9);
    for r in doc["runs"].as_array().unwrap() {
        let p = r["last"]["period"].as_f64().expect("a numeric period");
        assert!((p / period0 - 1.0).abs() < 0.05, "{p}");
        // 3% above the first Hopf point, t = 2100: the oscillation is still growing
        assert_eq!(r["verdict"]["verdict"], "not_settled", "{r}");
    }
}

#[test]
fn momentum_markets_default_alpha_far_above_the_first_hopf_point_warns() {
    // reference: tests/data/constants/markets_momentum_neutral.json, global_alpha_order rank 1
    let a1 = 0.1288200703296029;
    let doc = branches_json(&[
        "examples/markets_momentum.toml",
        "--component",
        "V3",
        "--seeds",
        "1",
        "--t-end",
        "10",
    ]);
    let first = &doc["first_hopf"];
    assert_eq!(first["component"], "V1");
    assert!((first["alpha"].as_f64().unwrap() - a1).abs() < 1e-9);
    let w = doc["warnings"].as_array().unwrap();
    assert!(
        w.iter()
            .any(|w| w.as_str().unwrap().contains("first Hopf point")),
        "{w:?}"
    );
    // one window of 10: no verdict but "not settled"
    for r in doc["runs"].as_array().unwrap() {
        assert_eq!(r["verdict"]["verdict"], "not_settled");
    }
    // just above α̂ on its own component: no warning
    let doc = branches_json(&[
        "examples/markets_momentum.toml",
        "--component",
        "V1",
        "--seeds",
        "1",
        "--t-end",
        "10",
    ]);
    assert!(
        doc["warnings"].as_array().unwrap().is_empty(),
        "{}",
        doc["warnings"]
    );
}
