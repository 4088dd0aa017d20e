//! Self-checks of the degree engine as properties over many groups: A(Γ) is a commutative ring
//! with unit (Γ) (random elements), A₁ᵗ is an A(Γ)-module, deg_V² = (Γ) and the marks of deg_V are
//! (−1)^{dim V^H}, and Ψ_k maps fold-1 degrees to the fold-k degrees computed from scratch over
//! the fold-1 and fold-k classes together (reference groups: tests/data/degree/, copied from
//! /work/shared/reference/groups/).
#![allow(clippy::needless_range_loop)]

mod degree_support;
use degree_support::*;
use hopfcert::degree::burnside::BurnsideElement;
use hopfcert::degree::engine::DegreeEngine;
use hopfcert::degree::twisted::{twisted_fixed_dim, TwistedElement, OFF};
use hopfcert::groups::{parse_group_spec, Lattice};
use proptest::prelude::*;
use std::sync::OnceLock;

const SPECS: &[&str] = &[
    "Z1", "Z2", "Z6", "Z2xZ2", "S3", "D4", "D5", "Q8", "A4", "Z3xZ3", "D6", "S3xZ2", "S4", "A4xZ2",
    "S4xZ2", "Q8xZ2", "Z4xZ4",
];

fn engines() -> &'static Vec<(String, DegreeEngine)> {
    static E: OnceLock<Vec<(String, DegreeEngine)>> = OnceLock::new();
    E.get_or_init(|| {
        SPECS
            .iter()
            .map(|s| {
                let g = parse_group_spec(s).unwrap();
                let lat = Lattice::new(&g);
                (
                    s.to_string(),
                    DegreeEngine::new(std::sync::Arc::new(g), lat).unwrap(),
                )
            })
            .collect()
    })
}

