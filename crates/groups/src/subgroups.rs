//! All subgroups up to conjugacy, by the cyclic extension (join) method.
//!
//! Every subgroup `K = ⟨c₁, …, c_r⟩` (each `c_i` of prime-power order) is reached by the chain
//! `1 < ⟨c₁⟩ < ⟨c₁,c₂⟩ < …`; each step joins a subgroup with one cyclic subgroup of prime-power
//! order, and conjugating the chain puts each step at a class representative. So joining every
//! class representative with every cyclic subgroup of prime-power order, until no new class
//! appears, finds every class. Classes are told apart exactly: every subgroup of every class
//! found is stored as a bitset of elements, and a join is looked up by bitset equality.
//!
//! Order of the classes (the GAP reference convention): by order, ties broken by the sorted
//! element list of the representative, which is the conjugate with the least sorted element list.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::bits::Bits;
use super::{GroupError, PermGroup};
use std::collections::HashMap;

/// One conjugacy class of subgroups.
#[derive(Clone, Debug)]
pub struct SubgroupClass {
    /// `|H|`.
    pub order: usize,
    /// Generators of the representative H (element indices), a short generating set.
    pub generators: Vec<usize>,
    /// The elements of the representative H.
    pub elements: Bits,
    /// The elements of the normalizer N(H).
    pub normalizer: Bits,
    /// `|N(H)|`.
    pub normalizer_order: usize,
    /// `|W(H)| = |N(H)/H|`.
    pub weyl_order: usize,
    /// The number of conjugates `|Γ : N(H)|`.
    pub class_size: usize,
    /// Every subgroup of the class (the representative first).
    pub conjugates: Vec<Bits>,
}

/// The conjugacy classes of subgroups of a group, with the subconjugacy order, `n(L, H)` and
/// the table of marks.
#[derive(Clone, Debug)]
pub struct Lattice {
    /// The classes, sorted as in the module documentation; 0 is the trivial subgroup, the last
    /// is the whole group.
    pub classes: Vec<SubgroupClass>,
    /// `nlh[l][h] = n(L, H) = #{H' ∈ (H) : L ≤ H'}` for the representative L of class l.
    pub nlh: Vec<Vec<u64>>,
    /// Every subgroup, mapped to its class.
    lookup: HashMap<Bits, usize>,
    group_order: usize,
}

impl Lattice {
    /// All conjugacy classes of subgroups of `g`, exactly (see the module documentation).
    pub fn new(g: &PermGroup) -> Self {
        Self::with_limit(g, usize::MAX).expect("no limit")
    }

    /// As [`new`](Self::new), but `Err(TooManySubgroups)` as soon as more than `max_subgroups`
    /// subgroups have been found (for user input: the number of subgroups can explode, e.g.
    /// 2^k-groups).
    pub fn with_limit(g: &PermGroup, max_subgroups: usize) -> Result<Self, GroupError> {
        let n = g.order();
        // cyclic subgroups of prime-power order
        // cyc_id[x] = the index in `cyclic` of ⟨x⟩ (for x of prime-power order)
        let mut cyclic: Vec<usize> = Vec::new();
        let mut cyc_id = vec![usize::MAX; n];
        {
            let mut seen: HashMap<Bits, usize> = HashMap::new();
            for x in 1..n {
                if !is_prime_power(g.element_order(x)) {
                    continue;
                }
                let c = g.closure(&[x]);
                let id = *seen.entry(c).or_insert_with(|| {
                    cyclic.push(x);
                    cyclic.len() - 1
                });
                cyc_id[x] = id;
            }
        }
        let mut lookup: HashMap<Bits, usize> = HashMap::new();
        let mut found: Vec<(Bits, Vec<usize>, Vec<Bits>)> = Vec::new(); // (H, gens, conjugates)
        let trivial = g.closure(&[]);
        add_class(g, &mut lookup, &mut found, trivial, vec![]);
        let mut next = 0;
        while next < found.len() {
            let (h, hgens) = (found[next].0.clone(), found[next].1.clone());
            next += 1;
            // ⟨H, x^m⟩ = ⟨H, x⟩^m for m ∈ N(H): one cyclic subgroup per N(H)-orbit suffices
            let norm: Vec<usize> = g.normalizer(&h, &hgens).iter().collect();
            let mut done = vec![false; cyclic.len()];
            for (c, &x) in cyclic.iter().enumerate() {
                if done[c] || h.contains(x) {
                    continue;
                }
                for &m in &norm {
                    done[cyc_id[g.conj(x, m)]] = true;
                }
                let j = g.join_element(&h, x);
                if lookup.contains_key(&j) {
                    continue;
                }
                let mut jg = hgens.clone();
                jg.push(x);
                add_class(g, &mut lookup, &mut found, j, jg);
                if lookup.len() > max_subgroups {
                    return Err(GroupError::TooManySubgroups {
                        limit: max_subgroups,
                    });
                }
            }
        }
        // representatives: least sorted element list; sort classes
        let mut classes: Vec<SubgroupClass> = found
            .into_iter()
            .map(|(_h, _gens, conjugates)| {
                let mut rep = 0;
                for k in 1..conjugates.len() {
                    if conjugates[k].cmp_sorted_list(&conjugates[rep]) == std::cmp::Ordering::Less {
                        rep = k;
                    }
                }
                let mut conjugates = conjugates;
                conjugates.swap(0, rep);
                let h = conjugates[0].clone();
                let generators = g.small_generating_set(&h);
                let normalizer = g.normalizer(&h, &generators);
                let order = h.count();
                let normalizer_order = normalizer.count();
                SubgroupClass {
                    order,
                    generators,
                    elements: h,
                    normalizer_order,
                    weyl_order: normalizer_order / order,
                    class_size: n / normalizer_order,
                    normalizer,
                    conjugates,
                }
            })
            .collect();
        classes.sort_by(|a, b| {
            a.order
                .cmp(&b.order)
                .then_with(|| a.elements.cmp_sorted_list(&b.elements))
        });
        let mut lookup = HashMap::new();
        for (k, c) in classes.iter().enumerate() {
            debug_assert_eq!(c.class_size, c.conjugates.len());
            for s in &c.conjugates {
                lookup.insert(s.clone(), k);
            }
        }
        let r = classes.len();
        let mut nlh = vec![vec![0u64; r]; r];
        for (hi, hc) in classes.iter().enumerate() {
            for (li, lc) in classes.iter().enumerate() {
                if lc.order > hc.order || hc.order % lc.order != 0 {
                    continue;
                }
                nlh[li][hi] = hc
                    .conjugates
                    .iter()
                    .filter(|hp| lc.elements.is_subset(hp))
                    .count() as u64;
            }
        }
        Ok(Lattice {
            classes,
            nlh,
            lookup,
            group_order: n,
        })
    }

