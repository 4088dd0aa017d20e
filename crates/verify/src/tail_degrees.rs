//! The degree along a proven tail (see `certificate::global::TailDegrees`): the α-range of the
//! tail points, the zero-mode signs over it, the exclusion of other components' roots at the
//! tail points, and the tail degree claims. Re-derived from the tail claim's root boxes (already
//! re-checked by `tail::check_tail`), uniformly in ε ∈ [0, eps_max]; no search.
//!
//! The prover (`hopfcert::workflow::global`) calls the same functions to fill the record, so
//! what it writes is exactly what this checker accepts.

use inari::Interval;
use rug::Rational;

use super::tail::{ivb, on_box};
use super::Context;
use hopfcert_certificate::global::{tail_crossing, TailDegrees};
use hopfcert_certificate::tail::{TailBoxProof, TailClaim};
use hopfcert_certificate::{parse_dec_point, parse_f64_endpoint};
use hopfcert_charfn::axis_series::{
    delay_gcd, on_axis, tail_functions, AxisSeries, CompiledScaled,
};
use hopfcert_charfn::CharFn;
use hopfcert_degree::classify::SymmetricSystem;
use hopfcert_degree::invariant::{zero_mode_sign, zero_mode_sign_beyond};
use hopfcert_model::{Component, Model};

/// How often a θ-box is halved when an enclosure over the whole box is too wide.
const DEPTH: u32 = 6;

fn scaled(s: &AxisSeries, what: &str) -> Result<(i32, CompiledScaled<Interval>), String> {
    let sc = s
        .scaled()
        .ok_or_else(|| format!("{what} vanishes identically"))?;
    Ok((sc.top, sc.compile::<Interval>(53)))
}

fn split(model: &Model, comp: &Component) -> Result<(CharFn, CharFn), String> {
    model
        .charfn(comp)
        .split_affine()
        .ok_or_else(|| format!("component {}: P is not affine in α", comp.name))
}

/// The root boxes `[lo, hi]` of a tail claim and `[0, eps_max]` (outward).
fn root_boxes(claim: &TailClaim) -> Result<(Vec<(f64, f64)>, Interval), String> {
    let eps = parse_dec_point(&claim.eps_max).map_err(|e| format!("eps_max: {e}"))?;
    let e = ivb(0.0, hopfcert_interval::rat_up(&eps));
    let mut out = Vec::new();
    for b in &claim.boxes {
        if let TailBoxProof::Root { .. } = b.proof {
            out.push((parse_f64_endpoint(&b.lo)?, parse_f64_endpoint(&b.hi)?));
        }
    }
    Ok((out, e))
}

/// The hull of `f` over `[lo, hi]`, halving up to `depth` times where `ok` fails on a piece;
/// `None` if some piece stays undecided.
fn hull_on(
    lo: f64,
    hi: f64,
    depth: u32,
    f: &dyn Fn(Interval) -> Interval,
    ok: &dyn Fn(&Interval) -> bool,
) -> Option<Interval> {
    let v = f(ivb(lo, hi));
    if ok(&v) {
        return Some(v);
    }
    let m = 0.5 * (lo + hi);
    if depth == 0 || m <= lo || m >= hi {
        return None;
    }
    let a = hull_on(lo, m, depth - 1, f, ok)?;
    let b = hull_on(m, hi, depth - 1, f, ok)?;
    Some(a.convex_hull(b))
}

