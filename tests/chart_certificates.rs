//! The committed (τ, α) chart certificates (certificates/charts.sh) re-verify, speak about the
//! committed example models, and agree along the models' own delay with the point certificates
//! of `certify all` (certificates/*.json, a different proof: critical sets and stability below
//! α̂): on the line τ = τ_model every leaf with k = 0 lies below α̂, every leaf with k > 0 above.

mod common;

use hopfcert::certificate::chart::ChartClaim;
use hopfcert::certificate::Claim;
use hopfcert::model::number::parse_exact;
use rug::Rational;

fn read(file: &str) -> hopfcert::certificate::Certificate {
    let text = std::fs::read_to_string(common::root(&format!("certificates/{file}"))).unwrap();
    hopfcert::verify::parse_certificate(&text).unwrap()
}

fn chart(cert: &hopfcert::certificate::Certificate) -> &ChartClaim {
    match cert.claims.as_slice() {
        [Claim::Chart(c)] => c,
        _ => panic!("not a chart certificate"),
    }
}

/// α̂ enclosure `[lo, hi]` of the point certificate (`stable_for_alpha_below`).
fn alpha_hat(file: &str) -> (Rational, Rational) {
    let text = std::fs::read_to_string(common::root(&format!("certificates/{file}"))).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let s = &v["stable_for_alpha_below"];
    let q = |i: usize| parse_exact(s[i].as_str().unwrap()).unwrap();
    (q(0), q(1))
}

fn check(chart_file: &str, model_file: &str, point_file: &str, tau: &str) {
    let cert = read(chart_file);
    let model = std::fs::read_to_string(common::root(&format!("examples/{model_file}"))).unwrap();
    assert_eq!(
        cert.model.source_toml, model,
        "{chart_file} is about another model text"
    );
    let report = hopfcert::verify::verify_certificate(&cert);
    assert!(report.ok(), "{chart_file}: {report:?}");
    let c = chart(&cert);
    assert_eq!(c.y.name, "alpha");
    let (a_lo, a_hi) = alpha_hat(point_file);
    let t = parse_exact(tau).unwrap();
    let q = |s: &str| parse_exact(s).unwrap();
    let mut seen = [0usize; 2];
    for cell in c
        .cells
        .iter()
        .filter(|l| q(&l.x[0]) <= t && t <= q(&l.x[1]))
    {
        match cell.unstable {
            Some(0) => {
                assert!(
                    q(&cell.y[1]) < a_hi,
                    "{chart_file}: stable leaf {:?} above α̂",
                    cell.y
                );
                seen[0] += 1;
            }
            Some(_) => {
                assert!(
                    q(&cell.y[0]) > a_lo,
                    "{chart_file}: unstable leaf {:?} below α̂",
                    cell.y
                );
                seen[1] += 1;
            }
            None => {}
        }
    }
    assert!(
        seen[0] > 0 && seen[1] > 0,
        "{chart_file}: {seen:?} on τ = {tau}"
    );
}

#[test]
fn uav_tau_alpha_chart_verifies_and_agrees_with_the_point_certificate() {
    check(
        "chart_uav_tau_alpha.json",
        "uav_octahedron.toml",
        "uav_octahedron.json",
        "1",
    );
}

#[test]
fn chartists_tau1_alpha_chart_verifies_and_agrees_with_the_point_certificate() {
    check(
        "chart_chartists_tau1_alpha.json",
        "markets_chartists.toml",
        "markets_chartists.json",
        "20",
    );
}

/// The committed momentum-markets charts in the (γ, τ1) plane (the appendix's figures), each
/// re-verified and about the committed model text.
fn momentum(file: &str) -> hopfcert::certificate::Certificate {
    let cert = read(file);
    let model = std::fs::read_to_string(common::root("examples/markets_momentum.toml")).unwrap();
    assert_eq!(
        cert.model.source_toml, model,
        "{file} is about another model text"
    );
    let report = hopfcert::verify::verify_certificate(&cert);
    assert!(report.ok(), "{file}: {report:?}");
    cert
}

/// The model's own (γ, τ1) = (0.2, 0.5) lies in the leaf's box.
fn at_model_point(l: &hopfcert::certificate::chart::ChartCell) -> bool {
    let q = |s: &str| parse_exact(s).unwrap();
    let (g, t) = (q("0.2"), q("0.5"));
    q(&l.x[0]) <= g && g <= q(&l.x[1]) && q(&l.y[0]) <= t && t <= q(&l.y[1])
}

