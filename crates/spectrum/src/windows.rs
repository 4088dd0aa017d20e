//! Stability windows over α: every critical α of every component up to `alpha_max`, ordered by
//! α (not β, errata 7), and the number of unstable roots on each α-interval between them.
//!
//! Proof (re-checked by `verify` from the [`WindowsClaim`]):
//! 1. per component, a frequency bound for α ∈ [0, alpha_max] and the critical set complete up
//!    to it, so for α ≤ alpha_max a root reaches the imaginary axis only at a listed critical
//!    point or at λ = 0 (the steady state, P_j(α, 0) = Q_j(0) + α R_j(0) = 0);
//! 2. the listed α-enclosures are disjoint, so the critical values are strictly ordered;
//! 3. at a base α below the first critical value, a right-half-plane root count per component;
//! 4. across a Hopf value the count changes by 2 · weight · sign(Re dλ/dα) (a simple pair ±iβ),
//!    across a steady state by weight · sign(dλ/dα) at λ = 0 (a simple real root).
//!
//! Roots depend continuously on α and, by the frequency bound, none enters Re λ ≥ 0 from
//! infinity, so the count is constant between consecutive critical values.

use inari::Interval;
use rug::Rational;

use super::axis::split_affine;
use super::bounds::{count_right_half_plane, modulus_bound};
use super::critical::Range;
use super::report::{certify_component, ComponentRun, Options};
use super::roots::CountOptions;
use hopfcert_certificate::global::{
    CriticalAlpha, Window, WindowCheck, WindowComponent, WindowsClaim,
};
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_certificate::{dec_pair, parse_dec_point};
use hopfcert_charfn::{CharFn, RatInterval};
use hopfcert_interval::{CInterval, ComplexScalar, RealScalar};
use hopfcert_model::{exact_string, Component, Model};

/// The certified windows with everything their claim rests on.
#[derive(Clone, Debug)]
pub struct Windows {
    pub claim: WindowsClaim,
    /// The anchor counts at `base_alpha` and the cross-check counts.
    pub root_claims: Vec<RootCountClaim>,
    /// The critical sets (with crossings), complete up to the frequency bounds.
    pub runs: Vec<ComponentRun>,
}

/// Why the windows could not be certified (the message says which component and step).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WindowsError {
    #[error("bad request: {0}")]
    BadRequest(String),
    #[error("not certified: {0}")]
    NotCertified(String),
}

fn nc(component: &str, what: impl std::fmt::Display) -> WindowsError {
    WindowsError::NotCertified(format!("component {component}: {what}"))
}

fn rat(s: &str) -> Result<Rational, WindowsError> {
    parse_dec_point(s).map_err(WindowsError::NotCertified)
}

/// How many windows get a direct count (the first, one in the middle, the last).
pub const CHECKED_WINDOWS: usize = 3;

/// Certifies the stability windows of `model` for α ∈ (0, alpha_max]: the ordered critical α
/// of every component and the unstable root count (with multiplicity) on each window, anchored
/// by root counts and cross-checked by direct counts. `Err` (never a guess) when a step cannot
/// be proven: a crossing undecided, two critical α not separated, alpha_max inside an enclosure.
pub fn certify_windows(model: &Model, alpha_max: &Rational) -> Result<Windows, WindowsError> {
    let bounds = frequency_bounds(model, alpha_max)?;
    let mut runs = Vec::new();
    for (comp, b) in model.components.iter().zip(&bounds) {
        runs.push(component_run(model, comp, b)?);
    }
    certify_windows_on(model, alpha_max, &bounds, runs)
}

/// Per component (model order), an exact bound: every root with `Re λ ≥ 0` of `P_j(α, ·)`, for
/// any α ∈ [0, alpha_max], has `|λ|` below it. `Err` for `alpha_max ≤ 0` or a failed bound.
pub fn frequency_bounds(
    model: &Model,
    alpha_max: &Rational,
) -> Result<Vec<Rational>, WindowsError> {
    if *alpha_max <= 0 {
        return Err(WindowsError::BadRequest(format!(
            "--alpha-max must be positive, got {}",
            exact_string(alpha_max)
        )));
    }
    let range = RatInterval::new(Rational::new(), alpha_max.clone());
    model
        .components
        .iter()
        .map(|comp| {
            modulus_bound(&model.charfn(comp), &range, &Rational::new())
                .map_err(|e| nc(&comp.name, format!("frequency bound: {e}")))
        })
        .collect()
}

