//! The symmetric classification of the branches born at a critical point: the orbit types with a
//! non-zero coefficient in ω_G (each guarantees a branch of periodic solutions with at least that
//! symmetry), the maximal ones, the fixed-space dimensions, and for maximal types the oscillation
//! pattern they force on the agents.
//!
//! The state space is R^n with Γ0 permuting agents ((γ·x)_{γ(i)} = x_i) and the antipodal Z2
//! acting as −Id; Γ = Γ0 × Z2 is built on n + 2 points (agents 1..n, the antipodal pair n+1, n+2).
//! A mode-k solution is x(t) = Re(w e^{ikt}), w ∈ C^n; the twisted group K^{θ,k} fixes it iff
//! θ(γ)ρ(γ)w = w for all γ ∈ K. A fixed vector is computed exactly in `Z[ζ_E]` as
//! w = P_θ P_χ v (P_χ = Σ_g conj χ(g) ρ(g), P_θ = Σ_{γ∈K} θ(γ) ρ(γ), v a fixed integer vector), and
//! each agent's motion x_a(t) = |w_a| cos(kt + arg w_a) is read off exactly: at rest (w_a = 0), or
//! a phase shift j/E of the period relative to the first moving agent (w_a·conj(w_r)·ζ^{−j} > 0,
//! certified), with exact equality of amplitudes. Phases that are not such fractions are given
//! as floating-point numbers and marked so.

use super::invariant::{local_invariant, reduced_invariant, CriticalPointCrossings, Invariant};
use super::report::{memo, GroupDegrees};
use super::DegreeError;
use hopfcert_groups::arith::gcd;
use hopfcert_groups::{CharacterTable, CycField, Cyclotomic, Perm, PermGroup};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::Mutex;

/// Γ = Γ0 × Z2 of a network with its degree data and the Γ0 ↔ Γ character correspondence.
pub struct SymmetricSystem {
    pub agents: usize,
    /// Degrees of Γ = Γ0 × Z2 on n + 2 points.
    pub degrees: GroupDegrees,
    /// Γ0 on the n agents and its character table (component `V<k>` is Γ0's irreducible k).
    pub gamma0: PermGroup,
    pub gamma0_characters: CharacterTable,
    /// For each irreducible k of Γ0, the irreducible χ_k ⊗ sign of Γ (index in Γ's table).
    pub antipodal_irrep: Vec<usize>,
    /// The pattern of each (irreducible of Γ, twisted class, fold) once computed (a
    /// deterministic function of the key; see [`SymmetricSystem::pattern`]).
    patterns: PatternMemo,
}

impl SymmetricSystem {
    /// Builds Γ0 = ⟨generators⟩ (0-based images of the n agents) and Γ = Γ0 × Z2.
    pub fn new(agents: usize, generators: &[Vec<usize>]) -> Result<Self, DegreeError> {
        let n = agents;
        if n == 0 {
            return Err(DegreeError::Input(
                "a network needs at least one agent".into(),
            ));
        }
        let perm =
            |v: Vec<usize>| Perm::from_images(v).map_err(|e| DegreeError::Input(e.to_string()));
        let mut g0gens = Vec::new();
        let mut ggens = Vec::new();
        for (k, g) in generators.iter().enumerate() {
            if g.len() != n {
                return Err(DegreeError::Input(format!(
                    "symmetry generator {} has {} images, expected {n}",
                    k + 1,
                    g.len()
                )));
            }
            g0gens.push(perm(g.clone())?);
            let mut e = g.clone();
            e.extend([n, n + 1]);
            ggens.push(perm(e)?);
        }
        let mut c: Vec<usize> = (0..n).collect();
        c.extend([n + 1, n]);
        ggens.push(perm(c)?);
        let gamma0 = PermGroup::new(n, g0gens).map_err(|e| DegreeError::Input(e.to_string()))?;
        let gamma = PermGroup::new(n + 2, ggens).map_err(|e| DegreeError::Input(e.to_string()))?;
        let spec = format!(
            "gens:{}",
            gamma
                .generators()
                .iter()
                .map(|p| p.to_string())
                .collect::<Vec<_>>()
                .join(";")
        );
        let degrees = GroupDegrees::from_group(&spec, gamma)?;
        let gamma0_characters =
            CharacterTable::new(&gamma0).map_err(|e| DegreeError::Input(e.to_string()))?;
        let mut sys = SymmetricSystem {
            agents: n,
            degrees,
            gamma0,
            gamma0_characters,
            antipodal_irrep: Vec::new(),
            patterns: Mutex::default(),
        };
        sys.antipodal_irrep = (0..sys.gamma0_characters.characters.len())
            .map(|k| sys.match_irrep(k))
            .collect::<Result<_, _>>()?;
        Ok(sys)
    }

