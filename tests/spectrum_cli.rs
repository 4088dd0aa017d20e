//! The spectral commands and `verify` through the binary: outputs, exit codes, bad inputs.

mod common;
use common::{root, run_out, stderr, stdout, tmp, words};

#[test]
fn committed_certificates_verify() {
    for f in [
        "certificates/uav_octahedron.json",
        "certificates/markets_chartists.json",
        "certificates/markets_momentum.json",
    ] {
        let o = run_out(&["verify", &root(f)]);
        assert_eq!(o.status.code(), Some(0), "{f}: {}", stdout(&o));
        assert!(stdout(&o).contains("VERIFIED"));
    }
}

#[test]
fn critical_json_has_contract_fields() {
    let o = run_out(&words("certify crossing --component V2 --count 3 --json"));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["format"], "hopfcert-certificate");
    assert_eq!(v["version"], 1);
    let cp = v["critical_points"].as_array().unwrap();
    assert_eq!(cp.len(), 3);
    for (i, p) in cp.iter().enumerate() {
        assert_eq!(p["component"], "V2");
        assert_eq!(p["n"], i + 1);
        assert_eq!(p["unique"], true);
        assert_eq!(p["beta"].as_array().unwrap().len(), 2);
        assert_eq!(p["alpha"].as_array().unwrap().len(), 2);
        assert_eq!(p["crossing"]["sign"], 1);
        assert_eq!(p["crossing"]["crossing_number"], -1);
    }
    assert!(v["complete_up_to_beta"].is_string());
}

#[test]
fn critical_digits_and_beta_max() {
    let f = tmp("v3.json");
    let o = run_out(&[
        "certify",
        "critical",
        "--component",
        "V3",
        "--beta-max",
        "20",
        "--digits",
        "40",
        "-o",
        f.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("3.6731944063042514455026050048820206316"));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&f).unwrap()).unwrap();
    assert_eq!(v["critical_points"].as_array().unwrap().len(), 3); // β ≈ 3.67, 9.63, 15.83
    assert_eq!(v["complete_up_to_beta"], "20");
    let o = run_out(&["verify", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
}

#[test]
fn stability_json() {
    let o = run_out(&["certify", "stability", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["certified"], true);
    assert_eq!(v["first_component"], "V2");
    let lo: f64 = v["stable_for_alpha_below"][0]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let hi: f64 = v["stable_for_alpha_below"][1]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!(lo <= 6.010929581875344 && 6.010929581875343 <= hi);
}

#[test]
fn certify_all_writes_a_verifiable_certificate() {
    let f = tmp("all.json");
    let o = run_out(&["certify", "all", "-o", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(
        s.contains("Stability is lost in a Hopf bifurcation on V2"),
        "{s}"
    );
    assert!(s.contains("Component V0") && s.contains("Component V3"));
    assert!(s.contains("time:"));
    let o = run_out(&["verify", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
}

#[test]
fn tampered_certificate_exits_1_and_says_why() {
    let f = tmp("tampered.json");
    let text = std::fs::read_to_string(root("certificates/uav_octahedron.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    // flip the sign of the first critical point's crossing in its claim
    let claims = v["claims"].as_array_mut().unwrap();
    let c = claims
        .iter_mut()
        .find(|c| c["type"] == "critical_point")
        .unwrap();
    c["crossing"]["sign"] = serde_json::json!(-1);
    std::fs::write(&f, serde_json::to_string(&v).unwrap()).unwrap();
    let o = run_out(&["verify", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("sign"), "{}", stdout(&o));
}

#[test]
fn unreadable_certificates_exit_2() {
    let o = run_out(&["verify", "/nonexistent/hopfcert.json"]);
    assert_eq!(o.status.code(), Some(2));
    let f = tmp("garbage.json");
    std::fs::write(&f, "{not json").unwrap();
    let o = run_out(&["verify", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not a hopfcert certificate"));
}

#[test]
fn bad_inputs_are_clear_errors() {
    let o = run_out(&words("certify critical --component V9"));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("V9"), "{}", stderr(&o));
    let o = run_out(&words("certify critical --component V2 --beta-max -3"));
    assert_eq!(o.status.code(), Some(2));
    let o = run_out(&words("certify critical --component V2 --beta-max abc"));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--beta-max"));
    let o = run_out(&words("certify critical --component V2 --count 0"));
    assert_eq!(o.status.code(), Some(2));
    let o = run_out(&words("certify critical --component V2 --digits 0"));
    assert_eq!(o.status.code(), Some(2));
    let o = run_out(&["certify", "stability", "/nonexistent/model.toml"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn non_affine_model_is_not_certified() {
    let f = tmp("quad.toml");
    std::fs::write(
        &f,
        "name = \"quadratic in alpha\"\nkind = \"quasipolynomial\"\n\n[[term]]\ncoeff = \"1\"\npower = 1\n\n\
         [[term]]\ncoeff = [\"0\", \"0\", \"1\"]\nkernel = \"exp\"\ntau = \"1\"\n",
    )
    .unwrap();
    let o = run_out(&["model", "show", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let comp = stdout(&o)
        .lines()
        .find_map(|l| {
            l.trim()
                .strip_prefix("P_")
                .map(|r| r.split('(').next().unwrap().to_string())
        })
        .unwrap();
    let o = run_out(&[
        "certify",
        "critical",
        f.to_str().unwrap(),
        "--component",
        &comp,
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("affine"), "{}", stderr(&o));
}
