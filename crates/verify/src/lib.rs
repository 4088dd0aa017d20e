//! The independent checker behind `hopfcert verify` (trusted base).
//!
//! Depends only on `interval`, `charfn`, `model` (and `groups` for degree claims) — never on the
//! code that found the answers (`spectrum`, `degree` search code). It re-parses the model text
//! recorded in the certificate, rebuilds the characteristic functions, re-checks every claim from
//! its recorded data, and checks that the contract's summary fields agree with the claims.
//!
//! Degree claims: the coefficients are re-checked by `degree::claim::check_claim` through twisted
//! marks (fixed-point dimensions from characters — not the recurrence that produced them), the
//! claim's α and mode-1 crossing number are tied to the certificate's critical-point claim, and
//! its resonance record (every mode k below the a-priori frequency bound excluded by interval
//! evaluation or matched to a critical point of the certificate) by [`degree`].

pub mod certified;
pub mod chart;
pub mod chart_dhopf;
pub mod chart_krawczyk;
pub mod critical;
pub mod degree;
pub mod global;
pub mod incremental;
pub mod index;
pub mod roots;
pub mod summary;
pub mod tail;
pub mod tail_degrees;

use hopfcert_certificate::{Certificate, Claim, FORMAT, FORMAT_VERSION, VERSION};
use hopfcert_model::Model;

/// What a stage checker sees: the re-parsed model, the whole certificate and its claims indexed
/// by key.
pub struct Context<'a> {
    pub model: &'a Model,
    pub cert: &'a Certificate,
    pub index: &'a index::Index<'a>,
}

/// The largest certificate `parse_certificate` reads: 256 MiB (the committed certificates are
/// about 200 KB; a windows certificate of a ring of 160 agents a few MB).
pub const MAX_CERTIFICATE_BYTES: usize = 256 << 20;

/// The outcome of re-checking one claim.
#[derive(Clone, Debug)]
pub struct ClaimOutcome {
    /// 0-based position in `claims`.
    pub index: usize,
    /// Short description (`critical_point V2 n=1`, …).
    pub what: String,
    /// `Err(reason)` if the claim failed.
    pub result: Result<(), String>,
}

/// The outcome of verifying one certificate.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub outcomes: Vec<ClaimOutcome>,
    /// Failures that belong to no single claim (model text, summary fields).
    pub errors: Vec<String>,
}

impl Report {
    /// `true` iff every claim and every summary field verified.
    pub fn ok(&self) -> bool {
        self.errors.is_empty() && self.outcomes.iter().all(|o| o.result.is_ok())
    }
}

/// A certificate that cannot even be read (exit code 2).
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error("{0}")]
    Io(String),
    #[error("not a hopfcert certificate: {0}")]
    Format(String),
}

/// The `format_version` of a JSON object, if it has a numeric one (read past every other field).
fn layout_of(text: &str) -> Option<u32> {
    let v: serde_json::Value = serde_json::from_str(text).ok()?;
    u32::try_from(v.get("format_version")?.as_u64()?).ok()
}

/// Parses certificate JSON; `Err` if it is not JSON of the certificate format, or its `format`,
/// `format_version` or `version` is not the one this checker reads, or the text is longer than
/// [`MAX_CERTIFICATE_BYTES`] (read nothing of it).
pub fn parse_certificate(text: &str) -> Result<Certificate, ReadError> {
    if text.len() > MAX_CERTIFICATE_BYTES {
        return Err(ReadError::Format(format!(
            "the certificate is {} bytes, more than the limit of {MAX_CERTIFICATE_BYTES} bytes \
             (256 MiB)",
            text.len()
        )));
    }
    let cert: Certificate = serde_json::from_str(text).map_err(|e| match layout_of(text) {
        // another layout revision fails to parse as this one: say so rather than which field
        Some(v) if v != FORMAT_VERSION => ReadError::Format(format!(
            "format_version {v} is not supported (this checker reads {FORMAT_VERSION})"
        )),
        _ => ReadError::Format(e.to_string()),
    })?;
    if cert.format != FORMAT {
        return Err(ReadError::Format(format!(
            "format is {:?}, expected {FORMAT:?}",
            cert.format
        )));
    }
    if cert.format_version != FORMAT_VERSION {
        return Err(ReadError::Format(format!(
            "format_version {} is not supported (this checker reads {FORMAT_VERSION})",
            cert.format_version
        )));
    }
    if cert.version != VERSION {
        return Err(ReadError::Format(format!(
            "version {} is not supported (expected {VERSION})",
            cert.version
        )));
    }
    Ok(cert)
}

