//! Claim types of the spectral stage: critical points, completeness of the critical set, stability.
//!
//! Every interval is `["LO", "HI"]`: two decimal strings that denote exact rationals, the endpoints
//! of the set the claim speaks about. A claim's `precision_bits` says at which working precision the
//! checker re-runs it (53: inari double intervals; more: the MPFR twin).

use serde::{Deserialize, Serialize};

/// A decimal interval `["LO", "HI"]` (exact decimals, `LO ≤ HI`).
pub type DecInterval = [String; 2];

/// Crossing direction of the imaginary pair through a critical point.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct CrossingRecord {
    /// Contains `Re dλ/dα = Re(−P_α/P_λ)` over the whole box.
    pub re_dlambda_dalpha: DecInterval,
    /// The sign of every point of `re_dlambda_dalpha` (±1).
    pub sign: i8,
    /// `t = t₋ − t₊ = −sign · m_j` (dissertation convention).
    pub crossing_number: i64,
    /// The isotypic multiplicity `m_j` used for `crossing_number`.
    pub multiplicity: usize,
    /// Cross-check by root counts (the first critical points of a component).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub root_count_check: Option<RootCountCheck>,
}

/// Cross-check of a crossing number by rigorous root counts: `t_minus` (`t_plus`) roots of
/// `P(α, ·)` lie in the small rectangle `rect` (right of the imaginary axis, around iβ) at
/// `α = alpha_minus` (`alpha_plus`), by the `root_count` claims of this certificate with exactly
/// these α and rectangle; then `(t_minus − t_plus) · m_j = crossing_number`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct RootCountCheck {
    pub alpha_minus: String,
    pub alpha_plus: String,
    pub rect: super::roots::RectRecord,
    pub t_minus: u64,
    pub t_plus: u64,
}

/// Claim: in the box `alpha × beta` there is exactly one zero (α, β) of
/// `F(α, β) = (Re P_j, Im P_j)(α, iβ)`, proven by the Krawczyk test `K(X) ⊂ int X` (midpoint of
/// X, preconditioner the inverse of the midpoint Jacobian in double precision); `alpha > 0`,
/// `beta > 0`. With `crossing`, the recorded enclosure of `Re dλ/dα` holds on the box.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct CriticalPointClaim {
    pub component: String,
    /// Index by increasing β among the critical points of the component, from 1.
    pub n: usize,
    pub alpha: DecInterval,
    pub beta: DecInterval,
    /// Working precision of the check (53 = double intervals).
    pub precision_bits: u32,
    /// When `--digits D` was asked: every interval of the claim is certified to D digits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub digits: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossing: Option<CrossingRecord>,
}

/// What was proven about one piece `[lo, hi]` of the β-cover. Below,
/// `P = Q(λ) + α R(λ)`, `g(β) = Im(Q(iβ) · conj R(iβ))`; every critical point has `g(β) = 0`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "proof", rename_all = "snake_case")]
pub enum PieceProof {
    /// `g ≠ 0` on the piece (enclosure of g excludes 0).
    GNonzero,
    /// `Re(Q conj R) > 0` on the piece: any zero would need `α = −Re(Q conj R)/|R|² < 0`.
    AlphaNegative,
    /// The piece starts at 0, where `g(0) = 0` (real coefficients), and `g' ≠ 0` on it:
    /// no zero of g in `(0, hi]`.
    MonotoneFromZero,
    /// `g' ≠ 0` on the piece and g has the same strict sign at both ends: no zero of g.
    MonotoneNoSignChange,
    /// `R(iβ_k) = 0` at `β_k = 2πk/τ` (every term of R has the kernel `(1 − e^{−λτ})/λ`),
    /// `Q(iβ_k) ≠ 0`, and `g' ≠ 0` on the hull of the piece and β_k: the only zero of g in the
    /// piece is β_k, where `P = Q ≠ 0`.
    RZero { k: u64 },
    /// `g' ≠ 0` on the piece (at most one zero of g), and the critical-point claim `n` of this
    /// component has its β-interval inside the piece: that is the only critical point here.
    CriticalPoint { n: usize },
    /// `g' ≠ 0` on the piece, and the Krawczyk box (inside the piece) holds the zero of g with
    /// `α < 0`: no critical point.
    NegativeAlphaZero {
        alpha: DecInterval,
        beta: DecInterval,
    },
}

/// One piece `[lo, hi]` of the cover of `[0, beta_max]`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Piece {
    pub lo: String,
    pub hi: String,
    #[serde(flatten)]
    pub proof: PieceProof,
}

/// Claim: the critical points of `component` with `0 < β ≤ beta_max` are exactly the
/// critical-point claims `1..=count` of that component. The pieces are contiguous, start at 0,
/// end at `beta_max`, and each carries its proof (double-precision intervals).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct CompletenessClaim {
    pub component: String,
    pub beta_max: String,
    pub count: usize,
    pub pieces: Vec<Piece>,
}

/// One component's part of the stability proof.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StabilityComponent {
    pub component: String,
    /// Every root λ of `P_j(α, ·)` with `Re λ ≥ 0` and `α ∈ [0, alpha_hat_hi]` has
    /// `|λ| < frequency_bound` (exact; `verify` re-proves it with the a-priori modulus bound), so
    /// every imaginary root `iβ` there has `|β| < frequency_bound`.
    pub frequency_bound: String,
    /// The steady-state α (`P_j(α, 0) = 0`, α > 0) when there is one; otherwise
    /// `P_j(α, 0) ≠ 0` for all `α ∈ [0, alpha_hat]` (checked by `verify`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steady_state_alpha: Option<DecInterval>,
}

/// Claim: for every α in `[0, α̂)` no characteristic root of any component has `Re λ ≥ 0`, where
/// `α̂ ∈ alpha_hat` is the smallest critical α (Hopf) or the steady-state α, whichever is first.
/// Composition: per component, a root count 0 at α = 0 in the right half-plane (a `root_count`
/// claim), completeness of the critical set up to the frequency bound, and every critical point
/// there has `α ≥ α̂`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StabilityClaim {
    pub alpha_hat: DecInterval,
    pub first_component: String,
    /// `"hopf"` (a pair iβ crosses) or `"steady_state"` (a real root crosses at 0).
    pub loss: String,
    /// For `"hopf"`: the critical point `n` of `first_component` that attains `α̂`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_n: Option<usize>,
    pub components: Vec<StabilityComponent>,
    /// When `P_j(0, 0) = 0` (a root at λ = 0 for α = 0, e.g. Wright's equation): the root counts
    /// are at this α in `(0, α̂)` and the claim is for every α in `(0, α̂)` (0 excluded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base_alpha: Option<String>,
}
