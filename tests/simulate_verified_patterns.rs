//! `simulate --verified` with `pattern:` and `wave:` perturbations: the harmonic modes become a
//! function history (c cos(βt) + d sin(βt) per agent, in the language of simulate::histfn), the
//! verified run succeeds and its enclosure contains the fast-mode solution at every output time.

mod common;
use common::bin;

use hopfcert::simulate::histfn::ExprJet;
use hopfcert::simulate::verified::agent_functions;
use hopfcert::simulate::History;

fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

fn run(model: Option<&str>, args: &[&str], verified: bool) -> Vec<Vec<f64>> {
    let mut c = bin();
    c.arg("simulate");
    if let Some(m) = model {
        c.arg(format!("{}/{m}", env!("CARGO_MANIFEST_DIR")));
    }
    c.args(args);
    if verified {
        c.arg("--verified");
    }
    let o = c.output().unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    rows(&String::from_utf8_lossy(&o.stdout))
}

/// Every fast-mode value lies in the verified enclosure, up to `tol` (the fast path's own
/// error, and its cos(ωt + φ) against the verified c cos(ωt) + d sin(ωt): rounding only);
/// returns (max width, max |x|).
fn check_contains(fast: &[Vec<f64>], ver: &[Vec<f64>], n: usize, tol: f64) -> (f64, f64) {
    assert_eq!(fast.len(), ver.len());
    let (mut wmax, mut xmax) = (0.0f64, 0.0f64);
    for (f, v) in fast.iter().zip(ver) {
        assert_eq!(f[0], v[0]);
        for i in 0..n {
            let (x, lo, hi) = (f[1 + i], v[1 + n + 2 * i], v[2 + n + 2 * i]);
            assert!(
                lo - tol <= x && x <= hi + tol,
                "t = {}, agent {}: fast {x} not in [{lo}, {hi}]",
                f[0],
                i + 1
            );
            wmax = wmax.max(hi - lo);
            xmax = xmax.max(x.abs());
        }
    }
    (wmax, xmax)
}

#[test]
fn uav_travelling_pattern_enclosure_contains_fast_run() {
    let args = [
        "--alpha",
        "6.2",
        "--t-end",
        "3",
        "--dt",
        "0.25",
        "--symbols",
        "36",
        "--perturb",
        "pattern:travelling:0.05+noise:1e-4:3",
    ];
    let ver = run(None, &args, true);
    let fast_args: Vec<&str> = args
        .iter()
        .copied()
        .filter(|a| *a != "--symbols" && *a != "36")
        .collect();
    let fast = run(None, &fast_args, false);
    let (w, x) = check_contains(&fast, &ver, 6, 1e-13);
    // a real oscillation of size ~0.05, enclosed to far better than 1e-8
    assert!(x > 0.02 && w > 0.0 && w < 1e-8, "width {w}, max |x| {x}");
}

#[test]
fn cube_market_pattern_and_wave_enclosures_contain_fast_runs() {
    let m = Some("examples/markets_chartists.toml");
    for p in [
        // β defaults to V1's certified critical β₀
        "pattern:V1/1:0.01",
        "wave:0.5:1@0,0@0,1@90,0.5@45,0@0,1@180,0.2@-30,1@10:0.02",
    ] {
        let args = [
            "--alpha",
            "0.0982",
            "--t-end",
            "8",
            "--dt",
            "0.5",
            "--perturb",
            p,
        ];
        let mut vargs = args.to_vec();
        vargs.extend(["--symbols", "48"]);
        let ver = run(m, &vargs, true);
        let fast = run(m, &args, false);
        let (w, x) = check_contains(&fast, &ver, 8, 1e-13);
        assert!(
            x > 1e-3 && w > 0.0 && w < 1e-8,
            "{p}: width {w}, max |x| {x}"
        );
    }
}

#[test]
fn modes_as_functions_agree_with_the_wave() {
    let mut h = History::parse("const:0.1", 3).unwrap();
    h.perturb("wave:2.5:1@0,0.5@120,2@-45:0.1+wave:0.3:0@0,1@90,1@180")
        .unwrap();
    let f = agent_functions(&h).unwrap();
    for (i, fi) in f.iter().enumerate() {
        let (_, e) = fi.as_ref().unwrap();
        for k in 0..50 {
            let t = -0.37 * k as f64;
            let want = h.value(i, t) - 0.1;
            let got = e.value(t, i, 3);
            assert!(
                (got - want).abs() < 1e-14,
                "agent {i}, t {t}: {got} vs {want}"
            );
        }
    }
    // a constant history has no function part; a fn: history keeps its own
    assert!(agent_functions(&History::parse("const:1", 2).unwrap())
        .unwrap()
        .iter()
        .all(|x| x.is_none()));
    let g = History::parse("fn:0.1*sin(2*t)+0.01*i", 2).unwrap();
    let gf = agent_functions(&g).unwrap();
    let (_, e) = gf[1].as_ref().unwrap();
    assert!((e.value(-0.5, 1, 2) - g.value(1, -0.5)).abs() < 1e-16);
}
