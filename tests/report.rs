//! `hopfcert report`: the Markdown of a committed certificate against a committed expected file
//! (regenerate it with `HOPFCERT_BLESS=1 cargo test --test report`), the LaTeX through
//! `pdflatex` when it is installed (Debian: `texlive-latex-base`), the HTML through a
//! well-formedness check, every kind of certificate the tool writes, the enclosures against the
//! 40-digit reference constants, and the refusal of an unverified certificate.

mod common;

use common::{root, run, tmp};
use hopfcert::report::enclosure::{notation, Digits};
use std::path::Path;

const UAV: &str = "certificates/uav_octahedron.json";
const EXPECTED_MD: &str = "tests/data/report/uav_octahedron.md";

/// Writes the certificate of `args` (a `certify` command line) to a temporary file.
fn certificate(name: &str, args: &[&str]) -> String {
    let path = tmp(name).display().to_string();
    let mut full: Vec<&str> = args.to_vec();
    full.extend(["-o", &path]);
    let (code, _, err) = run(&full);
    assert_eq!(code, 0, "{args:?}: {err}");
    path
}

fn report(cert: &str, format: &str) -> String {
    let (code, out, err) = run(&["report", cert, "--format", format]);
    assert_eq!(code, 0, "report {cert} --format {format}: {err}");
    out
}

#[test]
fn markdown_matches_the_committed_expected_file() {
    let md = report(UAV, "md");
    let path = root(EXPECTED_MD);
    if std::env::var_os("HOPFCERT_BLESS").is_some() {
        std::fs::create_dir_all(Path::new(&path).parent().unwrap()).unwrap();
        std::fs::write(&path, &md).unwrap();
    }
    let expected = std::fs::read_to_string(&path).expect("the expected Markdown file");
    assert!(
        md == expected,
        "the Markdown report of {UAV} differs from {EXPECTED_MD}; if the change is intended, \
         regenerate it with HOPFCERT_BLESS=1 cargo test --test report"
    );
}

/// `pdflatex` compiles the report (skipped, with the reason, when it is not installed).
fn assert_compiles(name: &str, tex: &str) {
    let dir = tmp(&format!("latex-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("report.tex"), tex).unwrap();
    let out = std::process::Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "report.tex"])
        .current_dir(&dir)
        .output();
    let out = match out {
        Ok(o) => o,
        Err(e) => {
            eprintln!(
                "SKIPPED: pdflatex is not available ({e}); install it with \
                 `apt-get install texlive-latex-base` to check the LaTeX report"
            );
            return;
        }
    };
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "pdflatex failed on {name}:\n{log}");
    assert!(dir.join("report.pdf").exists(), "{name}: no PDF");
}

#[test]
fn latex_compiles_with_pdflatex() {
    assert_compiles("uav", &report(UAV, "latex"));
    let global = certificate(
        "global.json",
        &[
            "certify",
            "global",
            "examples/markets_chartists.toml",
            "--alpha-max",
            "0.3",
        ],
    );
    assert_compiles("global", &report(&global, "latex"));
}

#[test]
fn latex_sets_orbit_types_in_math_and_escapes_text() {
    let tex = report(UAV, "latex");
    assert!(tex.starts_with("\\documentclass"));
    assert!(tex.contains(
        "$\\mathbb{Z}_{6}^{\\mathbb{Z}_{1}} \\times^{\\mathrm{V}_{4}} \\mathrm{A}_{4}^{p}$"
    ));
    assert!(tex.contains("examples/uav\\_octahedron.toml"));
    assert!(tex.trim_end().ends_with("\\end{document}"));
}

