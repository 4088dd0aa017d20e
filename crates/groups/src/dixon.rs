//! Dixon's method for the character table of a non-abelian group (see [`super::characters`] for
//! the method and its verification), in named stages: the prime, the common eigenspaces of the
//! class matrices mod p, each character's values lifted from the eigenvalues of ρ(g) mod p,
//! the indicators and conjugates, and the final verification.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::characters::{gap_order, Character, CharacterTable, Multiset};
use super::classes::ConjugacyClasses;
use super::cyclotomic::{CycField, Cyclotomic};
use super::group::FastHash;
use super::modp::{is_prime, primitive_root, Fp};
use super::{GroupError, PermGroup};
use std::collections::HashMap;
use std::rc::Rc;

/// The character table of `g` (classes `cc`, exponent `e`) by Dixon's method, exact and
/// verified; `Err(Internal)` if a step or the verification fails (never a wrong table).
pub(crate) fn table(
    g: &PermGroup,
    cc: ConjugacyClasses,
    e: u64,
) -> Result<CharacterTable, GroupError> {
    let order = g.order() as u64;
    let p = dixon_prime(e, order)?;
    let f = Fp::new(p);
    let z = f.pow(primitive_root(p), (p - 1) / e); // image of ζ_e
    let spaces = eigenspaces(g, &cc, &f, z, e)?;
    let lift = Lift::new(g, cc, f, z, e);
    let mut chars = Vec::new();
    // each value as a multiset of exponents of ζ_e (a sum of χ(1) roots of unity)
    let mut multisets: Vec<Vec<Multiset>> = Vec::new();
    let mut value_memo: HashMap<Multiset, Cyclotomic> = HashMap::new();
    for s in &spaces {
        let (c, ms) = lift.character(&s[0], &mut value_memo)?;
        chars.push(c);
        multisets.push(ms);
    }
    let idx = gap_order(&chars);
    let mut chars: Vec<Character> = idx.iter().map(|&k| chars[k].clone()).collect();
    let multisets: Vec<&Vec<Multiset>> = idx.iter().map(|&k| &multisets[k]).collect();
    let found = lift.indicators_and_conjugates(&chars, &multisets)?;
    for (c, (nu, conjugate)) in chars.iter_mut().zip(found) {
        c.indicator = nu;
        c.conjugate = conjugate;
    }
    lift.verified_table(chars, &multisets, value_memo)
}

/// The Dixon prime: the least p ≡ 1 mod e with p > |Γ| (so F_p holds the e-th roots of unity
/// and separates the characters); `Err(Internal)` beyond 2^25.
fn dixon_prime(e: u64, order: u64) -> Result<u64, GroupError> {
    let mut p = e + 1;
    while !(p > order && is_prime(p)) {
        p += e;
    }
    if p >= 1 << 25 {
        return Err(GroupError::Internal(format!(
            "Dixon prime {p} is too large"
        )));
    }
    Ok(p)
}

/// The class matrix `M_i[j][k] = #{(x, y) ∈ C_i × C_j : x y = z_k}` mod p.
fn class_matrix(g: &PermGroup, cc: &ConjugacyClasses, f: &Fp, i: usize) -> Vec<Vec<u64>> {
    let r = cc.len();
    let mut m = vec![vec![0u64; r]; r];
    for k in 0..r {
        let zk = cc.reps[k];
        for &x in &cc.members[i] {
            let y = g.mul(g.inv(x), zk);
            m[cc.class_of[y]][k] += 1;
        }
    }
    for row in m.iter_mut() {
        for x in row.iter_mut() {
            *x = f.reduce(*x);
        }
    }
    m
}