/// As [`certify_windows`], on given critical sets: `runs[j]` (with crossings) must be complete up
/// to at least `bounds[j]` (from [`frequency_bounds`]) — e.g. the heads of proven tails.
pub fn certify_windows_on(
    model: &Model,
    alpha_max: &Rational,
    bounds: &[Rational],
    runs: Vec<ComponentRun>,
) -> Result<Windows, WindowsError> {
    let mut comps = Vec::new();
    let mut crit: Vec<(Rational, CriticalAlpha)> = Vec::new();
    for ((comp, b), run) in model.components.iter().zip(bounds).zip(&runs) {
        if rat(&run.completeness.beta_max)? < *b {
            return Err(nc(
                &comp.name,
                format!(
                    "the critical set ends at β = {}, below the frequency bound {}",
                    run.completeness.beta_max,
                    exact_string(b)
                ),
            ));
        }
        let p = model.charfn(comp);
        crit.extend(hopf_alphas(comp, run, alpha_max)?);
        if let Some(ss) = steady_alpha(comp, &p, alpha_max)? {
            crit.push(ss);
        }
        comps.push(WindowComponent {
            component: comp.name.clone(),
            weight: weight(comp),
            frequency_bound: exact_string(b),
            base_count: 0,
        });
    }
    crit.sort_by(|a, b| a.0.cmp(&b.0));
    let crit: Vec<CriticalAlpha> = crit.into_iter().map(|(_, c)| c).collect();
    check_separated(&crit, alpha_max)?;
    let base = base_alpha(model, &crit)?;
    let mut root_claims = Vec::new();
    let anchor = anchor_counts(model, &base, &mut comps, &mut root_claims)?;
    let windows = propagate(&crit, anchor, alpha_max)?;
    let checks = cross_check(model, &comps, &windows, &mut root_claims)?;
    Ok(Windows {
        claim: WindowsClaim {
            alpha_max: exact_string(alpha_max),
            base_alpha: exact_string(&base),
            components: comps,
            critical_alphas: crit,
            windows,
            checks,
        },
        root_claims,
        runs,
    })
}

/// `dim · multiplicity` of a component.
pub fn weight(c: &Component) -> u64 {
    (c.dim as u64) * (c.multiplicity as u64)
}

/// The component's critical set with crossings, complete up to (at least) the bound `b`.
pub fn component_run(
    model: &Model,
    comp: &Component,
    b: &Rational,
) -> Result<ComponentRun, WindowsError> {
    let opts = Options {
        digits: None,
        crossing: true,
    };
    let bf = hopfcert_interval::rat_up(b);
    certify_component(model, comp, Range::BetaMax(bf), &opts).map_err(|e| nc(&comp.name, e))
}

/// The Hopf points of `run` with α ≤ alpha_max (keyed by the lower end of their α), each with a
/// certified crossing sign.
fn hopf_alphas(
    comp: &Component,
    run: &ComponentRun,
    alpha_max: &Rational,
) -> Result<Vec<(Rational, CriticalAlpha)>, WindowsError> {
    let w = weight(comp) as i64;
    let mut out = Vec::new();
    for c in &run.points {
        let lo = rat(&c.alpha[0])?;
        if lo > *alpha_max {
            continue;
        }
        let x = c.crossing.as_ref().ok_or_else(|| {
            let why: Vec<&str> = run
                .problems
                .iter()
                .filter(|(k, _)| *k == c.n)
                .map(|(_, s)| s.as_str())
                .collect();
            nc(
                &comp.name,
                format!(
                    "the crossing at n = {} is not certified: {}",
                    c.n,
                    why.join("; ")
                ),
            )
        })?;
        out.push((
            lo,
            CriticalAlpha {
                component: comp.name.clone(),
                n: Some(c.n),
                alpha: c.alpha.clone(),
                beta: Some(c.beta.clone()),
                sign: x.sign,
                crossing_number: Some(x.crossing_number),
                change: 2 * w * i64::from(x.sign),
            },
        ));
    }
    Ok(out)
}