/// Reads a certificate's text from `r`, at most [`MAX_CERTIFICATE_BYTES`]: `Err` naming the
/// limit for a longer input (without reading beyond it), or for text that is not UTF-8.
pub fn read_certificate_text(r: impl std::io::Read) -> Result<String, ReadError> {
    use std::io::Read;
    let mut buf = Vec::new();
    let limit = MAX_CERTIFICATE_BYTES as u64 + 1;
    r.take(limit)
        .read_to_end(&mut buf)
        .map_err(|e| ReadError::Io(e.to_string()))?;
    if buf.len() > MAX_CERTIFICATE_BYTES {
        return Err(ReadError::Format(format!(
            "the certificate is longer than the limit of {MAX_CERTIFICATE_BYTES} bytes (256 MiB)"
        )));
    }
    String::from_utf8(buf).map_err(|e| ReadError::Format(format!("not UTF-8 text: {e}")))
}

fn describe(c: &Claim) -> String {
    match c {
        Claim::CriticalPoint(p) => format!("critical_point {} n={}", p.component, p.n),
        Claim::CriticalSetComplete(p) => {
            format!(
                "critical_set_complete {} up to β = {}",
                p.component, p.beta_max
            )
        }
        Claim::Stability(s) => format!("stability for α below {:?}", s.alpha_hat),
        Claim::RootCount(_) => "root_count".to_string(),
        Claim::Degree(d) => format!("degree {} n={}", d.component, d.n),
        Claim::Windows(w) => format!("stability windows for α ≤ {}", w.alpha_max),
        Claim::Verdicts(v) => format!("global verdicts for α ≤ {}", v.alpha_max),
        Claim::Chart(c) => format!("chart {} × {}, {} cells", c.x.name, c.y.name, c.cells.len()),
        Claim::Tail(t) => format!("tail {} from β = {}", t.component, t.from_beta),
    }
}

/// The outcome of every distinct degree record checked so far: a record (the point-independent
/// part of a degree claim, shared by many points) is checked once; each claim's own part (its
/// zero-mode signs at its α) is checked every time.
#[derive(Default)]
struct DegreeRecords {
    checked:
        std::collections::HashMap<hopfcert_certificate::degree::DegreeRecord, Result<(), String>>,
}

impl DegreeRecords {
    /// `Ok` iff `c` re-checks as [`hopfcert_degree::claim::check_claim_in`] would: its zero-mode
    /// signs at its α, and its record (from the cache when a claim with the same record was
    /// checked before: the record check reads the record and the model only).
    fn check(
        &mut self,
        sys: &hopfcert_degree::classify::SymmetricSystem,
        model: &hopfcert_model::Model,
        c: &hopfcert_certificate::degree::DegreeClaim,
    ) -> Result<(), String> {
        use hopfcert_degree::claim::{check_record_in, check_zero_modes_at};
        check_zero_modes_at(model, c).map_err(|e| e.to_string())?;
        self.checked
            .entry(c.record())
            .or_insert_with(|| check_record_in(sys, model, c).map_err(|e| e.to_string()))
            .clone()
    }
}

/// Ties a degree claim to the certificate's own critical-point claims: if the certificate holds
/// the critical point (`component`, `n`) with a crossing, the degree claim's α must be that
/// point's α-interval and its mode-1 crossing number on `component` must be that point's. `Err`
/// with the reason on a mismatch; `Ok` when the certificate has no such point (nothing to tie).
fn check_degree_against_points(
    c: &hopfcert_certificate::degree::DegreeClaim,
    ctx: &Context,
) -> Result<(), String> {
    let Some(p) = ctx.index.point(&c.component, c.n) else {
        return Ok(());
    };
    if p.alpha != c.alpha {
        return Err(format!(
            "α {:?} differs from the critical point's {:?}",
            c.alpha, p.alpha
        ));
    }
    if let Some(x) = &p.crossing {
        let t: i64 = c
            .components
            .iter()
            .filter(|r| r.component == c.component)
            .flat_map(|r| r.crossings.iter())
            .filter(|(k, _)| *k == 1)
            .try_fold(0i64, |s, (_, t)| s.checked_add(*t))
            .ok_or("the mode-1 crossing numbers overflow")?;
        if t != x.crossing_number {
            return Err(format!(
                "mode-1 crossing number {t} on {} differs from the critical point's {}",
                c.component, x.crossing_number
            ));
        }
    }
    Ok(())
}

/// A certificate verifies only if it claims something: one without claims, or whose summary
/// says "not certified", fails (a CI gate must not pass on it); its provenance names hopfcert
/// and the hash of the recorded model text.
fn check_not_vacuous(cert: &Certificate) -> Vec<String> {
    let mut errs = Vec::new();
    if cert.claims.is_empty() {
        errs.push("the certificate holds no claim: nothing is verified".to_string());
    }
    let p = &cert.provenance;
    if p.tool != "hopfcert" {
        errs.push(format!("provenance.tool is {:?}, not \"hopfcert\"", p.tool));
    }
    if p.model_sha256 != hopfcert_certificate::sha256_hex(&cert.model.source_toml) {
        errs.push("provenance.model_sha256 is not the SHA-256 of model.source_toml".into());
    }
    if let hopfcert_certificate::Summary::NotCertified(s) = &cert.summary {
        errs.push(format!(
            "the certificate says its result is not certified: {}",
            s.reason
        ));
    }
    errs
}

