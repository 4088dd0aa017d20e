//! Verified mode over a long horizon (issue 12 item 1): on the default UAV model at α = 5
//! (stable consensus) the enclosure lasts, stays narrow, and contains a reference solution —
//! the fast order-20 Taylor integrator at h = 1/64 — at every output time. The scheme before
//! Lohner's normalisation of the stored forms (`normalize: false`) lost it from t ≈ 10 (width
//! ×30 per time unit whatever the pool): that run is the failing anchor here. Kept short for the
//! debug profile (h = 1/8, order 6, t = 30); `cargo bench --bench verified_wrapping` runs t = 200.

use hopfcert::simulate::verified::{enclose_partial, VerifiedOptions, VerifiedRun};
use hopfcert::simulate::{sample, FastOptions, History, Konst, System};

fn uav_run(normalize: bool, t_end: f64) -> (VerifiedRun, hopfcert::simulate::Trajectory) {
    let d = System::uav_octahedron().dde(Konst::exact(5.0)).unwrap();
    let hist = History::parse("const:0.1,0,-0.1,0,0.05,0", 6).unwrap();
    let opts = VerifiedOptions {
        order: 6,
        max_order: 6,
        step: 1.0 / 8.0,
        pool: 0,
        normalize,
    };
    let run = enclose_partial(&d, &hist, t_end, 0.5, &opts, &mut |_| {}).unwrap();
    let fast = FastOptions {
        order: 20,
        step: Some(1.0 / 64.0),
        tol: None,
    };
    let reference = sample(&d, &hist, t_end, 0.5, &fast).unwrap();
    (run, reference)
}

#[test]
fn uav_enclosure_lasts_and_contains_the_reference() {
    let (run, tr) = uav_run(true, 30.0);
    assert!(run.lost.is_none(), "{:?}", run.lost);
    assert_eq!(run.t.len(), tr.t.len());
    for (r, (t, x)) in tr.t.iter().zip(&tr.x).enumerate() {
        assert_eq!(run.t[r], *t);
        for (i, &xi) in x.iter().enumerate() {
            let (lo, hi) = run.bounds[r][i];
            assert!(
                lo <= xi && xi <= hi,
                "t = {t}, agent {i}: {xi} not in [{lo}, {hi}]"
            );
        }
    }
    // the solution decays to ~1e-5 by t = 30; the width stays at order 6's truncation level
    // (1e-4 at h = 1/8; 1.4e-8 to t = 200 at order 8, h = 1/16 in the bench)
    assert!(run.max_width < 1e-3, "max width {:e}", run.max_width);
}

#[test]
fn without_normalisation_the_same_run_wraps() {
    let (run, _) = uav_run(false, 20.0);
    // the absolute-value propagation of the coefficients' widths grows ×30 per time unit
    eprintln!(
        "anchor: max width {:e}, lost: {:?}",
        run.max_width, run.lost
    );
    assert!(
        run.lost.is_some() || run.max_width > 1.0,
        "max width {:e}",
        run.max_width
    );
}