/// The steady state α_ss = −Q(0)/R(0) when it lies in (0, alpha_max], with the sign of dλ/dα
/// of the real root through 0 (`−R(0)/P_λ(α_ss, 0)`); `None` when P(α, 0) ≠ 0 on (0, alpha_max]
/// is proven.
fn steady_alpha(
    comp: &Component,
    p: &CharFn,
    alpha_max: &Rational,
) -> Result<Option<(Rational, CriticalAlpha)>, WindowsError> {
    let s = split_affine(p).ok_or_else(|| nc(&comp.name, "P is not affine in α"))?;
    let z = CInterval::zero();
    let a0 = Interval::zero(53);
    let q0 = s.q.eval::<CInterval>(&a0, &z).re();
    let r0 = s.r.eval::<CInterval>(&a0, &z).re();
    let amax = <Interval as RealScalar>::from_rational(alpha_max, 53);
    if r0.contains_zero() {
        // P(α, 0) = Q(0) on every α: fine iff Q(0) ≠ 0
        return if q0.contains_zero() {
            Err(nc(
                &comp.name,
                "P(α, 0) may vanish identically (Q(0), R(0) ∋ 0)",
            ))
        } else if r0 == Interval::zero(53) {
            Ok(None)
        } else {
            Err(nc(&comp.name, "R(0) may vanish (steady state undecided)"))
        };
    }
    let a = -(q0 / r0);
    if a.sup() <= 0.0 || a.inf() > amax.sup() {
        return Ok(None);
    }
    if !(a.inf() > 0.0 && a.sup() < amax.inf()) {
        return Err(nc(
            &comp.name,
            "the steady-state α may be 0 or alpha_max (choose another --alpha-max)",
        ));
    }
    let j = p.eval_jet::<CInterval>(&a, &z);
    let d = -(r0 / j.d_l.re());
    let sign = RealScalar::sign(&d).ok_or_else(|| {
        nc(
            &comp.name,
            "the real root at λ = 0 may be multiple (P_λ ∋ 0)",
        )
    })?;
    let iv = dec_pair(&a, None);
    Ok(Some((
        rat(&iv[0])?,
        CriticalAlpha {
            component: comp.name.clone(),
            n: None,
            alpha: iv,
            beta: None,
            sign,
            crossing_number: None,
            change: weight(comp) as i64 * i64::from(sign),
        },
    )))
}

/// The ordered critical α enclosures must be disjoint and end below alpha_max.
fn check_separated(crit: &[CriticalAlpha], alpha_max: &Rational) -> Result<(), WindowsError> {
    for w in crit.windows(2) {
        if rat(&w[0].alpha[1])? >= rat(&w[1].alpha[0])? {
            return Err(WindowsError::NotCertified(format!(
                "the critical α of {} and {} are not separated ({:?} and {:?})",
                label(&w[0]),
                label(&w[1]),
                w[0].alpha,
                w[1].alpha
            )));
        }
    }
    if let Some(last) = crit.last() {
        if rat(&last.alpha[1])? >= *alpha_max {
            return Err(WindowsError::BadRequest(format!(
                "--alpha-max {} lies inside the critical α enclosure of {}; choose another",
                exact_string(alpha_max),
                label(last)
            )));
        }
    }
    Ok(())
}

/// `V2 n=3` or `V0 steady state`.
pub fn label(c: &CriticalAlpha) -> String {
    match c.n {
        Some(n) => format!("{} n={n}", c.component),
        None => format!("{} steady state", c.component),
    }
}

/// 0, or (when some P_j(0, 0) = 0) a short decimal in (0, first critical α).
fn base_alpha(model: &Model, crit: &[CriticalAlpha]) -> Result<Rational, WindowsError> {
    let z = CInterval::zero();
    let a0 = Interval::zero(53);
    let origin = model
        .components
        .iter()
        .any(|c| model.charfn(c).eval::<CInterval>(&a0, &z).contains_zero());
    if !origin {
        return Ok(Rational::new());
    }
    let first = match crit.first() {
        Some(c) => rat(&c.alpha[0])?,
        None => Rational::from(1),
    };
    let half = Rational::from(&first / 2u32);
    let b = rat(&hopfcert_interval::rational_decimal(
        &half,
        3,
        rug::float::Round::Down,
    ))?;
    if b <= 0 {
        return Err(WindowsError::NotCertified(
            "no base α in (0, first critical α)".into(),
        ));
    }
    Ok(b)
}

