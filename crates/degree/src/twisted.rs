//! Twisted subgroups of G = Γ × S¹, their conjugacy classes, n(·,·), Weyl groups over S¹, the module
//! A₁ᵗ(G) with its A(Γ)-action, twisted basic degrees and the folding homomorphisms Ψ_k.
//!
//! A twisted subgroup is K^{θ,l} = {(γ, z) ∈ K × S¹ : θ(γ) = z^l} for a subgroup K ≤ Γ, a
//! homomorphism θ: K → S¹ and a fold l ≥ 1. Homomorphisms are stored exactly as maps K → Z_E
//! (E = exponent of Γ, θ(k) = exp(2πi·θ_k/E)), one value per element of Γ (`u32::MAX` off K).
//! Two pairs are conjugate, (K^g, θ^g) with θ^g(y) = θ(g y g⁻¹); for every fold the classes, the
//! partial order, n(·,·) and |W(H)/S¹| = |Stab_{N(K)}(θ)|/|K| are the same, so one list of classes
//! (indexed by (K, θ)) serves every fold, and a module element records its fold.
#![allow(clippy::needless_range_loop)] // triangular solves read best with indices

use super::burnside::{
    exact_div, solve_upper_marks, to_i64, upper_marks, BurnsideElement, BurnsideRing,
};
use super::cyclo::Cyclo;
use super::lattice::SubgroupClasses;
use super::table::{gcd, GroupTable, Subgroup};
use super::DegreeError;
use std::collections::{HashMap, HashSet};

/// Marker for "not in the subgroup" in a homomorphism's value vector.
pub const OFF: u32 = u32::MAX;

/// One conjugacy class of twisted subgroups (K, θ) (at any fold).
#[derive(Clone, Debug)]
pub struct TwistedClass {
    /// Index of the class of K in [`SubgroupClasses`].
    pub subgroup_class: usize,
    /// θ on the representative K: θ(k) = exp(2πi·theta_k/E); `OFF` outside K.
    pub theta: Vec<u32>,
    /// m = |θ(K)|.
    pub image_order: u32,
    /// |Stab_{N(K)}(θ)|.
    pub stabilizer_order: usize,
    /// |W(K^θ)/S¹| = |Stab_{N(K)}(θ)|/|K|.
    pub weyl_over_s1: u64,
    /// The N(K)-orbit of θ (θ itself first).
    pub orbit: Vec<Vec<u32>>,
}

impl TwistedClass {
    /// The kernel of θ as a subgroup of the representative K.
    pub fn kernel(&self, table: &GroupTable, k: &Subgroup) -> Subgroup {
        let elems: Vec<u32> = k
            .elems
            .iter()
            .copied()
            .filter(|&x| self.theta[x as usize] == 0)
            .collect();
        // generate from all kernel elements, then keep a small generating set
        let gens = small_generating_set(table, &elems);
        table.closure(&gens)
    }
    /// θ on the given elements, as integers k with θ(g) = exp(2πik/m), m = image order.
    pub fn theta_on(&self, exponent: u32, elems: &[u32]) -> Vec<u32> {
        let f = exponent / self.image_order;
        elems.iter().map(|&g| self.theta[g as usize] / f).collect()
    }
}

/// A small generating set of the subgroup with these elements (greedy; exact).
pub fn small_generating_set(table: &GroupTable, elems: &[u32]) -> Vec<u32> {
    let mut sorted = elems.to_vec();
    // prefer elements of large order
    sorted.sort_by_key(|&x| (std::cmp::Reverse(table.element_order(x)), x));
    let mut gens = Vec::new();
    let mut cur = table.closure(&[]);
    for &x in &sorted {
        if cur.order() == elems.len() {
            break;
        }
        if !cur.contains(x) {
            gens.push(x);
            cur = table.closure(&gens);
        }
    }
    gens
}

/// Every homomorphism K → Z_E (E = exponent of Γ) as a value vector over Γ (`OFF` off K).
/// Exact: generator images are enumerated and checked on every edge of K's Cayley graph.
pub fn homomorphisms(table: &GroupTable, k: &Subgroup) -> Vec<Vec<u32>> {
    let e = table.exponent();
    let gens: Vec<u32> = if k.order() > 1 && k.gens.is_empty() {
        small_generating_set(table, &k.elems)
    } else {
        k.gens.clone()
    };
    let mut out = Vec::new();
    let mut assigned = Vec::new();
    extend(table, &gens, e, &mut assigned, &mut out);
    out
}

