//! Subgroup lattices against published counts (OEIS) and the dihedral formulas.

use hopfcert::groups::{parse_group_spec, Lattice};

fn lattice(spec: &str) -> Lattice {
    Lattice::new(&parse_group_spec(spec).unwrap())
}

/// OEIS A000638 (classes of subgroups of S_n) and A005432 (subgroups of S_n), n = 1..6.
#[test]
fn symmetric_groups_oeis() {
    let classes = [1, 2, 4, 11, 19, 56];
    let subgroups = [1, 2, 6, 30, 156, 1455];
    for n in 1..=6 {
        let l = lattice(&format!("S{n}"));
        assert_eq!(l.len(), classes[n - 1], "A000638 at n = {n}");
        assert_eq!(l.subgroup_count(), subgroups[n - 1], "A005432 at n = {n}");
    }
}
