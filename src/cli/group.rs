//! `hopfcert group subgroups|characters --group SPEC [--json]`.

use super::*;
use hopfcert::groups::{parse_group_spec, CharacterTable, Lattice, PermGroup};
use serde_json::{json, Value};

/// `println!` that ignores a closed standard output (e.g. piped into `head`).
macro_rules! outln {
    () => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout());
    }};
    ($($t:tt)+) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)+);
    }};
}

/// Runs the command; returns the exit code.
pub fn run(args: GroupCommand) -> i32 {
    match args {
        GroupCommand::Subgroups(a) => subgroups(&a),
        GroupCommand::Characters(a) => characters(&a),
    }
}

fn load(a: &GroupArgs) -> Result<PermGroup, i32> {
    parse_group_spec(&a.group).map_err(|e| bad_input(format!("--group {}: {e}", a.group)))
}

fn group_json(g: &PermGroup, spec: &str) -> Value {
    json!({
        "spec": spec,
        "degree": g.degree(),
        "order": g.order(),
        "generators": g.generators().iter().map(|p| p.to_string()).collect::<Vec<_>>(),
    })
}

/// The JSON document of `group subgroups` (contract §3 plus class sizes, the subconjugacy
/// order, n(L,H) and the table of marks; indices are 0-based positions in `classes`).
pub fn subgroups_json(g: &PermGroup, lat: &Lattice, spec: &str) -> Value {
    let hasse = lat.hasse();
    let classes: Vec<Value> = lat
        .classes
        .iter()
        .enumerate()
        .map(|(k, c)| {
            json!({
                "index": k,
                "order": c.order,
                "generators": c.generators.iter().map(|&x| g.element(x).to_string()).collect::<Vec<_>>(),
                "normalizer_order": c.normalizer_order,
                "weyl_order": c.weyl_order,
                "class_size": c.class_size,
                "maximal_subclasses": hasse[k],
            })
        })
        .collect();
    let mut doc = json!({
        "group": group_json(g, spec),
        "order": g.order(),
        "class_count": lat.len(),
        "subgroup_count": lat.subgroup_count(),
        "classes": classes,
        "conventions": {
            "classes": "sorted by order, then by the sorted element list of the representative (the conjugate with the lexicographically least sorted element list); 0 is the trivial subgroup, the last is the group",
            "nLH": "nLH[l][h] = n(L,H) = number of subgroups in the class of H containing the representative L",
            "table_of_marks": "table_of_marks[l][h] = |(G/H)^L| = n(L,H)|W(H)| (row = acting subgroup)",
            "sparse": "above 400 classes, nLH and table_of_marks are replaced by nLH_and_marks_sparse: [l, h, n(L,H), m(L,H)] for every non-zero entry",
        },
    });
    if lat.len() <= DENSE_LIMIT {
        doc["nLH"] = json!(lat.nlh);
        doc["table_of_marks"] = json!(lat.table_of_marks());
    } else {
        // large lattices: only the non-zero entries, as [l, h, n(L,H), m(L,H)]
        let mut sparse = Vec::new();
        for l in 0..lat.len() {
            for h in 0..lat.len() {
                if lat.n(l, h) > 0 {
                    sparse.push(json!([l, h, lat.n(l, h), lat.mark(l, h)]));
                }
            }
        }
        doc["nLH_and_marks_sparse"] = json!(sparse);
    }
    doc
}

/// `group subgroups` refuses groups with more subgroups than this.
const MAX_SUBGROUPS: usize = 100_000;

/// Above this many classes, `nLH` and the marks are written sparsely.
const DENSE_LIMIT: usize = 400;

fn subgroups(a: &GroupArgs) -> i32 {
    let g = match load(a) {
        Ok(g) => g,
        Err(c) => return c,
    };
    let lat = match Lattice::with_limit(&g, MAX_SUBGROUPS) {
        Ok(l) => l,
        Err(e) => return bad_input(format!("--group {}: {e}", a.group)),
    };
    if a.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&subgroups_json(&g, &lat, &a.group)).unwrap()
        );
        return EXIT_OK;
    }
    outln!(
        "group {} of order {} on {} points: {} conjugacy classes of subgroups, {} subgroups",
        a.group,
        g.order(),
        g.degree(),
        lat.len(),
        lat.subgroup_count()
    );
    outln!();
    outln!(
        "{:>4} {:>6} {:>6} {:>6} {:>6}  generators",
        "#",
        "|H|",
        "|N(H)|",
        "|W(H)|",
        "conj"
    );
    for (k, c) in lat.classes.iter().enumerate() {
        let gens: Vec<String> = c
            .generators
            .iter()
            .map(|&x| g.element(x).to_string())
            .collect();
        let gens = if gens.is_empty() {
            "()".to_string()
        } else {
            gens.join(", ")
        };
        outln!(
            "{:>4} {:>6} {:>6} {:>6} {:>6}  {}",
            k,
            c.order,
            c.normalizer_order,
            c.weyl_order,
            c.class_size,
            gens
        );
    }
    if lat.len() <= 40 {
        outln!();
        outln!("table of marks m(L, H) = |(G/H)^L| (row L, column H):");
        for (l, row) in lat.table_of_marks().iter().enumerate() {
            let cells: Vec<String> = row
                .iter()
                .map(|&m| if m == 0 { ".".into() } else { m.to_string() })
                .collect();
            outln!("{:>4}: {}", l, cells.join(" "));
        }
    }
    EXIT_OK
}

