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
