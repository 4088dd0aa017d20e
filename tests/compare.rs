//! `compare CERT --constants FILE`: the reference constants (40 digits, from
//! shared/reference/constants, shipped as examples/constants-uav.json) match the committed
//! certificate; a constant altered in its 20th digit is caught by a 40-digit certificate.

mod common;

use common::{root, run, tmp, words};

#[test]
fn the_reference_constants_match_the_committed_certificate() {
    let (code, out, err) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &root("examples/constants-uav.json"),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("VERIFIED"), "{out}");
    assert!(
        out.contains("108 constants") && out.contains("108 match, 0 mismatch"),
        "{out}"
    );
}

/// The V2 α and β constants with n ≤ 3 of the shipped file, as CSV.
fn v2_csv(alter: Option<(usize, usize)>) -> String {
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root("examples/constants-uav.json")).unwrap(),
    )
    .unwrap();
    let mut csv = String::from("component,n,quantity,value\n");
    let rows = v["constants"].as_array().unwrap().iter().filter(|c| {
        c["component"] == "V2"
            && c["n"].as_u64().unwrap() <= 3
            && c["quantity"] != "re_dlambda_dalpha"
    });
    for (i, c) in rows.enumerate() {
        let mut value = c["value"].as_str().unwrap().to_string();
        if let Some((row, digit)) = alter {
            if row == i {
                // the digit-th significant digit, counted past the leading "6." or "3."
                let pos = value
                    .char_indices()
                    .filter(|(_, ch)| ch.is_ascii_digit())
                    .nth(digit - 1)
                    .unwrap()
                    .0;
                let d = value.as_bytes()[pos] - b'0';
                value.replace_range(pos..pos + 1, &(((d + 1) % 10).to_string()));
            }
        }
        csv.push_str(&format!(
            "V2,{},{},{value}\n",
            c["n"],
            c["quantity"].as_str().unwrap()
        ));
    }
    csv
}

#[test]
fn a_constant_altered_in_its_20th_digit_is_caught_at_40_digits() {
    let cert = tmp("v2-40.json");
    let (code, _, err) = run(&words(&format!(
        "certify critical --component V2 --count 3 --digits 40 -o {}",
        cert.display()
    )));
    assert_eq!(code, 0, "{err}");
    let good = tmp("good.csv");
    std::fs::write(&good, v2_csv(None)).unwrap();
    let (code, out, _) = run(&[
        "compare",
        &cert.display().to_string(),
        "--constants",
        &good.display().to_string(),
    ]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("6 match, 0 mismatch"), "{out}");
    let bad = tmp("bad.csv");
    std::fs::write(&bad, v2_csv(Some((2, 20)))).unwrap();
    let (code, out, _) = run(&[
        "compare",
        &cert.display().to_string(),
        "--constants",
        &bad.display().to_string(),
    ]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("5 match, 1 mismatch") && out.contains("lies outside"),
        "{out}"
    );
    // at double precision the certificate holds ~16 digits: the altered 20th digit is within it
    let (code, out, _) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &bad.display().to_string(),
    ]);
    assert_eq!(code, 0, "{out}");
    // but the 10th digit is caught there too
    let bad10 = tmp("bad10.csv");
    std::fs::write(&bad10, v2_csv(Some((2, 10)))).unwrap();
    let (code, out, _) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &bad10.display().to_string(),
    ]);
    assert_eq!(code, 1, "{out}");
    // --digits 8: the altered 10th digit no longer counts
    let (code, out, _) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &bad10.display().to_string(),
        "--digits",
        "8",
    ]);
    assert_eq!(code, 0, "{out}");
}

#[test]
fn bad_constant_files_are_bad_input() {
    let f = tmp("bad-header.csv");
    std::fs::write(&f, "comp,n,q,v\nV2,1,alpha,6\n").unwrap();
    let (code, _, err) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &f.display().to_string(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("line 1"), "{err}");
    std::fs::write(&f, "component,n,quantity,value\nV2,1,gamma,6\n").unwrap();
    let (code, _, err) = run(&[
        "compare",
        &root("certificates/uav_octahedron.json"),
        "--constants",
        &f.display().to_string(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("line 2") && err.contains("gamma"), "{err}");
}