fn extend(
    table: &GroupTable,
    gens: &[u32],
    e: u32,
    assigned: &mut Vec<u32>,
    out: &mut Vec<Vec<u32>>,
) {
    let i = assigned.len();
    if i == gens.len() {
        if let Some(v) = propagate(table, &gens[..i], assigned, e) {
            out.push(v);
        }
        return;
    }
    let step = e / table.element_order(gens[i]);
    let mut a = 0;
    while a < e {
        assigned.push(a);
        let ok = i + 1 == gens.len() || propagate(table, &gens[..=i], assigned, e).is_some();
        if ok {
            extend(table, gens, e, assigned, out);
        }
        assigned.pop();
        a += step;
    }
}

/// The values of the homomorphism ⟨gens⟩ → Z_E with gens[j] ↦ vals[j], if it is well defined.
fn propagate(table: &GroupTable, gens: &[u32], vals: &[u32], e: u32) -> Option<Vec<u32>> {
    let mut v = vec![OFF; table.order()];
    v[0] = 0;
    let mut queue = vec![0u32];
    let mut i = 0;
    while i < queue.len() {
        let x = queue[i];
        for (g, &a) in gens.iter().zip(vals) {
            let y = table.mul(x, *g);
            let w = (v[x as usize] + a) % e;
            if v[y as usize] == OFF {
                v[y as usize] = w;
                queue.push(y);
            } else if v[y as usize] != w {
                return None;
            }
        }
        i += 1;
    }
    Some(v)
}

/// θ^g on K^g: y ↦ θ(g y g⁻¹).
fn conj_hom(table: &GroupTable, theta: &[u32], g: u32) -> Vec<u32> {
    let gi = table.inv(g);
    let mut out = vec![OFF; theta.len()];
    for (x, &v) in theta.iter().enumerate() {
        if v != OFF {
            out[table.conj(x as u32, g) as usize] = v;
        }
    }
    let _ = gi;
    out
}

fn image_order(theta: &[u32], e: u32) -> u32 {
    let g = theta
        .iter()
        .filter(|&&v| v != OFF)
        .fold(e, |acc, &v| gcd(acc, v));
    e / g
}

/// All conjugacy classes of twisted subgroups (K, θ) with n(·,·) among them.
#[derive(Clone, Debug)]
pub struct TwistedLattice {
    /// E: homomorphisms take values in Z_E.
    pub exponent: u32,
    /// Classes ordered by subgroup class, then image order, then θ (compatible with the order).
    pub classes: Vec<TwistedClass>,
    /// n(S,T) = number of subgroups in the class T containing the representative of S (dense).
    pub nlh: Vec<Vec<u64>>,
}

impl TwistedLattice {
    /// Enumerates every class (K, θ) over the given subgroup classes and computes n(·,·) exactly.
    pub fn new(table: &GroupTable, classes: &SubgroupClasses) -> Result<Self, DegreeError> {
        let e = table.exponent();
        let mut out: Vec<TwistedClass> = Vec::new();
        for (ci, k) in classes.reps.iter().enumerate() {
            let nk = &classes.normalizers[ci];
            let homs = homomorphisms(table, k);
            let mut done: HashSet<Vec<u32>> = HashSet::new();
            let mut here = Vec::new();
            for th in homs {
                if done.contains(&th) {
                    continue;
                }
                let mut orbit_set: HashSet<Vec<u32>> = HashSet::new();
                let mut orbit = Vec::new();
                for &g in &nk.elems {
                    let c = conj_hom(table, &th, g);
                    if orbit_set.insert(c.clone()) {
                        orbit.push(c);
                    }
                }
                for o in &orbit {
                    done.insert(o.clone());
                }
                // canonical representative: the least value vector of the orbit
                let rep_pos = (0..orbit.len())
                    .min_by(|&a, &b| orbit[a].cmp(&orbit[b]))
                    .unwrap_or(0);
                orbit.swap(0, rep_pos);
                if nk.order() % orbit.len() != 0 {
                    return Err(DegreeError::Lattice(
                        "orbit size does not divide |N(K)|".into(),
                    ));
                }
                let stab = nk.order() / orbit.len();
                if stab % k.order() != 0 {
                    return Err(DegreeError::Lattice(
                        "K does not fix its own homomorphism".into(),
                    ));
                }
                let theta = orbit[0].clone();
                here.push(TwistedClass {
                    subgroup_class: ci,
                    image_order: image_order(&theta, e),
                    theta,
                    stabilizer_order: stab,
                    weyl_over_s1: (stab / k.order()) as u64,
                    orbit,
                });
            }
            here.sort_by(|a, b| (a.image_order, &a.theta).cmp(&(b.image_order, &b.theta)));
            out.extend(here);
        }
        let nlh = twisted_nlh(table, classes, &out)?;
        Ok(TwistedLattice {
            exponent: e,
            classes: out,
            nlh,
        })
    }

