//! `hopfcert certify critical|crossing|stability|all` (the spectral stage); `roots` is in `roots_cmd.rs`.

use std::path::Path;

use super::*;
use crate::certificate::Certificate;
use crate::model::{self, Model};
use crate::spectrum::report::{certify_component, ComponentRun, Options};
use crate::spectrum::stability::{certify_stability, Stability, StabilityError};
use crate::spectrum::Range;

/// Default number of critical points per component when neither `--count` nor `--beta-max` is given.
pub const DEFAULT_COUNT: usize = 12;

/// Runs a `certify` subcommand; returns the exit code.
pub fn run(cmd: CertifyCommand) -> i32 {
    match cmd {
        CertifyCommand::Critical(a) => critical(a, false),
        CertifyCommand::Crossing(a) => critical(a, true),
        CertifyCommand::Stability(a) => stability(a),
        CertifyCommand::Roots(a) => roots_cmd::run(a),
        CertifyCommand::All(a) => all(a),
        CertifyCommand::Tail(a) => tail_cmd::run(a),
    }
}

fn load(path: Option<&Path>) -> Result<Model, i32> {
    model::load_or_default(path).map_err(bad_input)
}

/// Parses `--beta-max`/`--count` into a range.
pub fn parse_range(count: Option<usize>, beta_max: Option<&str>) -> Result<Range, String> {
    match (count, beta_max) {
        (Some(n), _) => {
            if n == 0 {
                Err("--count must be at least 1".into())
            } else {
                Ok(Range::Count(n))
            }
        }
        (None, Some(b)) => {
            let v: f64 = b
                .trim()
                .parse()
                .map_err(|_| format!("--beta-max {b:?} is not a number"))?;
            if v.is_finite() && v > 0.0 {
                Ok(Range::BetaMax(v))
            } else {
                Err(format!(
                    "--beta-max must be a positive finite number, got {b:?}"
                ))
            }
        }
        (None, None) => Ok(Range::Count(DEFAULT_COUNT)),
    }
}

/// The longest common prefix of the two decimal endpoints, followed by `…`: the digits that are
/// certain (a truncation of every point of the interval).
pub fn certain_digits(iv: &[String; 2]) -> String {
    let (a, b) = (&iv[0], &iv[1]);
    if a == b {
        return a.clone();
    }
    let n = a.chars().zip(b.chars()).take_while(|(x, y)| x == y).count();
    let p: String = a.chars().take(n).collect();
    if p.is_empty() || p == "-" {
        format!("[{a}, {b}]")
    } else {
        format!("{p}…")
    }
}

/// The human table of one component's run.
pub fn component_table(run: &ComponentRun, with_crossing: bool) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "component {} (m_j = {}): {} critical point(s), complete for 0 < β ≤ {}\n",
        run.component,
        run.multiplicity,
        run.points.len(),
        run.completeness.beta_max
    ));
    if with_crossing {
        out.push_str(&format!(
            "  {:>4}  {:<26} {:<26} {:<20} {:>4} {:>4}\n",
            "n", "beta", "alpha", "Re dλ/dα", "sign", "t"
        ));
    } else {
        out.push_str(&format!("  {:>4}  {:<26} {:<26}\n", "n", "beta", "alpha"));
    }
    for c in &run.points {
        let (b, a) = (certain_digits(&c.beta), certain_digits(&c.alpha));
        if with_crossing {
            match &c.crossing {
                Some(x) => out.push_str(&format!(
                    "  {:>4}  {:<26} {:<26} {:<20} {:>+4} {:>+4}\n",
                    c.n,
                    b,
                    a,
                    certain_digits(&x.re_dlambda_dalpha),
                    x.sign,
                    x.crossing_number
                )),
                None => out.push_str(&format!(
                    "  {:>4}  {:<26} {:<26} not certified\n",
                    c.n, b, a
                )),
            }
        } else {
            out.push_str(&format!("  {:>4}  {b:<26} {a:<26}\n", c.n));
        }
    }
    for (n, why) in &run.problems {
        out.push_str(&format!("  point {n}: {why}\n"));
    }
    out
}

/// Writes the certificate to `-o FILE` and/or standard output (`--json`); returns an exit code
/// on failure.
pub fn emit(cert: &Certificate, output: Option<&Path>, json: bool) -> Result<(), i32> {
    let text = cert.to_json();
    if let Some(path) = output {
        if let Err(e) = std::fs::write(path, format!("{text}\n")) {
            return Err(bad_input(format!("cannot write {}: {e}", path.display())));
        }
    }
    if json {
        println!("{text}");
    }
    Ok(())
}

