//! Character tables of groups with an abelian normal subgroup `A` of index 2 (dihedral,
//! dicyclic, `D_n × Z_2`, …) by Clifford theory, without eigenvectors.
//!
//! Method: the linear characters λ of `A` are built and proven as in [`super::abelian`]
//! (exponents of ζ_e). Fix `t ∉ A`; `λ^t(a) = λ(t⁻¹ a t)`. A `t`-fixed λ extends to the two
//! linear characters `μ(a t^i) = λ(a) ζ_e^{i w}` with `2w ≡ λ(t²) (mod e)`; a pair `λ ≠ λ^t`
//! induces `χ = Ind λ`: `χ(a) = λ(a) + λ^t(a)` on `A`, 0 off `A`.
//!
//! Proof of the result (exact, cheap): every μ is checked to be a homomorphism on all elements
//! and generators; every χ is an induced character (a genuine character) with `⟨χ, χ⟩ = 1`
//! computed exactly class-wise, hence irreducible; there are as many as classes and
//! `Σ χ(1)² = |Γ|` (checked here); the caller checks that the rows are pairwise distinct as
//! exact value lists — then they are all the irreducible characters.

// Index loops mirror the class-wise formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::bits::Bits;
use super::classes::ConjugacyClasses;
use super::{GroupError, PermGroup};
use std::collections::HashMap;

/// The largest rank of `Γ/Γ²` searched (at most `2^6 − 1` index-2 subgroups are tried).
const MAX_RANK: u32 = 6;

/// An abelian normal subgroup of index 2 of the non-abelian group `g`, if one is found: every
/// index-2 subgroup is the kernel of a map Γ → Γ/Γ² → Z_2, all of which are tried when Γ/Γ² has
/// rank ≤ 6. `None` means none was found (the caller uses the general method). The returned set
/// is exactly a normal subgroup of index 2 that is abelian (checked).
pub fn abelian_index2_subgroup(g: &PermGroup, cc: &ConjugacyClasses) -> Option<Bits> {
    let n = g.order();
    if n % 2 != 0 || g.is_abelian() {
        return None;
    }
    let mut sq: Vec<usize> = (0..n).map(|x| g.mul(x, x)).collect();
    sq.sort_unstable();
    sq.dedup();
    let s = g.closure(&sq);
    // label: Γ → F_2^k, kernel Γ², built coset by coset
    let mut label = vec![u32::MAX; n];
    let mut cur: Vec<usize> = s.iter().collect();
    for &x in &cur {
        label[x] = 0;
    }
    let mut k = 0u32;
    while cur.len() < n {
        if k >= MAX_RANK {
            return None;
        }
        let t = (0..n).find(|&x| label[x] == u32::MAX)?;
        let old = cur.clone();
        for &h in &old {
            let y = g.mul(h, t);
            if label[y] != u32::MAX {
                return None;
            }
            label[y] = label[h] ^ (1 << k);
            cur.push(y);
        }
        k += 1;
    }
    // label is a homomorphism (checked on all elements and generators)
    for &gen in g.generator_indices() {
        for x in 0..n {
            if label[g.mul(x, gen)] != label[x] ^ label[gen] {
                return None;
            }
        }
    }
    'cand: for w in 1u32..(1 << k) {
        let mut a = Bits::new(n);
        for x in 0..n {
            if (label[x] & w).count_ones() % 2 == 0 {
                a.insert(x);
            }
        }
        // necessary: C_Γ(x) ⊇ A for x ∈ A, so its class has at most 2 elements
        for x in a.iter() {
            if cc.size(cc.class_of[x]) > 2 {
                continue 'cand;
            }
        }
        let gens = g.small_generating_set(&a);
        for (i, &x) in gens.iter().enumerate() {
            for &y in &gens[..i] {
                if g.mul(x, y) != g.mul(y, x) {
                    continue 'cand;
                }
            }
        }
        return Some(a);
    }
    None
}

/// One irreducible character from the Clifford construction, on the classes of Γ.
pub struct RawCharacter {
    /// `χ(1)` (1 or 2).
    pub degree: u64,
    /// Values as multisets of exponents of ζ_e (`[]` is 0): `χ(g_j) = Σ ζ_e^k`.
    pub exponents: Vec<Vec<u64>>,
    /// The Frobenius–Schur indicator, computed exactly.
    pub indicator: i64,
}

