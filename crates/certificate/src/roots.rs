//! The root-count claim: a rectangle, a count, and the contour subdivision that proves it.
//!
//! The argument principle is made exact by recording, for every piece of the subdivided boundary,
//! an open half-plane (one of sixteen, [`NORMALS`]) that contains the image of the piece under
//! P(α, ·). The winding number is
//! then an integer computed from the sequence of half-plane labels alone (see
//! `hopfcert_verify::roots`); no floating-point sum enters the proof.

use serde::{Deserialize, Serialize};

/// The inward normals `u_c = p + iq` of the sixteen half-planes, c = 0..15: exact Gaussian
/// integers with strictly increasing arguments (0°, 21.8°, 45°, 68.2°, 90°, …), `u_{c+8} = −u_c`
/// and `u_{16−c} = conj(u_c)`. Label c names the open half-plane `{z : Re(conj(u_c)·z) > 0}`,
/// i.e. `p·Re z + q·Im z > 0`.
pub const NORMALS: [(i32, i32); 16] = [
    (1, 0),
    (5, 2),
    (1, 1),
    (2, 5),
    (0, 1),
    (-2, 5),
    (-1, 1),
    (-5, 2),
    (-1, 0),
    (-5, -2),
    (-1, -1),
    (-2, -5),
    (0, -1),
    (2, -5),
    (1, -1),
    (5, -2),
];

/// An open half-plane of the complex plane: index c into [`NORMALS`] (0 = `Re z > 0`,
/// 4 = `Im z > 0`, 8 = `Re z < 0`, 12 = `Im z < 0`, the others in between). A piece labelled c has
/// the image of P(α, ·) in that half-plane for every α in the α-interval. Written as one hex digit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Label(u8);

impl Label {
    /// Number of directions.
    pub const N: u8 = 16;

    /// The label with index `c` (`None` unless c < 16).
    pub fn new(c: u8) -> Option<Label> {
        (c < Self::N).then_some(Label(c))
    }
    /// The index c.
    pub fn index(self) -> u8 {
        self.0
    }
    /// The inward normal `(p, q)`.
    pub fn normal(self) -> (i32, i32) {
        NORMALS[self.0 as usize]
    }
    /// The mirror image half-plane under z ↦ z̄.
    pub fn conj(self) -> Label {
        Label((Self::N - self.0) % Self::N)
    }
    /// The opposite (disjoint) half-plane.
    pub fn opposite(self) -> Label {
        Label((self.0 + Self::N / 2) % Self::N)
    }
    /// The hex digit used in certificates.
    pub fn as_char(self) -> char {
        char::from_digit(u32::from(self.0), 16).unwrap_or('?')
    }
    /// Parses a certificate hex digit (lower case); also the compass letters of the first
    /// format, `E`, `N`, `W`, `S` (= 0, 4, 8, c: the same half-planes).
    pub fn from_char(c: char) -> Option<Label> {
        match c {
            'E' => Some(Label(0)),
            'N' => Some(Label(4)),
            'W' => Some(Label(8)),
            'S' => Some(Label(12)),
            _ if c.is_ascii_uppercase() => None,
            _ => c.to_digit(16).and_then(|d| Label::new(d as u8)),
        }
    }
}

/// The four sides of the rectangle, traversed counterclockwise: bottom (left to right), right
/// (upwards), top (right to left), left (downwards).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Side {
    Bottom,
    Right,
    Top,
    Left,
}

impl Side {
    /// `true` for the horizontal sides (the moving coordinate is Re λ, the fixed one Im λ).
    pub fn is_horizontal(self) -> bool {
        matches!(self, Side::Bottom | Side::Top)
    }
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Bottom => "bottom",
            Side::Right => "right",
            Side::Top => "top",
            Side::Left => "left",
        }
    }
}

/// The closed rectangle `[re_min, re_max] × [im_min, im_max]`, exact decimal or rational strings.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct RectRecord {
    pub re_min: String,
    pub re_max: String,
    pub im_min: String,
    pub im_max: String,
}

/// The subdivision of one side of the rectangle.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct EdgeRecord {
    pub side: Side,
    /// The fixed coordinate of the side (Im λ for bottom/top, Re λ for right/left), exact.
    pub fixed: String,
    /// The moving coordinate at the piece endpoints in the order of traversal, exact strings; the
    /// first and last are the side's ends. Piece k is the segment from `points[k]` to `points[k+1]`.
    pub points: Vec<String>,
    /// One hex digit per piece (see [`Label`], [`NORMALS`]): the open half-plane containing the
    /// image of that piece.
    pub labels: String,
}

/// Claim: P_j(α, ·) has exactly `count` roots, counted with multiplicity, in the closed rectangle
/// `rect`, for every α in `alpha`; none lies on its boundary.
///
/// The proof is `edges`, the boundary subdivided into pieces each labelled with a half-plane
/// containing the piece's image. With `conjugate_symmetric`, the rectangle has `im_min = −im_max`
/// and only the upper half of the boundary is stored: the right side from Im = 0 up, the top, and
/// the left side down to Im = 0; the lower half is its mirror image, because every characteristic
/// function of the term language has real coefficients, so P(α, λ̄) is the conjugate of P(α, λ).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct RootCountClaim {
    /// The component, as the model names it.
    pub component: String,
    /// `[LO, HI]`, exact decimal or rational strings (`LO == HI` for an exact α).
    pub alpha: [String; 2],
    pub rect: RectRecord,
    /// The number of roots with multiplicity.
    pub count: u64,
    #[serde(default)]
    pub conjugate_symmetric: bool,
    pub edges: Vec<EdgeRecord>,
    /// Present when the claim extends to the half-plane `Re λ ≥ rect.re_min`: an exact radius R
    /// with `re_max ≥ R`, `im_max ≥ R`, `im_min ≤ −R` such that every root with Re λ ≥ re_min
    /// has |λ| < R (an a-priori bound the checker re-proves). Then `count` is the number of roots,
    /// with multiplicity, in the whole closed half-plane `Re λ ≥ re_min`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub half_plane_radius: Option<String>,
}