fn critical(a: CriticalArgs, with_crossing: bool) -> i32 {
    let m = match load(a.model.as_deref()) {
        Ok(m) => m,
        Err(code) => return code,
    };
    let comp = match m.component(&a.component) {
        Ok(c) => c.clone(),
        Err(e) => return bad_input(e),
    };
    let range = match parse_range(a.count, a.beta_max.as_deref()) {
        Ok(r) => r,
        Err(e) => return bad_input(e),
    };
    if let Some(d) = a.digits {
        if d == 0 || d > 2000 {
            return bad_input(format!("--digits must be between 1 and 2000, got {d}"));
        }
    }
    let opts = Options {
        digits: a.digits,
        crossing: with_crossing,
    };
    let run = match certify_component(&m, &comp, range, &opts) {
        Ok(r) => r,
        Err(e @ crate::spectrum::CriticalError::BadRequest(_)) => return bad_input(e),
        Err(e) => {
            eprintln!("hopfcert: component {}: {e}", comp.name);
            return EXIT_NOT_CERTIFIED;
        }
    };
    let mut cert = Certificate::new(&m);
    run.add_to(&mut cert);
    cert.summary.insert(
        "complete_up_to_beta".into(),
        serde_json::Value::String(run.completeness.beta_max.clone()),
    );
    if let Err(code) = emit(&cert, a.output.as_deref(), a.json) {
        return code;
    }
    if !a.json {
        println!("model {}", m.name);
        print!("{}", component_table(&run, with_crossing));
    }
    let short = matches!(range, Range::Count(n) if run.points.len() < n);
    if short {
        eprintln!(
            "hopfcert: only {} critical point(s) of {} exist with β ≤ {} (searched range)",
            run.points.len(),
            comp.name,
            run.completeness.beta_max
        );
    }
    if run.problems.is_empty() && !short {
        EXIT_OK
    } else {
        EXIT_NOT_CERTIFIED
    }
}

/// Default certificate path of `certify all`.
pub const DEFAULT_CERTIFICATE: &str = "hopfcert-certificate.json";

/// Adds every component's critical set, and the stability proof when there is one, to `cert`.
fn add_runs(cert: &mut Certificate, runs: &[ComponentRun]) {
    let mut by = serde_json::Map::new();
    let mut min: Option<(f64, String)> = None;
    for run in runs {
        run.add_to(cert);
        by.insert(
            run.component.clone(),
            serde_json::Value::String(run.completeness.beta_max.clone()),
        );
        if min
            .as_ref()
            .is_none_or(|(b, _)| run.set.complete_up_to < *b)
        {
            min = Some((run.set.complete_up_to, run.completeness.beta_max.clone()));
        }
    }
    if let Some((_, b)) = min {
        cert.summary
            .insert("complete_up_to_beta".into(), serde_json::Value::String(b));
    }
    cert.summary.insert(
        "complete_up_to_beta_by_component".into(),
        serde_json::Value::Object(by),
    );
}

fn add_stability(cert: &mut Certificate, st: &Stability) {
    use crate::certificate::Claim;
    for r in &st.root_claims {
        cert.claims.push(Claim::RootCount(r.clone()));
    }
    add_runs(cert, &st.runs);
    cert.claims.push(Claim::Stability(st.claim.clone()));
    let c = &st.claim;
    cert.summary.insert(
        "stable_for_alpha_below".into(),
        serde_json::json!(c.alpha_hat),
    );
    cert.summary.insert(
        "first_component".into(),
        serde_json::json!(c.first_component),
    );
    cert.summary
        .insert("certified".into(), serde_json::json!(true));
    cert.summary
        .insert("loss".into(), serde_json::json!(c.loss));
    cert.summary.insert(
        "alpha_zero_included".into(),
        serde_json::json!(c.base_alpha.is_none()),
    );
    if let Some(n) = c.first_n {
        cert.summary.insert("first_n".into(), serde_json::json!(n));
    }
}

