//! Double-Hopf charts (issue 11, `--what double-hopf`) of the momentum markets' V1 in the
//! (γ, τ1) plane near the dissertation's double-Hopf point (neutral chapter: γ = 0.7760643397,
//! τ1 = 0.1678667007, α = 0.4029160833, β₁ = 0.1007507146, β₂ = 0.2014401509, τ2 = 60), and
//! the α_{n,1} surfaces (`--what surfaces`).
//!
//! Independent values: the joint system P(α, iβ₁) = P(α, iβ₂) = 0 with
//! P = iβ(1 − γ e^{−iβτ1}) + a_1 + α b (1 − e^{−iβτ2})/(iβ) solved for (τ1, α, β₁, β₂) by
//! Newton's method in 200-bit MPFR written here (finite-difference Jacobian, started from the
//! published point, continued in γ), not the tool's evaluator. Every recorded box contains the
//! solution at points of its γ-piece, and its β₂/β₁ enclosure the solution's ratio; the ratio
//! stays below 2 (erratum 10: no 2:1 resonance). Tampered boxes fail `verify`.

mod common;

use hopfcert::certificate::chart::{ChartClaim, ChartShard, ChartWhat};
use hopfcert::certificate::critical::PieceProof;
use hopfcert::certificate::Claim;
use hopfcert::model::number::parse_exact;
use hopfcert::spectrum::chart::{ChartOptions, ChartSpec};
use hopfcert::workflow::chart::{chart_stability, merge_shards, parse_axis, ChartOutcome};
use rug::{Complex, Float, Rational};
use std::sync::OnceLock;

const PREC: u32 = 200;

fn chart(what: ChartWhat, x: &str, y: &str, depth: u32, n_max: usize) -> ChartOutcome {
    sharded(what, (x, y), depth, n_max, None)
}

fn sharded(
    what: ChartWhat,
    (x, y): (&str, &str),
    depth: u32,
    n_max: usize,
    shard: Option<ChartShard>,
) -> ChartOutcome {
    let model = common::example_model("markets_momentum.toml");
    let spec = ChartSpec {
        x: parse_axis(x, "--x").unwrap(),
        y: parse_axis(y, "--y").unwrap(),
        alpha: None,
        components: vec!["V1".into()],
    };
    let opts = ChartOptions {
        max_depth: depth,
        what,
        n_max,
        shard,
        ..ChartOptions::default()
    };
    chart_stability(&model, &spec, &opts).unwrap()
}

fn double_hopf() -> &'static ChartOutcome {
    static C: OnceLock<ChartOutcome> = OnceLock::new();
    C.get_or_init(|| {
        let (x, y) = ("gamma=77/100:39/50:2", "tau1=3/20:19/100:1");
        chart(ChartWhat::DoubleHopf, x, y, 4, 2)
    })
}

fn claim(out: &ChartOutcome) -> &ChartClaim {
    out.claim().unwrap()
}

fn q(s: &str) -> Rational {
    parse_exact(s).unwrap()
}

fn fl(x: &Rational) -> Float {
    Float::with_val(PREC, x)
}

/// P(α, iβ) of V1 (a_1 = 0.19, b = 0.2, τ2 = 60: the example file's values, read here from it).
struct V1 {
    a1: Float,
    b: Float,
    tau2: Float,
}

fn v1() -> V1 {
    let m = common::example_model("markets_momentum.toml");
    let c = m.component("V1").unwrap();
    V1 {
        a1: fl(&m.a_j(c).lo),
        b: fl(m.params.get("b").unwrap()),
        tau2: fl(m.params.get("tau2").unwrap()),
    }
}

impl V1 {
    fn p(&self, gamma: &Float, tau1: &Float, alpha: &Float, beta: &Float) -> Complex {
        let ib = Complex::with_val(PREC, (Float::new(PREC), beta.clone()));
        let e = |tau: &Float| (-Complex::with_val(PREC, &ib * tau)).exp();
        let one = Complex::with_val(PREC, 1);
        let q = Complex::with_val(PREC, &ib * (one.clone() - e(tau1) * gamma)) + &self.a1;
        let r = Complex::with_val(PREC, (one - e(&self.tau2)) * &self.b) / &ib;
        q + r * alpha
    }

    /// The four real equations at z = (τ1, α, β₁, β₂).
    fn f(&self, gamma: &Float, z: &[Float; 4]) -> [Float; 4] {
        let p1 = self.p(gamma, &z[0], &z[1], &z[2]);
        let p2 = self.p(gamma, &z[0], &z[1], &z[3]);
        let part =
            |c: &Complex, re: bool| Float::with_val(PREC, if re { c.real() } else { c.imag() });
        [
            part(&p1, true),
            part(&p1, false),
            part(&p2, true),
            part(&p2, false),
        ]
    }

