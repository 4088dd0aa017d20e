//! The degree stage at a certified critical point, end to end: the k-resonant crossing numbers
//! from the spectral core ([`crate::spectrum::resonance`]), the zero-mode signs, ω_G, the
//! fixed-point-reduced invariant, the certificate's degree claim and the classification.

use crate::certificate::critical::CriticalPointClaim;
use crate::certificate::degree::{DegreeClaim, ModeRecord, ResonanceComponent, ResonanceRecord};
use crate::degree::claim::{crossings_of, degree_claim_in};
use crate::degree::classify::{Classification, SymmetricSystem};
use crate::degree::invariant::CriticalPointCrossings;
use crate::model::Model;
use crate::spectrum::report::ComponentRun;
use crate::spectrum::resonance::{resonances, Resonances};

/// Everything the degree stage says at one critical point.
pub struct PointDegree {
    pub resonances: Resonances,
    pub crossings: CriticalPointCrossings,
    pub claim: DegreeClaim,
    pub classification: Classification,
}

/// The degree data at the certified critical point `point` of a network model: `Err(reason)`
/// (never a guess) if the point's crossing is not certified, a resonance is neither excluded nor
/// matched, or the model has no network; otherwise the crossing numbers are exactly the certified
/// k-resonant ones and ω_G, the reduced invariant (κ) and the classification are exact.
pub fn degree_at_point(
    model: &Model,
    sys: &SymmetricSystem,
    point: &CriticalPointClaim,
    runs: &[ComponentRun],
    kappa: u32,
) -> Result<PointDegree, String> {
    let (resonances, crossings, claim) = degree_claim_at_point(model, sys, point, runs, kappa)?;
    let classification = sys.classify(&crossings, kappa).map_err(|e| e.to_string())?;
    Ok(PointDegree {
        resonances,
        crossings,
        claim,
        classification,
    })
}

/// As [`degree_at_point`] without the classification (patterns in words): the resonances, the
/// crossing input and the degree claim, with the same guarantees.
pub fn degree_claim_at_point(
    model: &Model,
    sys: &SymmetricSystem,
    point: &CriticalPointClaim,
    runs: &[ComponentRun],
    kappa: u32,
) -> Result<(Resonances, CriticalPointCrossings, DegreeClaim), String> {
    if point.crossing.is_none() {
        return Err(format!(
            "{} n = {}: the crossing is not certified",
            point.component, point.n
        ));
    }
    let res = resonances(model, point, runs).map_err(|e| e.to_string())?;
    if !res.certified() {
        return Err(format!("resonances: {}", res.problems().join("; ")));
    }
    let given = res.crossings();
    let cp = crossings_of(model, sys, &point.alpha, &given).map_err(|e| e.to_string())?;
    let mut claim = degree_claim_in(
        sys,
        model,
        &point.component,
        point.n,
        &point.alpha,
        &given,
        kappa,
    )
    .map_err(|e| e.to_string())?;
    claim.resonance = Some(resonance_record(point, &res));
    Ok((res, cp, claim))
}

/// The certificate record of a certified resonance analysis (only excluded and matched modes).
fn resonance_record(point: &CriticalPointClaim, res: &Resonances) -> ResonanceRecord {
    use crate::spectrum::resonance::ModeStatus;
    ResonanceRecord {
        beta: point.beta.clone(),
        components: res
            .bounds
            .iter()
            .map(|(c, b, _)| ResonanceComponent {
                component: c.clone(),
                frequency_bound: b.clone(),
                modes: res
                    .modes
                    .iter()
                    .filter(|m| m.component == *c)
                    .filter_map(|m| match m.status {
                        ModeStatus::Excluded => Some(ModeRecord::Excluded { k: m.k }),
                        ModeStatus::Matched { n, t } => Some(ModeRecord::Matched { k: m.k, n, t }),
                        ModeStatus::NotCertified { .. } => None,
                    })
                    .collect(),
            })
            .collect(),
    }
}
