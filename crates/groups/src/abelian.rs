//! Character tables of abelian groups, directly: every irreducible character is a homomorphism
//! Γ → μ_e (e = exponent), written as exponents of ζ_e; no eigenvectors, no cyclotomic
//! arithmetic.
//!
//! Method: a polycyclic sequence from the generators, `Γ_k = ⟨s_1, …, s_k⟩` with relative orders
//! `o_k = min{t ≥ 1 : s_k^t ∈ Γ_{k−1}}`, gives every element unique coordinates
//! `x = s_1^{i_1} ⋯ s_m^{i_m}`, `0 ≤ i_k < o_k`. A character is fixed by exponents `w_k`
//! (χ(s_k) = ζ_e^{w_k}) subject to `o_k w_k ≡ χ(s_k^{o_k})`, which has exactly `o_k` solutions
//! mod e: the |Γ| characters are enumerated level by level.
//!
//! Proof of the result (mandatory, exact, on exponents): every row satisfies
//! `χ(x s) = χ(x) χ(s)` for every element x and generator s (so it is a homomorphism), the rows
//! are pairwise distinct, and there are |Γ| of them, one per (singleton) class. Distinct
//! homomorphisms Γ → C^× of an abelian group are exactly its |Γ| irreducible characters.

use super::classes::ConjugacyClasses;
use super::group::FastHash;
use super::{GroupError, PermGroup};
use std::collections::HashMap;

/// The table of linear characters of an abelian group as exponents of ζ_e: `rows[a][j]` with
/// `χ_a(g_j) = ζ_e^{rows[a][j]}`, classes in the order of `cc` (rows in no particular order).
/// Proven complete and correct (see the module documentation); `Err(Internal)` if a check fails.
pub fn linear_character_exponents(
    g: &PermGroup,
    cc: &ConjugacyClasses,
    e: u64,
) -> Result<Vec<Vec<u64>>, GroupError> {
    let n = g.order();
    if cc.len() != n {
        return Err(GroupError::Internal(
            "abelian character table: classes are not singletons".into(),
        ));
    }
    let pc = Polycyclic::new(g)?;
    let ws = pc.exponent_vectors(e)?;
    let coords = pc.coords;
    // values on the classes
    let xs: Vec<&Vec<u32>> = cc.reps.iter().map(|&x| &coords[x]).collect();
    let rows: Vec<Vec<u64>> = ws
        .iter()
        .map(|w| {
            xs.iter()
                .map(|c| {
                    c.iter()
                        .zip(w)
                        .fold(0u64, |acc, (&i, &wk)| (acc + i as u64 * wk) % e)
                })
                .collect()
        })
        .collect();
    prove_linear_table(g, cc, e, &rows)?;
    Ok(rows)
}

/// Polycyclic coordinates of an abelian group along its generators s_1, s_2, …: every element
/// is s_1^{c_1} s_2^{c_2} ⋯ with 0 ≤ c_k < o_k (o_k the relative order of s_k over
/// ⟨s_1, …, s_{k−1}⟩), and s_k^{o_k} = s_1^{r_1} ⋯ s_{k−1}^{r_{k−1}} (the relation `rels[k]`).
struct Polycyclic {
    /// `coords[x]` = the coordinates of element x (one per level).
    coords: Vec<Vec<u32>>,
    rel_orders: Vec<u64>,
    rels: Vec<Vec<u32>>,
}

