//! Root-count certificates: the checker accepts what the search proved and rejects tampering;
//! `certify roots` on the command line (exit codes, JSON, contour through a root).

mod common;
use common::{run, words};

use hopfcert::certificate::roots::{Label, RootCountClaim};
use hopfcert::certificate::{Certificate, Claim};
use hopfcert::charfn::RatInterval;
use hopfcert::model::{default_model, number::parse_exact};
use hopfcert::spectrum::roots::{count_in_rect, CountOptions, Rect};
use hopfcert::verify::roots::check_root_count;

fn claim(component: &str, alpha: &str, rect: &str) -> RootCountClaim {
    let m = default_model();
    let f = m.charfn(m.component(component).unwrap());
    let a = RatInterval::point(parse_exact(alpha).unwrap());
    count_in_rect(
        &f,
        &a,
        &Rect::parse(rect).unwrap(),
        &CountOptions::default(),
    )
    .unwrap()
    .to_claim(component)
}

fn opposite(l: char) -> char {
    Label::from_char(l).unwrap().opposite().as_char()
}

#[test]
fn verify_accepts_and_rejects_tampering() {
    let m = default_model();
    // V2 (a_j = 1/2) at α = 20, past its first critical value α ≈ 6.011: roots in the box;
    // a symmetric rectangle (half contour stored) and a general one.
    for rect in ["-1,3,-6,6", "-1,3,-6,7"] {
        let c = claim("V2", "20", rect);
        assert_eq!(c.conjugate_symmetric, rect == "-1,3,-6,6");
        check_root_count(&c, &m).unwrap();
        assert!(c.count >= 1);

        // the count
        for d in [-1i64, 1, 4] {
            let mut t = c.clone();
            t.count = (c.count as i64 + d) as u64;
            assert!(check_root_count(&t, &m).is_err(), "count {d:+} accepted");
        }
        // every label, flipped to the opposite half-plane
        for e in 0..c.edges.len() {
            for k in 0..c.edges[e].labels.len() {
                let mut t = c.clone();
                let mut ls: Vec<char> = t.edges[e].labels.chars().collect();
                ls[k] = opposite(ls[k]);
                t.edges[e].labels = ls.into_iter().collect();
                assert!(check_root_count(&t, &m).is_err(), "edge {e} label {k}");
            }
        }
        // an interior endpoint moved past its neighbour; a corner moved off the rectangle
        let e = c.edges.iter().position(|e| e.points.len() >= 3).unwrap();
        let mut t = c.clone();
        t.edges[e].points.swap(1, 2);
        assert!(check_root_count(&t, &m).is_err());
        let mut t = c.clone();
        t.edges[e].points[0] = "0.123".into();
        assert!(check_root_count(&t, &m).is_err());
        // the rectangle changed without its proof
        let mut t = c.clone();
        t.rect.re_min = "-2".into();
        assert!(check_root_count(&t, &m).is_err());
        // a different α: the stored pieces no longer prove the count
        let mut t = c.clone();
        t.alpha = ["0".into(), "0".into()];
        assert!(check_root_count(&t, &m).is_err());
        // an unknown component
        let mut t = c.clone();
        t.component = "V9".into();
        assert!(check_root_count(&t, &m).is_err());
        // a label letter that is no half-plane
        let mut t = c.clone();
        t.edges[0].labels.replace_range(0..1, "g");
        assert!(check_root_count(&t, &m).is_err());
    }
}

#[test]
fn claim_survives_json_round_trip() {
    let c = claim("V3", "7", "-2,2,-1,5");
    let m = default_model();
    let v = serde_json::to_value(Claim::RootCount(c.clone())).unwrap();
    assert_eq!(v["type"], "root_count");
    let back: Claim = serde_json::from_value(v).unwrap();
    match back {
        Claim::RootCount(b) => {
            assert_eq!(b, c);
            check_root_count(&b, &m).unwrap();
        }
        _ => panic!("wrong claim type"),
    }
}

