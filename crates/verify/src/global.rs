//! Re-checks a stability-windows claim: the composition of frequency bounds, complete critical
//! sets, ordered critical α, anchor counts and crossing changes (see
//! [`hopfcert_certificate::global::WindowsClaim`]). The counts themselves are `root_count`
//! claims of the same certificate, re-checked on their own.

use inari::Interval;
use rug::Rational;

use crate::critical::completeness_of;
use crate::Context;
use hopfcert_certificate::global::{CriticalAlpha, Window, WindowComponent, WindowsClaim};
use hopfcert_certificate::{parse_dec, parse_dec_point, Claim};
use hopfcert_charfn::{CharFn, RatInterval};
use hopfcert_interval::{CInterval, RealScalar};
use hopfcert_model::Component;

fn q(s: &str) -> Result<Rational, String> {
    parse_dec_point(s)
}

/// Re-checks `claim` against the model and the certificate's other claims; `Err` with the first
/// reason it does not hold.
pub fn check_windows(claim: &WindowsClaim, ctx: &Context) -> Result<(), String> {
    let amax = q(&claim.alpha_max)?;
    let base = q(&claim.base_alpha)?;
    if amax <= 0 || base < 0 || base >= amax {
        return Err("need 0 ≤ base_alpha < alpha_max".into());
    }
    if claim.components.len() != ctx.model.components.len() {
        return Err("the claim must list every component of the model once".into());
    }
    let mut expected = Vec::new();
    for comp in &ctx.model.components {
        let wc = claim
            .components
            .iter()
            .find(|c| c.component == comp.name)
            .ok_or(format!("component {} is missing", comp.name))?;
        expected.extend(component_alphas(ctx, comp, wc, &amax)?);
    }
    check_list(&claim.critical_alphas, &expected, &base, &amax)?;
    let anchor = anchor(ctx, &claim.components, &base)?;
    let want = windows_of(&claim.critical_alphas, anchor, &claim.alpha_max)?;
    if want != claim.windows {
        return Err("the windows do not follow from the anchor counts and the crossings".into());
    }
    check_direct_counts(ctx, claim)
}

/// One component: its weight, its frequency bound for α ∈ [0, alpha_max], completeness up to
/// it; returns the critical α it contributes (Hopf points with α ≤ alpha_max, the steady state).
fn component_alphas(
    ctx: &Context,
    comp: &Component,
    wc: &WindowComponent,
    amax: &Rational,
) -> Result<Vec<CriticalAlpha>, String> {
    let name = &comp.name;
    let w = (comp.dim as u64)
        .checked_mul(comp.multiplicity as u64)
        .ok_or("weight overflow")?;
    if wc.weight != w {
        return Err(format!(
            "{name}: weight {} is not dim · multiplicity = {w}",
            wc.weight
        ));
    }
    let p = ctx.model.charfn(comp);
    let b = hopfcert_model::number::parse_exact(&wc.frequency_bound)
        .map_err(|e| format!("{name}: frequency_bound: {e}"))?;
    if b <= 0 {
        return Err(format!("{name}: frequency_bound must be positive"));
    }
    let range = RatInterval::new(Rational::new(), amax.clone());
    let ai = crate::roots::alpha_interval(&range);
    let bi = <Interval as RealScalar>::from_rational(&b, 53);
    let margin = crate::roots::modulus_margin(&p, &ai, &Rational::new(), bi)
        .map_err(|e| format!("{name}: frequency bound: {e}"))?;
    if margin.is_nan() || margin <= 0.0 {
        return Err(format!(
            "{name}: the frequency bound {} is not proven for α ∈ [0, alpha_max]",
            wc.frequency_bound
        ));
    }
    let cover = completeness_of(ctx, name).ok_or(format!("{name}: no completeness claim"))?;
    if q(&cover.beta_max)? < b {
        return Err(format!(
            "{name}: the critical set is complete only up to {} < {}",
            cover.beta_max, wc.frequency_bound
        ));
    }
    let mut out = hopf_points(ctx, comp, w, cover.count, amax)?;
    out.extend(steady_state(comp, &p, w, amax)?);
    Ok(out)
}

/// The critical points 1..=count of `comp` whose α may be ≤ alpha_max, as expected entries.
fn hopf_points(
    ctx: &Context,
    comp: &Component,
    w: u64,
    count: usize,
    amax: &Rational,
) -> Result<Vec<CriticalAlpha>, String> {
    let name = &comp.name;
    let points: Vec<_> = ctx
        .cert
        .claims
        .iter()
        .filter_map(|c| match c {
            Claim::CriticalPoint(p) if p.component == *name => Some(p),
            _ => None,
        })
        .collect();
    let mut out = Vec::new();
    for n in 1..=count {
        let c = points
            .iter()
            .find(|p| p.n == n)
            .ok_or(format!("{name}: critical point {n} missing"))?;
        if q(&c.alpha[0])? > *amax {
            continue;
        }
        let x = c
            .crossing
            .as_ref()
            .ok_or(format!("{name} n={n}: no certified crossing"))?;
        let change = 2 * (w as i64) * i64::from(x.sign);
        out.push(CriticalAlpha {
            component: name.clone(),
            n: Some(n),
            alpha: c.alpha.clone(),
            beta: Some(c.beta.clone()),
            sign: x.sign,
            crossing_number: Some(x.crossing_number),
            change,
        });
    }
    Ok(out)
}

