//! `verify` never passes vacuously: a certificate with no claim, or whose summary says "not
//! certified", fails with the reason (issue 13; a CI gate must not pass on it).

mod common;

use common::{run, tmp, words};

#[test]
fn a_not_certified_certificate_without_claims_fails_verify() {
    let out = tmp("hayes.json");
    let path = out.display().to_string();
    let (code, _, _) = run(&words(&format!(
        "certify all examples/hayes.toml -o {path}"
    )));
    assert_eq!(code, 1);
    let (code, text, _) = run(&["verify", &path]);
    assert_eq!(code, 1, "{text}");
    assert!(
        text.contains("FAILED (0/0 claims verified; summary or document rejected)"),
        "{text}"
    );
    assert!(text.contains("holds no claim"), "{text}");
    assert!(text.contains("not certified"), "{text}");
}

#[test]
fn a_certificate_whose_claims_hold_but_whose_summary_is_false_says_so() {
    let m = hopfcert::model::default_model();
    let out = hopfcert::workflow::certify::certify_stability(&m);
    let mut cert = out.certificate;
    if let Some(s) = cert.summary.spectrum_mut() {
        s.stability.as_mut().unwrap().first_component = "V0".into();
    }
    let path = tmp("false-summary.json");
    std::fs::write(&path, cert.to_json()).unwrap();
    let (code, text, _) = run(&["verify", &path.display().to_string()]);
    assert_eq!(code, 1, "{text}");
    let n = cert.claims.len();
    assert!(
        text.contains(&format!(
            "FAILED ({n}/{n} claims verified; summary or document rejected)"
        )),
        "{text}"
    );
    assert!(text.contains("REJECTED: first_component"), "{text}");
}

/// Provenance: the model's SHA-256 is checked; the same command writes the same bytes.
#[test]
fn provenance_hash_is_checked_and_certificates_are_reproducible() {
    let path = tmp("prov.json");
    let p = path.display().to_string();
    let (code, _, err) = run(&words(&format!("certify all -o {p}")));
    assert_eq!(code, 0, "{err}");
    let first = std::fs::read(&path).unwrap();
    let (code, _, _) = run(&words(&format!("certify all -o {p}")));
    assert_eq!(code, 0);
    assert_eq!(
        first,
        std::fs::read(&path).unwrap(),
        "two runs wrote different bytes"
    );
    let mut v: serde_json::Value = serde_json::from_slice(&first).unwrap();
    assert_eq!(v["provenance"]["tool"], "hopfcert");
    assert_eq!(v["provenance"]["command"][0], "certify");
    v["provenance"]["model_sha256"] = serde_json::json!("00");
    std::fs::write(&path, v.to_string()).unwrap();
    let (code, text, _) = run(&["verify", &p]);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("model_sha256"), "{text}");
}
