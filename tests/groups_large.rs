//! Character tables of large groups (order up to 2000, many classes, large exponent): shape,
//! Σ χ(1)² = |Γ|, the independent orthogonality check, and known values.

use hopfcert::groups::{parse_group_spec, CharacterTable, Perm};

fn table(spec: &str) -> CharacterTable {
    let g = parse_group_spec(spec).unwrap();
    CharacterTable::new(&g).unwrap_or_else(|e| panic!("{spec}: {e}"))
}

#[test]
fn abelian_tables_are_complete_and_orthogonal() {
    for spec in ["Z200", "Z2xZ50", "Z5xZ5xZ5xZ2", "Z2xZ2xZ2xZ2xZ2xZ2"] {
        let t = table(spec);
        let n = t.group_order;
        assert_eq!(t.len() as u64, n, "{spec}");
        assert!(t.characters.iter().all(|c| c.degree == 1), "{spec}");
        assert!(t.characters[0]
            .values
            .iter()
            .all(|v| v.as_integer() == Some(1)));
        // the general (mod-p, Galois-closure) orthogonality proof, independent of the abelian path
        t.verify().unwrap_or_else(|e| panic!("{spec}: {e}"));
    }
}

#[test]
fn cyclic_values_are_the_roots_of_unity() {
    // Z_n: χ ↦ χ(generator) is a bijection onto the n-th roots of unity
    let n = 200u64;
    let g = parse_group_spec("Z200").unwrap();
    let t = CharacterTable::new(&g).unwrap();
    let gen = Perm::parse_cycles(
        &format!(
            "({})",
            (1..=n).map(|k| k.to_string()).collect::<Vec<_>>().join(",")
        ),
        n as usize,
    )
    .unwrap();
    let j = t.classes.class_of[g.index_of(&gen).unwrap()];
    let mut seen: Vec<u64> = t
        .characters
        .iter()
        .map(|c| {
            let (k, m) = t.as_root_of_unity(&c.values[j]).unwrap();
            k * (n / m)
        })
        .collect();
    seen.sort();
    assert_eq!(seen, (0..n).collect::<Vec<_>>());
    // indicators: exactly the trivial and the sign character are real
    assert_eq!(t.characters.iter().filter(|c| c.indicator == 1).count(), 2);
}
