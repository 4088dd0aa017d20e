//! `hopfcert degree basic|twisted --group SPEC --irrep K [--fold L] [--json]` and
//! `hopfcert degree classify [MODEL] (--component NAME --n N | --alpha A --crossing NAME:K:T …)`.

use super::*;
use hopfcert::degree::report::GroupDegrees;
use serde_json::json;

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
pub fn run(args: DegreeCommand) -> i32 {
    match args {
        DegreeCommand::Basic(a) => basic(&a),
        DegreeCommand::Twisted(a) => twisted(&a),
        DegreeCommand::Classify(a) => classify(&a),
    }
}

/// Parses `NAME:K:T`.
fn parse_crossing(s: &str) -> Result<(String, u32, i64), String> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(format!(
            "--crossing {s}: expected NAME:K:T (component, mode k ≥ 1, crossing number)"
        ));
    }
    let k: u32 = parts[1]
        .parse()
        .ok()
        .filter(|&k| k >= 1)
        .ok_or_else(|| format!("--crossing {s}: the mode K must be an integer ≥ 1"))?;
    let t: i64 = parts[2]
        .parse()
        .map_err(|_| format!("--crossing {s}: the crossing number T must be an integer"))?;
    Ok((parts[0].to_string(), k, t))
}

fn parse_alpha(s: &str) -> Result<(rug::Rational, rug::Rational), String> {
    use hopfcert::model::number::parse_exact;
    let (lo, hi) = match s.split_once(',') {
        Some((a, b)) => (a, b),
        None => (s, s),
    };
    let lo = parse_exact(lo).map_err(|e| format!("--alpha {s}: {e}"))?;
    let hi = parse_exact(hi).map_err(|e| format!("--alpha {s}: {e}"))?;
    if lo > hi || lo < 0 {
        return Err(format!("--alpha {s}: need 0 ≤ LO ≤ HI"));
    }
    Ok((lo, hi))
}

fn classify(a: &ClassifyArgs) -> i32 {
    use hopfcert::degree::classify::SymmetricSystem;
    let model = match hopfcert::model::load_or_default(a.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return bad_input(e),
    };
    let Some(net) = model.network.as_ref() else {
        return bad_input(format!(
            "model {}: the classification needs a [network] (the symmetry of the agents)",
            model.name
        ));
    };
    if a.kappa == 0 {
        return bad_input("--kappa must be at least 1");
    }
    let sys = match SymmetricSystem::new(net.agents, &net.generators) {
        Ok(s) => s,
        Err(e) => return internal(e),
    };
    match &a.component {
        Some(name) => classify_certified(a, &model, &sys, name, a.n.unwrap_or(0)),
        None => classify_by_hand(a, &model, &sys),
    }
}

