//! Re-checking the spectral claims: critical points (Krawczyk on the stored box, crossing sign),
//! completeness covers (each piece's test), and the composition of the stability claim.
//!
//! Deliberately independent of `spectrum`: the few formulas are written again here, small.

use inari::Interval;
use rug::Rational;

use super::Context;
use hopfcert_certificate::critical::{
    CompletenessClaim, CriticalPointClaim, PieceProof, StabilityClaim,
};
use hopfcert_certificate::{parse_dec, parse_dec_point, Claim};
use hopfcert_charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert_interval::{CInterval, CRect, ComplexScalar, MpInterval, RealScalar, RigorousReal};
use hopfcert_model::Component;

fn component<'a>(ctx: &'a Context, name: &str) -> Result<&'a Component, String> {
    ctx.model.component(name).map_err(|e| e.to_string())
}

// ---------------------------------------------------------------- Krawczyk (2×2 real system)

/// `Some(true)` iff `K(X) ⊂ int X` for `F(α, β) = (Re P, Im P)(α, iβ)` (X then holds exactly one
/// zero); `Some(false)` if not proven.
fn krawczyk_holds<R: RigorousReal>(p: &CharFn, alpha: &R, beta: &R) -> bool {
    type C<R> = CRect<R>;
    let prec = beta.prec().max(alpha.prec());
    let z = R::zero(prec);
    let (xa, xb) = (alpha.mid(), beta.mid());
    let f = p.eval::<C<R>>(&xa, &C::<R>::new(z.clone(), xb.clone()));
    let jet = p.eval_jet::<C<R>>(alpha, &C::<R>::new(z.clone(), beta.clone()));
    let (pa, pb) = (jet.d_a, jet.d_l.mul_i());
    let j = [[pa.re(), pb.re()], [pa.im(), pb.im()]];
    let (a, b, c, d) = (
        j[0][0].mid_f64(),
        j[0][1].mid_f64(),
        j[1][0].mid_f64(),
        j[1][1].mid_f64(),
    );
    let det = a * d - b * c;
    let y = [[d / det, -b / det], [-c / det, a / det]];
    if !det.is_finite() || det == 0.0 || !y.iter().flatten().all(|v| v.is_finite()) {
        return false;
    }
    let y = |i: usize, k: usize| R::from_f64(y[i][k], prec);
    let fv = [f.re(), f.im()];
    let dx = [alpha.clone() - xa.clone(), beta.clone() - xb.clone()];
    let x0 = [xa, xb];
    let xs = [alpha, beta];
    for i in 0..2 {
        let yf = y(i, 0) * fv[0].clone() + y(i, 1) * fv[1].clone();
        let mut k = x0[i].clone() - yf;
        for (col, dxc) in dx.iter().enumerate() {
            let yj = y(i, 0) * j[0][col].clone() + y(i, 1) * j[1][col].clone();
            let m = if i == col { R::one(prec) - yj } else { -yj };
            k = k + m * dxc.clone();
        }
        if !k.interior(xs[i]) {
            return false;
        }
    }
    true
}

/// Encloses `Re(−P_α/P_λ)` on the box; `None` if `P_λ` may vanish.
fn re_dlambda<R: RigorousReal>(p: &CharFn, alpha: &R, beta: &R) -> Option<R> {
    let prec = beta.prec();
    let jet = p.eval_jet::<CRect<R>>(alpha, &CRect::<R>::new(R::zero(prec), beta.clone()));
    (-jet.d_a).checked_div(&jet.d_l).map(|q| q.re())
}

