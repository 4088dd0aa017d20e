//! `degree classify` as library calls: the orbit types and oscillation patterns of the branches
//! from a critical point, either certified end to end (the point, its resonances and crossing
//! numbers from the spectral core) or from crossing numbers the user gives.

use crate::certificate::critical::CriticalPointClaim;
use crate::degree::classify::{Classification, SymmetricSystem};
use crate::degree::invariant::{zero_mode_sign, ComponentCrossings, CriticalPointCrossings};
use crate::model::Model;
use crate::spectrum::report::{certify_component, Options};
use crate::spectrum::resonance::Resonances;
use crate::spectrum::{CriticalError, Range};
use crate::workflow::at_point::degree_at_point;
use crate::workflow::WorkflowError;

/// The largest critical-point index `classify_at_point` accepts.
pub const MAX_N: usize = 100_000;

/// The symmetric system of a network model (Γ = Γ0 × Z2 with its degree data).
pub fn symmetric_system(model: &Model) -> Result<SymmetricSystem, WorkflowError> {
    let Some(net) = model.network.as_ref() else {
        return Err(WorkflowError::BadInput(format!(
            "model {}: the classification needs a [network] (the symmetry of the agents)",
            model.name
        )));
    };
    SymmetricSystem::new(net.agents, &net.generators)
        .map_err(|e| WorkflowError::NotCertified(format!("internal error: {e}")))
}

/// A classification at a certified critical point.
pub struct PointClassification {
    pub point: CriticalPointClaim,
    pub resonances: Resonances,
    pub crossings: CriticalPointCrossings,
    pub classification: Classification,
}

/// Certifies the critical point `n` of `component` (Krawczyk box, crossing, completeness of the
/// critical sets below it), its k-resonances and crossing numbers, then classifies: every
/// orbit type with a non-zero coefficient is that of a branch of the reduced problem. `Err` (not
/// certified, with the reason) when any step cannot be proven.
pub fn classify_at_point(
    model: &Model,
    sys: &SymmetricSystem,
    component: &str,
    n: usize,
    kappa: u32,
) -> Result<PointClassification, WorkflowError> {
    let bad = WorkflowError::BadInput;
    let comp = model
        .component(component)
        .map_err(|e| bad(format!("--component: {e}")))?
        .clone();
    if n == 0 {
        return Err(bad(
            "--n must be at least 1 (critical points are numbered from 1 by increasing β)".into(),
        ));
    }
    if n > MAX_N {
        return Err(bad(format!("--n {n} is too large (at most {MAX_N})")));
    }
    let opts = Options {
        digits: None,
        crossing: true,
    };
    let run = certify_component(model, &comp, Range::Count(n), &opts).map_err(|e| match e {
        e @ CriticalError::BadRequest(_) => bad(e.to_string()),
        e => WorkflowError::NotCertified(format!("component {}: {e}", comp.name)),
    })?;
    let Some(point) = run.points.iter().find(|p| p.n == n).cloned() else {
        return Err(WorkflowError::NotCertified(format!(
            "component {} has only {} critical point(s) with β ≤ {}",
            comp.name,
            run.points.len(),
            run.completeness.beta_max
        )));
    };
    if point.crossing.is_none() {
        let why: Vec<&str> = run
            .problems
            .iter()
            .filter(|(k, _)| *k == n)
            .map(|(_, w)| w.as_str())
            .collect();
        return Err(WorkflowError::NotCertified(format!(
            "the crossing at {} n = {n} is not certified: {}",
            comp.name,
            why.join("; ")
        )));
    }
    let d = degree_at_point(model, sys, &point, std::slice::from_ref(&run), kappa)
        .map_err(|e| WorkflowError::NotCertified(format!("{} n = {n}: {e}", comp.name)))?;
    Ok(PointClassification {
        point,
        resonances: d.resonances,
        crossings: d.crossings,
        classification: d.classification,
    })
}

/// A crossing number given by hand: `t` on `component` at mode `k` (k ≥ 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GivenCrossing {
    pub component: String,
    pub k: u32,
    pub t: i64,
}

/// Classifies with crossing numbers given by hand at α₀ ∈ [alpha_lo, alpha_hi] (the zero-mode
/// signs P_j(α₀, 0) are decided exactly; an undecided sign leaves ω_G unknown, never guessed).
pub fn classify_by_hand(
    model: &Model,
    sys: &SymmetricSystem,
    alpha_lo: &rug::Rational,
    alpha_hi: &rug::Rational,
    given: &[GivenCrossing],
    kappa: u32,
) -> Result<(CriticalPointCrossings, Classification), WorkflowError> {
    for g in given {
        model
            .component(&g.component)
            .map_err(|e| WorkflowError::BadInput(format!("--crossing: {e}")))?;
    }
    let mut comps = Vec::new();
    for c in &model.components {
        let k: Option<usize> = c.name.strip_prefix('V').and_then(|s| s.parse().ok());
        let Some(irrep) = k.and_then(|k| sys.antipodal_irrep.get(k).copied()) else {
            return Err(WorkflowError::BadInput(format!(
                "component {} is not named V<k> after an irreducible of Γ0",
                c.name
            )));
        };
        let f = model.charfn(c);
        comps.push(ComponentCrossings {
            component: c.name.clone(),
            irrep,
            multiplicity: c.multiplicity as u32,
            zero_mode: zero_mode_sign(&f, alpha_lo, alpha_hi),
            crossings: given
                .iter()
                .filter(|g| g.component == c.name)
                .map(|g| (g.k, g.t))
                .collect(),
        });
    }
    let cp = CriticalPointCrossings { components: comps };
    let cl = sys
        .classify(&cp, kappa)
        .map_err(|e| WorkflowError::NotCertified(format!("internal error: {e}")))?;
    Ok((cp, cl))
}
