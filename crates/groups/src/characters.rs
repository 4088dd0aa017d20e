//! The character table, exactly, by Dixon's method, verified by the orthogonality relations.
//!
//! Method: the class multiplication coefficients give commuting class matrices `M_i`; their
//! common eigenvectors modulo a prime `p ≡ 1 (mod exp Γ)`, `p > |Γ|`, are the central characters
//! `ω_χ`. The space is first split explicitly by the central characters: the linear characters
//! λ of the center Z give the eigenspaces `{w : w[zC] = λ(z) w[C]}` of all central class
//! matrices at once (so a group with a large center, e.g. `Z166 × A4`, splits into small
//! spaces without any linear algebra); then by the non-central class matrices, classes of large
//! element order first, restricted to each space (a scalar restriction is recognised without a
//! characteristic polynomial; a simple eigenvalue's eigenvector comes from Krylov vectors,
//! others by elimination). Arithmetic mod p uses Barrett reduction and one reduction per dot
//! product. `χ(1)` follows from the norm, `χ(g)` from `ω`; the exact value
//! `χ(g) = Σ_k m_k ζ_o^k` (o = order of g) is lifted from the eigenvalues of ρ(g) mod p: the
//! roots, among the o-th roots of unity, of the characteristic polynomial given by the power
//! sums `χ(g^t)` (Newton); the classes of the powers `g^l` inherit the eigenvalues `λ^l`. Each
//! value is thus a sum of `χ(1)` roots of unity, kept as a multiset of exponents: the
//! cyclotomic number is built once per distinct multiset, and the Frobenius–Schur indicator is
//! summed on exponents and reduced once per character. Abelian groups skip all this: their
//! linear characters are built and proven directly ([`super::abelian`]); groups with an
//! abelian subgroup of index 2 use Clifford theory ([`super::index2`]).
//!
//! Verification ([`CharacterTable::verify`]): `Σ χ(1)² = |Γ|`, Galois closure, and row
//! orthogonality modulo a second prime above a bound on every embedding of the defects, which
//! proves the relations exactly in `Q(ζ_e)` (column orthogonality follows for a square table);
//! pairs of rows over different central characters are proven orthogonal through the exact
//! identity `χ(1) χ(zg) = χ(z) χ(g)` instead of their inner product. Any failure is an error,
//! never a table.
//!
//! Order of the classes: [`ConjugacyClasses`]. Order of the characters (GAP's, as in the
//! reference files): the trivial character first, then by degree, then by the value lists in
//! class order under GAP's order of cyclotomics ([`Cyclotomic::gap_cmp`]). `--irrep K` indexes it.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::bits::Bits;
use super::classes::ConjugacyClasses;
use super::cyclotomic::{gap_cmp_forms, CycField, Cyclotomic};
use super::group::FastHash;
use super::modp::{is_prime, primitive_root, Fp};
use super::{GroupError, PermGroup};
use std::cmp::Ordering;
use std::rc::Rc;

/// The image of a value under ζ ↦ ζ^t.
pub(crate) type GaloisMap<'a> = dyn Fn(&Cyclotomic, u64) -> Cyclotomic + 'a;

/// A value as a multiset of exponents of ζ_e: `(k, multiplicity)`, increasing k.
pub(crate) type Multiset = Rc<Vec<(u64, u64)>>;

/// A GAP normal form: conductor and Zumbroich coefficients.
type NormalForm = (u64, Vec<i64>);

/// The largest table stored: classes² values (each a sparse cyclotomic number).
pub const MAX_STORED_COEFFICIENTS: usize = 25_000_000;

/// Type of an irreducible character by its Frobenius–Schur indicator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CharType {
    /// Indicator 1: afforded by a real representation.
    Real,
    /// Indicator 0: not real-valued.
    Complex,
    /// Indicator −1: real-valued, not afforded by a real representation.
    Quaternionic,
}

impl CharType {
    /// "real", "complex" or "quaternionic".
    pub fn name(self) -> &'static str {
        match self {
            CharType::Real => "real",
            CharType::Complex => "complex",
            CharType::Quaternionic => "quaternionic",
        }
    }
}

/// One irreducible complex character.
#[derive(Clone, Debug)]
pub struct Character {
    /// `χ(1)`.
    pub degree: u64,
    /// `χ(g_j)` on the classes, in class order, exact.
    pub values: Vec<Cyclotomic>,
    /// The Frobenius–Schur indicator (1, 0, −1).
    pub indicator: i64,
    /// Index of the complex conjugate character.
    pub conjugate: usize,
}

