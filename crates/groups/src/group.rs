//! Finite permutation groups by exhaustive enumeration, with a multiplication table.
//!
//! Elements are indexed `0..order` in the lexicographic order of their image lists (GAP's order of
//! permutations), so element 0 is the identity and "the least element" of a set is its smallest
//! index. Every algorithm of this stage works on element indices through the table.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::bits::Bits;
use super::perm::Perm;
use super::GroupError;
use std::collections::HashMap;

/// A fast (non-cryptographic) hash for permutations and integer lists: a multiply-xor mix of
/// the words.
/// Only speed depends on it (lookups compare the permutations in full).
#[derive(Clone, Copy, Debug, Default)]
pub struct FastHash;

impl std::hash::BuildHasher for FastHash {
    type Hasher = MixHasher;
    fn build_hasher(&self) -> MixHasher {
        MixHasher(0)
    }
}

/// The hasher of [`FastHash`].
#[derive(Clone, Copy, Debug)]
pub struct MixHasher(u64);

impl std::hash::Hasher for MixHasher {
    fn finish(&self) -> u64 {
        let mut h = self.0;
        h ^= h >> 33;
        h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^ (h >> 33)
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            // `chunks_exact(8)` yields 8-byte slices only
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            let w = u64::from_le_bytes(b);
            self.write_u64(w);
        }
        for &b in chunks.remainder() {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, w: u64) {
        self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
    fn write_u32(&mut self, w: u32) {
        self.write_u64(w as u64);
    }
    fn write_u8(&mut self, w: u8) {
        self.write_u64(w as u64);
    }
    fn write_usize(&mut self, w: usize) {
        self.write_u64(w as u64);
    }
}

/// The elements by breadth-first closure under right multiplication by the generators (the
/// identity first), their index, and the right multiplication by each generator in this BFS
/// numbering (free from the lookups); `Err(TooLarge)` beyond [`MAX_ORDER`].
#[allow(clippy::type_complexity)]
fn enumerate(
    degree: usize,
    generators: &[Perm],
) -> Result<(Vec<Perm>, HashMap<Perm, usize, FastHash>, Vec<Vec<usize>>), GroupError> {
    let id = Perm::identity(degree);
    let mut elements = vec![id.clone()];
    let mut index: HashMap<Perm, usize, FastHash> = HashMap::default();
    index.insert(id, 0);
    let mut rgen_bfs: Vec<Vec<usize>> = vec![Vec::new(); generators.len()];
    let mut i = 0;
    while i < elements.len() {
        for (s, g) in generators.iter().enumerate() {
            let y = elements[i].then(g);
            let next = elements.len();
            let k = *index.entry(y).or_insert(next);
            if k == next {
                if next >= MAX_ORDER {
                    let order = super::StabChain::new(degree, generators).order();
                    return Err(GroupError::TooLarge {
                        limit: MAX_ORDER,
                        order: order.to_string(),
                    });
                }
                elements.push(elements[i].then(g));
            }
            rgen_bfs[s].push(k);
        }
        i += 1;
    }
    Ok((elements, index, rgen_bfs))
}

/// The multiplication table `mul[a * n + b] = a · b` from the right multiplications `rgen` by
/// the generators: along a BFS tree every b ≠ e is parent[b] · gen[via[b]], so
/// a · b = (a · parent[b]) · gen[via[b]] (no hashing per product).
fn multiplication_table(rgen: &[Vec<usize>], n: usize) -> Vec<u16> {
    let mut parent = vec![usize::MAX; n];
    let mut via = vec![usize::MAX; n];
    let mut order_bfs = vec![0usize];
    parent[0] = 0;
    let mut q = 0;
    while q < order_bfs.len() {
        let a = order_bfs[q];
        q += 1;
        for (s, r) in rgen.iter().enumerate() {
            let b = r[a];
            if parent[b] == usize::MAX {
                parent[b] = a;
                via[b] = s;
                order_bfs.push(b);
            }
        }
    }
    let mut mul = vec![0u16; n * n];
    for a in 0..n {
        mul[a * n] = a as u16;
        for &b in &order_bfs[1..] {
            let ab = rgen[via[b]][mul[a * n + parent[b]] as usize];
            mul[a * n + b] = ab as u16;
        }
    }
    mul
}

/// Inverses from the table (the identity's position in each row); `Err(Internal)` if a row
/// lacks it (not a group table).
fn inverses(mul: &[u16], n: usize) -> Result<Vec<usize>, GroupError> {
    let mut inv = vec![usize::MAX; n];
    for a in 0..n {
        if inv[a] == usize::MAX {
            let b = mul[a * n..(a + 1) * n]
                .iter()
                .position(|&x| x == 0)
                .ok_or_else(|| GroupError::Internal(format!("element {a} has no inverse")))?;
            inv[a] = b;
            inv[b] = a;
        }
    }
    Ok(inv)
}

/// Element orders from the table (powers a^k until the identity; row a stays in cache).
fn element_orders(mul: &[u16], n: usize) -> Vec<u32> {
    let mut elt_order = vec![0u32; n];
    for a in 0..n {
        let mut x = a;
        let mut o = 1u32;
        while x != 0 {
            x = mul[a * n + x] as usize;
            o += 1;
        }
        elt_order[a] = o;
    }
    elt_order
}

/// The largest group order handled (the multiplication table has `order²` entries).
pub const MAX_ORDER: usize = 5040;

/// A finite permutation group with all its elements and its multiplication table.
#[derive(Clone, Debug)]
pub struct PermGroup {
    degree: usize,
    generators: Vec<Perm>,
    elements: Vec<Perm>,
    index: HashMap<Perm, usize, FastHash>,
    /// `mul[a * n + b]` = index of `a · b` (first a, then b).
    mul: Vec<u16>,
    inv: Vec<usize>,
    gen_index: Vec<usize>,
    elt_order: Vec<u32>,
}

impl PermGroup {
    /// A generating set of the subgroup `h`, chosen greedily: in the order of decreasing element
    /// order (ties: smaller index first), every element not yet generated by the earlier choices.
    /// Deterministic; generates exactly `h` when `h` is a subgroup.
    pub fn greedy_generating_set(&self, h: &Bits) -> Vec<usize> {
        let mut cand: Vec<usize> = h.iter().filter(|&x| x != 0).collect();
        cand.sort_by_key(|&x| (std::cmp::Reverse(self.elt_order[x]), x));
        let mut gens: Vec<usize> = Vec::new();
        let mut cur = self.closure(&[]);
        let target = h.count();
        for x in cand {
            if cur.count() >= target {
                break;
            }
            if !cur.contains(x) {
                gens.push(x);
                cur = self.closure(&gens);
            }
        }
        gens
    }

