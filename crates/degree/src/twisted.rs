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
use super::DegreeError;
use hopfcert_groups::arith::gcd;
use hopfcert_groups::{Bits, CycField, Cyclotomic, Lattice, PermGroup};
use std::collections::{HashMap, HashSet};

/// Marker for "not in the subgroup" in a homomorphism's value vector.
pub const OFF: u32 = u32::MAX;

/// One conjugacy class of twisted subgroups (K, θ) (at any fold).
#[derive(Clone, Debug)]
pub struct TwistedClass {
    /// Index of the class of K in the subgroup [`Lattice`].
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
    /// The kernel of θ (a subgroup of the representative K), as a set of elements.
    pub fn kernel(&self) -> Bits {
        let mut ker = Bits::new(self.theta.len());
        for (x, &v) in self.theta.iter().enumerate() {
            if v == 0 {
                ker.insert(x);
            }
        }
        ker
    }
    /// θ on the given elements, as integers k with θ(g) = exp(2πik/m), m = image order.
    pub fn theta_on(&self, exponent: u32, elems: &[usize]) -> Vec<u32> {
        let f = exponent / self.image_order;
        elems.iter().map(|&g| self.theta[g] / f).collect()
    }
}

/// Every homomorphism K → Z_E (E = exponent of Γ) of the subgroup K = ⟨gens⟩ as a value vector
/// over Γ (`OFF` off K). Exact: generator images are enumerated and checked on every edge of
/// K's Cayley graph.
pub fn homomorphisms(g: &PermGroup, gens: &[usize]) -> Vec<Vec<u32>> {
    let e = exponent(g);
    let mut out = Vec::new();
    let mut assigned = Vec::new();
    extend(g, gens, e, &mut assigned, &mut out);
    out
}

/// The exponent of Γ as the modulus of homomorphism values (E ≤ |Γ| ≤ `MAX_ORDER`).
fn exponent(g: &PermGroup) -> u32 {
    g.exponent() as u32
}

fn extend(g: &PermGroup, gens: &[usize], e: u32, assigned: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
    let i = assigned.len();
    if i == gens.len() {
        if let Some(v) = propagate(g, &gens[..i], assigned, e) {
            out.push(v);
        }
        return;
    }
    let step = e / g.element_order(gens[i]) as u32;
    let mut a = 0;
    while a < e {
        assigned.push(a);
        let ok = i + 1 == gens.len() || propagate(g, &gens[..=i], assigned, e).is_some();
        if ok {
            extend(g, gens, e, assigned, out);
        }
        assigned.pop();
        a += step;
    }
}

/// The values of the homomorphism ⟨gens⟩ → Z_E with `gens[j] ↦ vals[j]`, if it is well defined
/// (checked on every edge of the Cayley graph of ⟨gens⟩).
pub fn propagate(g: &PermGroup, gens: &[usize], vals: &[u32], e: u32) -> Option<Vec<u32>> {
    let mut v = vec![OFF; g.order()];
    v[0] = 0;
    let mut queue = vec![0usize];
    let mut i = 0;
    while i < queue.len() {
        let x = queue[i];
        for (&s, &a) in gens.iter().zip(vals) {
            let y = g.mul(x, s);
            let w = (v[x] + a) % e;
            if v[y] == OFF {
                v[y] = w;
                queue.push(y);
            } else if v[y] != w {
                return None;
            }
        }
        i += 1;
    }
    Some(v)
}

/// θ^g on K^g: y ↦ θ(g y g⁻¹).
fn conj_hom(g: &PermGroup, theta: &[u32], t: usize) -> Vec<u32> {
    let mut out = vec![OFF; theta.len()];
    for (x, &v) in theta.iter().enumerate() {
        if v != OFF {
            out[g.conj(x, t)] = v;
        }
    }
    out
}

fn image_order(theta: &[u32], e: u32) -> u32 {
    let d = theta
        .iter()
        .filter(|&&v| v != OFF)
        .fold(e as u64, |acc, &v| gcd(acc, v as u64));
    // d divides e
    e / d as u32
}

