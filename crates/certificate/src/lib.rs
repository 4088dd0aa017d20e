//! Certificate documents: the JSON a `certify` command writes and `verify` re-checks.
//!
//! A certificate carries the model's source text (so the checker re-derives every characteristic
//! function itself), the contract's summary fields, and a list of [`Claim`]s. Each claim records
//! enough data (boxes, subdivisions, generators) to be re-verified without search.
//! Each claim type lives in the file of the stage that produces it.

use serde::{Deserialize, Serialize};

pub mod chart;
pub mod critical;
pub mod degree;
pub mod global;
pub mod roots;
#[cfg(feature = "schema")]
pub mod schema;
pub mod summary;
pub mod tail;

pub use summary::Summary;

/// The value of the `format` field.
pub const FORMAT: &str = "hopfcert-certificate";
/// The value of the `version` field (contract §3).
pub const VERSION: u32 = 1;
/// The value of the `format_version` field: the revision of the document layout that
/// `schema/certificate.schema.json` describes (raised whenever a field is added, removed or
/// changes meaning; `verify` reads this revision only).
pub const FORMAT_VERSION: u32 = 3;

/// The model a certificate speaks about, recorded verbatim.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct ModelRecord {
    pub name: String,
    pub kind: String,
    /// The model file's full TOML text; `verify` re-parses it.
    pub source_toml: String,
    /// Informative: the components as the model stage derived them (name, dim, multiplicity, mu, a_j).
    #[serde(default)]
    pub components: serde_json::Value,
}

/// One re-checkable claim. Tagged by `"type"` in JSON. `D` is the form of a degree claim: the
/// whole [`degree::DegreeClaim`] in memory ([`Claim`]), its point with the index of its shared
/// record in a document ([`DocumentClaim`]).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[cfg_attr(feature = "schema", schemars(rename = "Claim"))]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ClaimOf<D> {
    /// Existence and uniqueness of a critical point in a box, with its crossing direction.
    CriticalPoint(critical::CriticalPointClaim),
    /// Completeness of the critical set of a component up to a frequency bound.
    CriticalSetComplete(critical::CompletenessClaim),
    /// Stability of the consensus for α below a bound.
    Stability(critical::StabilityClaim),
    /// A rigorous root count in a rectangle by the argument principle.
    RootCount(roots::RootCountClaim),
    /// A degree-theoretic claim (bifurcation invariant, orbit types).
    Degree(D),
    /// Stability windows: the unstable root count on every α-interval between critical values.
    Windows(global::WindowsClaim),
    /// Global statements per orbit type over the critical points of a windows claim.
    Verdicts(global::VerdictsClaim),
    /// Every critical point beyond a frequency bound (periodic tail) plus the head count.
    Tail(tail::TailClaim),
    /// A chart: certified unstable counts over the cells of a parameter plane.
    Chart(chart::ChartClaim),
}

/// A claim in memory: a degree claim with all its fields.
pub type Claim = ClaimOf<degree::DegreeClaim>;

/// A claim as a document lists it: a degree claim as its point and the index of its record in
/// the document's `degree_records`.
pub type DocumentClaim = ClaimOf<degree::DegreePointRef>;

impl<D> ClaimOf<D> {
    /// The same claim with its degree claim (if it is one) replaced by `f` of it.
    pub fn map_degree<E, X>(self, f: impl FnOnce(D) -> Result<E, X>) -> Result<ClaimOf<E>, X> {
        Ok(match self {
            ClaimOf::CriticalPoint(c) => ClaimOf::CriticalPoint(c),
            ClaimOf::CriticalSetComplete(c) => ClaimOf::CriticalSetComplete(c),
            ClaimOf::Stability(c) => ClaimOf::Stability(c),
            ClaimOf::RootCount(c) => ClaimOf::RootCount(c),
            ClaimOf::Degree(d) => ClaimOf::Degree(f(d)?),
            ClaimOf::Windows(c) => ClaimOf::Windows(c),
            ClaimOf::Verdicts(c) => ClaimOf::Verdicts(c),
            ClaimOf::Tail(c) => ClaimOf::Tail(c),
            ClaimOf::Chart(c) => ClaimOf::Chart(c),
        })
    }
}

