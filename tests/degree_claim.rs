//! The degree claim of a certificate: built on the embedded UAV model, re-checked through twisted
//! marks, and rejected when tampered with.

use hopfcert::certificate::degree::DegreeClaim;
use hopfcert::degree::claim::{check_claim, degree_claim};
use hopfcert::degree::invariant::ZeroModeSign;

fn claim() -> (hopfcert::model::Model, DegreeClaim) {
    let m = hopfcert::model::default_model();
    let alpha = ["6.0109295".to_string(), "6.0109296".to_string()];
    let c = degree_claim(&m, "V2", 1, &alpha, &[("V2".into(), 1, -1)], 1).unwrap();
    (m, c)
}

#[test]
fn uav_claim_verifies_and_round_trips() {
    let (m, c) = claim();
    assert!(c.invariant_known);
    assert_eq!(c.invariant.len(), 4);
    assert_eq!(c.invariant.iter().filter(|t| t.maximal).count(), 3);
    assert!(c
        .components
        .iter()
        .all(|x| x.zero_mode == ZeroModeSign::Positive));
    check_claim(&m, &c).unwrap();
    let text = serde_json::to_string(&c).unwrap();
    let back: DegreeClaim = serde_json::from_str(&text).unwrap();
    assert_eq!(back, c);
    check_claim(&m, &back).unwrap();
}

#[test]
fn tampered_claims_fail() {
    let (m, c) = claim();
    let mut bad = c.clone();
    bad.invariant[0].coeff += 1;
    assert!(check_claim(&m, &bad).is_err());
    let mut bad = c.clone();
    bad.invariant.pop();
    assert!(check_claim(&m, &bad).is_err());
    let mut bad = c.clone();
    bad.components[1].zero_mode = ZeroModeSign::Negative;
    assert!(check_claim(&m, &bad).is_err());
    let mut bad = c.clone();
    bad.invariant[0].theta[0] =
        (bad.invariant[0].theta[0] + 1) % bad.invariant[0].image_order.max(2);
    assert!(check_claim(&m, &bad).is_err());
    let mut bad = c.clone();
    bad.invariant[1].name = "Z1^{Z1} ×^{S4} S4".into();
    assert!(check_claim(&m, &bad).is_err());
    let mut bad = c;
    bad.group_generators.pop();
    assert!(check_claim(&m, &bad).is_err());
}

/// α where a_j + α b τ changes sign is impossible for this model (α > 0); an interval reaching
/// into negative α is refused as unknown, and ω is then not claimed.
#[test]
fn unknown_zero_mode_gives_no_invariant() {
    let m = hopfcert::model::default_model();
    let alpha = ["-5".to_string(), "6".to_string()];
    let c = degree_claim(&m, "V2", 1, &alpha, &[("V2".into(), 1, -1)], 1).unwrap();
    assert!(!c.invariant_known);
    assert!(c.invariant.is_empty());
    assert_eq!(c.reduced.len(), 4);
    check_claim(&m, &c).unwrap();
}

/// With a = −9 every a_j + α b τ is negative at α = 1: every zero-mode factor is deg_{V_j}, ω is
/// the product δ·Σ t deg (different from the sum), and the claim still re-checks through marks.
#[test]
fn negative_zero_modes_enter_the_invariant_and_verify() {
    let text = hopfcert::model::DEFAULT_MODEL_TOML.replacen("a = \"1\"", "a = \"-9\"", 1);
    let m = hopfcert::model::parse_str(&text, "uav a=-9").unwrap();
    let alpha = ["1".to_string(), "1".to_string()];
    let c = degree_claim(&m, "V2", 1, &alpha, &[("V2".into(), 1, -1)], 1).unwrap();
    assert!(c
        .components
        .iter()
        .all(|x| x.zero_mode == ZeroModeSign::Negative));
    assert!(c.invariant_known);
    check_claim(&m, &c).unwrap();
    let (m0, c0) = claim();
    let _ = m0;
    let names = |c: &DegreeClaim| {
        let mut v: Vec<(i64, String)> = c
            .invariant
            .iter()
            .map(|t| (t.coeff, t.name.clone()))
            .collect();
        v.sort();
        v
    };
    assert_ne!(names(&c), names(&c0));
    // the reduced invariant has no zero-mode factor
    assert_eq!(
        c.reduced
            .iter()
            .map(|t| (t.coeff, t.name.clone()))
            .collect::<Vec<_>>()
            .len(),
        c0.reduced.len()
    );
}
