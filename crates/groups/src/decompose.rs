//! The isotypic decomposition of a `[network]` model: Γ0 permuting the agents of R^n.
//!
//! Γ0 acts by `(g·x)_{g(i)} = x_i` (the permutation matrices `ρ(g) e_i = e_{g(i)}`). The antipodal
//! Z2 of the model acts as −Id on all of R^n: it commutes with everything and every Γ0-isotypic
//! component is an isotypic component of Γ0 × Z2 (the irreducible χ ⊗ sign), so it is added
//! abstractly and changes no component. The real isotypic component of the real irreducible W
//! (built from the complex χ, [`RealIrrep`]) is the image of the exact projector
//! `P_W = (χ(1)/|Γ0|) Σ_g ψ_W(g) ρ(g)` with ψ_W = χ (real type), χ + χ̄ (complex type) or
//! χ (quaternionic type); it is named `V<k>`, k = the index of χ in the character order of
//! `group characters` (contract §2.2).
//!
//! Checks, exactly: C commutes with every generator (`C[g(i)][g(j)] = C[i][j]`), and (C4): on
//! each component C acts as a scalar, `C P_W = μ_W P_W`, with `μ_W = tr(C P_W) / dim V_W`.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::characters::{CharType, CharacterTable, RealIrrep};
use super::cyclotomic::Cyclotomic;
use super::{GroupError, Perm, PermGroup};
use hopfcert_interval::{MpInterval, RatInterval, RealScalar};
use inari::Interval;
use rug::{Integer, Rational};

/// One isotypic component of R^n.
#[derive(Clone, Debug, PartialEq)]
pub struct DecomposedComponent {
    /// `V<irrep>`.
    pub name: String,
    /// Index of the complex irreducible character of Γ0 (order of `group characters`).
    pub irrep: usize,
    /// Real dimension of the real irreducible representation.
    pub dim: usize,
    /// Isotypic multiplicity m_j (the component has dimension `dim · multiplicity`).
    pub multiplicity: usize,
    /// The coupling eigenvalue μ_j on the component: a point when rational, otherwise an
    /// interval with rational endpoints that contains it.
    pub mu: RatInterval,
    /// μ_j exactly, as a cyclotomic number in GAP notation (e.g. "1/4", "E(5)+E(5)^4").
    pub mu_exact: String,
    /// "real", "complex" or "quaternionic": the type of the complex irreducible.
    pub kind: String,
}

/// Decomposes R^n under Γ0 = ⟨generators⟩ (0-based images of agents), checks that `coupling`
/// (n × n, exact) commutes with every generator and acts as a scalar on every isotypic
/// component (C4). The components are exact; `mu` contains the exact eigenvalue. `Err` says
/// which generator, entry or component fails.
pub fn decompose_network(
    agents: usize,
    generators: &[Vec<usize>],
    coupling: &[Vec<Rational>],
) -> Result<Vec<DecomposedComponent>, GroupError> {
    let n = agents;
    let perms = checked_generators(n, generators, coupling)?;
    check_commutes(&perms, coupling)?;
    crate::watch::step(|| format!("the symmetry group of the {n}-agent network"))?;
    let g = PermGroup::new(n, perms)
        .map_err(|e| GroupError::Network(format!("symmetry group of the network: {e}")))?;
    crate::watch::step(|| format!("the character table of its group (order {})", g.order()))?;
    let t = CharacterTable::new(&g)
        .map_err(|e| GroupError::Network(format!("symmetry group of the network: {e}")))?;
    let coupling = IntegerCoupling::new(coupling, g.order())?;
    // the permutation character and its multiplicities
    let pi: Vec<i64> = (0..t.classes.len())
        .map(|j| g.element(t.classes.reps[j]).fixed_points() as i64)
        .collect();
    let mult = t.decompose_integer_class_function(&pi)?;
    crate::watch::step(|| format!("the orbits of its group on pairs of the {n} agents"))?;
    let orbits = PairOrbits::new(&g, &t);
    let mut out = Vec::new();
    let mut total_dim = 0usize;
    let irreps = t.real_irreps();
    let present = irreps.iter().filter(|w| mult[w.irrep] != 0).count();
    for w in irreps {
        if mult[w.irrep] == 0 {
            continue;
        }
        crate::watch::step(|| {
            format!(
                "isotypic component V{} ({} of {present}) of the {n}-agent network",
                w.irrep,
                out.len() + 1
            )
        })?;
        let m_c = mult[w.irrep];
        let c = component(&g, &t, &orbits, &coupling, w, m_c)?;
        total_dim += c.dim * c.multiplicity;
        out.push(c);
    }
    if total_dim != n {
        return Err(GroupError::Internal(format!(
            "components add up to dimension {total_dim}, not {n}"
        )));
    }
    Ok(out)
}

