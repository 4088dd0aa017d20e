//! A running sum that stays accurate over millions of terms: Neumaier's compensated summation.
//! The memory integrals ∫_0^w x(t − s) ds of the adaptive path are kept as such sums of exact
//! segment integrals (the new step's piece added, the piece leaving the window subtracted), O(1)
//! per step; the compensation keeps the rounding of the sum itself at a few units in the last
//! place instead of growing with the number of steps.

/// A compensated sum Σ v_k (Neumaier's variant of Kahan's summation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CompensatedSum {
    sum: f64,
    comp: f64,
}

impl CompensatedSum {
    /// The sum holding `v` alone.
    pub fn new(v: f64) -> Self {
        CompensatedSum { sum: v, comp: 0.0 }
    }

    /// Adds `v`; the rounding error of the addition (exact by Fast2Sum on the larger
    /// operand) goes into the compensation.
    pub fn add(&mut self, v: f64) {
        let t = self.sum + v;
        if self.sum.abs() >= v.abs() {
            self.comp += (self.sum - t) + v;
        } else {
            self.comp += (v - t) + self.sum;
        }
        self.sum = t;
    }

    /// The compensated value: the exact sum of the terms up to |error| ≤ 2u|Σ v_k| +
    /// O(n u²) Σ|v_k| (u the unit roundoff, n the number of terms; Higham, Accuracy and
    /// Stability of Numerical Algorithms, §4.3).
    pub fn value(&self) -> f64 {
        self.sum + self.comp
    }
}
