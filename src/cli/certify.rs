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
        println!("model {}", m.name);
        print!("{}", component_table(&out.run, with_crossing));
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
    let out = certify_all(&m, &AllOptions::default());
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
        print!("{}", all_text(&m, &out));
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

/// The human text of `certify all`.
fn all_text(m: &Model, out: &AllOutcome) -> String {
    let mut text = format!("model {}\n", m.name);
    match &out.stability {
        Ok(st) => text.push_str(&stability_text(st)),
        Err(e) => text.push_str(&format!("stability: {e}\n")),
    }
    for (c, e) in &out.run_errors {
        text.push_str(&format!("component {c}: {e}\n"));
    }
    text.push('\n');
    for run in &out.runs {
        text.push_str(&component_table(run, true));
    }
    text.push_str(&degrees_text(&out.degrees));
    text
}

/// The human text of the degree part of `certify all`.
fn degrees_text(d: &Degrees) -> String {
    let (group_order, with_first_hopf, points) = match d {
        Degrees::NoNetwork => {
            return "\ndegree: the model has no [network]; no symmetry classification\n".into()
        }
        Degrees::Failed(e) => return format!("degree: not certified: {e}\n"),
        Degrees::Points {
            group_order,
            with_first_hopf,
            points,
        } => (group_order, with_first_hopf, points),
    };
    let mut text = format!(
        "\ndegree (Γ = Γ0 × Z2 of order {group_order}; ω_G at the first critical point of each component{}):\n",
        if *with_first_hopf {
            " and at the first Hopf point"
        } else {
            ""
        }
    );
    for p in points {
        match &p.result {
            Ok(d) => text.push_str(&point_degree_text(p.first_hopf, &p.component, p.n, d)),
            Err(e) => text.push_str(&format!(
                "  {} n = {}: not certified: {e}\n",
                p.component, p.n
            )),
        }
    }
    if let Some(e) = d.failure() {
        text.push_str(&format!("degree: not certified: {e}\n"));
    }
    text
}

fn point_degree_text(
    is_hopf: bool,
    component: &str,
    n: usize,
    d: &hopfcert::workflow::at_point::PointDegree,
) -> String {
    let omega =
        crate::cli::degree::format_sum(d.claim.invariant.iter().map(|t| (t.coeff, t.name.clone())));
    let crossings: Vec<String> = d
        .resonances
        .crossings()
        .iter()
        .map(|(c, k, t)| format!("{c} t = {t:+} (k = {k})"))
        .collect();
    let mut text = format!(
        "  {} n = {}{}: crossings {}; ω_G = {}\n",
        component,
        n,
        if is_hopf { " (first Hopf point)" } else { "" },
        crossings.join(", "),
        if d.claim.invariant_known {
            omega
        } else {
            "not determined (a zero-mode sign is unknown)".into()
        }
    );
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
    text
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
                print!("{}", windows_text(&w.claim));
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

/// The verdict table a paper can quote: orbit type, pattern, components, head coefficients,
/// verdict, and the windows over which a branch must leave.
fn verdicts_text(
    v: &hopfcert::certificate::global::VerdictsClaim,
    patterns: &[(String, String)],
) -> String {
    let mut out = format!(
        "global verdicts per orbit type (Rabinowitz alternative over the critical points with α ≤ {}; \
         crossing tails not yet used, so nothing over all α follows):\n",
        v.alpha_max
    );
    for o in &v.orbit_types {
        let coeffs: Vec<String> = o
            .head
            .iter()
            .filter(|h| h.coeff != 0)
            .map(|h| format!("{} n={}: {:+}", h.component, h.n, h.coeff))
            .collect();
        out.push_str(&format!(
            "  ({}){}\n    pattern: {}\n    occurs on: {}; coefficients: {}\n    verdict: {}",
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
            o.verdict
        ));
        if let Some(first) = o.windows.first() {
            out.push_str(&format!(
                " — from window {} on (Σ = {:+} there), some branch of type ≥ ({}) from a point below α leaves (0, α) or is unbounded",
                first.window, first.sum, o.name
            ));
        }
        out.push('\n');
    }
    out
}
