//! Exact identities, as properties over random catalogue groups and random subgroups.

use hopfcert::groups::{parse_group_spec, Bits, CharacterTable, Lattice, PermGroup};
use proptest::prelude::*;
use std::sync::OnceLock;

const SPECS: [&str; 16] = [
    "Z1",
    "Z6",
    "Z2xZ4",
    "D5",
    "D6",
    "S3",
    "S4",
    "A4",
    "A5",
    "Q8",
    "S3xZ3",
    "D4xZ2",
    "Q8xZ3",
    "A4xZ2",
    "Z3xZ3xZ2",
    "gens:(1,2,3,4,5);(1,2)(3,5)",
];

struct Data {
    g: PermGroup,
    lat: Lattice,
    t: CharacterTable,
}

fn data() -> &'static Vec<Data> {
    static D: OnceLock<Vec<Data>> = OnceLock::new();
    D.get_or_init(|| {
        SPECS
            .iter()
            .map(|s| {
                let g = parse_group_spec(s).unwrap();
                let lat = Lattice::new(&g);
                let t = CharacterTable::new(&g).unwrap();
                Data { g, lat, t }
            })
            .collect()
    })
}

fn random_subgroup(g: &PermGroup, picks: &[usize]) -> (Vec<usize>, Bits) {
    let gens: Vec<usize> = picks.iter().map(|&k| k % g.order()).collect();
    let h = g.closure(&gens);
    (gens, h)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Row and column orthogonality by direct exact arithmetic (a code path independent of the
    /// modular verification), and Σ χ(1)² = |Γ|.
    #[test]
    fn orthogonality(gi in 0..SPECS.len()) {
        let d = &data()[gi];
        prop_assert!(d.t.verify_exact().is_ok());
        prop_assert!(d.t.verify().is_ok());
        let s: u64 = d.t.characters.iter().map(|c| c.degree * c.degree).sum();
        prop_assert_eq!(s, d.g.order() as u64);
        prop_assert_eq!(d.t.len(), d.t.classes.len());
    }

    /// Burnside's lemma on Γ/H: Σ_{g∈Γ} |(Γ/H)^g| = |Γ| (one orbit), with |(Γ/H)^g| the mark of
    /// the cyclic subgroup ⟨g⟩; and the mark of a random subgroup L equals the number of cosets
    /// xH with L ≤ xHx⁻¹, counted directly.
    #[test]
    fn marks_burnside(gi in 0..SPECS.len(), picks in prop::collection::vec(0usize..10_000, 0..3), hk in 0usize..1000) {
        let d = &data()[gi];
        let (g, lat) = (&d.g, &d.lat);
        let h = hk % lat.len();
        let mut total = 0u64;
        for x in 0..g.order() {
            let c = lat.class_of(&g.closure(&[x])).unwrap();
            total += lat.mark(c, h);
        }
        prop_assert_eq!(total, g.order() as u64);
        let (_, l) = random_subgroup(g, &picks);
        let lc = lat.class_of(&l).unwrap();
        let hb = &lat.classes[h].elements;
        // cosets xH: count x with x⁻¹ L x ⊆ H, divide by |H|
        let cnt = (0..g.order())
            .filter(|&x| l.iter().all(|y| hb.contains(g.conj(y, x))))
            .count();
        prop_assert_eq!(cnt % lat.classes[h].order, 0);
        prop_assert_eq!((cnt / lat.classes[h].order) as u64, lat.mark(lc, h));
    }

    /// dim V_χ^H from characters equals the dimension computed from explicit matrices: in the
    /// permutation representation π on the points, the χ-isotypic part of Fix(H) is the image
    /// of the commuting projectors P_χ P_H, whose trace is
    /// (χ(1)/|Γ||H|) Σ_{g∈Γ} Σ_{h∈H} conj χ(g) tr ρ(g h); it must equal ⟨π, χ⟩ · dim V_χ^H.
    #[test]
    fn fixed_dims_by_matrices(gi in 0..SPECS.len(), picks in prop::collection::vec(0usize..10_000, 0..3)) {
        let d = &data()[gi];
        let (g, t) = (&d.g, &d.t);
        let fld = &t.field;
        let (_, h) = random_subgroup(g, &picks);
        let hs: Vec<usize> = h.iter().collect();
        let pi: Vec<i64> = (0..t.classes.len())
            .map(|j| g.element(t.classes.reps[j]).fixed_points() as i64)
            .collect();
        let mult = t.decompose_integer_class_function(&pi).unwrap();
        for (a, c) in t.characters.iter().enumerate() {
            let mut acc = fld.int(0);
            for x in 0..g.order() {
                let cx = fld.conj(&c.values[t.classes.class_of[x]]);
                let tr: i64 = hs.iter().map(|&y| g.element(g.mul(x, y)).fixed_points() as i64).sum();
                acc = fld.add(&acc, &fld.scale(&cx, tr));
            }
            let lhs = fld.scale(&acc, c.degree as i64);
            let dim = t.fixed_dim(&h, a).unwrap() as i64;
            let rhs = fld.int(g.order() as i64 * hs.len() as i64 * mult[a] * dim);
            prop_assert_eq!(lhs, rhs);
        }
        // and the real irreducibles: dim_R W^H = dim_C V^H (real), 2·dim (complex, quaternionic)
        for w in t.real_irreps() {
            let dr = t.fixed_dim_real(&h, w.irrep).unwrap();
            let dc = t.fixed_dim(&h, w.irrep).unwrap();
            let f = if w.kind == hopfcert::groups::CharType::Real { 1 } else { 2 };
            prop_assert_eq!(dr, f * dc);
        }
    }

    /// n(L, H) counts conjugates of H containing L; summing over the class of L's conjugates
    /// gives the same incidence count both ways: |(L)| n(L,H) = |(H)| #{L' ∈ (L) : L' ≤ H}.
    #[test]
    fn incidence_double_count(gi in 0..SPECS.len(), a in 0usize..1000, b in 0usize..1000) {
        let lat = &data()[gi].lat;
        let (l, h) = (a % lat.len(), b % lat.len());
        let below = lat.classes[l]
            .conjugates
            .iter()
            .filter(|x| x.is_subset(&lat.classes[h].elements))
            .count() as u64;
        prop_assert_eq!(
            lat.classes[l].class_size as u64 * lat.n(l, h),
            lat.classes[h].class_size as u64 * below
        );
    }
}
