//! The contract's summary fields of a certificate, as types.
//!
//! The summary sits at the top level of the JSON beside `format`, `version`, `model` and
//! `claims` (contract §3). It repeats what the claims prove in the form the contract fixes, so a
//! reader needs no claim to find α̂ or a critical point; `verify` checks that every summary field
//! follows from the claims. Which fields appear depends on the command that wrote the
//! certificate; the three shapes are the variants of [`Summary`], and their fields are written in
//! a fixed order (certificates are byte-for-byte reproducible).

use indexmap::IndexMap;
use serde::{Deserialize, Serialize};

use crate::critical::{CriticalPointClaim, DecInterval};
use crate::degree::DegreeClaim;
use crate::global::{CriticalAlpha, OrbitTypeVerdict, Window};

/// The summary of a certificate: one shape per kind of command.
// One summary per certificate: the size difference between the shapes does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Summary {
    /// `certify critical|crossing|stability|all` when everything asked was certified (an empty
    /// summary is this variant with every field absent).
    Spectrum(SpectrumSummary),
    /// A command whose main claim could not be certified: `certified: false` and the reason,
    /// with whatever was certified on the way.
    NotCertified(NotCertifiedSummary),
    /// `certify roots`: the certified count in a rectangle.
    RootCount(RootCountSummary),
}

impl Default for Summary {
    fn default() -> Self {
        Summary::Spectrum(SpectrumSummary::default())
    }
}

/// Critical sets, stability and degrees (every field optional; written in this order).
/// Read through [`Summary::from_fields`], which rejects unknown fields (serde cannot do that
/// across the flattened stability part).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SpectrumSummary {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub critical_points: Option<Vec<CriticalPointEntry>>,
    /// Every critical point with β up to this bound is listed (the smallest cover of all
    /// components listed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub complete_up_to_beta: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub complete_up_to_beta_by_component: Option<IndexMap<String, String>>,
    #[serde(flatten)]
    pub stability: Option<StabilitySummary>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degree: Option<Vec<DegreeEntry>>,
    /// `certify tail`: the proven tail (or why not).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tail: Option<crate::tail::TailEntry>,
    /// `certify global`: every component's tail (proven, or why not), in model order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tails: Option<Vec<crate::tail::TailEntry>>,
    /// `certify global`: every critical α up to `alpha_max`, by increasing α.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub critical_alphas: Option<Vec<CriticalAlpha>>,
    /// `certify global`: the unstable root count on each α-window.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub windows: Option<Vec<Window>>,
    /// `certify global`: what the degree gives per orbit type (the verdicts claim's list).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orbit_types: Option<Vec<OrbitTypeVerdict>>,
}

/// The stability fields of contract §3 (`certify stability`, `certify all`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilitySummary {
    pub stable_for_alpha_below: DecInterval,
    pub first_component: String,
    pub certified: bool,
    /// `"hopf"` or `"steady_state"`.
    pub loss: String,
    /// `true` iff the stability statement includes α = 0.
    pub alpha_zero_included: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_n: Option<usize>,
}

/// A summary whose main claim is not certified.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NotCertifiedSummary {
    /// Always `false`.
    pub certified: bool,
    pub reason: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub critical_points: Option<Vec<CriticalPointEntry>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub complete_up_to_beta: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub complete_up_to_beta_by_component: Option<IndexMap<String, String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degree: Option<Vec<DegreeEntry>>,
}

/// `certify roots`: `count` roots (with multiplicity) of the component's characteristic function
/// at `alpha` inside `rect` = [re_min, re_max, im_min, im_max].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RootCountSummary {
    pub count: u64,
    pub certified: bool,
    pub component: String,
    pub alpha: String,
    pub rect: [String; 4],
    /// Contour pieces of the proof.
    pub pieces: usize,
    /// Wall time of the count (informative; not checked).
    pub seconds: f64,
}

