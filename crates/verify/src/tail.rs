//! Re-checking a tail claim (see `certificate::tail`) from its recorded boxes, without search.
//!
//! The functions Ĝ, L, ∂θĜ, Â, D̂, Q̂ are rebuilt exactly from the model's characteristic function
//! (`charfn::axis_series`), each box's proof is re-run by interval evaluation on
//! `[lo, hi] × [0, eps_max]`, and the junction with the head (the completeness claim up to
//! `from_beta`), the counts, signs and crossing numbers are re-derived. Independent of `spectrum`.

use inari::Interval;
use rug::Rational;

use super::Context;
use hopfcert_certificate::tail::{TailBoxProof, TailClaim};
use hopfcert_certificate::{parse_dec, parse_dec_point, parse_f64_endpoint};
use hopfcert_charfn::axis_series::{delay_gcd, tail_functions, CompiledScaled};
use hopfcert_charfn::{CharFn, Kernel};
use hopfcert_interval::RealScalar;

fn iv(x: f64) -> Interval {
    <Interval as RealScalar>::from_f64(x, 53)
}
pub(crate) fn ivb(a: f64, b: f64) -> Interval {
    <Interval as RealScalar>::from_f64_bounds(a, b, 53)
}
fn sign(x: &Interval) -> Option<i8> {
    RealScalar::sign(x)
}

struct Fns {
    g: CompiledScaled<Interval>,
    g_theta: CompiledScaled<Interval>,
    line: CompiledScaled<Interval>,
    a: CompiledScaled<Interval>,
    d: CompiledScaled<Interval>,
    q: CompiledScaled<Interval>,
    /// every term of R has the kernel (1 − e^{−λτ})/λ with this one τ
    r_zero_tau: Option<Rational>,
}

fn build(p: &CharFn) -> Result<(Fns, Rational), String> {
    let (q, r) = p
        .split_affine()
        .ok_or("P is not affine in α; a tail claim cannot hold")?;
    if r.terms.is_empty() {
        return Err("P does not depend on α".into());
    }
    let unit = delay_gcd(p).ok_or("P has no delay")?;
    let tf = tail_functions(&q, &r).ok_or("a delay ranges over an interval")?;
    let sc = |s: &hopfcert_charfn::axis_series::AxisSeries| {
        s.scaled()
            .ok_or_else(|| "a tail function vanishes identically".to_string())
    };
    let g = sc(&tf.g)?;
    let c = |s: &hopfcert_charfn::axis_series::Scaled| s.compile::<Interval>(53);
    let mut taus = r.terms.iter().map(|t| match &t.kernel {
        Kernel::Phi { tau } if *tau > 0 => Some(tau.clone()),
        _ => None,
    });
    let first = taus.next().flatten();
    let r_zero_tau = first.filter(|t0| {
        r.terms
            .iter()
            .all(|t| matches!(&t.kernel, Kernel::Phi { tau } if tau == t0))
    });
    Ok((
        Fns {
            g_theta: c(&g.d_theta()),
            line: c(&g.line_derivative()),
            g: c(&g),
            a: c(&sc(&tf.a)?),
            d: c(&sc(&tf.d)?),
            q: c(&sc(&tf.q)?),
            r_zero_tau,
        },
        unit,
    ))
}

impl Fns {
    /// Ĝ on the box: natural enclosure ∩ mean-value form.
    fn g_range(&self, th: Interval, e: Interval) -> Interval {
        let nat = self.g.eval(&th, &e).re;
        let m = iv(th.mid());
        let mv = self.g.eval(&m, &e).re + self.g_theta.eval(&th, &e).re * (th - m);
        RealScalar::intersect(&nat, &mv).unwrap_or(mv)
    }
}

/// `true` iff `pred` holds on `[lo, hi]` or (up to `depth` halvings) on both halves.
pub(crate) fn on_box(lo: f64, hi: f64, depth: u32, pred: &dyn Fn(Interval) -> bool) -> bool {
    if pred(ivb(lo, hi)) {
        return true;
    }
    let m = 0.5 * (lo + hi);
    depth > 0
        && m > lo
        && m < hi
        && on_box(lo, m, depth - 1, pred)
        && on_box(m, hi, depth - 1, pred)
}

const DEPTH: u32 = 4;

