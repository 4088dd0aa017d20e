//! The crate graph is the pipeline: every "Architecture invariant:" line of ARCHITECTURE.md that
//! speaks about dependencies is checked here against the workspace manifests (normal
//! dependencies, followed transitively through the workspace crates).
//!
//! Two forms are understood (crate names in backticks):
//! - "Architecture invariant: `A` never depends on `B`, `C`, …" — no path A → … → B;
//! - "Architecture invariant: `A` depends only on `B`, `C`, …" — every workspace crate and every
//!   external crate that A reaches through workspace crates is listed (or is A itself).
//!
//! Only lines that start with "Architecture invariant:" count. Other invariant lines (about
//! code, not the graph) must say so with "(code)" and are listed only.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// name → (workspace dependencies, external dependencies), normal `[dependencies]` only.
type Graph = BTreeMap<String, (BTreeSet<String>, BTreeSet<String>)>;

fn manifest(path: &Path) -> toml::Table {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.parse::<toml::Table>()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The features of each workspace crate that some manifest turns on through a normal
/// `[dependencies]` entry (dev-dependency features are not linked into a library's build).
type Enabled = BTreeMap<String, BTreeSet<String>>;

fn enabled_features(manifests: &[toml::Table]) -> Enabled {
    let mut on = Enabled::new();
    for m in manifests {
        let Some(deps) = m.get("dependencies").and_then(|d| d.as_table()) else {
            continue;
        };
        for (k, v) in deps {
            let feats = v.get("features").and_then(|f| f.as_array());
            for f in feats.into_iter().flatten().filter_map(|f| f.as_str()) {
                on.entry(k.clone()).or_default().insert(f.to_string());
            }
        }
    }
    on
}

/// Whether the optional dependency `dep` of the crate `m` is switched on by a feature in `on`.
fn optional_enabled(m: &toml::Table, dep: &str, on: Option<&BTreeSet<String>>) -> bool {
    let feats = m.get("features").and_then(|f| f.as_table());
    let list_of = |f: &str| -> Vec<String> {
        let l = feats.and_then(|t| t.get(f)).and_then(|l| l.as_array());
        l.into_iter()
            .flatten()
            .filter_map(|x| x.as_str().map(str::to_string))
            .collect()
    };
    let mut on: BTreeSet<String> = on.cloned().unwrap_or_default();
    let mut todo: Vec<String> = on.iter().cloned().chain(["default".to_string()]).collect();
    while let Some(f) = todo.pop() {
        on.insert(f.clone());
        todo.extend(list_of(&f).into_iter().filter(|x| !on.contains(x)));
    }
    feats.into_iter().flatten().any(|(f, list)| {
        on.contains(f)
            && list.as_array().into_iter().flatten().any(|x| {
                x.as_str().is_some_and(|x| {
                    x == dep || x == format!("dep:{dep}") || x.starts_with(&format!("{dep}/"))
                })
            })
    })
}

fn add_package(graph: &mut Graph, m: &toml::Table, on: &Enabled) {
    let name = m["package"]["name"]
        .as_str()
        .expect("package.name")
        .to_string();
    let mut ws = BTreeSet::new();
    let mut ext = BTreeSet::new();
    if let Some(deps) = m.get("dependencies").and_then(|d| d.as_table()) {
        for (k, v) in deps {
            let optional = v.get("optional").and_then(|o| o.as_bool()) == Some(true);
            if optional && !optional_enabled(m, k, on.get(&name)) {
                continue;
            }
            let is_path = v.as_table().is_some_and(|t| t.contains_key("path"));
            if is_path {
                ws.insert(k.clone());
            } else {
                ext.insert(k.clone());
            }
        }
    }
    graph.insert(name, (ws, ext));
}

fn workspace_graph() -> Graph {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut manifests = vec![manifest(&root.join("Cargo.toml"))];
    for entry in std::fs::read_dir(root.join("crates")).expect("crates/") {
        let m = entry.expect("entry").path().join("Cargo.toml");
        if m.exists() {
            manifests.push(manifest(&m));
        }
    }
    let on = enabled_features(&manifests);
    let mut graph = Graph::new();
    for m in &manifests {
        add_package(&mut graph, m, &on);
    }
    graph
}

fn reach(graph: &Graph, from: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![from.to_string()];
    while let Some(c) = todo.pop() {
        let Some((ws, ext)) = graph.get(&c) else {
            continue;
        };
        for d in ws {
            if seen.insert(d.clone()) {
                todo.push(d.clone());
            }
        }
        seen.extend(ext.iter().cloned());
    }
    seen
}

fn backticked(s: &str) -> Vec<String> {
    s.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[derive(Debug)]
enum Rule {
    Never(String, Vec<String>),
    Only(String, Vec<String>),
}

fn invariants() -> Vec<Rule> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md");
    let text = std::fs::read_to_string(&path).expect("ARCHITECTURE.md");
    let mut rules = Vec::new();
    for line in text.lines() {
        let Some(rest) = line.trim_start().strip_prefix("Architecture invariant:") else {
            continue;
        };
        if rest.contains("(code)") {
            continue;
        }
        let (form, split) = if rest.contains("never depends on") {
            ("never", "never depends on")
        } else if rest.contains("depends only on") {
            ("only", "depends only on")
        } else {
            panic!("ARCHITECTURE.md: an invariant line this test cannot read: {line:?}");
        };
        let (head, tail) = rest.split_once(split).expect("split");
        let subject = backticked(head);
        assert_eq!(subject.len(), 1, "one subject crate in {line:?}");
        let objects = backticked(tail);
        assert!(!objects.is_empty(), "no crates named in {line:?}");
        let s = subject[0].clone();
        rules.push(if form == "never" {
            Rule::Never(s, objects)
        } else {
            Rule::Only(s, objects)
        });
    }
    rules
}

#[test]
fn the_invariants_of_architecture_md_hold() {
    let graph = workspace_graph();
    let rules = invariants();
    assert!(
        rules.len() >= 5,
        "ARCHITECTURE.md should state the crate boundaries ({} dependency invariants found)",
        rules.len()
    );
    let mut broken = Vec::new();
    for r in &rules {
        match r {
            Rule::Never(a, bs) => {
                assert!(graph.contains_key(a), "unknown crate `{a}` in an invariant");
                let got = reach(&graph, a);
                for b in bs {
                    if got.contains(b) {
                        broken.push(format!("`{a}` depends on `{b}`"));
                    }
                }
            }
            Rule::Only(a, allowed) => {
                assert!(graph.contains_key(a), "unknown crate `{a}` in an invariant");
                for d in reach(&graph, a) {
                    if !allowed.contains(&d) {
                        broken.push(format!("`{a}` depends on `{d}`, which is not allowed"));
                    }
                }
            }
        }
    }
    assert!(
        broken.is_empty(),
        "architecture invariants broken:\n{}",
        broken.join("\n")
    );
}

#[test]
fn the_checker_links_no_search_simulation_plotting_or_cli_crate() {
    let graph = workspace_graph();
    let got = reach(&graph, "hopfcert-verify");
    for bad in [
        "hopfcert-spectrum",
        "hopfcert-simulate",
        "hopfcert",
        "plotters",
        "indicatif",
        "clap",
        // the JSON Schema generator: feature `schema` of hopfcert-certificate, dev builds only
        "schemars",
    ] {
        assert!(!got.contains(bad), "hopfcert-verify reaches {bad}");
    }
}

#[test]
fn the_crate_graph_is_acyclic() {
    let graph = workspace_graph();
    for name in graph.keys() {
        assert!(
            !reach(&graph, name).contains(name),
            "{name} depends on itself through a cycle"
        );
    }
}

/// The test can fail: a graph with a forbidden edge is caught by the same rules.
#[test]
fn a_forbidden_edge_is_detected() {
    let mut graph = workspace_graph();
    graph
        .get_mut("hopfcert-certificate")
        .expect("certificate crate")
        .0
        .insert("hopfcert-spectrum".into());
    assert!(reach(&graph, "hopfcert-verify").contains("hopfcert-spectrum"));
}
