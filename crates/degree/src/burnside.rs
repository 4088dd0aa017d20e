//! The Burnside ring A(Γ) of a finite group over an abstract description of its subgroup lattice.
//!
//! A(Γ) is the free abelian group on the conjugacy classes (H) of subgroups of Γ, with the product
//! (H)·(K) = Σ_L n_L (L) given by the orbit decomposition of Γ/H × Γ/K. The mark homomorphism
//! φ_L(a) = Σ_H a_H |(Γ/H)^L| = Σ_H a_H n(L,H)|W(H)| is an injective ring homomorphism into
//! Z^{classes}, so a product is computed exactly as the inverse marks of the pointwise product of marks
//! (an upper-triangular integer solve whose every division is checked to be exact).
//!
//! Classes are indexed 0..n in an order compatible with subconjugacy ((L) ≤ (H) implies index(L) ≤
//! index(H)); sorting by order is such an order. The last class is (Γ), the unit.
#![allow(clippy::needless_range_loop)] // triangular solves read best with indices

use super::DegreeError;
use hopfcert_groups::Lattice;

/// The lattice data that A(Γ) needs: class orders, Weyl orders and n(L,H).
///
/// `nlh[l][h]` = n(L,H) = number of subgroups in the class (H) that contain the representative L.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LatticeData {
    /// |H| for each class.
    pub orders: Vec<u64>,
    /// |W(H)| = |N(H)/H| for each class.
    pub weyl_orders: Vec<u64>,
    /// n(L,H), row L, column H.
    pub nlh: Vec<Vec<u64>>,
}

impl LatticeData {
    /// The data of the groups stage's lattice, read as computed there (class orders, Weyl
    /// orders, n(L,H)); [`BurnsideRing::new`] validates it.
    pub fn of(lattice: &Lattice) -> Self {
        LatticeData {
            orders: lattice.classes.iter().map(|c| c.order as u64).collect(),
            weyl_orders: lattice
                .classes
                .iter()
                .map(|c| c.weyl_order as u64)
                .collect(),
            nlh: lattice.nlh.clone(),
        }
    }

    /// Checks the shape and the invariants A(Γ) relies on: square n(·,·) with unit diagonal,
    /// n(L,H) = 0 unless index(L) ≤ index(H), positive Weyl orders, and a unique top class (Γ)
    /// (last, Weyl order 1, containing every class).
    pub fn validate(&self) -> Result<(), DegreeError> {
        let n = self.orders.len();
        let bad = |m: String| Err(DegreeError::Lattice(m));
        if n == 0 {
            return bad("no subgroup classes".into());
        }
        if self.weyl_orders.len() != n || self.nlh.len() != n {
            return bad(format!(
                "{} orders, {} Weyl orders, {} rows of n(L,H)",
                n,
                self.weyl_orders.len(),
                self.nlh.len()
            ));
        }
        for (l, row) in self.nlh.iter().enumerate() {
            if row.len() != n {
                return bad(format!(
                    "row {l} of n(L,H) has {} entries, not {n}",
                    row.len()
                ));
            }
            if row[l] != 1 {
                return bad(format!("n(L,L) = {} for class {l}", row[l]));
            }
            for (h, &v) in row.iter().enumerate() {
                if v != 0 && h < l {
                    return bad(format!(
                        "n({l},{h}) = {v} but class {l} comes after class {h}: classes must be \
                         ordered compatibly with subconjugacy"
                    ));
                }
                if v != 0 && self.orders[h] % self.orders[l] != 0 {
                    return bad(format!(
                        "n({l},{h}) = {v} but |H_{l}| does not divide |H_{h}|"
                    ));
                }
            }
            if row[n - 1] != 1 {
                return bad(format!(
                    "class {l} is not contained in the last class exactly once"
                ));
            }
        }
        if let Some(i) = self.weyl_orders.iter().position(|&w| w == 0) {
            return bad(format!("Weyl order 0 for class {i}"));
        }
        if self.weyl_orders[n - 1] != 1 {
            return bad("the last class (Γ) must have Weyl order 1".into());
        }
        Ok(())
    }
}

