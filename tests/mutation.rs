//! Mutation test of the checker (issue 13 item 2): every field of a certificate is checked or
//! absent. Every numeric leaf of the committed certificates (and of a small `certify global`
//! and `certify tail` certificate written here) is perturbed — ±1 and a sign flip on integers,
//! decimals moved up and down and negated, interval endpoints moved inward and outward and
//! swapped, booleans flipped, adjacent array entries swapped, claims deleted and duplicated —
//! and each mutant is verified. A mutant is *rejected* (refused on reading or failing `verify`),
//! or *accepted with a reason* (a named rule below saying why the statement is still true), or
//! *accepted unexplained*: a false statement may have passed, and the test fails listing them.
//!
//! The suite test verifies every field pattern × mutation kind once over all certificates (~750
//! mutants; each mutant is an edit applied only when it is checked); `HOPFCERT_MUTATION=N` a
//! deterministic stride of N of them, `HOPFCERT_MUTATION=all` (or the ignored `every_mutant`)
//! every mutant.

mod common;

use std::collections::HashSet;

use hopfcert::certificate::{Certificate, Claim, DocumentClaim};
use hopfcert::verify::incremental::{Baseline, LeafChange};
use hopfcert::verify::{parse_certificate, verify_certificate, Report};
use serde_json::Value;

/// One step of a path into the JSON document.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    Key(String),
    Idx(usize),
}

/// How a leaf (or an array, or a claim) was changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Kind {
    IntPlus,
    IntMinus,
    IntNeg,
    DecUp,
    DecDown,
    DecNeg,
    LoOut,
    LoIn,
    HiOut,
    HiIn,
    SwapEnds,
    BoolFlip,
    SwapEntries,
    DeleteClaim,
    DuplicateClaim,
    /// A copy of a critical-point claim with the box of another point of its component.
    ForeignBox,
}

/// One mutant: what was done where, and the edit that makes the mutated document (applied
/// only when the mutant is checked, so listing every candidate copies nothing).
struct Mutant {
    cert: &'static str,
    kind: Kind,
    /// The path with indices as `*` and a claim's index as its type (`claims/root_count/count`).
    pattern: String,
    path: String,
    edit: Edit,
}

/// A change to a certificate document.
enum Edit {
    /// The value at the path becomes this one.
    Set(Vec<Step>, Value),
    /// The first two entries of the array at the path swap.
    Swap(Vec<Step>),
    /// Claim i removed.
    DeleteClaim(usize),
    /// This claim appended.
    PushClaim(Value),
}

impl Edit {
    /// `doc` with the edit applied.
    fn apply(&self, doc: &Value) -> Value {
        let mut d = doc.clone();
        match self {
            Edit::Set(path, v) => *at_mut(&mut d, path) = v.clone(),
            Edit::Swap(path) => {
                if let Value::Array(b) = at_mut(&mut d, path) {
                    b.swap(0, 1);
                }
            }
            Edit::DeleteClaim(i) => {
                if let Some(c) = d["claims"].as_array_mut() {
                    c.remove(*i);
                }
            }
            Edit::PushClaim(x) => {
                if let Some(c) = d["claims"].as_array_mut() {
                    c.push(x.clone());
                }
            }
        }
        d
    }
}