#[test]
fn cli_certify_roots_json_is_a_certificate() {
    let (code, out, err) = run(&words(
        "certify roots --component V2 --alpha 20 --rect -1,3,-6,6 --json",
    ));
    assert_eq!(code, 0, "{err}");
    let cert: Certificate = serde_json::from_str(&out).unwrap();
    assert_eq!(cert.format, "hopfcert-certificate");
    let hopfcert::certificate::Summary::RootCount(summary) = &cert.summary else {
        panic!("not a root-count summary: {:?}", cert.summary)
    };
    assert!(summary.certified);
    let n = summary.count;
    assert_eq!(n, claim("V2", "20", "-1,3,-6,6").count);
    // verify from the certificate alone: re-parse the recorded model text
    let m = hopfcert::model::parse_str(&cert.model.source_toml, "certificate").unwrap();
    let [Claim::RootCount(c)] = &cert.claims[..] else {
        panic!("one root-count claim expected")
    };
    check_root_count(c, &m).unwrap();
}

#[test]
fn cli_contour_through_root_is_not_certified() {
    // V2 at α = 0: P = λ + 1/2, root −1/2 on the left side.
    let (code, out, err) = run(&words(
        "certify roots --component V2 --alpha 0 --rect -1/2,1,-1,1 --json",
    ));
    assert_eq!(code, 1, "{out}{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["certified"], false);
    assert!(v.get("count").is_none());
    assert!(v["reason"].as_str().unwrap().contains("contour"));
    assert_eq!(v["location"]["side"], "left");
}

#[test]
fn cli_bad_rect_is_bad_input() {
    for rect in [
        "1,2,3",
        "0,1,0,1,2",
        "1,0,0,1",
        "0,1,1,1",
        "a,1,0,1",
        "0,1,,1",
    ] {
        let (code, _out, err) = run(&[
            "certify",
            "roots",
            "--component",
            "V2",
            "--alpha",
            "0",
            "--rect",
            rect,
        ]);
        assert_eq!(code, 2, "--rect {rect}: {err}");
        assert!(err.contains("rect"), "--rect {rect}: message `{err}`");
    }
    let (code, _, err) = run(&words(
        "certify roots --component V7 --alpha 0 --rect 0,1,0,1",
    ));
    assert_eq!(code, 2);
    assert!(err.contains("V7"), "{err}");
    let (code, _, _) = run(&words(
        "certify roots --component V2 --alpha x --rect 0,1,0,1",
    ));
    assert_eq!(code, 2);
}

#[test]
fn cli_verify_accepts_certificate_and_rejects_tampered_one() {
    let (code, out, err) = run(&words(
        "certify roots --component V3 --alpha 9 --rect -2,2,-0.5,8 --json",
    ));
    assert_eq!(code, 0, "{err}");
    let dir = std::env::temp_dir().join(format!("hopfcert_roots_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.json");
    std::fs::write(&good, &out).unwrap();
    let (code, vout, verr) = run(&["verify", good.to_str().unwrap()]);
    assert_eq!(code, 0, "{vout}{verr}");
    // flip one label to the opposite half-plane; separately, move a corner point
    let mut v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let labels = v["claims"][0]["edges"][0]["labels"]
        .as_str()
        .unwrap()
        .to_string();
    let first = Label::from_char(labels.chars().next().unwrap()).unwrap();
    let flipped: String = std::iter::once(first.opposite().as_char())
        .chain(labels.chars().skip(1))
        .collect();
    v["claims"][0]["edges"][0]["labels"] = flipped.into();
    let bad = dir.join("bad_label.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let (code, vout, _) = run(&["verify", bad.to_str().unwrap()]);
    assert_eq!(code, 1, "{vout}");
    let mut v: serde_json::Value = serde_json::from_str(&out).unwrap();
    v["claims"][0]["edges"][0]["points"][0] = "-1.5".into();
    let bad = dir.join("bad_point.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let (code, vout, _) = run(&["verify", bad.to_str().unwrap()]);
    assert_eq!(code, 1, "{vout}");
    let _ = std::fs::remove_dir_all(&dir);
}
