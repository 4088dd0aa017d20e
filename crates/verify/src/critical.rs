//! Re-checking the spectral claims: critical points (Krawczyk on the stored box, crossing sign),
//! completeness covers (each piece's test), and the composition of the stability claim.
//!
//! Deliberately independent of `spectrum`: the few formulas are written again here, small.
//! Each check answers `Ok(())` (certified) or the [`Rejection`] saying what failed and where.

use inari::Interval;
use rug::Rational;

use super::Context;
use hopfcert_certificate::critical::{
    CompletenessClaim, CriticalPointClaim, PieceProof, RootCountCheck, StabilityClaim,
};
use hopfcert_certificate::{parse_dec, parse_dec_point};
use hopfcert_charfn::{CharFn, Kernel, RatInterval, Term};
use hopfcert_interval::{CInterval, CRect, ComplexScalar, MpInterval, RealScalar, RigorousReal};
use hopfcert_model::Component;

// ---------------------------------------------------------------- why a claim is rejected

/// Why a spectral claim (critical point, completeness cover, stability) is not accepted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Rejection {
    /// The claim names a component the model does not have (the model's message).
    #[error("{0}")]
    Component(String),
    /// A recorded field does not read as the number it must be.
    #[error("{field}: {reason}")]
    Unreadable { field: String, reason: String },
    #[error("n must be ≥ 1")]
    ZeroIndex,
    /// The index n is proven only by the component's completeness cover (its piece n holds
    /// this point's β): without one, or beyond its count, "the n-th by β" is not proven.
    #[error("n = {n} is not backed by a completeness claim of {component} (it holds {count})")]
    NotInCover {
        component: String,
        n: usize,
        count: usize,
    },
    #[error("precision_bits {0} < 53")]
    PrecisionTooLow(u32),
    #[error("precision_bits {0} is unreasonable")]
    PrecisionTooHigh(u32),
    #[error("the α-interval is not positive")]
    AlphaNotPositive,
    #[error("the β-interval is not positive")]
    BetaNotPositive,
    #[error("digits {0} is unreasonable")]
    TooManyDigits(u32),
    #[error("the box is not certified to {0} digits")]
    NotCertifiedToDigits(u32),
    #[error("the Krawczyk test K(X) ⊂ int X fails on the stored box")]
    Krawczyk,
    #[error("crossing: {0}")]
    Crossing(CrossingRejection),
    #[error("{0}")]
    Cover(CoverRejection),
    /// One piece of a completeness cover (1-based index, endpoints as recorded).
    #[error("piece {index} [{lo}, {hi}]: {reason}")]
    Piece {
        index: usize,
        lo: String,
        hi: String,
        reason: PieceRejection,
    },
    #[error("{0}")]
    Stability(StabilityRejection),
}

/// Why the crossing record of a critical point is not accepted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CrossingRejection {
    #[error("multiplicity {recorded} recorded, the model says {model}")]
    Multiplicity { recorded: usize, model: usize },
    #[error("P_λ may vanish on the box (multiple root)")]
    MultipleRoot,
    #[error("the sign of Re dλ/dα is not determined")]
    SignUndecided,
    #[error("recorded sign {recorded}, the box gives {found}")]
    Sign { recorded: i8, found: i8 },
    #[error("{field}: {reason}")]
    Unreadable { field: &'static str, reason: String },
    #[error("the enclosure of Re dλ/dα is not inside the recorded interval")]
    NotInside,
    #[error("recorded crossing number {recorded}, but −sign·m_j = {expected}")]
    CrossingNumber { recorded: i64, expected: i64 },
    #[error("the root counts of the cross-check are not in the certificate")]
    CountsMissing,
    #[error("cross-check needs alpha_minus < alpha_plus")]
    CountsOrder,
    #[error("the root counts disagree with the crossing number")]
    CountsDisagree,
}

/// Why a completeness cover as a whole is not accepted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CoverRejection {
    #[error("P is not affine in α; this cover cannot be checked")]
    NotAffine,
    #[error("P does not depend on α")]
    NoAlpha,
    #[error("empty cover")]
    Empty,
    #[error("beta_max {beta_max} exceeds the end of the cover {end}")]
    BeyondCover { beta_max: String, end: String },
    #[error("the cover holds {found} critical points, the claim says {claimed}")]
    Count { found: usize, claimed: usize },
}