/// Why an accepted mutant still states only true things (the named rules).
fn explain(m: &Mutant) -> Option<&'static str> {
    use Kind::*;
    let p = m.pattern.as_str();
    let last = p.rsplit('/').next().unwrap_or("");
    let enclosure = [
        "re_dlambda_dalpha",
        "upsilon",
        "limit_roots",
        "period",
        "steady_state_alpha",
        "ratio",
    ];
    let in_field = |f: &str| p.split('/').any(|s| s == f);
    match m.kind {
        LoOut | HiOut if enclosure.iter().any(|f| in_field(f)) && !p.starts_with("critical_points") => {
            Some("widened enclosure: the true value is still inside")
        }
        DecUp | DecDown | IntPlus | IntMinus | LoIn | HiIn | LoOut | HiOut
            if p.contains("root_count/edges/") || p.contains("/edges/*/") =>
        {
            Some("proof data: a contour subdivision point moved; the count in the same rectangle is re-proven piece by piece")
        }
        IntPlus | IntMinus if last == "precision_bits" => {
            Some("proof data: the working precision of the re-check; the box is re-proven at it")
        }
        DecUp | DecDown | LoOut | LoIn | HiOut | HiIn
            if last == "frequency_bound" || last == "half_plane_radius" =>
        {
            Some("re-proven bound: the a-priori modulus bound is re-derived from the model at the new value")
        }
        DecUp | DecDown
            if last == "hi"
                && (p.contains("/cover/*/")
                    || p == "claims/critical_set_complete/pieces/*/hi"
                    || p == "claims/tail/boxes/*/hi") =>
        {
            Some("re-proven piece: a piece's end moved, its test is re-run on the moved piece and the pieces must still join (a gap is rejected)")
        }
        DecDown | DecNeg if p.starts_with("complete_up_to_beta") => {
            Some("weaker statement: complete up to a smaller bound follows from the cover")
        }
        DecDown if last == "eps_max" => {
            Some("proof data: the tail boxes are re-proven on a smaller ε-range that still reaches from_beta")
        }
        SwapEntries
            if p == "claims"
                || p == "critical_points"
                || p == "degree"
                || p == "claims/stability/components" =>
        {
            Some("reordered set: entries are matched by their key, the statements are the same")
        }
        SwapEntries if p == "claims/windows/components" || p == "claims/windows/checks" => {
            Some("reordered set: components are found by name, checks carry their window's index")
        }
        LoIn | HiIn if p == "claims/tail/boxes/*/limit_root" => {
            Some("re-proven enclosure: the strict sign change of G(., 0) across the narrowed interval is re-checked")
        }
        LoOut | HiOut | LoIn | HiIn | DecUp | DecDown
            if p.starts_with("claims/chart/cells/*/surfaces/*/alpha")
                || p.starts_with("claims/chart/cells/*/surfaces/*/beta")
                || p.starts_with("claims/chart/double_hopf/*/y")
                || p.starts_with("claims/chart/double_hopf/*/alpha")
                || p.starts_with("claims/chart/double_hopf/*/beta")
                || p.starts_with("claims/chart/double_hopf/*/index/*/below") =>
        {
            Some("re-proven box: the parametric Krawczyk test K(X) ⊂ int X is re-run on the changed box, so it holds exactly one solution")
        }
        DecDown | DecNeg | DecUp if p == "claims/chart/double_hopf/*/ratio/*" => {
            let lower = m.path.ends_with("/0");
            let outward = (lower && m.kind != DecUp) || (!lower && m.kind == DecUp);
            outward.then_some("widened enclosure: the true value is still inside")
        }
        SwapEntries if p == "claims/chart/double_hopf" => {
            Some("reordered set: each double-Hopf box is a statement of its own, re-proven wherever it stands")
        }
        LoOut | HiOut | LoIn | HiIn | DecUp | DecDown | IntPlus | IntMinus
            if m.cert.ends_with("double_hopf") && p.starts_with("claims/chart/y/") =>
        {
            Some("search window: a double-Hopf chart claims only the boxes it lists (none that they are all), each re-checked to lie in the changed y-range; y's cells only set the density of the search's scan")
        }
        IntPlus if m.cert.ends_with("double_hopf") && p == "claims/chart/n_max" => {
            Some("weaker bound: n_max bounds the boxes' proven indices from above")
        }
        IntPlus if p == "claims/chart/max_depth" => {
            Some("weaker bound: the same leaves still tile as quadtrees of the larger depth bound and each is re-proven from its path")
        }
        DuplicateClaim if p == "claims/root_count" => {
            Some("duplicate: the same proven root count twice")
        }
        DeleteClaim if p == "claims/root_count" => {
            Some("subset: a root count nothing refers to removed; every remaining claim is re-proven")
        }
        _ => None,
    }
}