/// `--component NAME --n N`: certify the point, its resonances and crossings, then classify.
fn classify_certified(
    a: &ClassifyArgs,
    model: &hopfcert::model::Model,
    sys: &hopfcert::degree::classify::SymmetricSystem,
    name: &str,
    n: usize,
) -> i32 {
    use hopfcert::spectrum::report::{certify_component, Options};
    use hopfcert::spectrum::resonance::resonances;
    let comp = match model.component(name) {
        Ok(c) => c.clone(),
        Err(e) => return bad_input(format!("--component: {e}")),
    };
    if n == 0 {
        return bad_input(
            "--n must be at least 1 (critical points are numbered from 1 by increasing β)",
        );
    }
    if n > 100_000 {
        return bad_input(format!("--n {n} is too large (at most 100000)"));
    }
    let opts = Options {
        digits: None,
        crossing: true,
    };
    let run = match certify_component(model, &comp, hopfcert::spectrum::Range::Count(n), &opts) {
        Ok(r) => r,
        Err(e @ hopfcert::spectrum::CriticalError::BadRequest(_)) => return bad_input(e),
        Err(e) => {
            eprintln!("hopfcert: component {}: {e}", comp.name);
            return EXIT_NOT_CERTIFIED;
        }
    };
    let Some(point) = run.points.iter().find(|p| p.n == n).cloned() else {
        eprintln!(
            "hopfcert: not certified: component {} has only {} critical point(s) with β ≤ {}",
            comp.name,
            run.points.len(),
            run.completeness.beta_max
        );
        return EXIT_NOT_CERTIFIED;
    };
    if point.crossing.is_none() {
        let why: Vec<&str> = run
            .problems
            .iter()
            .filter(|(k, _)| *k == n)
            .map(|(_, w)| w.as_str())
            .collect();
        eprintln!(
            "hopfcert: not certified: the crossing at {} n = {n} is not certified: {}",
            comp.name,
            why.join("; ")
        );
        return EXIT_NOT_CERTIFIED;
    }
    let res = match resonances(model, &point, std::slice::from_ref(&run)) {
        Ok(r) => r,
        Err(e) => {
            eprintln!(
                "hopfcert: not certified: resonances at {} n = {n}: {e}",
                comp.name
            );
            return EXIT_NOT_CERTIFIED;
        }
    };
    if !res.certified() {
        for p in res.problems() {
            eprintln!("hopfcert: not certified: resonance {p}");
        }
        return EXIT_NOT_CERTIFIED;
    }
    let given = res.crossings();
    let cp = match hopfcert::degree::claim::crossings_of(model, sys, &point.alpha, &given) {
        Ok(c) => c,
        Err(e) => return internal(e),
    };
    let cl = match sys.classify(&cp, a.kappa) {
        Ok(c) => c,
        Err(e) => return internal(e),
    };
    let alpha_text = format!("[{}, {}]", point.alpha[0], point.alpha[1]);
    if a.json {
        let doc = json!({
            "model": model.name,
            "group": sys.degrees.group_json(),
            "critical_point": point,
            "alpha": point.alpha,
            "kappa": a.kappa,
            "resonances": res,
            "components": cp.components,
            "classification": cl,
        });
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    outln!(
        "critical point {} n = {n}: α₀ ∈ {alpha_text}, β₀ ∈ [{}, {}], crossing number {}",
        comp.name,
        point.beta[0],
        point.beta[1],
        point
            .crossing
            .as_ref()
            .map(|x| x.crossing_number)
            .unwrap_or(0)
    );
    for (c, b, k) in &res.bounds {
        let hits: Vec<String> = res
            .modes
            .iter()
            .filter(|m| m.component == *c)
            .filter_map(|m| match m.status {
                hopfcert::spectrum::resonance::ModeStatus::Matched { n, t } => {
                    Some(format!("k = {} matches {c} n = {n} (t = {t})", m.k))
                }
                _ => None,
            })
            .collect();
        outln!(
            "  resonances on {c}: |λ| < {b} for Re λ ≥ 0, modes k ≤ {k} checked; {}",
            if hits.is_empty() {
                "all excluded".to_string()
            } else {
                hits.join(", ")
            }
        );
    }
    print_classification(model, sys, &cp, &cl, &alpha_text);
    EXIT_OK
}

/// `--alpha A --crossing NAME:K:T …`: crossing numbers given by hand.
fn classify_by_hand(
    a: &ClassifyArgs,
    model: &hopfcert::model::Model,
    sys: &hopfcert::degree::classify::SymmetricSystem,
) -> i32 {
    use hopfcert::degree::invariant::{zero_mode_sign, ComponentCrossings, CriticalPointCrossings};
    let Some(alpha) = a.alpha.as_deref() else {
        return bad_input("give --component NAME --n N, or --alpha A with --crossing NAME:K:T");
    };
    let (alo, ahi) = match parse_alpha(alpha) {
        Ok(x) => x,
        Err(e) => return bad_input(e),
    };
    let mut given = Vec::new();
    for c in &a.crossings {
        match parse_crossing(c) {
            Ok(x) => given.push(x),
            Err(e) => return bad_input(e),
        }
    }
    for (name, _, _) in &given {
        if let Err(e) = model.component(name) {
            return bad_input(format!("--crossing: {e}"));
        }
    }
    let mut comps = Vec::new();
    for c in &model.components {
        let k: Option<usize> = c.name.strip_prefix('V').and_then(|s| s.parse().ok());
        let Some(irrep) = k.and_then(|k| sys.antipodal_irrep.get(k).copied()) else {
            return bad_input(format!(
                "component {} is not named V<k> after an irreducible of Γ0",
                c.name
            ));
        };
        let f = model.charfn(c);
        comps.push(ComponentCrossings {
            component: c.name.clone(),
            irrep,
            multiplicity: c.multiplicity as u32,
            zero_mode: zero_mode_sign(&f, &alo, &ahi),
            crossings: given
                .iter()
                .filter(|(n, _, _)| *n == c.name)
                .map(|(_, k, t)| (*k, *t))
                .collect(),
        });
    }
    let cp = CriticalPointCrossings { components: comps };
    let cl = match sys.classify(&cp, a.kappa) {
        Ok(c) => c,
        Err(e) => return internal(e),
    };
    if a.json {
        let doc = json!({
            "model": model.name,
            "group": sys.degrees.group_json(),
            "alpha": alpha,
            "kappa": a.kappa,
            "components": cp.components,
            "classification": cl,
        });
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    print_classification(model, sys, &cp, &cl, alpha);
    EXIT_OK
}

/// The human text of a classification: ω_G, the reduced invariant, orbit types and patterns.
pub fn classification_text(
    model: &hopfcert::model::Model,
    sys: &hopfcert::degree::classify::SymmetricSystem,
    cp: &hopfcert::degree::invariant::CriticalPointCrossings,
    cl: &hopfcert::degree::classify::Classification,
    alpha: &str,
) -> String {
    let mut out = format!(
        "model {}: Γ = Γ0 × Z2 of order {}, α₀ = {}\n",
        model.name,
        sys.degrees.group.order(),
        alpha
    );
    for c in &cp.components {
        out.push_str(&format!(
            "  {}: zero mode P(α₀, 0) {:?}, crossings {:?}\n",
            c.component, c.zero_mode, c.crossings
        ));
    }
    if !cl.invariant_known {
        out.push_str("ω_G is not determined (a zero-mode sign is unknown); orbit types below are those of the reduced invariant\n");
    }
    out.push_str(&format!(
        "ω_G = {}\n",
        format_sum(cl.orbit_types.iter().map(|o| (o.coeff, o.name.clone())))
    ));
    out.push_str(&format!(
        "reduced (κ = {}) = {}\n",
        cl.kappa,
        format_sum(cl.reduced_terms.iter().map(|(_, n, c)| (*c, n.clone())))
    ));
    for o in &cl.orbit_types {
        let dims: Vec<String> = o
            .fixed_dims
            .iter()
            .map(|(n, d)| format!("dim_C {n}^H = {d}"))
            .collect();
        out.push_str(&format!(
            "  {:>3} ({}){}  {}\n",
            o.coeff,
            o.name,
            if o.maximal { "  maximal" } else { "" },
            dims.join(", ")
        ));
        if let Some(p) = &o.pattern {
            out.push_str(&format!("        pattern: {}\n", p.text));
        }
    }
    out
}

fn print_classification(
    model: &hopfcert::model::Model,
    sys: &hopfcert::degree::classify::SymmetricSystem,
    cp: &hopfcert::degree::invariant::CriticalPointCrossings,
    cl: &hopfcert::degree::classify::Classification,
    alpha: &str,
) {
    use std::io::Write;
    let _ = write!(
        std::io::stdout(),
        "{}",
        classification_text(model, sys, cp, cl, alpha)
    );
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
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    outln!(
        "basic degree of irreducible {} ({} type, dimension {}) of {} (order {}) in A(Γ):",
        a.irrep,
        char_type(&g, a.irrep),
        g.characters.characters[a.irrep].degree,
        a.group,
        g.group.order()
    );
    outln!("  deg_V = {}", json_sum(&terms));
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
    let dims = g
        .engine
        .character(&g.characters, a.irrep)
        .and_then(|chi| g.engine.twisted_fixed_dims(&chi, a.fold))
        .unwrap_or_default();
    let mut terms = g.twisted_terms_json(&d);
    for t in terms.iter_mut() {
        let idx = t["twisted_class"].as_u64().unwrap_or(0) as usize;
        t["maximal"] = json!(maximal.contains(&idx));
        if let Some(dc) = dims.get(idx) {
            t["dim_C_fixed"] = json!(dc);
        }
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
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
        return EXIT_OK;
    }
    outln!(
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
    outln!("  deg = {}", json_sum(&terms));
    outln!();
    outln!(
        "{:>6}  {:>5} {:>3} {:>8}  {:<9} name",
        "coeff",
        "|H|",
        "m",
        "|W/S¹|",
        "maximal"
    );
    for t in &terms {
        outln!(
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

fn internal(e: hopfcert::degree::DegreeError) -> i32 {
    match e {
        hopfcert::degree::DegreeError::Input(m) => bad_input(m),
        other => {
            eprintln!("hopfcert: error: the degree could not be computed: {other}");
            EXIT_NOT_CERTIFIED
        }
    }
}

/// [`format_sum`] of degree terms as JSON objects {"coeff", "name"}.
fn json_sum(terms: &[serde_json::Value]) -> String {
    format_sum(terms.iter().map(|t| {
        (
            t["coeff"].as_i64().unwrap_or(0),
            t["name"].as_str().unwrap_or("").to_string(),
        )
    }))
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