    /// The number of conjugacy classes of subgroups.
    pub fn len(&self) -> usize {
        self.classes.len()
    }
    /// Always false (the trivial subgroup is a class).
    pub fn is_empty(&self) -> bool {
        self.classes.is_empty()
    }
    /// The total number of subgroups.
    pub fn subgroup_count(&self) -> usize {
        self.classes.iter().map(|c| c.class_size).sum()
    }
    /// `|Γ|`.
    pub fn group_order(&self) -> usize {
        self.group_order
    }
    /// The class of the subgroup with elements `h`; `None` if `h` is not a subgroup.
    pub fn class_of(&self, h: &Bits) -> Option<usize> {
        self.lookup.get(h).copied()
    }
    /// `n(L, H) = #{H' ∈ (H) : L ≤ H'}` for class indices l, h.
    pub fn n(&self, l: usize, h: usize) -> u64 {
        self.nlh[l][h]
    }
    /// Whether `(L) ≤ (H)`: some conjugate of H contains L.
    pub fn is_subconjugate(&self, l: usize, h: usize) -> bool {
        self.nlh[l][h] > 0
    }
    /// The mark `m(L, H) = |(Γ/H)^L| = n(L, H) |W(H)|` (row = acting subgroup L).
    pub fn mark(&self, l: usize, h: usize) -> u64 {
        self.nlh[l][h] * self.classes[h].weyl_order as u64
    }
    /// The table of marks, `marks[l][h] = m(L, H)` (the reference files' layout; GAP's MatTom
    /// transposed).
    pub fn table_of_marks(&self) -> Vec<Vec<u64>> {
        (0..self.len())
            .map(|l| (0..self.len()).map(|h| self.mark(l, h)).collect())
            .collect()
    }
    /// The classes `(H) > (L)` strictly above `(L)` in the subconjugacy order.
    pub fn strictly_above(&self, l: usize) -> Vec<usize> {
        (0..self.len())
            .filter(|&h| h != l && self.is_subconjugate(l, h))
            .collect()
    }
    /// The maximal classes strictly below `(H)` (the Hasse diagram of the subconjugacy order).
    pub fn maximal_below(&self, h: usize) -> Vec<usize> {
        self.hasse()[h].clone()
    }

    /// For every class `(H)`, the maximal classes strictly below it (the Hasse diagram).
    pub fn hasse(&self) -> Vec<Vec<usize>> {
        let r = self.len();
        // above[l] = {m : (L) < (M)} as a bitset over classes
        let above: Vec<Bits> = (0..r)
            .map(|l| {
                let mut b = Bits::new(r);
                for m in 0..r {
                    if m != l && self.nlh[l][m] > 0 {
                        b.insert(m);
                    }
                }
                b
            })
            .collect();
        (0..r)
            .map(|h| {
                let mut below = Bits::new(r);
                for l in 0..r {
                    if l != h && self.nlh[l][h] > 0 {
                        below.insert(l);
                    }
                }
                // l is maximal below h iff nothing strictly between: above(l) ∩ below(h) = ∅
                below
                    .iter()
                    .filter(|&l| above[l].and(&below).count() == 0)
                    .collect()
            })
            .collect()
    }
}

fn add_class(
    g: &PermGroup,
    lookup: &mut HashMap<Bits, usize>,
    found: &mut Vec<(Bits, Vec<usize>, Vec<Bits>)>,
    h: Bits,
    gens: Vec<usize>,
) {
    let id = found.len();
    let mut orbit = vec![h.clone()];
    lookup.insert(h.clone(), id);
    let mut i = 0;
    while i < orbit.len() {
        for &s in g.generator_indices() {
            let c = g.conjugate_set(&orbit[i], s);
            if !lookup.contains_key(&c) {
                lookup.insert(c.clone(), id);
                orbit.push(c);
            }
        }
        i += 1;
    }
    found.push((h, gens, orbit));
}

fn is_prime_power(mut n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut p = 2;
    while p * p <= n {
        if n % p == 0 {
            while n % p == 0 {
                n /= p;
            }
            return n == 1;
        }
        p += 1;
    }
    true
}
