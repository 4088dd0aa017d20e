//! Bad input: clear errors that name the culprit; exit code 2 from the commands.

use hopfcert::groups::{decompose_network, parse_group_spec, Perm};
use std::process::Command;

fn err(spec: &str) -> String {
    parse_group_spec(spec).unwrap_err().to_string()
}

#[test]
fn bad_specs_name_the_culprit() {
    let e = err("gens:(1,2,3);(1,2,2)");
    assert!(
        e.contains("generator 2") && e.contains("point 2 occurs twice"),
        "{e}"
    );
    let e = err("gens:(1,0)");
    assert!(e.contains("point 0"), "{e}");
    let e = err("gens:(1,2");
    assert!(e.contains("unclosed"), "{e}");
    let e = err("gens:(1,a)");
    assert!(e.contains("unexpected character `a`"), "{e}");
    let e = err("gens:(1,,2)");
    assert!(e.contains("missing point"), "{e}");
    let e = err("T4");
    assert!(e.contains("unknown group `T4`"), "{e}");
    let e = err("S4xx");
    assert!(e.contains("empty factor"), "{e}");
    let e = err("S");
    assert!(e.contains("`S`"), "{e}");
    let e = err("gens:(1,99999999)");
    assert!(e.contains("out of range"), "{e}");
    let e = err("Z0");
    assert!(e.contains("at least 1"), "{e}");
    let e = err("S8");
    assert!(e.contains("order 40320, more than 5040"), "{e}");
    let e = Perm::parse_cycles("(1,7)", 6).unwrap_err().to_string();
    assert!(e.contains("point 7 is out of range 1..6"), "{e}");
    let e = Perm::from_images(vec![0, 0, 1]).unwrap_err().to_string();
    assert!(e.contains("point 1 is the image of two points"), "{e}");
}

#[test]
fn bad_networks_name_the_culprit() {
    let one = rug::Rational::from(1);
    let zero = rug::Rational::from(0);
    // generator that is not a permutation
    let e = decompose_network(3, &[vec![0, 0, 1]], &vec![vec![zero.clone(); 3]; 3])
        .unwrap_err()
        .to_string();
    assert!(e.contains("symmetry generator 1"), "{e}");
    // image out of range
    let e = decompose_network(3, &[vec![0, 1, 3]], &vec![vec![zero.clone(); 3]; 3])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("symmetry generator 1") && e.contains("out of range"),
        "{e}"
    );
    // wrong length
    let e = decompose_network(3, &[vec![1, 0]], &vec![vec![zero.clone(); 3]; 3])
        .unwrap_err()
        .to_string();
    assert!(e.contains("2 images, expected 3"), "{e}");
    // coupling that breaks the symmetry: names generator and entries
    let mut c = vec![vec![zero.clone(); 3]; 3];
    c[0][1] = one.clone();
    let e = decompose_network(3, &[vec![1, 2, 0]], &c)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("generator 1 (1,2,3)") && e.contains("C[1,2] = 1"),
        "{e}"
    );
    // a ragged coupling matrix
    let e = decompose_network(
        2,
        &[],
        &[vec![zero.clone(), zero.clone()], vec![zero.clone()]],
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("row 2 has 1 entries"), "{e}");
}

fn hopfcert(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hopfcert"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn commands_exit_2_on_bad_specs() {
    for cmd in ["subgroups", "characters"] {
        let (code, _, err) = hopfcert(&["group", cmd, "--group", "gens:(1,2,1)"]);
        assert_eq!(code, 2);
        assert!(err.contains("point 1 occurs twice"), "{err}");
        let (code, _, err) = hopfcert(&["group", cmd, "--group", "K3"]);
        assert_eq!(code, 2);
        assert!(err.contains("unknown group `K3`"), "{err}");
    }
}

#[test]
fn commands_print_contract_json() {
    let (code, out, _) = hopfcert(&["group", "subgroups", "--group", "S3", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["order"], 6);
    let cl = v["classes"].as_array().unwrap();
    assert_eq!(cl.len(), 4);
    for c in cl {
        for k in ["order", "generators", "normalizer_order", "weyl_order"] {
            assert!(c.get(k).is_some(), "missing {k}");
        }
    }
    assert_eq!(v["table_of_marks"][0][0], 6);
    let (code, out, _) = hopfcert(&["group", "characters", "--group", "A4", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["classes"][1]["size"], 3);
    let ch = v["characters"].as_array().unwrap();
    assert_eq!(ch.len(), 4);
    assert_eq!(ch[1]["values"][2], "E(3)^2");
    assert_eq!(ch[1]["indicator"], 0);
    assert_eq!(ch[3]["degree"], 3);
    let (code, out, _) = hopfcert(&["group", "characters", "--group", "S4"]);
    assert_eq!(code, 0);
    assert!(out.contains("X.4"), "{out}");
}

#[test]
fn oversized_inputs_are_refused() {
    // 5040² values exceed the stored-table limit (Z1000 and every group of order ≤ 2000 fit)
    let (code, _, err) = hopfcert(&["group", "characters", "--group", "Z5040"]);
    assert_eq!(code, 2);
    assert!(err.contains("character table is too large"), "{err}");
    let g = parse_group_spec("Z2xZ2xZ2xZ2xZ2xZ2").unwrap();
    let e = hopfcert::groups::Lattice::with_limit(&g, 100)
        .unwrap_err()
        .to_string();
    assert!(e.contains("more than 100 subgroups"), "{e}");
}

#[test]
fn centralizers_and_classes() {
    for spec in ["S5", "D6xZ2", "Q8xZ3"] {
        let g = parse_group_spec(spec).unwrap();
        let cc = hopfcert::groups::ConjugacyClasses::new(&g);
        let total: usize = (0..cc.len()).map(|k| cc.size(k)).sum();
        assert_eq!(total, g.order());
        for k in 0..cc.len() {
            let c = g.centralizer(cc.reps[k]).count();
            assert_eq!(c * cc.size(k), g.order(), "{spec}: |C(x)| |x^G| = |G|");
            assert_eq!(g.element_order(cc.reps[k]), g.element(cc.reps[k]).order());
        }
    }
}

#[test]
fn oversized_network_symmetry_is_named() {
    let zero = rug::Rational::from(0);
    let c = vec![vec![zero; 8]; 8];
    let gens = vec![vec![1, 2, 3, 4, 5, 6, 7, 0], vec![1, 0, 2, 3, 4, 5, 6, 7]];
    let e = decompose_network(8, &gens, &c).unwrap_err().to_string();
    assert!(
        e.contains("symmetry group of the network") && e.contains("order 40320"),
        "{e}"
    );
}