/// The contract's entry for a critical point (`critical_points[...]`): the claim's own data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriticalPointEntry {
    pub component: String,
    pub n: usize,
    pub beta: DecInterval,
    pub alpha: DecInterval,
    pub unique: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossing: Option<CrossingEntry>,
}

/// The crossing part of a [`CriticalPointEntry`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingEntry {
    pub re_dlambda_dalpha: DecInterval,
    pub sign: i8,
    pub crossing_number: i64,
}

impl CriticalPointEntry {
    /// The entry that the claim `c` stands for (what `verify` compares a summary entry with).
    pub fn of(c: &CriticalPointClaim) -> Self {
        CriticalPointEntry {
            component: c.component.clone(),
            n: c.n,
            beta: c.beta.clone(),
            alpha: c.alpha.clone(),
            unique: true,
            crossing: c.crossing.as_ref().map(|x| CrossingEntry {
                re_dlambda_dalpha: x.re_dlambda_dalpha.clone(),
                sign: x.sign,
                crossing_number: x.crossing_number,
            }),
        }
    }
}

/// The summary entry of a degree claim (`degree[...]`): the claim's own data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DegreeEntry {
    pub component: String,
    pub n: usize,
    pub alpha: DecInterval,
    /// `true` iff this is the first Hopf point of the stability claim.
    pub first_hopf: bool,
    pub invariant_known: bool,
    pub crossings: Vec<ModeCrossing>,
    pub orbit_types: Vec<OrbitTypeEntry>,
}

/// One crossing number `t` of mode `k` on `component`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeCrossing {
    pub component: String,
    pub k: u32,
    pub t: i64,
}

/// One term of the invariant: coefficient `coeff` of the orbit type `name` of fold `fold`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrbitTypeEntry {
    pub fold: u32,
    pub name: String,
    pub coeff: i64,
    pub maximal: bool,
}

impl DegreeEntry {
    /// The entry that the degree claim `c` stands for, marked `first_hopf` as given.
    pub fn of(c: &DegreeClaim, first_hopf: bool) -> Self {
        DegreeEntry {
            component: c.component.clone(),
            n: c.n,
            alpha: c.alpha.clone(),
            first_hopf,
            invariant_known: c.invariant_known,
            crossings: c
                .components
                .iter()
                .flat_map(|r| {
                    r.crossings.iter().map(move |&(k, t)| ModeCrossing {
                        component: r.component.clone(),
                        k,
                        t,
                    })
                })
                .collect(),
            orbit_types: c
                .invariant
                .iter()
                .map(|t| OrbitTypeEntry {
                    fold: t.fold,
                    name: t.name.clone(),
                    coeff: t.coeff,
                    maximal: t.maximal,
                })
                .collect(),
        }
    }
}

impl Summary {
    /// Reads the summary fields (every top-level key of a certificate other than `format`,
    /// `version`, `model` and `claims`). The shape is chosen by its keys (`count`: a root count;
    /// `reason`: not certified; otherwise the spectral summary); an unknown key is an error.
    pub fn from_fields(fields: serde_json::Map<String, serde_json::Value>) -> Result<Self, String> {
        let shape = if fields.contains_key("count") {
            "root count"
        } else if fields.contains_key("reason") {
            "not certified"
        } else {
            "spectral"
        };
        let v = serde_json::Value::Object(fields);
        let r = match shape {
            "root count" => serde_json::from_value(v).map(Summary::RootCount),
            "not certified" => serde_json::from_value(v).map(Summary::NotCertified),
            _ => spectrum_from_value(v).map(Summary::Spectrum),
        };
        r.map_err(|e| format!("summary ({shape}): {e}"))
    }

    /// The spectral summary; `None` for the other shapes.
    pub fn spectrum(&self) -> Option<&SpectrumSummary> {
        match self {
            Summary::Spectrum(s) => Some(s),
            _ => None,
        }
    }

    /// The spectral summary, mutable; `None` for the other shapes.
    pub fn spectrum_mut(&mut self) -> Option<&mut SpectrumSummary> {
        match self {
            Summary::Spectrum(s) => Some(s),
            _ => None,
        }
    }