fn stability_text(st: &Stability) -> String {
    let c = &st.claim;
    let mut out = format!(
        "consensus stable for every {} α < α̂, α̂ ∈ [{}, {}]\n",
        if c.base_alpha.is_some() {
            "0 <"
        } else {
            "0 ≤"
        },
        c.alpha_hat[0],
        c.alpha_hat[1]
    );
    if let Some(b) = &c.base_alpha {
        out.push_str(&format!(
            "  (α = 0 has the root λ = 0; the right-half-plane counts are at α = {b})\n"
        ));
    }
    match c.first_n {
        Some(n) => {
            let beta = st
                .runs
                .iter()
                .find(|r| r.component == c.first_component)
                .and_then(|r| r.points.iter().find(|p| p.n == n))
                .map(|p| certain_digits(&p.beta))
                .unwrap_or_default();
            out.push_str(&format!(
                "first loss of stability: Hopf bifurcation on {} (critical point n = {n}, β = {beta}, period 2π/β)\n",
                c.first_component
            ));
        }
        None => out.push_str(&format!(
            "first loss of stability: steady-state bifurcation (a real root through 0) on {}\n",
            c.first_component
        )),
    }
    for sc in &c.components {
        out.push_str(&format!(
            "  {}: every root with Re λ ≥ 0 and α ∈ [0, α̂] has |λ| < {}; Re λ ≥ 0 root count 0 at α = {}\n",
            sc.component,
            sc.frequency_bound,
            c.base_alpha.as_deref().unwrap_or("0")
        ));
    }
    out
}

fn not_certified_doc(m: &Model, e: &StabilityError) -> Certificate {
    let mut cert = Certificate::new(m);
    cert.summary
        .insert("certified".into(), serde_json::json!(false));
    cert.summary
        .insert("reason".into(), serde_json::json!(e.to_string()));
    cert
}

fn stability(a: StabilityArgs) -> i32 {
    let m = match load(a.model.as_deref()) {
        Ok(m) => m,
        Err(code) => return code,
    };
    match certify_stability(&m, DEFAULT_COUNT) {
        Ok(st) => {
            let mut cert = Certificate::new(&m);
            add_stability(&mut cert, &st);
            if let Err(code) = emit(&cert, a.output.as_deref(), a.json) {
                return code;
            }
            if !a.json {
                println!("model {}", m.name);
                print!("{}", stability_text(&st));
            }
            EXIT_OK
        }
        Err(e) => {
            let cert = not_certified_doc(&m, &e);
            if let Err(code) = emit(&cert, a.output.as_deref(), a.json) {
                return code;
            }
            eprintln!("hopfcert: stability {e}");
            EXIT_NOT_CERTIFIED
        }
    }
}

fn all(a: AllArgs) -> i32 {
    let t0 = std::time::Instant::now();
    let m = match load(a.model.as_deref()) {
        Ok(m) => m,
        Err(code) => return code,
    };
    let mut cert = Certificate::new(&m);
    let mut text = format!("model {}\n", m.name);
    let mut code = EXIT_OK;
    let mut first_hopf: Option<(String, usize)> = None;
    let runs: Vec<ComponentRun> = match certify_stability(&m, DEFAULT_COUNT) {
        Ok(st) => {
            add_stability(&mut cert, &st);
            text.push_str(&stability_text(&st));
            first_hopf = st
                .claim
                .first_n
                .map(|n| (st.claim.first_component.clone(), n));
            st.runs
        }
        Err(e) => {
            code = EXIT_NOT_CERTIFIED;
            text.push_str(&format!("stability: {e}\n"));
            cert.summary
                .insert("certified".into(), serde_json::json!(false));
            cert.summary
                .insert("reason".into(), serde_json::json!(e.to_string()));
            let opts = Options {
                digits: None,
                crossing: true,
            };
            let mut runs = Vec::new();
            for comp in &m.components {
                match certify_component(&m, comp, Range::Count(DEFAULT_COUNT), &opts) {
                    Ok(r) => runs.push(r),
                    Err(e) => text.push_str(&format!("component {}: {e}\n", comp.name)),
                }
            }
            add_runs(&mut cert, &runs);
            runs
        }
    };
    text.push('\n');
    for run in &runs {
        text.push_str(&component_table(run, true));
        if !run.problems.is_empty() {
            code = EXIT_NOT_CERTIFIED;
        }
    }
    if let Err(e) = add_degrees(&m, &runs, first_hopf.as_ref(), &mut cert, &mut text) {
        text.push_str(&format!("degree: not certified: {e}\n"));
        code = EXIT_NOT_CERTIFIED;
    }
    let path = a
        .output
        .clone()
        .unwrap_or_else(|| std::path::PathBuf::from(DEFAULT_CERTIFICATE));
    if let Err(c) = emit(&cert, Some(&path), a.json) {
        return c;
    }
    if !a.json {
        print!("{text}");
        println!(
            "\ncertificate: {} ({} claims; check with `hopfcert verify {}`)",
            path.display(),
            cert.claims.len(),
            path.display()
        );
        println!("time: {:.3} s", t0.elapsed().as_secs_f64());
    }
    code
}