impl Character {
    /// Real, complex or quaternionic type.
    pub fn char_type(&self) -> CharType {
        match self.indicator {
            1 => CharType::Real,
            0 => CharType::Complex,
            _ => CharType::Quaternionic,
        }
    }
}

/// An irreducible real representation, built from the complex irreducibles.
#[derive(Clone, Debug)]
pub struct RealIrrep {
    /// The complex irreducible it comes from (the smaller index of χ, χ̄ for complex type).
    pub irrep: usize,
    /// Type of that complex irreducible.
    pub kind: CharType,
    /// Real dimension: χ(1) (real type) or 2χ(1) (complex, quaternionic).
    pub dim: u64,
    /// Its character: χ, χ + χ̄ or 2χ (real values, exact).
    pub character: Vec<Cyclotomic>,
}

/// The character table of a finite group.
#[derive(Clone, Debug)]
pub struct CharacterTable {
    /// The conjugacy classes (columns).
    pub classes: ConjugacyClasses,
    /// The irreducible characters (rows), in GAP's order.
    pub characters: Vec<Character>,
    /// The field `Q(ζ_e)`, e = exponent, in which all values lie.
    pub field: CycField,
    /// `|Γ|`.
    pub group_order: u64,
}

impl CharacterTable {
    /// The complete character table of `g`, exact and verified (see the module documentation).
    /// `Err(Internal)` if a check fails (never a wrong table).
    pub fn new(g: &PermGroup) -> Result<Self, GroupError> {
        Self::build(g, true)
    }

    /// The same table as [`Self::new`], always by the general (Dixon) method for non-abelian
    /// groups, skipping the index-2 Clifford construction; exact and verified. Used by tests.
    pub fn new_general(g: &PermGroup) -> Result<Self, GroupError> {
        Self::build(g, false)
    }

    fn build(g: &PermGroup, clifford: bool) -> Result<Self, GroupError> {
        let cc = ConjugacyClasses::new(g);
        let order = g.order() as u64;
        let e = g.exponent();
        let r = cc.len();
        if r.saturating_mul(r) > MAX_STORED_COEFFICIENTS {
            return Err(GroupError::TableTooLarge {
                classes: r,
                conductor: e,
                limit: MAX_STORED_COEFFICIENTS,
            });
        }
        if g.is_abelian() {
            return Self::new_abelian(g, cc, e);
        }
        if clifford {
            if let Some(a) = super::index2::abelian_index2_subgroup(g, &cc) {
                let chars = super::index2::characters(g, &cc, e, &a)?;
                return Self::from_index2(cc, e, order, chars);
            }
        }
        super::dixon::table(g, cc, e)
    }

    /// The table from the Clifford construction of [`super::index2`]: exact values, GAP's
    /// order as in [`Self::new`]; completes the proof by checking the rows pairwise distinct.
    fn from_index2(
        cc: ConjugacyClasses,
        e: u64,
        order: u64,
        raw: Vec<super::index2::RawCharacter>,
    ) -> Result<Self, GroupError> {
        let fld = CycField::new(e);
        let roots = fld.all_roots();
        let mut memo: std::collections::HashMap<Vec<u64>, Cyclotomic, FastHash> =
            std::collections::HashMap::default();
        // values from the exponent lists (sums of roots of unity), kept for the conjugates
        let mut exps: Vec<Vec<Rc<Vec<u64>>>> = Vec::with_capacity(raw.len());
        let mut chars: Vec<Character> = Vec::with_capacity(raw.len());
        for c in raw {
            let mut values = Vec::with_capacity(c.exponents.len());
            let mut ex = Vec::with_capacity(c.exponents.len());
            for mut ks in c.exponents {
                ks.sort_unstable();
                let v = memo
                    .entry(ks.clone())
                    .or_insert_with_key(|ks| fld.sum_of_roots(&roots, ks.iter().map(|&k| (k, 1))))
                    .clone();
                values.push(v);
                ex.push(Rc::new(ks));
            }
            exps.push(ex);
            chars.push(Character {
                degree: c.degree,
                values,
                indicator: c.indicator,
                conjugate: 0,
            });
        }
        let idx = gap_order(&chars);
        let mut chars: Vec<Character> = idx.iter().map(|&k| chars[k].clone()).collect();
        let exps: Vec<&Vec<Rc<Vec<u64>>>> = idx.iter().map(|&k| &exps[k]).collect();
        let conjugates = index2_conjugates(&chars, &exps, &fld, &roots)?;
        for (c, b) in chars.iter_mut().zip(conjugates) {
            c.conjugate = b;
        }
        Ok(CharacterTable {
            classes: cc,
            characters: chars,
            field: fld,
            group_order: order,
        })
    }