/// The generators as permutations, after checking the shapes: at least one agent, an n × n
/// coupling matrix, n images per generator, each a bijection.
fn checked_generators(
    n: usize,
    generators: &[Vec<usize>],
    coupling: &[Vec<Rational>],
) -> Result<Vec<Perm>, GroupError> {
    if n == 0 {
        return Err(GroupError::Network(
            "a network needs at least one agent".into(),
        ));
    }
    if coupling.len() != n {
        return Err(GroupError::Network(format!(
            "coupling has {} rows, expected {n} (one per agent)",
            coupling.len()
        )));
    }
    for (i, row) in coupling.iter().enumerate() {
        if row.len() != n {
            return Err(GroupError::Network(format!(
                "coupling row {} has {} entries, expected {n}",
                i + 1,
                row.len()
            )));
        }
    }
    let mut perms = Vec::new();
    for (k, g) in generators.iter().enumerate() {
        if g.len() != n {
            return Err(GroupError::Network(format!(
                "symmetry generator {} has {} images, expected {n} (one per agent)",
                k + 1,
                g.len()
            )));
        }
        let p = Perm::from_images(g.clone())
            .map_err(|e| GroupError::Network(format!("symmetry generator {}: {e}", k + 1)))?;
        perms.push(p);
    }
    Ok(perms)
}

/// C commutes with every generator: `C[g(i)][g(j)] = C[i][j]` (exact), else the first entry
/// that differs.
fn check_commutes(perms: &[Perm], coupling: &[Vec<Rational>]) -> Result<(), GroupError> {
    let n = coupling.len();
    for (k, p) in perms.iter().enumerate() {
        for i in 0..n {
            for j in 0..n {
                let a = &coupling[i][j];
                let b = &coupling[p.apply(i)][p.apply(j)];
                if a != b {
                    return Err(GroupError::Network(format!(
                        "the coupling matrix does not commute with symmetry generator {} {p}: \
                         C[{},{}] = {a} but C[{},{}] = {b}",
                        k + 1,
                        i + 1,
                        j + 1,
                        p.apply(i) + 1,
                        p.apply(j) + 1
                    )));
                }
            }
        }
    }
    Ok(())
}

/// The coupling with denominators cleared, C' = D C, D = lcm of the denominators; its entries
/// are bounded so that every exact sum of the (C4) check stays far inside `i64`.
struct IntegerCoupling {
    entries: Vec<Vec<i64>>,
    den: Integer,
}

impl IntegerCoupling {
    fn new(coupling: &[Vec<Rational>], group_order: usize) -> Result<Self, GroupError> {
        let n = coupling.len();
        let mut den = Integer::from(1);
        for row in coupling {
            for x in row {
                den = den.lcm(x.denom());
            }
        }
        let entries: Vec<Vec<i64>> = coupling
            .iter()
            .map(|row| {
                row.iter()
                    .map(|x| {
                        let v = x.numer() * Integer::from(&den / x.denom());
                        v.to_i64()
                    })
                    .collect::<Option<Vec<i64>>>()
            })
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| {
                GroupError::Network("coupling entries are too large for the exact check".into())
            })?;
        let cmax = entries
            .iter()
            .flatten()
            .map(|x| x.unsigned_abs())
            .max()
            .unwrap_or(0) as u128;
        let bound = cmax.max(1) * (n as u128) * (group_order as u128).pow(2) * (n as u128) * 4;
        if bound > (1u128 << 60) {
            return Err(GroupError::Network(
                "coupling entries (after clearing denominators) are too large for the exact (C4) check"
                    .into(),
            ));
        }
        Ok(IntegerCoupling { entries, den })
    }
}