    /// Number of twisted classes.
    pub fn len(&self) -> usize {
        self.classes.len()
    }
    /// True if there are no classes.
    pub fn is_empty(&self) -> bool {
        self.classes.is_empty()
    }

    /// The class of the pair (K, θ) for a subgroup K (any conjugate of a listed class) and a
    /// homomorphism given by its values on K's elements (Z_E, `OFF` elsewhere); None if θ is not
    /// a homomorphism of a listed class.
    pub fn class_of(
        &self,
        table: &GroupTable,
        classes: &SubgroupClasses,
        k: &Subgroup,
        theta: &[u32],
    ) -> Option<usize> {
        let ci = classes.class_of(k)?;
        let (t, _) = classes.conjugates[ci]
            .iter()
            .find(|(_, c)| c.elems == k.elems)?;
        // bring (K, θ) back to the representative: K = rep^t, so rep = K^{t⁻¹}
        let back = conj_hom(table, theta, table.inv(*t));
        self.classes
            .iter()
            .position(|c| c.subgroup_class == ci && c.orbit.contains(&back))
    }
}

fn twisted_nlh(
    table: &GroupTable,
    classes: &SubgroupClasses,
    tw: &[TwistedClass],
) -> Result<Vec<Vec<u64>>, DegreeError> {
    let n = tw.len();
    let nc = classes.len();
    // containing conjugates: for each (l, h), the conjugating t with L ⊆ H^t
    let mut cont: HashMap<(usize, usize), Vec<u32>> = HashMap::new();
    for l in 0..nc {
        for h in l..nc {
            if classes.reps[h].order() % classes.reps[l].order() != 0 {
                continue;
            }
            let ts: Vec<u32> = classes.conjugates[h]
                .iter()
                .filter(|(_, c)| classes.reps[l].is_subset(c))
                .map(|(t, _)| *t)
                .collect();
            if !ts.is_empty() {
                cont.insert((l, h), ts);
            }
        }
    }
    let mut nlh = vec![vec![0u64; n]; n];
    for (si, s) in tw.iter().enumerate() {
        let l = s.subgroup_class;
        let lel = &classes.reps[l].elems;
        for (ti, t) in tw.iter().enumerate().skip(si) {
            let Some(ts) = cont.get(&(l, t.subgroup_class)) else {
                continue;
            };
            let mut count = 0u64;
            for &c in ts {
                let ci = table.inv(c);
                for psi in &t.orbit {
                    if lel
                        .iter()
                        .all(|&x| s.theta[x as usize] == psi[table.conj(x, ci) as usize])
                    {
                        count += 1;
                    }
                }
            }
            nlh[si][ti] = count;
        }
        if nlh[si][si] != 1 {
            return Err(DegreeError::Lattice(format!(
                "twisted class {si}: n(S,S) = {}",
                nlh[si][si]
            )));
        }
    }
    Ok(nlh)
}

/// An element Σ b_T (T) of A₁ᵗ(G) at one fold: the coefficients are indexed by the twisted classes
/// of [`TwistedLattice`] taken at `fold`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TwistedElement {
    pub fold: u32,
    pub coeffs: Vec<i64>,
}

impl TwistedElement {
    /// The (class index, coefficient) pairs with a non-zero coefficient.
    pub fn terms(&self) -> Vec<(usize, i64)> {
        self.coeffs
            .iter()
            .enumerate()
            .filter(|(_, &c)| c != 0)
            .map(|(i, &c)| (i, c))
            .collect()
    }
}

