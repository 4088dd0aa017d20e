//! Every basic and twisted basic degree of the reference group files reproduced exactly.
//! Source: /work/shared/reference/groups/*.json (GAP 4.12.1 computations from the definitions),
//! copied trimmed into tests/data/degree/. Classes are matched by conjugacy, characters by values.

mod degree_support;
use degree_support::*;
use std::collections::HashSet;

#[test]
fn lattice_data_matches_reference() {
    for name in FILES {
        let r = build(name);
        let data = r.engine.ring.data();
        let cls = r.json["subgroup_classes"].as_array().unwrap();
        let nlh = r.json["nLH"].as_array().unwrap();
        for (i, c) in cls.iter().enumerate() {
            let mi = r.class_map[i];
            assert_eq!(
                data.orders[mi],
                c["order"].as_u64().unwrap(),
                "{name} class {i}"
            );
            assert_eq!(
                data.weyl_orders[mi],
                c["weyl_order"].as_u64().unwrap(),
                "{name} class {i}"
            );
            for (j, v) in nlh[i].as_array().unwrap().iter().enumerate() {
                let mj = r.class_map[j];
                let mine = if mj >= mi { data.nlh[mi][mj] } else { 0 };
                assert_eq!(mine, v.as_u64().unwrap(), "{name} n({i},{j})");
            }
        }
    }
}

#[test]
fn basic_degrees_match_reference() {
    for name in FILES {
        let r = build(name);
        let bds = r.json["basic_degrees"].as_array().unwrap();
        for (ci, bd) in bds.iter().enumerate() {
            let irr = bd["irrep"].as_u64().unwrap() as usize - 1;
            assert_eq!(irr, ci);
            let deg = r
                .engine
                .basic_degree(&r.chars[irr], r.indicators[irr])
                .unwrap();
            let mut expect = vec![0i64; deg.coeffs.len()];
            for t in bd["terms"].as_array().unwrap() {
                let k = t["class_index"].as_u64().unwrap() as usize - 1;
                expect[r.class_map[k]] = t["coeff"].as_i64().unwrap();
            }
            assert_eq!(deg.coeffs, expect, "{name} irrep {}", irr + 1);
        }
    }
}

#[test]
fn twisted_classes_match_reference() {
    for name in FILES {
        let r = build(name);
        let tl = r.engine.module.lattice();
        let refc = r.json["twisted_classes_fold1"]["classes"]
            .as_array()
            .unwrap();
        assert_eq!(
            tl.len(),
            refc.len(),
            "{name}: number of fold-1 twisted classes"
        );
        let map: Vec<usize> = refc.iter().map(|c| r.twisted_class_of(c)).collect();
        let distinct: HashSet<usize> = map.iter().copied().collect();
        assert_eq!(
            distinct.len(),
            map.len(),
            "{name}: reference classes must map to distinct classes"
        );
        for (i, c) in refc.iter().enumerate() {
            let mine = &tl.classes[map[i]];
            assert_eq!(
                mine.weyl_over_s1,
                c["weyl_order_over_s1"].as_u64().unwrap(),
                "{name} T{}",
                i + 1
            );
            assert_eq!(mine.image_order as u64, c["image_order"].as_u64().unwrap());
            assert_eq!(
                r.class_map[c["subgroup_class"].as_u64().unwrap() as usize - 1],
                mine.subgroup_class
            );
        }
        let mut seen = HashSet::new();
        for e in r.json["twisted_nLH_sparse"]["entries"].as_array().unwrap() {
            let a = map[e[0].as_u64().unwrap() as usize - 1];
            let b = map[e[1].as_u64().unwrap() as usize - 1];
            let v = e[2].as_u64().unwrap();
            assert_eq!(tl.nlh[a][b], v, "{name} n(T{},T{})", e[0], e[1]);
            seen.insert((a, b));
        }
        for a in 0..tl.len() {
            for b in 0..tl.len() {
                if !seen.contains(&(a, b)) {
                    assert_eq!(
                        tl.nlh[a][b], 0,
                        "{name}: n non-zero where the reference has none"
                    );
                }
            }
        }
    }
}