/// The r one-dimensional common eigenspaces of the class matrices mod p: F_p^r split first by
/// the central characters (explicitly, see `central_spaces`), then by non-central class
/// matrices, classes of large element order first (their class sums separate the most
/// characters; central ones are scalars on every space). `Err(Internal)` if they do not split.
fn eigenspaces(
    g: &PermGroup,
    cc: &ConjugacyClasses,
    f: &Fp,
    z: u64,
    e: u64,
) -> Result<Vec<Vec<Vec<u64>>>, GroupError> {
    let r = cc.len();
    let mut spaces = central_spaces(g, cc, f, z, e)?;
    let mut tries: Vec<usize> = (1..r).filter(|&i| cc.size(i) != 1).collect();
    tries.sort_by_key(|&i| (std::cmp::Reverse(cc.orders[i]), i));
    for i in tries {
        if spaces.iter().all(|s| s.len() == 1) {
            break;
        }
        let m = class_matrix(g, cc, f, i);
        let mut next = Vec::new();
        for basis in spaces {
            if basis.len() == 1 {
                next.push(basis);
                continue;
            }
            next.extend(split(f, &m, basis)?);
        }
        spaces = next;
    }
    if spaces.len() != r || spaces.iter().any(|s| s.len() != 1) {
        return Err(GroupError::Internal(format!(
            "Dixon splitting mod {} left {} spaces for {r} classes",
            f.p,
            spaces.len()
        )));
    }
    Ok(spaces)
}

/// What lifting a central character to exact values needs: the field, its roots of unity, the
/// discrete logarithm of the images of ζ_e mod p, class sizes, inverse classes, power maps.
struct Lift<'a> {
    cc: ConjugacyClasses,
    g: &'a PermGroup,
    f: Fp,
    /// The image of ζ_e in F_p.
    z: u64,
    e: u64,
    order: u64,
    fld: CycField,
    roots: Vec<Cyclotomic>,
    zlog: HashMap<u64, u64>,
    sizes: Vec<u64>,
    inv_class: Vec<usize>,
    /// `pw[j][l]` = class of g_j^l.
    pw: Vec<Vec<usize>>,
}

impl<'a> Lift<'a> {
    fn new(g: &'a PermGroup, cc: ConjugacyClasses, f: Fp, z: u64, e: u64) -> Self {
        let r = cc.len();
        let fld = CycField::new(e);
        let roots = fld.all_roots();
        let zlog = (0..e).map(|k| (f.pow(z, k), k)).collect();
        Lift {
            g,
            z,
            e,
            order: g.order() as u64,
            roots,
            zlog,
            sizes: (0..r).map(|k| cc.size(k) as u64).collect(),
            inv_class: (0..r).map(|k| cc.inverse_class(g, k)).collect(),
            pw: (0..r)
                .map(|j| (0..cc.orders[j]).map(|l| cc.power_map(g, j, l)).collect())
                .collect(),
            cc,
            fld,
            f,
        }
    }

    /// The character of the eigenvector `w` (a central character up to scale), with each value
    /// as a multiset of exponents of ζ_e; `value_memo` builds each distinct value once.
    fn character(
        &self,
        w: &[u64],
        value_memo: &mut HashMap<Multiset, Cyclotomic>,
    ) -> Result<(Character, Vec<Multiset>), GroupError> {
        let (d, vals_p) = self.degree_and_residues(w)?;
        if d == 1 {
            return self.linear(&vals_p);
        }
        let ms = self.eigenvalue_multisets(d, &vals_p)?;
        let values: Vec<Cyclotomic> = ms
            .iter()
            .map(|m| {
                value_memo
                    .entry(m.clone())
                    .or_insert_with(|| {
                        let terms = m.iter().map(|&(x, mult)| (x, mult as i64));
                        self.fld.sum_of_roots(&self.roots, terms)
                    })
                    .clone()
            })
            .collect();
        let c = Character {
            degree: d,
            values,
            indicator: 0,
            conjugate: 0,
        };
        Ok((c, ms))
    }

    /// χ(1) from the norm, χ(1)² = |Γ| / Σ_j ω_j ω_{j*} / |C_j|, and χ(g_j) mod p from ω.
    fn degree_and_residues(&self, w: &[u64]) -> Result<(u64, Vec<u64>), GroupError> {
        let (f, r, p, order) = (&self.f, self.cc.len(), self.f.p, self.order);
        if w[0] == 0 {
            return Err(GroupError::Internal(
                "eigenvector vanishes at the identity".into(),
            ));
        }
        let iv = f.inv(w[0]);
        let omega: Vec<u64> = w.iter().map(|&x| f.mul(x, iv)).collect();
        let mut sum = 0u64;
        for j in 0..r {
            let t = f.mul(
                f.mul(omega[j], omega[self.inv_class[j]]),
                f.inv(self.sizes[j] % p),
            );
            sum = f.add(sum, t);
        }
        let d2 = f.mul(order % p, f.inv(sum));
        let d = (1..=order)
            .take_while(|d| d * d <= order)
            .find(|d| d * d % p == d2)
            .ok_or_else(|| GroupError::Internal("no integer degree".into()))?;
        let vals_p = (0..r)
            .map(|j| f.mul(f.mul(d % p, omega[j]), f.inv(self.sizes[j] % p)))
            .collect();
        Ok((d, vals_p))
    }

