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

/// Exact row orthogonality ⟨χ_a, χ_b⟩ = δ_ab |Γ| for the given pairs, and column orthogonality
/// for the given pairs of classes, by plain cyclotomic arithmetic (independent of the method).
fn check_orthogonality(t: &CharacterTable, rows: &[(usize, usize)], cols: &[(usize, usize)]) {
    let f = &t.field;
    let n = t.group_order as i64;
    for &(a, b) in rows {
        let mut acc = f.int(0);
        for j in 0..t.classes.len() {
            let x = f.mul(
                &t.characters[a].values[j],
                &f.conj(&t.characters[b].values[j]),
            );
            acc = f.add(&acc, &f.scale(&x, t.classes.size(j) as i64));
        }
        assert_eq!(acc, f.int(if a == b { n } else { 0 }), "rows {a}, {b}");
    }
    for &(j, k) in cols {
        let mut acc = f.int(0);
        for c in &t.characters {
            acc = f.add(&acc, &f.mul(&c.values[j], &f.conj(&c.values[k])));
        }
        let want = if j == k {
            n / t.classes.size(j) as i64
        } else {
            0
        };
        assert_eq!(acc, f.int(want), "classes {j}, {k}");
    }
}

/// Pairs (i, j) spread over 0..r (first, last, and a deterministic sample).
fn pairs(r: usize) -> Vec<(usize, usize)> {
    let mut out = vec![(0, 0), (0, r - 1), (r - 1, r - 1), (1, 1), (1, 2)];
    let mut x = 12345usize;
    for _ in 0..12 {
        x = (x * 1103515245 + 12345) % (1 << 31);
        let i = x % r;
        x = (x * 1103515245 + 12345) % (1 << 31);
        out.push((i, x % r));
    }
    out
}

#[test]
fn z1000_and_z2xz1000() {
    for spec in ["Z1000", "Z2xZ1000", "Z1999"] {
        let t = table(spec);
        let n = t.group_order;
        let r = t.len();
        assert_eq!(r as u64, n, "{spec}");
        assert_eq!(
            t.characters
                .iter()
                .map(|c| c.degree * c.degree)
                .sum::<u64>(),
            n
        );
        assert!(t.characters[0]
            .values
            .iter()
            .all(|v| v.as_integer() == Some(1)));
        check_orthogonality(&t, &pairs(r), &pairs(r));
        // conjugates and indicators agree with the values
        for &(a, _) in &pairs(r)[..10] {
            let c = &t.characters[a];
            let cj = &t.characters[c.conjugate];
            assert!(c
                .values
                .iter()
                .zip(&cj.values)
                .all(|(x, y)| t.field.conj(x) == *y));
            assert_eq!(c.indicator != 0, c.conjugate == a);
        }
    }
}

/// D_n (order 2n, n even): 4 linear characters and n/2 − 1 of degree 2; each 2-dimensional
/// character is E(n)^k + E(n)^−k on the rotation r, for k = 1..n/2−1 each once (the standard
/// construction), and 0 on reflections.
#[test]
fn d1000_table_and_known_values() {
    let n = 1000u64;
    let g = parse_group_spec("D1000").unwrap();
    let t = CharacterTable::new(&g).unwrap();
    let r = t.len();
    assert_eq!(r as u64, n / 2 + 3);
    assert_eq!(t.characters.iter().filter(|c| c.degree == 1).count(), 4);
    assert_eq!(
        t.characters.iter().filter(|c| c.degree == 2).count() as u64,
        n / 2 - 1
    );
    assert_eq!(
        t.characters
            .iter()
            .map(|c| c.degree * c.degree)
            .sum::<u64>(),
        2 * n
    );
    let rot = Perm::parse_cycles(
        &format!(
            "({})",
            (1..=n).map(|k| k.to_string()).collect::<Vec<_>>().join(",")
        ),
        n as usize,
    )
    .unwrap();
    let x = g.index_of(&rot).unwrap();
    let j = t.classes.class_of[x];
    let f = &t.field;
    let zeta = |k: u64| {
        let m = f.n / n;
        f.root((k % n) * m)
    };
    let mut ks: Vec<u64> = t
        .characters
        .iter()
        .filter(|c| c.degree == 2)
        .map(|c| {
            (1..n / 2)
                .find(|&k| c.values[j] == f.add(&zeta(k), &zeta(n - k)))
                .expect("a 2-dimensional value E(n)^k + E(n)^-k")
        })
        .collect();
    ks.sort();
    assert_eq!(ks, (1..n / 2).collect::<Vec<_>>());
    // on a reflection every 2-dimensional character vanishes
    let refl = g
        .generator_indices()
        .iter()
        .copied()
        .find(|&s| g.element_order(s) == 2)
        .unwrap();
    let jr = t.classes.class_of[refl];
    assert!(t
        .characters
        .iter()
        .filter(|c| c.degree == 2)
        .all(|c| c.values[jr].is_zero()));
    check_orthogonality(&t, &pairs(r), &pairs(r));
    // GAP notation of a value: E(1000)^k + E(1000)^-k prints in the Zumbroich basis of its
    // conductor; ζ_4 + ζ_4^{-1} = 0 and ζ_3-type values never occur (n = 1000)
    assert_eq!(f.add(&zeta(250), &zeta(750)).to_gap_string(), "0");
    assert_eq!(f.add(&zeta(125), &zeta(875)).to_gap_string(), "E(8)-E(8)^3");
}