fn check_point_at<R: RigorousReal>(
    claim: &CriticalPointClaim,
    p: &CharFn,
    comp: &Component,
    ctx: &Context,
) -> Result<(), String> {
    let prec = claim.precision_bits;
    let alpha: R = parse_dec(&claim.alpha, prec).map_err(|e| format!("alpha: {e}"))?;
    let beta: R = parse_dec(&claim.beta, prec).map_err(|e| format!("beta: {e}"))?;
    if alpha.sign() != Some(1) {
        return Err("the α-interval is not positive".into());
    }
    if beta.sign() != Some(1) {
        return Err("the β-interval is not positive".into());
    }
    if let Some(d) = claim.digits {
        if d > 10_000 {
            return Err(format!("digits {d} is unreasonable"));
        }
        if !(alpha.certified_to_digits(d) && beta.certified_to_digits(d)) {
            return Err(format!("the box is not certified to {d} digits"));
        }
    }
    if !krawczyk_holds(p, &alpha, &beta) {
        return Err("the Krawczyk test K(X) ⊂ int X fails on the stored box".into());
    }
    if let Some(x) = &claim.crossing {
        if x.multiplicity != comp.multiplicity {
            return Err(format!(
                "crossing: multiplicity {} recorded, the model says {}",
                x.multiplicity, comp.multiplicity
            ));
        }
        let re = re_dlambda(p, &alpha, &beta)
            .ok_or("crossing: P_λ may vanish on the box (multiple root)")?;
        let s = re
            .sign()
            .ok_or("crossing: the sign of Re dλ/dα is not determined")?;
        if s != x.sign {
            return Err(format!(
                "crossing: recorded sign {}, the box gives {s}",
                x.sign
            ));
        }
        let rec: R =
            parse_dec(&x.re_dlambda_dalpha, prec).map_err(|e| format!("re_dlambda_dalpha: {e}"))?;
        if !re.subset(&rec) {
            return Err(
                "crossing: the enclosure of Re dλ/dα is not inside the recorded interval".into(),
            );
        }
        let t = -(x.sign as i64) * comp.multiplicity as i64;
        if let Some(chk) = &x.root_count_check {
            check_root_counts(
                chk,
                &claim.component,
                comp.multiplicity,
                x.crossing_number,
                ctx,
            )?;
        }
        if x.crossing_number != t {
            return Err(format!(
                "crossing: recorded crossing number {}, but −sign·m_j = {t}",
                x.crossing_number
            ));
        }
    }
    Ok(())
}

/// The root-count cross-check: both counts are `root_count` claims of the certificate (each
/// re-checked on its own) and `(t₋ − t₊)·m_j` is the crossing number.
fn check_root_counts(
    chk: &hopfcert_certificate::critical::RootCountCheck,
    comp: &str,
    m: usize,
    t: i64,
    ctx: &Context,
) -> Result<(), String> {
    let find = |a: &str, n: u64| {
        ctx.cert.claims.iter().any(|c| match c {
            Claim::RootCount(r) => {
                r.component == comp
                    && r.alpha[0] == a
                    && r.alpha[1] == a
                    && r.rect == chk.rect
                    && r.count == n
                    && r.half_plane_radius.is_none()
            }
            _ => false,
        })
    };
    if !find(&chk.alpha_minus, chk.t_minus) || !find(&chk.alpha_plus, chk.t_plus) {
        return Err(
            "crossing: the root counts of the cross-check are not in the certificate".into(),
        );
    }
    let (am, ap) = (
        parse_dec_or_rational(&chk.alpha_minus)?,
        parse_dec_or_rational(&chk.alpha_plus)?,
    );
    if am >= ap {
        return Err("crossing: cross-check needs alpha_minus < alpha_plus".into());
    }
    if (chk.t_minus as i64 - chk.t_plus as i64) * m as i64 != t {
        return Err("crossing: the root counts disagree with the crossing number".into());
    }
    Ok(())
}

fn parse_dec_or_rational(s: &str) -> Result<Rational, String> {
    hopfcert_model::number::parse_exact(s).map_err(|e| e.to_string())
}

/// Re-checks a critical-point claim.
pub fn check_critical_point(claim: &CriticalPointClaim, ctx: &Context) -> Result<(), String> {
    let comp = component(ctx, &claim.component)?;
    let p = ctx.model.charfn(comp);
    if claim.n == 0 {
        return Err("n must be ≥ 1".into());
    }
    if claim.precision_bits <= 53 {
        if claim.precision_bits != 53 {
            return Err(format!("precision_bits {} < 53", claim.precision_bits));
        }
        check_point_at::<Interval>(claim, &p, comp, ctx)
    } else if claim.precision_bits > 20_000 {
        Err(format!(
            "precision_bits {} is unreasonable",
            claim.precision_bits
        ))
    } else {
        check_point_at::<MpInterval>(claim, &p, comp, ctx)
    }
}

// ---------------------------------------------------------------- completeness

struct Split {
    q: CharFn,
    r: CharFn,
    /// every term of R has kernel (1 − e^{−λτ})/λ with this τ
    r_phi_tau: Option<Rational>,
}

fn zero_coeff(c: &RatInterval) -> bool {
    c.lo == 0 && c.hi == 0
}

