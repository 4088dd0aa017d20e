//! Branch-stability experiment on the UAV octahedron's V2 (seed-errata item 11).

use hopfcert::model::default_model;
use hopfcert::simulate::{Konst, System};
use hopfcert::workflow::experiment::{
    group_closure, measure, run_branches, uav_v2_patterns, BranchSettings,
};

fn settings(alpha: f64, noise: f64, t_end: f64, seeds: Vec<u64>) -> BranchSettings {
    BranchSettings {
        alpha: Konst::near(alpha),
        beta0: 3.4310143,
        kick: 1e-2,
        noise,
        seeds,
        t_end,
        window: 50.0,
        step: 0.125,
        order: 12,
    }
}

fn group() -> Vec<Vec<usize>> {
    let m = default_model();
    let net = m.network.as_ref().unwrap();
    group_closure(&net.generators, net.agents)
}

#[test]
fn octahedral_group_has_24_elements_and_patterns_lie_in_v2() {
    let g = group();
    assert_eq!(g.len(), 24);
    let sys = System::uav_octahedron();
    for p in uav_v2_patterns() {
        // C z = −z/2 for every pattern (V2 is the μ = −1/2 eigenspace)
        for i in 0..6 {
            let (mut re, mut im) = (0.0, 0.0);
            for j in 0..6 {
                re += sys.coupling[i][j].mid * p.z[j].0;
                im += sys.coupling[i][j].mid * p.z[j].1;
            }
            assert!(
                (re + 0.5 * p.z[i].0).abs() < 1e-12 && (im + 0.5 * p.z[i].1).abs() < 1e-12,
                "{}",
                p.name
            );
        }
    }
}

#[test]
fn measurement_recognises_synthetic_patterns() {
    let pats = uav_v2_patterns();
    let g = group();
    let t: Vec<f64> = (0..4000).map(|k| k as f64 * 0.01).collect();
    for (k, p) in pats.iter().enumerate() {
        // a permuted, phase-shifted copy of the pattern
        let perm = &g[7];
        let x: Vec<Vec<f64>> = t
            .iter()
            .map(|&tt| {
                let mut r = vec![0.0; 6];
                for i in 0..6 {
                    let (a, b) = p.z[i];
                    r[perm[i]] = 0.3 * (a * (3.0 * tt + 0.4).cos() - b * (3.0 * tt + 0.4).sin());
                }
                r
            })
            .collect();
        let m = measure(&t, &x, 5.0, &pats, &g, 3.0);
        assert_eq!(m.pattern, pats[k].name);
        assert!(m.similarity > 0.999, "{:?}", m);
        assert!((m.period.unwrap() - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-3);
    }
}

#[test]
fn exactly_symmetric_starts_keep_their_pattern() {
    // without noise the fixed-point subspaces are invariant: every pattern persists
    let sys = System::from_model(&default_model()).unwrap();
    let runs = run_branches(
        &sys,
        &uav_v2_patterns(),
        &group(),
        &settings(6.2, 0.0, 300.0, vec![0]),
    )
    .unwrap();
    for r in &runs {
        assert_eq!(r.last.pattern, r.start, "{r:?}");
        assert!(r.last.similarity > 0.99);
        let ratio = r.period_ratio.unwrap();
        assert!((ratio - 1.0).abs() < 0.02, "period ratio {ratio}");
    }
}

/// Errata 11, reproduced: with 1e-4 symmetry-breaking noise every start settles on the
/// travelling wave; the standing and twisted waves persist for a while, then are left.
/// (`-- --nocapture` prints the pattern of every 50-unit window.)
#[test]
fn errata_11_noise_selects_travelling_wave() {
    let sys = System::from_model(&default_model()).unwrap();
    let t_end: f64 = std::env::var("BR_T")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1200.0);
    let runs = run_branches(
        &sys,
        &uav_v2_patterns(),
        &group(),
        &settings(6.2, 1e-4, t_end, vec![1, 2, 3]),
    )
    .unwrap();
    for r in &runs {
        eprintln!(
            "{} seed {}: {:?} sim {:.4} amp {:.4} period ratio {:.4}",
            r.start,
            r.seed,
            r.last.pattern,
            r.last.similarity,
            r.last.amplitude,
            r.period_ratio.unwrap()
        );
        let switch: Vec<String> = r
            .windows
            .iter()
            .map(|w| format!("{}:{}", w.end, &w.pattern[..2]))
            .collect();
        eprintln!("   {}", switch.join(" "));
        assert_eq!(r.last.pattern, "travelling", "{r:?}");
        assert_eq!(
            r.verdict,
            hopfcert::workflow::settle::Verdict::Settled {
                pattern: "travelling".into()
            }
        );
        assert!(r.last.similarity > 0.99);
        assert!((r.period_ratio.unwrap() - 1.0).abs() < 0.02);
        // the start pattern is what the solution shows first
        assert_eq!(r.windows[1].pattern, r.start);
    }
}