    /// A linear character takes root-of-unity values: read them off the residues.
    fn linear(&self, vals_p: &[u64]) -> Result<(Character, Vec<Multiset>), GroupError> {
        let mut values = Vec::with_capacity(vals_p.len());
        let mut ms = Vec::with_capacity(vals_p.len());
        for (j, &v) in vals_p.iter().enumerate() {
            let k = *self.zlog.get(&v).ok_or_else(|| {
                GroupError::Internal("linear character value is not a root of unity".into())
            })?;
            if k % (self.e / self.cc.orders[j]) != 0 {
                return Err(GroupError::Internal(
                    "linear character value of wrong order".into(),
                ));
            }
            values.push(self.roots[k as usize].clone());
            ms.push(Rc::new(vec![(k, 1)]));
        }
        let c = Character {
            degree: 1,
            values,
            indicator: 0,
            conjugate: 0,
        };
        Ok((c, ms))
    }

    /// Every value as the multiset of eigenvalues of ρ(g) (exponents of ζ_e): lifted for the
    /// classes of largest order in their cyclic group; the classes of powers g^l inherit the
    /// eigenvalues λ ↦ λ^l.
    fn eigenvalue_multisets(&self, d: u64, vals_p: &[u64]) -> Result<Vec<Multiset>, GroupError> {
        let r = self.cc.len();
        let e = self.e;
        let mut eig: Vec<Option<Vec<(u64, u64)>>> = vec![None; r]; // (exponent of ζ_e, mult)
        let mut by_order: Vec<usize> = (0..r).collect();
        by_order.sort_by_key(|&j| std::cmp::Reverse(self.cc.orders[j]));
        for &j in &by_order {
            if eig[j].is_some() {
                continue;
            }
            let o = self.cc.orders[j];
            let found = self.class_eigenvalues(d, vals_p, j)?;
            for l in 0..o {
                let c = self.pw[j][l as usize];
                if eig[c].is_none() {
                    let mut m: Vec<(u64, u64)> =
                        found.iter().map(|&(x, mult)| (x * l % e, mult)).collect();
                    m.sort_unstable();
                    eig[c] = Some(m);
                }
            }
        }
        // every class j is the power j^1 of itself, so the loop above reached it
        eig.into_iter()
            .map(|m| {
                m.map(Rc::new)
                    .ok_or_else(|| GroupError::Internal("a class without eigenvalues".into()))
            })
            .collect()
    }

    /// The eigenvalues of ρ(g_j), g_j of order o, with multiplicity (exponents of ζ_e): the roots
    /// among the o-th roots of unity of the characteristic polynomial mod p given by the power
    /// sums χ(g^t), t = 1..d (Newton's identities). `Err(Internal)` if fewer than d are found.
    fn class_eigenvalues(
        &self,
        d: u64,
        vals_p: &[u64],
        j: usize,
    ) -> Result<Vec<(u64, u64)>, GroupError> {
        let (f, e) = (&self.f, self.e);
        let o = self.cc.orders[j];
        let mut poly = self.charpoly_from_power_sums(d, |t| vals_p[self.pw[j][(t % o) as usize]]);
        let zo = f.pow(self.z, e / o);
        let mut found: Vec<(u64, u64)> = Vec::new();
        let mut total = 0u64;
        let mut lam = 1u64;
        for k in 0..o {
            // multiplicity of λ = zo^k by repeated synthetic division
            while poly.len() > 1 {
                let (q, rem) = f.divide_linear(&poly, lam);
                if rem != 0 {
                    break;
                }
                poly = q;
                total += 1;
                match found.last_mut() {
                    Some(last) if last.0 == (e / o) * k => last.1 += 1,
                    _ => found.push(((e / o) * k, 1)),
                }
            }
            if total == d {
                break;
            }
            lam = f.mul(lam, zo);
        }
        if total != d {
            return Err(GroupError::Internal(
                "eigenvalues of a class are not roots of unity mod p".into(),
            ));
        }
        Ok(found)
    }