/// The point certificate's V1 critical point n as (α, β) intervals.
fn v1_point(n: usize) -> [(Rational, Rational); 2] {
    let text = std::fs::read_to_string(common::root("certificates/markets_momentum.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let c = v["claims"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["type"] == "critical_point" && c["component"] == "V1" && c["n"] == n)
        .unwrap();
    let iv = |f: &str| {
        let q = |i: usize| parse_exact(c[f][i].as_str().unwrap()).unwrap();
        (q(0), q(1))
    };
    [iv("alpha"), iv("beta")]
}

fn meets(iv: &[String; 2], (lo, hi): &(Rational, Rational)) -> bool {
    parse_exact(&iv[0]).unwrap() <= *hi && *lo <= parse_exact(&iv[1]).unwrap()
}

#[test]
fn momentum_first_hopf_chart_agrees_with_the_point_certificate() {
    let cert = momentum("chart_momentum_first_hopf.json");
    let c = chart(&cert);
    let (lo, hi) = alpha_hat("markets_momentum.json");
    let leaves: Vec<_> = c.cells.iter().filter(|l| at_model_point(l)).collect();
    let mut certified = 0;
    for l in leaves {
        if let Some(h) = &l.first_hopf {
            assert!(
                meets(&h.alpha, &(lo.clone(), hi.clone())),
                "{:?} misses α̂",
                h.alpha
            );
            assert_eq!(h.component, "V1");
            certified += 1;
        }
    }
    assert!(certified > 0, "no certified leaf at the model's point");
}

#[test]
fn momentum_surfaces_chart_agrees_with_the_point_certificate() {
    let cert = momentum("chart_momentum_surfaces.json");
    let c = chart(&cert);
    let mut seen = 0;
    for l in c.cells.iter().filter(|l| at_model_point(l)) {
        for s in &l.surfaces {
            let [a, b] = v1_point(s.n);
            assert!(meets(&s.alpha, &a) && meets(&s.beta, &b), "n = {}", s.n);
            seen += 1;
        }
    }
    assert!(seen > 0, "no certified surface box at the model's point");
}

#[test]
fn momentum_double_hopf_chart_holds_the_published_point_without_resonance() {
    let cert = momentum("chart_momentum_double_hopf.json");
    let c = chart(&cert);
    let q = |s: &str| parse_exact(s).unwrap();
    let inside = |iv: &[String; 2], v: &str| q(&iv[0]) <= q(v) && q(v) <= q(&iv[1]);
    // the dissertation's point (printed to 10 digits, double to about 6: erratum 10)
    let b = c
        .double_hopf
        .iter()
        .find(|b| inside(&b.x, "0.7760643397"))
        .expect("a box over the published γ");
    assert!(inside(&b.y, "0.1678667007") && inside(&b.alpha, "0.4029160833"));
    assert!(c
        .double_hopf
        .iter()
        .all(|b| q(&b.ratio[1]) < 2 || q(&b.ratio[0]) > 2));
}

/// The critical point n of V1 at γ = 0, where P = λ + a₁ + αb(1 − e^{−λτ₂})/λ does not depend
/// on τ1: with θ = τ₂β, Re and Im of λP = 0 give β = −a₁ tan(θ/2) and α = −a₁β/(b sin θ) > 0,
/// one root per branch τ₂β/2 ∈ (π/2 + (n − 1)π, π + (n − 1)π) (bisection in doubles).
fn v1_point_at_gamma_zero(n: usize) -> (f64, f64) {
    let (a1, b, tau2) = (0.5 - 0.31, 0.2, 60.0);
    let h = |beta: f64| beta + a1 * (tau2 * beta / 2.0).tan();
    let k = (n - 1) as f64;
    let pi = std::f64::consts::PI;
    let (mut lo, mut hi) = (
        (pi / 2.0 + k * pi) * 2.0 / tau2 + 1e-12,
        (pi + k * pi) * 2.0 / tau2,
    );
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if h(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let beta = 0.5 * (lo + hi);
    (-a1 * beta / (b * (tau2 * beta).sin()), beta)
}

/// The appendix's whole window (0 ≤ γ < 1, 0 ≤ τ1 ≤ τ2, n ≤ 5) re-verifies, and on its γ = 0
/// edge every certified leaf's box n holds the critical point n found in closed form.
#[test]
fn momentum_appendix_window_surfaces_hold_the_closed_form_points_at_gamma_zero() {
    let cert = momentum("chart_momentum_surfaces_appendix.json");
    let c = chart(&cert);
    let q = |s: &str| parse_exact(s).unwrap();
    assert_eq!(
        (c.y.name.as_str(), q(&c.y.lo), q(&c.y.hi)),
        ("tau1", q("0"), q("60"))
    );
    assert_eq!(c.n_max, Some(5));
    let inside = |iv: &[String; 2], v: f64| {
        let slack = 1e-12 * v.abs();
        q(&iv[0]).to_f64() - slack <= v && v <= q(&iv[1]).to_f64() + slack
    };
    let mut seen = 0;
    for l in c.cells.iter().filter(|l| q(&l.x[0]) == 0) {
        for s in &l.surfaces {
            let (alpha, beta) = v1_point_at_gamma_zero(s.n);
            assert!(
                inside(&s.alpha, alpha) && inside(&s.beta, beta),
                "τ1 ∈ {:?}, n = {}: ({alpha}, {beta}) outside {:?} × {:?}",
                l.y,
                s.n,
                s.alpha,
                s.beta
            );
            seen += 1;
        }
    }
    assert!(seen >= 5 * 8, "only {seen} boxes on the γ = 0 edge");
}
