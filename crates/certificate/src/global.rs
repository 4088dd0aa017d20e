//! Claim types of the global layer: stability windows over α.
//!
//! A windows claim orders every critical α of every component up to `alpha_max` (Hopf points and
//! steady states) and states, on every open α-interval between consecutive critical values, the
//! number of characteristic roots with `Re λ > 0`, counted with multiplicity over the whole
//! system (a root of component j counts `weight = dim_j · m_j` times).

use serde::{Deserialize, Serialize};

use crate::critical::DecInterval;

/// Claim: for every α in `(0, alpha_max]` that is not one of `critical_alphas`, the system has
/// exactly the stated number of roots with `Re λ > 0`, piecewise constant on the `windows`.
///
/// Composition (each part re-checked by `verify`): per component, a frequency bound valid for
/// α ∈ [0, alpha_max] (no root with `Re λ ≥ 0` has `|λ| ≥ frequency_bound`) and the critical set
/// complete up to it, so every imaginary-axis root for α ≤ alpha_max is a listed critical point
/// (or λ = 0 at the steady state); the listed α-enclosures are pairwise disjoint and ordered; at
/// `base_alpha`, a right-half-plane root count per component anchors the count; across each
/// critical α the count changes by `2 · weight · sign` (a Hopf pair, `sign` of Re dλ/dα) or
/// `weight · sign` (a real root through 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowsClaim {
    /// The α range's upper end (exact decimal), not inside any critical α enclosure.
    pub alpha_max: String,
    /// Where the anchor counts are taken (exact decimal in `[0, first critical α)`).
    pub base_alpha: String,
    pub components: Vec<WindowComponent>,
    /// Every critical α ≤ alpha_max, by increasing α.
    pub critical_alphas: Vec<CriticalAlpha>,
    /// The windows between consecutive critical α (one more than `critical_alphas`).
    pub windows: Vec<Window>,
    /// Direct right-half-plane counts inside some windows (cross-checks of the propagation).
    pub checks: Vec<WindowCheck>,
}

/// One component's part of a windows claim.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowComponent {
    pub component: String,
    /// `dim · multiplicity`: how often each root of this component's P_j is a root of the system.
    pub weight: u64,
    /// Exact decimal: every root with `Re λ ≥ 0`, for any α ∈ [0, alpha_max], has `|λ|` below it.
    pub frequency_bound: String,
    /// The right-half-plane root count of P_j at `base_alpha` (a `root_count` claim).
    pub base_count: u64,
}

/// One critical α: a Hopf point (`n` = its index in the component's critical set) or a
/// steady state (`n` absent: a real root through λ = 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CriticalAlpha {
    pub component: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n: Option<usize>,
    pub alpha: DecInterval,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<DecInterval>,
    /// The sign of dλ/dα at the crossing root (Re dλ/dα for a Hopf pair).
    pub sign: i8,
    /// For a Hopf point: the critical point's crossing number t = −sign · m_j.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossing_number: Option<i64>,
    /// The change of the system's unstable count across this α.
    pub change: i64,
}

/// An α-window: the count holds on the open interval between the two critical values around
/// it; `alpha` = [FROM, TO] are inner bounds (the upper end of the critical α enclosure before,
/// the lower end of the one after; 0 and alpha_max at the ends).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Window {
    pub alpha: DecInterval,
    pub unstable_roots: u64,
}

/// A direct count at `alpha` inside window `window`: Σ weight · (root count of each component).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowCheck {
    pub window: usize,
    pub alpha: String,
    pub unstable_roots: u64,
}