    /// Newton's method (finite-difference Jacobian, step 10⁻³⁰) from `z`.
    fn solve(&self, gamma: &Float, mut z: [Float; 4]) -> [Float; 4] {
        let h = Float::with_val(PREC, 1e-30);
        for _ in 0..40 {
            let f0 = self.f(gamma, &z);
            let mut jm: Vec<Vec<Float>> = vec![vec![Float::new(PREC); 4]; 4];
            for k in 0..4 {
                let mut zk = z.clone();
                zk[k] += &h;
                let fk = self.f(gamma, &zk);
                for r in 0..4 {
                    jm[r][k] = Float::with_val(PREC, &fk[r] - &f0[r]) / &h;
                }
            }
            let dz = gauss(jm, f0.to_vec());
            for (zi, d) in z.iter_mut().zip(&dz) {
                *zi -= d;
            }
            if dz.iter().all(|d| d.clone().abs() < 1e-50) {
                return z;
            }
        }
        panic!("Newton did not converge at γ = {gamma}");
    }
}

/// Solves `a x = b` by Gaussian elimination with partial pivoting, in MPFR.
fn gauss(mut a: Vec<Vec<Float>>, mut b: Vec<Float>) -> Vec<Float> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &k| {
                a[i][c]
                    .clone()
                    .abs()
                    .partial_cmp(&a[k][c].clone().abs())
                    .unwrap()
            })
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = Float::with_val(PREC, &a[r][c] / &a[c][c]);
            let pivot_row = a[c].clone();
            for (x, p) in a[r].iter_mut().zip(&pivot_row).skip(c) {
                *x -= Float::with_val(PREC, &f * p);
            }
            let t = Float::with_val(PREC, &f * &b[c]);
            b[r] -= t;
        }
    }
    let mut x = vec![Float::new(PREC); n];
    for r in (0..n).rev() {
        let mut s = b[r].clone();
        for k in r + 1..n {
            s -= Float::with_val(PREC, &a[r][k] * &x[k]);
        }
        x[r] = s / &a[r][r];
    }
    x
}

fn published() -> [Float; 4] {
    [
        "0.1678667007",
        "0.4029160833",
        "0.1007507146",
        "0.2014401509",
    ]
    .map(|s| Float::with_val(PREC, Float::parse(s).unwrap()))
}

fn contains(iv: &[String; 2], v: &Float) -> bool {
    let v = v.to_rational().unwrap();
    q(&iv[0]) <= v && v <= q(&iv[1])
}

#[test]
fn boxes_contain_the_independent_double_hopf_points_and_the_ratio_is_not_two() {
    let c = claim(double_hopf());
    assert!(hopfcert::verify::verify_certificate(&double_hopf().certificate).ok());
    assert!(c.double_hopf.len() >= 8, "{} boxes", c.double_hopf.len());
    let m = v1();
    // continuation in γ: from the published point down to the chart's lowest γ, then upwards
    // through the boxes in γ order
    let mut boxes: Vec<_> = c.double_hopf.iter().collect();
    boxes.sort_by_key(|b| q(&b.x[0]));
    let g0 = q("0.7760643397");
    let mut z = m.solve(&fl(&g0), published());
    let low = q(&boxes[0].x[0]);
    for k in 1..=8u32 {
        let g = g0.clone() + (low.clone() - g0.clone()) * Rational::from((k, 8u32));
        z = m.solve(&fl(&g), z.clone());
    }
    for b in boxes {
        let n: Vec<usize> = b.index.iter().map(|i| i.n).collect();
        assert_eq!((b.components[0].as_str(), n), ("V1", vec![1, 2]));
        for t in [1u32, 2, 3] {
            let g = (q(&b.x[1]) - q(&b.x[0])) * Rational::from((t, 4u32)) + q(&b.x[0]);
            z = m.solve(&fl(&g), z.clone());
            let inside = [&b.y, &b.alpha, &b.beta[0], &b.beta[1]];
            for (iv, v) in inside.iter().zip(&z) {
                assert!(contains(iv, v), "γ = {g}: {v} outside {iv:?}");
            }
            let ratio = Float::with_val(PREC, &z[3] / &z[2]);
            assert!(
                contains(&b.ratio, &ratio),
                "ratio {ratio} outside {:?}",
                b.ratio
            );
        }
        assert!(q(&b.ratio[1]) < 2, "β₂/β₁ ≤ {} reaches 2", b.ratio[1]);
    }
}