/// Why one piece of a completeness cover is not accepted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PieceRejection {
    #[error("{0}")]
    Unreadable(String),
    #[error("the cover must start at 0")]
    NotFromZero,
    #[error("gap or overlap in the cover")]
    Gap,
    #[error("empty or reversed piece")]
    Reversed,
    #[error("g may vanish")]
    GMayVanish,
    #[error("Re(Q conj R) > 0 not proven")]
    AlphaNotNegative,
    #[error("does not start at 0")]
    MonotoneNotFromZero,
    #[error("g' may vanish")]
    DgMayVanish,
    #[error("g does not have the same strict sign at both ends")]
    SignChange,
    #[error("R is not of the form Σ c λ^m (1 − e^{{−λτ}})/λ")]
    RNotPhi,
    #[error("k out of range")]
    KOutOfRange,
    #[error("β_k is not in the piece")]
    BetaKOutside,
    #[error("Q(iβ_k) may vanish")]
    QMayVanish,
    #[error("critical point {n} out of order (expected {expected})")]
    OutOfOrder { n: usize, expected: usize },
    #[error("no critical-point claim {component} n = {n} in the certificate")]
    NoPointClaim { component: String, n: usize },
    #[error("the β-interval of critical point {n} is not inside the piece")]
    PointOutside { n: usize },
    #[error("critical point {n} lies beyond beta_max: the claim would count it below beta_max")]
    PointBeyondBetaMax { n: usize },
    #[error("the box is not inside the piece")]
    BoxOutside,
    #[error("the box's α is not negative")]
    BoxAlphaNotNegative,
    #[error("the Krawczyk test fails on the box")]
    Krawczyk,
}

/// Why the composition of a stability claim is not accepted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StabilityRejection {
    #[error("alpha_hat is not a positive interval")]
    AlphaHatNotPositive,
    #[error("base_alpha must lie in (0, α̂)")]
    BaseAlpha,
    #[error("component {0} is missing from the stability claim")]
    MissingComponent(String),
    #[error("{0}: P is not affine in α")]
    NotAffine(String),
    #[error("{component}: no root-count claim with count 0 on Re λ ≥ 0 at α = {base}")]
    NoHalfPlaneCount { component: String, base: Rational },
    #[error("{component}: frequency_bound: {reason}")]
    FrequencyBoundUnreadable { component: String, reason: String },
    #[error("{component}: frequency bound: {reason}")]
    FrequencyBoundFails { component: String, reason: String },
    #[error("{component}: the frequency bound {bound} is not proven for α ∈ [0, {alpha_hi}]")]
    FrequencyBoundNotProven {
        component: String,
        bound: String,
        alpha_hi: String,
    },
    #[error("{0}: no completeness claim")]
    NoCover(String),
    #[error(
        "{component}: the critical set is complete only up to {beta_max} < frequency bound {bound}"
    )]
    CoverShort {
        component: String,
        beta_max: String,
        bound: String,
    },
    #[error("{0}: the cover claims more critical points than the certificate holds")]
    CoverCount(String),
    #[error("{component}: critical point {n} missing")]
    PointMissing { component: String, n: usize },
    #[error("{0}: steady_state_alpha does not enclose −Q(0)/R(0)")]
    SteadyStateNotEnclosed(String),
    #[error("{0}: R(0) may vanish")]
    R0MayVanish(String),
    #[error("{component}: P(α, 0) may vanish for some α ∈ [0, {alpha_hi}] (steady state)")]
    SteadyState { component: String, alpha_hi: String },
    #[error("no critical point at all")]
    NoCandidate,
    #[error(
        "alpha_hat [{lo}, {hi}] is not [min LO, min HI] of the critical points and steady states"
    )]
    AlphaHatNotMin { lo: String, hi: String },
    #[error("first_component / first_n does not attain alpha_hat")]
    FirstNotAttained,
    #[error("loss is {found:?}, expected {expected:?}")]
    Loss {
        found: String,
        expected: &'static str,
    },
}

impl From<CrossingRejection> for Rejection {
    fn from(e: CrossingRejection) -> Self {
        Rejection::Crossing(e)
    }
}
impl From<CoverRejection> for Rejection {
    fn from(e: CoverRejection) -> Self {
        Rejection::Cover(e)
    }
}
impl From<StabilityRejection> for Rejection {
    fn from(e: StabilityRejection) -> Self {
        Rejection::Stability(e)
    }
}

/// A recorded decimal field read exactly; `Rejection::Unreadable` naming the field otherwise.
fn read_point(field: &str, s: &str) -> Result<Rational, Rejection> {
    parse_dec_point(s).map_err(|reason| Rejection::Unreadable {
        field: field.to_owned(),
        reason,
    })
}

fn component<'a>(ctx: &'a Context, name: &str) -> Result<&'a Component, Rejection> {
    ctx.model
        .component(name)
        .map_err(|e| Rejection::Component(e.to_string()))
}

// ---------------------------------------------------------------- Krawczyk (2×2 real system)

/// `true` only if `K(X) ⊂ int X` is proven for `F(α, β) = (Re P, Im P)(α, iβ)` on the box
/// `alpha × beta` (X then holds exactly one zero of F).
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