/// All irreducible characters of `g` (with `a` an abelian normal subgroup of index 2, as from
/// [`abelian_index2_subgroup`]), each proven irreducible, `Σ χ(1)² = |Γ|`; complete once the
/// caller has checked the rows distinct (module documentation). `Err(Internal)` if a
/// check fails.
pub fn characters(
    g: &PermGroup,
    cc: &ConjugacyClasses,
    e: u64,
    a: &Bits,
) -> Result<Vec<RawCharacter>, GroupError> {
    let n = g.order();
    let c = Clifford::new(g, cc, e, a)?;
    let index: HashMap<&[u64], usize, super::group::FastHash> = c
        .lam
        .iter()
        .enumerate()
        .map(|(k, row)| (row.as_slice(), k))
        .collect();
    let mut out: Vec<RawCharacter> = Vec::with_capacity(c.r);
    for (li, row) in c.lam.iter().enumerate() {
        let conj: Vec<u64> = c.perm.iter().map(|&k| row[k]).collect();
        if conj == *row {
            out.extend(c.extensions(row)?);
        } else {
            let other = *index
                .get(conj.as_slice())
                .ok_or_else(|| err("λ^t is not a character of A"))?;
            if other > li {
                out.push(c.induced(row, &conj)?);
            }
        }
    }
    // completeness (with distinctness, checked by the caller): Σ χ(1)² = |Γ|
    let s: u64 = out.iter().map(|c| c.degree * c.degree).sum();
    if out.len() != c.r || s != n as u64 {
        return Err(err("wrong number of characters or Σ χ(1)² ≠ |Γ|"));
    }
    Ok(out)
}

fn err(m: &str) -> GroupError {
    GroupError::Internal(format!("index-2 character table: {m}"))
}

/// Γ with its abelian subgroup A of index 2 and an element t ∉ A: the linear characters λ of A
/// (exponents of ζ_ea), the action λ ↦ λ^t on them, and for each class of Γ the data its values
/// need.
struct Clifford<'a> {
    g: &'a PermGroup,
    a: &'a Bits,
    e: u64,
    r: usize,
    /// e / exponent of A: λ's exponents scaled to ζ_e.
    sc: u64,
    lam: Vec<Vec<u64>>,
    /// The A-class of t⁻¹ a t for each A-class of a.
    perm: Vec<usize>,
    /// Whether the class representative lies in A.
    in_a: Vec<bool>,
    /// For x ∈ A its A-class; for x ∉ A the A-class of x t⁻¹ (class representatives x).
    cls: Vec<usize>,
    /// The A-class of x² (class representatives x).
    sq: Vec<usize>,
    sizes: Vec<i64>,
    /// The A-class of t².
    ct2: usize,
    tinv: usize,
    /// `pos[x]` = index in A of x ∈ A.
    pos: Vec<usize>,
    a_class: Vec<usize>,
    fld: super::cyclotomic::CycField,
}

impl<'a> Clifford<'a> {
    fn new(
        g: &'a PermGroup,
        cc: &ConjugacyClasses,
        e: u64,
        a: &'a Bits,
    ) -> Result<Self, GroupError> {
        let n = g.order();
        if a.count() * 2 != n || e % 2 != 0 {
            return Err(err("not an index-2 subgroup"));
        }
        let (sub, map) = g.subgroup_with_map(a)?;
        if sub.order() * 2 != n || !sub.is_abelian() {
            return Err(err("the subgroup is not abelian of index 2"));
        }
        let mut pos = vec![usize::MAX; n];
        for (k, &x) in map.iter().enumerate() {
            pos[x] = k;
        }
        let ccs = ConjugacyClasses::new(&sub);
        let ea = sub.exponent();
        if e % ea != 0 {
            return Err(err("exponent of A does not divide e"));
        }
        let lam = super::abelian::linear_character_exponents(&sub, &ccs, ea)?;
        let t = (0..n)
            .find(|&x| !a.contains(x))
            .ok_or_else(|| err("no element outside A"))?;
        let tinv = g.inv(t);
        let ca = |x: usize| ccs.class_of[pos[x]];
        // classes of A are singletons
        let perm: Vec<usize> = ccs.reps.iter().map(|&k| ca(g.conj(map[k], t))).collect();
        let cls: Vec<usize> = cc
            .reps
            .iter()
            .map(|&x| {
                if a.contains(x) {
                    ca(x)
                } else {
                    ca(g.mul(x, tinv))
                }
            })
            .collect();
        let r = cc.len();
        Ok(Clifford {
            in_a: cc.reps.iter().map(|&x| a.contains(x)).collect(),
            sq: cc.reps.iter().map(|&x| ca(g.mul(x, x))).collect(),
            sizes: (0..r).map(|j| cc.size(j) as i64).collect(),
            ct2: ca(g.mul(t, t)),
            a_class: ccs.class_of.clone(),
            fld: super::cyclotomic::CycField::new(e),
            sc: e / ea,
            g,
            a,
            e,
            r,
            lam,
            perm,
            cls,
            tinv,
            pos,
        })
    }