/// The summary entry of a degree claim (`degree[...]` in the JSON): its own data, so `verify`
/// can compare the two.
pub fn degree_summary_entry(
    c: &crate::certificate::degree::DegreeClaim,
    first_hopf: bool,
) -> serde_json::Value {
    crate::certificate::degree::summary_entry(c, first_hopf)
}

/// Adds the degree claims of the first critical point (by β) of each component and of the first
/// Hopf point to `cert`, with the summary's `degree` list, and their text to `text`. Models
/// without a network get a note and no claim. `Err` (not certified) on the first point whose
/// crossings or resonances cannot be certified; the claims of the other points are kept.
fn add_degrees(
    m: &Model,
    runs: &[ComponentRun],
    first_hopf: Option<&(String, usize)>,
    cert: &mut Certificate,
    text: &mut String,
) -> Result<(), String> {
    use crate::certificate::Claim;
    use crate::degree::at_point::degree_at_point;
    use crate::degree::classify::SymmetricSystem;
    let Some(net) = m.network.as_ref() else {
        text.push_str("\ndegree: the model has no [network]; no symmetry classification\n");
        return Ok(());
    };
    let sys = SymmetricSystem::new(net.agents, &net.generators).map_err(|e| e.to_string())?;
    let mut points: Vec<&crate::certificate::critical::CriticalPointClaim> = Vec::new();
    for run in runs {
        if let Some(p) = run.points.first() {
            points.push(p);
        }
    }
    if let Some((c, n)) = first_hopf {
        if let Some(p) = runs
            .iter()
            .filter(|r| r.component == *c)
            .flat_map(|r| r.points.iter())
            .find(|p| p.n == *n)
        {
            if !points
                .iter()
                .any(|q| q.component == p.component && q.n == p.n)
            {
                points.push(p);
            }
        }
    }
    text.push_str(&format!(
        "\ndegree (Γ = Γ0 × Z2 of order {}; ω_G at the first critical point of each component{}):\n",
        sys.degrees.group.order(),
        if first_hopf.is_some() {
            " and at the first Hopf point"
        } else {
            ""
        }
    ));
    let mut entries = Vec::new();
    let mut failure: Option<String> = None;
    for p in points {
        let is_hopf = first_hopf.is_some_and(|(c, n)| *c == p.component && *n == p.n);
        // a resonance matched to a point outside this certificate's critical sets could not be
        // re-checked by `verify`: report it as not certified here
        let in_cert = |c: &str, n: usize| {
            cert.claims
                .iter()
                .any(|x| matches!(x, Claim::CriticalPoint(q) if q.component == c && q.n == n))
        };
        let result = degree_at_point(m, &sys, p, runs, 1).and_then(|d| {
            for mode in &d.resonances.modes {
                if let crate::spectrum::resonance::ModeStatus::Matched { n, .. } = mode.status {
                    if !in_cert(&mode.component, n) {
                        return Err(format!(
                            "resonance {} k={} matches {} n = {n}, beyond the certified critical sets",
                            mode.component, mode.k, mode.component
                        ));
                    }
                }
            }
            Ok(d)
        });
        match result {
            Ok(d) => {
                let omega = crate::cli::degree::format_sum(
                    d.claim.invariant.iter().map(|t| (t.coeff, t.name.clone())),
                );
                let res = d.resonances.crossings();
                text.push_str(&format!(
                    "  {} n = {}{}: crossings {:?}; ω_G = {}\n",
                    p.component,
                    p.n,
                    if is_hopf { " (first Hopf point)" } else { "" },
                    res,
                    if d.claim.invariant_known {
                        omega
                    } else {
                        "not determined (a zero-mode sign is unknown)".into()
                    }
                ));
                if is_hopf {
                    for o in d.classification.orbit_types.iter().filter(|o| o.maximal) {
                        text.push_str(&format!(
                            "      maximal ({}), coefficient {}\n",
                            o.name, o.coeff
                        ));
                        if let Some(pat) = &o.pattern {
                            text.push_str(&format!("        pattern: {}\n", pat.text));
                        }
                    }
                }
                entries.push(degree_summary_entry(&d.claim, is_hopf));
                cert.claims.push(Claim::Degree(d.claim));
            }
            Err(e) => {
                text.push_str(&format!(
                    "  {} n = {}: not certified: {e}\n",
                    p.component, p.n
                ));
                failure.get_or_insert(format!("{} n = {}: {e}", p.component, p.n));
            }
        }
    }
    cert.summary
        .insert("degree".into(), serde_json::Value::Array(entries));
    match failure {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
