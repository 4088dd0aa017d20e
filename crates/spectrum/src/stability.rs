//! Consensus stability: for every α in `[0, α̂)` no characteristic root of any component has
//! `Re λ ≥ 0`, where α̂ is the smallest critical α (Hopf) or steady-state α (a real root at 0).
//!
//! Proof, per component j:
//! 1. a certified root count 0 in the closed right half-plane at α = 0 (argument principle plus
//!    an a-priori modulus bound, [`super::bounds::count_right_half_plane`]);
//! 2. a frequency bound `B_j`: every root with `Re λ ≥ 0`, for any α in `[0, α̂]`, has `|λ| < B_j`
//!    ([`super::bounds::modulus_bound`]), so no root enters from infinity and every imaginary
//!    root `iβ` has `|β| < B_j`;
//! 3. the critical set complete up to `β ≥ B_j`, every point with `α ≥ α̂`, and no root at
//!    λ = 0 for `α < α̂` (`P_j(α, 0) = Q_j(0) + α R_j(0)`).
//!
//! Roots depend continuously on α and can reach `Re λ ≥ 0` only through the imaginary axis
//! (λ = 0 or a critical point), so the count stays 0 on `[0, α̂)`. Errata 7: α̂ need not be the
//! first critical point in β — the whole critical set up to the frequency bound is searched.

use inari::Interval;
use rug::Rational;

use super::axis::split_affine;
use super::bounds::{count_right_half_plane, modulus_bound};
use super::critical::Range;
use super::report::{certify_component, ComponentRun, Options};
use super::roots::CountOptions;
use hopfcert_certificate::critical::{StabilityClaim, StabilityComponent};
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_certificate::{dec_pair, parse_dec_point};
use hopfcert_charfn::RatInterval;
use hopfcert_interval::{CInterval, ComplexScalar, RealScalar};
use hopfcert_model::{exact_string, Model};

/// The certified stability result with everything its claim rests on.
#[derive(Clone, Debug)]
pub struct Stability {
    pub claim: StabilityClaim,
    /// The α = 0 right-half-plane counts (count 0), one per component.
    pub root_claims: Vec<RootCountClaim>,
    /// The critical sets (with crossings), complete up to at least the frequency bounds.
    pub runs: Vec<ComponentRun>,
}

/// Why stability could not be certified.
#[derive(Clone, Debug, thiserror::Error)]
pub enum StabilityError {
    #[error("the consensus is not stable at α = 0: component {component} has {count} root(s) with Re λ ≥ 0")]
    UnstableAtZero { component: String, count: u64 },
    #[error("not certified: {0}")]
    NotCertified(String),
}

fn rat_of(s: &str) -> Result<Rational, StabilityError> {
    parse_dec_point(s).map_err(StabilityError::NotCertified)
}

/// `Some(enclosure)` of the steady-state α > 0 with `P_j(α, 0) = 0`; `None` if there is none
/// with α > 0 (proven), and then the flag says whether λ = 0 may be a root at α = 0 itself;
/// `Err` if undecided.
fn steady_state(p: &hopfcert_charfn::CharFn) -> Result<(Option<Interval>, bool), String> {
    let s = split_affine(p).ok_or("P is not affine in α")?;
    let z = CInterval::zero();
    let a0 = Interval::zero(53);
    let q0 = s.q.eval::<CInterval>(&a0, &z).re();
    let r0 = s.r.eval::<CInterval>(&a0, &z).re();
    if r0.contains_zero() {
        return if q0.contains_zero() {
            Err("Q(0) and R(0) may both vanish".into())
        } else if r0 == Interval::zero(53) {
            Ok((None, false))
        } else {
            Err("R(0) may vanish".into())
        };
    }
    let a = -(q0 / r0);
    match RealScalar::sign(&a) {
        Some(1) => Ok((Some(a), false)),
        Some(_) => Ok((None, false)),
        // α_ss ≤ 0 and possibly 0: a root at λ = 0 for α = 0 only
        None if a.sup() <= 0.0 => Ok((None, true)),
        None => Err("the steady-state α may be 0 or positive (undecided)".into()),
    }
}

