//! Names: unique within a group, and the dissertation's notation for the UAV group S4 × Z2
//! (octahedral rotations with the antipodal Z2; generators from
//! /work/shared/reference/groups/S4_octahedron_x_Z2.json, copied to tests/data/degree/).

mod degree_support;
use degree_support::*;
use hopfcert::degree::names::{detect_antipodal, Names};
use std::collections::HashSet;

fn names_of(r: &Ref) -> Names {
    let g = &r.engine.group;
    let gens = gens_of(g, &r.json["generators"]);
    let anti = detect_antipodal(g, &gens);
    Names::new(&r.engine, anti.as_ref().map(|(c, g0)| (*c, g0)))
}

#[test]
fn names_are_unique_in_every_reference_group() {
    for name in FILES {
        let r = build(name);
        let n = names_of(&r);
        let set: HashSet<&String> = n.classes.iter().collect();
        assert_eq!(set.len(), n.classes.len(), "{name}: {:?}", n.classes);
        for fold in [1, 2] {
            let tw: Vec<String> = (0..r.engine.module.rank())
                .map(|t| n.twisted(t, fold))
                .collect();
            let set: HashSet<&String> = tw.iter().collect();
            assert_eq!(set.len(), tw.len(), "{name}: {tw:?}");
        }
    }
}

#[test]
fn uav_v2_fold_one_in_dissertation_notation() {
    let r = build("S4_octahedron_x_Z2");
    let n = names_of(&r);
    // χ5 of the reference file: the 2-dimensional irreducible of the UAV state space (V2)
    let deg = r.engine.twisted_degree(&r.chars[4], 1).unwrap();
    let mut terms: Vec<(i64, String)> = deg
        .terms()
        .into_iter()
        .map(|(t, c)| (c, n.twisted(t, 1)))
        .collect();
    terms.sort();
    let mut expect = vec![
        (1, "Z6^{Z1} ×^{V4} A4^p".to_string()),
        (1, "Z2^{Z1} ×^{D4^d̂} D4^p".to_string()),
        (1, "Z2^{Z1} ×^{D4} D4^p".to_string()),
        (-1, "Z2^{Z1} ×^{V4} V4^p".to_string()),
    ];
    expect.sort();
    assert_eq!(terms, expect);
}

/// V0 and V3 as the errata say (seed-errata items 4 and 5): V0 has coefficient +1 (the text
/// prints −1); V3 has ^{D2^d}D2^p (printed D4^z) and ^{Z2^-}Z2^p (printed D2^p).
#[test]
fn uav_v0_and_v3_fold_one_as_corrected_in_the_errata() {
    let r = build("S4_octahedron_x_Z2");
    let n = names_of(&r);
    let terms = |irr: usize| {
        let deg = r.engine.twisted_degree(&r.chars[irr], 1).unwrap();
        let mut v: Vec<(i64, String)> = deg
            .terms()
            .into_iter()
            .map(|(t, c)| (c, n.twisted(t, 1)))
            .collect();
        v.sort();
        v
    };
    // χ3, χ7 of the reference file: the 1- and 3-dimensional components V0, V3 of R^6
    assert_eq!(terms(2), vec![(1, "Z2^{Z1} ×^{S4} S4^p".to_string())]);
    let mut v3 = vec![
        (1, "Z2^{Z1} ×^{D4^z} D4^p"),
        (1, "Z2^{Z1} ×^{D3^z} D3^p"),
        (1, "Z2^{Z1} ×^{D2^d} D2^p"),
        (1, "Z4^{Z1} ×^{Z2^-} Z4^p"),
        (1, "Z6^{Z1} ×^{Z1} Z3^p"),
        (-1, "Z2^{Z1} ×^{Z2^-} Z2^p"),
        (-1, "Z2^{Z1} ×^{D1^z} D1^p"),
    ]
    .into_iter()
    .map(|(c, s)| (c, s.to_string()))
    .collect::<Vec<_>>();
    v3.sort();
    assert_eq!(terms(6), v3);
}

/// Unique names over catalogue groups too (subgroup classes, and twisted classes at folds 1, 3).
#[test]
fn names_are_unique_in_catalogue_groups() {
    use hopfcert::degree::report::GroupDegrees;
    for spec in [
        "Z4",
        "Z6",
        "D4",
        "D6",
        "Q8",
        "A4",
        "S4",
        "Z3xZ3",
        "S4xZ2",
        "A5",
        "S5xZ2",
        "Z2xZ2xZ2xZ2",
    ] {
        let g = GroupDegrees::from_spec(spec).unwrap();
        let set: HashSet<&String> = g.names.classes.iter().collect();
        assert_eq!(
            set.len(),
            g.names.classes.len(),
            "{spec}: {:?}",
            g.names.classes
        );
        for fold in [1, 3] {
            let tw: Vec<String> = (0..g.engine.module.rank())
                .map(|t| g.names.twisted(t, fold))
                .collect();
            let set: HashSet<&String> = tw.iter().collect();
            assert_eq!(set.len(), tw.len(), "{spec}");
        }
    }
}