fn split(p: &CharFn) -> Option<Split> {
    let mut q = CharFn::default();
    let mut r = CharFn::default();
    for t in &p.terms {
        if t.coeff.iter().skip(2).any(|c| !zero_coeff(c)) {
            return None;
        }
        for (m, target) in [(0usize, &mut q), (1usize, &mut r)] {
            if let Some(c) = t.coeff.get(m).filter(|c| !zero_coeff(c)) {
                target.terms.push(Term {
                    coeff: vec![c.clone()],
                    power: t.power,
                    kernel: t.kernel.clone(),
                });
            }
        }
    }
    let taus: Vec<Option<&Rational>> = r
        .terms
        .iter()
        .map(|t| match &t.kernel {
            Kernel::Phi { tau } if *tau > 0 => Some(tau),
            _ => None,
        })
        .collect();
    let r_phi_tau = match taus.first() {
        Some(Some(t0)) if taus.iter().all(|t| *t == Some(*t0)) => Some((*t0).clone()),
        _ => None,
    };
    Some(Split { q, r, r_phi_tau })
}

/// `(g, g', Re(Q conj R), Q)` on `λ = iβ`, β ∈ `b`, with g, g' in centred form.
struct Axis {
    g: Interval,
    dg: Interval,
    re_qr: Interval,
    q: CInterval,
}

fn axis_raw(s: &Split, b: Interval) -> [CInterval; 6] {
    let lam = CInterval::new(Interval::zero(53), b);
    let z = Interval::zero(53);
    let jq = s.q.eval_jet::<CInterval>(&z, &lam);
    let jr = s.r.eval_jet::<CInterval>(&z, &lam);
    [jq.v, jq.d_l, jq.d_ll, jr.v, jr.d_l, jr.d_ll]
}

fn imc(a: &CInterval, b: &CInterval) -> Interval {
    a.im * b.re - a.re * b.im
}
fn rec(a: &CInterval, b: &CInterval) -> Interval {
    a.re * b.re + a.im * b.im
}

fn axis(s: &Split, lo: f64, hi: f64) -> Axis {
    let b = Interval::from_f64_bounds(lo, hi, 53);
    let mid = 0.5 * (lo + hi);
    let m = Interval::from_f64(mid, 53);
    let [q, q1, q2, r, r1, r2] = axis_raw(s, b);
    let [mq, mq1, _, mr, mr1, _] = axis_raw(s, m);
    let g_nat = imc(&q, &r);
    let dg_nat = rec(&q1, &r) - rec(&q, &r1);
    let ddg = -(imc(&q2, &r) - Interval::from_f64(2.0, 53) * imc(&q1, &r1) + imc(&q, &r2));
    let off = b - m;
    let g_mv = imc(&mq, &mr) + dg_nat * off;
    let dg_mv = (rec(&mq1, &mr) - rec(&mq, &mr1)) + ddg * off;
    Axis {
        g: RealScalar::intersect(&g_nat, &g_mv).unwrap_or(g_mv),
        dg: RealScalar::intersect(&dg_nat, &dg_mv).unwrap_or(dg_mv),
        re_qr: rec(&q, &r),
        q,
    }
}

/// How often a piece may be halved when its test fails on the whole piece.
const REFINE_DEPTH: u32 = 8;

/// `true` only if `pred` holds for the enclosures on `[lo, hi]`, or (recursively, `depth` more
/// times) on both halves: then the property holds on the whole piece.
fn proven_on(s: &Split, lo: f64, hi: f64, depth: u32, pred: &dyn Fn(&Axis) -> bool) -> bool {
    if pred(&axis(s, lo, hi)) {
        return true;
    }
    let m = 0.5 * (lo + hi);
    depth > 0
        && m > lo
        && m < hi
        && proven_on(s, lo, m, depth - 1, pred)
        && proven_on(s, m, hi, depth - 1, pred)
}

fn g_at(s: &Split, x: f64) -> Interval {
    let [q, _, _, r, _, _] = axis_raw(s, Interval::from_f64(x, 53));
    imc(&q, &r)
}

/// A piece endpoint: the double the string stands for (nearest).
fn endpoint(s: &str) -> Result<f64, String> {
    hopfcert_certificate::parse_f64_endpoint(s)
}