    /// The group generated by `generators`, permutations of `degree` points. Enumerates the
    /// elements by closure; `Err` if a generator has another degree or the order exceeds
    /// [`MAX_ORDER`].
    pub fn new(degree: usize, generators: Vec<Perm>) -> Result<Self, GroupError> {
        for (k, g) in generators.iter().enumerate() {
            if g.degree() != degree {
                return Err(GroupError::Spec(format!(
                    "generator {} ({g}) acts on {} points, expected {degree}",
                    k + 1,
                    g.degree()
                )));
            }
        }
        let (elements, mut index, rgen_bfs) = enumerate(degree, &generators)?;
        // renumber in the lexicographic order of the image lists
        let n = elements.len();
        let mut by_value: Vec<usize> = (0..n).collect();
        by_value.sort_unstable_by(|&a, &b| elements[a].cmp(&elements[b]));
        let mut rank = vec![0usize; n];
        for (k, &x) in by_value.iter().enumerate() {
            rank[x] = k;
        }
        for v in index.values_mut() {
            *v = rank[*v];
        }
        let mut slots: Vec<Option<Perm>> = elements.into_iter().map(Some).collect();
        // `by_value` is a permutation of 0..n: every slot is taken exactly once
        let elements: Vec<Perm> = by_value.iter().filter_map(|&x| slots[x].take()).collect();
        let gen_index: Vec<usize> = generators.iter().map(|g| index[g]).collect();
        // right multiplication by each generator, in the sorted numbering
        let rgen: Vec<Vec<usize>> = rgen_bfs
            .iter()
            .map(|r| by_value.iter().map(|&x| rank[r[x]]).collect())
            .collect();
        let mul = multiplication_table(&rgen, n);
        let inv = inverses(&mul, n)?;
        let elt_order = element_orders(&mul, n);
        Ok(PermGroup {
            degree,
            generators,
            elements,
            index,
            mul,
            inv,
            gen_index,
            elt_order,
        })
    }

