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
fn parse_crossing(s: &str) -> Result<hopfcert::workflow::classify::GivenCrossing, String> {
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
    Ok(hopfcert::workflow::classify::GivenCrossing {
        component: parts[0].to_string(),
        k,
        t,
    })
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
    use hopfcert::workflow::classify::symmetric_system;
    let model = match hopfcert::model::load_or_default(a.model.as_deref()) {
        Ok(m) => m,
        Err(e) => return model_error(e),
    };
    if a.kappa == 0 {
        return bad_input("--kappa must be at least 1");
    }
    let sys = match symmetric_system(&model) {
        Ok(s) => s,
        Err(e) => return workflow_error(e),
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
    let pc = match hopfcert::workflow::classify::classify_at_point(model, sys, name, n, a.kappa) {
        Ok(p) => p,
        Err(e) => return workflow_error(e),
    };
    let (point, res, cp, cl) = (&pc.point, &pc.resonances, &pc.crossings, &pc.classification);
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
        point.component,
        point.beta[0],
        point.beta[1],
        point
            .crossing
            .as_ref()
            .map(|x| x.crossing_number)
            .unwrap_or(0)
    );
    outln!("{}", resonance_text(res).trim_end());
    print_classification(model, sys, cp, cl, &alpha_text);
    EXIT_OK
}

/// One line per component: the frequency bound, the modes checked, and the matched ones.
fn resonance_text(res: &hopfcert::spectrum::resonance::Resonances) -> String {
    let mut out = String::new();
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
        out.push_str(&format!(
            "  resonances on {c}: |λ| < {b} for Re λ ≥ 0, modes k ≤ {k} checked; {}\n",
            if hits.is_empty() {
                "all excluded".to_string()
            } else {
                hits.join(", ")
            }
        ));
    }
    out
}

/// `--alpha A --crossing NAME:K:T …`: crossing numbers given by hand.
fn classify_by_hand(
    a: &ClassifyArgs,
    model: &hopfcert::model::Model,
    sys: &hopfcert::degree::classify::SymmetricSystem,
) -> i32 {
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
    let (cp, cl) = match hopfcert::workflow::classify::classify_by_hand(
        model, sys, &alo, &ahi, &given, a.kappa,
    ) {
        Ok(x) => x,
        Err(e) => return workflow_error(e),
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
            "  {}: {}; {}\n",
            c.component,
            zero_mode_text(c.zero_mode),
            crossings_text(&c.crossings)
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

/// The zero-mode sign in words.
pub fn zero_mode_text(z: hopfcert::degree::invariant::ZeroModeSign) -> &'static str {
    use hopfcert::degree::invariant::ZeroModeSign;
    match z {
        ZeroModeSign::Positive => "P(α₀, 0) > 0 (zero-mode factor 1)",
        ZeroModeSign::Negative => "P(α₀, 0) < 0 (zero-mode factor deg_V)",
        ZeroModeSign::Unknown => "sign of P(α₀, 0) not decided",
    }
}

/// Crossing numbers as `t = −1 at mode k = 1, …`, or `no crossing`.
pub fn crossings_text(c: &[(u32, i64)]) -> String {
    if c.is_empty() {
        return "no crossing".into();
    }
    let parts: Vec<String> = c
        .iter()
        .map(|(k, t)| format!("crossing number t = {t:+} at mode k = {k}"))
        .collect();
    parts.join(", ")
}