impl Polycyclic {
    /// The coordinates, with each element reached exactly once (checked).
    fn new(g: &PermGroup) -> Result<Self, GroupError> {
        let n = g.order();
        let mut in_sub = vec![false; n];
        in_sub[0] = true;
        let mut elems: Vec<usize> = vec![0];
        let mut coords: Vec<Vec<u32>> = vec![Vec::new(); n];
        let mut rel_orders: Vec<u64> = Vec::new();
        let mut rels: Vec<Vec<u32>> = Vec::new();
        for &s in g.generator_indices() {
            let mut x = s;
            let mut o = 1u64;
            while !in_sub[x] {
                x = g.mul(x, s);
                o += 1;
            }
            if o == 1 {
                continue;
            }
            let level = rel_orders.len();
            let mut rel = coords[x].clone();
            rel.resize(level, 0);
            let old = elems.clone();
            let mut pw = 0usize; // s^i
            for i in 1..o {
                pw = g.mul(pw, s);
                for &h in &old {
                    let y = g.mul(h, pw);
                    if in_sub[y] {
                        return Err(GroupError::Internal(
                            "abelian character table: coordinates are not unique".into(),
                        ));
                    }
                    in_sub[y] = true;
                    let mut c = coords[h].clone();
                    c.resize(level, 0);
                    c.push(i as u32);
                    coords[y] = c;
                    elems.push(y);
                }
            }
            rel_orders.push(o);
            rels.push(rel);
        }
        if elems.len() != n {
            return Err(GroupError::Internal(
                "abelian character table: the generators do not generate the group".into(),
            ));
        }
        let m = rel_orders.len();
        for c in coords.iter_mut() {
            c.resize(m, 0);
        }
        Ok(Polycyclic {
            coords,
            rel_orders,
            rels,
        })
    }

    /// Every character as the exponent vector w (χ(s_k) = ζ_e^{w_k}), level by level: w_k is
    /// one of the o_k solutions of o_k w_k = Σ r_l w_l (mod e); `Err` if none exists.
    fn exponent_vectors(&self, e: u64) -> Result<Vec<Vec<u64>>, GroupError> {
        let mut ws: Vec<Vec<u64>> = vec![Vec::new()];
        for (k, &o) in self.rel_orders.iter().enumerate() {
            let mut next = Vec::with_capacity(ws.len() * o as usize);
            for w in &ws {
                let c = self.rels[k]
                    .iter()
                    .zip(w)
                    .fold(0u64, |acc, (&i, &wl)| (acc + i as u64 * wl) % e);
                if c % o != 0 {
                    return Err(GroupError::Internal(
                        "abelian character table: a character does not extend".into(),
                    ));
                }
                for j in 0..o {
                    let mut w2 = w.clone();
                    w2.push((c / o + j * (e / o)) % e);
                    next.push(w2);
                }
            }
            ws = next;
        }
        Ok(ws)
    }
}

/// Checks that `rows` (exponents of ζ_e on the classes of the abelian group `g`) are |Γ|
/// pairwise distinct homomorphisms Γ → μ_e, exactly; this proves they are all its irreducible
/// characters. `Err(Internal)` names the failure.
pub fn prove_linear_table(
    g: &PermGroup,
    cc: &ConjugacyClasses,
    e: u64,
    rows: &[Vec<u64>],
) -> Result<(), GroupError> {
    let n = g.order();
    if !g.is_abelian() || cc.len() != n || rows.len() != n {
        return Err(GroupError::Internal(
            "abelian character table: wrong shape".into(),
        ));
    }
    let mut seen: HashMap<&[u64], usize, FastHash> = HashMap::with_capacity_and_hasher(n, FastHash);
    for (a, row) in rows.iter().enumerate() {
        if row.len() != n || row[cc.class_of[0]] != 0 || row.iter().any(|&x| x >= e) {
            return Err(GroupError::Internal(format!(
                "abelian character table: row {a} is malformed"
            )));
        }
        for &s in g.generator_indices() {
            let vs = row[cc.class_of[s]];
            for x in 0..n {
                if row[cc.class_of[g.mul(x, s)]] != (row[cc.class_of[x]] + vs) % e {
                    return Err(GroupError::Internal(format!(
                        "abelian character table: row {a} is not a homomorphism"
                    )));
                }
            }
        }
        if seen.insert(row.as_slice(), a).is_some() {
            return Err(GroupError::Internal(format!(
                "abelian character table: row {a} is repeated"
            )));
        }
    }
    Ok(())
}