/// The stored box, re-read at its precision: positive, certified to its digits, and holding
/// exactly one zero of `P(α, iβ)` (Krawczyk); then its crossing record, if any.
fn check_point_at<R: RigorousReal>(
    claim: &CriticalPointClaim,
    p: &CharFn,
    comp: &Component,
    ctx: &Context,
) -> Result<(), Rejection> {
    let prec = claim.precision_bits;
    let read = |field: &str, v: &[String; 2]| {
        parse_dec::<R>(v, prec).map_err(|reason| Rejection::Unreadable {
            field: field.to_owned(),
            reason,
        })
    };
    let alpha = read("alpha", &claim.alpha)?;
    let beta = read("beta", &claim.beta)?;
    if alpha.sign() != Some(1) {
        return Err(Rejection::AlphaNotPositive);
    }
    if beta.sign() != Some(1) {
        return Err(Rejection::BetaNotPositive);
    }
    if let Some(d) = claim.digits {
        if d > 10_000 {
            return Err(Rejection::TooManyDigits(d));
        }
        if !(alpha.certified_to_digits(d) && beta.certified_to_digits(d)) {
            return Err(Rejection::NotCertifiedToDigits(d));
        }
    }
    if !krawczyk_holds(p, &alpha, &beta) {
        return Err(Rejection::Krawczyk);
    }
    if let Some(x) = &claim.crossing {
        check_crossing(claim, x, p, comp, (&alpha, &beta), ctx)?;
    }
    Ok(())
}

/// The crossing record on the (already proven) box: multiplicity, the sign of Re dλ/dα and its
/// recorded enclosure, the optional root-count cross-check, and `t = −sign·m_j`.
fn check_crossing<R: RigorousReal>(
    claim: &CriticalPointClaim,
    x: &hopfcert_certificate::critical::CrossingRecord,
    p: &CharFn,
    comp: &Component,
    (alpha, beta): (&R, &R),
    ctx: &Context,
) -> Result<(), CrossingRejection> {
    if x.multiplicity != comp.multiplicity {
        return Err(CrossingRejection::Multiplicity {
            recorded: x.multiplicity,
            model: comp.multiplicity,
        });
    }
    let re = re_dlambda(p, alpha, beta).ok_or(CrossingRejection::MultipleRoot)?;
    let s = re.sign().ok_or(CrossingRejection::SignUndecided)?;
    if s != x.sign {
        return Err(CrossingRejection::Sign {
            recorded: x.sign,
            found: s,
        });
    }
    let rec: R = parse_dec(&x.re_dlambda_dalpha, claim.precision_bits).map_err(|reason| {
        CrossingRejection::Unreadable {
            field: "re_dlambda_dalpha",
            reason,
        }
    })?;
    if !re.subset(&rec) {
        return Err(CrossingRejection::NotInside);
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
        return Err(CrossingRejection::CrossingNumber {
            recorded: x.crossing_number,
            expected: t,
        });
    }
    Ok(())
}

/// The root-count cross-check: both counts are `root_count` claims of the certificate (each
/// re-checked on its own) and `(t₋ − t₊)·m_j` is the crossing number.
fn check_root_counts(
    chk: &RootCountCheck,
    comp: &str,
    m: usize,
    t: i64,
    ctx: &Context,
) -> Result<(), CrossingRejection> {
    let find = |a: &str, n: u64| {
        ctx.index.root_counts(comp).iter().any(|r| {
            r.alpha[0] == a
                && r.alpha[1] == a
                && r.rect == chk.rect
                && r.count == n
                && r.half_plane_radius.is_none()
        })
    };
    if !find(&chk.alpha_minus, chk.t_minus) || !find(&chk.alpha_plus, chk.t_plus) {
        return Err(CrossingRejection::CountsMissing);
    }
    let read = |field: &'static str, s: &str| {
        parse_dec_or_rational(s).map_err(|e| CrossingRejection::Unreadable {
            field,
            reason: e.to_string(),
        })
    };
    let (am, ap) = (
        read("alpha_minus", &chk.alpha_minus)?,
        read("alpha_plus", &chk.alpha_plus)?,
    );
    if am >= ap {
        return Err(CrossingRejection::CountsOrder);
    }
    let diff = i64::try_from(chk.t_minus)
        .ok()
        .zip(i64::try_from(chk.t_plus).ok())
        .and_then(|(a, b)| a.checked_sub(b))
        .zip(i64::try_from(m).ok())
        .and_then(|(d, m)| d.checked_mul(m));
    if diff != Some(t) {
        return Err(CrossingRejection::CountsDisagree);
    }
    Ok(())
}

fn parse_dec_or_rational(s: &str) -> Result<Rational, hopfcert_model::number::NumberError> {
    hopfcert_model::number::parse_exact(s)
}

