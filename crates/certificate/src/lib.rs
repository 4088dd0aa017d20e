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
pub mod summary;
pub mod tail;

pub use summary::Summary;

/// The value of the `format` field.
pub const FORMAT: &str = "hopfcert-certificate";
/// The value of the `version` field (contract §3).
pub const VERSION: u32 = 1;

/// The model a certificate speaks about, recorded verbatim.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ModelRecord {
    pub name: String,
    pub kind: String,
    /// The model file's full TOML text; `verify` re-parses it.
    pub source_toml: String,
    /// Informative: the components as the model stage derived them (name, dim, multiplicity, mu, a_j).
    #[serde(default)]
    pub components: serde_json::Value,
}

/// One re-checkable claim. Tagged by `"type"` in JSON.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Claim {
    /// Existence and uniqueness of a critical point in a box, with its crossing direction.
    CriticalPoint(critical::CriticalPointClaim),
    /// Completeness of the critical set of a component up to a frequency bound.
    CriticalSetComplete(critical::CompletenessClaim),
    /// Stability of the consensus for α below a bound.
    Stability(critical::StabilityClaim),
    /// A rigorous root count in a rectangle by the argument principle.
    RootCount(roots::RootCountClaim),
    /// A degree-theoretic claim (bifurcation invariant, orbit types).
    Degree(degree::DegreeClaim),
    /// Stability windows: the unstable root count on every α-interval between critical values.
    Windows(global::WindowsClaim),
    /// Global statements per orbit type over the critical points of a windows claim.
    Verdicts(global::VerdictsClaim),
    /// Every critical point beyond a frequency bound (periodic tail) plus the head count.
    Tail(tail::TailClaim),
    /// A chart: certified unstable counts over the cells of a parameter plane.
    Chart(chart::ChartClaim),
}

/// Who wrote a certificate, from what: the tool and its version, the git revision it was built
/// from (when known), the SHA-256 of the model text and the command line. `verify` checks the
/// tool name and the hash against the recorded model text; the rest is provenance for the
/// reader (it states no mathematical claim).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
    version: u32,
    model: &'a ModelRecord,
    provenance: &'a Provenance,
    claims: &'a [Claim],
    #[serde(flatten)]
    summary: &'a Summary,
}

/// The JSON layout of a certificate, read (the summary as raw fields first).
#[derive(Deserialize)]
struct CertificateIn {
    format: String,
    version: u32,
    model: ModelRecord,
    provenance: Provenance,
    claims: Vec<Claim>,
    #[serde(flatten)]
    summary: serde_json::Map<String, serde_json::Value>,
}

impl Serialize for Certificate {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        CertificateOut {
            format: &self.format,
            version: self.version,
            model: &self.model,
            provenance: &self.provenance,
            claims: &self.claims,
            summary: &self.summary,
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Certificate {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = CertificateIn::deserialize(d)?;
        let summary = Summary::from_fields(raw.summary).map_err(serde::de::Error::custom)?;
        Ok(Certificate {
            format: raw.format,
            version: raw.version,
            model: raw.model,
            provenance: raw.provenance,
            claims: raw.claims,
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