    /// The table of an abelian group from its linear characters ([`super::abelian`]), proven
    /// complete by exact exponent arithmetic; GAP's order of characters as in [`Self::new`].
    fn new_abelian(g: &PermGroup, cc: ConjugacyClasses, e: u64) -> Result<Self, GroupError> {
        let rows = super::abelian::linear_character_exponents(g, &cc, e)?;
        let r = rows.len();
        let fld = CycField::new(e);
        let roots = fld.all_roots();
        // rank of ζ_e^k in GAP's order of cyclotomics
        let forms: Vec<NormalForm> = (0..e as usize)
            .map(|k| {
                let mut d = vec![0i64; e as usize];
                d[k] = 1;
                super::cyclotomic::gap_normal_form(e, &d)
            })
            .collect();
        let mut by_rank: Vec<usize> = (0..e as usize).collect();
        by_rank.sort_by(|&a, &b| gap_cmp_forms(forms[a].0, &forms[a].1, forms[b].0, &forms[b].1));
        let mut rank = vec![0u64; e as usize];
        for (i, &k) in by_rank.iter().enumerate() {
            rank[k] = i as u64;
        }
        let ranked: Vec<Vec<u64>> = rows
            .iter()
            .map(|row| row.iter().map(|&x| rank[x as usize]).collect())
            .collect();
        let mut idx: Vec<usize> = (0..r).collect();
        idx.sort_by(|&a, &b| {
            let ta = rows[a].iter().all(|&x| x == 0);
            let tb = rows[b].iter().all(|&x| x == 0);
            tb.cmp(&ta).then_with(|| ranked[a].cmp(&ranked[b]))
        });
        let rows: Vec<Vec<u64>> = idx.into_iter().map(|k| rows[k].clone()).collect();
        let row_index: std::collections::HashMap<&[u64], usize, super::group::FastHash> = rows
            .iter()
            .enumerate()
            .map(|(k, row)| (row.as_slice(), k))
            .collect();
        let mut chars = Vec::with_capacity(r);
        for row in &rows {
            let conj_row: Vec<u64> = row.iter().map(|&x| (e - x) % e).collect();
            let conjugate = *row_index
                .get(conj_row.as_slice())
                .ok_or_else(|| GroupError::Internal("conjugate character missing".into()))?;
            chars.push(Character {
                degree: 1,
                values: row.iter().map(|&x| roots[x as usize].clone()).collect(),
                indicator: if conj_row == *row { 1 } else { 0 },
                conjugate,
            });
        }
        Ok(CharacterTable {
            classes: cc,
            characters: chars,
            field: fld,
            group_order: g.order() as u64,
        })
    }

    /// Checks: r characters, `Σ χ(1)² = |Γ|`, the set of rows closed under Galois conjugation
    /// (exactly), row orthogonality modulo a prime `p ≡ 1 (mod e)` larger than a bound on every
    /// complex embedding of the orthogonality defects — which, with Galois closure, proves them
    /// zero exactly: every defect S_ab (all ordered pairs) vanishes under one embedding ζ ↦ z;
    /// σ_t permutes rows, so it vanishes under every embedding, S lies in every prime above p,
    /// p^φ(e) divides its norm, which is smaller than p^φ(e): S = 0. Column orthogonality follows
    /// exactly: the square matrix X of values with X D X̄ᵀ = |Γ| I (D = class sizes) is
    /// invertible, so X̄ᵀ X = |Γ| D⁻¹. `Err` names the failure.
    pub fn verify(&self) -> Result<(), GroupError> {
        self.verify_bounded(None, None, None)
    }

    /// The checks of [`Self::verify`] for a table of `g`, with the shortcut of the center:
    /// rows with different central characters are proven orthogonal through the exact identity
    /// `χ(1) χ(c g) = χ(c) χ(g)` for the generators c of Z(Γ) (see `verify_bounded`). Same
    /// guarantee as [`Self::verify`]; `g` must be the group the table was computed for.
    pub fn verify_with_group(&self, g: &PermGroup) -> Result<(), GroupError> {
        if g.order() as u64 != self.group_order || self.classes.class_of.len() != g.order() {
            return Err(GroupError::Internal(
                "the table is not a table of this group".into(),
            ));
        }
        self.verify_bounded(None, Some(g), None)
    }

