//! The chart claim: a rectangle of a parameter plane cut into cells, each with a certified
//! unstable root count valid on the whole cell, or marked "boundary" (not certified).
//!
//! The plane is spanned by two parameters (`alpha` or a model parameter, delays included). The rectangle is cut
//! into `x.cells × y.cells` grid cells; each grid cell is refined as a quadtree up to
//! `max_depth`, and every leaf is one [`ChartCell`]. A counted leaf carries, per component, a
//! half-plane root count on `Re λ ≥ 0` proven uniformly over the leaf's box.

use serde::{Deserialize, Serialize};

use crate::roots::RootCountClaim;

/// One axis of a chart: the parameter, its range (exact strings) and the number of grid cells.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
    /// Quadtree depth bound of the refinement of a grid cell.
    pub max_depth: u32,
    /// For a share of a sharded run: which share (absent for a whole chart).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ChartShard>,
    /// The leaves: grid cells row by row (y outer, x inner, from the lower left), each grid
    /// cell's leaves depth first in quadrant order 0..3; in a shard only the shard's grid cells.
    pub cells: Vec<ChartCell>,
}

/// Share `index` of `count` (1 ≤ index ≤ count): the grid cells whose row-major number
/// `g = iy · x.cells + ix` has `g mod count = index − 1`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq, Eq)]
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
}

/// What a chart certifies per leaf.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ChartWhat {
    /// The unstable root count `k` (see [`ChartCell::unstable`]).
    #[default]
    Stability,
    /// The first Hopf value α̂ (see [`FirstHopfCell`]); no axis is α.
    FirstHopf,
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
#[serde(deny_unknown_fields)]
pub struct FirstHopfCell {
    /// `[lo, hi]`, exact, `0 < lo ≤ hi`.
    pub alpha: [String; 2],
    pub component: String,
    pub below: Vec<RootCountClaim>,
    pub above: RootCountClaim,
}
