//! Shared helpers of the degree tests: load the reference group files copied into
//! tests/data/degree/ (from /work/shared/reference/groups/*.json, trimmed) and build the engine
//! from their generators and subgroup-class representatives.
#![allow(dead_code)]

use hopfcert::degree::cyclo::Cyclo;
use hopfcert::degree::engine::DegreeEngine;
use hopfcert::degree::table::{GroupTable, Subgroup};
use hopfcert::degree::twisted::OFF;
use serde_json::Value;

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
    pub chars: Vec<Vec<Cyclo>>,
    pub indicators: Vec<i32>,
}

pub fn elem(t: &GroupTable, s: &str) -> u32 {
    t.element(&parse_cycles(s, t.degree()))
        .unwrap_or_else(|| panic!("{s} not in group"))
}

pub fn gens_of(t: &GroupTable, v: &Value) -> Vec<u32> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|g| elem(t, g.as_str().unwrap()))
        .collect()
}

/// The engine built from the groups stage's own lattice of the reference generators.
pub fn build_with_lattice(name: &str) -> Ref {
    build_impl(name, true)
}

pub fn build(name: &str) -> Ref {
    build_impl(name, false)
}

fn build_impl(name: &str, own_lattice: bool) -> Ref {
    let json = load(name);
    let degree = json["degree"].as_u64().unwrap() as usize;
    let gens: Vec<Vec<usize>> = json["generators"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| parse_cycles(g.as_str().unwrap(), degree))
        .collect();
    let table = GroupTable::from_generators(degree, &gens).unwrap();
    assert_eq!(table.order() as u64, json["order"].as_u64().unwrap());
    let reps: Vec<Subgroup> = json["subgroup_classes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| table.closure(&gens_of(&table, &c["generators"])))
        .collect();
    let (engine, class_map) = if own_lattice {
        let spec = format!(
            "gens:{}",
            json["generators"]
                .as_array()
                .unwrap()
                .iter()
                .map(|g| g.as_str().unwrap())
                .collect::<Vec<_>>()
                .join(";")
        );
        let g = hopfcert::groups::parse_group_spec(&spec).unwrap();
        let lat = hopfcert::groups::Lattice::new(&g);
        let engine = DegreeEngine::from_lattice(&g, &lat).unwrap();
        // match the reference classes by conjugacy
        let map = json["subgroup_classes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                let h = engine
                    .table
                    .closure(&gens_of(&engine.table, &c["generators"]));
                engine.classes.class_of(&h).unwrap()
            })
            .collect();
        (engine, map)
    } else {
        let (engine, perm) = DegreeEngine::new(table, reps).unwrap();
        let mut class_map = vec![0; perm.len()];
        for (mine, &theirs) in perm.iter().enumerate() {
            class_map[theirs] = mine;
        }
        (engine, class_map)
    };
    let e = engine.exponent();
    let ct = &json["character_table"];
    let creps: Vec<u32> = ct["classes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| elem(&engine.table, c["representative"].as_str().unwrap()))
        .collect();
    let mut chars = Vec::new();
    let mut indicators = Vec::new();
    for c in ct["characters"].as_array().unwrap() {
        let vals: Vec<Cyclo> = c["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| Cyclo::parse_gap(v.as_str().unwrap(), e).unwrap())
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
        let t = &self.engine.table;
        let gens = gens_of(t, &v["generators"]);
        let k = t.closure(&gens);
        let m = v["image_order"].as_u64().unwrap() as u32;
        let e = self.engine.exponent();
        let ks: Vec<u32> = v["theta"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as u32)
            .collect();
        // propagate θ over K along the generators
        let mut th = vec![OFF; t.order()];
        th[0] = 0;
        let mut queue = vec![0u32];
        let mut i = 0;
        while i < queue.len() {
            let x = queue[i];
            for (g, kk) in gens.iter().zip(&ks) {
                let y = t.mul(x, *g);
                let w = (th[x as usize] + kk * (e / m)) % e;
                if th[y as usize] == OFF {
                    th[y as usize] = w;
                    queue.push(y);
                } else {
                    assert_eq!(th[y as usize], w, "reference theta is not a homomorphism");
                }
            }
            i += 1;
        }
        self.engine
            .module
            .lattice()
            .class_of(t, &self.engine.classes, &k, &th)
            .unwrap_or_else(|| panic!("no twisted class for {v}"))
    }
}