    /// [`Self::verify`], with `root_sums = Some(())` when the caller built every value `χ(g)` as
    /// a sum of `χ(1)` roots of unity (then every conjugate has `|σ(χ(g))| ≤ χ(1)`, a sharper
    /// bound than the coefficient norm, so the check prime stays small).
    ///
    /// With the group (`group = Some(Γ)`), rows with different central characters are proven
    /// orthogonal without their inner product: for every generator c of the center Z and every
    /// class g, the defect `χ(1) χ(c g) − χ(c) χ(g)` is checked to vanish (mod p, which proves it
    /// zero exactly as above: Galois permutes these defects, each conjugate is at most
    /// `2 lmax² < p`). Then λ = χ|_Z / χ(1) is a homomorphism Z → C^× and `χ(z g) = λ(z) χ(g)`
    /// for all z ∈ Z; summing `|C| χ_a χ̄_b` over a Z-orbit of classes (stabilizer S) gives a
    /// sum of the character `λ_a λ̄_b` over Z/S — where both values are non-zero it is trivial
    /// on S — which vanishes when `λ_a ≠ λ_b`. Rows whose λ's differ mod p differ exactly, so
    /// only pairs with equal images of λ are summed.
    ///
    /// `galois(v, t)`, if given, must return the image of the value `v` under ζ ↦ ζ^t exactly
    /// (e.g. from a representation of v as a sum of roots of unity); default [`CycField::galois`].
    pub(crate) fn verify_bounded(
        &self,
        root_sums: Option<()>,
        group: Option<&PermGroup>,
        galois: Option<&GaloisMap<'_>>,
    ) -> Result<(), GroupError> {
        self.check_degrees()?;
        self.check_galois_closure(galois)?;
        let n = self.group_order as u128;
        let lmax = self.value_bound(root_sums);
        // |σ(S_ab)| ≤ Σ_j |C_j| |σ χ_a(g_j)| |σ χ_b(g_j)| + |Γ| ≤ |Γ| lmax² + |Γ|
        let bound = n * lmax * lmax + n;
        if bound >= (1u128 << 31) {
            return self.verify_exact();
        }
        let images = ModpImages::new(self, bound as u64);
        let key = match group {
            Some(g) => images.central_keys(self, g)?,
            None => vec![Vec::new(); self.classes.len()],
        };
        images.check_orthogonality(self, &key)?;
        for (a, c) in self.characters.iter().enumerate() {
            if (c.conjugate == a) != (c.indicator != 0) {
                return Err(GroupError::Internal(format!(
                    "indicator of character {a} contradicts its values"
                )));
            }
        }
        Ok(())
    }

    /// r characters for r classes, and `Σ χ(1)² = |Γ|`.
    fn check_degrees(&self) -> Result<(), GroupError> {
        if self.characters.len() != self.classes.len() {
            return Err(GroupError::Internal(
                "number of characters ≠ number of classes".into(),
            ));
        }
        let s: u64 = self.characters.iter().map(|c| c.degree * c.degree).sum();
        if s != self.group_order {
            return Err(GroupError::Internal(format!("Σ χ(1)² = {s} ≠ |Γ|")));
        }
        Ok(())
    }

    /// The set of rows is closed under ζ ↦ ζ^t for generators t of (Z/e)^× (exactly; images
    /// through `galois` if given, else [`CycField::galois`]).
    fn check_galois_closure(&self, galois: Option<&GaloisMap<'_>>) -> Result<(), GroupError> {
        let fld = &self.field;
        let e = fld.n;
        let rows: std::collections::HashMap<&Vec<Cyclotomic>, usize, FastHash> = self
            .characters
            .iter()
            .enumerate()
            .map(|(k, c)| (&c.values, k))
            .collect();
        let mut units: Vec<u64> = vec![1];
        for t in 2..e.max(2) {
            if super::arith::gcd(t, e) != 1 || units.contains(&t) {
                continue;
            }
            let mut memo: std::collections::HashMap<&Cyclotomic, Cyclotomic, FastHash> =
                std::collections::HashMap::default();
            for c in &self.characters {
                let img: Vec<Cyclotomic> = c
                    .values
                    .iter()
                    .map(|v| {
                        memo.entry(v)
                            .or_insert_with(|| match galois {
                                Some(gal) => gal(v, t),
                                None => fld.galois(v, t),
                            })
                            .clone()
                    })
                    .collect();
                if !rows.contains_key(&img) {
                    return Err(GroupError::Internal(format!(
                        "the table is not closed under the Galois automorphism ζ ↦ ζ^{t}"
                    )));
                }
            }
            // extend the generated subgroup
            let mut grp = units.clone();
            let mut i = 0;
            while i < grp.len() {
                let x = grp[i] * t % e;
                if !grp.contains(&x) {
                    grp.push(x);
                }
                i += 1;
            }
            units = grp;
        }
        Ok(())
    }

