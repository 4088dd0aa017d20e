//! Building and re-checking the certificate's degree claim.
//!
//! The check does not re-run the recurrence: it recomputes the twisted marks of the recorded
//! element, φ_L(ω_k) = Σ_T c_T n(L,T)|W(T)/S¹|, and compares them with what they must be by the
//! product property of the degree, φ_L(δ·b) = φ_{pr L}(δ)·φ_L(b) with
//! φ_H(deg_{V_j}) = (−1)^{dim V_j^H} and φ_L(deg_{V_{k,j}}) = dim_C V_{k,j}^L — fixed-point
//! dimensions from characters, a different code path from the triangular solve.

use super::classify::SymmetricSystem;
use super::invariant::{
    local_invariant, reduced_invariant, zero_mode_sign, ComponentCrossings, CriticalPointCrossings,
    Invariant, ZeroModeSign,
};
use super::table::Subgroup;
use super::twisted::{twisted_fixed_dim, OFF};
use super::DegreeError;
use hopfcert_certificate::degree::{ComponentRecord, DecInterval, DegreeClaim, DegreeTermRecord};
use hopfcert_model::Model;
use rug::Rational;

fn records(sys: &SymmetricSystem, inv: &Invariant) -> Vec<DegreeTermRecord> {
    let g = &sys.degrees;
    let tl = g.engine.module.lattice();
    let terms = inv.terms();
    let maxi = super::invariant::maximal_terms(&sys.degrees, inv);
    terms
        .iter()
        .map(|&(fold, t, coeff)| {
            let j = g.twisted_term_json(t, fold, coeff);
            let strings = |v: &serde_json::Value| -> Vec<String> {
                v.as_array()
                    .map(|a| {
                        a.iter()
                            .filter_map(|s| s.as_str().map(String::from))
                            .collect()
                    })
                    .unwrap_or_default()
            };
            let maximal = maxi.contains(&(fold, t));
            DegreeTermRecord {
                fold,
                coeff,
                name: g.names.twisted(t, fold),
                order: j["order"].as_u64().unwrap_or(0) as usize,
                generators: strings(&j["generators"]),
                kernel_generators: strings(&j["kernel_generators"]),
                image_order: tl.classes[t].image_order,
                theta: tl.classes[t].theta_on(
                    tl.exponent,
                    &g.engine.classes.reps[tl.classes[t].subgroup_class].gens,
                ),
                weyl_order_over_s1: tl.classes[t].weyl_over_s1,
                maximal,
            }
        })
        .collect()
}

fn system_of(model: &Model) -> Result<SymmetricSystem, DegreeError> {
    let net = model
        .network
        .as_ref()
        .ok_or_else(|| DegreeError::Input(format!("model {}: no [network]", model.name)))?;
    SymmetricSystem::new(net.agents, &net.generators)
}

fn parse_interval(a: &DecInterval) -> Result<(Rational, Rational), DegreeError> {
    let p = |s: &str| {
        hopfcert_model::number::parse_exact(s)
            .map_err(|e| DegreeError::Input(format!("alpha {s}: {e}")))
    };
    Ok((p(&a[0])?, p(&a[1])?))
}

/// The crossing input of a network model at α₀ ∈ `alpha`: every component with its zero-mode
/// sign (decided exactly) and the given (component, k, t) crossing numbers.
pub fn crossings_of(
    model: &Model,
    sys: &SymmetricSystem,
    alpha: &DecInterval,
    given: &[(String, u32, i64)],
) -> Result<CriticalPointCrossings, DegreeError> {
    let (lo, hi) = parse_interval(alpha)?;
    let mut comps = Vec::new();
    for c in &model.components {
        let irrep = c
            .name
            .strip_prefix('V')
            .and_then(|s| s.parse::<usize>().ok())
            .and_then(|k| sys.antipodal_irrep.get(k).copied())
            .ok_or_else(|| DegreeError::Input(format!("component {} is not named V<k>", c.name)))?;
        comps.push(ComponentCrossings {
            component: c.name.clone(),
            irrep,
            multiplicity: c.multiplicity as u32,
            zero_mode: zero_mode_sign(&model.charfn(c), &lo, &hi),
            crossings: given
                .iter()
                .filter(|(n, _, _)| *n == c.name)
                .map(|(_, k, t)| (*k, *t))
                .collect(),
        });
    }
    for (n, _, _) in given {
        if !model.components.iter().any(|c| c.name == *n) {
            return Err(DegreeError::Input(format!("no component {n}")));
        }
    }
    Ok(CriticalPointCrossings { components: comps })
}