    /// The number of points acted on.
    pub fn degree(&self) -> usize {
        self.degree
    }
    /// The group order.
    pub fn order(&self) -> usize {
        self.elements.len()
    }
    /// The generators as given.
    pub fn generators(&self) -> &[Perm] {
        &self.generators
    }
    /// Indices of the generators.
    pub fn generator_indices(&self) -> &[usize] {
        &self.gen_index
    }
    /// All elements, sorted (element `k` is `elements()[k]`; 0 is the identity).
    pub fn elements(&self) -> &[Perm] {
        &self.elements
    }
    /// The element with index `k`.
    pub fn element(&self, k: usize) -> &Perm {
        &self.elements[k]
    }
    /// The index of `p`, or `None` if `p` is not in the group.
    pub fn index_of(&self, p: &Perm) -> Option<usize> {
        self.index.get(p).copied()
    }
    /// Whether `p` lies in the group.
    pub fn contains(&self, p: &Perm) -> bool {
        self.index.contains_key(p)
    }
    /// Index of `a · b` (first `a`, then `b`).
    #[inline]
    pub fn mul(&self, a: usize, b: usize) -> usize {
        self.mul[a * self.elements.len() + b] as usize
    }
    /// Index of `a⁻¹`.
    #[inline]
    pub fn inv(&self, a: usize) -> usize {
        self.inv[a]
    }
    /// Index of `g⁻¹ x g` (x conjugated by g, GAP's `x^g`).
    #[inline]
    pub fn conj(&self, x: usize, g: usize) -> usize {
        self.mul(self.mul(self.inv[g], x), g)
    }
    /// Index of `a^k` (k ≥ 0).
    pub fn pow(&self, a: usize, k: u64) -> usize {
        let mut r = 0;
        let mut base = a;
        let mut k = k % self.elt_order[a] as u64;
        while k > 0 {
            if k & 1 == 1 {
                r = self.mul(r, base);
            }
            base = self.mul(base, base);
            k >>= 1;
        }
        r
    }
    /// The order of element `a`.
    pub fn element_order(&self, a: usize) -> u64 {
        self.elt_order[a] as u64
    }
    /// The exponent (lcm of element orders).
    pub fn exponent(&self) -> u64 {
        self.elt_order
            .iter()
            .fold(1, |acc, &o| super::perm::lcm(acc, o as u64))
    }
    /// Whether the group is abelian (generators commute pairwise).
    pub fn is_abelian(&self) -> bool {
        let g = &self.gen_index;
        g.iter()
            .all(|&a| g.iter().all(|&b| self.mul(a, b) == self.mul(b, a)))
    }
    /// The empty bitset over the elements.
    pub fn empty_set(&self) -> Bits {
        Bits::new(self.order())
    }

    /// The subgroup generated by the elements `gens` (indices), as a set of elements.
    pub fn closure(&self, gens: &[usize]) -> Bits {
        let mut bits = Bits::new(self.order());
        let mut list = vec![0usize];
        bits.insert(0);
        let gens: Vec<usize> = gens.iter().copied().filter(|&g| g != 0).collect();
        let mut i = 0;
        while i < list.len() {
            let x = list[i];
            for &g in &gens {
                let y = self.mul(x, g);
                if !bits.contains(y) {
                    bits.insert(y);
                    list.push(y);
                }
            }
            i += 1;
        }
        bits
    }