/// Re-checks a tail claim (every box, the junction with the head, counts and signs).
pub fn check_tail(claim: &TailClaim, ctx: &Context) -> Result<(), String> {
    let comp = ctx
        .model
        .component(&claim.component)
        .map_err(|e| e.to_string())?;
    let p = ctx.model.charfn(comp);
    let (f, unit) = build(&p)?;
    let period = check_unit_period(claim, &unit)?;
    let (eps_q, from_q) = check_eps_from(claim)?;
    let bc = BoxCheck {
        f: &f,
        e: ivb(0.0, hopfcert_interval::rat_up(&eps_q)),
        z: iv(0.0),
    };
    let ts = parse_f64_endpoint(&claim.theta_start)?;
    let (roots, bounds) = bc.check_boxes(claim, ts)?;
    check_last_box(claim, &bounds, ts, period)?;
    check_counts(claim, roots.len())?;
    bc.check_roots(claim, &roots, period)?;
    check_crossings(claim, comp, roots.len())?;
    check_junction(claim, ctx, &from_q, ts, period, &bounds)
}

/// A root box's `(l, sign, limit root)`.
type RootBox = (usize, i8, Interval);
/// A box's `(lo, hi, is a root box)`.
type Bound = (f64, f64, bool);

/// Checks `delay_unit` is the delays' unit and `period` encloses 2π/delay_unit; returns the period.
fn check_unit_period(claim: &TailClaim, unit: &Rational) -> Result<Interval, String> {
    let rec_unit = hopfcert_model::number::parse_exact(&claim.delay_unit)
        .map_err(|e| format!("delay_unit: {e}"))?;
    if rec_unit != *unit {
        return Err(format!(
            "delay_unit {} is not the delays' unit {}",
            claim.delay_unit,
            hopfcert_model::exact_string(unit)
        ));
    }
    let period = Interval::PI * iv(2.0) / <Interval as RealScalar>::from_rational(unit, 53);
    let prec_period: Interval = parse_dec(&claim.period, 53).map_err(|e| format!("period: {e}"))?;
    if !period.subset(prec_period) {
        return Err("period does not enclose 2π/delay_unit".into());
    }
    Ok(period)
}

/// Checks ε₀ > 0 and `from_beta · ε₀ ≥ 1`; returns `(ε₀, from_beta)` exactly.
fn check_eps_from(claim: &TailClaim) -> Result<(Rational, Rational), String> {
    let eps_q = parse_dec_point(&claim.eps_max).map_err(|e| format!("eps_max: {e}"))?;
    if eps_q <= 0 {
        return Err("eps_max must be positive".into());
    }
    let from_q = parse_dec_point(&claim.from_beta).map_err(|e| format!("from_beta: {e}"))?;
    if Rational::from(&from_q * &eps_q) < 1 {
        return Err("from_beta · eps_max < 1: the tail proof does not reach from_beta".into());
    }
    Ok((eps_q, from_q))
}

/// The functions and the ε-ranges (`[0, ε₀]` and `{0}`) the boxes' proofs are re-run on.
struct BoxCheck<'a> {
    f: &'a Fns,
    e: Interval,
    z: Interval,
}