    /// A bound on |σ(χ(g))| for every embedding σ: χ(1) for sums of χ(1) roots of unity
    /// (`root_sums`), else the L1 norm of the power-basis coefficients.
    fn value_bound(&self, root_sums: Option<()>) -> u128 {
        let chars = self.characters.iter();
        match root_sums {
            Some(()) => chars.map(|c| c.degree as u128).max().unwrap_or(1),
            None => chars
                .flat_map(|c| c.values.iter().map(|v| v.l1_norm()))
                .max()
                .unwrap_or(1),
        }
    }

    /// The same checks as [`verify`](Self::verify), by direct exact arithmetic in `Q(ζ_e)`
    /// (slower; an independent code path used by the tests).
    pub fn verify_exact(&self) -> Result<(), GroupError> {
        let r = self.classes.len();
        let fld = &self.field;
        let n = self.group_order as i64;
        if self.characters.len() != r {
            return Err(GroupError::Internal(
                "number of characters ≠ number of classes".into(),
            ));
        }
        let s: u64 = self.characters.iter().map(|c| c.degree * c.degree).sum();
        if s != self.group_order {
            return Err(GroupError::Internal(format!("Σ χ(1)² = {s} ≠ |Γ|")));
        }
        let conj: Vec<Vec<Cyclotomic>> = self
            .characters
            .iter()
            .map(|c| c.values.iter().map(|v| fld.conj(v)).collect())
            .collect();
        let sizes: Vec<i64> = (0..r).map(|k| self.classes.size(k) as i64).collect();
        for a in 0..r {
            for b in a..r {
                let mut acc = fld.int(0);
                for j in 0..r {
                    let t = fld.mul(&self.characters[a].values[j], &conj[b][j]);
                    acc = fld.add(&acc, &fld.scale(&t, sizes[j]));
                }
                let want = if a == b { n } else { 0 };
                if acc != fld.int(want) {
                    return Err(GroupError::Internal(format!(
                        "row orthogonality fails for characters {a}, {b}"
                    )));
                }
            }
        }
        for j in 0..r {
            for k in j..r {
                let mut acc = fld.int(0);
                for a in 0..r {
                    let t = fld.mul(&self.characters[a].values[j], &conj[a][k]);
                    acc = fld.add(&acc, &t);
                }
                let want = if j == k { n / sizes[j] } else { 0 };
                if acc != fld.int(want) {
                    return Err(GroupError::Internal(format!(
                        "column orthogonality fails for classes {j}, {k}"
                    )));
                }
            }
        }
        for (a, c) in self.characters.iter().enumerate() {
            let real = c.conjugate == a;
            if real != (c.indicator != 0) {
                return Err(GroupError::Internal(format!(
                    "indicator of character {a} contradicts its values"
                )));
            }
        }
        Ok(())
    }

    /// `Some((k, m))` with `v = exp(2πi k/m)`, `0 ≤ k < m`, gcd(k, m) = 1 (m = 1 for v = 1),
    /// if `v` is a root of unity in the table's field; `None` otherwise. Exact.
    pub fn as_root_of_unity(&self, v: &Cyclotomic) -> Option<(u64, u64)> {
        let e = self.field.n;
        let mut cur = self.field.int(1);
        for k in 0..e {
            if &cur == v {
                let d = super::perm::gcd(k, e);
                return Some((k / d, e / d));
            }
            cur = self.field.mul_zeta(&cur);
        }
        None
    }

    /// Indices of the linear (degree-1) characters, i.e. the homomorphisms Γ → S¹.
    pub fn linear_characters(&self) -> Vec<usize> {
        (0..self.len())
            .filter(|&a| self.characters[a].degree == 1)
            .collect()
    }

    /// The number of irreducible characters.
    pub fn len(&self) -> usize {
        self.characters.len()
    }
    /// Never true.
    pub fn is_empty(&self) -> bool {
        self.characters.is_empty()
    }

    /// `|H ∩ C_j|` for each class j, for a subgroup given by its elements.
    pub fn class_counts(&self, h: &Bits) -> Vec<i64> {
        let mut cnt = vec![0i64; self.classes.len()];
        for x in h.iter() {
            cnt[self.classes.class_of[x]] += 1;
        }
        cnt
    }

    /// `⟨ψ|_H, 1⟩_H = (1/|H|) Σ_{h∈H} ψ(h)` for a class function ψ (exact values); `Err` if the
    /// result is not a non-negative integer (then ψ is not a character of H).
    pub fn fixed_dim_of(&self, h: &Bits, psi: &[Cyclotomic]) -> Result<u64, GroupError> {
        let fld = &self.field;
        let cnt = self.class_counts(h);
        let mut acc = fld.int(0);
        for (j, &c) in cnt.iter().enumerate() {
            if c != 0 {
                acc = fld.add(&acc, &fld.scale(&psi[j], c));
            }
        }
        let hn = h.count() as i64;
        acc.as_integer()
            .filter(|&x| x >= 0 && x % hn == 0)
            .map(|x| (x / hn) as u64)
            .ok_or_else(|| GroupError::Internal("fixed-point dimension is not an integer".into()))
    }