/// The steady state in (0, alpha_max], recomputed: its enclosure and the sign of the real
/// root's dλ/dα = −R(0)/P_λ(α_ss, 0). The recorded enclosure must contain the recomputed one.
fn steady_state(
    comp: &Component,
    p: &CharFn,
    w: u64,
    amax: &Rational,
) -> Result<Option<CriticalAlpha>, String> {
    let name = &comp.name;
    let (qf, rf) = p
        .split_affine()
        .ok_or(format!("{name}: P is not affine in α"))?;
    let z = CInterval::new(Interval::zero(53), Interval::zero(53));
    let a0 = Interval::zero(53);
    let q0 = qf.eval::<CInterval>(&a0, &z).re;
    let r0 = rf.eval::<CInterval>(&a0, &z).re;
    let am = <Interval as RealScalar>::from_rational(amax, 53);
    if r0.contains_zero() {
        if q0.contains_zero() || r0 != Interval::zero(53) {
            return Err(format!(
                "{name}: P(α, 0) may vanish (steady state undecided)"
            ));
        }
        return Ok(None);
    }
    let a = -(q0 / r0);
    if a.sup() <= 0.0 || a.inf() > am.sup() {
        return Ok(None);
    }
    if !(a.inf() > 0.0 && a.sup() < am.inf()) {
        return Err(format!(
            "{name}: the steady state may lie at 0 or at alpha_max"
        ));
    }
    let j = p.eval_jet::<CInterval>(&a, &z);
    let d = -(r0 / j.d_l.re);
    let sign = RealScalar::sign(&d).ok_or(format!("{name}: P_λ may vanish at the steady state"))?;
    Ok(Some(CriticalAlpha {
        component: name.clone(),
        n: None,
        alpha: hopfcert_certificate::dec_pair(&a, None),
        beta: None,
        sign,
        crossing_number: None,
        change: (w as i64) * i64::from(sign),
    }))
}

/// The claim's list is the expected set (steady states: the recorded α encloses the
/// recomputed one), ordered with disjoint enclosures strictly inside (base_alpha, alpha_max).
fn check_list(
    list: &[CriticalAlpha],
    expected: &[CriticalAlpha],
    base: &Rational,
    amax: &Rational,
) -> Result<(), String> {
    if list.len() != expected.len() {
        return Err(format!(
            "{} critical α listed, {} expected",
            list.len(),
            expected.len()
        ));
    }
    for c in list {
        let e = expected
            .iter()
            .find(|e| e.component == c.component && e.n == c.n)
            .ok_or(format!(
                "{} {:?}: not a critical α of the model",
                c.component, c.n
            ))?;
        let same = if c.n.is_some() {
            c == e
        } else {
            let rec: Interval = parse_dec(&c.alpha, 53)?;
            let own: Interval = parse_dec(&e.alpha, 53)?;
            own.subset(rec) && c.sign == e.sign && c.change == e.change && c.beta.is_none()
        };
        if !same {
            return Err(format!(
                "{} {:?}: differs from its critical point",
                c.component, c.n
            ));
        }
    }
    let mut prev = base.clone();
    for c in list {
        if q(&c.alpha[0])? <= prev {
            return Err(format!(
                "{} {:?}: the critical α are not strictly ordered and separated",
                c.component, c.n
            ));
        }
        prev = q(&c.alpha[1])?;
    }
    if prev >= *amax && !list.is_empty() {
        return Err("the last critical α enclosure reaches alpha_max".into());
    }
    Ok(())
}

/// The right-half-plane count of `comp` at the point α = `alpha` among the root-count claims.
fn rhp_count(ctx: &Context, comp: &str, alpha: &Rational) -> Option<u64> {
    ctx.index.root_counts(comp).iter().find_map(|r| {
        let here = q(&r.alpha[0]).ok().as_ref() == Some(alpha)
            && q(&r.alpha[1]).ok().as_ref() == Some(alpha)
            && q(&r.rect.re_min).ok() == Some(Rational::new())
            && r.half_plane_radius.is_some();
        here.then_some(r.count)
    })
}