/// The table of A×B (built by the catalogue on disjoint points, A first) is the tensor product of
/// the factors' tables: its rows are exactly χ_A(a)·χ_B(b) on the class of (a, b).
#[test]
fn product_table_is_the_tensor_product() {
    for (sa, sb) in [
        ("D5", "Z3"),
        ("S4", "Z4"),
        ("A4", "D4"),
        ("D25", "Z2"),
        ("Q8", "S3"),
    ] {
        let ga = parse_group_spec(sa).unwrap();
        let gb = parse_group_spec(sb).unwrap();
        let g = parse_group_spec(&format!("{sa}x{sb}")).unwrap();
        let (ta, tb, t) = (
            CharacterTable::new(&ga).unwrap(),
            CharacterTable::new(&gb).unwrap(),
            CharacterTable::new(&g).unwrap(),
        );
        let f = &t.field;
        let lift = |v: &hopfcert::groups::Cyclotomic| {
            let m = f.n / v.n;
            f.from_terms(v.terms().iter().map(|&(k, c)| (k as u64 * m, c)))
        };
        let (da, db) = (ga.degree(), gb.degree());
        // (class in A, class in B) of each class of A×B, by restricting the representative
        let split: Vec<(usize, usize)> = t
            .classes
            .reps
            .iter()
            .map(|&x| {
                let img = g.element(x).images().to_vec();
                let pa = Perm::from_images(img[..da].to_vec()).unwrap();
                let pb = Perm::from_images(img[da..].iter().map(|&y| y - da).collect()).unwrap();
                assert_eq!(img.len(), da + db);
                (
                    ta.classes.class_of[ga.index_of(&pa).unwrap()],
                    tb.classes.class_of[gb.index_of(&pb).unwrap()],
                )
            })
            .collect();
        let mut want: Vec<Vec<String>> = Vec::new();
        for ca in &ta.characters {
            for cb in &tb.characters {
                want.push(
                    split
                        .iter()
                        .map(|&(i, j)| {
                            f.mul(&lift(&ca.values[i]), &lift(&cb.values[j]))
                                .to_gap_string()
                        })
                        .collect(),
                );
            }
        }
        let mut got: Vec<Vec<String>> = t
            .characters
            .iter()
            .map(|c| c.values.iter().map(|v| v.to_gap_string()).collect())
            .collect();
        want.sort();
        got.sort();
        assert_eq!(got, want, "{sa}x{sb}");
    }
}

/// Timings of the character table (run with `--ignored --nocapture`; not a check).
#[test]
#[ignore]
fn timings() {
    let specs = std::env::var("SPECS").unwrap_or_else(|_| {
        "Z200 Z1000 Z1999 Z2xZ1000 D100 D250 D1000 D250xZ2 S4xS4xZ2 A5xA4xZ2 Z2xZ2xZ2xZ2xZ2xZ2xZ2xZ2xZ2xZ2 Z5xZ5xZ5xZ2".into()
    });
    for spec in specs.split_whitespace() {
        let t0 = std::time::Instant::now();
        let g = parse_group_spec(spec).unwrap();
        let t1 = t0.elapsed();
        let t = CharacterTable::new(&g);
        println!(
            "{spec}: group {t1:?}, table {:?}: {}",
            t0.elapsed() - t1,
            match t {
                Ok(t) => format!("{} characters", t.len()),
                Err(e) => e.to_string(),
            }
        );
    }
}