/// The module A₁ᵗ(G) over A(Γ), with the twisted marks M(L,T) = n(L,T)|W(T)/S¹|.
#[derive(Clone, Debug)]
pub struct TwistedModule {
    lattice: TwistedLattice,
    marks: Vec<Vec<i64>>,
}

impl TwistedModule {
    /// Builds the module from the twisted lattice.
    pub fn new(lattice: TwistedLattice) -> Result<Self, DegreeError> {
        let n = lattice.len();
        let mut marks = vec![vec![0i64; n]; n];
        for l in 0..n {
            for t in l..n {
                if lattice.nlh[l][t] != 0 {
                    let v = lattice.nlh[l][t]
                        .checked_mul(lattice.classes[t].weyl_over_s1)
                        .ok_or(DegreeError::Overflow)?;
                    marks[l][t] = to_i64(v)?;
                }
            }
        }
        Ok(TwistedModule { lattice, marks })
    }
    /// The twisted lattice.
    pub fn lattice(&self) -> &TwistedLattice {
        &self.lattice
    }
    /// Number of twisted classes (the rank of each fold's part).
    pub fn rank(&self) -> usize {
        self.lattice.len()
    }
    /// The zero element at a fold.
    pub fn zero(&self, fold: u32) -> TwistedElement {
        TwistedElement {
            fold,
            coeffs: vec![0; self.rank()],
        }
    }
    /// The basis element (T) at a fold.
    pub fn basis(&self, t: usize, fold: u32) -> TwistedElement {
        let mut z = self.zero(fold);
        z.coeffs[t] = 1;
        z
    }
    fn check(&self, b: &TwistedElement) -> Result<(), DegreeError> {
        if b.coeffs.len() != self.rank() {
            return Err(DegreeError::Shape(format!(
                "twisted element with {} coefficients, module of rank {}",
                b.coeffs.len(),
                self.rank()
            )));
        }
        Ok(())
    }
    /// The twisted marks φ_L(b) = Σ_T b_T n(L,T)|W(T)/S¹| (exact).
    pub fn marks(&self, b: &TwistedElement) -> Result<Vec<i64>, DegreeError> {
        self.check(b)?;
        upper_marks(&self.marks, &b.coeffs)
    }
    /// The unique element at `fold` with these twisted marks; errors if a division is not exact.
    pub fn from_marks(&self, fold: u32, marks: &[i64]) -> Result<TwistedElement, DegreeError> {
        let n = self.rank();
        if marks.len() != n {
            return Err(DegreeError::Shape(format!(
                "{} marks for {n} twisted classes",
                marks.len()
            )));
        }
        let c = solve_upper_marks(&self.marks, marks, |h| format!("twisted class {h}"))?;
        Ok(TwistedElement { fold, coeffs: c })
    }
    /// The twisted basic degree with dim_C V^{H} = `dims[t]` for every twisted class t at `fold`:
    /// n_H = [dim_C V^H − Σ_{(K)>(H)} n_K n(H,K)|W(K)/S¹|]/|W(H)/S¹|, exact (error if not integral).
    pub fn twisted_degree(&self, fold: u32, dims: &[u64]) -> Result<TwistedElement, DegreeError> {
        let m: Vec<i64> = dims.iter().map(|&d| to_i64(d)).collect::<Result<_, _>>()?;
        self.from_marks(fold, &m)
    }
    /// b + c (same fold).
    pub fn add(
        &self,
        b: &TwistedElement,
        c: &TwistedElement,
    ) -> Result<TwistedElement, DegreeError> {
        self.check(b)?;
        self.check(c)?;
        if b.fold != c.fold {
            return Err(DegreeError::Shape(format!(
                "adding folds {} and {}",
                b.fold, c.fold
            )));
        }
        let coeffs = b
            .coeffs
            .iter()
            .zip(&c.coeffs)
            .map(|(x, y)| x.checked_add(*y).ok_or(DegreeError::Overflow))
            .collect::<Result<_, _>>()?;
        Ok(TwistedElement {
            fold: b.fold,
            coeffs,
        })
    }
    /// The A(Γ)-action a·b: φ_L(a·b) = φ_{pr L}(a)·φ_L(b) (exact).
    pub fn act(
        &self,
        ring: &BurnsideRing,
        a: &BurnsideElement,
        b: &TwistedElement,
    ) -> Result<TwistedElement, DegreeError> {
        let ma = ring.marks(a)?;
        let mb = self.marks(b)?;
        let m = mb
            .iter()
            .enumerate()
            .map(|(l, &x)| {
                let p = self.lattice.classes[l].subgroup_class;
                x.checked_mul(ma[p]).ok_or(DegreeError::Overflow)
            })
            .collect::<Result<Vec<_>, _>>()?;
        self.from_marks(b.fold, &m)
    }
    /// The folding homomorphism Ψ_k: (H^{θ,l}) ↦ (H^{θ,kl}).
    pub fn psi(&self, k: u32, b: &TwistedElement) -> Result<TwistedElement, DegreeError> {
        if k == 0 {
            return Err(DegreeError::Input("folding by k = 0".into()));
        }
        let fold = b.fold.checked_mul(k).ok_or(DegreeError::Overflow)?;
        Ok(TwistedElement {
            fold,
            coeffs: b.coeffs.clone(),
        })
    }
}