    /// Element g of Γ = Γ0 × Z2 as (its Γ0 part, the sign ±1 of its Z2 part).
    fn split(&self, g: usize) -> (usize, i64) {
        let p = self.degrees.group.element(g).images();
        let n = self.agents;
        let s = if p[n] == n { 1 } else { -1 };
        let g0 = Perm::from_images(p[..n].to_vec())
            .ok()
            .and_then(|q| self.gamma0.index_of(&q))
            .unwrap_or(0);
        (g0, s)
    }

    fn match_irrep(&self, k: usize) -> Result<usize, DegreeError> {
        let field = &self.degrees.engine.field;
        let ct0 = &self.gamma0_characters;
        let vals0: Vec<Cyclotomic> = ct0.characters[k]
            .values
            .iter()
            .map(|v| {
                field.embed(v).ok_or_else(|| {
                    DegreeError::Shape("Γ0's character field is not a subfield of Γ's".into())
                })
            })
            .collect::<Result<_, _>>()?;
        let order = self.degrees.group.order();
        for i in 0..self.degrees.characters.characters.len() {
            let chi = self.degrees.engine.character(&self.degrees.characters, i)?;
            let ok = (0..order).all(|g| {
                let (g0, s) = self.split(g);
                let want = &vals0[ct0.classes.class_of[g0]];
                chi[g] == field.scale(want, s)
            });
            if ok {
                return Ok(i);
            }
        }
        Err(DegreeError::Lattice(format!(
            "no irreducible χ{k} ⊗ sign of Γ0 × Z2"
        )))
    }
}

/// Patterns by (irreducible of Γ, twisted class, fold).
type PatternMemo = Mutex<HashMap<(usize, usize, u32), Option<Pattern>>>;

type ClusterKey = (bool, Option<(i64, u64)>, usize, i64);

/// How one agent moves in the pattern.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AgentMotion {
    /// 1-based agent number.
    pub agent: usize,
    pub at_rest: bool,
    /// Exact phase shift relative to the reference agent, as a fraction p/q of the period in
    /// (−1/2, 1/2] (x_a(t) has the shape of x_ref(t + (p/q)·T)); None if at rest or not a root of
    /// unity multiple.
    pub phase: Option<(i64, u64)>,
    /// The phase as a float fraction of the period (informative).
    pub phase_float: f64,
    /// |w_a| / |w_ref| (informative float).
    pub relative_amplitude: f64,
    /// Index of the exact amplitude class (agents with equal |w_a|, exactly).
    pub amplitude_class: usize,
}

/// A group of agents that move identically (same phase, same amplitude).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cluster {
    pub agents: Vec<usize>,
    pub at_rest: bool,
    pub phase: Option<(i64, u64)>,
    /// |w_a| / |w_ref| of the cluster's agents (informative float).
    pub relative_amplitude: f64,
    pub relation: String,
}

/// The oscillation pattern forced by a maximal orbit type on one component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pattern {
    pub component: String,
    pub fold: u32,
    /// dim_C of the fixed space of the orbit type in U_k ⊗ V_j.
    pub fixed_dim_c: u64,
    /// The reference agent (1-based): the first agent that moves.
    pub reference_agent: usize,
    pub agents: Vec<AgentMotion>,
    pub clusters: Vec<Cluster>,
    /// One line of text: clusters with their phase relations.
    pub text: String,
}

/// One orbit type of ω_G with a non-zero coefficient.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrbitType {
    pub fold: u32,
    pub twisted_class: usize,
    pub name: String,
    pub coeff: i64,
    pub maximal: bool,
    /// (component, dim_C of the fixed space in the component's mode-k isotypic part
    /// U_k ⊗ V_j ⊗ C^{m_j}) for the components with a non-zero crossing number at this mode.
    pub fixed_dims: Vec<(String, u64)>,
    pub pattern: Option<Pattern>,
}

/// The classification at one critical point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Classification {
    /// False when a zero-mode sign is unknown (then the orbit types come from the reduced
    /// invariant, which needs no zero-mode factor).
    pub invariant_known: bool,
    pub orbit_types: Vec<OrbitType>,
    /// The terms of the fixed-point-reduced invariant (κ as given): (fold, name, coeff).
    pub reduced_terms: Vec<(u32, String, i64)>,
    pub kappa: u32,
}

