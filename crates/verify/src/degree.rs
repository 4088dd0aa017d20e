//! Re-checks the resonance record of a degree claim: that the recorded crossing numbers are all
//! the k-resonant ones at the certificate's critical point (trusted base: `interval`, `charfn`,
//! `model`; the matched critical points are the certificate's own, checked by [`super::critical`]).

use inari::Interval;
use rug::Rational;

use super::Context;
use hopfcert_certificate::degree::{DegreeClaim, ModeRecord};
use hopfcert_certificate::{parse_dec, parse_dec_point, Claim};
use hopfcert_interval::{CInterval, RealScalar};

/// `Ok` iff the claim's resonance record proves its crossing lists complete: the critical point
/// (component, n) is in the certificate with the claim's α and the record's β; for every model
/// component the frequency bound B is proven on α₀ (a-priori modulus bound, Re λ ≥ 0), every
/// k ≤ B / inf β₀ is listed, each excluded mode has 0 ∉ P_i(α₀, i k β₀) (interval evaluation), each
/// matched mode names a critical point of the certificate whose box meets α₀ × k β₀ with that
/// crossing number, and the claim's crossings are exactly the matched (k, t). `Ok` without a
/// record (crossing numbers given by hand).
pub fn check_resonance(c: &DegreeClaim, ctx: &Context) -> Result<(), String> {
    let Some(r) = &c.resonance else {
        return Ok(());
    };
    let point = find_point(ctx, &c.component, c.n).ok_or_else(|| {
        format!(
            "resonance: no critical-point claim {} n={}",
            c.component, c.n
        )
    })?;
    if point.alpha != c.alpha || point.beta != r.beta {
        return Err("resonance: α/β differ from the critical point's".into());
    }
    let alpha: Interval = parse_dec(&c.alpha, 53)?;
    let beta: Interval = parse_dec(&r.beta, 53)?;
    let beta_lo = parse_dec_point(&r.beta[0])?;
    if beta_lo <= 0 || alpha.inf() < 0.0 {
        return Err("resonance: the box must have α ≥ 0 and β > 0".into());
    }
    if r.components.len() != ctx.model.components.len() {
        return Err("resonance: the record does not list every component".into());
    }
    for (comp, rc) in ctx.model.components.iter().zip(&r.components) {
        let name = &comp.name;
        if rc.component != *name {
            return Err(format!(
                "resonance: component {} listed where the model has {name}",
                rc.component
            ));
        }
        let p = ctx.model.charfn(comp);
        let b = hopfcert_model::number::parse_exact(&rc.frequency_bound)
            .map_err(|e| format!("resonance {name}: frequency_bound: {e}"))?;
        let bi = <Interval as RealScalar>::from_rational(&b, 53);
        let margin = super::roots::modulus_margin(&p, &alpha, &Rational::new(), bi)
            .map_err(|e| format!("resonance {name}: frequency bound: {e}"))?;
        if margin.is_nan() || margin <= 0.0 {
            return Err(format!(
                "resonance {name}: the frequency bound {} is not proven",
                rc.frequency_bound
            ));
        }
        let kq = Rational::from(&b / &beta_lo).floor();
        let k_max = kq
            .numer()
            .to_u32()
            .filter(|&k| k as usize <= 10 * ctx.cert.claims.len() + 10_000)
            .ok_or_else(|| format!("resonance {name}: too many modes"))?;
        if rc.modes.len() < k_max as usize {
            return Err(format!(
                "resonance {name}: {} modes listed, k = 1..={k_max} needed",
                rc.modes.len()
            ));
        }
        let mut matched: Vec<(u32, i64)> = Vec::new();
        for (i, m) in rc.modes.iter().enumerate() {
            let want_k = i as u32 + 1;
            let k = match m {
                ModeRecord::Excluded { k } | ModeRecord::Matched { k, .. } => *k,
            };
            if k != want_k {
                return Err(format!(
                    "resonance {name}: mode {k} listed where {want_k} is due"
                ));
            }
            let kf = Interval::try_from((k as f64, k as f64)).map_err(|_| "mode".to_string())?;
            let kb = kf * beta;
            match m {
                ModeRecord::Excluded { .. } => {
                    let lam = CInterval::new(<Interval as RealScalar>::zero(53), kb);
                    let v: CInterval = p.eval::<CInterval>(&alpha, &lam);
                    if v.contains_zero() {
                        return Err(format!(
                            "resonance {name} k={k}: P(α₀, i k β₀) is not excluded"
                        ));
                    }
                }
                ModeRecord::Matched { n, t, .. } => {
                    let q = find_point(ctx, name, *n).ok_or_else(|| {
                        format!("resonance {name} k={k}: no critical-point claim n={n}")
                    })?;
                    let qa: Interval = parse_dec(&q.alpha, 53)?;
                    let qb: Interval = parse_dec(&q.beta, 53)?;
                    if qa.intersection(alpha).is_empty() || qb.intersection(kb).is_empty() {
                        return Err(format!(
                            "resonance {name} k={k}: the box of n={n} does not meet α₀ × k β₀"
                        ));
                    }
                    match &q.crossing {
                        Some(x) if x.crossing_number == *t => {}
                        _ => {
                            return Err(format!(
                            "resonance {name} k={k}: t = {t} is not the crossing number of n={n}"
                        ))
                        }
                    }
                    matched.push((k, *t));
                }
            }
        }
        let rec = c
            .components
            .iter()
            .find(|x| x.component == *name)
            .map(|x| x.crossings.clone())
            .unwrap_or_default();
        if rec != matched {
            return Err(format!(
                "resonance {name}: crossings {rec:?} are not the matched modes {matched:?}"
            ));
        }
    }
    Ok(())
}

fn find_point<'a>(
    ctx: &'a Context,
    comp: &str,
    n: usize,
) -> Option<&'a hopfcert_certificate::critical::CriticalPointClaim> {
    ctx.cert.claims.iter().find_map(|x| match x {
        Claim::CriticalPoint(p) if p.component == comp && p.n == n => Some(p),
        _ => None,
    })
}