// ---------------------------------------------------------------- the documents

fn committed() -> Vec<(&'static str, Value)> {
    ["uav_octahedron", "markets_chartists", "markets_momentum"]
        .into_iter()
        .map(|name| {
            let path = format!("{}/certificates/{name}.json", env!("CARGO_MANIFEST_DIR"));
            let text = std::fs::read_to_string(path).unwrap();
            (name, serde_json::from_str(&text).unwrap())
        })
        .collect()
}

/// A small `certify global` and `certify tail` certificate of the embedded UAV model, and small
/// charts (a few cells of the UAV (τ, α) chart; momentum first-Hopf, surfaces and double-Hopf
/// charts on a small window, as `certificates/charts.sh` and `tests/chart_*.rs` make them),
/// written by the binary (generic: whatever claims those commands write today).
fn generated() -> Vec<(&'static str, Value)> {
    let uav = common::root("examples/uav_octahedron.toml");
    let momentum = common::root("examples/markets_momentum.toml");
    let (gamma, tau1) = ("--x=gamma=77/100:39/50:2", "--y=tau1=3/20:19/100:1");
    let runs: Vec<(&'static str, Vec<&str>)> = vec![
        (
            "uav_global",
            vec!["certify", "global", &uav, "--alpha-max", "50"],
        ),
        (
            "uav_tail_V2",
            vec!["certify", "tail", &uav, "--component", "V2"],
        ),
        (
            "uav_chart_tau_alpha",
            vec![
                "chart",
                &uav,
                "--x=tau=1/4:3:2",
                "--y=alpha=0:9:2",
                "--depth",
                "1",
            ],
        ),
        (
            "momentum_chart_first_hopf",
            vec![
                "chart",
                &momentum,
                gamma,
                tau1,
                "--what",
                "first-hopf",
                "--depth",
                "1",
            ],
        ),
        (
            "momentum_chart_surfaces",
            vec![
                "chart",
                &momentum,
                gamma,
                tau1,
                "--component",
                "V1",
                "--what",
                "surfaces",
                "--n-max",
                "2",
                "--depth",
                "1",
            ],
        ),
        (
            "momentum_chart_double_hopf",
            vec![
                "chart",
                &momentum,
                gamma,
                tau1,
                "--component",
                "V1",
                "--what",
                "double-hopf",
                "--n-max",
                "2",
                "--depth",
                "4",
            ],
        ),
    ];
    let mut out = Vec::new();
    for (name, args) in runs {
        let file = common::tmp(&format!("mutation_{name}.json"));
        let f = file.display().to_string();
        let mut a = args.clone();
        a.extend(["-o", &f]);
        let (code, _, err) = common::run(&a);
        assert_eq!(code, 0, "{a:?}: {err}");
        let text = std::fs::read_to_string(&file).unwrap();
        out.push((name, serde_json::from_str(&text).unwrap()));
    }
    out
}

/// The committed chart certificates (every-mutant mode only: ~600,000 mutants).
fn committed_charts() -> Vec<(&'static str, Value)> {
    [
        "chart_uav_tau_alpha",
        "chart_chartists_tau1_alpha",
        "chart_momentum_first_hopf",
        "chart_momentum_surfaces",
        "chart_momentum_double_hopf",
    ]
    .into_iter()
    .map(|name| {
        let path = format!("{}/certificates/{name}.json", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).unwrap();
        (name, serde_json::from_str(&text).unwrap())
    })
    .collect()
}

// ---------------------------------------------------------------- the mutations

