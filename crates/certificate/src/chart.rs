//! The chart claim: a rectangle of a parameter plane cut into cells, each with a certified
//! unstable root count valid on the whole cell, or marked "boundary" (not certified).
//!
//! The plane is spanned by two parameters (`alpha` or a model parameter, delays included). The rectangle is cut
//! into `x.cells × y.cells` grid cells; each grid cell is refined as a quadtree up to
//! `max_depth`, and every leaf is one [`ChartCell`]. A counted leaf carries, per component, a
//! half-plane root count on `Re λ ≥ 0` proven uniformly over the leaf's box.

use serde::{Deserialize, Serialize};

use crate::critical::Piece;
use crate::roots::RootCountClaim;

/// One axis of a chart: the parameter, its range (exact strings) and the number of grid cells.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ChartAxis {
    /// `alpha` or the name of a model parameter (a coefficient, a delay or a window).
    pub name: String,
    pub lo: String,
    pub hi: String,
    pub cells: u32,
}

/// Claim: for every leaf with `unstable = Some(k)`, at every parameter point of the leaf's box
/// (the other parameters as in the model, α = `alpha` unless α is an axis), no characteristic
/// root of the listed components lies on the imaginary axis and `k = Σ_j dim_j · m_j · count_j`
/// roots (with multiplicity) lie in `Re λ > 0`. Leaves with `unstable = None` claim nothing.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ChartClaim {
    pub x: ChartAxis,
    pub y: ChartAxis,
    /// What the leaves certify (absent: `stability`).
    #[serde(default, skip_serializing_if = "ChartWhat::is_stability")]
    pub what: ChartWhat,
    /// α (exact) when neither axis is `alpha` (a stability chart only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<String>,
    /// The components counted, as the model names them.
    pub components: Vec<String>,
    /// Quadtree depth bound of the refinement of a grid cell (double-Hopf: of the halvings of
    /// a grid column).
    pub max_depth: u32,
    /// For a surfaces chart: the number of surfaces per leaf; for a double-Hopf chart: the
    /// largest index n of the critical points the search followed, an upper bound of every
    /// proven index of its boxes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_max: Option<usize>,
    /// For a share of a sharded run: which share (absent for a whole chart).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ChartShard>,
    /// The leaves: grid cells row by row (y outer, x inner, from the lower left), each grid
    /// cell's leaves depth first in quadrant order 0..3; in a shard only the shard's grid cells.
    /// Empty for a double-Hopf chart.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cells: Vec<ChartCell>,
    /// For a double-Hopf chart: the boxes of the curves found, by x-piece (see
    /// [`DoubleHopfBox`]), in column order (in a shard only the shard's columns); they need not
    /// cover anything.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub double_hopf: Vec<DoubleHopfBox>,
}

/// Share `index` of `count` (1 ≤ index ≤ count): the grid cells whose row-major number
/// `g = iy · x.cells + ix` has `g mod count = index − 1`; of a double-Hopf chart, the grid
/// columns with `ix mod count = index − 1`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ChartShard {
    pub index: u32,
    pub count: u32,
}

impl ChartShard {
    /// `true` iff the grid cell with row-major number `g` belongs to this share (always `false`
    /// for an invalid share, `index` outside `1..=count`).
    pub fn holds(&self, g: u64) -> bool {
        self.is_valid() && g % u64::from(self.count) == u64::from(self.index - 1)
    }

    /// `1 ≤ index ≤ count`.
    pub fn is_valid(&self) -> bool {
        self.index >= 1 && self.index <= self.count
    }
}

/// One leaf of a chart.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ChartCell {
    /// `[ix, iy]`, the grid cell.
    pub grid: [u32; 2],
    /// Quadrants from the grid cell down, one digit each: bit 0 the upper x half, bit 1 the
    /// upper y half (`""` for the grid cell itself).
    pub path: String,
    /// The leaf's box, exact strings (fixed by `grid` and `path`).
    pub x: [String; 2],
    pub y: [String; 2],
    /// The number of roots in `Re λ > 0` summed over the components with `dim · multiplicity`;
    /// `None` for a boundary cell (not certified).
    #[serde(default)]
    pub unstable: Option<u64>,
    /// For a counted leaf: one half-plane count (`re_min = 0`, `half_plane_radius` set) per
    /// component, in the order of `components`; empty for a boundary cell.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub counts: Vec<RootCountClaim>,
    /// For a leaf of a first-Hopf chart: the enclosure of α̂ over the leaf with its proof
    /// (`None`: not certified, a boundary leaf).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_hopf: Option<FirstHopfCell>,
    /// For a leaf of a surfaces chart: one critical-point box per surface n = 1..`n_max` of
    /// the chart's one component (see [`SurfaceBox`]); empty: not certified, a boundary leaf.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub surfaces: Vec<SurfaceBox>,
    /// For a counted leaf of a surfaces chart: a cover of `[0, end]` in β, proven over the
    /// leaf's box, whose `critical_point` pieces name the boxes of `surfaces` 1, 2, … in order
    /// (see [`SurfaceBox`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cover: Vec<Piece>,
}