/// dim_C of the fixed space of twisted class `t` at fold `fold` in U_fold ⊗ V_irrep (exact,
/// from the cached dimensions of the irreducible); an error for a class that does not exist.
fn fixed_dim_at(g: &GroupDegrees, irrep: usize, t: usize, fold: u32) -> Result<u64, DegreeError> {
    g.twisted_fixed_dims(irrep, fold)?
        .get(t)
        .copied()
        .ok_or_else(|| DegreeError::Input(format!("twisted class {t} does not exist")))
}

fn frac(j: u64, e: u64) -> (i64, u64) {
    let g = gcd(j, e);
    let (mut p, q) = ((j / g) as i64, e / g);
    if 2 * p as u64 > q {
        p -= q as i64;
    }
    (p, q)
}

fn describe_phase(p: Option<(i64, u64)>, fl: f64) -> String {
    match p {
        Some((0, _)) => "in phase".into(),
        Some((1, 2)) => "anti-phase (1/2 period)".into(),
        Some((p, q)) => format!("phase shift {p}/{q} period"),
        None => format!("phase shift ≈ {fl:.4} period (not a rational fraction)"),
    }
}

/// The j < E with q·ζ^{−j} real and positive (certified), if any: first the j nearest
/// `turn`·E (q's argument in turns, a float guess), then every j. Such a j is unique (q·ζ^{−j'}
/// = r·ζ^{j−j'} with r > 0), so the guess changes the cost, never the answer.
fn exact_phase(field: &CycField, roots: &[Cyclotomic], q: &Cyclotomic, turn: f64) -> Option<u64> {
    let e = field.n;
    let positive =
        |j: u64| field.real_sign(&field.mul(q, &roots[((e - j) % e) as usize])) == Some(1);
    let guess = ((turn * e as f64).round() as i64).rem_euclid(e as i64) as u64;
    if positive(guess) {
        return Some(guess);
    }
    (0..e).find(|&j| positive(j))
}

/// The motion of every agent relative to the reference agent `r` (exact phases and amplitude
/// classes, informative floats), and the number of distinct amplitudes.
fn agent_motions(field: &CycField, w: &[Cyclotomic], r: usize) -> (Vec<AgentMotion>, usize) {
    let e = field.n;
    let roots = field.all_roots();
    let norm = |x: &Cyclotomic| field.mul(x, &field.conj(x));
    let nr_f = norm(&w[r]).to_f64().0.max(1e-300);
    let wr_conj = field.conj(&w[r]);
    let mut amp_reps: Vec<Cyclotomic> = Vec::new();
    let mut agents = Vec::new();
    for (a, wa) in w.iter().enumerate() {
        if wa.is_zero() {
            agents.push(AgentMotion {
                agent: a + 1,
                at_rest: true,
                phase: None,
                phase_float: 0.0,
                relative_amplitude: 0.0,
                amplitude_class: usize::MAX,
            });
            continue;
        }
        let q = field.mul(wa, &wr_conj);
        let (qr, qi) = q.to_f64();
        let turn = qi.atan2(qr) / (2.0 * std::f64::consts::PI);
        let phase = exact_phase(field, &roots, &q, turn).map(|j| frac(j, e));
        let mut pf = turn;
        if pf <= -0.5 {
            pf += 1.0;
        }
        let na = norm(wa);
        let class = match amp_reps.iter().position(|x| *x == na) {
            Some(i) => i,
            None => {
                amp_reps.push(na.clone());
                amp_reps.len() - 1
            }
        };
        agents.push(AgentMotion {
            agent: a + 1,
            at_rest: false,
            phase,
            phase_float: pf,
            relative_amplitude: (na.to_f64().0 / nr_f).sqrt(),
            amplitude_class: class,
        });
    }
    (agents, amp_reps.len())
}

/// Clusters: the agents with the same phase and amplitude class; the agents at rest together.
fn clusters_of(agents: &[AgentMotion]) -> Vec<Cluster> {
    let mut clusters: Vec<Cluster> = Vec::new();
    let mut keys: Vec<ClusterKey> = Vec::new();
    for m in agents {
        let key = (
            m.at_rest,
            m.phase,
            m.amplitude_class,
            if m.phase.is_none() && !m.at_rest {
                (m.phase_float * 1e6).round() as i64
            } else {
                0
            },
        );
        match keys.iter().position(|k| *k == key) {
            Some(i) => clusters[i].agents.push(m.agent),
            None => {
                keys.push(key);
                clusters.push(Cluster {
                    agents: vec![m.agent],
                    at_rest: m.at_rest,
                    phase: m.phase,
                    relative_amplitude: m.relative_amplitude,
                    relation: if m.at_rest {
                        "at rest".into()
                    } else {
                        describe_phase(m.phase, m.phase_float)
                    },
                });
            }
        }
    }
    clusters
}