/// Who wrote a certificate, from what: the tool and its version, the git revision it was built
/// from (when known), the SHA-256 of the model text and the command line. `verify` checks the
/// tool name and the hash against the recorded model text; the rest is provenance for the
/// reader (it states no mathematical claim).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// Always `"hopfcert"`.
    pub tool: String,
    pub tool_version: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub git_revision: Option<String>,
    /// SHA-256 of `model.source_toml` (lower-case hex).
    pub model_sha256: String,
    /// The command line after the program name (empty when written through the library).
    pub command: Vec<String>,
}

/// The SHA-256 of `text` in lower-case hex.
pub fn sha256_hex(text: &str) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

impl Provenance {
    /// The provenance of a certificate about the model text `source`, written by this build.
    pub fn new(source: &str) -> Self {
        Provenance {
            tool: "hopfcert".into(),
            tool_version: env!("CARGO_PKG_VERSION").into(),
            git_revision: option_env!("HOPFCERT_GIT_REVISION")
                .filter(|s| !s.is_empty())
                .map(str::to_string),
            model_sha256: sha256_hex(source),
            command: Vec::new(),
        }
    }
}

/// A whole certificate document. In JSON the summary's fields stand at the top level after
/// `claims` (contract §3); reading rejects fields that belong to no summary shape.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    pub format: String,
    /// The layout revision, [`FORMAT_VERSION`].
    pub format_version: u32,
    pub version: u32,
    pub model: ModelRecord,
    pub provenance: Provenance,
    pub claims: Vec<Claim>,
    /// The contract's summary fields (`critical_points`, `complete_up_to_beta`,
    /// `stable_for_alpha_below`, `count`, `certified`, …).
    pub summary: Summary,
}

/// The JSON layout of a certificate, written.
#[derive(Serialize)]
struct CertificateOut<'a> {
    format: &'a str,
    format_version: u32,
    version: u32,
    model: &'a ModelRecord,
    provenance: &'a Provenance,
    claims: Vec<ClaimOut<'a>>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    degree_records: Vec<degree::DegreeRecord>,
    #[serde(flatten)]
    summary: &'a Summary,
}

/// A claim written: a degree claim as its point and record index, any other as it is.
#[derive(Serialize)]
#[serde(untagged)]
enum ClaimOut<'a> {
    Degree(Box<ClaimOf<degree::DegreePointRef>>),
    Other(&'a Claim),
}

/// The claims as a document writes them, and the table of distinct degree records (in order of
/// first use, so the bytes do not depend on hashing).
fn document_claims(claims: &[Claim]) -> (Vec<ClaimOut<'_>>, Vec<degree::DegreeRecord>) {
    let mut records = Vec::new();
    let mut index: std::collections::HashMap<degree::DegreeRecord, usize> = Default::default();
    let out = claims
        .iter()
        .map(|c| match c {
            ClaimOf::Degree(d) => {
                let rec = d.record();
                let record = *index.entry(rec.clone()).or_insert_with(|| {
                    records.push(rec);
                    records.len() - 1
                });
                ClaimOut::Degree(Box::new(ClaimOf::Degree(degree::DegreePointRef {
                    component: d.component.clone(),
                    n: d.n,
                    alpha: d.alpha.clone(),
                    record,
                    resonance: d.resonance.clone(),
                })))
            }
            other => ClaimOut::Other(other),
        })
        .collect();
    (out, records)
}

