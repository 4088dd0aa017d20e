//! `certify all --digits D` (issue 13 item 6): every critical point of the certificate to D
//! significant digits — small D from the double boxes, large D by MPFR polish — verified, and
//! at D = 40 matching the reference constants (Arb/mpmath, tests/data via
//! examples/constants-uav.json) through `compare`.

mod common;

use common::{run, tmp};

#[test]
fn every_digit_count_certifies_and_verifies() {
    for d in ["1", "5", "10", "15", "40"] {
        let path = tmp(&format!("all-digits-{d}.json"));
        let p = path.to_str().unwrap();
        let (code, out, err) = run(&["certify", "all", "--digits", d, "-o", p]);
        assert_eq!(code, 0, "--digits {d}: {out}{err}");
        let (code, out, _) = run(&["verify", p]);
        assert_eq!(code, 0, "--digits {d}: {out}");
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
        let digits: Vec<u64> = v["claims"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["type"] == "critical_point")
            .map(|c| c["digits"].as_u64().expect("a digits record"))
            .collect();
        assert!(!digits.is_empty());
        assert!(digits.iter().all(|x| x.to_string() == d), "{digits:?}");
        if d == "40" {
            let constants = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/constants-uav.json");
            let (code, out, err) = run(&["compare", p, "--constants", constants, "--digits", "38"]);
            assert_eq!(code, 0, "{out}{err}");
        }
    }
}

#[test]
fn digits_with_global_is_refused() {
    let (code, _, err) = run(&["certify", "all", "--global", "--digits", "20"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--digits with --global"), "{err}");
}

/// A 5-ring: μ = −(1+√5)/8 and (√5−1)/8 are irrational, enclosed from the exact cyclotomic
/// values with MPFR; 60 digits certify, 80 say that the coefficient's own width is the limit.
#[test]
fn irrational_coupling_eigenvalues_reach_many_digits() {
    let model = tmp("ring5.toml");
    std::fs::write(
        &model,
        "name = \"ring of 5\"\nkind = \"distributed\"\n[parameters]\na = \"1\"\nb = \"1\"\n\
         tau = \"1\"\n[network]\nagents = 5\nsymmetry = [\"(1,2,3,4,5)\", \"(2,5)(3,4)\"]\n\
         coupling = [[\"0\",\"1/4\",\"0\",\"0\",\"1/4\"],[\"1/4\",\"0\",\"1/4\",\"0\",\"0\"],\
         [\"0\",\"1/4\",\"0\",\"1/4\",\"0\"],[\"0\",\"0\",\"1/4\",\"0\",\"1/4\"],\
         [\"1/4\",\"0\",\"0\",\"1/4\",\"0\"]]\n",
    )
    .unwrap();
    let m = model.to_str().unwrap();
    let out = tmp("ring5-60.json");
    let (code, text, err) = run(&[
        "certify",
        "all",
        m,
        "--digits",
        "60",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{text}{err}");
    let (code, text, _) = run(&["verify", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{text}");
    // every V2 point (μ = −(1+√5)/8) carries the 60 digits
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert!(v["claims"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["type"] == "critical_point" && c["component"] == "V2")
        .all(|c| c["digits"] == 60));
    let out80 = tmp("ring5-80.json");
    let (code, text, _) = run(&[
        "certify",
        "all",
        m,
        "--digits",
        "80",
        "-o",
        out80.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(text.contains("precision is the limit"), "{text}");
}
