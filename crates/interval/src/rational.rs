//! Exact rational intervals: coefficients known exactly, or only by an enclosure (irrational μ_j).

use rug::Rational;

/// A closed interval with exact rational endpoints, `lo ≤ hi`. A point when `lo == hi`.
/// Used for coefficients that are exact (rational) or only known by an enclosure (irrational μ_j).
#[derive(Clone, Debug, PartialEq)]
pub struct RatInterval {
    pub lo: Rational,
    pub hi: Rational,
}

impl RatInterval {
    /// The exact point `q`.
    pub fn point(q: Rational) -> Self {
        RatInterval {
            lo: q.clone(),
            hi: q,
        }
    }
    /// `[lo, hi]`; panics if `lo > hi` (a programming error, never user input).
    pub fn new(lo: Rational, hi: Rational) -> Self {
        assert!(lo <= hi, "RatInterval: lo > hi");
        RatInterval { lo, hi }
    }
    /// `true` iff `lo == hi` (an exact number).
    pub fn is_point(&self) -> bool {
        self.lo == self.hi
    }
}