/// Exact bounds on α over every tail point of `claim`: `(floor, ceiling)`, `ceiling = None` when
/// α is unbounded along the tail. From `α = −a/|R|² = s(θ, ε)·β^k` (a = Re QR̄, both scaled by
/// their leading powers of β, k the difference of the powers) enclosed on every root box
/// uniformly in ε ∈ [0, eps_max], and β > from_beta. `Err` if |R|² or s is not bounded away
/// from 0 on a box.
pub fn tail_alpha_range(
    claim: &TailClaim,
    model: &Model,
) -> Result<(Rational, Option<Rational>), String> {
    let comp = model
        .component(&claim.component)
        .map_err(|e| e.to_string())?;
    let (q, r) = split(model, comp)?;
    let tf = tail_functions(&q, &r).ok_or("a delay ranges over an interval")?;
    let (rv, _) = on_axis(&r).ok_or("a delay ranges over an interval")?;
    let (ta, a) = scaled(&tf.a, "Re(Q·conj R)")?;
    let (tn, n) = scaled(&rv.mul(&rv.conj()).re_part(), "|R|²")?;
    let k = ta - tn;
    let (boxes, e) = root_boxes(claim)?;
    if boxes.is_empty() {
        return Err(format!(
            "component {}: the tail has no root box",
            claim.component
        ));
    }
    let s_of = |th: Interval| {
        let nv = n.eval(&th, &e).re;
        // |R|² scaled must be bounded away from 0 (an empty or NaN enclosure proves nothing)
        if nv.is_empty() || nv.inf().is_nan() || nv.inf() <= 0.0 {
            return Interval::ENTIRE;
        }
        -(a.eval(&th, &e).re) / nv
    };
    let positive = |v: &Interval| v.inf() > 0.0 && v.sup().is_finite();
    let mut hull: Option<Interval> = None;
    for (lo, hi) in boxes {
        let v = hull_on(lo, hi, DEPTH, &s_of, &positive).ok_or_else(|| {
            format!(
                "component {}: α/β^{k} is not enclosed away from 0 on the root box [{lo}, {hi}]",
                claim.component
            )
        })?;
        hull = Some(hull.map_or(v, |h| h.convex_hull(v)));
    }
    let s = hull.ok_or("no root box")?;
    let from = parse_dec_point(&claim.from_beta).map_err(|e| format!("from_beta: {e}"))?;
    let pow = |x: &Rational| -> Rational {
        let mut p = Rational::from(1);
        for _ in 0..k.unsigned_abs() {
            p *= x;
        }
        if k < 0 {
            p.recip()
        } else {
            p
        }
    };
    let lo = Rational::from_f64(s.inf()).ok_or("α/β^k: no lower bound")?;
    let hi = Rational::from_f64(s.sup()).ok_or("α/β^k: no upper bound")?;
    Ok(match k {
        k if k > 0 => (lo * pow(&from), None),
        0 => (lo, Some(hi)),
        _ => (Rational::new(), Some(hi * pow(&from))),
    })
}

/// Proves that no other component of `model` has a root at iβ at the α of a tail point of
/// `claim` (β > from_beta): `Q_i R_j − Q_j R_i ≠ 0` on every root box uniformly in ε (at a common
/// root both `Q + αR` vanish with one real α). `Err` naming the component and box otherwise.
pub fn tail_cross_exclusion(claim: &TailClaim, model: &Model) -> Result<(), String> {
    let comp = model
        .component(&claim.component)
        .map_err(|e| e.to_string())?;
    let (qj, rj) = split(model, comp)?;
    let unit = delay_gcd(&model.charfn(comp)).ok_or("no delay")?;
    let (qjv, _) = on_axis(&qj).ok_or("a delay ranges over an interval")?;
    let (rjv, _) = on_axis(&rj).ok_or("a delay ranges over an interval")?;
    let (boxes, e) = root_boxes(claim)?;
    for other in model.components.iter().filter(|c| c.name != comp.name) {
        let p = model.charfn(other);
        if let Some(u) = delay_gcd(&p) {
            let ratio = Rational::from(&u / &unit);
            if !ratio.is_integer() {
                return Err(format!(
                    "component {}: its delays are not multiples of {}'s delay unit",
                    other.name, comp.name
                ));
            }
        }
        let (qi, ri) = split(model, other)?;
        let (qiv, _) = on_axis(&qi).ok_or("a delay ranges over an interval")?;
        let (riv, _) = on_axis(&ri).ok_or("a delay ranges over an interval")?;
        let x = qiv.mul(&rjv).sub(&qjv.mul(&riv));
        let (_, xf) = scaled(
            &x,
            &format!("Q_{0} R_{1} − Q_{1} R_{0}", other.name, comp.name),
        )?;
        let nonzero = |th: Interval| {
            let v = xf.eval(&th, &e);
            !(v.re.contains(0.0) && v.im.contains(0.0))
        };
        for &(lo, hi) in &boxes {
            if !on_box(lo, hi, DEPTH, &nonzero) {
                return Err(format!(
                    "component {}: a root of {} at the α of a tail point in [{lo}, {hi}] \
                     (mod T) is not excluded",
                    comp.name, other.name
                ));
            }
        }
    }
    Ok(())
}