/// The JSON document of `group characters` (contract §3 plus element orders, type, conjugate
/// and the real irreducibles; indices are 0-based).
pub fn characters_json(g: &PermGroup, t: &CharacterTable, spec: &str) -> Value {
    let classes: Vec<Value> = (0..t.classes.len())
        .map(|k| {
            json!({
                "index": k,
                "representative": g.element(t.classes.reps[k]).to_string(),
                "size": t.classes.size(k),
                "element_order": t.classes.orders[k],
            })
        })
        .collect();
    let mut memo: std::collections::HashMap<hopfcert::groups::Cyclotomic, (String, Value)> =
        std::collections::HashMap::new();
    let mut show = |v: &hopfcert::groups::Cyclotomic| -> (String, Value) {
        memo.entry(v.clone())
            .or_insert_with(|| {
                let (re, im) = v.to_f64();
                (v.to_gap_string(), json!([re, im]))
            })
            .clone()
    };
    let chars: Vec<Value> = t
        .characters
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let shown: Vec<(String, Value)> = c.values.iter().map(&mut show).collect();
            json!({
                "index": k,
                "degree": c.degree,
                "values": shown.iter().map(|x| x.0.clone()).collect::<Vec<_>>(),
                "values_float": shown.iter().map(|x| x.1.clone()).collect::<Vec<_>>(),
                "indicator": c.indicator,
                "type": c.char_type().name(),
                "conjugate": c.conjugate,
            })
        })
        .collect();
    let real: Vec<Value> = t
        .real_irreps()
        .iter()
        .map(|w| {
            json!({
                "irrep": w.irrep,
                "type": w.kind.name(),
                "dim": w.dim,
                "character": w.character.iter().map(|v| v.to_gap_string()).collect::<Vec<_>>(),
            })
        })
        .collect();
    json!({
        "group": group_json(g, spec),
        "order": g.order(),
        "classes": classes,
        "characters": chars,
        "real_irreps": real,
        "conventions": {
            "classes": "by element order, then class size, then least element (lexicographic on images); representative = least element",
            "characters": "trivial first, then by degree, then by the value lists in class order under GAP's order of cyclotomics; --irrep K is the index here",
            "values": "exact, GAP notation, E(n) = exp(2 pi i/n); verified by row and column orthogonality",
            "real_irreps": "real type: chi; complex type: chi + conj(chi) (listed under the smaller index); quaternionic: 2 chi",
        },
    })
}

fn characters(a: &GroupArgs) -> i32 {
    let g = match load(a) {
        Ok(g) => g,
        Err(c) => return c,
    };
    let t = match CharacterTable::new(&g) {
        Ok(t) => t,
        Err(e @ hopfcert::groups::GroupError::TableTooLarge { .. }) => {
            return bad_input(format!("--group {}: {e}", a.group))
        }
        Err(e) => {
            eprintln!("hopfcert: error: {e}");
            return EXIT_NOT_CERTIFIED;
        }
    };
    if a.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&characters_json(&g, &t, &a.group)).unwrap()
        );
        return EXIT_OK;
    }
    outln!(
        "group {} of order {}: {} classes, character table (exact, verified by orthogonality)",
        a.group,
        g.order(),
        t.classes.len()
    );
    outln!();
    outln!("classes:");
    for k in 0..t.classes.len() {
        outln!(
            "  c{k}: order {:>3}, size {:>5}, representative {}",
            t.classes.orders[k],
            t.classes.size(k),
            g.element(t.classes.reps[k])
        );
    }
    outln!();
    let strs: Vec<Vec<String>> = t
        .characters
        .iter()
        .map(|c| c.values.iter().map(|v| v.to_gap_string()).collect())
        .collect();
    let width: Vec<usize> = (0..t.classes.len())
        .map(|j| {
            strs.iter()
                .map(|r| r[j].chars().count())
                .max()
                .unwrap_or(1)
                .max(format!("c{j}").len())
        })
        .collect();
    let mut head = format!("{:>6} {:>4}", "", "ind");
    for (j, w) in width.iter().enumerate() {
        head.push_str(&format!("  {:>w$}", format!("c{j}"), w = w));
    }
    outln!("{head}");
    for (k, c) in t.characters.iter().enumerate() {
        let ind = match c.indicator {
            1 => "+",
            0 => "o",
            _ => "-",
        };
        let mut line = format!("{:>6} {:>4}", format!("X.{k}"), ind);
        for (j, w) in width.iter().enumerate() {
            line.push_str(&format!("  {:>w$}", strs[k][j], w = w));
        }
        outln!("{line}");
    }
    outln!();
    outln!("ind: Frobenius-Schur indicator (+ real, o complex, - quaternionic)");
    EXIT_OK
}
