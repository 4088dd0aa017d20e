//! Certificate documents: the JSON a `certify` command writes and `verify` re-checks.
//!
//! A certificate carries the model's source text (so the checker re-derives every characteristic
//! function itself), the contract's summary fields, and a list of [`Claim`]s. Each claim records
//! enough data (boxes, subdivisions, generators) to be re-verified without search.
//! Each claim type lives in the file of the stage that produces it.

use serde::{Deserialize, Serialize};

pub mod critical;
pub mod degree;
pub mod roots;
pub mod tail;

/// The value of the `format` field.
pub const FORMAT: &str = "hopfcert-certificate";
/// The value of the `version` field.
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
    /// Every critical point beyond a frequency bound (periodic tail) plus the head count.
    Tail(tail::TailClaim),
}

/// A whole certificate document.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Certificate {
    pub format: String,
    pub version: u32,
    pub model: ModelRecord,
    pub claims: Vec<Claim>,
    /// The contract's summary fields (`critical_points`, `complete_up_to_beta`,
    /// `stable_for_alpha_below`, `count`, `certified`, …), kept at the top level of the JSON.
    #[serde(flatten)]
    pub summary: serde_json::Map<String, serde_json::Value>,
}

/// The decimal interval `["LO", "HI"]` of a real set: with `sig = None` each endpoint's exact
/// decimal (shortest round-trip form for doubles); with `Some(d)` the endpoints rounded outward
/// to `d` significant digits. Always `LO ≤ every point ≤ HI`.
pub fn dec_pair<R: crate::interval::RealScalar>(x: &R, sig: Option<u32>) -> [String; 2] {
    let exact = x.to_decimal_pair();
    let Some(d) = sig else { return exact };
    use rug::float::Round;
    let round = |s: &str, r: Round| match crate::interval::parse_decimal(s) {
        Some(q) => crate::interval::rational_decimal(&q, d, r),
        None => s.to_string(),
    };
    [round(&exact[0], Round::Down), round(&exact[1], Round::Up)]
}

/// Parses one exact decimal string (`"-1.25"`, `"3e-5"`) into the rational it denotes.
pub fn parse_dec_point(s: &str) -> Result<rug::Rational, String> {
    crate::interval::parse_decimal(s).ok_or_else(|| format!("{s:?} is not a finite decimal"))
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
pub fn parse_dec<R: crate::interval::RealScalar>(s: &[String; 2], prec: u32) -> Result<R, String> {
    let lo = parse_dec_point(&s[0])?;
    let hi = parse_dec_point(&s[1])?;
    if lo > hi {
        return Err(format!("interval [{}, {}] has LO > HI", s[0], s[1]));
    }
    if prec <= 53 {
        let (a, b) = (crate::interval::rat_down(&lo), crate::interval::rat_up(&hi));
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
        crate::interval::f64_decimal(f64_next(x.inf(), false)),
        crate::interval::f64_decimal(f64_next(x.sup(), true)),
    ]
}

impl Certificate {
    /// An empty certificate about `model` (its source text recorded verbatim).
    pub fn new(model: &crate::model::Model) -> Certificate {
        Certificate {
            format: FORMAT.to_string(),
            version: VERSION,
            model: ModelRecord {
                name: model.name.clone(),
                kind: model.kind.as_str().to_string(),
                source_toml: model.source_toml.clone(),
                components: model.components_json(),
            },
            claims: Vec::new(),
            summary: serde_json::Map::new(),
        }
    }

    /// The certificate as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}