    /// `dim_C V_χ^H = (1/|H|) Σ_{h∈H} χ(h)` for the complex irreducible `irrep`, exactly.
    pub fn fixed_dim(&self, h: &Bits, irrep: usize) -> Result<u64, GroupError> {
        self.fixed_dim_of(h, &self.characters[irrep].values)
    }

    /// The irreducible real representations: one per real-type χ, per pair {χ, χ̄} of complex
    /// type, per quaternionic χ; in the order of their (first) complex irreducible.
    pub fn real_irreps(&self) -> Vec<RealIrrep> {
        let fld = &self.field;
        let mut out = Vec::new();
        for (a, c) in self.characters.iter().enumerate() {
            match c.char_type() {
                CharType::Real => out.push(RealIrrep {
                    irrep: a,
                    kind: CharType::Real,
                    dim: c.degree,
                    character: c.values.clone(),
                }),
                CharType::Complex => {
                    if c.conjugate > a {
                        let other = &self.characters[c.conjugate];
                        out.push(RealIrrep {
                            irrep: a,
                            kind: CharType::Complex,
                            dim: 2 * c.degree,
                            character: c
                                .values
                                .iter()
                                .zip(&other.values)
                                .map(|(x, y)| fld.add(x, y))
                                .collect(),
                        });
                    }
                }
                CharType::Quaternionic => out.push(RealIrrep {
                    irrep: a,
                    kind: CharType::Quaternionic,
                    dim: 2 * c.degree,
                    character: c.values.iter().map(|x| fld.scale(x, 2)).collect(),
                }),
            }
        }
        out
    }

    /// `dim_R W^H` for the real irreducible `W` built from complex irreducible `irrep`
    /// (its real character restricted to H, paired with 1), exactly.
    pub fn fixed_dim_real(&self, h: &Bits, irrep: usize) -> Result<u64, GroupError> {
        let ri = self
            .real_irreps()
            .into_iter()
            .find(|w| w.irrep == irrep || self.characters[w.irrep].conjugate == irrep)
            .ok_or_else(|| GroupError::Internal("no real irreducible".into()))?;
        self.fixed_dim_of(h, &ri.character)
    }

    /// Inner product `⟨ψ, χ_a⟩ = (1/|Γ|) Σ_j |C_j| ψ_j conj(χ_a(g_j))` of a class function with
    /// integer values (e.g. a permutation character) with each irreducible; `Err` if not integral.
    pub fn decompose_integer_class_function(&self, psi: &[i64]) -> Result<Vec<i64>, GroupError> {
        let fld = &self.field;
        let n = self.group_order as i64;
        let mut out = Vec::new();
        for c in &self.characters {
            let mut acc = fld.int(0);
            for (j, v) in c.values.iter().enumerate() {
                let w = fld.scale(&fld.conj(v), psi[j] * self.classes.size(j) as i64);
                acc = fld.add(&acc, &w);
            }
            let m = acc
                .as_integer()
                .filter(|&x| x % n == 0)
                .map(|x| x / n)
                .ok_or_else(|| GroupError::Internal("multiplicity is not an integer".into()))?;
            out.push(m);
        }
        Ok(out)
    }
}

/// For every row (values as exponent lists of ζ_e, `exps`), the index of its complex conjugate
/// row (conj(Σ ζ^k) = Σ ζ^{−k}, exact lookup), after checking the rows pairwise distinct and the
/// indicators consistent (real rows are exactly those with non-zero indicator).
fn index2_conjugates(
    chars: &[Character],
    exps: &[&Vec<Rc<Vec<u64>>>],
    fld: &CycField,
    roots: &[Cyclotomic],
) -> Result<Vec<usize>, GroupError> {
    let e = fld.n;
    let row_index: std::collections::HashMap<&Vec<Cyclotomic>, usize, FastHash> = chars
        .iter()
        .enumerate()
        .map(|(k, c)| (&c.values, k))
        .collect();
    if row_index.len() != chars.len() {
        return Err(GroupError::Internal(
            "index-2 character table: two characters coincide".into(),
        ));
    }
    let mut cmemo: std::collections::HashMap<&Vec<u64>, Cyclotomic, FastHash> =
        std::collections::HashMap::default();
    let mut conjugates = Vec::with_capacity(chars.len());
    for a in 0..chars.len() {
        let conj: Vec<Cyclotomic> = exps[a]
            .iter()
            .map(|ks| {
                cmemo
                    .entry(ks)
                    .or_insert_with(|| {
                        fld.sum_of_roots(roots, ks.iter().map(|&k| ((e - k) % e, 1)))
                    })
                    .clone()
            })
            .collect();
        let b = *row_index
            .get(&conj)
            .ok_or_else(|| GroupError::Internal("conjugate character missing".into()))?;
        if (b == a) != (chars[a].indicator != 0) {
            return Err(GroupError::Internal(format!(
                "indicator of character {a} contradicts its values"
            )));
        }
        conjugates.push(b);
    }
    Ok(conjugates)
}