/// Σ weight · count at `base`, each count a root-count claim equal to the recorded one.
fn anchor(ctx: &Context, comps: &[WindowComponent], base: &Rational) -> Result<u64, String> {
    let mut total = 0u64;
    for c in comps {
        let k = rhp_count(ctx, &c.component, base).ok_or(format!(
            "{}: no right-half-plane root count at base_alpha",
            c.component
        ))?;
        if k != c.base_count {
            return Err(format!(
                "{}: base_count differs from its root count",
                c.component
            ));
        }
        total = k
            .checked_mul(c.weight)
            .and_then(|x| total.checked_add(x))
            .ok_or("count overflow")?;
    }
    Ok(total)
}

/// The windows the anchor and the crossings imply.
fn windows_of(crit: &[CriticalAlpha], anchor: u64, alpha_max: &str) -> Result<Vec<Window>, String> {
    let mut k = i64::try_from(anchor).map_err(|_| "count overflow")?;
    let mut from = "0".to_string();
    let mut out = Vec::new();
    for c in crit {
        out.push(Window {
            alpha: [from, c.alpha[0].clone()],
            unstable_roots: k as u64,
        });
        k = k.checked_add(c.change).ok_or("count overflow")?;
        if k < 0 {
            return Err("the count becomes negative".into());
        }
        from = c.alpha[1].clone();
    }
    out.push(Window {
        alpha: [from, alpha_max.to_string()],
        unstable_roots: k as u64,
    });
    Ok(out)
}

/// Each direct count: strictly inside its window, Σ weight · count equal to the window's.
fn check_direct_counts(ctx: &Context, claim: &WindowsClaim) -> Result<(), String> {
    for ch in &claim.checks {
        let w = claim
            .windows
            .get(ch.window)
            .ok_or(format!("check of window {}: no such window", ch.window))?;
        let a = q(&ch.alpha)?;
        if !(q(&w.alpha[0])? < a && a < q(&w.alpha[1])?) {
            return Err(format!(
                "check of window {}: α outside the window",
                ch.window
            ));
        }
        let mut total = 0u64;
        for c in &claim.components {
            let k = rhp_count(ctx, &c.component, &a).ok_or(format!(
                "check of window {}: no count of {}",
                ch.window, c.component
            ))?;
            total = k
                .checked_mul(c.weight)
                .and_then(|x| total.checked_add(x))
                .ok_or("count overflow")?;
        }
        if total != ch.unstable_roots || total != w.unstable_roots {
            return Err(format!(
                "check of window {}: the direct count {total} differs",
                ch.window
            ));
        }
    }
    Ok(())
}

/// Re-derives a verdicts claim from the windows claim and the degree claims of the certificate
/// (each re-checked on its own, and tied to its critical point); with `tails`, also every
/// component's tail degrees (see [`crate::tail_degrees`]) and the verdicts over all points.
pub fn check_verdicts(
    claim: &hopfcert_certificate::global::VerdictsClaim,
    ctx: &Context,
    sys: &hopfcert_degree::classify::SymmetricSystem,
) -> Result<(), String> {
    use hopfcert_certificate::global::{derive_verdicts, GlobalInput};
    let windows = ctx
        .cert
        .claims
        .iter()
        .find_map(|c| match c {
            Claim::Windows(w) if w.alpha_max == claim.alpha_max => Some(w),
            _ => None,
        })
        .ok_or("no windows claim with the same alpha_max")?;
    let degree = |comp: &str, n: usize| ctx.index.degree(comp, n);
    let global = match &claim.tails {
        None => None,
        Some(tails) => Some(global_input(tails, ctx, sys)?),
    };
    let global: Option<GlobalInput> = global;
    let mut want = derive_verdicts(&windows.critical_alphas, degree, global.as_ref(), false)?;
    want.extend(derive_verdicts(
        &windows.critical_alphas,
        degree,
        global.as_ref(),
        true,
    )?);
    if want != claim.orbit_types {
        return Err("the orbit-type verdicts do not follow from the degree claims".into());
    }
    Ok(())
}

/// Checks every component's tail degrees (one entry per model component, in model order) and
/// returns the tail facts the verdicts over all points are derived from.
fn global_input<'a>(
    tails: &'a [hopfcert_certificate::global::TailDegrees],
    ctx: &Context<'a>,
    sys: &hopfcert_degree::classify::SymmetricSystem,
) -> Result<hopfcert_certificate::global::GlobalInput<'a>, String> {
    let got: Vec<&str> = tails.iter().map(|t| t.component.as_str()).collect();
    super::tail::in_model_order(ctx, &got, "the verdicts' tails")?;
    let mut components = Vec::new();
    for td in tails {
        crate::tail_degrees::check_tail_degrees(td, ctx, sys)?;
        let t = crate::tail_degrees::tail_claim(ctx, &td.component)?;
        components.push((td.component.as_str(), t.head_count, t.signs.as_slice()));
    }
    Ok(hopfcert_certificate::global::GlobalInput { components, tails })
}