/// The claims of a document with each degree claim joined to its record; `Err` names a degree
/// claim whose record index is out of range, or a record no claim uses.
fn joined_claims(
    claims: Vec<DocumentClaim>,
    records: &[degree::DegreeRecord],
) -> Result<Vec<Claim>, String> {
    let mut used = vec![false; records.len()];
    let joined = claims
        .into_iter()
        .map(|c| {
            c.map_degree(|r| {
                let rec = records.get(r.record).ok_or_else(|| {
                    format!(
                        "degree claim {} n={}: record {} is not in degree_records ({} records)",
                        r.component,
                        r.n,
                        r.record,
                        records.len()
                    )
                })?;
                used[r.record] = true;
                Ok(degree::DegreeClaim::from_parts(r, rec))
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    if let Some(i) = used.iter().position(|u| !u) {
        return Err(format!("degree_records[{i}] is used by no degree claim"));
    }
    Ok(joined)
}

/// The JSON layout of a certificate, read (the summary as raw fields first).
#[derive(Deserialize)]
struct CertificateIn {
    format: String,
    format_version: u32,
    version: u32,
    model: ModelRecord,
    provenance: Provenance,
    claims: Vec<DocumentClaim>,
    #[serde(default)]
    degree_records: Vec<degree::DegreeRecord>,
    #[serde(flatten)]
    summary: serde_json::Map<String, serde_json::Value>,
}

impl Serialize for Certificate {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let (claims, degree_records) = document_claims(&self.claims);
        CertificateOut {
            format: &self.format,
            format_version: self.format_version,
            version: self.version,
            model: &self.model,
            provenance: &self.provenance,
            claims,
            degree_records,
            summary: &self.summary,
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Certificate {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = CertificateIn::deserialize(d)?;
        let summary = Summary::from_fields(raw.summary).map_err(serde::de::Error::custom)?;
        let claims =
            joined_claims(raw.claims, &raw.degree_records).map_err(serde::de::Error::custom)?;
        Ok(Certificate {
            format: raw.format,
            format_version: raw.format_version,
            version: raw.version,
            model: raw.model,
            provenance: raw.provenance,
            claims,
            summary,
        })
    }
}

/// The decimal interval `["LO", "HI"]` of a real set: with `sig = None` each endpoint's exact
/// decimal (shortest round-trip form for doubles); with `Some(d)` the endpoints rounded outward
/// to `d` significant digits. Always `LO ≤ every point ≤ HI`.
pub fn dec_pair<R: hopfcert_interval::RealScalar>(x: &R, sig: Option<u32>) -> [String; 2] {
    let exact = x.to_decimal_pair();
    let Some(d) = sig else { return exact };
    use rug::float::Round;
    let round = |s: &str, r: Round| match hopfcert_interval::parse_decimal(s) {
        Some(q) => hopfcert_interval::rational_decimal(&q, d, r),
        None => s.to_string(),
    };
    [round(&exact[0], Round::Down), round(&exact[1], Round::Up)]
}

/// Parses one exact decimal string (`"-1.25"`, `"3e-5"`) into the rational it denotes.
pub fn parse_dec_point(s: &str) -> Result<rug::Rational, String> {
    hopfcert_interval::parse_decimal(s).ok_or_else(|| format!("{s:?} is not a finite decimal"))
}

/// Reads a double endpoint: the double nearest to the decimal `s` (the string of a double's
/// shortest or directed round-trip form gives that double back exactly).
pub fn parse_f64_endpoint(s: &str) -> Result<f64, String> {
    parse_dec_point(s)?;
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{s:?} is not finite"))
    }
}

/// The real set a recorded interval `[LO, HI]` stands for, at `prec` bits: the outward rounding
/// of the exact decimal interval (for `prec ≤ 53`: `[largest double ≤ LO, smallest double ≥ HI]`).
/// `Err` if a string is not a decimal or `LO > HI`.
pub fn parse_dec<R: hopfcert_interval::RealScalar>(
    s: &[String; 2],
    prec: u32,
) -> Result<R, String> {
    let lo = parse_dec_point(&s[0])?;
    let hi = parse_dec_point(&s[1])?;
    if lo > hi {
        return Err(format!("interval [{}, {}] has LO > HI", s[0], s[1]));
    }
    if prec <= 53 {
        let (a, b) = (
            hopfcert_interval::rat_down(&lo),
            hopfcert_interval::rat_up(&hi),
        );
        if !(a.is_finite() && b.is_finite()) {
            return Err(format!(
                "interval [{}, {}] is out of the double range",
                s[0], s[1]
            ));
        }
        return Ok(R::from_f64_bounds(a, b, 53));
    }
    Ok(R::from_rational(&lo, prec).hull(&R::from_rational(&hi, prec)))
}

fn f64_next(x: f64, up: bool) -> f64 {
    if x.is_nan() || x.is_infinite() {
        return x;
    }
    if x == 0.0 {
        let t = f64::from_bits(1);
        return if up { t } else { -t };
    }
    let b = x.to_bits();
    let away = (x > 0.0) == up;
    f64::from_bits(if away { b + 1 } else { b - 1 })
}

/// `["LO", "HI"]` for a double interval, cheaply: the shortest round-trip forms of the doubles
/// one ulp outside the endpoints, so `LO < lo` and `HI > hi` (a string that reads back as a double
/// lies within half an ulp of it).
pub fn dec_pair_f64(x: inari::Interval) -> [String; 2] {
    [
        hopfcert_interval::f64_decimal(f64_next(x.inf(), false)),
        hopfcert_interval::f64_decimal(f64_next(x.sup(), true)),
    ]
}

impl Certificate {
    /// An empty certificate about `model` (its source text recorded verbatim).
    pub fn new(model: &hopfcert_model::Model) -> Certificate {
        Certificate {
            format: FORMAT.to_string(),
            format_version: FORMAT_VERSION,
            version: VERSION,
            model: ModelRecord {
                name: model.name.clone(),
                kind: model.kind.as_str().to_string(),
                source_toml: model.source_toml.clone(),
                components: model.components_json(),
            },
            provenance: Provenance::new(&model.source_toml),
            claims: Vec::new(),
            summary: Summary::default(),
        }
    }

    /// The certificate as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}

#[cfg(test)]
mod tests {
    use super::degree::{ComponentRecord, DegreeClaim, ZeroModeSign};
    use super::*;

    fn degree(n: usize, t: i64) -> Claim {
        Claim::Degree(DegreeClaim {
            component: "V1".into(),
            n,
            alpha: [format!("{n}.5"), format!("{n}.75")],
            group_generators: vec!["(1,2)".into()],
            components: vec![ComponentRecord {
                component: "V1".into(),
                irrep: 1,
                multiplicity: 1,
                zero_mode: ZeroModeSign::Positive,
                crossings: vec![(1, t)],
            }],
            kappa: 1,
            invariant_known: true,
            invariant: Vec::new(),
            reduced: Vec::new(),
            resonance: None,
        })
    }

    fn document(claims: Vec<Claim>) -> Certificate {
        Certificate {
            format: FORMAT.into(),
            format_version: FORMAT_VERSION,
            version: VERSION,
            model: ModelRecord {
                name: "m".into(),
                kind: "k".into(),
                source_toml: String::new(),
                components: serde_json::Value::Null,
            },
            provenance: Provenance::new(""),
            claims,
            summary: Summary::default(),
        }
    }

    #[test]
    fn equal_degree_records_are_written_once_and_read_back_whole() {
        let cert = document(vec![degree(1, -1), degree(2, 1), degree(3, -1)]);
        let v = serde_json::to_value(&cert).unwrap();
        let records = v["degree_records"].as_array().unwrap();
        assert_eq!(records.len(), 2, "crossing -1 twice, +1 once");
        let refs: Vec<u64> = v["claims"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["record"].as_u64().unwrap())
            .collect();
        assert_eq!(refs, [0, 1, 0]);
        assert!(v["claims"][0].get("invariant").is_none());
        let back: Certificate = serde_json::from_value(v).unwrap();
        assert_eq!(back, cert);
    }

    #[test]
    fn a_missing_or_unused_degree_record_is_refused_on_reading() {
        let v = serde_json::to_value(document(vec![degree(1, -1), degree(2, 1)])).unwrap();
        let mut out_of_range = v.clone();
        out_of_range["claims"][1]["record"] = serde_json::json!(2);
        let e = serde_json::from_value::<Certificate>(out_of_range).unwrap_err();
        assert!(
            e.to_string().contains("record 2 is not in degree_records"),
            "{e}"
        );
        let mut unused = v;
        unused["claims"][1]["record"] = serde_json::json!(0);
        let e = serde_json::from_value::<Certificate>(unused).unwrap_err();
        assert!(
            e.to_string().contains("degree_records[1] is used by no"),
            "{e}"
        );
    }

    #[test]
    fn a_document_without_degree_claims_has_no_record_table() {
        let v = serde_json::to_value(document(Vec::new())).unwrap();
        assert!(v.get("degree_records").is_none());
    }
}
