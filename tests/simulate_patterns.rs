//! Start patterns from the degree stage (`degree_patterns`) for any model and component:
//! - on the UAV's V2 they are the three hand-written patterns (standing, twisted, travelling) up
//!   to the group orbit (an independent cross-check of the classification and of the builtins);
//! - on the UAV's V3 and on the cube market model, integrating from an exactly symmetric start
//!   keeps the pattern's spatial relations x_a ≡ ±x_b (the fixed-point subspace is invariant).

mod common;
use common::bin;

use hopfcert::model::{default_model, load, Model};
use hopfcert::simulate::{sample, FastOptions, History, Konst, System};
use hopfcert::workflow::experiment::{
    degree_patterns, group_closure, measure, orbit_similarity, pattern_relations, uav_v2_patterns,
    Pattern,
};
use rug::Rational;

fn group(m: &Model) -> Vec<Vec<usize>> {
    let net = m.network.as_ref().unwrap();
    group_closure(&net.generators, net.agents)
}

fn q(s: &str) -> Rational {
    hopfcert::model::number::parse_exact(s).unwrap()
}

#[test]
fn uav_v2_degree_patterns_are_the_builtin_ones_up_to_symmetry() {
    let m = default_model();
    let g = group(&m);
    let pats = degree_patterns(&m, "V2", &q("6.2")).unwrap();
    assert_eq!(pats.len(), 3);
    let builtin = uav_v2_patterns();
    for b in &builtin {
        let matches: Vec<&Pattern> = pats
            .iter()
            .filter(|p| orbit_similarity(p, b, &g) > 1.0 - 1e-9)
            .collect();
        assert_eq!(matches.len(), 1, "{}: {pats:?}", b.name);
        // same orbit type name as the builtin's documentation says
        assert_eq!(matches[0].orbit_type, b.orbit_type, "{}", b.name);
        // and different from the other two
        for o in builtin.iter().filter(|o| o.name != b.name) {
            assert!(
                orbit_similarity(matches[0], o, &g) < 0.99,
                "{} ~ {}",
                b.name,
                o.name
            );
        }
    }
}

/// Integrates from ε Re(z e^{iβt}) exactly (no noise) and returns the worst relative
/// violation of the pattern's relations for t ≤ `t_rel`, their number, and the similarity
/// with the start pattern over the last quarter of the run. (Rounding errors of 1e−16 that
/// break a relation grow at the rate of the transverse instability, so on unstable
/// configurations the relations are checked on a shorter horizon.)
fn symmetric_run(
    m: &Model,
    p: &Pattern,
    alpha: f64,
    beta: f64,
    t_end: f64,
    t_rel: f64,
) -> (f64, usize, f64) {
    let sys = System::from_model(m).unwrap();
    let dde = sys.dde(Konst::near(alpha)).unwrap();
    let amp: Vec<f64> = p.z.iter().map(|&(a, b)| a.hypot(b)).collect();
    let ph: Vec<f64> = p.z.iter().map(|&(a, b)| b.atan2(a)).collect();
    let scale = amp.iter().cloned().fold(0.0, f64::max);
    let mut h = History::constant(vec![0.0; sys.n]);
    h.add_pattern(beta, &amp, &ph, 0.01 / scale);
    let opts = FastOptions {
        order: 12,
        step: Some(0.125),
        tol: Some(1e-12),
    };
    let dt = 2.0 * std::f64::consts::PI / beta / 40.0;
    let tr = sample(&dde, &h, t_end, dt, &opts).unwrap();
    let rel = pattern_relations(p, &group(m));
    let mut worst: f64 = 0.0;
    let mut big: f64 = 0.0;
    for (t, x) in tr.t.iter().zip(&tr.x) {
        if *t > t_rel {
            break;
        }
        let xm = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        big = big.max(xm);
        for &(a, b, s) in &rel {
            worst = worst.max((x[a] - s * x[b]).abs());
        }
    }
    let last = measure(
        &tr.t,
        &tr.x,
        0.75 * t_end,
        std::slice::from_ref(p),
        &group(m),
        beta,
    );
    (worst / big, rel.len(), last.similarity)
}