    /// The monic polynomial of degree d (coefficient of x^i at i) whose roots have the power sums
    /// `ps(t)`, t = 1..d: k e_k = Σ_{i=1}^k (−1)^{i−1} e_{k−i} p_i, then
    /// x^d − e1 x^{d−1} + e2 x^{d−2} − ….
    fn charpoly_from_power_sums(&self, d: u64, ps: impl Fn(u64) -> u64) -> Vec<u64> {
        let f = &self.f;
        let ps: Vec<u64> = (1..=d).map(ps).collect();
        let mut el = vec![1u64];
        for k in 1..=d as usize {
            let mut acc = 0u64;
            for i in 1..=k {
                let t = f.mul(el[k - i], ps[i - 1]);
                acc = if i % 2 == 1 {
                    f.add(acc, t)
                } else {
                    f.sub(acc, t)
                };
            }
            el.push(f.mul(acc, f.inv(k as u64 % f.p)));
        }
        let mut poly = vec![0u64; d as usize + 1];
        for (k, &ek) in el.iter().enumerate() {
            poly[d as usize - k] = if k % 2 == 0 { ek } else { f.sub(0, ek) };
        }
        poly
    }

    /// For every character (GAP order): the indicator ν = (1/|Γ|) Σ_j |C_j| χ(g_j²), exactly
    /// (summed on the exponents of ζ_e, reduced once), and the index of the complex conjugate
    /// row (conj(Σ ζ^x) = Σ ζ^{−x}, found by exact lookup).
    fn indicators_and_conjugates(
        &self,
        chars: &[Character],
        multisets: &[&Vec<Multiset>],
    ) -> Result<Vec<(i64, usize)>, GroupError> {
        let (r, e, order, fld) = (self.cc.len(), self.e, self.order, &self.fld);
        let sq: Vec<usize> = (0..r).map(|j| self.pw[j][2 % self.pw[j].len()]).collect();
        let row_index: HashMap<&Vec<Cyclotomic>, usize, FastHash> = chars
            .iter()
            .enumerate()
            .map(|(k, c)| (&c.values, k))
            .collect();
        let mut conj_memo: HashMap<&Multiset, Cyclotomic> = HashMap::new();
        // weights w_k = Σ_{j : g_j² ∈ C_k} |C_j|: ν |Γ| = Σ_k w_k χ(g_k)
        let mut wsq = vec![0i64; r];
        for j in 0..r {
            wsq[sq[j]] += self.sizes[j] as i64;
        }
        let mut found: Vec<(i64, usize)> = Vec::with_capacity(r);
        for a in 0..r {
            let mut dense = vec![0i64; fld.phi];
            for k in (0..r).filter(|&k| wsq[k] != 0) {
                for &(x, c) in chars[a].values[k].terms() {
                    dense[x as usize] += wsq[k] * c;
                }
            }
            let nu = fld
                .from_dense(&dense)
                .as_integer()
                .filter(|&x| x % order as i64 == 0)
                .map(|x| x / order as i64)
                .filter(|x| (-1..=1).contains(x))
                .ok_or_else(|| GroupError::Internal("indicator is not -1, 0 or 1".into()))?;
            let conj: Vec<Cyclotomic> = multisets[a]
                .iter()
                .map(|m| {
                    conj_memo
                        .entry(m)
                        .or_insert_with(|| {
                            let terms = m.iter().map(|&(x, mult)| ((e - x) % e, mult as i64));
                            fld.sum_of_roots(&self.roots, terms)
                        })
                        .clone()
                })
                .collect();
            let conjugate = *row_index
                .get(&conj)
                .ok_or_else(|| GroupError::Internal("conjugate character missing".into()))?;
            found.push((nu, conjugate));
        }
        Ok(found)
    }