impl BoxCheck<'_> {
    /// Checks the boxes are contiguous from θ_start and re-runs each proof; returns the root
    /// boxes and every box's bounds.
    fn check_boxes(
        &self,
        claim: &TailClaim,
        ts: f64,
    ) -> Result<(Vec<RootBox>, Vec<Bound>), String> {
        if claim.boxes.is_empty() {
            return Err("no boxes".into());
        }
        let mut prev = ts;
        let mut roots: Vec<RootBox> = Vec::new();
        let mut bounds: Vec<Bound> = Vec::with_capacity(claim.boxes.len());
        for (i, b) in claim.boxes.iter().enumerate() {
            let where_ = || format!("box {} [{}, {}]", i + 1, b.lo, b.hi);
            let lo = parse_f64_endpoint(&b.lo).map_err(|e| format!("{}: {e}", where_()))?;
            let hi = parse_f64_endpoint(&b.hi).map_err(|e| format!("{}: {e}", where_()))?;
            if lo != prev {
                return Err(format!("{}: gap or overlap", where_()));
            }
            if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
                return Err(format!("{}: empty or reversed", where_()));
            }
            prev = hi;
            let fail = |s: &str| format!("{}: {s}", where_());
            if let Some(r) = self.check_box(&b.proof, lo, hi, &fail)? {
                roots.push(r);
            }
            bounds.push((lo, hi, matches!(b.proof, TailBoxProof::Root { .. })));
        }
        Ok((roots, bounds))
    }

    /// Re-runs one box's proof on `[lo, hi] × [0, ε₀]`; `Some` with the root for a root box.
    fn check_box(
        &self,
        proof: &TailBoxProof,
        lo: f64,
        hi: f64,
        fail: &dyn Fn(&str) -> String,
    ) -> Result<Option<RootBox>, String> {
        let (f, e) = (self.f, self.e);
        let th = ivb(lo, hi);
        match proof {
            TailBoxProof::Exclude => {
                if !on_box(lo, hi, DEPTH, &|t| !f.g_range(t, e).contains_zero()) {
                    return Err(fail("Ĝ may vanish"));
                }
            }
            TailBoxProof::AlphaNegative => {
                if !on_box(lo, hi, DEPTH, &|t| sign(&f.a.eval(&t, &e).re) == Some(1)) {
                    return Err(fail("Â > 0 is not proven"));
                }
            }
            TailBoxProof::RZero { j } => {
                let tau = f
                    .r_zero_tau
                    .as_ref()
                    .ok_or("R is not of the form Σ c λ^m (1 − e^{−λτ})/λ with one τ")?;
                if j.unsigned_abs() > (1u64 << 40) {
                    return Err(fail("j out of range"));
                }
                let t0 = Interval::PI * iv(2.0) * iv(*j as f64)
                    / <Interval as RealScalar>::from_rational(tau, 53);
                if !RealScalar::interior(&t0, &th) {
                    return Err(fail("2πj/τ is not inside the box"));
                }
                if !on_box(lo, hi, DEPTH, &|t| sign(&f.line.eval(&t, &e).re).is_some()) {
                    return Err(fail("L may vanish"));
                }
                if f.q.eval(&t0, &e).contains_zero() {
                    return Err(fail("Q̂ may vanish at the zero of R"));
                }
            }
            TailBoxProof::Root {
                l,
                sign: s,
                limit_root,
            } => {
                let r = self.check_root_box(lo, hi, *s, limit_root, fail)?;
                return Ok(Some((*l, *s, r)));
            }
        }
        Ok(None)
    }

    /// Re-runs a root box's proof (L and ∂θĜ of one sign, Ĝ changes sign, α > 0, D̂ of the
    /// recorded sign, a limit root inside); returns the limit root's enclosure.
    fn check_root_box(
        &self,
        lo: f64,
        hi: f64,
        s: i8,
        limit_root: &[String; 2],
        fail: &dyn Fn(&str) -> String,
    ) -> Result<Interval, String> {
        let (f, e, z) = (self.f, self.e, self.z);
        let th = ivb(lo, hi);
        let sl = sign(&f.line.eval(&th, &e).re);
        if sl.is_none() || !on_box(lo, hi, DEPTH, &|t| sign(&f.line.eval(&t, &e).re) == sl) {
            return Err(fail("L may vanish"));
        }
        let sg = sign(&f.g_theta.eval(&th, &e).re);
        if sg.is_none() || !on_box(lo, hi, DEPTH, &|t| sign(&f.g_theta.eval(&t, &e).re) == sg) {
            return Err(fail("∂θĜ may vanish"));
        }
        let (sa, sb) = (
            sign(&f.g.eval(&iv(lo), &e).re),
            sign(&f.g.eval(&iv(hi), &e).re),
        );
        if sa.is_none() || sb.is_none() || sa != sb.map(|x| -x) {
            return Err(fail("Ĝ has no strict sign change across the box"));
        }
        if !on_box(lo, hi, DEPTH, &|t| sign(&f.a.eval(&t, &e).re) == Some(-1)) {
            return Err(fail("Â < 0 (α > 0) is not proven"));
        }
        if !on_box(lo, hi, DEPTH, &|t| sign(&f.d.eval(&t, &e).re) == Some(s)) {
            return Err(fail(
                "the crossing expression D̂ does not have the recorded sign",
            ));
        }
        let rl = parse_f64_endpoint(&limit_root[0])?;
        let rh = parse_f64_endpoint(&limit_root[1])?;
        if !(lo <= rl && rl < rh && rh <= hi) {
            return Err(fail("limit_root is not inside the box"));
        }
        let (ga, gb) = (
            sign(&f.g.eval(&iv(rl), &z).re),
            sign(&f.g.eval(&iv(rh), &z).re),
        );
        if ga.is_none() || gb.is_none() || ga != gb.map(|x| -x) {
            return Err(fail("Ĝ(·, 0) has no strict sign change across limit_root"));
        }
        Ok(ivb(rl, rh))
    }

    /// Checks each root box against `limit_roots`, `signs` and `upsilon` at its index l.
    fn check_roots(
        &self,
        claim: &TailClaim,
        roots: &[RootBox],
        period: Interval,
    ) -> Result<(), String> {
        let pcount = roots.len();
        let mut seen = vec![false; pcount];
        for (l, s, r) in roots {
            if *l >= pcount || seen[*l] {
                return Err(format!("root index l = {l} is out of range or repeated"));
            }
            seen[*l] = true;
            let rec: Interval =
                parse_dec(&claim.limit_roots[*l], 53).map_err(|e| format!("limit_roots: {e}"))?;
            let reduced = if r.inf() >= 0.0 {
                *r
            } else if r.sup() < 0.0 {
                *r + period
            } else {
                return Err("a limit root straddles θ = 0".into());
            };
            if !reduced.subset(rec) {
                return Err(format!(
                    "limit_roots[{l}] does not enclose the box's limit root"
                ));
            }
            if rec.inf() < 0.0 || rec.sup() >= period.inf() || rec.sup().is_nan() {
                return Err(format!("limit_roots[{l}] is not in [0, T)"));
            }
            if claim.signs[*l] != *s {
                return Err(format!("signs[{l}] differs from its box"));
            }
            let ups: Interval = parse_dec(claim.upsilon.get(*l).ok_or("upsilon is too short")?, 53)
                .map_err(|e| format!("upsilon: {e}"))?;
            let own = self.f.d.eval(r, &self.z).re;
            if !own.subset(ups) || sign(&ups) != Some(*s) {
                return Err(format!(
                    "upsilon[{l}] does not enclose D̂(θ̃_l, 0) with the sign signs[{l}]"
                ));
            }
        }
        Ok(())
    }
}