/// Certified iff the critical-point claim's box re-checks at its precision (see
/// [`critical_point`]); the reason as text otherwise (the form `verify`'s report keeps).
pub fn check_critical_point(claim: &CriticalPointClaim, ctx: &Context) -> Result<(), String> {
    critical_point(claim, ctx).map_err(|e| e.to_string())
}

/// Re-checks a critical-point claim: `Ok` only if its stored box is proven (Krawczyk) to hold
/// exactly one critical point of the component, with the recorded crossing.
pub fn critical_point(claim: &CriticalPointClaim, ctx: &Context) -> Result<(), Rejection> {
    let comp = component(ctx, &claim.component)?;
    let p = ctx.model.charfn(comp);
    if claim.n == 0 {
        return Err(Rejection::ZeroIndex);
    }
    let count = ctx.index.cover(&claim.component).map_or(0, |c| c.count);
    if claim.n > count {
        return Err(Rejection::NotInCover {
            component: claim.component.clone(),
            n: claim.n,
            count,
        });
    }
    match claim.precision_bits {
        53 => check_point_at::<Interval>(claim, &p, comp, ctx),
        b if b < 53 => Err(Rejection::PrecisionTooLow(b)),
        b if b > 20_000 => Err(Rejection::PrecisionTooHigh(b)),
        _ => check_point_at::<MpInterval>(claim, &p, comp, ctx),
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

fn critical_claim<'a>(ctx: &'a Context, comp: &str, n: usize) -> Option<&'a CriticalPointClaim> {
    ctx.index.point(comp, n)
}

/// Certified iff the completeness claim re-checks (see [`completeness`]); the reason as text
/// otherwise (the form `verify`'s report keeps).
pub fn check_completeness(claim: &CompletenessClaim, ctx: &Context) -> Result<(), String> {
    completeness(claim, ctx).map_err(|e| e.to_string())
}

/// Re-checks a completeness claim: `Ok` only if the pieces cover `[0, beta_max]` without gap or
/// overlap, each piece's proof holds, and the pieces hold exactly `count` critical points, each
/// with its β-interval at or below `beta_max`.
pub fn completeness(claim: &CompletenessClaim, ctx: &Context) -> Result<(), Rejection> {
    let comp = component(ctx, &claim.component)?;
    let p = ctx.model.charfn(comp);
    let s = split(&p).ok_or(CoverRejection::NotAffine)?;
    if s.r.terms.is_empty() {
        return Err(CoverRejection::NoAlpha.into());
    }
    let bmax = read_point("beta_max", &claim.beta_max)?;
    let Some(last_piece) = claim.pieces.last() else {
        return Err(CoverRejection::Empty.into());
    };
    let lookup = |n: usize| critical_claim(ctx, &claim.component, n).map(|c| c.beta.clone());
    let mut cover = Cover {
        p: &p,
        s: &s,
        points: &lookup,
        comp: &claim.component,
        prev: None,
        next_n: 1,
        bmax: Some(&bmax),
    };
    for (i, pc) in claim.pieces.iter().enumerate() {
        cover.piece(pc).map_err(|reason| Rejection::Piece {
            index: i + 1,
            lo: pc.lo.clone(),
            hi: pc.hi.clone(),
            reason,
        })?;
    }
    // the last piece's end: a double, read exactly
    let last = cover
        .prev
        .and_then(Rational::from_f64)
        .ok_or_else(|| Rejection::Unreadable {
            field: "the end of the cover".into(),
            reason: format!("{:?} is not finite", last_piece.hi),
        })?;
    if bmax > last {
        return Err(CoverRejection::BeyondCover {
            beta_max: claim.beta_max.clone(),
            end: last_piece.hi.clone(),
        }
        .into());
    }
    if cover.next_n - 1 != claim.count {
        return Err(CoverRejection::Count {
            found: cover.next_n - 1,
            claimed: claim.count,
        }
        .into());
    }
    Ok(())
}