/// One line of text: clusters with their phase relations, relative to agent `r` (0-based).
fn pattern_text(clusters: &[Cluster], r: usize, amp_classes: usize) -> String {
    let text = clusters
        .iter()
        .map(|c| {
            let names: Vec<String> = c.agents.iter().map(|a| a.to_string()).collect();
            if amp_classes > 1 && !c.at_rest {
                format!(
                    "{{{}}}: {}, amplitude ×{:.4}",
                    names.join(","),
                    c.relation,
                    c.relative_amplitude
                )
            } else {
                format!("{{{}}}: {}", names.join(","), c.relation)
            }
        })
        .collect::<Vec<_>>()
        .join("; ");
    format!(
        "{text} (relative to agent {}{})",
        r + 1,
        if amp_classes > 1 {
            ", amplitudes relative to it"
        } else {
            ""
        }
    )
}

impl SymmetricSystem {
    /// The pattern of twisted class `t` at fold `fold` on the component of Γ irreducible `irrep`:
    /// None if the fixed space is zero there. Computed once per (`irrep`, `t`, `fold`); only the
    /// label `component` differs between calls.
    pub fn pattern(
        &self,
        component: &str,
        irrep: usize,
        t: usize,
        fold: u32,
    ) -> Result<Option<Pattern>, DegreeError> {
        let p = memo(&self.patterns, (irrep, t, fold), || {
            self.compute_pattern(irrep, t, fold)
        })?;
        Ok(p.map(|p| Pattern {
            component: component.to_string(),
            ..p
        }))
    }

    fn compute_pattern(
        &self,
        irrep: usize,
        t: usize,
        fold: u32,
    ) -> Result<Option<Pattern>, DegreeError> {
        let dim = fixed_dim_at(&self.degrees, irrep, t, fold)?;
        if dim == 0 {
            return Ok(None);
        }
        let chi = self
            .degrees
            .engine
            .character(&self.degrees.characters, irrep)?;
        let w = self.fixed_vector(&chi, t)?.ok_or_else(|| {
            DegreeError::Lattice(format!(
                "fixed space of dimension {dim} but every projected vector vanishes"
            ))
        })?;
        Ok(Some(self.read_pattern("", fold, dim, &w)?))
    }

    /// A non-zero vector w = P_θ P_χ v of the fixed space of twisted class `t` in U ⊗ V_χ, from
    /// the first candidate v (a fixed integer vector, then the unit vectors) that does not
    /// project to zero; None if all do.
    fn fixed_vector(
        &self,
        chi: &[Cyclotomic],
        t: usize,
    ) -> Result<Option<Vec<Cyclotomic>>, DegreeError> {
        let n = self.agents;
        let mut candidates: Vec<Vec<i64>> =
            vec![(0..n).map(|i| 1 + (i * i + 3 * i) as i64 % 17).collect()];
        for i in 0..n {
            candidates.push((0..n).map(|a| (a == i) as i64).collect());
        }
        for v in candidates {
            let b = self.project(chi, t, &v)?;
            if b.iter().any(|x| !x.is_zero()) {
                return Ok(Some(b));
            }
        }
        Ok(None)
    }