/// The zero-mode sign of every component is the same on the whole α-range of the tail
/// ([floor, ceiling], or [floor, ∞) when `ceiling` is `None`); `Err` naming a component
/// where it is not proven.
pub fn check_zero_modes(
    model: &Model,
    floor: &Rational,
    ceiling: Option<&Rational>,
) -> Result<(), String> {
    use hopfcert_certificate::degree::ZeroModeSign;
    for c in &model.components {
        let f = model.charfn(c);
        let s = match ceiling {
            Some(h) => zero_mode_sign(&f, floor, h),
            None => zero_mode_sign_beyond(&f, floor),
        };
        if s == ZeroModeSign::Unknown {
            return Err(format!(
                "component {}: the zero-mode sign P(α, 0) is not constant over the tail's α-range",
                c.name
            ));
        }
    }
    Ok(())
}

/// The tail claim of `component` in the certificate (a second one is an error of the document,
/// reported by [`crate::index::Index::build`]).
pub fn tail_claim<'a>(ctx: &Context<'a>, component: &str) -> Result<&'a TailClaim, String> {
    ctx.index
        .tail(component)
        .ok_or(format!("{component}: no tail claim"))
}

/// Re-checks one component's tail degrees: the recorded α-range is implied by the computed
/// one, the zero-mode signs are constant over it, other components are excluded, and the
/// degree claims are one per crossing sign of the tail, each re-checked exactly.
pub fn check_tail_degrees(
    td: &TailDegrees,
    ctx: &Context,
    sys: &SymmetricSystem,
) -> Result<(), String> {
    let claim = tail_claim(ctx, &td.component)?;
    let (floor, ceiling) = tail_alpha_range(claim, ctx.model)?;
    let rec_floor = parse_dec_point(&td.alpha_floor).map_err(|e| format!("alpha_floor: {e}"))?;
    if rec_floor > floor || rec_floor < 0 {
        return Err(format!(
            "{}: alpha_floor is not a lower bound of α over the tail",
            td.component
        ));
    }
    let rec_ceiling = match (&td.alpha_ceiling, &ceiling) {
        (None, None) => None,
        (Some(s), Some(c)) => {
            let q = parse_dec_point(s).map_err(|e| format!("alpha_ceiling: {e}"))?;
            if q < *c {
                return Err(format!(
                    "{}: alpha_ceiling is below α over the tail",
                    td.component
                ));
            }
            Some(q)
        }
        _ => {
            return Err(format!(
                "{}: alpha_ceiling does not match the tail's α-range",
                td.component
            ))
        }
    };
    check_zero_modes(ctx.model, &rec_floor, rec_ceiling.as_ref())?;
    tail_cross_exclusion(claim, ctx.model)?;
    check_degrees(td, claim, ctx, sys)
}

fn check_degrees(
    td: &TailDegrees,
    claim: &TailClaim,
    ctx: &Context,
    sys: &SymmetricSystem,
) -> Result<(), String> {
    let m = ctx
        .model
        .component(&td.component)
        .map_err(|e| e.to_string())?
        .multiplicity as i64;
    let alpha = [
        td.alpha_floor.clone(),
        td.alpha_ceiling.clone().unwrap_or(td.alpha_floor.clone()),
    ];
    let mut want: Vec<i64> = claim.signs.iter().map(|s| -i64::from(*s) * m).collect();
    want.sort_unstable();
    want.dedup();
    let mut got = Vec::new();
    for d in &td.degrees {
        let name = format!("{} tail degree", td.component);
        if d.component != td.component || d.n != 0 || d.alpha != alpha || d.resonance.is_some() {
            return Err(format!(
                "{name}: component, n = 0, alpha or resonance record wrong"
            ));
        }
        let others = d
            .components
            .iter()
            .filter(|c| !c.crossings.is_empty())
            .count();
        let own = d.components.iter().find(|c| c.component == d.component);
        if others != 1 || own.is_none_or(|c| c.crossings.len() != 1) {
            return Err(format!(
                "{name}: crossings other than one mode-1 crossing on the component"
            ));
        }
        got.push(tail_crossing(d).ok_or(format!("{name}: no mode-1 crossing"))?);
        hopfcert_degree::claim::check_claim_in(sys, ctx.model, d)
            .map_err(|e| format!("{name}: {e}"))?;
    }
    got.sort_unstable();
    if got != want {
        return Err(format!(
            "{}: tail degree crossings {got:?}, the tail's signs give {want:?}",
            td.component
        ));
    }
    Ok(())
}