/// Certifies consensus stability on `[0, α̂)` for every component of `model`, with the critical
/// sets (first `count` points per component, with crossings, extended to the frequency bound).
pub fn certify_stability(model: &Model, count: usize) -> Result<Stability, StabilityError> {
    let opts = Options {
        digits: None,
        crossing: true,
    };
    let zero = RatInterval::point(Rational::new());
    let copts = CountOptions::default();
    let mut root_claims = Vec::new();
    let mut runs = Vec::new();
    let mut steady: Vec<Option<Interval>> = Vec::new();
    let mut origin = false;
    for comp in &model.components {
        let p = model.charfn(comp);
        let (ss, at_origin) = steady_state(&p)
            .map_err(|e| StabilityError::NotCertified(format!("component {}: {e}", comp.name)))?;
        steady.push(ss);
        origin |= at_origin;
    }
    // λ = 0 may be a root at α = 0: count at a base α in (0, α̂) instead (stability on (0, α̂))
    for comp in model.components.iter().filter(|_| !origin) {
        let p = model.charfn(comp);
        let hp = count_right_half_plane(&p, &zero, &copts).map_err(|e| {
            StabilityError::NotCertified(format!(
                "component {}: root count at α = 0: {e}",
                comp.name
            ))
        })?;
        if hp.count != 0 {
            return Err(StabilityError::UnstableAtZero {
                component: comp.name.clone(),
                count: hp.count,
            });
        }
        root_claims.push(hp.to_claim(&comp.name));
    }
    // a steady state bounds α̂ from above: no need to look beyond its frequency bound
    let ss_hi = steady
        .iter()
        .flatten()
        .map(|a| a.sup())
        .fold(f64::INFINITY, f64::min);
    for comp in &model.components {
        let range = if ss_hi.is_finite() {
            let p = model.charfn(comp);
            let arange = RatInterval::new(
                Rational::new(),
                Rational::from_f64(ss_hi).unwrap_or_default(),
            );
            let b = modulus_bound(&p, &arange, &Rational::new()).map_err(|e| {
                StabilityError::NotCertified(format!(
                    "component {}: frequency bound: {e}",
                    comp.name
                ))
            })?;
            Range::CountWithin(count, hopfcert_interval::rat_up(&b))
        } else {
            Range::Count(count)
        };
        let run = certify_component(model, comp, range, &opts)
            .map_err(|e| StabilityError::NotCertified(format!("component {}: {e}", comp.name)))?;
        runs.push(run);
    }
    // candidate α̂ (upper end) from what is known so far
    let mut cand: Option<Rational> = None;
    let mut consider = |hi: Rational| {
        if cand.as_ref().is_none_or(|c| hi < *c) {
            cand = Some(hi);
        }
    };
    for run in &runs {
        for c in &run.points {
            consider(rat_of(&c.alpha[1])?);
        }
    }
    for a in steady.iter().flatten() {
        consider(Rational::from_f64(a.sup()).unwrap_or_default());
    }
    let cand = cand.ok_or_else(|| {
        StabilityError::NotCertified(
            "no critical point and no steady state found in the searched range".into(),
        )
    })?;
    // frequency bounds for α ∈ [0, cand]; extend each critical set to them
    let arange = RatInterval::new(Rational::new(), cand.clone());
    let mut components = Vec::new();
    for (i, comp) in model.components.iter().enumerate() {
        let p = model.charfn(comp);
        let b = modulus_bound(&p, &arange, &Rational::new()).map_err(|e| {
            StabilityError::NotCertified(format!("component {}: frequency bound: {e}", comp.name))
        })?;
        let bf = hopfcert_interval::rat_up(&b);
        if bf > runs[i].set.complete_up_to {
            runs[i] = certify_component(model, comp, Range::BetaMax(bf), &opts).map_err(|e| {
                StabilityError::NotCertified(format!("component {}: {e}", comp.name))
            })?;
        }
        components.push(StabilityComponent {
            component: comp.name.clone(),
            frequency_bound: exact_string(&b),
            steady_state_alpha: steady[i].map(|a| dec_pair(&a, None)),
        });
    }
    // α̂ = [min lo, min hi] over every critical point and steady state
    let mut best: Option<(Rational, [String; 2], String, Option<usize>)> = None;
    let mut lo_min: Option<(Rational, String)> = None;
    let mut take = |iv: &[String; 2], comp: &str, n: Option<usize>| -> Result<(), StabilityError> {
        let (lo, hi) = (rat_of(&iv[0])?, rat_of(&iv[1])?);
        if lo_min.as_ref().is_none_or(|(l, _)| lo < *l) {
            lo_min = Some((lo, iv[0].clone()));
        }
        if best.as_ref().is_none_or(|(h, ..)| hi < *h) {
            best = Some((hi, iv.clone(), comp.to_string(), n));
        }
        Ok(())
    };
    for run in &runs {
        for c in &run.points {
            take(&c.alpha, &run.component, Some(c.n))?;
        }
    }
    for sc in &components {
        if let Some(iv) = &sc.steady_state_alpha {
            take(iv, &sc.component, None)?;
        }
    }
    let (_, hi_iv, first, first_n) = best.expect("a candidate exists");
    let (_, lo_s) = lo_min.expect("a candidate exists");
    // base α for the root counts when α = 0 itself has a root at λ = 0
    let mut base_alpha = None;
    if origin {
        let lo_q = rat_of(&lo_s)?;
        let half = Rational::from(&lo_q / 2u32);
        let a0 = hopfcert_interval::rational_decimal(&half, 3, rug::float::Round::Down);
        let a0q = rat_of(&a0)?;
        if a0q <= 0 {
            return Err(StabilityError::NotCertified("no base α in (0, α̂)".into()));
        }
        let ai = RatInterval::point(a0q);
        for comp in &model.components {
            let p = model.charfn(comp);
            let hp = count_right_half_plane(&p, &ai, &copts).map_err(|e| {
                StabilityError::NotCertified(format!(
                    "component {}: root count at α = {a0}: {e}",
                    comp.name
                ))
            })?;
            if hp.count != 0 {
                return Err(StabilityError::NotCertified(format!(
                    "component {} has {} root(s) with Re λ ≥ 0 at α = {a0}",
                    comp.name, hp.count
                )));
            }
            root_claims.push(hp.to_claim(&comp.name));
        }
        base_alpha = Some(a0);
    }
    let claim = StabilityClaim {
        alpha_hat: [lo_s, hi_iv[1].clone()],
        first_component: first,
        loss: if first_n.is_some() {
            "hopf"
        } else {
            "steady_state"
        }
        .into(),
        first_n,
        components,
        base_alpha,
    };
    Ok(Stability {
        claim,
        root_claims,
        runs,
    })
}