fn critical_claim<'a>(ctx: &'a Context, comp: &str, n: usize) -> Option<&'a CriticalPointClaim> {
    ctx.cert.claims.iter().find_map(|c| match c {
        Claim::CriticalPoint(p) if p.component == comp && p.n == n => Some(p),
        _ => None,
    })
}

/// Re-checks a completeness claim: contiguity of the cover and each piece's proof.
pub fn check_completeness(claim: &CompletenessClaim, ctx: &Context) -> Result<(), String> {
    let comp = component(ctx, &claim.component)?;
    let p = ctx.model.charfn(comp);
    let s = split(&p).ok_or("P is not affine in α; this cover cannot be checked")?;
    if s.r.terms.is_empty() {
        return Err("P does not depend on α".into());
    }
    let bmax = parse_dec_point(&claim.beta_max)?;
    if claim.pieces.is_empty() {
        return Err("empty cover".into());
    }
    let mut prev: Option<f64> = None;
    let mut next_n = 1usize;
    for (i, pc) in claim.pieces.iter().enumerate() {
        let where_ = || format!("piece {} [{}, {}]", i + 1, pc.lo, pc.hi);
        let lo = endpoint(&pc.lo).map_err(|e| format!("{}: {e}", where_()))?;
        let hi = endpoint(&pc.hi).map_err(|e| format!("{}: {e}", where_()))?;
        match prev {
            None if parse_dec_point(&pc.lo)? != 0 => {
                return Err(format!("{}: the cover must start at 0", where_()))
            }
            Some(p) if p != lo => return Err(format!("{}: gap or overlap in the cover", where_())),
            _ => {}
        }
        if lo >= hi || lo.is_nan() || hi.is_nan() {
            return Err(format!("{}: empty or reversed piece", where_()));
        }
        let (lq, hq) = (
            Rational::from_f64(lo).ok_or("not finite")?,
            Rational::from_f64(hi).ok_or("not finite")?,
        );
        check_piece(
            &p,
            &s,
            lo,
            hi,
            &lq,
            &hq,
            &pc.proof,
            ctx,
            &claim.component,
            &mut next_n,
        )
        .map_err(|e| format!("{}: {e}", where_()))?;
        prev = Some(hi);
    }
    let last = prev.and_then(Rational::from_f64).ok_or("no end")?;
    if bmax > last {
        return Err(format!(
            "beta_max {} exceeds the end of the cover {}",
            claim.beta_max,
            claim.pieces.last().map(|p| p.hi.as_str()).unwrap_or("?")
        ));
    }
    if next_n - 1 != claim.count {
        return Err(format!(
            "the cover holds {} critical points, the claim says {}",
            next_n - 1,
            claim.count
        ));
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn check_piece(
    p: &CharFn,
    s: &Split,
    lo: f64,
    hi: f64,
    lq: &Rational,
    hq: &Rational,
    proof: &PieceProof,
    ctx: &Context,
    comp: &str,
    next_n: &mut usize,
) -> Result<(), String> {
    // a property of the whole piece, proven on the piece or, failing that, on its halves
    let holds = |pred: &dyn Fn(&Axis) -> bool| proven_on(s, lo, hi, REFINE_DEPTH, pred);
    let dg_nonzero = |a: &Axis| !a.dg.contains_zero();
    let beta_inside = |b: &[String; 2]| -> Result<bool, String> {
        let bl = parse_dec_point(&b[0])?;
        let bh = parse_dec_point(&b[1])?;
        Ok(bl >= *lq && bh <= *hq)
    };
    match proof {
        PieceProof::GNonzero => {
            if !holds(&|a| !a.g.contains_zero()) {
                return Err("g may vanish".into());
            }
        }
        PieceProof::AlphaNegative => {
            if !holds(&|a| RealScalar::sign(&a.re_qr) == Some(1)) {
                return Err("Re(Q conj R) > 0 not proven".into());
            }
        }
        PieceProof::MonotoneFromZero => {
            if lo != 0.0 {
                return Err("does not start at 0".into());
            }
            if !holds(&dg_nonzero) {
                return Err("g' may vanish".into());
            }
        }
        PieceProof::MonotoneNoSignChange => {
            if !holds(&dg_nonzero) {
                return Err("g' may vanish".into());
            }
            let (a, b) = (
                RealScalar::sign(&g_at(s, lo)),
                RealScalar::sign(&g_at(s, hi)),
            );
            if a.is_none() || a != b {
                return Err("g does not have the same strict sign at both ends".into());
            }
        }
        PieceProof::RZero { k } => {
            let tau = s
                .r_phi_tau
                .as_ref()
                .ok_or("R is not of the form Σ c λ^m (1 − e^{−λτ})/λ")?;
            if *k == 0 || *k > (1u64 << 40) {
                return Err("k out of range".into());
            }
            let two_pi = Interval::PI * Interval::from_f64(2.0, 53);
            let bk = two_pi * Interval::from_f64(*k as f64, 53)
                / <Interval as RealScalar>::from_rational(tau, 53);
            let b = Interval::from_f64_bounds(lo, hi, 53);
            if RealScalar::intersect(&bk, &b).is_none() {
                return Err("β_k is not in the piece".into());
            }
            let j = b.convex_hull(bk);
            if !proven_on(s, j.inf(), j.sup(), REFINE_DEPTH, &dg_nonzero) {
                return Err("g' may vanish".into());
            }
            if axis(s, bk.inf(), bk.sup()).q.contains_zero() {
                return Err("Q(iβ_k) may vanish".into());
            }
        }
        PieceProof::CriticalPoint { n } => {
            if *n != *next_n {
                return Err(format!(
                    "critical point {n} out of order (expected {next_n})"
                ));
            }
            *next_n += 1;
            let c = critical_claim(ctx, comp, *n).ok_or(format!(
                "no critical-point claim {comp} n = {n} in the certificate"
            ))?;
            if !beta_inside(&c.beta)? {
                return Err(format!(
                    "the β-interval of critical point {n} is not inside the piece"
                ));
            }
            if !holds(&dg_nonzero) {
                return Err("g' may vanish".into());
            }
        }
        PieceProof::NegativeAlphaZero { alpha, beta } => {
            if !beta_inside(beta)? {
                return Err("the box is not inside the piece".into());
            }
            let a: Interval = parse_dec(alpha, 53)?;
            let b: Interval = parse_dec(beta, 53)?;
            if RealScalar::sign(&a) != Some(-1) {
                return Err("the box's α is not negative".into());
            }
            if !krawczyk_holds(p, &a, &b) {
                return Err("the Krawczyk test fails on the box".into());
            }
            if !holds(&dg_nonzero) {
                return Err("g' may vanish".into());
            }
        }
    }
    Ok(())
}

// ---------------------------------------------------------------- stability

/// The verifier's own enclosure of the steady-state α (`P(α, 0) = 0`), when `R(0) ≠ 0`.
fn steady_state_enclosure(s: &Split) -> Option<Interval> {
    let z = CInterval::new(Interval::zero(53), Interval::zero(53));
    let a0 = Interval::zero(53);
    let q0 = s.q.eval::<CInterval>(&a0, &z).re;
    let r0 = s.r.eval::<CInterval>(&a0, &z).re;
    if r0.contains_zero() {
        None
    } else {
        Some(-(q0 / r0))
    }
}

/// Re-checks the composition of a stability claim: for every component of the model, a root
/// count 0 on `Re λ ≥ 0` at α = 0 (a `root_count` claim, re-checked on its own), the frequency bound
/// (re-proven here for α ∈ [0, α̂_hi]), a completeness claim reaching it, no root at λ = 0 for
/// α < α̂, and `alpha_hat = [min LO, min HI]` over all those critical points and steady states.
pub fn check_stability(claim: &StabilityClaim, ctx: &Context) -> Result<(), String> {
    let lo_hat = parse_dec_point(&claim.alpha_hat[0])?;
    let hi_hat = parse_dec_point(&claim.alpha_hat[1])?;
    if lo_hat > hi_hat || lo_hat <= 0 {
        return Err("alpha_hat is not a positive interval".into());
    }
    let arange = RatInterval::new(Rational::new(), hi_hat.clone());
    let ai = super::roots::alpha_interval(&arange);
    // the α of the root counts: 0, or a base α in (0, α̂) when α = 0 has a root at λ = 0
    let base = match &claim.base_alpha {
        None => Rational::new(),
        Some(b) => {
            let q = parse_dec_point(b)?;
            if q <= 0 || q >= lo_hat {
                return Err("base_alpha must lie in (0, α̂)".into());
            }
            q
        }
    };
    // (lo, hi, component, n) of every candidate
    let mut cands: Vec<(Rational, Rational, String, Option<usize>)> = Vec::new();
    for comp in &ctx.model.components {
        let name = &comp.name;
        let sc = claim
            .components
            .iter()
            .find(|c| c.component == *name)
            .ok_or(format!(
                "component {name} is missing from the stability claim"
            ))?;
        let p = ctx.model.charfn(comp);
        let s = split(&p).ok_or(format!("{name}: P is not affine in α"))?;
        // 1. the α = 0 half-plane count
        let has_count = ctx.cert.claims.iter().any(|c| match c {
            Claim::RootCount(r) => {
                r.component == *name
                    && parse_dec_or_rational(&r.alpha[0]).ok().as_ref() == Some(&base)
                    && parse_dec_or_rational(&r.alpha[1]).ok().as_ref() == Some(&base)
                    && parse_dec_point(&r.rect.re_min).ok() == Some(Rational::new())
                    && r.half_plane_radius.is_some()
                    && r.count == 0
            }
            _ => false,
        });
        if !has_count {
            return Err(format!(
                "{name}: no root-count claim with count 0 on Re λ ≥ 0 at α = {base}"
            ));
        }
        // 2. the frequency bound
        let b = hopfcert_model::number::parse_exact(&sc.frequency_bound)
            .map_err(|e| format!("{name}: frequency_bound: {e}"))?;
        let bi = <Interval as RealScalar>::from_rational(&b, 53);
        let margin = super::roots::modulus_margin(&p, &ai, &Rational::new(), bi)
            .map_err(|e| format!("{name}: frequency bound: {e}"))?;
        if margin.is_nan() || margin <= 0.0 {
            return Err(format!(
                "{name}: the frequency bound {} is not proven for α ∈ [0, {}]",
                sc.frequency_bound, claim.alpha_hat[1]
            ));
        }
        // 3. completeness up to the bound
        let cover = completeness_of(ctx, name).ok_or(format!("{name}: no completeness claim"))?;
        if parse_dec_point(&cover.beta_max)? < b {
            return Err(format!(
                "{name}: the critical set is complete only up to {} < frequency bound {}",
                cover.beta_max, sc.frequency_bound
            ));
        }
        if cover.count > ctx.cert.claims.len() {
            return Err(format!(
                "{name}: the cover claims more critical points than the certificate holds"
            ));
        }
        for n in 1..=cover.count {
            let c = critical_claim(ctx, name, n)
                .ok_or(format!("{name}: critical point {n} missing"))?;
            cands.push((
                parse_dec_point(&c.alpha[0])?,
                parse_dec_point(&c.alpha[1])?,
                name.clone(),
                Some(n),
            ));
        }
        // 4. the steady state
        let own = steady_state_enclosure(&s);
        match (&sc.steady_state_alpha, own) {
            (Some(iv), Some(a)) => {
                let rec: Interval = parse_dec(iv, 53)?;
                if !a.subset(rec) {
                    return Err(format!(
                        "{name}: steady_state_alpha does not enclose −Q(0)/R(0)"
                    ));
                }
                cands.push((
                    parse_dec_point(&iv[0])?,
                    parse_dec_point(&iv[1])?,
                    name.clone(),
                    None,
                ));
            }
            (Some(_), None) => return Err(format!("{name}: R(0) may vanish")),
            (None, own) => {
                // no root at λ = 0 for α ∈ [0, α̂_hi]: P(α, 0) = Q(0) + α R(0) ≠ 0 there
                // with a base α > 0, a steady state at α ≤ 0 is harmless on (0, α̂)
                let neg = own
                    .map(|a| a.sup() < 0.0 || (claim.base_alpha.is_some() && a.sup() <= 0.0))
                    .unwrap_or(false);
                if !neg {
                    let z = CInterval::new(Interval::zero(53), Interval::zero(53));
                    let v = p.eval::<CInterval>(&ai, &z);
                    if v.re.contains_zero() {
                        return Err(format!(
                            "{name}: P(α, 0) may vanish for some α ∈ [0, {}] (steady state)",
                            claim.alpha_hat[1]
                        ));
                    }
                }
            }
        }
    }
    for sc in &claim.components {
        component(ctx, &sc.component)?;
    }
    let lo_min = cands
        .iter()
        .map(|c| c.0.clone())
        .min()
        .ok_or("no critical point at all")?;
    let hi_min = cands
        .iter()
        .map(|c| c.1.clone())
        .min()
        .ok_or("no critical point at all")?;
    if lo_min != lo_hat || hi_min != hi_hat {
        return Err(format!(
            "alpha_hat [{}, {}] is not [min LO, min HI] of the critical points and steady states",
            claim.alpha_hat[0], claim.alpha_hat[1]
        ));
    }
    let attains = cands
        .iter()
        .any(|c| c.1 == hi_min && c.2 == claim.first_component && c.3 == claim.first_n);
    if !attains {
        return Err("first_component / first_n does not attain alpha_hat".into());
    }
    let want_loss = if claim.first_n.is_some() {
        "hopf"
    } else {
        "steady_state"
    };
    if claim.loss != want_loss {
        return Err(format!("loss is {:?}, expected {want_loss:?}", claim.loss));
    }
    Ok(())
}

// ---------------------------------------------------------------- summary fields

fn completeness_of<'a>(ctx: &'a Context, comp: &str) -> Option<&'a CompletenessClaim> {
    ctx.cert.claims.iter().find_map(|c| match c {
        Claim::CriticalSetComplete(p) if p.component == comp => Some(p),
        _ => None,
    })
}