/// Checks the last box holds θ_start + T in its interior and has no critical point.
fn check_last_box(
    claim: &TailClaim,
    bounds: &[Bound],
    ts: f64,
    period: Interval,
) -> Result<(), String> {
    let end = iv(ts) + period;
    let n_boxes = claim.boxes.len();
    let (llo, lhi, _) = bounds[n_boxes - 1];
    if !RealScalar::interior(&end, &ivb(llo, lhi)) {
        return Err("the last box does not hold θ_start + T in its interior".into());
    }
    if !matches!(
        claim.boxes[n_boxes - 1].proof,
        TailBoxProof::Exclude | TailBoxProof::AlphaNegative
    ) {
        return Err("the last box must be exclude or alpha_negative".into());
    }
    Ok(())
}

/// Checks the per-root lists all have one entry per root box.
fn check_counts(claim: &TailClaim, pcount: usize) -> Result<(), String> {
    if claim.points_per_period != pcount
        || claim.limit_roots.len() != pcount
        || claim.signs.len() != pcount
        || claim.crossing_numbers.len() != pcount
        || claim.upsilon.len() != pcount
    {
        return Err(format!(
            "the boxes hold {pcount} root boxes; points_per_period, limit_roots, signs or \
             crossing_numbers disagree"
        ));
    }
    Ok(())
}