/// The right-half-plane count of every component at `alpha`; Σ weight · count.
fn counts_at(
    model: &Model,
    alpha: &Rational,
    root_claims: &mut Vec<RootCountClaim>,
) -> Result<Vec<u64>, WindowsError> {
    let ai = RatInterval::point(alpha.clone());
    let copts = CountOptions::default();
    let mut out = Vec::new();
    for comp in &model.components {
        let p = model.charfn(comp);
        let hp = count_right_half_plane(&p, &ai, &copts).map_err(|e| {
            nc(
                &comp.name,
                format!("root count at α = {}: {e}", exact_string(alpha)),
            )
        })?;
        root_claims.push(hp.to_claim(&comp.name));
        out.push(hp.count);
    }
    Ok(out)
}

/// The anchor: every component's count at `base` (recorded in `comps`); their weighted sum.
fn anchor_counts(
    model: &Model,
    base: &Rational,
    comps: &mut [WindowComponent],
    root_claims: &mut Vec<RootCountClaim>,
) -> Result<u64, WindowsError> {
    let counts = counts_at(model, base, root_claims)?;
    let mut total = 0u64;
    for (c, k) in comps.iter_mut().zip(counts) {
        c.base_count = k;
        total += c.weight * k;
    }
    Ok(total)
}

/// The windows from the anchor count, changed at each critical α.
fn propagate(
    crit: &[CriticalAlpha],
    anchor: u64,
    alpha_max: &Rational,
) -> Result<Vec<Window>, WindowsError> {
    let mut k = anchor as i64;
    let mut from = "0".to_string();
    let mut out = Vec::new();
    for c in crit {
        out.push(Window {
            alpha: [from, c.alpha[0].clone()],
            unstable_roots: k as u64,
        });
        k += c.change;
        if k < 0 {
            return Err(WindowsError::NotCertified(format!(
                "the count would become negative after {} (inconsistent crossings)",
                label(c)
            )));
        }
        from = c.alpha[1].clone();
    }
    out.push(Window {
        alpha: [from, exact_string(alpha_max)],
        unstable_roots: k as u64,
    });
    Ok(out)
}

/// A short decimal strictly inside the window `[from, to]` (its midpoint, rounded).
fn inside(w: &Window) -> Result<Option<Rational>, WindowsError> {
    let (a, b) = (rat(&w.alpha[0])?, rat(&w.alpha[1])?);
    if a >= b {
        return Ok(None);
    }
    let mid = Rational::from(&a + &b) / 2u32;
    for d in [3u32, 6, 12, 24] {
        let m = rat(&hopfcert_interval::rational_decimal(
            &mid,
            d,
            rug::float::Round::Nearest,
        ))?;
        if a < m && m < b && m > 0 {
            return Ok(Some(m));
        }
    }
    Ok(None)
}

/// Direct counts in the first, a middle and the last window; each must equal the propagated
/// count (a mismatch would mean a bug, and is reported as not certified).
fn cross_check(
    model: &Model,
    comps: &[WindowComponent],
    windows: &[Window],
    root_claims: &mut Vec<RootCountClaim>,
) -> Result<Vec<WindowCheck>, WindowsError> {
    let mut picks = vec![0, windows.len() / 2, windows.len() - 1];
    picks.dedup();
    picks.truncate(CHECKED_WINDOWS);
    let mut out = Vec::new();
    for i in picks {
        let Some(a) = inside(&windows[i])? else {
            continue;
        };
        let counts = counts_at(model, &a, root_claims)?;
        let total: u64 = comps.iter().zip(&counts).map(|(c, k)| c.weight * k).sum();
        if total != windows[i].unstable_roots {
            return Err(WindowsError::NotCertified(format!(
                "window {i}: a direct count gives {total}, the propagation {}",
                windows[i].unstable_roots
            )));
        }
        out.push(WindowCheck {
            window: i,
            alpha: exact_string(&a),
            unstable_roots: total,
        });
    }
    Ok(out)
}
