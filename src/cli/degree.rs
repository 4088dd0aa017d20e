//! `hopfcert degree basic|twisted --group SPEC --irrep K [--fold L] [--json]`.

use super::*;
use crate::degree::report::GroupDegrees;
use serde_json::json;

/// Runs the command; returns the exit code.
pub fn run(args: DegreeCommand) -> i32 {
    match args {
        DegreeCommand::Basic(a) => basic(&a),
        DegreeCommand::Twisted(a) => twisted(&a),
    }
}

fn load(a: &DegreeArgs) -> Result<GroupDegrees, i32> {
    let g = GroupDegrees::from_spec(&a.group).map_err(bad_input)?;
    let n = g.characters.characters.len();
    if a.irrep >= n {
        return Err(bad_input(format!(
            "--irrep {}: the group {} has {n} irreducible characters, indexed 0..{} as `group characters` prints them",
            a.irrep,
            a.group,
            n - 1
        )));
    }
    Ok(g)
}

fn char_type(g: &GroupDegrees, k: usize) -> &'static str {
    g.characters.characters[k].char_type().name()
}

fn basic(a: &DegreeArgs) -> i32 {
    let g = match load(a) {
        Ok(g) => g,
        Err(c) => return c,
    };
    let d = match g.basic(a.irrep) {
        Ok(d) => d,
        Err(e) => return internal(e),
    };
    let terms = g.basic_terms_json(&d);
    if a.json {
        let doc = json!({
            "group": g.group_json(),
            "irrep": a.irrep,
            "type": char_type(&g, a.irrep),
            "terms": terms,
        });
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    println!(
        "basic degree of irreducible {} ({} type, dimension {}) of {} (order {}) in A(Γ):",
        a.irrep,
        char_type(&g, a.irrep),
        g.characters.characters[a.irrep].degree,
        a.group,
        g.group.order()
    );
    println!(
        "  deg_V = {}",
        format_sum(terms.iter().map(|t| (
            t["coeff"].as_i64().unwrap_or(0),
            t["name"].as_str().unwrap_or("").to_string()
        )))
    );
    EXIT_OK
}

fn twisted(a: &DegreeArgs) -> i32 {
    let g = match load(a) {
        Ok(g) => g,
        Err(c) => return c,
    };
    if a.fold == 0 {
        return bad_input("--fold must be at least 1");
    }
    let d = match g.twisted(a.irrep, a.fold) {
        Ok(d) => d,
        Err(e) => return internal(e),
    };
    let maximal = g.maximal_terms(&d);
    let mut terms = g.twisted_terms_json(&d);
    for t in terms.iter_mut() {
        let idx = t["twisted_class"].as_u64().unwrap_or(0) as usize;
        t["maximal"] = json!(maximal.contains(&idx));
    }
    if a.json {
        let doc = json!({
            "group": g.group_json(),
            "irrep": a.irrep,
            "fold": a.fold,
            "type": char_type(&g, a.irrep),
            "terms": terms,
            "conventions": {
                "twisted_class": "H^{theta,l} = {(h, z) : theta(h) = z^l}; theta lists k with theta(g) = exp(2 pi i k/m) on the listed generators, m = image_order",
                "representation": "V_{l,chi} = U_l (x) V_chi, (g, z) acts by z^l rho(g); coefficients n_H = [dim_C V^H - sum n_K n(H,K)|W(K)/S^1|]/|W(H)/S^1| with dim_C the complex dimension",
                "name": "Z_{ml}^{Z_l} x^{ker theta} H (amalgamated notation); [k] separates classes the notation alone does not"
            }
        });
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    println!(
        "twisted basic degree of V_{{{},{}}} = U_{} ⊗ V_χ{} ({} type, dimension {}) of {} × S¹ (|Γ| = {}) in A₁ᵗ:",
        a.fold,
        a.irrep,
        a.fold,
        a.irrep,
        char_type(&g, a.irrep),
        g.characters.characters[a.irrep].degree,
        a.group,
        g.group.order()
    );
    println!(
        "  deg = {}",
        format_sum(terms.iter().map(|t| (
            t["coeff"].as_i64().unwrap_or(0),
            t["name"].as_str().unwrap_or("").to_string()
        )))
    );
    println!();
    println!(
        "{:>6}  {:>5} {:>3} {:>8}  {:<9} name",
        "coeff", "|H|", "m", "|W/S¹|", "maximal"
    );
    for t in &terms {
        println!(
            "{:>6}  {:>5} {:>3} {:>8}  {:<9} {}",
            t["coeff"].as_i64().unwrap_or(0),
            t["order"].as_u64().unwrap_or(0),
            t["image_order"].as_u64().unwrap_or(0),
            t["weyl_order_over_s1"].as_u64().unwrap_or(0),
            if t["maximal"].as_bool() == Some(true) {
                "yes"
            } else {
                ""
            },
            t["name"].as_str().unwrap_or("")
        );
    }
    EXIT_OK
}

fn internal(e: crate::degree::DegreeError) -> i32 {
    match e {
        crate::degree::DegreeError::Input(m) => bad_input(m),
        other => {
            eprintln!("hopfcert: error: the degree could not be computed: {other}");
            EXIT_NOT_CERTIFIED
        }
    }
}

/// "a (H) + b (K) − …" with unit coefficients left implicit.
pub fn format_sum(terms: impl Iterator<Item = (i64, String)>) -> String {
    let mut s = String::new();
    for (c, name) in terms {
        let sign = if c < 0 { "−" } else { "+" };
        let mag = c.unsigned_abs();
        let coef = if mag == 1 {
            String::new()
        } else {
            format!("{mag}·")
        };
        if s.is_empty() {
            if c < 0 {
                s.push('−');
            }
        } else {
            s.push_str(&format!(" {sign} "));
        }
        s.push_str(&format!("{coef}({name})"));
    }
    if s.is_empty() {
        s.push('0');
    }
    s
}