#[test]
fn twisted_degrees_match_reference_folds_1_and_2() {
    for name in FILES {
        let r = build(name);
        let mut n = 0;
        for td in r.json["twisted_basic_degrees"].as_array().unwrap() {
            let irr = td["irrep"].as_u64().unwrap() as usize - 1;
            let fold = td["fold"].as_u64().unwrap() as u32;
            let deg = r.engine.twisted_degree(&r.chars[irr], fold).unwrap();
            assert_eq!(deg.fold, fold);
            let mut expect = vec![0i64; deg.coeffs.len()];
            for t in td["terms"].as_array().unwrap() {
                expect[r.twisted_class_of(t)] = t["coeff"].as_i64().unwrap();
            }
            assert_eq!(deg.coeffs, expect, "{name} irrep {} fold {fold}", irr + 1);
            n += 1;
        }
        assert!(
            n >= 2 * r.chars.len(),
            "{name}: folds 1 and 2 for every irrep"
        );
    }
}

#[test]
fn module_products_match_reference() {
    for name in FILES {
        let r = build(name);
        let refc = r.json["twisted_classes_fold1"]["classes"]
            .as_array()
            .unwrap();
        let map: Vec<usize> = refc.iter().map(|c| r.twisted_class_of(c)).collect();
        let m = &r.engine.module;
        let mp = &r.json["module_products"];
        for b in mp["basis"].as_array().unwrap() {
            let k = r.class_map[b["K"].as_u64().unwrap() as usize - 1];
            let t = map[b["T"].as_u64().unwrap() as usize - 1];
            let prod = m
                .act(&r.engine.ring, &r.engine.ring.basis(k), &m.basis(t, 1))
                .unwrap();
            let mut expect = vec![0i64; m.rank()];
            for p in b["product"].as_array().unwrap() {
                expect[map[p[1].as_u64().unwrap() as usize - 1]] += p[0].as_i64().unwrap();
            }
            assert_eq!(prod.coeffs, expect, "{name} ({b})");
        }
        for d in mp["degree_products"].as_array().unwrap() {
            let bi = d["basic_degree_of_irrep"].as_u64().unwrap() as usize - 1;
            let ti = d["twisted_degree_of_irrep"].as_u64().unwrap() as usize - 1;
            let fold = d["fold"].as_u64().unwrap() as u32;
            let a = r
                .engine
                .basic_degree(&r.chars[bi], r.indicators[bi])
                .unwrap();
            let b = r.engine.twisted_degree(&r.chars[ti], fold).unwrap();
            let prod = m.act(&r.engine.ring, &a, &b).unwrap();
            let mut expect = vec![0i64; m.rank()];
            for p in d["product"].as_array().unwrap() {
                expect[map[p[1].as_u64().unwrap() as usize - 1]] += p[0].as_i64().unwrap();
            }
            assert_eq!(
                prod.coeffs,
                expect,
                "{name} deg_{} . deg_{}",
                bi + 1,
                ti + 1
            );
        }
    }
}

#[test]
fn engine_on_the_groups_stage_lattice_reproduces_reference() {
    for name in FILES {
        let r = build_with_lattice(name);
        assert_eq!(
            r.engine.lattice.len(),
            r.json["subgroup_classes"].as_array().unwrap().len(),
            "{name}"
        );
        assert_eq!(
            r.engine.module.rank() as u64,
            r.json["twisted_classes_fold1"]["count"].as_u64().unwrap(),
            "{name}"
        );
        for td in r.json["twisted_basic_degrees"].as_array().unwrap() {
            let irr = td["irrep"].as_u64().unwrap() as usize - 1;
            let fold = td["fold"].as_u64().unwrap() as u32;
            let deg = r.engine.twisted_degree(&r.chars[irr], fold).unwrap();
            let mut expect = vec![0i64; deg.coeffs.len()];
            for t in td["terms"].as_array().unwrap() {
                expect[r.twisted_class_of(t)] = t["coeff"].as_i64().unwrap();
            }
            assert_eq!(deg.coeffs, expect, "{name} irrep {} fold {fold}", irr + 1);
        }
        for (ci, bd) in r.json["basic_degrees"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let deg = r
                .engine
                .basic_degree(&r.chars[ci], r.indicators[ci])
                .unwrap();
            let mut expect = vec![0i64; deg.coeffs.len()];
            for t in bd["terms"].as_array().unwrap() {
                expect[r.class_map[t["class_index"].as_u64().unwrap() as usize - 1]] =
                    t["coeff"].as_i64().unwrap();
            }
            assert_eq!(deg.coeffs, expect, "{name} irrep {}", ci + 1);
        }
    }
}