fn pattern(doc: &Value, path: &[Step]) -> String {
    let mut parts = Vec::new();
    for (i, s) in path.iter().enumerate() {
        match s {
            Step::Key(k) => parts.push(k.clone()),
            Step::Idx(j) if i == 1 && path[0] == Step::Key("claims".into()) => {
                let t = doc["claims"][*j]["type"].as_str().unwrap_or("?");
                parts.push(t.to_string());
            }
            Step::Idx(_) => parts.push("*".into()),
        }
    }
    parts.join("/")
}

fn show(path: &[Step]) -> String {
    path.iter()
        .map(|s| match s {
            Step::Key(k) => k.clone(),
            Step::Idx(i) => i.to_string(),
        })
        .collect::<Vec<_>>()
        .join("/")
}

fn at_mut<'a>(v: &'a mut Value, path: &[Step]) -> &'a mut Value {
    path.iter().fold(v, |v, s| match s {
        Step::Key(k) => &mut v[k.as_str()],
        Step::Idx(i) => &mut v[*i],
    })
}

/// A decimal string's value (exact decimals and `a/b` rationals; `None` for other strings).
fn decimal(s: &str) -> Option<f64> {
    let ok = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_digit() || "+-.eE/".contains(c))
        && s.chars().any(|c| c.is_ascii_digit());
    if !ok {
        return None;
    }
    match s.split_once('/') {
        Some((a, b)) => Some(a.parse::<f64>().ok()? / b.parse::<f64>().ok()?),
        None => s.parse().ok(),
    }
}

/// A small but not negligible step at `x`.
fn step(x: f64) -> f64 {
    (x.abs() * 1e-6).max(1e-9)
}

fn dec(x: f64) -> Value {
    Value::from(format!("{x:?}").trim_end_matches(".0").to_string())
}

/// The changed values of a leaf (or a two-decimal interval) with their kinds.
fn leaf_mutations(v: &Value) -> Vec<(Kind, Value, Option<usize>)> {
    use Kind::*;
    let mut out = Vec::new();
    match v {
        Value::Number(n) if n.is_i64() || n.is_u64() => {
            let x = n
                .as_i64()
                .map_or_else(|| n.as_u64().map_or(0, i128::from), i128::from);
            out.push((IntPlus, num(x + 1), None));
            out.push((IntMinus, num(x - 1), None));
            if x != 0 {
                out.push((IntNeg, num(-x), None));
            }
        }
        Value::Bool(b) => out.push((BoolFlip, Value::from(!b), None)),
        Value::String(s) => {
            if let Some(x) = decimal(s) {
                out.push((DecUp, dec(x + step(x)), None));
                out.push((DecDown, dec(x - step(x)), None));
                if x != 0.0 {
                    out.push((
                        DecNeg,
                        Value::from(format!("-{s}").replacen("--", "", 1)),
                        None,
                    ));
                }
            }
        }
        Value::Array(a) if a.len() == 2 => {
            let ends: Vec<Option<f64>> = a.iter().map(|e| e.as_str().and_then(decimal)).collect();
            if let [Some(lo), Some(hi)] = ends[..] {
                let w = hi - lo;
                let out_step = w.max(step(lo.abs().max(hi.abs())));
                out.push((LoOut, dec(lo - out_step), Some(0)));
                out.push((HiOut, dec(hi + out_step), Some(1)));
                if w > 0.0 {
                    out.push((LoIn, dec(lo + w / 4.0), Some(0)));
                    out.push((HiIn, dec(hi - w / 4.0), Some(1)));
                    out.push((
                        SwapEnds,
                        Value::Array(vec![a[1].clone(), a[0].clone()]),
                        None,
                    ));
                }
            }
        }
        _ => {}
    }
    out
}

fn num(x: i128) -> Value {
    if let Ok(i) = i64::try_from(x) {
        Value::from(i)
    } else if let Ok(u) = u64::try_from(x) {
        Value::from(u)
    } else {
        Value::from(x as f64)
    }
}

/// Every mutant of `doc` (without the model text and the provenance, which are checked as a
/// whole: hash, re-parse).
fn mutants(cert: &'static str, doc: &Value) -> Vec<Mutant> {
    let mut out = Vec::new();
    let mut path = Vec::new();
    walk(cert, doc, doc, &mut path, &mut out);
    structural(cert, doc, &mut out);
    out
}

