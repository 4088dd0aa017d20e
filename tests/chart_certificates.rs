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