/// The isotypic component of the real irreducible `w` (complex multiplicity `m_c` > 0 in the
/// permutation representation): its projector P' = Σ_g ψ_W(g) ρ(g) (ρ(g) e_b = e_{g(b)}, so
/// P'[a][b] = Σ_{g(b) = a} ψ_W(g)), the exact (C4) check C'P' tr(P') = tr(C'P') P', and
/// μ = tr(C'P') / (tr(P') D). Both sides of (C4) are Γ0-invariant matrices
/// (M[g a][g b] = M[a][b]: for P' because ψ_W is a class function, for C'P' because C' commutes
/// with every generator, checked before), so every entry is computed, and checked, once per
/// orbit of Γ0 on pairs of agents ([`PairOrbits`]).
fn component(
    g: &PermGroup,
    t: &CharacterTable,
    orbits: &PairOrbits,
    coupling: &IntegerCoupling,
    w: RealIrrep,
    m_c: i64,
) -> Result<DecomposedComponent, GroupError> {
    let RealIrrep {
        irrep, kind, dim, ..
    } = w;
    let fld = &t.field;
    let chi = &t.characters[irrep];
    let m = match kind {
        CharType::Quaternionic => {
            if m_c % 2 != 0 {
                return Err(GroupError::Internal(
                    "odd multiplicity of a quaternionic irreducible in a real representation"
                        .into(),
                ));
            }
            m_c / 2
        }
        _ => m_c,
    } as usize;
    // ψ_W: χ + χ̄ for complex type, else χ
    let psi: Vec<Cyclotomic> = match kind {
        CharType::Complex => chi
            .values
            .iter()
            .zip(&t.characters[chi.conjugate].values)
            .map(|(a, b)| fld.add(a, b))
            .collect(),
        _ => chi.values.clone(),
    };
    // P' and C'P' are constant on the orbits of Γ0 on pairs (ψ is a class function and C'
    // commutes with Γ0), so both are known from one entry per orbit, and (C4) holds everywhere
    // iff it holds at the representatives
    let overflow =
        || GroupError::Internal("integer overflow in the projector of a component".into());
    let p: Vec<Cyclotomic> = orbits
        .counts
        .iter()
        .map(|cs| fld.sum_rotated(cs.iter().map(|&(c, k)| (&psi[c], 0, k))))
        .collect::<Option<_>>()
        .ok_or_else(overflow)?;
    let n = orbits.n;
    let zero = fld.int(0);
    let diag =
        |v: &[Cyclotomic]| (0..n).fold(zero.clone(), |acc, i| fld.add(&acc, &v[orbits.of(i, i)]));
    let tr_p: i64 = diag(&p)
        .as_integer()
        .ok_or_else(|| GroupError::Internal("trace of a projector is not an integer".into()))?;
    let cp: Vec<Cyclotomic> = orbits
        .reps
        .iter()
        .map(|&(i, j)| {
            let row = coupling.entries[i].iter().enumerate().filter(|x| *x.1 != 0);
            fld.sum_rotated(row.map(|(k, &x)| (&p[orbits.of(k, j)], 0, x)))
        })
        .collect::<Option<_>>()
        .ok_or_else(overflow)?;
    let tr_cp = diag(&cp);
    let name = format!("V{irrep}");
    for (o, &(_, j)) in orbits.reps.iter().enumerate() {
        if !fld.is_scaled(&cp[o], tr_p, &fld.mul(&tr_cp, &p[o])) {
            return Err(GroupError::Network(format!(
                "assumption (C4) fails: the coupling matrix does not act as a scalar on the \
                 isotypic component {name} (irreducible {irrep} of degree {}, {kind_name}, \
                 multiplicity {m}); column {} of its projector is not an eigenvector",
                chi.degree,
                j + 1,
                kind_name = kind.name()
            )));
        }
    }
    let denom = Integer::from(tr_p) * &coupling.den;
    let (mu, mu_exact) = eigenvalue(&tr_cp, denom)?;
    let dimv = (dim as usize) * m;
    if Integer::from(dimv) * Integer::from(g.order()) != Integer::from(tr_p) * chi.degree {
        return Err(GroupError::Internal(format!(
            "dimension of {name} is inconsistent"
        )));
    }
    Ok(DecomposedComponent {
        name,
        irrep,
        dim: dim as usize,
        multiplicity: m,
        mu,
        mu_exact,
        kind: kind.name().to_string(),
    })
}

/// The orbits of Γ0 on ordered pairs of agents: `id[a·n + b]` the orbit of (a, b), `reps` one
/// pair per orbit, and per orbit the number of elements of each class with g(b) = a for its
/// representative (a, b): what the projector's entry there is made of.
struct PairOrbits {
    n: usize,
    id: Vec<usize>,
    reps: Vec<(usize, usize)>,
    /// Per orbit, `(class, count)` with count > 0.
    counts: Vec<Vec<(usize, i64)>>,
}