    /// The table, verified: Galois images of values through their multisets
    /// (σ_t(Σ ζ^x) = Σ ζ^{xt}), and the sharper bound |σ(χ(g))| ≤ χ(1) used only when every
    /// multiset has exactly χ(1) elements (checked here, not assumed).
    fn verified_table(
        self,
        chars: Vec<Character>,
        multisets: &[&Vec<Multiset>],
        value_memo: HashMap<Multiset, Cyclotomic>,
    ) -> Result<CharacterTable, GroupError> {
        let Lift {
            cc,
            g,
            e,
            order,
            fld,
            roots,
            ..
        } = self;
        let (fld, roots) = (&fld, &roots);
        // a multiset of exponents for every distinct value (any one)
        let mut rep: HashMap<Cyclotomic, Multiset, FastHash> =
            value_memo.into_iter().map(|(m, v)| (v, m)).collect();
        for (k, v) in roots.iter().enumerate() {
            rep.entry(v.clone())
                .or_insert_with(|| Rc::new(vec![(k as u64, 1)]));
        }
        let galois_of = |v: &Cyclotomic, t: u64| -> Cyclotomic {
            match rep.get(v) {
                Some(m) => {
                    fld.sum_of_roots(roots, m.iter().map(|&(x, mult)| (x * t % e, mult as i64)))
                }
                None => fld.galois(v, t),
            }
        };
        let root_sums = multisets
            .iter()
            .zip(&chars)
            .all(|(ms, c)| {
                ms.iter()
                    .all(|m| m.iter().map(|&(_, k)| k).sum::<u64>() == c.degree)
            })
            .then_some(());
        let table = CharacterTable {
            classes: cc,
            characters: chars,
            field: fld.clone(),
            group_order: order,
        };
        table.verify_bounded(root_sums, Some(g), Some(&galois_of))?;
        Ok(table)
    }
}

/// The common eigenspaces of the central class matrices, explicitly: the center Z acts on the
/// classes (`C ↦ zC`), and a central character satisfies `ω(zC) = λ(z) ω(C)` with `λ = ω|_Z`
/// a linear character of Z (mod p: `ζ_e ↦ z`). For each λ ∈ Irr(Z), the space
/// `V_λ = {w : w[zC] = λ(z) w[C]}` has one basis vector per Z-orbit of classes whose stabilizer
/// lies in ker λ. `F_p^r = ⊕ V_λ` (the dimensions add up to r, checked), each `V_λ` is invariant
/// under every class matrix (they commute with the central ones), and each central character
/// lies in one of them. Trivial center: the whole space. `Err(Internal)` if a count fails.
fn central_spaces(
    g: &PermGroup,
    cc: &ConjugacyClasses,
    f: &Fp,
    z: u64,
    e: u64,
) -> Result<Vec<Vec<Vec<u64>>>, GroupError> {
    let r = cc.len();
    let whole = || {
        vec![(0..r)
            .map(|i| {
                let mut v = vec![0u64; r];
                v[i] = 1;
                v
            })
            .collect::<Vec<_>>()]
    };
    let mut zbits = g.empty_set();
    for k in 0..r {
        if cc.size(k) == 1 {
            zbits.insert(cc.reps[k]);
        }
    }
    let nz = zbits.count();
    if nz == 1 {
        return Ok(whole());
    }
    let (zg, map) = g.subgroup_with_map(&zbits)?;
    if zg.order() != nz || !zg.is_abelian() {
        return Err(GroupError::Internal(
            "the center is not an abelian group".into(),
        ));
    }
    let zcc = ConjugacyClasses::new(&zg);
    let ez = zg.exponent();
    if e % ez != 0 {
        return Err(GroupError::Internal(
            "exponent of the center does not divide e".into(),
        ));
    }
    let lam = super::abelian::linear_character_exponents(&zg, &zcc, ez)?;
    let zz = f.pow(z, e / ez); // image of ζ_ez
    let zpow: Vec<u64> = (0..ez).map(|k| f.pow(zz, k)).collect();
    let orbits = center_orbits(g, cc, &map);
    let mut out = Vec::new();
    let mut total = 0usize;
    for row in &lam {
        // λ(map[t]) = ζ_ez^{row[class of t]}
        let lz: Vec<u64> = (0..nz).map(|t| row[zcc.class_of[t]]).collect();
        let mut basis = Vec::new();
        for img in &orbits {
            let k0 = img[0];
            let trivial_on_stabilizer = (0..nz).all(|t| img[t] != k0 || lz[t] == 0);
            if !trivial_on_stabilizer {
                continue;
            }
            let mut v = vec![0u64; r];
            for t in 0..nz {
                v[img[t]] = zpow[lz[t] as usize];
            }
            basis.push(v);
        }
        total += basis.len();
        if !basis.is_empty() {
            out.push(basis);
        }
    }
    if total != r {
        return Err(GroupError::Internal(format!(
            "central eigenspaces have total dimension {total}, not {r}"
        )));
    }
    Ok(out)
}