/// The degree claim at the critical point (`component`, `n`) of a network model, α₀ ∈ `alpha`,
/// with the given crossing numbers (exact).
pub fn degree_claim(
    model: &Model,
    component: &str,
    n: usize,
    alpha: &DecInterval,
    given: &[(String, u32, i64)],
    kappa: u32,
) -> Result<DegreeClaim, DegreeError> {
    let sys = system_of(model)?;
    let cp = crossings_of(model, &sys, alpha, given)?;
    let omega = local_invariant(&sys.degrees, &cp)?;
    let reduced = reduced_invariant(&sys.degrees, &cp, kappa)?;
    Ok(DegreeClaim {
        component: component.to_string(),
        n,
        alpha: alpha.clone(),
        group_generators: sys
            .degrees
            .group
            .generators()
            .iter()
            .map(|p| p.to_string())
            .collect(),
        components: cp
            .components
            .iter()
            .map(|c| ComponentRecord {
                component: c.component.clone(),
                irrep: c.irrep,
                multiplicity: c.multiplicity,
                zero_mode: c.zero_mode,
                crossings: c.crossings.clone(),
            })
            .collect(),
        kappa,
        invariant_known: omega.is_some(),
        invariant: omega.as_ref().map(|w| records(&sys, w)).unwrap_or_default(),
        reduced: records(&sys, &reduced),
        resonance: None,
    })
}

/// Re-checks a degree claim against the model: the group, the zero-mode signs (re-derived from the
/// characteristic functions), and every recorded coefficient through twisted marks (see the
/// module documentation). `Err(reason)` on the first mismatch.
pub fn check_claim(model: &Model, claim: &DegreeClaim) -> Result<(), String> {
    let sys = system_of(model).map_err(|e| e.to_string())?;
    let gens: Vec<String> = sys
        .degrees
        .group
        .generators()
        .iter()
        .map(|p| p.to_string())
        .collect();
    if gens != claim.group_generators {
        return Err(format!(
            "group generators {:?} differ from the model's {:?}",
            claim.group_generators, gens
        ));
    }
    let given: Vec<(String, u32, i64)> = claim
        .components
        .iter()
        .flat_map(|c| {
            c.crossings
                .iter()
                .map(move |(k, t)| (c.component.clone(), *k, *t))
        })
        .collect();
    let cp = crossings_of(model, &sys, &claim.alpha, &given).map_err(|e| e.to_string())?;
    for (c, r) in cp.components.iter().zip(&claim.components) {
        if c.component != r.component
            || c.irrep != r.irrep
            || c.multiplicity != r.multiplicity
            || c.zero_mode != r.zero_mode
        {
            return Err(format!(
                "component {}: recorded irrep/multiplicity/zero-mode sign do not re-derive",
                r.component
            ));
        }
    }
    if cp.components.len() != claim.components.len() {
        return Err("the recorded components are not the model's".into());
    }
    let known = cp
        .components
        .iter()
        .all(|c| c.zero_mode != ZeroModeSign::Unknown);
    if known != claim.invariant_known {
        return Err("invariant_known does not match the zero-mode signs".into());
    }
    let folds = |keep: &dyn Fn(u32) -> bool| -> Vec<u32> {
        let mut f: Vec<u32> = given.iter().map(|g| g.1).filter(|&k| keep(k)).collect();
        f.sort_unstable();
        f.dedup();
        f
    };
    if known {
        check_terms(&sys, &cp, &claim.invariant, &folds(&|_| true), true)?;
    }
    let kappa = claim.kappa.max(1);
    check_terms(
        &sys,
        &cp,
        &claim.reduced,
        &folds(&|k| k % kappa == 0 && (k / kappa) % 2 == 1),
        false,
    )
}