impl PairOrbits {
    /// The orbits of ⟨generators⟩ on pairs (union–find over the generators' moves), and the
    /// class counts of the representatives (one pass over the elements).
    fn new(g: &PermGroup, t: &CharacterTable) -> PairOrbits {
        let n = g.degree();
        let mut parent: Vec<usize> = (0..n * n).collect();
        fn root(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        for s in g.generators() {
            for a in 0..n {
                for b in 0..n {
                    let (x, y) = (
                        root(&mut parent, a * n + b),
                        root(&mut parent, s.apply(a) * n + s.apply(b)),
                    );
                    parent[x.max(y)] = x.min(y);
                }
            }
        }
        let mut id = vec![usize::MAX; n * n];
        let mut reps = Vec::new();
        for x in 0..n * n {
            let r = root(&mut parent, x);
            if id[r] == usize::MAX {
                id[r] = reps.len();
                reps.push((r / n, r % n));
            }
            id[x] = id[r];
        }
        let mut dense = vec![vec![0i64; t.classes.len()]; reps.len()];
        for x in 0..g.order() {
            let e = g.element(x);
            for b in 0..n {
                let a = e.apply(b);
                let o = id[a * n + b];
                if reps[o] == (a, b) {
                    dense[o][t.classes.class_of[x]] += 1;
                }
            }
        }
        let counts = dense
            .into_iter()
            .map(|row| row.into_iter().enumerate().filter(|c| c.1 != 0).collect())
            .collect();
        PairOrbits {
            n,
            id,
            reps,
            counts,
        }
    }

    fn of(&self, a: usize, b: usize) -> usize {
        self.id[a * self.n + b]
    }
}

/// μ = tr / denom: a rational point when `tr` is an integer, else a rational interval enclosing
/// it (outward-rounded interval arithmetic), with the exact value in GAP notation.
fn eigenvalue(tr: &Cyclotomic, denom: Integer) -> Result<(RatInterval, String), GroupError> {
    if let Some(q) = tr.as_integer() {
        let r = Rational::from((Integer::from(q), denom));
        let s = r.to_string();
        return Ok((RatInterval::point(r), s));
    }
    // a double enclosure decides that the value is real; MPFR at MU_BITS then encloses it
    // narrowly enough for `--digits` (up to ~70 digits of an irrational μ_j)
    enclose_real(tr)?;
    let q = enclose_real_mp(tr, MU_BITS)?
        / MpInterval::from_rational(&Rational::from(denom.clone()), MU_BITS);
    let rat = |x: &rug::Float| {
        x.to_rational().ok_or_else(|| {
            GroupError::Internal("coupling eigenvalue enclosure is not finite".into())
        })
    };
    let s = format!("({})/{}", tr.to_gap_string(), denom);
    Ok((RatInterval::new(rat(q.lo())?, rat(q.hi())?), s))
}

/// The working precision (bits) of an irrational coupling eigenvalue's enclosure: its width is
/// about 2^−MU_BITS relative, so it limits `--digits` of the critical points to about 70.
pub const MU_BITS: u32 = 256;

/// The real part of the cyclotomic number `z` enclosed with MPFR at `prec` bits (directed
/// rounding throughout): Σ c_k cos(2πk/n).
fn enclose_real_mp(z: &Cyclotomic, prec: u32) -> Result<MpInterval, GroupError> {
    let two_pi = MpInterval::pi(prec) * MpInterval::from_i64(2, prec);
    let n = MpInterval::from_i64(z.n as i64, prec);
    let mut re = MpInterval::zero(prec);
    for &(k, c) in z.terms() {
        let ang = two_pi.clone() * MpInterval::from_i64(k as i64, prec) / n.clone();
        re = re + MpInterval::from_i64(c, prec) * ang.cos();
    }
    if !re.is_bounded() {
        return Err(GroupError::Internal(
            "coupling eigenvalue enclosure is not finite".into(),
        ));
    }
    Ok(re)
}

/// The point interval [x, x]; `Err` unless x is a finite double.
fn point(x: f64) -> Result<Interval, GroupError> {
    Interval::try_from((x, x))
        .map_err(|_| GroupError::Internal(format!("{x} is not a finite number")))
}

/// The point interval of an integer, exact (`Err` beyond 2^53, where doubles lose integers).
fn exact_point(k: i64) -> Result<Interval, GroupError> {
    if k.unsigned_abs() > 1 << 53 {
        return Err(GroupError::Internal(format!(
            "{k} is too large for an exact enclosure"
        )));
    }
    point(k as f64)
}

/// An interval containing the real number `z` (a cyclotomic number; `Err` unless z is real).
fn enclose_real(z: &Cyclotomic) -> Result<Interval, GroupError> {
    let two_pi = Interval::PI * exact_point(2)?;
    let nv = exact_point(z.n as i64)?;
    let mut re = exact_point(0)?;
    let mut im = re;
    for &(k, c) in z.terms() {
        let ang = two_pi * exact_point(k as i64)? / nv;
        let cv = exact_point(c)?;
        re += cv * ang.cos();
        im += cv * ang.sin();
    }
    if !im.contains(0.0) {
        return Err(GroupError::Internal(
            "coupling eigenvalue is not real".into(),
        ));
    }
    Ok(re)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(s: &str) -> Rational {
        s.parse().unwrap()
    }

    fn octahedron() -> (Vec<Vec<usize>>, Vec<Vec<Rational>>) {
        let g1 = Perm::parse_cycles("(1,5,3,6)", 6)
            .unwrap()
            .images()
            .to_vec();
        let g2 = Perm::parse_cycles("(2,6,4,5)", 6)
            .unwrap()
            .images()
            .to_vec();
        let rows = [
            ["0", "1/4", "0", "1/4", "1/4", "1/4"],
            ["1/4", "0", "1/4", "0", "1/4", "1/4"],
            ["0", "1/4", "0", "1/4", "1/4", "1/4"],
            ["1/4", "0", "1/4", "0", "1/4", "1/4"],
            ["1/4", "1/4", "1/4", "1/4", "0", "0"],
            ["1/4", "1/4", "1/4", "1/4", "0", "0"],
        ];
        let c = rows
            .iter()
            .map(|r| r.iter().map(|s| q(s)).collect())
            .collect();
        (vec![g1, g2], c)
    }

    #[test]
    fn uav_octahedron() {
        let (g, c) = octahedron();
        let d = decompose_network(6, &g, &c).unwrap();
        let names: Vec<&str> = d.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["V0", "V2", "V3"]);
        let mus: Vec<Rational> = d.iter().map(|x| x.mu.lo.clone()).collect();
        assert_eq!(mus, [q("1"), q("-1/2"), q("0")]);
        assert!(d.iter().all(|x| x.mu.is_point() && x.multiplicity == 1));
        assert_eq!(d.iter().map(|x| x.dim).collect::<Vec<_>>(), [1, 2, 3]);
    }