    /// P_θ P_χ v with P_χ = Σ_g conj χ(g) ρ(g) and P_θ = Σ_{γ∈K} θ(γ) ρ(γ) (twisted class `t`),
    /// for an integer vector v: (ρ(g)u)_i = s(g)·u_{g⁻¹(i)}, so every coordinate is one exact
    /// sum of rotated, integer-scaled values (one reduction modulo Φ_E per coordinate).
    fn project(
        &self,
        chi: &[Cyclotomic],
        t: usize,
        v: &[i64],
    ) -> Result<Vec<Cyclotomic>, DegreeError> {
        let eng = &self.degrees.engine;
        let field = &eng.field;
        let n = self.agents;
        let c = &eng.module.lattice().classes[t];
        let k: Vec<usize> = eng.lattice.classes[c.subgroup_class]
            .elements
            .iter()
            .collect();
        let conj_chi: Vec<Cyclotomic> = chi.iter().map(|x| field.conj(x)).collect();
        // g⁻¹(i) and s(g) for every element g
        let inverse = |g: usize| {
            let p = eng.group.element(eng.group.inv(g)).images();
            let s = if p[n] == n { 1 } else { -1 };
            (p, s)
        };
        let all: Vec<(&[usize], i64)> = (0..eng.group.order()).map(inverse).collect();
        let a: Vec<Cyclotomic> = (0..n)
            .map(|i| {
                let terms = all
                    .iter()
                    .zip(&conj_chi)
                    .map(|(&(p, s), w)| (w, 0, s * v[p[i]]));
                field.sum_rotated(terms).ok_or(DegreeError::Overflow)
            })
            .collect::<Result<_, _>>()?;
        (0..n)
            .map(|i| {
                let terms = k.iter().map(|&x| {
                    let (p, s) = all[x];
                    (&a[p[i]], c.theta[x] as u64, s)
                });
                field.sum_rotated(terms).ok_or(DegreeError::Overflow)
            })
            .collect()
    }

    /// Reads each agent's motion off the fixed vector `w` and groups the agents into clusters.
    fn read_pattern(
        &self,
        component: &str,
        fold: u32,
        dim: u64,
        w: &[Cyclotomic],
    ) -> Result<Pattern, DegreeError> {
        let field = &self.degrees.engine.field;
        let r = w.iter().position(|x| !x.is_zero()).unwrap_or(0);
        let (agents, amp_classes) = agent_motions(field, w, r);
        let clusters = clusters_of(&agents);
        let text = pattern_text(&clusters, r, amp_classes);
        Ok(Pattern {
            component: component.to_string(),
            fold,
            fixed_dim_c: dim,
            reference_agent: r + 1,
            agents,
            clusters,
            text,
        })
    }

    /// The classification at a critical point from its crossing numbers (exact); `kappa` for
    /// the reduced invariant (1 in most applications).
    pub fn classify(
        &self,
        cp: &CriticalPointCrossings,
        kappa: u32,
    ) -> Result<Classification, DegreeError> {
        let omega: Option<Invariant> = local_invariant(&self.degrees, cp)?;
        let reduced = reduced_invariant(&self.degrees, cp, kappa)?;
        self.classify_with(cp, omega.as_ref(), &reduced, kappa)
    }

    /// [`SymmetricSystem::classify`] with ω_G (`omega`, None if a zero-mode sign is unknown)
    /// and the reduced invariant at κ = `kappa` of `cp` already computed by the caller (they
    /// must be [`local_invariant`] and [`reduced_invariant`] of `cp`).
    pub fn classify_with(
        &self,
        cp: &CriticalPointCrossings,
        omega: Option<&Invariant>,
        reduced: &Invariant,
        kappa: u32,
    ) -> Result<Classification, DegreeError> {
        let g = &self.degrees;
        let known = omega.is_some();
        let inv = omega.unwrap_or(reduced);
        let terms = inv.terms();
        let maxi = super::invariant::maximal_terms(g, inv);
        let mut out = Vec::new();
        for &(fold, t, coeff) in &terms {
            let maximal = maxi.contains(&(fold, t));
            let mut fixed_dims = Vec::new();
            let mut pattern = None;
            for c in &cp.components {
                let tk: i64 = c
                    .crossings
                    .iter()
                    .filter(|(k, _)| *k == fold)
                    .map(|(_, x)| *x)
                    .sum();
                if tk == 0 {
                    continue;
                }
                let mut d_all = 0;
                for psi in super::invariant::constituents(g, c.irrep) {
                    d_all += fixed_dim_at(g, psi, t, fold)?;
                }
                fixed_dims.push((c.component.clone(), d_all * c.multiplicity as u64));
                if maximal && pattern.is_none() && d_all > 0 {
                    for psi in super::invariant::constituents(g, c.irrep) {
                        if pattern.is_none() {
                            pattern = self.pattern(&c.component, psi, t, fold)?;
                        }
                    }
                }
            }
            out.push(OrbitType {
                fold,
                twisted_class: t,
                name: g.names.twisted(t, fold),
                coeff,
                maximal,
                fixed_dims,
                pattern,
            });
        }
        Ok(Classification {
            invariant_known: known,
            orbit_types: out,
            reduced_terms: reduced
                .terms()
                .into_iter()
                .map(|(f, t, c)| (f, g.names.twisted(t, f), c))
                .collect(),
            kappa,
        })
    }
}
