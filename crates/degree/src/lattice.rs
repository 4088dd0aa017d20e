//! The subgroup-class data the degree engine evaluates on: representatives with their normalizers
//! and all conjugates, from which n(L,H) and the Weyl orders are computed exactly.
//!
//! The list of classes (which subgroups up to conjugacy) is an input: from the groups stage's
//! lattice, or from test data. Classes must be ordered by non-decreasing order (then (L) ≤ (H)
//! implies index(L) ≤ index(H)) with Γ last.

use super::burnside::LatticeData;
use super::table::{GroupTable, Subgroup};
use super::DegreeError;
use std::collections::HashSet;

/// Conjugacy classes of subgroups of a [`GroupTable`], with normalizers and conjugates.
#[derive(Clone, Debug)]
pub struct SubgroupClasses {
    /// One representative per class, by non-decreasing order; the last is Γ.
    pub reps: Vec<Subgroup>,
    /// N_Γ(H) for each representative.
    pub normalizers: Vec<Subgroup>,
    /// Every conjugate H^t of each representative, with one conjugating element t (t = identity
    /// for the representative itself, listed first).
    pub conjugates: Vec<Vec<(u32, Subgroup)>>,
}

impl SubgroupClasses {
    /// Computes normalizers and conjugates of the given representatives; errors if the list is not
    /// ordered by order, two representatives are conjugate, or the last one is not Γ.
    pub fn new(table: &GroupTable, reps: Vec<Subgroup>) -> Result<Self, DegreeError> {
        let n = table.order();
        if reps.is_empty() || reps.last().map(|h| h.order()) != Some(n) {
            return Err(DegreeError::Lattice(
                "the last class must be the whole group".into(),
            ));
        }
        for w in reps.windows(2) {
            if w[0].order() > w[1].order() {
                return Err(DegreeError::Lattice(
                    "subgroup classes must be listed by non-decreasing order".into(),
                ));
            }
        }
        let mut normalizers = Vec::with_capacity(reps.len());
        let mut conjugates = Vec::with_capacity(reps.len());
        let mut all: HashSet<Vec<u32>> = HashSet::new();
        for (i, h) in reps.iter().enumerate() {
            let nh = table.normalizer(h);
            let mut seen: HashSet<Vec<u32>> = HashSet::new();
            let mut list = Vec::new();
            for t in 0..n as u32 {
                let c = table.conjugate(h, t);
                if seen.insert(c.elems.clone()) {
                    list.push((t, c));
                }
            }
            if list.len() * nh.order() != n {
                return Err(DegreeError::Lattice(format!(
                    "class {i}: {} conjugates but normalizer of index {}",
                    list.len(),
                    n / nh.order()
                )));
            }
            for (_, c) in &list {
                if !all.insert(c.elems.clone()) {
                    return Err(DegreeError::Lattice(format!(
                        "class {i} is conjugate to an earlier class"
                    )));
                }
            }
            normalizers.push(nh);
            conjugates.push(list);
        }
        Ok(SubgroupClasses {
            reps,
            normalizers,
            conjugates,
        })
    }

    /// Number of classes.
    pub fn len(&self) -> usize {
        self.reps.len()
    }
    /// True if there are no classes (never for a valid lattice).
    pub fn is_empty(&self) -> bool {
        self.reps.is_empty()
    }
    /// |W(H)| = |N(H)|/|H| of class h.
    pub fn weyl_order(&self, h: usize) -> u64 {
        (self.normalizers[h].order() / self.reps[h].order()) as u64
    }
    /// The index of the class of subgroup `s`, or None if no listed class contains it.
    pub fn class_of(&self, s: &Subgroup) -> Option<usize> {
        (0..self.len())
            .filter(|&i| self.reps[i].order() == s.order())
            .find(|&i| self.conjugates[i].iter().any(|(_, c)| c.elems == s.elems))
    }
    /// n(L,H) = the number of conjugates of H containing the representative L.
    pub fn n_lh(&self, l: usize, h: usize) -> u64 {
        let lrep = &self.reps[l];
        if self.reps[h].order() % lrep.order() != 0 {
            return 0;
        }
        self.conjugates[h]
            .iter()
            .filter(|(_, c)| lrep.is_subset(c))
            .count() as u64
    }
    /// The lattice data of A(Γ): orders, Weyl orders, n(L,H).
    pub fn lattice_data(&self) -> LatticeData {
        let n = self.len();
        LatticeData {
            orders: self.reps.iter().map(|h| h.order() as u64).collect(),
            weyl_orders: (0..n).map(|h| self.weyl_order(h)).collect(),
            nlh: (0..n)
                .map(|l| {
                    (0..n)
                        .map(|h| if h < l { 0 } else { self.n_lh(l, h) })
                        .collect()
                })
                .collect(),
        }
    }
}

impl SubgroupClasses {
    /// The product (H)·(K) in A(Γ) from its definition, independently of marks: Γ/H × Γ/K splits
    /// into one orbit per double coset H g K, with isotropy H ∩ gKg⁻¹; returns the coefficient of
    /// every class (exact). Cost O(|Γ|·|H|·|K|).
    pub fn double_coset_product(
        &self,
        table: &GroupTable,
        h: usize,
        k: usize,
    ) -> Result<Vec<i64>, DegreeError> {
        let n = table.order();
        let hh = &self.reps[h];
        let kk = &self.reps[k];
        let mut seen = vec![false; n];
        let mut out = vec![0i64; self.len()];
        for g in 0..n as u32 {
            if seen[g as usize] {
                continue;
            }
            // mark the double coset H g K
            for &x in &hh.elems {
                let xg = table.mul(x, g);
                for &y in &kk.elems {
                    seen[table.mul(xg, y) as usize] = true;
                }
            }
            // isotropy H ∩ g K g⁻¹
            let gi = table.inv(g);
            let mut elems = Vec::new();
            for &y in &kk.elems {
                let c = table.mul(table.mul(g, y), gi);
                if hh.contains(c) {
                    elems.push(c);
                }
            }
            let s = table.subgroup_from(elems.iter().map(|&x| x as usize), vec![]);
            let cls = self.class_of(&s).ok_or_else(|| {
                DegreeError::Lattice("an intersection of subgroups is in no class".into())
            })?;
            out[cls] += 1;
        }
        Ok(out)
    }
}
