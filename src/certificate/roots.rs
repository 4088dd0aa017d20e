//! The root-count claim: a rectangle, a count, and the contour subdivision that proves it.
//!
//! The argument principle is made exact by recording, for every piece of the subdivided boundary,
//! an open half-plane that contains the image of the piece under P(α, ·). The winding number is
//! then an integer computed from the sequence of half-plane labels alone (see
//! [`crate::verify::roots`]); no floating-point sum enters the proof.

use serde::{Deserialize, Serialize};

/// An open half-plane of the complex plane, named by the compass direction of its inward normal.
/// A piece labelled `N` has `Im P(α, λ) > 0` for every λ on the piece and every α in the α-interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Label {
    /// `Re z > 0`
    E,
    /// `Im z > 0`
    N,
    /// `Re z < 0`
    W,
    /// `Im z < 0`
    S,
}

impl Label {
    /// The direction of the inward normal in quarter turns: E 0, N 1, W 2, S 3.
    pub fn quarter(self) -> i64 {
        match self {
            Label::E => 0,
            Label::N => 1,
            Label::W => 2,
            Label::S => 3,
        }
    }
    /// The label of the mirror image half-plane under z ↦ z̄.
    pub fn conj(self) -> Label {
        match self {
            Label::E => Label::E,
            Label::N => Label::S,
            Label::W => Label::W,
            Label::S => Label::N,
        }
    }
    /// The letter used in certificates.
    pub fn as_char(self) -> char {
        match self {
            Label::E => 'E',
            Label::N => 'N',
            Label::W => 'W',
            Label::S => 'S',
        }
    }
    /// Parses a certificate letter.
    pub fn from_char(c: char) -> Option<Label> {
        match c {
            'E' => Some(Label::E),
            'N' => Some(Label::N),
            'W' => Some(Label::W),
            'S' => Some(Label::S),
            _ => None,
        }
    }
}

/// The four sides of the rectangle, traversed counterclockwise: bottom (left to right), right
/// (upwards), top (right to left), left (downwards).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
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
pub struct RectRecord {
    pub re_min: String,
    pub re_max: String,
    pub im_min: String,
    pub im_max: String,
}

/// The subdivision of one side of the rectangle.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EdgeRecord {
    pub side: Side,
    /// The fixed coordinate of the side (Im λ for bottom/top, Re λ for right/left), exact.
    pub fixed: String,
    /// The moving coordinate at the piece endpoints in the order of traversal, exact strings; the
    /// first and last are the side's ends. Piece k is the segment from `points[k]` to `points[k+1]`.
    pub points: Vec<String>,
    /// One letter per piece (`E`, `N`, `W`, `S`; see [`Label`]): the open half-plane containing
    /// the image of that piece.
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