/// All conjugacy classes of twisted subgroups (K, θ) with n(·,·) among them.
#[derive(Clone, Debug)]
pub struct TwistedLattice {
    /// E: homomorphisms take values in Z_E.
    pub exponent: u32,
    /// Q(ζ_E), where the fixed-point sums are evaluated.
    pub field: CycField,
    /// Classes ordered by subgroup class, then image order, then θ (compatible with the order).
    pub classes: Vec<TwistedClass>,
    /// n(S,T) = number of subgroups in the class T containing the representative of S (dense).
    pub nlh: Vec<Vec<u64>>,
}

impl TwistedLattice {
    /// Enumerates every class (K, θ) over the given subgroup classes and computes n(·,·) exactly.
    pub fn new(g: &PermGroup, lattice: &Lattice) -> Result<Self, DegreeError> {
        let e = exponent(g);
        let mut out: Vec<TwistedClass> = Vec::new();
        for ci in 0..lattice.len() {
            let mut here = classes_over(g, lattice, ci, e)?;
            here.sort_by(|a, b| (a.image_order, &a.theta).cmp(&(b.image_order, &b.theta)));
            out.extend(here);
        }
        let nlh = twisted_nlh(g, lattice, &out)?;
        Ok(TwistedLattice {
            exponent: e,
            field: CycField::new(e as u64),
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
        g: &PermGroup,
        lattice: &Lattice,
        k: &Bits,
        theta: &[u32],
    ) -> Option<usize> {
        let ci = lattice.class_of(k)?;
        let class = &lattice.classes[ci];
        let pos = class.conjugates.iter().position(|c| c == k)?;
        // bring (K, θ) back to the representative: K = rep^t, so rep = K^{t⁻¹}
        let back = conj_hom(g, theta, g.inv(class.transversal[pos]));
        self.classes
            .iter()
            .position(|c| c.subgroup_class == ci && c.orbit.contains(&back))
    }
}

/// The first element (in index order) of every coset m·K of K in the normalizer `norm` ⊇ K.
/// Conjugating a homomorphism θ: K → Z_E by m·k (k ∈ K) gives θ^m (θ^{mk}(y) = θ^m(k y k⁻¹)
/// = θ^m(y), Z_E being abelian), so these elements give every conjugate θ^m, m ∈ N(K), and each
/// for the first time at the same m as a walk over all of N(K) in index order.
fn coset_reps(g: &PermGroup, norm: &Bits, k: &Bits) -> Vec<usize> {
    let kel: Vec<usize> = k.iter().collect();
    let mut covered = vec![false; g.order()];
    let mut reps = Vec::new();
    for m in norm.iter() {
        if covered[m] {
            continue;
        }
        reps.push(m);
        for &x in &kel {
            covered[g.mul(m, x)] = true;
        }
    }
    reps
}

/// The twisted classes (K, θ) over the subgroup class `ci`: one per N(K)-orbit of
/// homomorphisms θ, represented by the least value vector of its orbit.
fn classes_over(
    g: &PermGroup,
    lattice: &Lattice,
    ci: usize,
    e: u32,
) -> Result<Vec<TwistedClass>, DegreeError> {
    let class = &lattice.classes[ci];
    let norm = coset_reps(g, &class.normalizer, &class.elements);
    let mut done: HashSet<Vec<u32>> = HashSet::new();
    let mut here = Vec::new();
    for th in homomorphisms(g, &class.generators) {
        if done.contains(&th) {
            continue;
        }
        let mut orbit_set: HashSet<Vec<u32>> = HashSet::new();
        let mut orbit = Vec::new();
        for &m in &norm {
            let c = conj_hom(g, &th, m);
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
        if class.normalizer_order % orbit.len() != 0 {
            return Err(DegreeError::Lattice(
                "orbit size does not divide |N(K)|".into(),
            ));
        }
        let stab = class.normalizer_order / orbit.len();
        if stab % class.order != 0 {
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
            weyl_over_s1: (stab / class.order) as u64,
            orbit,
        });
    }
    Ok(here)
}

fn twisted_nlh(
    g: &PermGroup,
    lattice: &Lattice,
    tw: &[TwistedClass],
) -> Result<Vec<Vec<u64>>, DegreeError> {
    let n = tw.len();
    let nc = lattice.len();
    let cls = &lattice.classes;
    // containing conjugates: for each (l, h), the conjugating t with L ⊆ H^t
    let mut cont: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for l in 0..nc {
        for h in l..nc {
            if lattice.n(l, h) == 0 {
                continue;
            }
            let ts: Vec<usize> = cls[h]
                .conjugates
                .iter()
                .zip(&cls[h].transversal)
                .filter(|(c, _)| cls[l].elements.is_subset(c))
                .map(|(_, &t)| t)
                .collect();
            cont.insert((l, h), ts);
        }
    }
    let elements: Vec<Vec<usize>> = cls.iter().map(|c| c.elements.iter().collect()).collect();
    let mut nlh = vec![vec![0u64; n]; n];
    for (si, s) in tw.iter().enumerate() {
        let lel = &elements[s.subgroup_class];
        for (ti, t) in tw.iter().enumerate().skip(si) {
            let Some(ts) = cont.get(&(s.subgroup_class, t.subgroup_class)) else {
                continue;
            };
            let mut count = 0u64;
            for &c in ts {
                let ci = g.inv(c);
                for psi in &t.orbit {
                    if lel.iter().all(|&x| s.theta[x] == psi[g.conj(x, ci)]) {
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
/// `chi` at g is χ at element g in `Q(ζ_E)`. Exact; errors if the sum is not a non-negative integer
/// multiple of |K| (then `chi` is not a character).
pub fn twisted_fixed_dim(
    lattice: &TwistedLattice,
    classes: &Lattice,
    t: usize,
    fold: u32,
    chi: &[Cyclotomic],
    rep_fold: u32,
) -> Result<u64, DegreeError> {
    if fold == 0 || rep_fold == 0 {
        return Err(DegreeError::Input("folds must be ≥ 1".into()));
    }
    if rep_fold % fold != 0 {
        return Ok(0);
    }
    let q = (rep_fold / fold) as u64;
    let e = lattice.exponent as u64;
    let c = &lattice.classes[t];
    let k = &classes.classes[c.subgroup_class];
    if let Some(v) = chi.iter().find(|v| v.n != e) {
        return Err(DegreeError::Shape(format!(
            "character value in Q(ζ_{}), expected Q(ζ_{e})",
            v.n
        )));
    }
    let sum = lattice
        .field
        .sum_rotated(
            k.elements
                .iter()
                .map(|x| (&chi[x], (c.theta[x] as u64 * q) % e, 1)),
        )
        .ok_or(DegreeError::Overflow)?;
    let s = sum.as_integer().ok_or_else(|| {
        DegreeError::NotIntegral(format!("Σ χθ over twisted class {t} is not rational"))
    })?;
    let d = exact_div(s, k.order as i64, || {
        format!("fixed dimension of twisted class {t}")
    })?;
    u64::try_from(d).map_err(|_| {
        DegreeError::NotIntegral(format!("negative fixed dimension at twisted class {t}"))
    })
}

/// dim_C V_χ^H = ⟨χ|_H, 1⟩ for a subgroup class h, χ with values in `field` (exact; errors if
/// not a non-negative integer).
pub fn fixed_dim(
    field: &CycField,
    classes: &Lattice,
    h: usize,
    chi: &[Cyclotomic],
) -> Result<u64, DegreeError> {
    let k = &classes.classes[h];
    if let Some(v) = chi.iter().find(|v| v.n != field.n) {
        return Err(DegreeError::Shape(format!(
            "character value in Q(ζ_{}), expected Q(ζ_{})",
            v.n, field.n
        )));
    }
    let sum = field
        .sum_rotated(k.elements.iter().map(|x| (&chi[x], 0, 1)))
        .ok_or(DegreeError::Overflow)?;
    let s = sum
        .as_integer()
        .ok_or_else(|| DegreeError::NotIntegral(format!("Σ χ over class {h} is not rational")))?;
    let d = exact_div(s, k.order as i64, || {
        format!("fixed dimension of class {h}")
    })?;
    u64::try_from(d)
        .map_err(|_| DegreeError::NotIntegral(format!("negative fixed dimension at class {h}")))
}