    /// The A-class of x ∈ A.
    fn ca(&self, x: usize) -> usize {
        self.a_class[self.pos[x]]
    }

    /// The Frobenius–Schur indicator (1/|Γ|) Σ_j |C_j| χ(g_j²) of the character whose value
    /// χ(g_j²) is Σ ζ_e^k over `vals(j)`, exactly; `Err` unless it is −1, 0 or 1.
    fn indicator(&self, vals: &dyn Fn(usize) -> Vec<u64>) -> Result<i64, GroupError> {
        let n = self.g.order() as i64;
        let mut dense = vec![0i64; self.e as usize];
        for j in 0..self.r {
            for k in vals(j) {
                dense[k as usize] += self.sizes[j];
            }
        }
        self.fld
            .from_dense(&dense)
            .as_integer()
            .filter(|&x| x % n == 0)
            .map(|x| x / n)
            .filter(|x| (-1..=1).contains(x))
            .ok_or_else(|| err("indicator is not -1, 0 or 1"))
    }

    /// The two linear extensions to Γ of a t-invariant λ (`row`): μ(t) = w with w² = λ(t²),
    /// each checked to be a homomorphism on every element and generator.
    fn extensions(&self, row: &[u64]) -> Result<Vec<RawCharacter>, GroupError> {
        let (g, e, sc) = (self.g, self.e, self.sc);
        let n = g.order();
        let c = row[self.ct2] * sc % e;
        if c % 2 != 0 {
            return Err(err("λ(t²) has no square root in μ_e"));
        }
        let mut out = Vec::with_capacity(2);
        let mut elem_exp = vec![0u64; n];
        for w in [c / 2, (c / 2 + e / 2) % e] {
            // the homomorphism on all elements
            for x in 0..n {
                elem_exp[x] = if self.a.contains(x) {
                    row[self.ca(x)] * sc % e
                } else {
                    (row[self.ca(g.mul(x, self.tinv))] * sc + w) % e
                };
            }
            for &s in g.generator_indices() {
                for x in 0..n {
                    if elem_exp[g.mul(x, s)] != (elem_exp[x] + elem_exp[s]) % e {
                        return Err(err("an extension is not a homomorphism"));
                    }
                }
            }
            let mu = |j: usize| -> u64 {
                if self.in_a[j] {
                    row[self.cls[j]] * sc % e
                } else {
                    (row[self.cls[j]] * sc + w) % e
                }
            };
            let ind = self.indicator(&|j| vec![row[self.sq[j]] * sc % e])?;
            out.push(RawCharacter {
                degree: 1,
                exponents: (0..self.r).map(|j| vec![mu(j)]).collect(),
                indicator: ind,
            });
        }
        Ok(out)
    }

    /// The character induced from λ (`row`, with λ^t = `conj` ≠ λ): λ + λ^t on A, 0 off A;
    /// ⟨χ, χ⟩ = 1 checked exactly.
    fn induced(&self, row: &[u64], conj: &[u64]) -> Result<RawCharacter, GroupError> {
        let (e, sc) = (self.e, self.sc);
        let vals = |j: usize| -> Vec<u64> {
            if self.in_a[j] {
                vec![row[self.cls[j]] * sc % e, conj[self.cls[j]] * sc % e]
            } else {
                Vec::new()
            }
        };
        let mut dense = vec![0i64; e as usize];
        for j in 0..self.r {
            if let [x, y] = vals(j)[..] {
                dense[0] += 2 * self.sizes[j];
                dense[((x + e - y) % e) as usize] += self.sizes[j];
                dense[((y + e - x) % e) as usize] += self.sizes[j];
            }
        }
        if self.fld.from_dense(&dense).as_integer() != Some(self.g.order() as i64) {
            return Err(err("an induced character is not irreducible"));
        }
        let ind = self.indicator(&|j| vec![row[self.sq[j]] * sc % e, conj[self.sq[j]] * sc % e])?;
        Ok(RawCharacter {
            degree: 2,
            exponents: (0..self.r).map(vals).collect(),
            indicator: ind,
        })
    }
}