/// Re-checks a cover of `[0, end]` for `p`, a characteristic function at a point or over a
/// parameter box ([`hopfcert_model::Model::charfn_over`]), whose `critical_point` pieces name
/// `betas[n − 1]`. `Ok(end)` only if the pieces start at 0, are contiguous, each proof holds for
/// `p` — for every parameter point of the box: no critical point in an excluded piece, at most
/// one in a named piece, whose β-interval lies inside it — and the names are 1, 2, …,
/// `betas.len()` in order. So if the caller proves that each `betas[n − 1]` holds a critical
/// point at every parameter point, those are exactly the critical points with `0 < β ≤ end`,
/// the n-th by β in `betas[n − 1]`.
pub fn cover_over(
    p: &CharFn,
    comp: &str,
    pieces: &[hopfcert_certificate::critical::Piece],
    betas: &[[String; 2]],
) -> Result<Rational, String> {
    let s = split(p).ok_or_else(|| CoverRejection::NotAffine.to_string())?;
    if s.r.terms.is_empty() {
        return Err(CoverRejection::NoAlpha.to_string());
    }
    let lookup = |n: usize| n.checked_sub(1).and_then(|i| betas.get(i)).cloned();
    let mut cover = Cover {
        p,
        s: &s,
        points: &lookup,
        comp,
        prev: None,
        next_n: 1,
        bmax: None,
    };
    for (i, pc) in pieces.iter().enumerate() {
        cover.piece(pc).map_err(|reason| {
            Rejection::Piece {
                index: i + 1,
                lo: pc.lo.clone(),
                hi: pc.hi.clone(),
                reason,
            }
            .to_string()
        })?;
    }
    if cover.next_n - 1 != betas.len() {
        return Err(CoverRejection::Count {
            found: cover.next_n - 1,
            claimed: betas.len(),
        }
        .to_string());
    }
    cover
        .prev
        .and_then(Rational::from_f64)
        .ok_or_else(|| CoverRejection::Empty.to_string())
}

/// The walk along a cover: what every piece's check needs, the previous piece's end and the
/// number of the next critical point expected.
struct Cover<'a> {
    p: &'a CharFn,
    s: &'a Split,
    /// The β-interval of the proven critical point `n` (1-based) the cover may name.
    points: &'a dyn Fn(usize) -> Option<[String; 2]>,
    comp: &'a str,
    prev: Option<f64>,
    next_n: usize,
    /// A completeness claim's `beta_max`: every counted point lies at or below it.
    bmax: Option<&'a Rational>,
}

/// One piece `[lo, hi]` of a cover, its endpoints as doubles and as exact rationals.
struct Piece {
    lo: f64,
    hi: f64,
    lq: Rational,
    hq: Rational,
}

