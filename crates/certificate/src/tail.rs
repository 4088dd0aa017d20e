//! The tail claim: every critical point beyond a frequency bound, by the periodic structure of
//! the characteristic function at large β (`certify tail`).
//!
//! Notation (see `charfn::axis_series`): `P = Q + αR`, `θ = β mod T`, `ε = 1/β`; `Ĝ`, `Â`, `D̂`
//! are `g = Im(QR̄)`, `a = Re(QR̄)` and the crossing expression `d` each divided by its leading
//! power of β, polynomials in ε with trigonometric coefficients in θ; `L = ∂θĜ − ε²∂εĜ` is the
//! derivative of Ĝ along `β ↦ (β mod T, 1/β)`. Every box below is `[lo, hi] × [0, eps_max]`.

use serde::{Deserialize, Serialize};

use super::critical::DecInterval;

/// What was proven on one θ-box (for every ε in `[0, eps_max]`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "proof", rename_all = "snake_case")]
pub enum TailBoxProof {
    /// `Ĝ ≠ 0`: no zero of g, no critical point.
    Exclude,
    /// `Â > 0`: every zero of g has `R ≠ 0` and `α = −a/|R|² < 0`: no critical point.
    AlphaNegative,
    /// Every term of R has the kernel `(1 − e^{−λτ})/λ` with one τ, the box holds
    /// `θ₀ = 2πj/τ` (j may be negative; R(iβ) = 0 exactly for every β ≡ θ₀ mod T), `L ≠ 0` (at most one zero of g
    /// per period) and `Q̂(θ₀, ε) ≠ 0`: the only zero of g is the zero of R, where `P = Q ≠ 0`.
    RZero { j: i64 },
    /// `L` and `∂θĜ` have strict signs, `Ĝ` has strict opposite signs at `lo` and `hi`, `Â < 0`,
    /// `D̂` has the strict sign `sign`: exactly one critical point per period, simple, `α > 0`,
    /// `sign(Re dλ/dα) = sign`. Simple: there `g′(β) = β^top·L ≠ 0`, and at a zero of P
    /// `g′ = Re(R̄·P_λ)` is the Jacobian determinant of `(Re P, Im P)` in `(α, β)`, so the zero
    /// is nondegenerate (Krawczyk-unique in a small box) and `P_λ ≠ 0` (a simple root in λ). `limit_root` encloses the zero of `Ĝ(·, 0)` in the box (a strict
    /// sign change of `Ĝ(·, 0)` at its ends); `l` is its index in the claim's `limit_roots`.
    Root {
        l: usize,
        sign: i8,
        limit_root: DecInterval,
    },
}

/// One θ-box `[lo, hi]` (exact decimals of doubles) with its proof.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TailBox {
    pub lo: String,
    pub hi: String,
    #[serde(flatten)]
    pub proof: TailBoxProof,
}

/// Claim: for `β > from_beta` the critical points of `component` are exactly one in each
/// β-interval `kT + [lo, hi]` of a `root` box lying above `from_beta` (so `points_per_period` in
/// every period of length `T = 2π/delay_unit`), each simple, with `α > 0` and the box's crossing
/// sign; the critical points with `0 < β ≤ from_beta` are the `head_count` points of the
/// component's completeness claim up to `from_beta` (same certificate).
///
/// The boxes are contiguous from `theta_start`; the last one holds `theta_start + T` in its
/// interior and is `exclude` or `alpha_negative`; `from_beta − kT` (k the integer with
/// `theta_start ≤ from_beta − kT < theta_start + T`) lies in the interior of a box that is not a
/// `root` box; `from_beta · eps_max ≥ 1`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TailClaim {
    pub component: String,
    /// The largest number of which every delay is an integer multiple (exact).
    pub delay_unit: String,
    /// Encloses `T = 2π/delay_unit`.
    pub period: DecInterval,
    /// ε₀: the box proofs hold for every `ε ∈ [0, eps_max]`.
    pub eps_max: String,
    pub from_beta: String,
    pub head_count: usize,
    pub theta_start: String,
    pub boxes: Vec<TailBox>,
    pub points_per_period: usize,
    /// The zeros θ̃_l of the limit `Ĝ(·, 0)` with α > 0, reduced to `[0, T)`, increasing.
    pub limit_roots: Vec<DecInterval>,
    /// `signs[l]`: the sign of `Re dλ/dα` at every tail point with `β ≡ θ_l(1/β)`.
    pub signs: Vec<i8>,
    /// `upsilon[l]` encloses `D̂(θ̃_l, 0)`, the limit of the scaled crossing expression at the
    /// limit root (the periodic limiting sequence Υ up to a positive factor; sign `signs[l]`).
    pub upsilon: Vec<DecInterval>,
    /// `−signs[l] · multiplicity`.
    pub crossing_numbers: Vec<i64>,
    pub multiplicity: usize,
    /// The sum of `crossing_numbers` (one period).
    pub sum_per_period: i64,
}

/// The contract's `tail` summary entry: a proven tail (the claim's own data plus the head's
/// signs, so `verify` can compare them), or `certified: false` with the reason.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct TailEntry {
    pub component: String,
    pub certified: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<DecInterval>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points_per_period: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from_beta: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head_count: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limit_roots: Option<Vec<DecInterval>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub signs: Option<Vec<i8>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossing_numbers: Option<Vec<i64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sum_per_period: Option<i64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps_max: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upsilon: Option<Vec<DecInterval>>,
    /// The crossing signs of the head's points 1..=head_count (see [`head_signs`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub head_signs: Option<Vec<i8>>,
}

impl TailEntry {
    /// The entry of the proven tail `c` whose head's signs are `head_signs`.
    pub fn of(c: &TailClaim, head_signs: Vec<i8>) -> Self {
        TailEntry {
            component: c.component.clone(),
            certified: true,
            reason: None,
            period: Some(c.period.clone()),
            points_per_period: Some(c.points_per_period),
            from_beta: Some(c.from_beta.clone()),
            head_count: Some(c.head_count),
            limit_roots: Some(c.limit_roots.clone()),
            signs: Some(c.signs.clone()),
            crossing_numbers: Some(c.crossing_numbers.clone()),
            sum_per_period: Some(c.sum_per_period),
            eps_max: Some(c.eps_max.clone()),
            upsilon: Some(c.upsilon.clone()),
            head_signs: Some(head_signs),
        }
    }

    /// The entry of a tail that is not proven.
    pub fn not_certified(component: &str, reason: String) -> Self {
        TailEntry {
            component: component.to_string(),
            certified: false,
            reason: Some(reason),
            period: None,
            points_per_period: None,
            from_beta: None,
            head_count: None,
            limit_roots: None,
            signs: None,
            crossing_numbers: None,
            sum_per_period: None,
            eps_max: None,
            upsilon: None,
            head_signs: None,
        }
    }
}

/// The crossing signs of the head's critical points `1..=head_count` of `component` as the
/// certificate's critical-point claims record them (0 where a point has no crossing record or
/// no claim): the summary's `head_signs`.
pub fn head_signs(component: &str, head_count: usize, claims: &[super::Claim]) -> Vec<i8> {
    (1..=head_count)
        .map(|n| {
            claims
                .iter()
                .find_map(|c| match c {
                    super::Claim::CriticalPoint(p) if p.component == component && p.n == n => {
                        Some(p.crossing.as_ref().map(|x| x.sign).unwrap_or(0))
                    }
                    _ => None,
                })
                .unwrap_or(0)
        })
        .collect()
}