    /// The listed critical points (any shape that has them).
    pub fn critical_points(&self) -> Option<&Vec<CriticalPointEntry>> {
        match self {
            Summary::Spectrum(s) => s.critical_points.as_ref(),
            Summary::NotCertified(s) => s.critical_points.as_ref(),
            Summary::RootCount(_) => None,
        }
    }

    /// `complete_up_to_beta` and `complete_up_to_beta_by_component` (any shape that has them).
    pub fn completeness(&self) -> (Option<&String>, Option<&IndexMap<String, String>>) {
        match self {
            Summary::Spectrum(s) => (
                s.complete_up_to_beta.as_ref(),
                s.complete_up_to_beta_by_component.as_ref(),
            ),
            Summary::NotCertified(s) => (
                s.complete_up_to_beta.as_ref(),
                s.complete_up_to_beta_by_component.as_ref(),
            ),
            Summary::RootCount(_) => (None, None),
        }
    }

    /// The summary's degree list (any shape that has one).
    pub fn degree(&self) -> Option<&Vec<DegreeEntry>> {
        match self {
            Summary::Spectrum(s) => s.degree.as_ref(),
            Summary::NotCertified(s) => s.degree.as_ref(),
            Summary::RootCount(_) => None,
        }
    }
}

/// The spectral shape: the stability fields are all present or all absent (beside the others,
/// which `deny_unknown_fields` cannot check through the flattened part, so it is done here).
fn spectrum_from_value(v: serde_json::Value) -> Result<SpectrumSummary, serde_json::Error> {
    use serde::de::Error;
    const KNOWN: [&str; 15] = [
        "critical_points",
        "complete_up_to_beta",
        "complete_up_to_beta_by_component",
        "stable_for_alpha_below",
        "first_component",
        "certified",
        "loss",
        "alpha_zero_included",
        "first_n",
        "degree",
        "tail",
        "tails",
        "critical_alphas",
        "windows",
        "orbit_types",
    ];
    if let Some(map) = v.as_object() {
        if let Some(k) = map.keys().find(|k| !KNOWN.contains(&k.as_str())) {
            return Err(serde_json::Error::custom(format!("unknown field `{k}`")));
        }
        let stab = KNOWN[3..9].iter().filter(|k| map.contains_key(**k)).count();
        if stab != 0 && !(map.contains_key("stable_for_alpha_below") && stab >= 5) {
            return Err(serde_json::Error::custom(
                "the stability fields (stable_for_alpha_below, first_component, certified, loss, \
                 alpha_zero_included) must appear together",
            ));
        }
    }
    #[derive(Deserialize)]
    struct Raw {
        #[serde(default)]
        critical_points: Option<Vec<CriticalPointEntry>>,
        #[serde(default)]
        complete_up_to_beta: Option<String>,
        #[serde(default)]
        complete_up_to_beta_by_component: Option<IndexMap<String, String>>,
        #[serde(flatten)]
        stability: Option<StabilitySummary>,
        #[serde(default)]
        degree: Option<Vec<DegreeEntry>>,
        #[serde(default)]
        tail: Option<crate::tail::TailEntry>,
        #[serde(default)]
        tails: Option<Vec<crate::tail::TailEntry>>,
        #[serde(default)]
        critical_alphas: Option<Vec<CriticalAlpha>>,
        #[serde(default)]
        windows: Option<Vec<Window>>,
        #[serde(default)]
        orbit_types: Option<Vec<OrbitTypeVerdict>>,
    }
    let r: Raw = serde_json::from_value(v)?;
    Ok(SpectrumSummary {
        critical_points: r.critical_points,
        complete_up_to_beta: r.complete_up_to_beta,
        complete_up_to_beta_by_component: r.complete_up_to_beta_by_component,
        stability: r.stability,
        degree: r.degree,
        tail: r.tail,
        tails: r.tails,
        critical_alphas: r.critical_alphas,
        windows: r.windows,
        orbit_types: r.orbit_types,
    })
}
