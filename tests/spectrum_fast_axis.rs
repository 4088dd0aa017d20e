//! The fast imaginary-axis evaluator (shared trigonometry, midpoint + remainder) encloses the
//! exact values: compared with the generic charfn jets evaluated with MPFR at 200 bits at points
//! of each piece, for the three kinds and the quasipolynomial kind.

use std::path::Path;

use hopfcert::interval::{CInterval, ComplexScalar, Interval, MpCInterval, MpInterval, RealScalar};
use hopfcert::spectrum::axis::{split_affine, FastAxis};
use rand::{Rng, SeedableRng};

fn within(x: &CInterval, y: &MpCInterval) -> bool {
    // the MP point value (tiny box) must lie inside the double enclosure
    x.re.inf() <= y.re.inf_f64()
        && y.re.sup_f64() <= x.re.sup()
        && x.im.inf() <= y.im.inf_f64()
        && y.im.sup_f64() <= x.im.sup()
}

#[test]
fn fast_axis_encloses_mpfr_values() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for f in [
        "uav_octahedron.toml",
        "markets_chartists.toml",
        "markets_momentum.toml",
        "wright.toml",
    ] {
        let m = hopfcert::model::load(&dir.join(f)).unwrap();
        for c in &m.components {
            let s = split_affine(&m.charfn(c)).unwrap();
            let fast = FastAxis::new(&s);
            let mut checked = 0;
            for _ in 0..300 {
                let lo: f64 = rng.gen_range(0.0..300.0);
                let w: f64 = [0.0, 1e-9, 1e-3, 0.1, 0.5][rng.gen_range(0..5)];
                let b = Interval::from_f64_bounds(lo, lo + w, 53);
                let Some(j) = fast.jet(b) else { continue };
                checked += 1;
                for t in [0.0, 0.37, 1.0] {
                    let x = lo + t * w;
                    let bm = MpInterval::from_f64(x, 200);
                    let g = s.axis_jet::<MpCInterval>(&bm);
                    for (a, e) in [
                        (&j.q, &g.q),
                        (&j.q1, &g.q1),
                        (&j.q2, &g.q2),
                        (&j.r, &g.r),
                        (&j.r1, &g.r1),
                        (&j.r2, &g.r2),
                    ] {
                        assert!(within(a, e), "{f} {}: β = {x}: {a:?} ∌ {e:?}", c.name);
                    }
                }
                // and it is not much wider than the generic double evaluation
                let gd = s.axis_jet::<CInterval>(&b);
                assert!(
                    j.g().wid_f64() <= 4.0 * gd.g().wid_f64() + 1e-11 * (1.0 + lo),
                    "{f}: width {b:?} {:?} {:?}",
                    j.g(),
                    gd.g()
                );
            }
            assert!(
                checked > 100,
                "{f}: only {checked} pieces were fast-evaluated"
            );
        }
    }
    let _ = <CInterval as ComplexScalar>::zero(53);
}
