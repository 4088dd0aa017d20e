//! Re-checks the resonance record of a degree claim: that the recorded crossing numbers are all
//! the k-resonant ones at the certificate's critical point (trusted base: `interval`, `charfn`,
//! `model`; the matched critical points are the certificate's own, checked by [`super::critical`]).

use inari::Interval;
use rug::Rational;

use super::Context;
use hopfcert_certificate::degree::{DegreeClaim, ModeRecord};
use hopfcert_certificate::{parse_dec, parse_dec_point};
use hopfcert_interval::{point, CInterval, RealScalar};

/// Why a degree claim's resonance record is not accepted (component and mode where it applies).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ResonanceRejection {
    #[error(
        "resonance: no record: the crossing numbers are not proven to be all the resonant ones"
    )]
    Missing,
    #[error("resonance: no critical-point claim {component} n={n}")]
    NoPoint { component: String, n: usize },
    #[error("resonance: α/β differ from the critical point's")]
    BoxDiffers,
    #[error("{0}")]
    Unreadable(String),
    #[error("resonance: the box must have α ≥ 0 and β > 0")]
    BoxSign,
    #[error("resonance: the record does not list every component")]
    ComponentCount,
    #[error("resonance: component {listed} listed where the model has {model}")]
    ComponentOrder { listed: String, model: String },
    #[error("resonance {component}: frequency_bound: {reason}")]
    BoundUnreadable {
        component: String,
        reason: hopfcert_model::number::NumberError,
    },
    #[error("resonance {component}: frequency bound: {reason}")]
    BoundFails {
        component: String,
        reason: super::roots::MarginError,
    },
    #[error("resonance {component}: the frequency bound {bound} is not proven")]
    BoundNotProven { component: String, bound: String },
    #[error("resonance {0}: too many modes")]
    TooManyModes(String),
    #[error("resonance {component}: {listed} modes listed, k = 1..={k_max} needed")]
    ModesMissing {
        component: String,
        listed: usize,
        k_max: u32,
    },
    #[error("resonance {component}: mode {k} listed where {due} is due")]
    ModeOrder { component: String, k: u32, due: u32 },
    #[error("resonance {component} k={k}: P(α₀, i k β₀) is not excluded")]
    NotExcluded { component: String, k: u32 },
    #[error("resonance {component} k={k}: no critical-point claim n={n}")]
    NoMatch { component: String, k: u32, n: usize },
    #[error("resonance {component} k={k}: the box of n={n} does not meet α₀ × k β₀")]
    Apart { component: String, k: u32, n: usize },
    #[error("resonance {component} k={k}: t = {t} is not the crossing number of n={n}")]
    CrossingNumber {
        component: String,
        k: u32,
        t: i64,
        n: usize,
    },
    #[error("resonance {component}: crossings {recorded:?} are not the matched modes {matched:?}")]
    Crossings {
        component: String,
        recorded: Vec<(u32, i64)>,
        matched: Vec<(u32, i64)>,
    },
}

/// Certified iff the resonance record re-checks (see [`resonance`]); the reason as text
/// otherwise (the form `verify`'s report keeps).
pub fn check_resonance(c: &DegreeClaim, ctx: &Context) -> Result<(), String> {
    resonance(c, ctx).map_err(|e| e.to_string())
}

/// `Ok` iff the claim's resonance record proves its crossing lists complete: the critical point
/// (component, n) is in the certificate with the claim's α and the record's β; for every model
/// component the frequency bound B is proven on α₀ (a-priori modulus bound, Re λ ≥ 0), every
/// k ≤ B / inf β₀ is listed, each excluded mode has 0 ∉ P_i(α₀, i k β₀) (interval evaluation), each
/// matched mode names a critical point of the certificate whose box meets α₀ × k β₀ with that
/// crossing number, and the claim's crossings are exactly the matched (k, t). `Err` without a
/// record: a certificate's degree claim must prove its crossing numbers.
pub fn resonance(c: &DegreeClaim, ctx: &Context) -> Result<(), ResonanceRejection> {
    let Some(r) = &c.resonance else {
        return Err(ResonanceRejection::Missing);
    };
    let point = find_point(ctx, &c.component, c.n).ok_or_else(|| ResonanceRejection::NoPoint {
        component: c.component.clone(),
        n: c.n,
    })?;
    if point.alpha != c.alpha || point.beta != r.beta {
        return Err(ResonanceRejection::BoxDiffers);
    }
    let alpha: Interval = parse_dec(&c.alpha, 53).map_err(ResonanceRejection::Unreadable)?;
    let beta: Interval = parse_dec(&r.beta, 53).map_err(ResonanceRejection::Unreadable)?;
    let beta_lo = parse_dec_point(&r.beta[0]).map_err(ResonanceRejection::Unreadable)?;
    if beta_lo <= 0 || alpha.inf() < 0.0 {
        return Err(ResonanceRejection::BoxSign);
    }
    if r.components.len() != ctx.model.components.len() {
        return Err(ResonanceRejection::ComponentCount);
    }
    let at = Point {
        alpha,
        beta,
        beta_lo,
    };
    for (comp, rc) in ctx.model.components.iter().zip(&r.components) {
        if rc.component != comp.name {
            return Err(ResonanceRejection::ComponentOrder {
                listed: rc.component.clone(),
                model: comp.name.clone(),
            });
        }
        let matched = check_component(ctx, comp, rc, &at)?;
        let rec = c
            .components
            .iter()
            .find(|x| x.component == comp.name)
            .map(|x| x.crossings.clone())
            .unwrap_or_default();
        if rec != matched {
            return Err(ResonanceRejection::Crossings {
                component: comp.name.clone(),
                recorded: rec,
                matched,
            });
        }
    }
    Ok(())
}