/// The orbits of the center Z on the classes (`C ↦ zC`): for each orbit the images `z·k0` of
/// its first class k0, one per element z of Z in the order of `map` (Z's elements in Γ).
fn center_orbits(g: &PermGroup, cc: &ConjugacyClasses, map: &[usize]) -> Vec<Vec<usize>> {
    let r = cc.len();
    let mut seen = vec![false; r];
    let mut orbits: Vec<Vec<usize>> = Vec::new();
    for k0 in 0..r {
        if seen[k0] {
            continue;
        }
        let img: Vec<usize> = map
            .iter()
            .map(|&c| cc.class_of[g.mul(c, cc.reps[k0])])
            .collect();
        for &k in &img {
            seen[k] = true;
        }
        orbits.push(img);
    }
    orbits
}

/// The non-zero entries (index, value) of a vector.
fn nonzeros(v: &[u64]) -> Vec<(usize, u64)> {
    v.iter()
        .enumerate()
        .filter(|(_, &x)| x != 0)
        .map(|(k, &x)| (k, x))
        .collect()
}

/// Splits the common eigenspace with basis `basis` (vectors in reduced echelon form) by the
/// eigenspaces of `m` restricted to it.
fn split(f: &Fp, m: &[Vec<u64>], basis: Vec<Vec<u64>>) -> Result<Vec<Vec<Vec<u64>>>, GroupError> {
    let d = basis.len();
    let (basis, piv) = f.echelon(basis);
    // the basis vectors' non-zero entries (reduced echelon bases are often sparse)
    let sparse: Vec<Vec<(usize, u64)>> = basis.iter().map(|b| nonzeros(b)).collect();
    let a = restricted_matrix(f, m, &sparse, &piv);
    // M acts as a scalar on the space (the common case once the spaces are small): no split
    let lam0 = a[0][0];
    if (0..d).all(|t| (0..d).all(|s| a[t][s] == if s == t { lam0 } else { 0 })) {
        return Ok(vec![basis]);
    }
    let cp = f.charpoly(&a);
    // Krylov vectors u_t = A^t v of a fixed pseudo-random v: for a simple eigenvalue λ,
    // q_λ(A) v with q_λ = charpoly / (x − λ) lies in its (1-dimensional) eigenspace; it is
    // checked to be a non-zero eigenvector, else the eigenspace is found by elimination.
    let mut krylov: Option<Vec<Vec<u64>>> = None;
    let mut proj: Option<Vec<(Vec<u64>, Vec<u64>)>> = None;
    let mut out = Vec::new();
    let mut total = 0;
    for lam in f.roots(&cp) {
        let (q, rem) = f.divide_linear(&cp, lam);
        debug_assert_eq!(rem, 0);
        let simple = d > 1 && f.divide_linear(&q, lam).1 != 0;
        let mut ns: Vec<Vec<u64>> = Vec::new();
        if simple {
            let u = krylov.get_or_insert_with(|| krylov_vectors(f, &a));
            let ya = proj.get_or_insert_with(|| test_projections(f, &a));
            ns.extend(simple_eigenvector(f, &q, u, ya, lam));
        }
        if ns.is_empty() {
            let shifted: Vec<Vec<u64>> = (0..d)
                .map(|t| {
                    (0..d)
                        .map(|s| if s == t { f.sub(a[t][s], lam) } else { a[t][s] })
                        .collect()
                })
                .collect();
            ns = f.nullspace(&shifted);
        }
        total += ns.len();
        out.push(in_coordinates(f, &ns, &sparse, m.len()));
    }
    if total != d {
        return Err(GroupError::Internal(format!(
            "class matrix is not diagonalizable mod {} (eigenspaces {total} of {d})",
            f.p
        )));
    }
    Ok(out)
}