/// Claim: at every parameter point of the leaf, `P_j(α, iβ) = 0` (j the chart's component)
/// has exactly one solution (α, β) in the box `alpha × beta`, proven by the parametric
/// Krawczyk test on the box, uniform over the leaf (`K(X) ⊂ int X` with P built over the
/// leaf's parameter box; midpoint and double preconditioner as for critical points); `alpha`,
/// `beta` > 0, the boxes of a leaf disjoint in β and in increasing order of β. So α_{n,j} is,
/// over the leaf, a continuous surface enclosed by `alpha`. `n` is its index by β, the same at
/// every point of the leaf: the leaf's `cover` of `[0, end]` in β (the proofs of a completeness
/// cover, see [`Piece`], each holding for every parameter point of the leaf) has no critical
/// point outside the boxes and at most one in the piece naming box n, so the critical points
/// with `β ≤ end` are exactly the boxes' and box n holds the n-th by β.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct SurfaceBox {
    pub n: usize,
    pub alpha: [String; 2],
    pub beta: [String; 2],
}

/// Claim: for every x of the piece `x` (fixed by `grid_x` and `path`: the x-interval of grid
/// column `grid_x` halved along the binary digits of `path`, `1` the upper half) and the other
/// parameters as in the model, the joint system
/// `P_i(α, iβ₁; x, y) = 0, P_j(α, iβ₂; x, y) = 0` (i, j = `components`, four real equations)
/// has exactly one solution (y, α, β₁, β₂) in the box `y × alpha × beta[0] × beta[1]`: two
/// imaginary pairs ±iβ₁ (of P_i) and ±iβ₂ (of P_j) at one α, a double-Hopf point, on a curve
/// y(x) over the piece. Proof: the Krawczyk test `K(X) ⊂ int X` on the box, P built over the
/// piece's x-interval (midpoint of the box; preconditioner the inverse of the midpoint
/// Jacobian in doubles; the y-column ∂P/∂y from `Model::charfn_slope`). `alpha`, `beta` > 0; for i = j the two
/// β-intervals are disjoint, `beta[0]` below. `ratio` contains β₂/β₁ of the solution (the
/// quotient of the Krawczyk image's β-parts intersected with the box). With `index` (two
/// entries, one per critical point, see [`PointIndex`]): the indices by β of the two critical
/// points that meet, the same along the whole curve over the piece.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct DoubleHopfBox {
    pub grid_x: u32,
    /// Halvings of the grid column, `0` lower, `1` upper half (`""`: the column itself).
    pub path: String,
    /// The piece's x-interval, exact strings (fixed by `grid_x` and `path`).
    pub x: [String; 2],
    pub components: [String; 2],
    pub y: [String; 2],
    pub alpha: [String; 2],
    pub beta: [[String; 2]; 2],
    pub ratio: [String; 2],
    /// Empty (the indices are not claimed) or one [`PointIndex`] per critical point, in the
    /// order of `components`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub index: Vec<PointIndex>,
}

/// Claim, for critical point k of a [`DoubleHopfBox`] (component `components[k]`, β in
/// `beta[k]`): at every point (x, y(x)) of the box's curve it is the component's `n`-th
/// critical point by β. Proof, over the region R = `x` × `y` of the box: each of the `n − 1`
/// boxes `below` ([α, β] pairs, increasing and disjoint in β, α > 0) holds exactly one critical
/// point at every point of R (Krawczyk over R, as for [`SurfaceBox`]); `cover` is a cover of
/// `[0, end]` in β proven over R (see [`Piece`]) whose named pieces hold `below` 1 … n − 1 and
/// `beta[k]` as n. So on the curve, where `beta[k]` holds a critical point, the critical points
/// with β ≤ end are exactly those n.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct PointIndex {
    pub n: usize,
    pub below: Vec<[[String; 2]; 2]>,
    pub cover: Vec<Piece>,
}

/// What a chart certifies per leaf.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum ChartWhat {
    /// The unstable root count `k` (see [`ChartCell::unstable`]).
    #[default]
    Stability,
    /// The first Hopf value α̂ (see [`FirstHopfCell`]); no axis is α.
    FirstHopf,
    /// The critical surfaces α_{n,j}, n ≤ `n_max`, of one component (see [`SurfaceBox`]).
    Surfaces,
    /// Curves of double-Hopf points (see [`DoubleHopfBox`]).
    DoubleHopf,
}

impl ChartWhat {
    /// `true` for [`ChartWhat::Stability`] (the field is then left out of the JSON).
    pub fn is_stability(&self) -> bool {
        *self == ChartWhat::Stability
    }
}

/// Claim: at every parameter point of the leaf, with α̂ = inf{α ≥ 0 : some listed component's
/// P_j(α, ·) has a root on the imaginary axis}, `alpha[0] ≤ α̂ ≤ alpha[1]`, and `component`'s
/// own first Hopf value α̂_c lies in the same interval. Proof: `below` holds, piece by piece
/// of a cover `0 = a_0 < a_1 < … < a_m = alpha[0]` (pieces in order, per piece one count per
/// component in the order of the chart's components), half-plane counts on `Re λ ≥ 0` equal to
/// 0 over the piece's α-interval and the leaf's box (no root on the axis, all roots left);
/// `above` is `component`'s half-plane count at α = `alpha[1]` over the leaf's box, positive
/// (a root has crossed, so α̂_c ≤ `alpha[1]` by continuity of the roots in α).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct FirstHopfCell {
    /// `[lo, hi]`, exact, `0 < lo ≤ hi`.
    pub alpha: [String; 2],
    pub component: String,
    pub below: Vec<RootCountClaim>,
    pub above: RootCountClaim,
}