/// The critical point's box α₀ × β₀ (doubles) and the exact lower end of β₀.
struct Point {
    alpha: Interval,
    beta: Interval,
    beta_lo: Rational,
}

/// One component's record: the frequency bound proven on α₀, every mode k ≤ B / inf β₀ listed
/// in order and each excluded or matched; the matched (k, t).
fn check_component(
    ctx: &Context,
    comp: &hopfcert_model::Component,
    rc: &hopfcert_certificate::degree::ResonanceComponent,
    at: &Point,
) -> Result<Vec<(u32, i64)>, ResonanceRejection> {
    let name = &comp.name;
    let p = ctx.model.charfn(comp);
    let b = hopfcert_model::number::parse_exact(&rc.frequency_bound).map_err(|reason| {
        ResonanceRejection::BoundUnreadable {
            component: name.clone(),
            reason,
        }
    })?;
    if b <= 0 {
        // a bound must be positive: nothing is proven by a negative one
        return Err(ResonanceRejection::BoundNotProven {
            component: name.clone(),
            bound: rc.frequency_bound.clone(),
        });
    }
    let bi = <Interval as RealScalar>::from_rational(&b, 53);
    let margin =
        super::roots::modulus_margin(&p, &at.alpha, &Rational::new(), bi).map_err(|reason| {
            ResonanceRejection::BoundFails {
                component: name.clone(),
                reason,
            }
        })?;
    if margin.is_nan() || margin <= 0.0 {
        return Err(ResonanceRejection::BoundNotProven {
            component: name.clone(),
            bound: rc.frequency_bound.clone(),
        });
    }
    let kq = Rational::from(&b / &at.beta_lo).floor();
    let k_max = kq
        .numer()
        .to_u32()
        .filter(|&k| k as usize <= 10 * ctx.index.len() + 10_000)
        .ok_or_else(|| ResonanceRejection::TooManyModes(name.clone()))?;
    if rc.modes.len() < k_max as usize {
        return Err(ResonanceRejection::ModesMissing {
            component: name.clone(),
            listed: rc.modes.len(),
            k_max,
        });
    }
    let mut matched: Vec<(u32, i64)> = Vec::new();
    for (i, m) in rc.modes.iter().enumerate() {
        let due = i as u32 + 1;
        let k = match m {
            ModeRecord::Excluded { k } | ModeRecord::Matched { k, .. } => *k,
        };
        if k != due {
            return Err(ResonanceRejection::ModeOrder {
                component: name.clone(),
                k,
                due,
            });
        }
        if let Some(kt) = check_mode(ctx, name, &p, m, k, at)? {
            matched.push(kt);
        }
    }
    Ok(matched)
}

/// Mode k: excluded by evaluation (`None`), or matched to a critical point of the certificate
/// whose box meets α₀ × k β₀ with crossing number t (`Some((k, t))`).
fn check_mode(
    ctx: &Context,
    name: &str,
    p: &hopfcert_charfn::CharFn,
    m: &ModeRecord,
    k: u32,
    at: &Point,
) -> Result<Option<(u32, i64)>, ResonanceRejection> {
    let component = || name.to_owned();
    let kb = point(f64::from(k)) * at.beta;
    match m {
        ModeRecord::Excluded { .. } => {
            let lam = CInterval::new(<Interval as RealScalar>::zero(53), kb);
            let v: CInterval = p.eval::<CInterval>(&at.alpha, &lam);
            if v.contains_zero() {
                return Err(ResonanceRejection::NotExcluded {
                    component: component(),
                    k,
                });
            }
            Ok(None)
        }
        ModeRecord::Matched { n, t, .. } => {
            let (n, t) = (*n, *t);
            let q = find_point(ctx, name, n).ok_or_else(|| ResonanceRejection::NoMatch {
                component: component(),
                k,
                n,
            })?;
            let qa: Interval = parse_dec(&q.alpha, 53).map_err(ResonanceRejection::Unreadable)?;
            let qb: Interval = parse_dec(&q.beta, 53).map_err(ResonanceRejection::Unreadable)?;
            if qa.intersection(at.alpha).is_empty() || qb.intersection(kb).is_empty() {
                return Err(ResonanceRejection::Apart {
                    component: component(),
                    k,
                    n,
                });
            }
            match &q.crossing {
                Some(x) if x.crossing_number == t => Ok(Some((k, t))),
                _ => Err(ResonanceRejection::CrossingNumber {
                    component: component(),
                    k,
                    t,
                    n,
                }),
            }
        }
    }
}

fn find_point<'a>(
    ctx: &'a Context,
    comp: &str,
    n: usize,
) -> Option<&'a hopfcert_certificate::critical::CriticalPointClaim> {
    ctx.index.point(comp, n)
}
