//! `hopfcert certify critical|crossing|stability|all` (the spectral stage); `roots` is in `roots_cmd.rs`.

use std::path::Path;

use super::*;
use hopfcert::certificate::Certificate;
use hopfcert::model::{self, Model};
use hopfcert::spectrum::report::{ComponentRun, Options};
use hopfcert::spectrum::stability::Stability;
use hopfcert::spectrum::Range;
use hopfcert::workflow::certify::{
    certify_all, certify_critical, certify_stability, write_certificate, AllOptions, AllOutcome,
    Degrees, DEFAULT_COUNT,
};

/// Runs a `certify` subcommand; returns the exit code.
pub fn run(cmd: CertifyCommand) -> i32 {
    match cmd {
        CertifyCommand::Critical(a) => critical(a, false),
        CertifyCommand::Crossing(a) => critical(a, true),
        CertifyCommand::Stability(a) => stability(a),
        CertifyCommand::Roots(a) => roots_cmd::run(a),
        CertifyCommand::All(a) => all(a),
        CertifyCommand::Global(a) => global(a),
        CertifyCommand::Tail(a) => tail_cmd::run(a),
    }
}

fn load(path: Option<&Path>) -> Result<Model, i32> {
    model::load_or_default(path).map_err(model_error)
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

/// The summary a `certify` command prints about its certificate, through the report's
/// plain-text renderer (every row, no truncation).
fn summary_text(cert: &Certificate) -> String {
    use hopfcert::report::{summary, Format, ReportOptions};
    Format::Text.render(&summary(cert, &ReportOptions { max_rows: 0 }))
}

/// The points of a run whose crossing could not be certified, with the reason.
fn problems_text(run: &ComponentRun) -> String {
    run.problems
        .iter()
        .map(|(n, why)| {
            format!(
                "component {} point {n}: not certified: {why}\n",
                run.component
            )
        })
        .collect()
}

/// Writes the certificate to `-o FILE` and/or standard output (`--json`); returns an exit code
/// on failure.
/// `-o -` writes the certificate to standard output (and `--json` adds nothing).
/// The command line (without the program name) is recorded in the certificate's provenance.
pub fn emit(cert: &Certificate, output: Option<&Path>, json: bool) -> Result<(), i32> {
    emit_as(cert, output, json, std::env::args().skip(1).collect())
}

/// [`emit`] with `command` recorded as the provenance's command line.
pub fn emit_as(
    cert: &Certificate,
    output: Option<&Path>,
    json: bool,
    command: Vec<String>,
) -> Result<(), i32> {
    let mut with_command = cert.clone();
    with_command.provenance.command = command;
    let cert = &with_command;
    let stdout = output.is_some_and(is_stdout);
    if let Some(path) = output.filter(|_| !stdout) {
        write_certificate(cert, path).map_err(workflow_error)?;
    }
    if json || stdout {
        println!("{}", cert.to_json());
    }
    Ok(())
}

/// `-` as a file name: standard output (or input).
pub fn is_stdout(p: &Path) -> bool {
    p.as_os_str() == "-"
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
    let opts = Options {
        digits: a.digits,
        crossing: with_crossing,
    };
    let out = match certify_critical(&m, &comp, range, &opts) {
        Ok(o) => o,
        Err(e) => return workflow_error(e),
    };
    if let Err(code) = emit(&out.certificate, a.output.as_deref(), a.json) {
        return code;
    }
    if !a.json && !a.output.as_deref().is_some_and(is_stdout) {
        print!("{}", summary_text(&out.certificate));
        print!("{}", problems_text(&out.run));
    }
    if out.short {
        eprintln!(
            "hopfcert: only {} critical point(s) of {} exist with β ≤ {} (searched range)",
            out.run.points.len(),
            comp.name,
            out.run.completeness.beta_max
        );
    }
    exit_code(out.certified())
}

/// Default certificate path of `certify all`.
pub const DEFAULT_CERTIFICATE: &str = "hopfcert-certificate.json";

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
            let period = st
                .runs
                .iter()
                .find(|r| r.component == c.first_component)
                .and_then(|r| r.points.iter().find(|p| p.n == n))
                .and_then(|p| p.beta[1].parse::<f64>().ok())
                .map(|b| format!("{:.6}", 2.0 * std::f64::consts::PI / b))
                .unwrap_or_else(|| "?".into());
            out.push_str(&format!(
                "first loss of stability: Hopf bifurcation on {} (critical point n = {n}, β = {beta}, period 2π/β ≈ {period})\n",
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

fn stability(a: StabilityArgs) -> i32 {
    let m = match load(a.model.as_deref()) {
        Ok(m) => m,
        Err(code) => return code,
    };
    let out = certify_stability(&m);
    if let Err(code) = emit(&out.certificate, a.output.as_deref(), a.json) {
        return code;
    }
    match &out.result {
        Ok(st) => {
            if !a.json && !a.output.as_deref().is_some_and(is_stdout) {
                println!("model {}", m.name);
                print!("{}", stability_text(st));
            }
            EXIT_OK
        }
        Err(e) => {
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
    let alpha_max = match a.alpha_max.as_deref().map(model::number::parse_exact) {
        None => None,
        Some(Ok(x)) => Some(x),
        Some(Err(e)) => return bad_input(format!("--alpha-max: {e}")),
    };
    let global = (a.global || alpha_max.is_some())
        .then_some(hopfcert::workflow::global::GlobalOptions { alpha_max });
    if global.is_some() && a.digits.is_some() {
        return bad_input(
            "--digits with --global: the global layer's critical sets are certified at double \
             precision (use certify critical --digits for digits of single points)"
                .to_string(),
        );
    }
    let out = certify_all(
        &m,
        &AllOptions {
            global,
            digits: a.digits,
            ..AllOptions::default()
        },
    );
    // the default file only when the certificate goes nowhere else (`--json` prints it)
    let path = match (&a.output, a.json) {
        (Some(p), _) => Some(p.clone()),
        (None, false) => Some(std::path::PathBuf::from(DEFAULT_CERTIFICATE)),
        (None, true) => None,
    };
    let to_stdout = path.as_deref().is_some_and(is_stdout);
    if let Err(c) = emit(&out.certificate, path.as_deref(), a.json) {
        return c;
    }
    if !a.json && !to_stdout {
        print!("{}", all_text(&out));
        if let Some(path) = &path {
            println!(
                "\ncertificate: {} ({} claims; check with `hopfcert verify {}`)",
                path.display(),
                out.certificate.claims.len(),
                path.display()
            );
        }
        println!("time: {:.3} s", t0.elapsed().as_secs_f64());
    }
    exit_code(out.certified())
}

/// The human text of `certify all`: the certificate's summary (the report's renderer), then
/// what could not be certified and is not in the certificate's summary.
fn all_text(out: &AllOutcome) -> String {
    let mut text = summary_text(&out.certificate);
    let mut notes = String::new();
    if let Err(e) = &out.stability {
        notes.push_str(&format!("stability: not certified: {e}\n"));
    }
    for (c, e) in &out.run_errors {
        notes.push_str(&format!("component {c}: {e}\n"));
    }
    for run in &out.runs {
        notes.push_str(&problems_text(run));
    }
    notes.push_str(&degree_notes(&out.degrees));
    notes.push_str(&global_notes(out.global.as_ref()));
    if !notes.is_empty() {
        text.push_str(&format!("\nNotes\n-----\n{notes}"));
    }
    text
}

/// The global layer's failures (`certify all --global`), one line each.
fn global_notes(g: Option<&Result<hopfcert::workflow::global::GlobalOutcome, String>>) -> String {
    let g = match g {
        None => return String::new(),
        Some(Err(e)) => return format!("global layer: not certified: {e}\n"),
        Some(Ok(g)) => g,
    };
    let mut out = String::new();
    if let Err(e) = &g.result {
        out.push_str(&format!("windows: not certified: {e}\n"));
    }
    for (c, t) in &g.tails {
        if let Err(e) = t {
            out.push_str(&format!("tail of {c}: not certified: {e}\n"));
        }
    }
    if let Some(r) = &g.global_reason {
        out.push_str(&format!(
            "verdicts over all critical points: not certified: {r}\n"
        ));
    }
    if let Some(Err(e)) = &g.verdicts {
        out.push_str(&format!("orbit-type verdicts: not certified: {e}\n"));
    }
    out
}

/// The degree stage's failures (and a model without a network), one line each.
fn degree_notes(d: &Degrees) -> String {
    match d {
        Degrees::NoNetwork => {
            "degree: the model has no [network]; no symmetry classification\n".into()
        }
        Degrees::Failed(e) => format!("degree: not certified: {e}\n"),
        Degrees::Points { points, .. } => points
            .iter()
            .filter_map(|p| p.result.as_ref().err().map(|e| (p, e)))
            .map(|(p, e)| {
                format!(
                    "degree at {} n = {}: not certified: {e}\n",
                    p.component, p.n
                )
            })
            .collect(),
    }
}

fn global(a: GlobalArgs) -> i32 {
    use hopfcert::workflow::global::{certify_global, GlobalOptions};
    let m = match load(a.model.as_deref()) {
        Ok(m) => m,
        Err(code) => return code,
    };
    let alpha_max = match a.alpha_max.as_deref().map(model::number::parse_exact) {
        None => None,
        Some(Ok(x)) => Some(x),
        Some(Err(e)) => return bad_input(format!("--alpha-max: {e}")),
    };
    let out = match certify_global(&m, &GlobalOptions { alpha_max }) {
        Ok(o) => o,
        Err(e) => return workflow_error(e),
    };
    if let Err(code) = emit(&out.certificate, a.output.as_deref(), a.json) {
        return code;
    }
    match &out.result {
        Ok(w) => {
            if !a.json && !a.output.as_deref().is_some_and(is_stdout) {
                println!("model {}", m.name);
                print!("{}", tails_text(&out.tails));
                print!("{}", windows_text(&w.claim));
                if let Some(r) = &out.global_reason {
                    println!("verdicts over all critical points: not certified: {r}");
                }
                match &out.verdicts {
                    Some(Ok(v)) => print!("{}", verdicts_text(v, &out.patterns)),
                    Some(Err(e)) => println!("orbit-type verdicts: not certified: {e}"),
                    None => println!("orbit-type verdicts: the model has no [network]"),
                }
            }
            if let Some(Err(e)) = &out.verdicts {
                eprintln!("hopfcert: global: verdicts not certified: {e}");
            }
            exit_code(out.certified())
        }
        Err(e) => {
            eprintln!("hopfcert: global: {e}");
            EXIT_NOT_CERTIFIED
        }
    }
}

/// The human text of a windows claim: the critical α by increasing α, then the windows.
fn windows_text(c: &hopfcert::certificate::global::WindowsClaim) -> String {
    use hopfcert::spectrum::windows::label;
    let mut out = format!(
        "critical α up to α = {} (every component, ordered by α):\n  {:<18} {:<26} {:<26} {:>5} {:>7}\n",
        c.alpha_max, "point", "alpha", "beta", "sign", "change"
    );
    for x in &c.critical_alphas {
        let beta = x
            .beta
            .as_ref()
            .map(certain_digits)
            .unwrap_or_else(|| "0 (steady state)".into());
        out.push_str(&format!(
            "  {:<18} {:<26} {:<26} {:>+5} {:>+7}\n",
            label(x),
            certain_digits(&x.alpha),
            beta,
            x.sign,
            x.change
        ));
    }
    out.push_str("windows (roots with Re λ > 0, with multiplicity, on the open α-interval):\n");
    for w in &c.windows {
        let verdict = if w.unstable_roots == 0 {
            "stable"
        } else {
            "unstable"
        };
        out.push_str(&format!(
            "  α ∈ ({}, {}): {} ({verdict})\n",
            w.alpha[0], w.alpha[1], w.unstable_roots
        ));
    }
    let checked: Vec<String> = c
        .checks
        .iter()
        .map(|k| format!("α = {} → {}", k.alpha, k.unstable_roots))
        .collect();
    out.push_str(&format!(
        "anchored by root counts at α = {}; direct counts: {}\n",
        c.base_alpha,
        checked.join(", ")
    ));
    out
}

/// Each component's tail: the period, points per period, head bound, signs and their sum.
fn tails_text(tails: &[(String, Result<hopfcert::spectrum::tail::TailRun, String>)]) -> String {
    let mut out =
        String::from("tails (every critical point beyond the head bound B, per component):\n");
    for (c, t) in tails {
        match t {
            Ok(t) => {
                let c = &t.claim;
                let signs: Vec<String> = c.signs.iter().map(|s| format!("{s:+}")).collect();
                out.push_str(&format!(
                    "  {}: T = 2π/{}, {} point(s) per period for β > {} (head: {} points); \
                     signs per period [{}], Σ t = {:+}\n",
                    c.component,
                    c.delay_unit,
                    c.points_per_period,
                    certain_digits(&[c.from_beta.clone(), c.from_beta.clone()]),
                    c.head_count,
                    signs.join(", "),
                    c.sum_per_period
                ));
            }
            Err(e) => out.push_str(&format!("  {c}: not proven: {e}\n")),
        }
    }
    out
}

/// The verdict table a paper can quote: orbit type, pattern, components, head coefficients,
/// tail pattern, the verdict over all critical points, and the windows over which a branch must
/// leave.
fn verdicts_text(
    v: &hopfcert::certificate::global::VerdictsClaim,
    patterns: &[(String, String)],
) -> String {
    let scope = if v.tails.is_some() {
        "over all critical points (heads and proven tails, every component)"
    } else {
        "over the critical points with α ≤ alpha_max only (no proven tails)"
    };
    let mut out = format!(
        "global verdicts per orbit type (Rabinowitz alternative {scope}; windows up to α = {}):\n",
        v.alpha_max
    );
    for o in &v.orbit_types {
        out.push_str(&orbit_type_text(o, patterns));
    }
    out.push_str(&verdict_table(v));
    out
}

fn orbit_type_text(
    o: &hopfcert::certificate::global::OrbitTypeVerdict,
    patterns: &[(String, String)],
) -> String {
    let coeffs: Vec<String> = o
        .head
        .iter()
        .filter(|h| h.coeff != 0)
        .map(|h| format!("{} n={}: {:+}", h.component, h.n, h.coeff))
        .collect();
    let mut out = format!(
        "  ({}){}\n    pattern: {}\n    occurs on: {}; coefficients (α ≤ alpha_max): {}\n",
        o.name,
        if o.reduced {
            " [fixed-point reduced]"
        } else {
            ""
        },
        patterns
            .iter()
            .find(|(k, _)| *k == o.name)
            .map(|(_, t)| t.as_str())
            .unwrap_or("—"),
        if o.components.is_empty() {
            "—".to_string()
        } else {
            o.components.join(", ")
        },
        if coeffs.is_empty() {
            "all 0".to_string()
        } else {
            coeffs.join(", ")
        },
    );
    if let Some(g) = &o.global {
        out.push_str(&format!(
            "    all points: head Σ(c > 0) = {}, Σ|c < 0| = {}; tail per period: {}\n    verdict over all α: {}\n",
            g.head_positive,
            g.head_negative,
            tail_pattern(g),
            global_words(g, &o.name)
        ));
    }
    out.push_str(&format!("    windows: {}", o.verdict));
    if let Some(first) = o.windows.first() {
        out.push_str(&format!(
            " — from window {} on (Σ = {:+} there), some branch of type ≥ ({}) from a point below α leaves (0, α) or is unbounded",
            first.window, first.sum, o.name
        ));
    }
    out.push('\n');
    out
}

/// The tail coefficients per component, e.g. `V0 [-1], V2 [0]`.
fn tail_pattern(g: &hopfcert::certificate::global::GlobalVerdict) -> String {
    let mut by: Vec<(String, Vec<i64>)> = Vec::new();
    for t in &g.tail {
        match by.iter_mut().find(|(c, _)| *c == t.component) {
            Some((_, v)) => v.push(t.coeff),
            None => by.push((t.component.clone(), vec![t.coeff])),
        }
    }
    let signed = |c: &i64| {
        if *c == 0 {
            "0".to_string()
        } else {
            format!("{c:+}")
        }
    };
    let shown: Vec<String> = by
        .iter()
        .filter(|(_, v)| v.iter().any(|c| *c != 0))
        .map(|(c, v)| {
            let v: Vec<String> = v.iter().map(signed).collect();
            format!("{c} [{}]", v.join(", "))
        })
        .collect();
    if shown.is_empty() {
        "0 on every tail".into()
    } else {
        shown.join(", ")
    }
}

/// The verdict over all critical points in words (erratum 13: only what follows).
fn global_words(g: &hopfcert::certificate::global::GlobalVerdict, name: &str) -> String {
    match g.verdict.as_str() {
        "every-branch-unbounded" => format!(
            "every-branch-unbounded — every c_n ≠ 0 has one sign: every branch of type ≥ ({name}) \
             from a point with c_n ≠ 0 is unbounded"
        ),
        "all-but-finitely-many-unbounded" => format!(
            "all-but-finitely-many-unbounded — the tail has one sign, the head's opposite-sign \
             weight is W = {}: at most W of the same-sign points lie on bounded branches, \
             infinitely many branches of type ≥ ({name}) are unbounded",
            g.weight.unwrap_or(0)
        ),
        _ => {
            let pos = g.tail.iter().any(|t| t.coeff > 0);
            let neg = g.tail.iter().any(|t| t.coeff < 0);
            let why = match (pos, neg) {
                (true, true) => "the tail coefficients have both signs in every period",
                (false, false) => "the tail coefficients are 0 and the head has both signs",
                _ => "the head and the tail together give no one-signed weight",
            };
            format!(
                "no-global-claim — {why}: nothing over all α follows from the degree alone; \
                 see the window statements"
            )
        }
    }
}

/// One line per orbit type: name, components, head weights, tail pattern, verdict.
fn verdict_table(v: &hopfcert::certificate::global::VerdictsClaim) -> String {
    let rows: Vec<[String; 5]> = v
        .orbit_types
        .iter()
        .map(|o| {
            let (head, tail) = match &o.global {
                Some(g) => (
                    format!("{}/{}", g.head_positive, g.head_negative),
                    tail_pattern(g),
                ),
                None => ("—".into(), "—".into()),
            };
            let verdict = o.global.as_ref().map_or(&o.verdict, |g| &g.verdict);
            let reduced = if o.reduced { "yes" } else { "no" };
            [
                format!("({})", o.name),
                reduced.into(),
                head,
                tail,
                verdict.clone(),
            ]
        })
        .collect();
    let header = [
        "orbit type",
        "reduced",
        "head +/−",
        "tail per period",
        "verdict",
    ]
    .map(String::from);
    let width = |k: usize| {
        std::iter::once(&header)
            .chain(&rows)
            .map(|r| r[k].chars().count())
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..4).map(width).collect();
    let line = |r: &[String; 5]| {
        let mut l = String::from(" ");
        for (k, w) in widths.iter().enumerate() {
            let pad = w - r[k].chars().count();
            l.push_str(&format!(" {}{}", r[k], " ".repeat(pad)));
        }
        format!("{l} {}\n", r[4])
    };
    let mut out = format!("summary:\n{}", line(&header));
    for r in &rows {
        out.push_str(&line(r));
    }
    out
}