/// A small XML well-formedness check: every tag closes in order, `&` starts an entity, and
/// no `<` or `>` stands in text. Returns the first problem.
fn well_formed(html: &str) -> Result<(), String> {
    let body = html.strip_prefix("<!DOCTYPE html>\n").ok_or("no doctype")?;
    let mut stack: Vec<String> = Vec::new();
    let mut rest = body;
    while let Some(open) = rest.find('<') {
        check_text(&rest[..open])?;
        let close = rest[open..].find('>').ok_or("unclosed tag")? + open;
        let tag = &rest[open + 1..close];
        if let Some(name) = tag.strip_prefix('/') {
            let top = stack.pop().ok_or(format!("</{name}> closes nothing"))?;
            if top != name {
                return Err(format!("</{name}> closes <{top}>"));
            }
        } else if !tag.ends_with('/') {
            let name = tag.split_whitespace().next().unwrap_or("").to_string();
            stack.push(name);
        }
        rest = &rest[close + 1..];
    }
    check_text(rest)?;
    if stack.is_empty() {
        Ok(())
    } else {
        Err(format!("unclosed: {stack:?}"))
    }
}

fn check_text(t: &str) -> Result<(), String> {
    if t.contains('>') {
        return Err(format!("raw '>' in {t:?}"));
    }
    for (i, _) in t.match_indices('&') {
        let entity = &t[i..t[i..].find(';').map(|j| i + j + 1).unwrap_or(t.len())];
        if !["&amp;", "&lt;", "&gt;", "&quot;", "&#39;"].contains(&entity) {
            return Err(format!("raw '&' in {t:?}"));
        }
    }
    Ok(())
}

#[test]
fn html_is_a_well_formed_standalone_page() {
    let html = report(UAV, "html");
    well_formed(&html).unwrap();
    assert!(html.contains("<style>") && html.contains("<table>"));
    assert!(html.contains("6.01092958187[52, 55]"));
    // the checker itself rejects what it must
    assert!(well_formed("<!DOCTYPE html>\n<p><b></p></b>").is_err());
    assert!(well_formed("<!DOCTYPE html>\n<p>a & b</p>").is_err());
}

/// A certificate whose model text was edited after certification: verify rejects it.
fn tampered() -> String {
    let text = std::fs::read_to_string(root(UAV)).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let src = v["model"]["source_toml"].as_str().unwrap().to_string();
    v["model"]["source_toml"] = src.replace("tau = \"1\"", "tau = \"1.5\"").into();
    v["model"]["name"] = "<script>alert('&')</script>".into();
    let path = tmp("tampered.json");
    std::fs::write(&path, serde_json::to_string(&v).unwrap()).unwrap();
    path.display().to_string()
}

#[test]
fn an_unverified_certificate_is_refused_or_marked() {
    let bad = tampered();
    let (code, out, err) = run(&["report", &bad]);
    assert_eq!(code, 1);
    assert!(out.is_empty(), "no report without --unverified");
    assert!(
        err.contains("NOT VERIFIED") && err.contains("--unverified"),
        "{err}"
    );
    let (code, out, _) = run(&["report", &bad, "--unverified", "--format", "html"]);
    assert_eq!(code, 1);
    let first_section = out.find("<h2>").unwrap();
    let alert = out.find("class=\"alert\"").unwrap();
    assert!(alert < first_section + 100, "the verdict comes first");
    assert!(out.contains("NOT VERIFIED"));
    well_formed(&out).unwrap();
    assert!(out.contains("&lt;script&gt;alert(&#39;&amp;&#39;)&lt;/script&gt;"));
}

#[test]
fn a_not_certified_result_is_stated() {
    let path = tmp("hayes.json").display().to_string();
    let (code, _, _) = run(&["certify", "all", "examples/hayes.toml", "-o", &path]);
    assert_eq!(code, 1);
    let (code, md, _) = run(&["report", &path, "--unverified"]);
    assert_eq!(code, 1);
    assert!(
        md.contains("> **⚠** **NOT CERTIFIED:** component P: not certified: no α-dependence"),
        "{md}"
    );
}

