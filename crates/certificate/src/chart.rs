//! The chart claim: a rectangle of a parameter plane cut into cells, each with a certified
//! unstable root count valid on the whole cell, or marked "boundary" (not certified).
//!
//! The plane is spanned by two parameters (`alpha` or a model parameter). The rectangle is cut
//! into `x.cells × y.cells` grid cells; each grid cell is refined as a quadtree up to
//! `max_depth`, and every leaf is one [`ChartCell`]. A counted leaf carries, per component, a
//! half-plane root count on `Re λ ≥ 0` proven uniformly over the leaf's box.

use serde::{Deserialize, Serialize};

use crate::roots::RootCountClaim;

/// One axis of a chart: the parameter, its range (exact strings) and the number of grid cells.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ChartAxis {
    /// `alpha` or the name of a model parameter (not a delay).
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
    /// α (exact) when neither axis is `alpha`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<String>,
    /// The components counted, as the model names them.
    pub components: Vec<String>,
    /// Quadtree depth bound of the refinement of a grid cell.
    pub max_depth: u32,
    /// The leaves: grid cells row by row (y outer, x inner, from the lower left), each grid
    /// cell's leaves depth first in quadrant order 0..3.
    pub cells: Vec<ChartCell>,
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
}
