//! Shared helpers of the degree tests: load the reference group files copied into
//! tests/data/degree/ (from /work/shared/reference/groups/*.json, trimmed) and build the engine
//! from their generators and subgroup-class representatives.
#![allow(dead_code)]

use hopfcert::degree::engine::DegreeEngine;
use hopfcert::degree::twisted::OFF;
use hopfcert::groups::{Cyclotomic, PermGroup};
use serde_json::Value;
use std::sync::Arc;

pub const FILES: &[&str] = &[
    "D4",
    "Q8",
    "Z2_x_Z2_x_Z2",
    "S4_octahedron",
    "A4_x_Z2",
    "D6_x_Z2",
    "S4_octahedron_x_Z2",
    "S4_cube_x_Z2",
];

pub fn load(name: &str) -> Value {
    let path = format!(
        "{}/tests/data/degree/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// A GAP cycle string on points 1..degree as 0-based images.
pub fn parse_cycles(s: &str, degree: usize) -> Vec<usize> {
    let mut img: Vec<usize> = (0..degree).collect();
    for cyc in s.split(')').filter(|c| !c.trim().is_empty()) {
        let pts: Vec<usize> = cyc
            .trim()
            .trim_start_matches('(')
            .split(',')
            .filter(|p| !p.is_empty())
            .map(|p| p.trim().parse::<usize>().unwrap() - 1)
            .collect();
        for i in 0..pts.len() {
            img[pts[i]] = pts[(i + 1) % pts.len()];
        }
    }
    img
}

pub struct Ref {
    pub json: Value,
    pub engine: DegreeEngine,
    /// reference subgroup class (0-based) -> engine class
    pub class_map: Vec<usize>,
    /// reference character (0-based) -> values on elements
    pub chars: Vec<Vec<Cyclotomic>>,
    pub indicators: Vec<i32>,
}

pub fn elem(g: &PermGroup, s: &str) -> usize {
    hopfcert::groups::Perm::from_images(parse_cycles(s, g.degree()))
        .ok()
        .and_then(|p| g.index_of(&p))
        .unwrap_or_else(|| panic!("{s} not in group"))
}

pub fn gens_of(g: &PermGroup, v: &Value) -> Vec<usize> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| elem(g, x.as_str().unwrap()))
        .collect()
}

/// The engine built from the groups stage's own lattice of the reference generators.
pub fn build_with_lattice(name: &str) -> Ref {
    build_impl(name, true)
}

/// The engine built over the reference file's own subgroup-class representatives.
pub fn build(name: &str) -> Ref {
    build_impl(name, false)
}

fn build_impl(name: &str, own_lattice: bool) -> Ref {
    let json = load(name);
    let degree = json["degree"].as_u64().unwrap() as usize;
    let gens: Vec<hopfcert::groups::Perm> = json["generators"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| {
            hopfcert::groups::Perm::from_images(parse_cycles(g.as_str().unwrap(), degree)).unwrap()
        })
        .collect();
    let group = Arc::new(PermGroup::new(degree, gens).unwrap());
    assert_eq!(group.order() as u64, json["order"].as_u64().unwrap());
    let classes = json["subgroup_classes"].as_array().unwrap();
    let (engine, class_map) = if own_lattice {
        let lat = hopfcert::groups::Lattice::new(&group);
        let engine = DegreeEngine::new(Arc::clone(&group), lat).unwrap();
        // match the reference classes by conjugacy
        let map = classes
            .iter()
            .map(|c| {
                let h = group.closure(&gens_of(&group, &c["generators"]));
                engine.lattice.class_of(&h).unwrap()
            })
            .collect();
        (engine, map)
    } else {
        let reps = classes
            .iter()
            .map(|c| {
                let gens = gens_of(&group, &c["generators"]);
                (group.closure(&gens), gens)
            })
            .collect();
        let (engine, perm) = DegreeEngine::from_representatives(Arc::clone(&group), reps).unwrap();
        let mut class_map = vec![0; perm.len()];
        for (mine, &theirs) in perm.iter().enumerate() {
            class_map[theirs] = mine;
        }
        (engine, class_map)
    };
    let ct = &json["character_table"];
    let creps: Vec<usize> = ct["classes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| elem(&group, c["representative"].as_str().unwrap()))
        .collect();
    let mut chars = Vec::new();
    let mut indicators = Vec::new();
    for c in ct["characters"].as_array().unwrap() {
        let vals: Vec<Cyclotomic> = c["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| engine.field.parse_gap(v.as_str().unwrap()).unwrap())
            .collect();
        chars.push(engine.class_function(&creps, &vals).unwrap());
        indicators.push(c["indicator"].as_i64().unwrap() as i32);
    }
    Ref {
        json,
        engine,
        class_map,
        chars,
        indicators,
    }
}

impl Ref {
    /// The engine's twisted class of a reference twisted class / term (generators, theta, image_order).
    pub fn twisted_class_of(&self, v: &Value) -> usize {
        let g = &self.engine.group;
        let gens = gens_of(g, &v["generators"]);
        let k = g.closure(&gens);
        let m = v["image_order"].as_u64().unwrap() as u32;
        let e = self.engine.exponent();
        let ks: Vec<u32> = v["theta"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as u32)
            .collect();
        // propagate θ over K along the generators
        let mut th = vec![OFF; g.order()];
        th[0] = 0;
        let mut queue = vec![0usize];
        let mut i = 0;
        while i < queue.len() {
            let x = queue[i];
            for (s, kk) in gens.iter().zip(&ks) {
                let y = g.mul(x, *s);
                let w = (th[x] + kk * (e / m)) % e;
                if th[y] == OFF {
                    th[y] = w;
                    queue.push(y);
                } else {
                    assert_eq!(th[y], w, "reference theta is not a homomorphism");
                }
            }
            i += 1;
        }
        self.engine
            .module
            .lattice()
            .class_of(g, &self.engine.lattice, &k, &th)
            .unwrap_or_else(|| panic!("no twisted class for {v}"))
    }
}