#[test]
fn uav_v3_patterns_keep_their_symmetry() {
    let m = default_model();
    // first critical point of V3: α ≈ 7.2462, β ≈ 3.6732 (`certify critical --component V3`)
    let pats = degree_patterns(&m, "V3", &q("7.4")).unwrap();
    assert_eq!(pats.len(), 5, "{pats:?}");
    for p in &pats {
        let (viol, nrel, sim) = symmetric_run(&m, p, 7.4, 3.6731944, 150.0, 40.0);
        eprintln!(
            "UAV V3 {}: {nrel} relations, violation {viol:e}, similarity {sim}",
            p.orbit_type
        );
        assert!(
            viol < 1e-12,
            "{}: relations violated by {viol:e}",
            p.orbit_type
        );
        // just above critical, the exactly symmetric start keeps the whole pattern
        assert!(sim > 0.999, "{}: similarity {sim}", p.orbit_type);
    }
}

#[test]
fn cube_market_patterns_keep_their_symmetry() {
    let m = load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/markets_chartists.toml"
    )))
    .unwrap();
    // V1: first critical point α ≈ 0.0953, β ≈ 0.0924 (`certify critical --component V1`)
    let pats = degree_patterns(&m, "V1", &q("0.1")).unwrap();
    assert_eq!(pats.len(), 1);
    let (viol, nrel, _) = symmetric_run(&m, &pats[0], 0.1, 0.0923907, 400.0, 400.0);
    // {1,4,6,7} against {2,3,5,8}: 12 in-phase and 16 anti-phase pairs
    eprintln!("cube V1: {nrel} relations, violation {viol:e}");
    assert_eq!(nrel, 28, "{:?}", pats[0]);
    assert!(viol < 1e-12, "V1: relations violated by {viol:e}");
    let pats = degree_patterns(&m, "V3", &q("0.1")).unwrap();
    assert!(pats.len() >= 3, "{pats:?}");
    for p in &pats {
        let (viol, nrel, _) = symmetric_run(&m, p, 0.1, 0.0923907, 200.0, 200.0);
        eprintln!(
            "cube V3 {}: {nrel} relations, violation {viol:e}",
            p.orbit_type
        );
        assert!(
            viol < 1e-12,
            "{}: {nrel} relations, violation {viol:e}",
            p.orbit_type
        );
    }
    // a model without a [network] has no patterns, with a clear error
    let e = degree_patterns(&m, "V9", &q("0.1"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("V9"), "{e}");
}

#[test]
fn cli_pattern_perturbations_for_any_component() {
    let ok = |args: &[&str]| {
        let o = bin().args(args).output().unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stdout).to_string()
    };
    let base = ["simulate", "--alpha", "7.4", "--t-end", "1", "--dt", "0.5"];
    for p in [
        "pattern:travelling",
        "pattern:V2/3:0.01",
        "pattern:V3/2:0.01:3.67",
        // β defaults to the certified first critical β of V3
        "pattern:V3/2:0.01",
        "pattern:V3/Z2^{Z1} ×^{D4^z} D4^p:0.02:3.67",
        "pattern:V3/(Z6^{Z1} ×^{Z1} Z3^p):0.02:3.67+noise:1e-4:2",
    ] {
        let mut a = base.to_vec();
        a.extend(["--perturb", p]);
        ok(&a);
    }
    for (p, want) in [
        ("pattern:V3/9:0.01:3.67", "unknown pattern '9' of V3"),
        ("pattern:V7/1:0.01:1", "V7"),
    ] {
        let mut a = base.to_vec();
        a.extend(["--perturb", p]);
        let o = bin().args(&a).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{p}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(want), "{p}: {err}");
    }
    // experiment branches on a cube component takes its patterns from the degree stage
    let out = ok(&[
        "experiment",
        "branches",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/markets_chartists.toml"
        ),
        "--component",
        "V1",
        "--alpha",
        "0.1",
        "--beta",
        "0.0923907",
        "--noise",
        "0",
        "--t-end",
        "400",
        "--window",
        "200",
    ]);
    assert!(
        out.contains("orbit type Z2^{Z1} ×^{S4^-} S4^p") && out.contains("P1"),
        "{out}"
    );
}