/// Checks the limit roots increase, the multiplicity, the crossing numbers and their sum.
fn check_crossings(
    claim: &TailClaim,
    comp: &hopfcert_model::Component,
    pcount: usize,
) -> Result<(), String> {
    for l in 1..pcount {
        let a: Interval = parse_dec(&claim.limit_roots[l - 1], 53)?;
        let b: Interval = parse_dec(&claim.limit_roots[l], 53)?;
        if a.sup() >= b.inf() || a.sup().is_nan() {
            return Err("limit_roots are not increasing".into());
        }
    }
    if claim.multiplicity != comp.multiplicity {
        return Err("multiplicity differs from the model".into());
    }
    for l in 0..pcount {
        if claim.crossing_numbers[l] != -(claim.signs[l] as i64) * comp.multiplicity as i64 {
            return Err(format!("crossing_numbers[{l}] ≠ −signs[{l}]·m_j"));
        }
    }
    if claim.sum_per_period != claim.crossing_numbers.iter().sum::<i64>() {
        return Err("sum_per_period is not the sum of crossing_numbers".into());
    }
    Ok(())
}

/// Checks the junction with the head: its completeness claim ends at from_beta with head_count
/// points, and from_beta mod T lies inside a box without critical points.
fn check_junction(
    claim: &TailClaim,
    ctx: &Context,
    from_q: &Rational,
    ts: f64,
    period: Interval,
    bounds: &[Bound],
) -> Result<(), String> {
    let head = ctx
        .index
        .cover(&claim.component)
        .ok_or("no completeness claim for the head")?;
    if head.beta_max != claim.from_beta || head.count != claim.head_count {
        return Err(format!(
            "the head's completeness claim (up to {}, {} points) is not from_beta {} with \
             head_count {}",
            head.beta_max, head.count, claim.from_beta, claim.head_count
        ));
    }
    let bq = <Interval as RealScalar>::from_rational(from_q, 53);
    let kk = ((bq - iv(ts)) / period).floor();
    if kk.inf() != kk.sup() || !kk.inf().is_finite() {
        return Err("the period index of from_beta is not determined".into());
    }
    let theta_b = bq - period * kk;
    let inside = bounds
        .iter()
        .any(|(lo, hi, root)| !root && RealScalar::interior(&theta_b, &ivb(*lo, *hi)));
    if !inside {
        return Err("from_beta mod T is not inside a box without critical points".into());
    }
    Ok(())
}

/// The summary's `tail` entry against the tail claim: a certified entry must be the claim's own
/// entry with the head's signs from the critical-point claims.
pub fn check_tail_summary(ctx: &Context) -> Vec<String> {
    let Some(s) = ctx.cert.summary.spectrum() else {
        return Vec::new();
    };
    let mut errs: Vec<String> = s.tail.iter().flat_map(|e| check_entry(e, ctx)).collect();
    if let Some(list) = &s.tails {
        let got: Vec<&str> = list.iter().map(|e| e.component.as_str()).collect();
        errs.extend(in_model_order(ctx, &got, "tails").err());
        errs.extend(list.iter().flat_map(|e| check_entry(e, ctx)));
    }
    errs
}

/// One summary tail entry against the certificate's tail claim of its component.
fn check_entry(e: &hopfcert_certificate::tail::TailEntry, ctx: &Context) -> Vec<String> {
    use hopfcert_certificate::tail::TailEntry;
    let comp = &e.component;
    match (e.certified, ctx.index.tail(comp)) {
        (true, Some(t)) => {
            if t.head_count > ctx.index.len() {
                return vec![format!(
                    "tail ({comp}): head_count exceeds the number of claims"
                )];
            }
            // the head's signs (as `certificate::tail::head_signs`, through the index)
            let signs = (1..=t.head_count)
                .map(|n| {
                    let p = ctx.index.point(comp, n);
                    p.and_then(|p| p.crossing.as_ref()).map_or(0, |x| x.sign)
                })
                .collect();
            let want = TailEntry::of(t, signs);
            if *e != want {
                return vec![format!("tail ({comp}) differs from its claim")];
            }
            Vec::new()
        }
        (true, None) => vec![format!("tail ({comp}) has no tail claim")],
        (false, Some(_)) => vec![format!(
            "tail ({comp}): not certified, yet a tail claim is present"
        )],
        (false, None) => Vec::new(),
    }
}

/// `Ok` iff `got` names the model's components, each once, in model order (`what` for the message).
pub(crate) fn in_model_order(ctx: &Context, got: &[&str], what: &str) -> Result<(), String> {
    let names: Vec<&str> = ctx
        .model
        .components
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    if names == got {
        Ok(())
    } else {
        Err(format!(
            "{what} lists {got:?}, the model's components are {names:?}"
        ))
    }
}