fn elem_of(rank: usize, v: &[i64]) -> BurnsideElement {
    BurnsideElement {
        coeffs: (0..rank).map(|i| v[i % v.len()]).collect(),
    }
}
fn telem_of(rank: usize, v: &[i64]) -> TwistedElement {
    TwistedElement {
        fold: 1,
        coeffs: (0..rank).map(|i| v[(i * 7 + 3) % v.len()]).collect(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn burnside_ring_axioms(gi in 0usize..SPECS.len(),
                            a in prop::collection::vec(-3i64..4, 1..12),
                            b in prop::collection::vec(-3i64..4, 1..12),
                            c in prop::collection::vec(-3i64..4, 1..12)) {
        let (name, e) = &engines()[gi];
        let r = &e.ring;
        let (a, b, c) = (elem_of(r.rank(), &a), elem_of(r.rank(), &b), elem_of(r.rank(), &c));
        let ab = r.mul(&a, &b).unwrap();
        prop_assert_eq!(&ab, &r.mul(&b, &a).unwrap(), "{} commutativity", name);
        prop_assert_eq!(r.mul(&ab, &c).unwrap(), r.mul(&a, &r.mul(&b, &c).unwrap()).unwrap(), "{} associativity", name);
        prop_assert_eq!(r.mul(&a, &r.unit()).unwrap(), a.clone(), "{} unit", name);
        let lhs = r.mul(&a, &r.add(&b, &c).unwrap()).unwrap();
        let rhs = r.add(&ab, &r.mul(&a, &c).unwrap()).unwrap();
        prop_assert_eq!(lhs, rhs, "{} distributivity", name);
    }

    #[test]
    fn module_axioms(gi in 0usize..SPECS.len(),
                     a in prop::collection::vec(-3i64..4, 1..12),
                     b in prop::collection::vec(-3i64..4, 1..12),
                     x in prop::collection::vec(-3i64..4, 1..12),
                     y in prop::collection::vec(-3i64..4, 1..12)) {
        let (name, e) = &engines()[gi];
        let (r, m) = (&e.ring, &e.module);
        let (a, b) = (elem_of(r.rank(), &a), elem_of(r.rank(), &b));
        let (x, y) = (telem_of(m.rank(), &x), telem_of(m.rank(), &y));
        prop_assert_eq!(m.act(r, &r.unit(), &x).unwrap(), x.clone(), "{} unit acts trivially", name);
        let ab_x = m.act(r, &r.mul(&a, &b).unwrap(), &x).unwrap();
        let a_bx = m.act(r, &a, &m.act(r, &b, &x).unwrap()).unwrap();
        prop_assert_eq!(ab_x, a_bx, "{} (ab)x = a(bx)", name);
        let l = m.act(r, &r.add(&a, &b).unwrap(), &x).unwrap();
        let rr = m.add(&m.act(r, &a, &x).unwrap(), &m.act(r, &b, &x).unwrap()).unwrap();
        prop_assert_eq!(l, rr, "{} (a+b)x", name);
        let l = m.act(r, &a, &m.add(&x, &y).unwrap()).unwrap();
        let rr = m.add(&m.act(r, &a, &x).unwrap(), &m.act(r, &a, &y).unwrap()).unwrap();
        prop_assert_eq!(l, rr, "{} a(x+y)", name);
    }
}

#[test]
fn marks_roundtrip_and_non_marks_rejected() {
    for (name, e) in engines() {
        let r = &e.ring;
        for h in 0..r.rank() {
            let b = r.basis(h);
            assert_eq!(r.from_marks(&r.marks(&b).unwrap()).unwrap(), b, "{name}");
        }
        if r.rank() > 1 {
            // the all-ones mark vector except a 2 at the trivial subgroup is not a mark vector
            // unless |Γ| divides 1 (only for Γ = 1): an exact error, never a rounded answer
            let mut m = vec![1i64; r.rank()];
            m[0] = 2;
            assert!(r.from_marks(&m).is_err(), "{name}");
        }
    }
}

/// Basic degrees over the reference groups: deg_V² = (Γ), marks = (−1)^{dim V^H}.
#[test]
fn basic_degree_properties() {
    for name in FILES {
        let r = build(name);
        let ring = &r.engine.ring;
        for (i, chi) in r.chars.iter().enumerate() {
            let d = r.engine.basic_degree(chi, r.indicators[i]).unwrap();
            assert_eq!(ring.mul(&d, &d).unwrap(), ring.unit(), "{name} irrep {i}");
            if r.indicators[i] == 1 {
                let dims = r.engine.fixed_dims(chi).unwrap();
                let marks = ring.marks(&d).unwrap();
                for h in 0..ring.rank() {
                    assert_eq!(
                        marks[h],
                        if dims[h] % 2 == 0 { 1 } else { -1 },
                        "{name} irrep {i}"
                    );
                }
            } else {
                assert_eq!(d, ring.unit());
            }
        }
    }
}

/// The twisted degree at fold k recomputed over the fold-1 and fold-k classes together
/// (containment K^{θ,1} ≤ L^{ψ,k} iff ψ|_K = θ^k up to conjugacy; fixed dimensions from the action
/// (γ, z) ↦ z^k ρ(γ)) vanishes on fold-1 classes and equals Ψ_k(deg_{V_{1,χ}}) on fold-k classes.
#[test]
fn folding_maps_fold_one_degrees_to_fold_k_degrees() {
    for name in FILES {
        let r = build(name);
        let e = &r.engine;
        let tl = e.module.lattice();
        let n = tl.len();
        let ex = tl.exponent;
        for k in [2u32, 3] {
            // index of the class of (K, kθ) for each fold-1 class (K, θ)
            let kth: Vec<usize> = (0..n)
                .map(|s| {
                    let c = &tl.classes[s];
                    let th: Vec<u32> = c
                        .theta
                        .iter()
                        .map(|&v| if v == OFF { OFF } else { (v * k) % ex })
                        .collect();
                    let k = &e.lattice.classes[c.subgroup_class].elements;
                    tl.class_of(&e.group, &e.lattice, k, &th).unwrap()
                })
                .collect();
            // union lattice: 0..n fold 1, n..2n fold k
            let nn = |a: usize, b: usize| -> u64 {
                match (a < n, b < n) {
                    (true, true) => tl.nlh[a][b],
                    (false, false) => tl.nlh[a - n][b - n],
                    (true, false) => tl.nlh[kth[a]][b - n],
                    (false, true) => 0,
                }
            };
            let w = |a: usize| tl.classes[a % n].weyl_over_s1 as i64;
            for chi in &r.chars {
                let dims: Vec<i64> = (0..2 * n)
                    .map(|a| {
                        let fold = if a < n { 1 } else { k };
                        twisted_fixed_dim(tl, &e.lattice, a % n, fold, chi, k).unwrap() as i64
                    })
                    .collect();
                let mut c = vec![0i64; 2 * n];
                for a in (0..2 * n).rev() {
                    let mut s = dims[a];
                    for b in a + 1..2 * n {
                        s -= c[b] * nn(a, b) as i64 * w(b);
                    }
                    assert_eq!(s % w(a), 0, "{name}: non-integral");
                    c[a] = s / w(a);
                }
                let d1 = e.twisted_degree(chi, 1).unwrap();
                let psi = e.module.psi(k, &d1).unwrap();
                assert!(
                    c[..n].iter().all(|&x| x == 0),
                    "{name} fold {k}: fold-1 part not zero"
                );
                assert_eq!(psi.fold, k);
                assert_eq!(c[n..].to_vec(), psi.coeffs, "{name} fold {k}");
                assert_eq!(e.twisted_degree(chi, k).unwrap(), psi, "{name} fold {k}");
            }
        }
    }
}

/// Over catalogue groups with the groups stage's own character tables: deg_V² = (Γ) and marks
/// (−1)^{dim V^H} for real type, the unit otherwise; every twisted degree (folds 1, 2) is integral,
/// its twisted marks are the fixed dimensions, and Ψ_2 maps fold 1 to fold 2; deg_W acts on
/// twisted degrees as an involution.
#[test]
fn degree_properties_over_catalogue_groups() {
    use hopfcert::degree::report::GroupDegrees;
    for spec in [
        "Z2", "Z6", "S3", "D4", "D5", "Q8", "A4", "D6", "S3xZ2", "S4", "A4xZ2", "Q8xZ2", "Z3xS3",
        "A5",
    ] {
        let g = GroupDegrees::from_spec(spec).unwrap();
        let ring = &g.engine.ring;
        let m = &g.engine.module;
        let n = g.characters.characters.len();
        for k in 0..n {
            let d = g.basic(k).unwrap();
            assert_eq!(ring.mul(&d, &d).unwrap(), ring.unit(), "{spec} χ{k}");
            let chi = g.engine.character(&g.characters, k).unwrap();
            if g.characters.characters[k].indicator == 1 {
                let dims = g.engine.fixed_dims(&chi).unwrap();
                let marks = ring.marks(&d).unwrap();
                for h in 0..ring.rank() {
                    assert_eq!(
                        marks[h],
                        if dims[h] % 2 == 0 { 1 } else { -1 },
                        "{spec} χ{k}"
                    );
                }
            } else {
                assert_eq!(d, ring.unit(), "{spec} χ{k}");
            }
            let t1 = g.twisted(k, 1).unwrap();
            let dims = g.engine.twisted_fixed_dims(&chi, 1).unwrap();
            let marks = m.marks(&t1).unwrap();
            assert!(
                marks.iter().zip(&dims).all(|(a, &b)| *a == b as i64),
                "{spec} χ{k}"
            );
            assert_eq!(
                m.psi(2, &t1).unwrap(),
                g.twisted(k, 2).unwrap(),
                "{spec} χ{k}"
            );
            for w in 0..n {
                let dw = g.basic(w).unwrap();
                let once = m.act(ring, &dw, &t1).unwrap();
                assert_eq!(
                    m.act(ring, &dw, &once).unwrap(),
                    t1,
                    "{spec} deg_{w} involution"
                );
            }
        }
    }
}

/// S5 × Z2 (issue benchmark group): all basic and fold-1 twisted basic degrees exist (every
/// division exact), and the product of all basic degrees has marks ±1.
#[test]
fn s5_x_z2_degrees() {
    use hopfcert::degree::report::GroupDegrees;
    let g = GroupDegrees::from_spec("S5xZ2").unwrap();
    let ring = &g.engine.ring;
    let mut p = ring.unit();
    for k in 0..g.characters.characters.len() {
        p = ring.mul(&p, &g.basic(k).unwrap()).unwrap();
        assert!(!g.twisted(k, 1).unwrap().terms().is_empty());
    }
    assert!(ring.marks(&p).unwrap().iter().all(|m| m.abs() == 1));
}

/// The product by marks equals the product from its definition (double cosets) for every pair of
/// basis elements, over several groups.
#[test]
fn marks_product_equals_double_coset_product() {
    for (name, e) in engines() {
        if e.group.order() > 48 {
            continue;
        }
        let r = &e.ring;
        for h in 0..r.rank() {
            for k in h..r.rank() {
                let by_marks = r.mul(&r.basis(h), &r.basis(k)).unwrap();
                let by_def: Vec<i64> = e
                    .lattice
                    .orbit_decomposition(&e.group, h, k)
                    .unwrap()
                    .into_iter()
                    .map(|c| c as i64)
                    .collect();
                assert_eq!(by_marks.coeffs, by_def, "{name}: ({h})·({k})");
            }
        }
    }
}
