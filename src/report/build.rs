//! From a certificate (and its `verify` report) to a [`Document`]: the header, the model's
//! components, then one section per kind of claim the certificate holds.

use super::sections;
use super::{text, Block, Document, Inline, Section};
use crate::certificate::Certificate;
use crate::verify::Report;

/// Options of a report.
#[derive(Clone, Debug)]
pub struct ReportOptions {
    /// At most this many rows per long table (critical points, root counts, tail roots); 0: all.
    pub max_rows: usize,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions { max_rows: 40 }
    }
}

/// What `verify` said about the certificate, as the report states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Verification {
    /// `true` iff every claim and every summary field verified.
    pub verified: bool,
    pub claims: usize,
    pub claims_verified: usize,
    /// Each failed claim or rejected field, with the checker's reason.
    pub failures: Vec<String>,
    /// (claim type, how many) in order of first appearance.
    pub by_type: Vec<(String, usize)>,
}

impl Verification {
    /// The report's account of the verify outcome `r`.
    pub fn of(r: &Report) -> Verification {
        let mut by_type: Vec<(String, usize)> = Vec::new();
        for o in &r.outcomes {
            let kind = o
                .what
                .split_whitespace()
                .next()
                .unwrap_or("claim")
                .to_string();
            match by_type.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => *n += 1,
                None => by_type.push((kind, 1)),
            }
        }
        let mut failures: Vec<String> = r
            .outcomes
            .iter()
            .filter_map(|o| {
                o.result
                    .as_ref()
                    .err()
                    .map(|e| format!("claim {} ({}): {e}", o.index, o.what))
            })
            .collect();
        failures.extend(r.errors.iter().map(|e| format!("rejected: {e}")));
        Verification {
            verified: r.ok(),
            claims: r.outcomes.len(),
            claims_verified: r.outcomes.iter().filter(|o| o.result.is_ok()).count(),
            failures,
            by_type,
        }
    }
}

/// Verifies `cert` and builds its report. The document states the verification verdict first
/// (an unverified certificate's report says so in an alert before anything else).
pub fn report(cert: &Certificate, opts: &ReportOptions) -> (Verification, Document) {
    let v = Verification::of(&crate::verify::verify_certificate(cert));
    let doc = document(cert, &v, opts);
    (v, doc)
}

/// The report of `cert` given its verification `v`: every section the certificate's claims
/// and summary support, numbers as their recorded enclosures (see [`super::enclosure`]).
pub fn document(cert: &Certificate, v: &Verification, opts: &ReportOptions) -> Document {
    let model = crate::model::parse_str(&cert.model.source_toml, "certificate model");
    let mut out = vec![sections::header(cert, v)];
    match &model {
        Ok(m) => out.push(sections::model(m)),
        Err(e) => out.push(Section {
            title: "Model".into(),
            blocks: vec![Block::Alert(vec![text(format!(
                "the recorded model text does not parse: {e}"
            ))])],
        }),
    }
    out.extend(results(cert, model.as_ref().ok(), opts, true));
    out.extend(sections::legend(cert));
    out.push(sections::verification(v));
    Document {
        title: format!("hopfcert report: {}", cert.model.name),
        sections: out,
    }
}

/// The result sections both the report and the summary show, in order (the root-count
/// section only with `root_counts`): not-certified reason, stability, critical points, tails,
/// windows, verdicts and degrees (with the patterns re-derived from `model`).
fn results(
    cert: &Certificate,
    model: Option<&crate::model::Model>,
    opts: &ReportOptions,
    root_counts: bool,
) -> Vec<Section> {
    let mut out = Vec::new();
    out.extend(sections::result(cert));
    out.extend(sections::stability(cert));
    out.extend(sections::critical_points(cert, opts));
    if root_counts {
        out.extend(sections::root_counts(cert, opts));
    }
    out.extend(sections::tail(cert, opts));
    out.extend(sections::windows(cert, opts));
    let patterns = model
        .map(|m| sections::patterns(m, cert))
        .unwrap_or_default();
    out.extend(sections::verdicts(cert, &patterns));
    out.extend(sections::degrees(cert, &patterns));
    out
}

/// The summary a `certify` command prints about the certificate it wrote (no verification, no
/// provenance, no legend): the model's components, a not-certified reason, stability, the
/// critical points, the tails, windows and verdicts (`certify all --global`) and the degrees
/// with their patterns.
pub fn summary(cert: &Certificate, opts: &ReportOptions) -> Document {
    let model = crate::model::parse_str(&cert.model.source_toml, "certificate model");
    let mut out = Vec::new();
    if let Ok(m) = &model {
        out.push(sections::model(m));
    }
    out.extend(results(cert, model.as_ref().ok(), opts, false));
    Document {
        title: format!("model {}", cert.model.name),
        sections: out,
    }
}

/// `Inline::Strong` of `s`.
pub(crate) fn strong(s: impl Into<String>) -> Inline {
    Inline::Strong(s.into())
}