fn check_terms(
    sys: &SymmetricSystem,
    cp: &CriticalPointCrossings,
    terms: &[DegreeTermRecord],
    folds: &[u32],
    zero_mode: bool,
) -> Result<(), String> {
    let g = &sys.degrees;
    let eng = &g.engine;
    let tl = eng.module.lattice();
    let t = &eng.table;
    let e = tl.exponent;
    // locate each recorded term's class from its generators and θ
    let mut coeffs: Vec<(u32, usize, i64)> = Vec::new();
    for r in terms {
        if !folds.contains(&r.fold) {
            return Err(format!(
                "term {} at fold {} is at no recorded mode",
                r.name, r.fold
            ));
        }
        let gens = r
            .generators
            .iter()
            .map(|s| {
                hopfcert_groups::Perm::parse_cycles(s, t.degree())
                    .ok()
                    .and_then(|p| t.element(p.images()))
                    .ok_or_else(|| format!("term {}: generator {s} is not in Γ", r.name))
            })
            .collect::<Result<Vec<u32>, String>>()?;
        let k: Subgroup = t.closure(&gens);
        if r.theta.len() != gens.len() || r.image_order == 0 || e % r.image_order != 0 {
            return Err(format!("term {}: malformed θ", r.name));
        }
        let mut th = vec![OFF; t.order()];
        th[0] = 0;
        let mut queue = vec![0u32];
        let mut i = 0;
        while i < queue.len() {
            let x = queue[i];
            for (gg, kk) in gens.iter().zip(&r.theta) {
                let y = t.mul(x, *gg);
                let w = (th[x as usize] + kk * (e / r.image_order)) % e;
                if th[y as usize] == OFF {
                    th[y as usize] = w;
                    queue.push(y);
                } else if th[y as usize] != w {
                    return Err(format!("term {}: θ is not a homomorphism", r.name));
                }
            }
            i += 1;
        }
        let cls = tl
            .class_of(t, &eng.classes, &k, &th)
            .ok_or_else(|| format!("term {}: not a twisted subgroup class", r.name))?;
        if g.names.twisted(cls, r.fold) != r.name {
            return Err(format!(
                "term {}: the class is named {}",
                r.name,
                g.names.twisted(cls, r.fold)
            ));
        }
        coeffs.push((r.fold, cls, r.coeff));
    }
    for &fold in folds {
        let mut c = vec![0i64; tl.len()];
        for &(f, cls, co) in &coeffs {
            if f == fold {
                if c[cls] != 0 {
                    return Err(format!("class listed twice at fold {fold}"));
                }
                c[cls] = co;
            }
        }
        let marks = eng
            .module
            .marks(&super::twisted::TwistedElement { fold, coeffs: c })
            .map_err(|x| x.to_string())?;
        for (l, &mark) in marks.iter().enumerate() {
            let mut want: i64 = 0;
            for comp in &cp.components {
                let tk: i64 = comp
                    .crossings
                    .iter()
                    .filter(|(k, _)| *k == fold)
                    .map(|(_, x)| *x)
                    .sum();
                if tk != 0 {
                    for psi in super::invariant::constituents(g, comp.irrep) {
                        let chi = eng
                            .character(&g.characters, psi)
                            .map_err(|x| x.to_string())?;
                        let d = twisted_fixed_dim(tl, &eng.classes, l, fold, &chi, fold)
                            .map_err(|x| x.to_string())?;
                        want += tk * d as i64;
                    }
                }
            }
            if zero_mode {
                let h = tl.classes[l].subgroup_class;
                for comp in &cp.components {
                    if comp.zero_mode == ZeroModeSign::Negative
                        && g.characters.characters[comp.irrep].indicator == 1
                    {
                        let chi = eng
                            .character(&g.characters, comp.irrep)
                            .map_err(|x| x.to_string())?;
                        let d = super::twisted::fixed_dim(&eng.classes, h, &chi)
                            .map_err(|x| x.to_string())?;
                        if (d * comp.multiplicity as u64) % 2 == 1 {
                            want = -want;
                        }
                    }
                }
            }
            if mark != want {
                return Err(format!(
                    "fold {fold}: the twisted mark at class {} is {} but the degree requires {want}",
                    g.names.twisted(l, fold),
                    mark
                ));
            }
        }
    }
    Ok(())
}