/// dim_C of the fixed space of K^{θ,l} (class `t` at fold `l`) in U_{l'} ⊗ V_χ, where (γ, z) acts by
/// z^{l'} ρ_χ(γ): zero unless l | l', else ⟨χ|_K, conj(θ^{l'/l})⟩_K = (1/|K|) Σ_k χ(k) θ(k)^{l'/l}.
/// `chi` at g is χ at element g in `Z[ζ_E]`. Exact; errors if the sum is not a non-negative integer
/// multiple of |K| (then `chi` is not a character).
pub fn twisted_fixed_dim(
    lattice: &TwistedLattice,
    classes: &SubgroupClasses,
    t: usize,
    fold: u32,
    chi: &[Cyclo],
    rep_fold: u32,
) -> Result<u64, DegreeError> {
    if fold == 0 || rep_fold == 0 {
        return Err(DegreeError::Input("folds must be ≥ 1".into()));
    }
    if rep_fold % fold != 0 {
        return Ok(0);
    }
    let q = (rep_fold / fold) as u64;
    let e = lattice.exponent;
    let c = &lattice.classes[t];
    let k = &classes.reps[c.subgroup_class];
    let mut acc = Cyclo::zero(e);
    for &x in &k.elems {
        let v = &chi[x as usize];
        if v.modulus() != e {
            return Err(DegreeError::Shape(format!(
                "character value in Z[ζ_{}], expected Z[ζ_{e}]",
                v.modulus()
            )));
        }
        let rot = ((c.theta[x as usize] as u64 * q) % e as u64) as u32;
        v.add_scaled_rotated(&mut acc, rot, 1)?;
    }
    let s = acc.as_integer().ok_or_else(|| {
        DegreeError::NotIntegral(format!("Σ χθ over twisted class {t} is not rational"))
    })?;
    let d = exact_div(s, k.order() as i64, || {
        format!("fixed dimension of twisted class {t}")
    })?;
    u64::try_from(d).map_err(|_| {
        DegreeError::NotIntegral(format!("negative fixed dimension at twisted class {t}"))
    })
}

/// dim_C V_χ^H = ⟨χ|_H, 1⟩ for a subgroup class h (exact; errors if not a non-negative integer).
pub fn fixed_dim(classes: &SubgroupClasses, h: usize, chi: &[Cyclo]) -> Result<u64, DegreeError> {
    let k = &classes.reps[h];
    let e = chi.first().map(|c| c.modulus()).unwrap_or(1);
    let mut acc = Cyclo::zero(e);
    for &x in &k.elems {
        chi[x as usize].add_scaled_rotated(&mut acc, 0, 1)?;
    }
    let s = acc
        .as_integer()
        .ok_or_else(|| DegreeError::NotIntegral(format!("Σ χ over class {h} is not rational")))?;
    let d = exact_div(s, k.order() as i64, || {
        format!("fixed dimension of class {h}")
    })?;
    u64::try_from(d)
        .map_err(|_| DegreeError::NotIntegral(format!("negative fixed dimension at class {h}")))
}