/// The values of a table under one embedding ζ_e ↦ z into F_p (p ≡ 1 mod e above a bound) and
/// under its complex conjugate, with the class sizes mod p.
struct ModpImages {
    f: Fp,
    /// `x[a][j]` = σ(χ_a(g_j)) mod p.
    x: Vec<Vec<u64>>,
    /// `xc[a][j]` = σ(conj χ_a(g_j)) mod p.
    xc: Vec<Vec<u64>>,
    sizes: Vec<u64>,
}

impl ModpImages {
    /// The images mod the least prime p ≡ 1 (mod e) above `bound`.
    fn new(t: &CharacterTable, bound: u64) -> Self {
        let (fld, r) = (&t.field, t.classes.len());
        let e = fld.n;
        let mut p = (bound / e + 1) * e + 1;
        while !is_prime(p) {
            p += e;
        }
        let f = Fp::new(p);
        let z = f.pow(primitive_root(p), (p - 1) / e);
        let zp: Vec<u64> = (0..fld.phi as u64).map(|k| f.pow(z, k)).collect();
        let zinv = f.pow(z, e - 1);
        let zpi: Vec<u64> = (0..fld.phi as u64).map(|k| f.pow(zinv, k)).collect();
        let embed = |v: &Cyclotomic, pw: &[u64]| -> u64 {
            v.terms().iter().fold(0u64, |acc, &(k, c)| {
                f.add(acc, f.mul(f.from_i64(c), pw[k as usize]))
            })
        };
        let rows = |pw: &[u64]| -> Vec<Vec<u64>> {
            t.characters
                .iter()
                .map(|c| c.values.iter().map(|v| embed(v, pw)).collect())
                .collect()
        };
        let (x, xc) = (rows(&zp), rows(&zpi));
        let sizes = (0..r).map(|k| t.classes.size(k) as u64 % p).collect();
        ModpImages { f, x, xc, sizes }
    }

    /// The images of the central characters λ_a on the generators of the center Z(Γ), after
    /// checking `χ(1) χ(c g) = χ(c) χ(g)` for every generator c and class g (mod p, see
    /// `verify_bounded`); empty keys for a trivial center.
    fn central_keys(&self, t: &CharacterTable, g: &PermGroup) -> Result<Vec<Vec<u64>>, GroupError> {
        let (f, x, cls, r) = (&self.f, &self.x, &t.classes, t.classes.len());
        let mut key: Vec<Vec<u64>> = vec![Vec::new(); r];
        let mut zbits = g.empty_set();
        for k in (0..r).filter(|&k| cls.size(k) == 1) {
            zbits.insert(cls.reps[k]);
        }
        if zbits.count() <= 1 {
            return Ok(key);
        }
        let (zg, map) = g.subgroup_with_map(&zbits)?;
        for &gi in zg.generator_indices() {
            let c = map[gi];
            let cz = cls.class_of[c];
            if cls.size(cz) != 1 {
                return Err(GroupError::Internal(
                    "a center generator is not central".into(),
                ));
            }
            let zk: Vec<usize> = (0..r)
                .map(|k| cls.class_of[g.mul(c, cls.reps[k])])
                .collect();
            for (a, ch) in t.characters.iter().enumerate() {
                let d = ch.degree % f.p;
                for k in 0..r {
                    if f.mul(d, x[a][zk[k]]) != f.mul(x[a][cz], x[a][k]) {
                        return Err(GroupError::Internal(format!(
                            "character {a} is not a multiple of a linear character on the center"
                        )));
                    }
                }
                key[a].push(f.mul(x[a][cz], f.inv(d)));
            }
        }
        Ok(key)
    }

