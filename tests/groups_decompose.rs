//! The isotypic decomposition of the dissertation's networks.
//!
//! Sources: `/work/shared/reference/constants/uav_octahedron_distributed.json` (μ_j = 4d, −2d, 0
//! with d = 1/4 on V0, V2, V3) and `markets_chartists_pseudoneutral.json` (cube, C[i][k] =
//! c_{hamming(i−1,k−1)}, c = (0.15, 0.05, 0.01), a = 0.5: μ_j = 0.61, −0.31, −0.19, 0.09 on the
//! characters χ0, χ1, χ4, χ3 of its S4 table, a_j = a + μ_j = 1.11, 0.19, 0.31, 0.59); the cube
//! generators from `groups/S4_cube_x_Z2.json`. The reference labels the χ4 component "V3" and
//! the χ3 one "V4" (the dissertation's labels, swapped: seed errata 6); by the contract (§2.2)
//! components are named by our character order, in which χ3 = (3,−1,−1,0,1) on
//! (1),(12)(34),(12),(123),(1234) — the rotation representation — comes first: V3 has μ = 0.09.

use hopfcert::groups::{decompose_network, parse_group_spec, CharacterTable, Perm};
use rug::Rational;

fn q(s: &str) -> Rational {
    let (num, den) = match s.split_once('/') {
        Some((a, b)) => (a, b),
        None => (s, "1"),
    };
    if let Some((i, f)) = num.split_once('.') {
        let scale = 10i64.pow(f.len() as u32);
        let n: i64 = format!("{i}{f}").parse().unwrap();
        return Rational::from((n, scale * den.parse::<i64>().unwrap()));
    }
    Rational::from((num.parse::<i64>().unwrap(), den.parse::<i64>().unwrap()))
}

fn images(cycles: &str, n: usize) -> Vec<usize> {
    Perm::parse_cycles(cycles, n).unwrap().images().to_vec()
}

#[test]
fn uav_octahedron() {
    let gens = [images("(1,5,3,6)", 6), images("(2,6,4,5)", 6)];
    let adj = [
        [0, 1, 0, 1, 1, 1],
        [1, 0, 1, 0, 1, 1],
        [0, 1, 0, 1, 1, 1],
        [1, 0, 1, 0, 1, 1],
        [1, 1, 1, 1, 0, 0],
        [1, 1, 1, 1, 0, 0],
    ];
    let c: Vec<Vec<Rational>> = adj
        .iter()
        .map(|r| r.iter().map(|&x| Rational::from((x, 4))).collect())
        .collect();
    let d = decompose_network(6, &gens, &c).unwrap();
    let got: Vec<(String, usize, usize, Rational)> = d
        .iter()
        .map(|x| (x.name.clone(), x.dim, x.multiplicity, x.mu.lo.clone()))
        .collect();
    assert_eq!(
        got,
        vec![
            ("V0".into(), 1, 1, q("1")),
            ("V2".into(), 2, 1, q("-1/2")),
            ("V3".into(), 3, 1, q("0")),
        ]
    );
    assert!(d.iter().all(|x| x.mu.is_point()));
}

#[test]
fn cube_markets() {
    let gens = [
        images("(1,5,7,3)(2,6,8,4)", 8),
        images("(1,3,4,2)(5,7,8,6)", 8),
    ];
    let cs = [q("0"), q("0.15"), q("0.05"), q("0.01")];
    let c: Vec<Vec<Rational>> = (0..8u32)
        .map(|i| {
            (0..8u32)
                .map(|k| cs[(i ^ k).count_ones() as usize].clone())
                .collect()
        })
        .collect();
    let d = decompose_network(8, &gens, &c).unwrap();
    let a = q("0.5");
    let got: Vec<(String, usize, Rational)> = d
        .iter()
        .map(|x| (x.name.clone(), x.dim, x.mu.lo.clone() + &a))
        .collect();
    assert_eq!(
        got,
        vec![
            ("V0".into(), 1, q("1.11")),
            ("V1".into(), 1, q("0.19")),
            ("V3".into(), 3, q("0.59")),
            ("V4".into(), 3, q("0.31")),
        ]
    );
    // V3 is the rotation representation: χ = 1 on the 90° rotations (class of (1,5,7,3)(2,6,8,4))
    let g = parse_group_spec("gens:(1,5,7,3)(2,6,8,4);(1,3,4,2)(5,7,8,6)").unwrap();
    let t = CharacterTable::new(&g).unwrap();
    let r = g
        .index_of(&Perm::parse_cycles("(1,5,7,3)(2,6,8,4)", 8).unwrap())
        .unwrap();
    assert_eq!(
        t.characters[3].values[t.classes.class_of[r]].as_integer(),
        Some(1)
    );
    assert_eq!(
        t.characters[4].values[t.classes.class_of[r]].as_integer(),
        Some(-1)
    );
}

#[test]
fn one_agent_is_a_scalar_equation() {
    let d = decompose_network(1, &[], &[vec![q("0")]]).unwrap();
    assert_eq!(d.len(), 1);
    assert_eq!(
        (d[0].name.as_str(), d[0].dim, d[0].multiplicity),
        ("V0", 1, 1)
    );
}