#[test]
fn bad_input_names_the_file() {
    let (code, _, err) = run(&["report", "no/such/cert.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("no/such/cert.json"), "{err}");
    let junk = tmp("junk.json");
    std::fs::write(&junk, "{\"format\": 1}").unwrap();
    let (code, _, err) = run(&["report", &junk.display().to_string()]);
    assert_eq!(code, 2);
    assert!(err.contains("junk.json"), "{err}");
    let (code, _, _) = run(&["report", UAV, "--format", "pdf"]);
    assert_eq!(code, 2);
}

#[test]
fn every_certificate_kind_has_its_section() {
    let cases: [(&str, Vec<&str>, &[&str]); 4] = [
        (
            "tail.json",
            vec![
                "certify",
                "tail",
                "examples/markets_momentum.toml",
                "--component",
                "V1",
            ],
            &[
                "## Crossing tail",
                "120 simple critical point(s) per period",
            ],
        ),
        (
            "global.json",
            vec![
                "certify",
                "global",
                "examples/markets_chartists.toml",
                "--alpha-max",
                "0.3",
            ],
            &[
                "## Stability windows",
                "## Global verdicts per orbit type",
                "**stable**",
                "windows-only",
            ],
        ),
        (
            "stability.json",
            vec!["certify", "stability"],
            &["## Stability", "period T = 2π/β = `1.831290909314"],
        ),
        (
            "digits.json",
            vec![
                "certify",
                "critical",
                "--component",
                "V2",
                "--count",
                "2",
                "--digits",
                "30",
            ],
            &["## Critical points", "**Component V2: 2 critical point(s)"],
        ),
    ];
    for (name, args, wanted) in cases {
        let md = report(&certificate(name, &args), "md");
        for w in wanted {
            assert!(md.contains(w), "{name}: no {w:?} in\n{md}");
        }
    }
    let roots = tmp("roots.json");
    let (code, json, err) = run(&[
        "certify",
        "roots",
        "examples/qpmr_benchmark.toml",
        "--component",
        "P",
        "--alpha",
        "0",
        "--rect=-10,7,-0.5,50",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    std::fs::write(&roots, json).unwrap();
    let md = report(&roots.display().to_string(), "md");
    assert!(md.contains("**36 root(s)**"), "{md}");
}

/// The reference constants (40 correctly rounded digits, mpmath and Arb) lie in every written
/// enclosure of the report and begin with its certified digits.
#[test]
fn enclosures_agree_with_the_reference_constants() {
    let consts: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root("examples/constants-uav.json")).unwrap(),
    )
    .unwrap();
    let cert: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root(UAV)).unwrap()).unwrap();
    let mut checked = 0;
    for c in consts["constants"].as_array().unwrap() {
        let q = c["quantity"].as_str().unwrap();
        let Some(p) = cert["critical_points"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["component"] == c["component"] && p["n"] == c["n"])
        else {
            continue;
        };
        let iv = match q {
            "alpha" | "beta" => &p[q],
            _ => &p["crossing"]["re_dlambda_dalpha"],
        };
        let n = notation(iv[0].as_str().unwrap(), iv[1].as_str().unwrap()).unwrap();
        let value = c["value"].as_str().unwrap();
        let Digits::Certified(d) = n.digits else {
            panic!("{q}: not exact")
        };
        assert!(d >= 6, "{q} {}: only {d} digits", c["n"]);
        let exact = |s: &str| hopfcert::interval::parse_decimal(s).unwrap();
        let (lo, hi) = (iv[0].as_str().unwrap(), iv[1].as_str().unwrap());
        assert!(
            exact(lo) <= exact(value) && exact(value) <= exact(hi),
            "{q}: {value}"
        );
        let (want, first, shown) = (
            significant(value),
            significant(lo),
            significant(n.text.split('[').next().unwrap()),
        );
        assert!(
            want[..d as usize] == first[..d as usize] && want.starts_with(&shown),
            "{q} {}: {} ({d} digits) vs reference {value}",
            c["n"],
            n.text
        );
        checked += 1;
    }
    assert!(checked >= 30, "only {checked} constants checked");
}

/// The significant digits of a positive decimal (leading zeros and the point dropped).
fn significant(s: &str) -> String {
    let digits: String = s.chars().filter(|x| x.is_ascii_digit()).collect();
    digits.trim_start_matches('0').to_string()
}
