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

use hopfcert::verify::{parse_certificate, verify_certificate};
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
    ];
    let in_field = |f: &str| p.split('/').any(|s| s == f);
    match m.kind {
        LoOut | HiOut if enclosure.iter().any(|f| in_field(f)) && !p.starts_with("critical_points") => {
            Some("widened enclosure: the true value is still inside")
        }
        DecUp | DecDown | IntPlus | IntMinus | LoIn | HiIn | LoOut | HiOut
            if p.contains("root_count/edges/") =>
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

/// A small `certify global` and `certify tail` certificate of the embedded UAV model, written
/// by the binary (generic: whatever claims those commands write today).
fn generated() -> Vec<(&'static str, Value)> {
    let model = common::root("examples/uav_octahedron.toml");
    let mut out = Vec::new();
    for (name, args) in [
        (
            "uav_global",
            vec!["certify", "global", &model, "--alpha-max", "50"],
        ),
        (
            "uav_tail_V2",
            vec!["certify", "tail", &model, "--component", "V2"],
        ),
    ] {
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

fn accepted(doc: &Value) -> bool {
    let text = serde_json::to_string(doc).unwrap();
    match parse_certificate(&text) {
        Ok(c) => verify_certificate(&c).ok(),
        Err(_) => false,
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
/// ~750 mutants, ~16 s in the debug profile), `=all` for every mutant, a number for a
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

/// The mutants of `docs` chosen by `sample`, in a fixed order, with the index of their document.
fn chosen(docs: &[(&'static str, Value)], sample: Sample) -> Vec<(usize, Mutant)> {
    let mut seen: HashSet<(String, Kind)> = HashSet::new();
    let mut out = Vec::new();
    for (k, (name, d)) in docs.iter().enumerate() {
        for m in mutants(name, d) {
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

fn run(sample: Sample) -> Tally {
    let mut docs = committed();
    docs.extend(generated());
    for (name, d) in &docs {
        assert!(accepted(d), "{name} does not verify unmutated");
    }
    let mut tally = Tally::default();
    for (k, m) in chosen(&docs, sample) {
        tally.mutants += 1;
        if !accepted(&m.edit.apply(&docs[k].1)) {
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
/// through `HOPFCERT_MUTATION`): 0 accepted false statements.
#[test]
fn no_mutant_is_an_accepted_false_statement() {
    let sample = sample_from_env();
    let t = run(sample);
    let least = if sample == Sample::Patterns { 500 } else { 1 };
    assert!(t.mutants >= least, "only {} mutants", t.mutants);
    assert!(t.rejected * 2 > t.mutants, "most mutants must be rejected");
    report(&t);
}

/// Every mutant of every leaf (slow: `cargo test --release --test mutation -- --ignored`).
#[test]
#[ignore]
fn every_mutant() {
    report(&run(Sample::All));
}