    /// Row orthogonality Σ_j |C_j| χ_a(g_j) conj χ_b(g_j) = |Γ| δ_ab mod p for every pair with
    /// equal central keys (pairs with different keys are orthogonal, see `verify_bounded`).
    fn check_orthogonality(&self, t: &CharacterTable, key: &[Vec<u64>]) -> Result<(), GroupError> {
        let (f, x, xc, r) = (&self.f, &self.x, &self.xc, t.classes.len());
        let p = f.p;
        let n = t.group_order;
        // products < p² < 2⁵², at most 5040 < 2¹² of them: u64 sums cannot overflow
        let small = p < (1 << 26) && r < (1 << 12);
        for a in 0..r {
            let xa: Vec<u64> = (0..r).map(|j| f.mul(x[a][j], self.sizes[j])).collect();
            for b in 0..r {
                if key[a] != key[b] {
                    continue; // different central characters: orthogonal (see above)
                }
                let acc = if small {
                    f.reduce((0..r).map(|j| xa[j] * xc[b][j]).sum::<u64>())
                } else {
                    ((0..r).map(|j| (xa[j] * xc[b][j]) as u128).sum::<u128>() % p as u128) as u64
                };
                let want = if a == b { n % p } else { 0 };
                if acc != want {
                    return Err(GroupError::Internal(format!(
                        "row orthogonality fails for characters {a}, {b}"
                    )));
                }
            }
        }
        Ok(())
    }
}

/// The permutation sorting `chars` into GAP's order: trivial first, then by degree, then by the
/// value lists in class order under GAP's order of cyclotomics.
pub(crate) fn gap_order(chars: &[Character]) -> Vec<usize> {
    let r = chars.len();
    // sort: trivial first, degree, value lists in GAP's order
    let mut memo: std::collections::HashMap<Cyclotomic, Rc<NormalForm>> =
        std::collections::HashMap::new();
    let forms: Vec<Vec<Rc<NormalForm>>> = chars
        .iter()
        .map(|c| {
            c.values
                .iter()
                .map(|v| {
                    memo.entry(v.clone())
                        .or_insert_with(|| Rc::new(v.gap_normal_form()))
                        .clone()
                })
                .collect()
        })
        .collect();
    let trivial: Vec<bool> = chars
        .iter()
        .map(|c| c.values.iter().all(|v| v.as_integer() == Some(1)))
        .collect();
    let mut idx: Vec<usize> = (0..r).collect();
    idx.sort_by(|&a, &b| {
        trivial[b]
            .cmp(&trivial[a])
            .then(chars[a].degree.cmp(&chars[b].degree))
            .then_with(|| {
                for j in 0..r {
                    let (na, va) = &*forms[a][j];
                    let (nb, vb) = &*forms[b][j];
                    let o = gap_cmp_forms(*na, va, *nb, vb);
                    if o != Ordering::Equal {
                        return o;
                    }
                }
                Ordering::Equal
            })
    });
    idx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_group_spec;

    fn table(spec: &str) -> CharacterTable {
        CharacterTable::new(&parse_group_spec(spec).unwrap()).unwrap()
    }

    #[test]
    fn roots_of_unity() {
        let t = table("Z6");
        let lin = t.linear_characters();
        assert_eq!(lin.len(), 6);
        let g = parse_group_spec("Z6").unwrap();
        let x = g
            .index_of(&crate::Perm::parse_cycles("(1,2,3,4,5,6)", 6).unwrap())
            .unwrap();
        let mut got: Vec<(u64, u64)> = lin
            .iter()
            .map(|&a| {
                t.as_root_of_unity(&t.characters[a].values[t.classes.class_of[x]])
                    .unwrap()
            })
            .collect();
        got.sort();
        assert_eq!(got, vec![(0, 1), (1, 2), (1, 3), (1, 6), (2, 3), (5, 6)]);
        assert_eq!(t.as_root_of_unity(&t.field.int(2)), None);
    }

    #[test]
    fn a5_and_d5() {
        let t = table("A5");
        let degs: Vec<u64> = t.characters.iter().map(|c| c.degree).collect();
        assert_eq!(degs, vec![1, 3, 3, 4, 5]);
        let s: Vec<Vec<String>> = t
            .characters
            .iter()
            .map(|c| c.values.iter().map(|v| v.to_gap_string()).collect())
            .collect();
        assert!(s.iter().flatten().any(|v| v == "-E(5)^2-E(5)^3"), "{s:?}");
        let t = table("D5");
        assert_eq!(t.len(), 4);
        assert!(t.characters.iter().all(|c| c.indicator == 1));
        let t = table("Q8");
        assert_eq!(t.characters[4].indicator, -1);
        let t = table("Z3");
        assert_eq!(t.characters[1].indicator, 0);
    }
}