/// Checks that the contract's summary fields say what the claims prove; one message per
/// disagreement.
pub fn check_summary(ctx: &Context) -> Vec<String> {
    use hopfcert_certificate::critical::summary_entry;
    let mut errs = Vec::new();
    let s = &ctx.cert.summary;
    let mut comps: Vec<String> = Vec::new();
    if let Some(v) = s.get("critical_points") {
        match v.as_array() {
            None => errs.push("critical_points is not a list".into()),
            Some(list) => {
                for (i, e) in list.iter().enumerate() {
                    let comp = e.get("component").and_then(|c| c.as_str()).unwrap_or("");
                    let n = e.get("n").and_then(|n| n.as_u64()).unwrap_or(0) as usize;
                    match critical_claim(ctx, comp, n) {
                        None => errs.push(format!(
                            "critical_points[{i}] ({comp} n={n}) has no critical-point claim"
                        )),
                        Some(c) => {
                            if summary_entry(c) != *e {
                                errs.push(format!(
                                    "critical_points[{i}] ({comp} n={n}) differs from its claim"
                                ));
                            }
                        }
                    }
                    if !comps.iter().any(|c| c == comp) {
                        comps.push(comp.to_string());
                    }
                }
            }
        }
    }
    let le_cover = |b: &serde_json::Value, comp: &str| -> Result<(), String> {
        let b = b
            .as_str()
            .ok_or_else(|| "a complete_up_to_beta value is not a string".to_string())?;
        let bq = parse_dec_point(b)?;
        let c = completeness_of(ctx, comp)
            .ok_or_else(|| format!("complete_up_to_beta: no completeness claim for {comp}"))?;
        if bq > parse_dec_point(&c.beta_max)? {
            return Err(format!(
                "complete_up_to_beta {b} exceeds the proven cover of {comp} ({})",
                c.beta_max
            ));
        }
        Ok(())
    };
    if let Some(b) = s.get("complete_up_to_beta") {
        for comp in &comps {
            if let Err(e) = le_cover(b, comp) {
                errs.push(e);
            }
        }
        if comps.is_empty() {
            errs.push("complete_up_to_beta without critical_points".into());
        }
    }
    if let Some(m) = s.get("complete_up_to_beta_by_component") {
        match m.as_object() {
            None => errs.push("complete_up_to_beta_by_component is not an object".into()),
            Some(m) => {
                for (comp, b) in m {
                    if let Err(e) = le_cover(b, comp) {
                        errs.push(e);
                    }
                }
            }
        }
    }
    if let Some(cert) = s.get("certified") {
        let stab = ctx.cert.claims.iter().find_map(|c| match c {
            Claim::Stability(p) => Some(p),
            _ => None,
        });
        if cert.as_bool() == Some(true) && s.contains_key("stable_for_alpha_below") {
            match stab {
                None => errs.push("certified stability without a stability claim".into()),
                Some(st) => {
                    let want = serde_json::json!(st.alpha_hat);
                    if s.get("stable_for_alpha_below") != Some(&want) {
                        errs.push("stable_for_alpha_below differs from the stability claim".into());
                    }
                    if s.get("first_component").and_then(|v| v.as_str())
                        != Some(st.first_component.as_str())
                    {
                        errs.push("first_component differs from the stability claim".into());
                    }
                }
            }
        }
    }
    errs
}