/// The matrix of `m` restricted to the space with (echelon) basis `sparse` and pivots `piv`:
/// A[t][s] = coordinate t of M b_s = (M b_s)[piv[t]] = Σ_k M[piv t][k] b_s[k]; only the pivot
/// rows of M are needed (entries < p² < 2⁵⁰, at most 5040 terms: one reduction).
fn restricted_matrix(
    f: &Fp,
    m: &[Vec<u64>],
    sparse: &[Vec<(usize, u64)>],
    piv: &[usize],
) -> Vec<Vec<u64>> {
    piv.iter()
        .map(|&i| {
            let row = &m[i];
            sparse
                .iter()
                .map(|b| f.reduce(b.iter().fold(0u64, |acc, &(k, x)| acc + row[k] * x)))
                .collect()
        })
        .collect()
}

/// The Krylov vectors u_t = A^t v, t < d, of a fixed pseudo-random v (A often sparse: a class
/// matrix on a coordinate space, so its non-zeros are used).
fn krylov_vectors(f: &Fp, a: &[Vec<u64>]) -> Vec<Vec<u64>> {
    let d = a.len();
    let mut x = 0x9E37_79B9u64;
    let mut cur: Vec<u64> = (0..d)
        .map(|_| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 33) % f.p
        })
        .collect();
    let a_sparse: Vec<Vec<(usize, u64)>> = a.iter().map(|row| nonzeros(row)).collect();
    let mut us = Vec::with_capacity(d);
    for _ in 0..d {
        let next: Vec<u64> = a_sparse
            .iter()
            .map(|row| f.reduce(row.iter().fold(0u64, |acc, &(s, x)| acc + x * cur[s])))
            .collect();
        us.push(cur);
        cur = next;
    }
    us
}

/// Two fixed projections (y, yᵀA) for testing A w = λ w as yᵀ(A − λ)w = 0.
fn test_projections(f: &Fp, a: &[Vec<u64>]) -> Vec<(Vec<u64>, Vec<u64>)> {
    let d = a.len();
    (0..2u64)
        .map(|j| {
            let y: Vec<u64> = (0..d as u64)
                .map(|t| f.reduce((t + 1) * (2 * j + 3) * 0x9E37_79B9 + j))
                .collect();
            let yta: Vec<u64> = (0..d)
                .map(|s| f.reduce((0..d).fold(0u64, |acc, t| acc + y[t] * a[t][s])))
                .collect();
            (y, yta)
        })
        .collect()
}

/// w = q(A) v = Σ_t q_t u_t for the simple eigenvalue λ (q = charpoly / (x − λ)), if it is a
/// non-zero eigenvector on the test projections `ya` (a safety net only: class matrices are
/// diagonalizable mod p ∤ |Γ|, so q(A)v is an eigenvector or zero, and a wrong vector could
/// only give a table that the final verification rejects).
fn simple_eigenvector(
    f: &Fp,
    q: &[u64],
    u: &[Vec<u64>],
    ya: &[(Vec<u64>, Vec<u64>)],
    lam: u64,
) -> Option<Vec<u64>> {
    let d = u.len();
    // terms < p² < 2⁵⁰, at most d < 2¹⁴: one reduction
    let mut w = vec![0u64; d];
    for (t, &qt) in q.iter().enumerate() {
        if qt != 0 {
            for s in 0..d {
                w[s] += qt * u[t][s];
            }
        }
    }
    w.iter_mut().for_each(|x| *x = f.reduce(*x));
    let is_eigen = w.iter().any(|&x| x != 0)
        && ya.iter().all(|(y, yta)| {
            let lhs = f.reduce((0..d).fold(0u64, |acc, s| acc + yta[s] * w[s]));
            let yw = f.reduce((0..d).fold(0u64, |acc, s| acc + y[s] * w[s]));
            lhs == f.mul(lam, yw)
        });
    is_eigen.then_some(w)
}

/// The vectors of F_p^r with coordinates `ns` in the basis `sparse` (entries < p² < 2⁵⁰, at
/// most d ≤ 5040 < 2¹⁴ of them: reduced once).
fn in_coordinates(
    f: &Fp,
    ns: &[Vec<u64>],
    sparse: &[Vec<(usize, u64)>],
    r: usize,
) -> Vec<Vec<u64>> {
    ns.iter()
        .map(|c| {
            let mut v = vec![0u64; r];
            for (s, &cs) in c.iter().enumerate() {
                if cs != 0 {
                    for &(i, x) in &sparse[s] {
                        v[i] += cs * x;
                    }
                }
            }
            v.iter_mut().for_each(|x| *x = f.reduce(*x));
            v
        })
        .collect()
}