impl Cover<'_> {
    /// Checks that `pc` continues the cover, then its proof.
    fn piece(&mut self, pc: &hopfcert_certificate::critical::Piece) -> Result<(), PieceRejection> {
        let endpoint = |s: &str| {
            hopfcert_certificate::parse_f64_endpoint(s).map_err(PieceRejection::Unreadable)
        };
        let (lo, hi) = (endpoint(&pc.lo)?, endpoint(&pc.hi)?);
        match self.prev {
            None if parse_dec_point(&pc.lo).map_err(PieceRejection::Unreadable)? != 0 => {
                return Err(PieceRejection::NotFromZero)
            }
            Some(p) if p != lo => return Err(PieceRejection::Gap),
            _ => {}
        }
        if lo >= hi || lo.is_nan() || hi.is_nan() {
            return Err(PieceRejection::Reversed);
        }
        let exact = |x: f64| {
            Rational::from_f64(x).ok_or_else(|| PieceRejection::Unreadable("not finite".into()))
        };
        let piece = Piece {
            lo,
            hi,
            lq: exact(lo)?,
            hq: exact(hi)?,
        };
        self.proof(&piece, &pc.proof)?;
        self.prev = Some(hi);
        Ok(())
    }

    /// `true` only if `pred` is proven on the whole piece (or, failing that, on its halves).
    fn holds(&self, x: &Piece, pred: &dyn Fn(&Axis) -> bool) -> bool {
        proven_on(self.s, x.lo, x.hi, REFINE_DEPTH, pred)
    }

    /// g' ≠ 0 on the piece (at most one zero of g there).
    fn monotone(&self, x: &Piece) -> Result<(), PieceRejection> {
        if self.holds(x, &|a| !a.dg.contains_zero()) {
            Ok(())
        } else {
            Err(PieceRejection::DgMayVanish)
        }
    }

    /// Whether the recorded β-interval lies inside the piece (exact comparison).
    fn beta_inside(&self, x: &Piece, b: &[String; 2]) -> Result<bool, PieceRejection> {
        let read = |s: &str| parse_dec_point(s).map_err(PieceRejection::Unreadable);
        Ok(read(&b[0])? >= x.lq && read(&b[1])? <= x.hq)
    }

    /// The piece's named exclusion (or inclusion) test.
    fn proof(&mut self, x: &Piece, proof: &PieceProof) -> Result<(), PieceRejection> {
        match proof {
            PieceProof::GNonzero => {
                if !self.holds(x, &|a| !a.g.contains_zero()) {
                    return Err(PieceRejection::GMayVanish);
                }
            }
            PieceProof::AlphaNegative => {
                if !self.holds(x, &|a| RealScalar::sign(&a.re_qr) == Some(1)) {
                    return Err(PieceRejection::AlphaNotNegative);
                }
            }
            PieceProof::MonotoneFromZero => {
                if x.lo != 0.0 {
                    return Err(PieceRejection::MonotoneNotFromZero);
                }
                self.monotone(x)?;
            }
            PieceProof::MonotoneNoSignChange => {
                self.monotone(x)?;
                let a = RealScalar::sign(&g_at(self.s, x.lo));
                let b = RealScalar::sign(&g_at(self.s, x.hi));
                if a.is_none() || a != b {
                    return Err(PieceRejection::SignChange);
                }
            }
            PieceProof::RZero { k } => self.r_zero(x, *k)?,
            PieceProof::CriticalPoint { n } => self.critical_point(x, *n)?,
            PieceProof::NegativeAlphaZero { alpha, beta } => {
                self.negative_alpha_zero(x, alpha, beta)?
            }
        }
        Ok(())
    }

    /// A zero of R at β_k = 2πk/τ in the piece: g' ≠ 0 on the hull of the piece and β_k, and
    /// Q(iβ_k) ≠ 0 (so β_k carries no critical point).
    fn r_zero(&self, x: &Piece, k: u64) -> Result<(), PieceRejection> {
        let tau = self.s.r_phi_tau.as_ref().ok_or(PieceRejection::RNotPhi)?;
        if k == 0 || k > (1u64 << 40) {
            return Err(PieceRejection::KOutOfRange);
        }
        let two_pi = Interval::PI * Interval::from_f64(2.0, 53);
        let bk = two_pi * Interval::from_f64(k as f64, 53)
            / <Interval as RealScalar>::from_rational(tau, 53);
        let b = Interval::from_f64_bounds(x.lo, x.hi, 53);
        if RealScalar::intersect(&bk, &b).is_none() {
            return Err(PieceRejection::BetaKOutside);
        }
        let j = b.convex_hull(bk);
        if !proven_on(self.s, j.inf(), j.sup(), REFINE_DEPTH, &|a| {
            !a.dg.contains_zero()
        }) {
            return Err(PieceRejection::DgMayVanish);
        }
        if axis(self.s, bk.inf(), bk.sup()).q.contains_zero() {
            return Err(PieceRejection::QMayVanish);
        }
        Ok(())
    }

    /// The piece holds critical point `n` (the next in order, a claim of the certificate whose
    /// β-interval lies inside) and g' ≠ 0 on it (no other).
    fn critical_point(&mut self, x: &Piece, n: usize) -> Result<(), PieceRejection> {
        if n != self.next_n {
            return Err(PieceRejection::OutOfOrder {
                n,
                expected: self.next_n,
            });
        }
        self.next_n += 1;
        let beta = (self.points)(n).ok_or_else(|| PieceRejection::NoPointClaim {
            component: self.comp.to_owned(),
            n,
        })?;
        if !self.beta_inside(x, &beta)? {
            return Err(PieceRejection::PointOutside { n });
        }
        let hi = parse_dec_point(&beta[1]).map_err(PieceRejection::Unreadable)?;
        if self.bmax.is_some_and(|b| hi > *b) {
            return Err(PieceRejection::PointBeyondBetaMax { n });
        }
        self.monotone(x)
    }

    /// The piece's zero of g belongs to a Krawczyk box with negative α (outside the parameter
    /// range), and g' ≠ 0 on the piece (no other).
    fn negative_alpha_zero(
        &self,
        x: &Piece,
        alpha: &[String; 2],
        beta: &[String; 2],
    ) -> Result<(), PieceRejection> {
        if !self.beta_inside(x, beta)? {
            return Err(PieceRejection::BoxOutside);
        }
        let a: Interval = parse_dec(alpha, 53).map_err(PieceRejection::Unreadable)?;
        let b: Interval = parse_dec(beta, 53).map_err(PieceRejection::Unreadable)?;
        if RealScalar::sign(&a) != Some(-1) {
            return Err(PieceRejection::BoxAlphaNotNegative);
        }
        if !krawczyk_holds(self.p, &a, &b) {
            return Err(PieceRejection::Krawczyk);
        }
        self.monotone(x)
    }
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

/// A candidate for α̂: `[lo, hi]`, its component, and `Some(n)` for critical point n, `None` for
/// a steady state.
struct Candidate {
    lo: Rational,
    hi: Rational,
    component: String,
    n: Option<usize>,
}

/// The stability claim's α-range `[0, α̂_hi]` and the α of its root counts.
struct StabilityFrame<'a> {
    claim: &'a StabilityClaim,
    ctx: &'a Context<'a>,
    /// Contains `[0, α̂_hi]`.
    alphas: Interval,
    /// The α of the half-plane root counts: 0, or a base α in (0, α̂).
    base: Rational,
}

/// Certified iff the stability claim re-checks (see [`stability`]); the reason as text otherwise
/// (the form `verify`'s report keeps).
pub fn check_stability(claim: &StabilityClaim, ctx: &Context) -> Result<(), String> {
    stability(claim, ctx).map_err(|e| e.to_string())
}