/// The model record's copies (`name`, `kind`, `components`) are those of the re-parsed model
/// text; one message per field that differs.
fn check_model_record(cert: &Certificate, model: &Model) -> Vec<String> {
    let r = &cert.model;
    let mut errs = Vec::new();
    if r.name != model.name {
        errs.push(format!(
            "model.name {:?} is not the model text's name {:?}",
            r.name, model.name
        ));
    }
    if r.kind != model.kind.as_str() {
        errs.push(format!(
            "model.kind {:?} is not the model text's kind {:?}",
            r.kind,
            model.kind.as_str()
        ));
    }
    if r.components != model.components_json() {
        errs.push("model.components differs from the components of the model text".into());
    }
    errs
}

/// Re-checks every claim and the summary fields of `cert`. Never panics on bad data: every
/// problem becomes a failed claim or an error in the report.
pub fn verify_certificate(cert: &Certificate) -> Report {
    verify_with(cert, &mut Reuse::default())
}

/// The known outcome of claim `i` (`None`: re-check it).
pub(crate) type KnownOutcome<'r> = dyn Fn(usize, &Claim) -> Option<Result<(), String>> + 'r;

/// How [`verify_with`] may skip work: a claim whose earlier outcome `outcome` gives (a claim
/// known to re-check the same way) is not re-checked, and when `log` is set the keys each
/// claim's check read from the index are returned in `reads`. `system` and `records` are the
/// degree data of the model's Γ and the degree records already checked, each a function of
/// the model text (and the record) only, so they may be carried from certificate to
/// certificate with the same model text.
#[derive(Default)]
pub(crate) struct Reuse<'r> {
    pub outcome: Option<&'r KnownOutcome<'r>>,
    pub log: bool,
    pub reads: Vec<Vec<index::Key>>,
    pub system: std::cell::OnceCell<
        Result<hopfcert_degree::classify::SymmetricSystem, hopfcert_degree::DegreeError>,
    >,
    records: DegreeRecords,
}

/// [`verify_certificate`] with the short cuts of `reuse`; the same report whenever every
/// outcome `reuse` gives is the one re-checking that claim of `cert` gives.
pub(crate) fn verify_with(cert: &Certificate, reuse: &mut Reuse) -> Report {
    let mut report = Report::default();
    let model =
        match hopfcert_model::parse_str(&cert.model.source_toml, "certificate model.source_toml") {
            Ok(m) => m,
            Err(e) => {
                report
                    .errors
                    .push(format!("the recorded model does not parse: {e}"));
                return report;
            }
        };
    let (index, duplicates) = match reuse.log {
        true => index::Index::build_logged(&cert.claims),
        false => index::Index::build(&cert.claims),
    };
    report.errors.extend(duplicates);
    report.errors.extend(check_model_record(cert, &model));
    let ctx = Context {
        model: &model,
        cert,
        index: &index,
    };
    reuse.reads.clear();
    for (i, claim) in cert.claims.iter().enumerate() {
        let known = reuse.outcome.and_then(|f| f(i, claim));
        let result = known.unwrap_or_else(|| check_claim(claim, &ctx, reuse));
        reuse.reads.push(index.take_reads());
        report.outcomes.push(ClaimOutcome {
            index: i,
            what: describe(claim),
            result,
        });
    }
    report.errors.extend(summary::check_summary(&ctx));
    report.errors.extend(check_not_vacuous(cert));
    report.errors.extend(certified::check_certified_flags(&ctx));
    report.errors.extend(tail::check_tail_summary(&ctx));
    report
}

/// Re-checks one claim of `ctx.cert` (the degree data from `reuse`'s caches).
fn check_claim(claim: &Claim, ctx: &Context, reuse: &mut Reuse) -> Result<(), String> {
    let model = ctx.model;
    let system = || {
        reuse
            .system
            .get_or_init(|| hopfcert_degree::claim::system_of(model))
            .as_ref()
            .map_err(|e| e.to_string())
    };
    match claim {
        Claim::CriticalPoint(c) => critical::check_critical_point(c, ctx),
        Claim::CriticalSetComplete(c) => critical::check_completeness(c, ctx),
        Claim::Stability(c) => critical::check_stability(c, ctx),
        Claim::RootCount(c) => roots::check_root_count(c, model),
        Claim::Windows(c) => global::check_windows(c, ctx),
        Claim::Verdicts(c) => system().and_then(|sys| global::check_verdicts(c, ctx, sys)),
        Claim::Degree(c) => {
            let sys = system()?;
            reuse
                .records
                .check(sys, model, c)
                .and_then(|()| check_degree_against_points(c, ctx))
                .and_then(|()| degree::check_resonance(c, ctx))
        }
        Claim::Tail(c) => tail::check_tail(c, ctx),
        Claim::Chart(c) => chart::check_chart(c, model),
    }
}