#[test]
fn the_published_point_is_a_double_hopf_point_to_its_printed_digits() {
    let m = v1();
    let g = Float::with_val(PREC, Float::parse("0.7760643397").unwrap());
    let z = m.solve(&g, published());
    for (v, p) in z.iter().zip(published()) {
        let d = Float::with_val(PREC, v - &p).abs();
        // erratum 10: the printed point is double only to about six digits (τ1 = 0.167872 here)
        assert!(d < 1e-5, "{v} against the printed {p}");
    }
    let ratio = Float::with_val(PREC, &z[3] / &z[2]).to_f64();
    assert!(
        (ratio - 1.99939178).abs() < 1e-5 && ratio < 2.0,
        "ratio {ratio}"
    );
    // the chart's box over this γ holds the solution
    let b = claim(double_hopf())
        .double_hopf
        .iter()
        .find(|b| contains(&b.x, &g))
        .expect("a box over the published γ");
    assert!(contains(&b.y, &z[0]) && contains(&b.alpha, &z[1]));
}

#[test]
fn tampered_double_hopf_boxes_fail_verify() {
    let cert = &double_hopf().certificate;
    let tamper = |edit: &dyn Fn(&mut ChartClaim)| {
        let mut c = cert.clone();
        if let Claim::Chart(x) = &mut c.claims[0] {
            edit(x);
        }
        let back = hopfcert::verify::parse_certificate(&c.to_json()).unwrap();
        hopfcert::verify::verify_certificate(&back).ok()
    };
    // the y-interval shifted off the curve
    assert!(!tamper(&|c| {
        let y = &mut c.double_hopf[0].y;
        let w = q(&y[1]) - q(&y[0]);
        *y = [
            (q(&y[0]) + w.clone()).to_string(),
            (q(&y[1]) + w).to_string(),
        ];
    }));
    // a ratio that claims the 2:1 resonance
    assert!(!tamper(&|c| c.double_hopf[0].ratio[1] = "1.99".into()));
    // the box of another γ-piece
    assert!(!tamper(&|c| {
        let other = c.double_hopf.last().unwrap().clone();
        c.double_hopf[0].y = other.y;
        c.double_hopf[0].alpha = other.alpha;
    }));
    // the piece widened (its path no longer matches the recorded x)
    assert!(!tamper(&|c| c.double_hopf[0].path.push('0')));
    // the two frequencies swapped
    assert!(!tamper(&|c| c.double_hopf[0].beta.swap(0, 1)));
    // the indices: each proven by its boxes below and its cover in β
    assert!(tamper(&|_| {}));
    assert!(!tamper(&|c| c.double_hopf[0].index[0].n = 2));
    assert!(!tamper(&|c| {
        let ix = &mut c.double_hopf[0].index[1];
        ix.below.clear();
        ix.n = 1;
    }));
    assert!(!tamper(&|c| c.double_hopf[0].index.swap(0, 1)));
    // n_max below a proven index
    assert!(!tamper(&|c| c.n_max = Some(1)));
    assert!(!tamper(&|c| {
        c.double_hopf[0].index.pop();
    }));
    assert!(!tamper(&|c| {
        let cover = &mut c.double_hopf[0].index[1].cover;
        cover.retain(|p| !matches!(p.proof, PieceProof::CriticalPoint { n: 1 }));
    }));
}

