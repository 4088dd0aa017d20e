//! The Clifford construction for groups with an abelian normal subgroup of index 2
//! (`hopfcert::groups::index2`) against the general Dixon method (`CharacterTable::new_general`),
//! which shares no code with it beyond the classes and the ordering: the tables must be
//! identical (values, order of characters, indicators, conjugates).

use hopfcert::groups::classes::ConjugacyClasses;
use hopfcert::groups::index2::abelian_index2_subgroup;
use hopfcert::groups::{parse_group_spec, CharacterTable};

fn same(spec: &str) {
    let g = parse_group_spec(spec).unwrap();
    let cc = ConjugacyClasses::new(&g);
    assert!(
        abelian_index2_subgroup(&g, &cc).is_some(),
        "{spec}: no abelian index-2 subgroup found"
    );
    let fast = CharacterTable::new(&g).unwrap();
    let slow = CharacterTable::new_general(&g).unwrap();
    slow.verify().unwrap();
    fast.verify().unwrap();
    assert_eq!(fast.characters.len(), slow.characters.len(), "{spec}");
    for (k, (a, b)) in fast.characters.iter().zip(&slow.characters).enumerate() {
        assert_eq!(a.degree, b.degree, "{spec} χ{k}");
        assert_eq!(a.values, b.values, "{spec} χ{k}");
        assert_eq!(a.indicator, b.indicator, "{spec} χ{k}");
        assert_eq!(a.conjugate, b.conjugate, "{spec} χ{k}");
    }
}

#[test]
fn dihedral_groups_match_the_general_method() {
    for n in 3..=60 {
        same(&format!("D{n}"));
    }
}

#[test]
fn quaternion_and_products_match() {
    for spec in [
        "Q8", "Q8xZ2", "Q8xZ3", "D6xZ2", "D4xZ2", "D5xZ2", "D12xZ2", "D4xZ2xZ2",
    ] {
        same(spec);
    }
}

#[test]
fn groups_without_such_a_subgroup_are_left_to_the_general_method() {
    for spec in ["S4", "A4", "A4xZ2", "A5", "S4xZ2", "D4xD4"] {
        let g = parse_group_spec(spec).unwrap();
        let cc = ConjugacyClasses::new(&g);
        assert!(abelian_index2_subgroup(&g, &cc).is_none(), "{spec}");
    }
}

#[test]
fn large_dihedral_tables_are_complete() {
    // D_n (order 2n): n odd has (n+3)/2 classes, n even (n+6)/2; the table is verified exactly.
    for (spec, classes) in [("D1000", 503), ("D999", 501), ("D500xZ2", 506)] {
        let g = parse_group_spec(spec).unwrap();
        let t = CharacterTable::new(&g).unwrap();
        assert_eq!(t.characters.len(), classes, "{spec}");
        assert_eq!(t.classes.len(), classes, "{spec}");
        let s: u64 = t.characters.iter().map(|c| c.degree * c.degree).sum();
        assert_eq!(s, g.order() as u64, "{spec}");
    }
}