fn walk(cert: &'static str, doc: &Value, v: &Value, path: &mut Vec<Step>, out: &mut Vec<Mutant>) {
    if matches!(path.first(), Some(Step::Key(k)) if k == "model" || k == "provenance") {
        return;
    }
    for (kind, new, end) in leaf_mutations(v) {
        let mut full = path.clone();
        if let Some(i) = end {
            full.push(Step::Idx(i));
        }
        out.push(Mutant {
            cert,
            kind,
            pattern: pattern(doc, path),
            path: show(&full),
            edit: Edit::Set(full, new),
        });
    }
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                path.push(Step::Key(k.clone()));
                walk(cert, doc, x, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            let interval = leaf_mutations(v).iter().any(|m| m.0 == Kind::LoOut);
            let claims = path.len() == 1 && path[0] == Step::Key("claims".into());
            if a.len() >= 2 && a[0] != a[1] && !interval && !claims {
                out.push(Mutant {
                    cert,
                    kind: Kind::SwapEntries,
                    pattern: pattern(doc, path),
                    path: show(path),
                    edit: Edit::Swap(path.clone()),
                });
            }
            for (i, x) in a.iter().enumerate() {
                path.push(Step::Idx(i));
                walk(cert, doc, x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

/// Claims deleted, duplicated, swapped, and critical points copied with another point's box.
fn structural(cert: &'static str, doc: &Value, out: &mut Vec<Mutant>) {
    let empty = Vec::new();
    let claims = doc["claims"].as_array().unwrap_or(&empty);
    let typ = |c: &Value| c["type"].as_str().unwrap_or("?").to_string();
    let mut push = |kind: Kind, pattern: String, path: String, edit: Edit| {
        out.push(Mutant {
            cert,
            kind,
            pattern,
            path,
            edit,
        });
    };
    if claims.len() >= 2 {
        let edit = Edit::Swap(vec![Step::Key("claims".into())]);
        push(Kind::SwapEntries, "claims".into(), "claims".into(), edit);
    }
    for (i, x) in claims.iter().enumerate() {
        let (pattern, path) = (format!("claims/{}", typ(x)), format!("claims/{i}"));
        push(
            Kind::DeleteClaim,
            pattern.clone(),
            path.clone(),
            Edit::DeleteClaim(i),
        );
        push(
            Kind::DuplicateClaim,
            pattern,
            path,
            Edit::PushClaim(x.clone()),
        );
        if typ(x) == "critical_point" {
            let other = claims.iter().find(|y| {
                typ(y) == "critical_point" && y["component"] == x["component"] && y["n"] != x["n"]
            });
            if let Some(y) = other {
                for n in [
                    x["n"].clone(),
                    Value::from(x["n"].as_u64().unwrap_or(0) + 100),
                ] {
                    let mut z = x.clone();
                    z["alpha"] = y["alpha"].clone();
                    z["beta"] = y["beta"].clone();
                    z["n"] = n;
                    push(
                        Kind::ForeignBox,
                        "claims/critical_point".into(),
                        format!("claims/{i}"),
                        Edit::PushClaim(z),
                    );
                }
            }
        }
    }
}

// ---------------------------------------------------------------- running them

#[derive(Default)]
struct Tally {
    mutants: usize,
    rejected: usize,
    explained: Vec<(String, &'static str)>,
    unexplained: Vec<String>,
}

/// The whole check: the mutated document written out, read and verified from scratch.
fn whole_report(doc: &Value) -> Option<Report> {
    let text = serde_json::to_string(doc).unwrap();
    parse_certificate(&text)
        .ok()
        .map(|c| verify_certificate(&c))
}

/// One certificate under test: its JSON, its typed form, and per chart claim its header
/// (the claim without leaves and boxes) to read a changed leaf as a chart claim does.
struct Doc {
    name: &'static str,
    value: Value,
    cert: Certificate,
    headers: Vec<Option<Value>>,
}

impl Doc {
    fn new(name: &'static str, value: Value) -> Doc {
        let cert = parse_certificate(&serde_json::to_string(&value).unwrap()).unwrap();
        let headers = value["claims"]
            .as_array()
            .map(|cs| {
                cs.iter()
                    .map(|c| {
                        (c["type"] == "chart").then(|| {
                            let mut h = c.clone();
                            h["cells"] = Value::Array(Vec::new());
                            h["double_hopf"] = Value::Array(Vec::new());
                            h
                        })
                    })
                    .collect()
            })
            .unwrap_or_default();
        Doc {
            name,
            value,
            cert,
            headers,
        }
    }
}

/// Where a mutant's change lies: in chart leaves (claim, list, position, new value), in one
/// claim that is not a degree claim (its new JSON), or elsewhere.
enum Local {
    Leaves(usize, Vec<(&'static str, usize, Value)>),
    Claim(usize, Value),
    Whole,
}

fn edit_in(v: &mut Value, edit: &Edit, rest: &[Step]) {
    match edit {
        Edit::Set(_, x) => *at_mut(v, rest) = x.clone(),
        Edit::Swap(_) => {
            if let Value::Array(b) = at_mut(v, rest) {
                b.swap(0, 1);
            }
        }
        _ => {}
    }
}

/// Splits a mutant's edit into the part of the document it changes (copying only that part).
fn locate(doc: &Doc, edit: &Edit) -> Local {
    let path = match edit {
        Edit::Set(p, _) | Edit::Swap(p) => p.as_slice(),
        _ => return Local::Whole,
    };
    let [Step::Key(c), Step::Idx(i), rest @ ..] = path else {
        return Local::Whole;
    };
    let claim = &doc.value["claims"][*i];
    if c != "claims" || rest.is_empty() || claim["type"] == "degree" {
        return Local::Whole;
    }
    if claim["type"] == "chart" {
        if let [Step::Key(f), tail @ ..] = rest {
            let list: &'static str = match f.as_str() {
                "cells" => "cells",
                "double_hopf" => "double_hopf",
                _ => "",
            };
            match (list, tail) {
                ("", _) => {}
                (l, [Step::Idx(k), sub @ ..]) => {
                    let mut v = claim[l][*k].clone();
                    edit_in(&mut v, edit, sub);
                    return Local::Leaves(*i, vec![(l, *k, v)]);
                }
                (l, []) if matches!(edit, Edit::Swap(_)) => {
                    let (a, b) = (claim[l][0].clone(), claim[l][1].clone());
                    return Local::Leaves(*i, vec![(l, 0, b), (l, 1, a)]);
                }
                _ => return Local::Whole,
            }
        }
    }
    let mut v = claim.clone();
    edit_in(&mut v, edit, rest);
    Local::Claim(*i, v)
}

/// A claim read from its JSON as a document's claim is (`None`: the document would not read).
fn read_claim(v: &Value) -> Option<Claim> {
    let c: DocumentClaim = serde_json::from_str(&serde_json::to_string(v).ok()?).ok()?;
    c.map_degree(|_| Err(())).ok()
}

/// The report of the mutated document through the incremental checker: the changed leaves or
/// the changed claim read alone (reading is field by field, so the document reads iff they
/// do), else the whole document read; then `Baseline`'s report, the one of a whole verify.
fn fast_report(doc: &Doc, base: &Baseline, edit: &Edit) -> Option<Report> {
    match locate(doc, edit) {
        Local::Leaves(i, leaves) => {
            let header = doc.headers[i].as_ref()?;
            let mut changes = Vec::new();
            for (list, k, v) in leaves {
                let mut h = header.clone();
                h[list] = Value::Array(vec![v]);
                let Claim::Chart(mut c) = read_claim(&h)? else {
                    return None;
                };
                changes.push(match list {
                    "cells" => LeafChange::Cell(k, c.cells.pop()?),
                    _ => LeafChange::DoubleHopf(k, c.double_hopf.pop()?),
                });
            }
            Some(base.verify_with_leaves(i, &changes))
        }
        Local::Claim(i, v) => {
            let mut cert = doc.cert.clone();
            cert.claims[i] = read_claim(&v)?;
            Some(base.verify_changed(&cert))
        }
        Local::Whole => {
            let text = serde_json::to_string(&edit.apply(&doc.value)).unwrap();
            let cert = parse_certificate(&text).ok()?;
            Some(base.verify_changed(&cert))
        }
    }
}

/// Which mutants are verified.
#[derive(Clone, Copy, PartialEq)]
enum Sample {
    /// Every mutant of every leaf.
    All,
    /// Every field pattern × mutation kind once (over all certificates).
    Patterns,
    /// A deterministic stride through `Patterns` of at most this many mutants.
    AtMost(usize),
}

/// The suite's sample: `HOPFCERT_MUTATION=patterns` (the default: every field pattern × kind,
/// ~1,000 mutants), `=all` for every mutant (the committed charts included), a number for a
/// deterministic stride of that size.
fn sample_from_env() -> Sample {
    match std::env::var("HOPFCERT_MUTATION").as_deref() {
        Ok("all") => Sample::All,
        Ok("patterns") => Sample::Patterns,
        Ok(n) => Sample::AtMost(
            n.parse()
                .expect("HOPFCERT_MUTATION: all, patterns or a number"),
        ),
        Err(_) => Sample::Patterns,
    }
}

/// `HOPFCERT_MUTATION_SHARD=I/N`: this process checks the chosen mutants whose position in
/// the fixed order is I − 1 mod N (N processes with I = 1..N check each mutant once).
fn shard_from_env() -> (usize, usize) {
    let Ok(s) = std::env::var("HOPFCERT_MUTATION_SHARD") else {
        return (0, 1);
    };
    let parsed = s
        .split_once('/')
        .and_then(|(i, n)| Some((i.parse::<usize>().ok()?, n.parse::<usize>().ok()?)));
    match parsed {
        Some((i, n)) if 1 <= i && i <= n => (i - 1, n),
        _ => panic!("HOPFCERT_MUTATION_SHARD {s:?}: expected I/N with 1 ≤ I ≤ N"),
    }
}

/// The mutants of `docs` chosen by `sample`, in a fixed order, with the index of their document.
fn chosen(docs: &[Doc], sample: Sample) -> Vec<(usize, Mutant)> {
    let mut seen: HashSet<(String, Kind)> = HashSet::new();
    let mut out = Vec::new();
    for (k, d) in docs.iter().enumerate() {
        for m in mutants(d.name, &d.value) {
            if sample == Sample::All || seen.insert((m.pattern.clone(), m.kind)) {
                out.push((k, m));
            }
        }
    }
    if let Sample::AtMost(n) = sample {
        let stride = out.len().div_ceil(n.max(1)).max(1);
        out = out.into_iter().step_by(stride).collect();
    }
    out
}

fn documents(sample: Sample) -> Vec<Doc> {
    let mut docs = committed();
    docs.extend(generated());
    if sample == Sample::All {
        docs.extend(committed_charts());
    }
    docs.into_iter().map(|(n, v)| Doc::new(n, v)).collect()
}

fn run(sample: Sample, (shard, shards): (usize, usize)) -> Tally {
    let docs = documents(sample);
    let bases: Vec<Baseline> = docs.iter().map(|d| Baseline::new(&d.cert)).collect();
    for (d, b) in docs.iter().zip(&bases) {
        assert!(b.report().ok(), "{} does not verify unmutated", d.name);
    }
    let mut tally = Tally::default();
    let started = std::time::Instant::now();
    let all = chosen(&docs, sample);
    let total = all.len();
    for (pos, (k, m)) in all.into_iter().enumerate() {
        if pos % shards != shard {
            continue;
        }
        tally.mutants += 1;
        if tally.mutants % 20_000 == 0 {
            eprintln!(
                "mutation: {} of ~{} mutants, {:.0} s",
                tally.mutants,
                total / shards,
                started.elapsed().as_secs_f64()
            );
        }
        if !fast_report(&docs[k], &bases[k], &m.edit).is_some_and(|r| r.ok()) {
            tally.rejected += 1;
            continue;
        }
        let what = format!("{}: {:?} at {} ({})", m.cert, m.kind, m.path, m.pattern);
        match explain(&m) {
            Some(rule) => tally.explained.push((what, rule)),
            None => tally.unexplained.push(what),
        }
    }
    tally
}

fn report(t: &Tally) {
    println!(
        "mutants: {}, rejected: {}, accepted with a reason: {}, accepted unexplained: {}",
        t.mutants,
        t.rejected,
        t.explained.len(),
        t.unexplained.len()
    );
    let mut rules: Vec<&str> = t.explained.iter().map(|e| e.1).collect();
    rules.sort_unstable();
    rules.dedup();
    for r in rules {
        let n = t.explained.iter().filter(|e| e.1 == r).count();
        println!("  {n:5} accepted: {r}");
    }
    for u in &t.unexplained {
        println!("  UNEXPLAINED: {u}");
    }
    assert!(
        t.unexplained.is_empty(),
        "{} accepted mutants without a reason (possibly false statements):\n{}",
        t.unexplained.len(),
        t.unexplained.join("\n")
    );
}

/// A deterministic sample of the field patterns × mutation kinds (all of them, or every mutant,
/// through `HOPFCERT_MUTATION`, a share of them through `HOPFCERT_MUTATION_SHARD`): 0 accepted
/// false statements.
#[test]
fn no_mutant_is_an_accepted_false_statement() {
    let sample = sample_from_env();
    let t = run(sample, shard_from_env());
    let least = if sample == Sample::Patterns { 500 } else { 1 };
    assert!(t.mutants >= least, "only {} mutants", t.mutants);
    assert!(t.rejected * 2 > t.mutants, "most mutants must be rejected");
    report(&t);
}

/// Every mutant of every leaf (slow: `cargo test --release --test mutation -- --ignored`).
#[test]
#[ignore]
fn every_mutant() {
    report(&run(Sample::All, shard_from_env()));
}

/// Whether each claim and each document-wide check passed (`None`: the document does not read).
fn verdicts(r: &Option<Report>) -> Option<(Vec<bool>, Vec<String>)> {
    r.as_ref().map(|r| {
        let claims = r.outcomes.iter().map(|o| o.result.is_ok()).collect();
        (claims, r.errors.clone())
    })
}

/// The incremental checker the mutation run uses says what a whole read-and-verify says, claim
/// by claim and error by error, on a stride of the pattern mutants (a third of them rejected
/// for reasons in other claims than the changed one would show up as a difference).
#[test]
fn incremental_check_is_the_whole_check() {
    let docs = documents(Sample::Patterns);
    let bases: Vec<Baseline> = docs.iter().map(|d| Baseline::new(&d.cert)).collect();
    let sample = chosen(&docs, Sample::AtMost(150));
    let (mut same, mut rejected) = (0, 0);
    for (k, m) in &sample {
        let whole = whole_report(&m.edit.apply(&docs[*k].value));
        let fast = fast_report(&docs[*k], &bases[*k], &m.edit);
        assert_eq!(
            verdicts(&fast),
            verdicts(&whole),
            "{}: {:?} at {}",
            m.cert,
            m.kind,
            m.path
        );
        same += 1;
        rejected += usize::from(!whole.is_some_and(|r| r.ok()));
    }
    assert!(
        same >= 100 && rejected * 2 > same,
        "{same} mutants, {rejected} rejected"
    );
}