    /// The subgroup generated by the subgroup `h` (as a set) and the element `x`.
    pub fn join_element(&self, h: &Bits, x: usize) -> Bits {
        let mut bits = h.clone();
        let hs: Vec<usize> = h.iter().collect();
        let mut list = hs.clone();
        // `list` stays a union of left cosets yH; closing it under right multiplication by x
        // makes it closed under H and x, hence the generated subgroup.
        let mut i = 0;
        while i < list.len() {
            let y = self.mul(list[i], x);
            if !bits.contains(y) {
                for &hh in &hs {
                    let z = self.mul(y, hh);
                    bits.insert(z);
                    list.push(z);
                }
            }
            i += 1;
        }
        bits
    }

    /// Whether `sub` (a set of elements) is closed under multiplication and contains e.
    pub fn is_subgroup(&self, sub: &Bits) -> bool {
        if !sub.contains(0) {
            return false;
        }
        let el: Vec<usize> = sub.iter().collect();
        el.iter()
            .all(|&a| el.iter().all(|&b| sub.contains(self.mul(a, b))))
    }

    /// `H^g = g⁻¹ H g` for a set `h`.
    pub fn conjugate_set(&self, h: &Bits, g: usize) -> Bits {
        let mut out = Bits::new(self.order());
        for x in h.iter() {
            out.insert(self.conj(x, g));
        }
        out
    }

    /// The normalizer `N(H) = {g : H^g = H}` of the subgroup with generators `gens` and
    /// elements `h`.
    pub fn normalizer(&self, h: &Bits, gens: &[usize]) -> Bits {
        let mut out = Bits::new(self.order());
        for g in 0..self.order() {
            if gens.iter().all(|&x| h.contains(self.conj(x, g))) {
                out.insert(g);
            }
        }
        out
    }

    /// The centralizer of element `x`.
    pub fn centralizer(&self, x: usize) -> Bits {
        let mut out = Bits::new(self.order());
        for g in 0..self.order() {
            if self.mul(g, x) == self.mul(x, g) {
                out.insert(g);
            }
        }
        out
    }

    /// The subgroup with elements `h` as a permutation group of its own (on the same points),
    /// generated by `gens`.
    pub fn subgroup(&self, gens: &[usize]) -> Result<PermGroup, GroupError> {
        let g: Vec<Perm> = gens.iter().map(|&k| self.elements[k].clone()).collect();
        PermGroup::new(self.degree, g)
    }

    /// The subgroup with elements `h` as a group of its own, with `map[k]` = the index in
    /// `self` of the subgroup's element `k`.
    pub fn subgroup_with_map(&self, h: &Bits) -> Result<(PermGroup, Vec<usize>), GroupError> {
        let gens = self.small_generating_set(h);
        let sub = self.subgroup(&gens)?;
        let map = sub
            .elements()
            .iter()
            .map(|p| {
                self.index_of(p).ok_or_else(|| {
                    GroupError::Internal(format!("subgroup element {p} is not in the group"))
                })
            })
            .collect::<Result<_, _>>()?;
        Ok((sub, map))
    }

    /// A short generating set of the subgroup `h`: [`greedy_generating_set`](Self::greedy_generating_set),
    /// then redundant generators dropped (each generator is needed: without it the closure is
    /// smaller).
    pub fn small_generating_set(&self, h: &Bits) -> Vec<usize> {
        let mut gens = self.greedy_generating_set(h);
        let target = h.count();
        // drop redundant generators
        let mut k = 0;
        while k < gens.len() && gens.len() > 1 {
            let mut rest = gens.clone();
            rest.remove(k);
            if self.closure(&rest).count() == target {
                gens = rest;
            } else {
                k += 1;
            }
        }
        gens
    }
}