/// The critical points (β, α) of V1 at (γ, τ1) with β ≤ 0.35 and α > 0, by increasing β: the
/// sign changes of g = Im(Q conj R) on a 2⁻¹⁴ grid (α = −Re(Q conj R)/|R|² there far from the
/// zeros of R), refined by MPFR bisection.
fn critical_points(m: &V1, gamma: &Float, tau1: &Float) -> Vec<(Float, Float)> {
    let zero = Float::new(PREC);
    let qr = |beta: &Float| {
        let a0 = m.p(gamma, tau1, &zero, beta);
        let r = Complex::with_val(
            PREC,
            m.p(gamma, tau1, &Float::with_val(PREC, 1), beta) - &a0,
        );
        let x = Complex::with_val(PREC, &a0 * r.clone().conj());
        let n = Float::with_val(PREC, r.norm_ref());
        (
            Float::with_val(PREC, x.imag()),
            -Float::with_val(PREC, x.real()) / n,
        )
    };
    let step = 1.0 / 16384.0;
    let mut out = Vec::new();
    let mut prev = qr(&Float::with_val(PREC, step)).0;
    for k in 1..(0.35 / step) as u32 {
        let (b0, b1) = (f64::from(k) * step, f64::from(k + 1) * step);
        let (next, a) = qr(&Float::with_val(PREC, b1));
        let change = prev.is_sign_negative() != next.is_sign_negative();
        prev = next;
        if !change || !(-1.0..10.0).contains(&a.to_f64()) {
            continue;
        }
        let (mut lo, mut hi) = (Float::with_val(PREC, b0), Float::with_val(PREC, b1));
        let neg = qr(&lo).0.is_sign_negative();
        for _ in 0..120 {
            let mid = Float::with_val(PREC, &lo + &hi) / 2u32;
            if qr(&mid).0.is_sign_negative() == neg {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let a = qr(&lo).1;
        if a > 0 {
            out.push((lo, a));
        }
    }
    out
}

#[test]
fn surface_boxes_contain_the_pointwise_critical_points_and_verify() {
    let out = chart(
        ChartWhat::Surfaces,
        "gamma=9/20:1/2:1",
        "tau1=3/10:7/20:1",
        1,
        2,
    );
    let c = claim(&out);
    assert!(hopfcert::verify::verify_certificate(&out.certificate).ok());
    assert_eq!(
        out.boundary, 0,
        "every leaf of this small window is certified"
    );
    let m = v1();
    for cell in &c.cells {
        let at = |iv: &[String; 2]| fl(&((q(&iv[0]) + q(&iv[1])) / 2u32));
        let (g, t) = (at(&cell.x), at(&cell.y));
        let pts = critical_points(&m, &g, &t);
        for s in &cell.surfaces {
            let (beta, alpha) = &pts[s.n - 1];
            assert!(
                contains(&s.alpha, alpha) && contains(&s.beta, beta),
                "n = {}",
                s.n
            );
        }
    }
    let mut bad = out.certificate.clone();
    if let Claim::Chart(x) = &mut bad.claims[0] {
        let s = &mut x.cells[0].surfaces;
        s.swap(0, 1);
    }
    assert!(!hopfcert::verify::verify_certificate(&bad).ok());
    let mut bad = out.certificate.clone();
    if let Claim::Chart(x) = &mut bad.claims[0] {
        x.cells[0].surfaces[0].alpha[1] = x.cells[0].surfaces[0].alpha[0].clone();
    }
    assert!(!hopfcert::verify::verify_certificate(&bad).ok());
}

/// The indices n of the surface boxes are proven by each leaf's cover in β: without it, with a
/// gap in it, or with the piece naming a box re-labelled as an exclusion, verify refuses.
#[test]
fn surface_indices_need_their_cover() {
    let out = chart(
        ChartWhat::Surfaces,
        "gamma=9/20:1/2:1",
        "tau1=3/10:7/20:1",
        1,
        2,
    );
    assert!(hopfcert::verify::verify_certificate(&out.certificate).ok());
    assert_eq!(out.boundary, 0);
    let tamper = |f: &dyn Fn(&mut ChartClaim)| {
        let mut bad = out.certificate.clone();
        if let Claim::Chart(x) = &mut bad.claims[0] {
            f(x);
        }
        hopfcert::verify::verify_certificate(&bad).ok()
    };
    assert!(!tamper(&|c| c.cells[0].cover.clear()));
    assert!(!tamper(&|c| {
        c.cells[0].cover.remove(1);
    }));
    assert!(!tamper(&|c| {
        let named = c.cells[0]
            .cover
            .iter_mut()
            .find(|p| matches!(p.proof, PieceProof::CriticalPoint { .. }))
            .unwrap();
        named.proof = PieceProof::MonotoneNoSignChange;
    }));
    // a cover that names only the first box, ending below the second
    assert!(!tamper(&|c| {
        let cover = &mut c.cells[0].cover;
        let first = cover
            .iter()
            .position(|p| matches!(p.proof, PieceProof::CriticalPoint { .. }))
            .unwrap();
        cover.truncate(first + 1);
    }));
}

/// A double-Hopf chart sharded by grid column: the shares verify, hold only their columns, and
/// merged give the unsharded chart byte for byte; a box moved into the other share fails.
#[test]
fn double_hopf_shards_merge_to_the_unsharded_chart() {
    let axes = ("gamma=77/100:39/50:2", "tau1=3/20:19/100:1");
    let share = |index| {
        let s = ChartShard { index, count: 2 };
        sharded(ChartWhat::DoubleHopf, axes, 4, 2, Some(s)).certificate
    };
    let shards = [share(1), share(2)];
    for (i, s) in shards.iter().enumerate() {
        assert!(hopfcert::verify::verify_certificate(s).ok());
        let c = match &s.claims[0] {
            Claim::Chart(c) => c,
            _ => panic!("not a chart"),
        };
        assert!(!c.double_hopf.is_empty(), "share {} has no box", i + 1);
        assert!(c.double_hopf.iter().all(|b| b.grid_x == i as u32));
    }
    let merged = merge_shards(&shards).unwrap();
    assert_eq!(merged.to_json(), double_hopf().certificate.to_json());
    let mut bad = shards[0].clone();
    if let (Claim::Chart(c), Claim::Chart(d)) = (&mut bad.claims[0], &shards[1].claims[0]) {
        c.double_hopf.push(d.double_hopf[0].clone());
    }
    assert!(!hopfcert::verify::verify_certificate(&bad).ok());
    assert!(merge_shards(&[bad, shards[1].clone()]).is_err());
}