/// An element Σ a_H (H) of A(Γ): one exact integer coefficient per class.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct BurnsideElement {
    pub coeffs: Vec<i64>,
}

impl BurnsideElement {
    /// The coefficient of class `h`.
    pub fn coeff(&self, h: usize) -> i64 {
        self.coeffs[h]
    }
    /// The (class index, coefficient) pairs with a non-zero coefficient, by increasing index.
    pub fn terms(&self) -> Vec<(usize, i64)> {
        self.coeffs
            .iter()
            .enumerate()
            .filter(|(_, &c)| c != 0)
            .map(|(i, &c)| (i, c))
            .collect()
    }
    /// True if every coefficient is zero.
    pub fn is_zero(&self) -> bool {
        self.coeffs.iter().all(|&c| c == 0)
    }
}

/// The Burnside ring A(Γ), with the table of marks M(L,H) = n(L,H)|W(H)| precomputed.
#[derive(Clone, Debug)]
pub struct BurnsideRing {
    data: LatticeData,
    /// marks[l][h] = n(L,H)|W(H)| = |(Γ/H)^L|; upper triangular with diagonal |W(H)|.
    marks: Vec<Vec<i64>>,
}

pub(crate) fn to_i64(v: u64) -> Result<i64, DegreeError> {
    i64::try_from(v).map_err(|_| DegreeError::Overflow)
}

impl BurnsideRing {
    /// Builds A(Γ) from validated lattice data.
    pub fn new(data: LatticeData) -> Result<Self, DegreeError> {
        data.validate()?;
        let n = data.orders.len();
        let mut marks = vec![vec![0i64; n]; n];
        for l in 0..n {
            for h in l..n {
                let v = data.nlh[l][h]
                    .checked_mul(data.weyl_orders[h])
                    .ok_or(DegreeError::Overflow)?;
                marks[l][h] = to_i64(v)?;
            }
        }
        Ok(BurnsideRing { data, marks })
    }

    /// Number of subgroup classes (the rank of A(Γ)).
    pub fn rank(&self) -> usize {
        self.data.orders.len()
    }
    /// The lattice data the ring was built from.
    pub fn data(&self) -> &LatticeData {
        &self.data
    }
    /// The table of marks, M(L,H) = n(L,H)|W(H)|.
    pub fn table_of_marks(&self) -> &[Vec<i64>] {
        &self.marks
    }

    /// The zero element.
    pub fn zero(&self) -> BurnsideElement {
        BurnsideElement {
            coeffs: vec![0; self.rank()],
        }
    }
    /// The unit (Γ).
    pub fn unit(&self) -> BurnsideElement {
        self.basis(self.rank() - 1)
    }
    /// The basis element (H) of class `h` (panics if `h` is out of range).
    pub fn basis(&self, h: usize) -> BurnsideElement {
        let mut e = self.zero();
        e.coeffs[h] = 1;
        e
    }
    fn check(&self, a: &BurnsideElement) -> Result<(), DegreeError> {
        if a.coeffs.len() != self.rank() {
            return Err(DegreeError::Shape(format!(
                "element with {} coefficients in a ring of rank {}",
                a.coeffs.len(),
                self.rank()
            )));
        }
        Ok(())
    }

    /// The marks φ_L(a) = Σ_H a_H n(L,H)|W(H)| for every class L (exact).
    pub fn marks(&self, a: &BurnsideElement) -> Result<Vec<i64>, DegreeError> {
        self.check(a)?;
        upper_marks(&self.marks, &a.coeffs)
    }

    /// The unique element with the given marks, or an error if the marks are not those of an
    /// element of A(Γ) (a division in the triangular solve is not exact).
    pub fn from_marks(&self, marks: &[i64]) -> Result<BurnsideElement, DegreeError> {
        let n = self.rank();
        if marks.len() != n {
            return Err(DegreeError::Shape(format!(
                "{} marks for a ring of rank {n}",
                marks.len()
            )));
        }
        let c = solve_upper_marks(&self.marks, marks, |h| format!("class {h} of A(Γ)"))?;
        Ok(BurnsideElement { coeffs: c })
    }