/// Re-checks the composition of a stability claim: for every component of the model, a root
/// count 0 on `Re λ ≥ 0` at α = 0 (a `root_count` claim, re-checked on its own), the frequency bound
/// (re-proven here for α ∈ [0, α̂_hi]), a completeness claim reaching it, no root at λ = 0 for
/// α < α̂, and `alpha_hat = [min LO, min HI]` over all those critical points and steady states.
pub fn stability(claim: &StabilityClaim, ctx: &Context) -> Result<(), Rejection> {
    let lo_hat = read_point("alpha_hat", &claim.alpha_hat[0])?;
    let hi_hat = read_point("alpha_hat", &claim.alpha_hat[1])?;
    if lo_hat > hi_hat || lo_hat <= 0 {
        return Err(StabilityRejection::AlphaHatNotPositive.into());
    }
    let arange = RatInterval::new(Rational::new(), hi_hat.clone());
    let base = match &claim.base_alpha {
        None => Rational::new(),
        Some(b) => {
            let q = read_point("base_alpha", b)?;
            if q <= 0 || q >= lo_hat {
                return Err(StabilityRejection::BaseAlpha.into());
            }
            q
        }
    };
    let frame = StabilityFrame {
        claim,
        ctx,
        alphas: super::roots::alpha_interval(&arange),
        base,
    };
    let mut cands = Vec::new();
    for comp in &ctx.model.components {
        cands.extend(frame.component(comp)?);
    }
    for sc in &claim.components {
        component(ctx, &sc.component)?;
    }
    frame.check_alpha_hat(&cands, &lo_hat, &hi_hat)?;
    Ok(())
}

