//! Verified mode over long horizons (issue 12 item 1), Lohner's normalisation of the stored
//! affine forms (`VerifiedOptions::normalize`, the default) against the scheme before it
//! (`normalize: false`) as the anchor in the same run:
//! - CAPD's Mackey–Glass setting (β = 2, γ = 1, n = 8, τ = 2, x ≡ 1.1, h = τ/128, T = 24;
//!   maximal widths published by Szczelina & Zgliczyński: CAPD 2018 8.09e-7 at order 4, CAPD
//!   2023 1.39e-9), fixed order 4 and order rising from 4 with the smoothing;
//! - the default UAV model at α = 5 (stable consensus) to T_UAV and at α = 6.2 (periodic
//!   regime) to T_UAV/2, from const:0.1,0,-0.1,0,0.05,0, h = 1/16, order 8, default pool: the
//!   width every T_UAV/10, the maximal width, seconds, and where the enclosure is lost.
//!
//! Run with `cargo bench --bench verified_wrapping [-- T_UAV]` (default T_UAV = 200; the
//! issue's targets: α = 5 enclosed to t = 200 with maximal width < 1e-6, α = 6.2 to t = 100).
//!
//! Measured (release, shared 2-core machine, 2026-12-18): Mackey–Glass identical for both
//! schemes (their pool of 64 is below 2 per stored step, so only the coefficients are
//! normalised): order 4 fixed 8.48e-7 (1.0 s), 4 → 6 1.14e-9 (1.7 s, ratio 0.82), 4 → 8
//! 6.23e-11 (2.8 s). UAV α = 5: anchor lost at t = 19.3; normalised to t = 200, maximal width
//! 1.38e-8 (517 s). UAV α = 6.2: anchor lost at t = 17.8; normalised to t = 100, width
//! ×1.25 per time unit on the periodic orbit, 3.3e-2 at t = 100 (354 s).

use hopfcert::simulate::verified::{enclose_partial, VerifiedOptions, VerifiedRun};
use hopfcert::simulate::{Dde, History, Konst, System};
use std::time::Instant;

fn main() {
    let t_uav: f64 = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(200.0);
    mackey_glass();
    for (alpha, t_end) in [(5.0, t_uav), (6.2, t_uav / 2.0)] {
        for normalize in [false, true] {
            uav(alpha, t_end, normalize);
        }
    }
}

fn label(normalize: bool) -> &'static str {
    if normalize {
        "lohner"
    } else {
        "anchor"
    }
}

fn timed(d: &Dde, hist: &History, t_end: f64, opts: &VerifiedOptions) -> (VerifiedRun, f64) {
    let t = Instant::now();
    let run = enclose_partial(d, hist, t_end, 1.0, opts, &mut |_| {}).unwrap();
    (run, t.elapsed().as_secs_f64())
}

fn mackey_glass() {
    let d = Dde::mackey_glass(Konst::exact(2.0), Konst::exact(1.0), 8, 2.0).unwrap();
    let hist = History::constant(vec![1.1]);
    println!("== Mackey-Glass, CAPD setting; CAPD 2023: 1.39e-9 (ratio = width / 1.39e-9)");
    println!(
        "{:>7} {:>6} {:>6} {:>6} {:>12} {:>9} {:>9}",
        "scheme", "order", "max", "pool", "max width", "ratio", "seconds"
    );
    for (order, max_order, pool) in [(4, 4, 64), (4, 6, 64), (4, 8, 64)] {
        for normalize in [false, true] {
            let opts = VerifiedOptions {
                order,
                max_order,
                step: 2.0 / 128.0,
                pool,
                normalize,
            };
            let (run, secs) = timed(&d, &hist, 24.0, &opts);
            println!(
                "{:>7} {order:>6} {max_order:>6} {pool:>6} {:>12.3e} {:>9.2e} {secs:>9.2}",
                label(normalize),
                run.max_width,
                run.max_width / 1.39e-9,
            );
        }
    }
}

fn uav(alpha: f64, t_end: f64, normalize: bool) {
    let d = System::uav_octahedron().dde(Konst::exact(alpha)).unwrap();
    let hist = History::parse("const:0.1,0,-0.1,0,0.05,0", 6).unwrap();
    let opts = VerifiedOptions {
        order: 8,
        max_order: 8,
        step: 1.0 / 16.0,
        pool: 0,
        normalize,
    };
    let (run, secs) = timed(&d, &hist, t_end, &opts);
    let every = t_end / 10.0;
    let widths: Vec<String> = run
        .step_widths
        .iter()
        .filter(|(tk, _)| ((tk / every).round() * every - tk).abs() < 1e-9)
        .map(|(tk, w)| format!("{tk}:{w:.1e}"))
        .collect();
    println!(
        "== UAV alpha = {alpha} to t = {t_end}, h = 1/16, order 8, {}: {} ; max width {:.3e}, reached t = {}, {secs:.1} s{}",
        label(normalize),
        widths.join(" "),
        run.max_width,
        run.steps as f64 / 16.0,
        run.lost
            .as_ref()
            .map(|m| format!("; LOST: {}", m.split(';').next().unwrap_or("")))
            .unwrap_or_default()
    );
}