    /// a + b.
    pub fn add(
        &self,
        a: &BurnsideElement,
        b: &BurnsideElement,
    ) -> Result<BurnsideElement, DegreeError> {
        self.check(a)?;
        self.check(b)?;
        let coeffs = a
            .coeffs
            .iter()
            .zip(&b.coeffs)
            .map(|(x, y)| x.checked_add(*y).ok_or(DegreeError::Overflow))
            .collect::<Result<_, _>>()?;
        Ok(BurnsideElement { coeffs })
    }

    /// k·a for an integer k.
    pub fn scale(&self, k: i64, a: &BurnsideElement) -> Result<BurnsideElement, DegreeError> {
        self.check(a)?;
        let coeffs = a
            .coeffs
            .iter()
            .map(|x| x.checked_mul(k).ok_or(DegreeError::Overflow))
            .collect::<Result<_, _>>()?;
        Ok(BurnsideElement { coeffs })
    }

    /// The product a·b in A(Γ), exact (through marks; every division checked).
    pub fn mul(
        &self,
        a: &BurnsideElement,
        b: &BurnsideElement,
    ) -> Result<BurnsideElement, DegreeError> {
        let ma = self.marks(a)?;
        let mb = self.marks(b)?;
        let m = ma
            .iter()
            .zip(&mb)
            .map(|(x, y)| x.checked_mul(*y).ok_or(DegreeError::Overflow))
            .collect::<Result<Vec<_>, _>>()?;
        self.from_marks(&m)
    }

    /// a^k for k ≥ 0 (a^0 = unit).
    pub fn pow(&self, a: &BurnsideElement, k: u32) -> Result<BurnsideElement, DegreeError> {
        let ma = self.marks(a)?;
        let m = ma
            .iter()
            .map(|x| x.checked_pow(k).ok_or(DegreeError::Overflow))
            .collect::<Result<Vec<_>, _>>()?;
        self.from_marks(&m)
    }
}

/// r / d, or an error naming `what` if d does not divide r exactly.
/// The marks `Σ_{h ≥ l} coeffs[h]·table[l][h]` for every `l`, with `table` upper triangular
/// (the mark matrix of A(Γ) or of the twisted module). Exact; an overflow is an error.
pub(crate) fn upper_marks(table: &[Vec<i64>], coeffs: &[i64]) -> Result<Vec<i64>, DegreeError> {
    let n = coeffs.len();
    let mut out = vec![0i64; n];
    for (l, o) in out.iter_mut().enumerate() {
        let mut s: i64 = 0;
        for h in l..n {
            if coeffs[h] != 0 && table[l][h] != 0 {
                let t = coeffs[h]
                    .checked_mul(table[l][h])
                    .ok_or(DegreeError::Overflow)?;
                s = s.checked_add(t).ok_or(DegreeError::Overflow)?;
            }
        }
        *o = s;
    }
    Ok(out)
}

/// The unique coefficients with the given marks under the upper-triangular `table` (back
/// substitution, the inverse of [`upper_marks`]); errors if a division is not exact, naming the
/// class by `what(h)`.
pub(crate) fn solve_upper_marks(
    table: &[Vec<i64>],
    marks: &[i64],
    what: impl Fn(usize) -> String,
) -> Result<Vec<i64>, DegreeError> {
    let n = marks.len();
    let mut c = vec![0i64; n];
    for h in (0..n).rev() {
        let mut r = marks[h];
        for k in h + 1..n {
            if c[k] != 0 && table[h][k] != 0 {
                let t = c[k].checked_mul(table[h][k]).ok_or(DegreeError::Overflow)?;
                r = r.checked_sub(t).ok_or(DegreeError::Overflow)?;
            }
        }
        c[h] = exact_div(r, table[h][h], || what(h))?;
    }
    Ok(c)
}

pub(crate) fn exact_div(r: i64, d: i64, what: impl FnOnce() -> String) -> Result<i64, DegreeError> {
    if d == 0 || r % d != 0 {
        return Err(DegreeError::NotIntegral(format!(
            "{r} is not divisible by {d} at {}",
            what()
        )));
    }
    Ok(r / d)
}