impl StabilityFrame<'_> {
    /// Every check on one component of the model; its candidates for α̂.
    fn component(&self, comp: &Component) -> Result<Vec<Candidate>, Rejection> {
        let name = &comp.name;
        let sc = self
            .claim
            .components
            .iter()
            .find(|c| c.component == *name)
            .ok_or_else(|| StabilityRejection::MissingComponent(name.clone()))?;
        let p = self.ctx.model.charfn(comp);
        let s = split(&p).ok_or_else(|| StabilityRejection::NotAffine(name.clone()))?;
        self.half_plane_count(name)?;
        let bound = self.frequency_bound(name, &p, &sc.frequency_bound)?;
        let mut cands = self.cover_points(name, &bound, &sc.frequency_bound)?;
        cands.extend(self.steady_state(name, &p, &s, sc.steady_state_alpha.as_ref())?);
        Ok(cands)
    }

    /// Stage 1: a root count 0 on `Re λ ≥ 0` at the base α (a claim of the certificate).
    fn half_plane_count(&self, name: &str) -> Result<(), StabilityRejection> {
        let base = Some(&self.base);
        let has_count = self.ctx.index.root_counts(name).iter().any(|r| {
            parse_dec_or_rational(&r.alpha[0]).ok().as_ref() == base
                && parse_dec_or_rational(&r.alpha[1]).ok().as_ref() == base
                && parse_dec_point(&r.rect.re_min).ok() == Some(Rational::new())
                && r.half_plane_radius.is_some()
                && r.count == 0
        });
        if has_count {
            Ok(())
        } else {
            Err(StabilityRejection::NoHalfPlaneCount {
                component: name.to_owned(),
                base: self.base.clone(),
            })
        }
    }

    /// Stage 2: the frequency bound `written`, re-proven here for α ∈ [0, α̂_hi]; its exact value.
    fn frequency_bound(
        &self,
        name: &str,
        p: &CharFn,
        written: &str,
    ) -> Result<Rational, StabilityRejection> {
        let b = parse_dec_or_rational(written).map_err(|e| {
            StabilityRejection::FrequencyBoundUnreadable {
                component: name.to_owned(),
                reason: e.to_string(),
            }
        })?;
        if b <= 0 {
            return Err(StabilityRejection::FrequencyBoundUnreadable {
                component: name.to_owned(),
                reason: "a frequency bound must be positive".into(),
            });
        }
        let bi = <Interval as RealScalar>::from_rational(&b, 53);
        let margin = super::roots::modulus_margin(p, &self.alphas, &Rational::new(), bi).map_err(
            |reason| StabilityRejection::FrequencyBoundFails {
                component: name.to_owned(),
                reason: reason.to_string(),
            },
        )?;
        if margin.is_nan() || margin <= 0.0 {
            return Err(StabilityRejection::FrequencyBoundNotProven {
                component: name.to_owned(),
                bound: written.to_owned(),
                alpha_hi: self.claim.alpha_hat[1].clone(),
            });
        }
        Ok(b)
    }

    /// Stage 3: a completeness claim reaching the bound; its critical points as candidates.
    fn cover_points(
        &self,
        name: &str,
        bound: &Rational,
        written: &str,
    ) -> Result<Vec<Candidate>, Rejection> {
        let cover = completeness_of(self.ctx, name)
            .ok_or_else(|| StabilityRejection::NoCover(name.to_owned()))?;
        if read_point("beta_max", &cover.beta_max)? < *bound {
            return Err(StabilityRejection::CoverShort {
                component: name.to_owned(),
                beta_max: cover.beta_max.clone(),
                bound: written.to_owned(),
            }
            .into());
        }
        if cover.count > self.ctx.cert.claims.len() {
            return Err(StabilityRejection::CoverCount(name.to_owned()).into());
        }
        let mut cands = Vec::with_capacity(cover.count);
        for n in 1..=cover.count {
            let c = critical_claim(self.ctx, name, n).ok_or_else(|| {
                StabilityRejection::PointMissing {
                    component: name.to_owned(),
                    n,
                }
            })?;
            cands.push(Candidate {
                lo: read_point("alpha", &c.alpha[0])?,
                hi: read_point("alpha", &c.alpha[1])?,
                component: name.to_owned(),
                n: Some(n),
            });
        }
        Ok(cands)
    }

    /// Stage 4, the steady state: the recorded α enclosing −Q(0)/R(0) (a candidate), or no
    /// root at λ = 0 for α ∈ [0, α̂_hi].
    fn steady_state(
        &self,
        name: &str,
        p: &CharFn,
        s: &Split,
        recorded: Option<&[String; 2]>,
    ) -> Result<Option<Candidate>, Rejection> {
        let own = steady_state_enclosure(s);
        match (recorded, own) {
            (Some(iv), Some(a)) => {
                let rec: Interval = parse_dec(iv, 53).map_err(|reason| Rejection::Unreadable {
                    field: "steady_state_alpha".into(),
                    reason,
                })?;
                if !a.subset(rec) {
                    return Err(StabilityRejection::SteadyStateNotEnclosed(name.to_owned()).into());
                }
                Ok(Some(Candidate {
                    lo: read_point("steady_state_alpha", &iv[0])?,
                    hi: read_point("steady_state_alpha", &iv[1])?,
                    component: name.to_owned(),
                    n: None,
                }))
            }
            (Some(_), None) => Err(StabilityRejection::R0MayVanish(name.to_owned()).into()),
            (None, own) => {
                // no root at λ = 0 for α ∈ [0, α̂_hi]: P(α, 0) = Q(0) + α R(0) ≠ 0 there
                // with a base α > 0, a steady state at α ≤ 0 is harmless on (0, α̂)
                let based = self.claim.base_alpha.is_some();
                let neg = own.is_some_and(|a| a.sup() < 0.0 || (based && a.sup() <= 0.0));
                if !neg {
                    let z = CInterval::new(Interval::zero(53), Interval::zero(53));
                    if p.eval::<CInterval>(&self.alphas, &z).re.contains_zero() {
                        return Err(StabilityRejection::SteadyState {
                            component: name.to_owned(),
                            alpha_hi: self.claim.alpha_hat[1].clone(),
                        }
                        .into());
                    }
                }
                Ok(None)
            }
        }
    }

    /// `alpha_hat = [min LO, min HI]` over the candidates, attained by the claim's first point,
    /// and the loss kind that point implies.
    fn check_alpha_hat(
        &self,
        cands: &[Candidate],
        lo_hat: &Rational,
        hi_hat: &Rational,
    ) -> Result<(), StabilityRejection> {
        let claim = self.claim;
        let lo_min = cands.iter().map(|c| &c.lo).min();
        let hi_min = cands.iter().map(|c| &c.hi).min();
        let (Some(lo_min), Some(hi_min)) = (lo_min, hi_min) else {
            return Err(StabilityRejection::NoCandidate);
        };
        if lo_min != lo_hat || hi_min != hi_hat {
            return Err(StabilityRejection::AlphaHatNotMin {
                lo: claim.alpha_hat[0].clone(),
                hi: claim.alpha_hat[1].clone(),
            });
        }
        let attains = cands.iter().any(|c| {
            c.hi == *hi_min && c.component == claim.first_component && c.n == claim.first_n
        });
        if !attains {
            return Err(StabilityRejection::FirstNotAttained);
        }
        let expected = if claim.first_n.is_some() {
            "hopf"
        } else {
            "steady_state"
        };
        if claim.loss != expected {
            return Err(StabilityRejection::Loss {
                found: claim.loss.clone(),
                expected,
            });
        }
        Ok(())
    }
}

/// The completeness claim of `comp` in the certificate, if any.
pub(crate) fn completeness_of<'a>(ctx: &'a Context, comp: &str) -> Option<&'a CompletenessClaim> {
    ctx.index.cover(comp)
}