    #[test]
    fn broken_symmetry_is_named() {
        let (g, mut c) = octahedron();
        c[0][1] = q("1/3");
        let e = decompose_network(6, &g, &c).unwrap_err().to_string();
        assert!(e.contains("symmetry generator"), "{e}");
    }

    #[test]
    fn c4_failure_is_named() {
        // Z2 swapping agents 1,2 on R^3: agent 3 and (x1+x2) are both trivial: multiplicity 2;
        // a coupling that commutes but mixes them unevenly breaks (C4).
        let g = vec![vec![1, 0, 2]];
        let c = vec![
            vec![q("0"), q("1"), q("1")],
            vec![q("1"), q("0"), q("1")],
            vec![q("1"), q("1"), q("0")],
        ];
        let e = decompose_network(3, &g, &c).unwrap_err().to_string();
        assert!(e.contains("(C4)") && e.contains("V0"), "{e}");
    }

    #[test]
    fn irrational_eigenvalue_is_enclosed() {
        // 5-cycle ring, nearest-neighbour coupling: μ = 2 cos(2πk/5)
        let g = vec![vec![1, 2, 3, 4, 0]];
        let mut c = vec![vec![q("0"); 5]; 5];
        for i in 0..5 {
            c[i][(i + 1) % 5] = q("1");
            c[(i + 1) % 5][i] = q("1");
        }
        let d = decompose_network(5, &g, &c).unwrap();
        assert_eq!(d.len(), 3);
        assert_eq!(d[0].mu, RatInterval::point(q("2")));
        let want = [
            2.0 * (2.0 * std::f64::consts::PI / 5.0).cos(),
            2.0 * (4.0 * std::f64::consts::PI / 5.0).cos(),
        ];
        let mut got: Vec<f64> = d[1..].iter().map(|x| x.mu.lo.to_f64()).collect();
        got.sort_by(|a, b| b.partial_cmp(a).unwrap());
        for (w, x) in want.iter().zip(&d[1..]) {
            let _ = x;
            assert!(got.iter().any(|gv| (gv - w).abs() < 1e-12));
        }
        for x in &d[1..] {
            assert!(!x.mu.is_point() && x.dim == 2);
            assert!(x.mu.hi.clone() - x.mu.lo.clone() < q("1/1000000000000"));
        }
    }
}
