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

fn tau(n: usize) -> usize {
    (1..=n).filter(|d| n % d == 0).count()
}
fn sigma(n: usize) -> usize {
    (1..=n).filter(|d| n % d == 0).sum()
}

/// The dihedral group of order 2n has τ(n) + σ(n) subgroups, and 2τ(n) classes for odd n.
#[test]
fn dihedral_groups() {
    for n in 1..=24 {
        let l = lattice(&format!("D{n}"));
        assert_eq!(l.subgroup_count(), tau(n) + sigma(n), "D{n}: subgroups");
        if n % 2 == 1 {
            assert_eq!(l.len(), 2 * tau(n), "D{n}: classes");
        }
    }
}

/// A5 has 9 conjugacy classes of subgroups (59 subgroups); A4 has 5 (10 subgroups).
#[test]
fn alternating_groups() {
    let l = lattice("A5");
    assert_eq!(l.len(), 9);
    assert_eq!(l.subgroup_count(), 59);
    let l = lattice("A4");
    assert_eq!((l.len(), l.subgroup_count()), (5, 10));
    // Q8: 6 subgroups, all normal; (Z2)^4: 67 subgroups (Gaussian binomials at q = 2)
    let l = lattice("Q8");
    assert_eq!((l.len(), l.subgroup_count()), (6, 6));
    let l = lattice("Z2xZ2xZ2xZ2");
    assert_eq!((l.len(), l.subgroup_count()), (67, 67));
}

/// The lattice's structural invariants: Γ is last, 1 is first, marks are triangular with
/// m(H, H) = |W(H)|, and |Γ| = |N(H)| · class size.
#[test]
fn lattice_invariants() {
    for spec in ["S4xZ2", "D6xZ2xZ2", "A4xZ3", "S5"] {
        let g = parse_group_spec(spec).unwrap();
        let l = Lattice::new(&g);
        let r = l.len();
        assert_eq!(l.classes[0].order, 1);
        assert_eq!(l.classes[r - 1].order, g.order());
        for h in 0..r {
            let c = &l.classes[h];
            assert_eq!(c.normalizer_order * c.class_size, g.order());
            assert_eq!(l.mark(h, h), c.weyl_order as u64);
            assert_eq!(l.mark(0, h), (g.order() / c.order) as u64);
            for k in 0..r {
                if l.classes[k].order > c.order || (l.classes[k].order == c.order && k != h) {
                    assert_eq!(l.n(k, h), 0);
                }
            }
        }
    }
}

/// n = 7 as well (OEIS A000638: 96, A005432: 11300): the largest symmetric group handled.
#[test]
fn symmetric_group_7() {
    let l = lattice("S7");
    assert_eq!((l.len(), l.subgroup_count()), (96, 11300));
}
