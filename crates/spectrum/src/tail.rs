//! Proven crossing tails (issue 10 §1): every critical point beyond a frequency bound B.
//!
//! For `P = Q + αR` with commensurate delays (unit g, period `T = 2π/g`), each function of the
//! proof is, after division by its leading power of β, a polynomial in `ε = 1/β` with
//! trigonometric coefficients in `θ = β mod T` (`charfn::axis_series`). The search covers one
//! period `[θ_s, θ_s + T]` by θ-boxes, each proven for every `ε ∈ [0, ε₀]` (uniform, including the
//! limit ε = 0) to hold no critical point (`Ĝ ≠ 0`; `Â > 0`: α < 0; a known zero of R with
//! `P = Q ≠ 0`) or exactly one simple critical point per period (monotone along the line
//! `β ↦ (β mod T, 1/β)`, sign change, `α > 0`, crossing expression of one sign). ε₀ shrinks (B
//! grows) until the proof succeeds; the head `0 < β ≤ B` is the critical set with completeness.
//! This is search: `verify::tail` re-checks every box from the record.

use inari::Interval;
use rayon::prelude::*;
use rug::Rational;

use super::axis::split_affine;
use super::critical::{CriticalError, Range};
use super::report::{certify_component, ComponentRun, Options};
use hopfcert_certificate::tail::{TailBox, TailBoxProof, TailClaim};
use hopfcert_certificate::{dec_pair_f64, parse_dec_point};
use hopfcert_charfn::axis_series::{delay_gcd, tail_functions, CompiledScaled, Scaled};
use hopfcert_charfn::{CharFn, Kernel};
use hopfcert_interval::real::f64_decimal_directed;
use hopfcert_interval::{f64_decimal, RealScalar};
use hopfcert_model::{Component, Model};

/// The compiled functions of the tail proof (double intervals).
pub struct TailEval {
    pub g: CompiledScaled<Interval>,
    pub g_theta: CompiledScaled<Interval>,
    pub line: CompiledScaled<Interval>,
    pub a: CompiledScaled<Interval>,
    pub d: CompiledScaled<Interval>,
    pub q: CompiledScaled<Interval>,
    /// the exact scaled forms (for reports)
    pub g_exact: Scaled,
    pub d_exact: Scaled,
    /// the largest |σ|/g among the θ-frequencies of Ĝ (features per period)
    pub frequency_index: f64,
    /// `Some(τ)` when every term of R has the kernel `(1 − e^{−λτ})/λ` with this τ
    pub r_zero_tau: Option<Rational>,
}

/// Why a tail was not proven (the reason is the user's message).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TailError {
    #[error("not certified: {0}")]
    NotCertified(String),
    #[error("bad request: {0}")]
    BadRequest(String),
}

fn nc(s: impl Into<String>) -> TailError {
    TailError::NotCertified(s.into())
}

/// The largest ratio `τ_max/g` (points per period, roughly) the search accepts.
pub const MAX_FREQUENCY_INDEX: f64 = 4096.0;
/// The largest B the automatic choice tries.
pub const MAX_B: f64 = 65536.0;

fn iv(x: f64) -> Interval {
    <Interval as RealScalar>::from_f64(x, 53)
}
fn ivb(a: f64, b: f64) -> Interval {
    <Interval as RealScalar>::from_f64_bounds(a, b, 53)
}
fn sign(x: &Interval) -> Option<i8> {
    RealScalar::sign(x)
}

/// Encloses `T = 2π/g`.
pub fn period_enclosure(g: &Rational) -> Interval {
    Interval::PI * iv(2.0) / <Interval as RealScalar>::from_rational(g, 53)
}

impl TailEval {
    /// Builds the functions for `p`; `Err` with the reason when the tail method does not apply.
    pub fn new(p: &CharFn) -> Result<(TailEval, Rational), TailError> {
        let split =
            split_affine(p).ok_or_else(|| nc("the characteristic function is not affine in α"))?;
        if split.r.terms.is_empty() {
            return Err(nc("P does not depend on α"));
        }
        let g = delay_gcd(p)
            .ok_or_else(|| nc("no delay: there is no periodic tail (finitely many roots)"))?;
        let tf = tail_functions(&split.q, &split.r)
            .ok_or_else(|| nc("a delay ranges over an interval"))?;
        let sc = |s: &hopfcert_charfn::axis_series::AxisSeries, what: &str| {
            s.scaled()
                .ok_or_else(|| nc(format!("{what} vanishes identically on the axis")))
        };
        let gs = sc(&tf.g, "g = Im(Q conj R)")?;
        let a = sc(&tf.a, "Re(Q conj R)")?;
        let d = sc(&tf.d, "the crossing expression")?;
        let q = sc(&tf.q, "Q")?;
        let gf = g.to_f64();
        let frequency_index =
            tf.g.sigmas()
                .iter()
                .map(|s| s.to_f64().abs() / gf)
                .fold(1.0, f64::max);
        if frequency_index > MAX_FREQUENCY_INDEX {
            return Err(nc(format!(
                "incommensurate delays (in effect): the common period T = 2π/{g} holds about \
                 {frequency_index:.0} oscillations of the critical equation, more than the \
                 {MAX_FREQUENCY_INDEX} this search handles"
            )));
        }
        let c = |s: &Scaled| s.compile::<Interval>(53);
        Ok((
            TailEval {
                g: c(&gs),
                g_theta: c(&gs.d_theta()),
                line: c(&gs.line_derivative()),
                a: c(&a),
                d: c(&d),
                q: c(&q),
                g_exact: gs,
                d_exact: d,
                frequency_index,
                r_zero_tau: split.r_zero_tau.clone().filter(|_| {
                    split
                        .r
                        .terms
                        .iter()
                        .all(|t| matches!(t.kernel, Kernel::Phi { .. }))
                }),
            },
            g,
        ))
    }

    /// What fails at ε = 0 near the narrow box `[lo, hi]` (for the "not certified" reason).
    fn diagnose(&self, lo: f64, hi: f64) -> String {
        let r = 1e-7 * lo.abs().max(hi.abs()).max(1.0);
        let (th, z) = (ivb(lo - r, hi + r), iv(0.0));
        let mut why = Vec::new();
        if self.g_theta.eval(&th, &z).re.contains_zero() {
            why.push("Ĝ(·, 0) has a multiple zero or a tangency (∂θĜ may vanish)");
        }
        if self.a.eval(&th, &z).re.contains_zero() {
            why.push("Re(Q R̄) may vanish (R = 0 or α = 0 on the zero curve)");
        }
        if self.d.eval(&th, &z).re.contains_zero() {
            why.push("the crossing expression may vanish (tangential crossing)");
        }
        if why.is_empty() {
            "no test succeeded".into()
        } else {
            why.join("; ")
        }
    }

    /// Encloses Ĝ on `th × e`: the natural enclosure intersected with the mean-value form.
    pub fn g_range(&self, th: Interval, e: Interval) -> Interval {
        let nat = self.g.eval(&th, &e).re;
        let m = iv(th.mid());
        let mv = self.g.eval(&m, &e).re + self.g_theta.eval(&th, &e).re * (th - m);
        RealScalar::intersect(&nat, &mv).unwrap_or(mv)
    }
}

/// Proven θ-boxes `(lo, hi, proof)`.
type Boxes = Vec<(f64, f64, TailBoxProof)>;

/// The outcome of one box test.
enum Outcome {
    Proven(TailBoxProof),
    Split,
}

/// Everything one attempt (one ε₀) found.
struct Partition {
    theta_start: f64,
    boxes: Boxes,
}

struct Ctx<'a> {
    ev: &'a TailEval,
    e: Interval,
    min_width: f64,
}

impl Ctx<'_> {
    fn rzero_in(&self, a: f64, b: f64) -> Option<(i64, Interval)> {
        let tau = self.ev.r_zero_tau.as_ref()?;
        let tau_i = <Interval as RealScalar>::from_rational(tau, 53);
        let step = Interval::PI * iv(2.0) / tau_i;
        // θ₀ = 2πj/τ in [a, b], enclosed exactly as `verify` encloses it
        let lo = (a / step.sup()).floor() as i64 - 1;
        let hi = (b / step.inf()).ceil() as i64 + 1;
        for j in lo..=hi {
            let t0 = Interval::PI * iv(2.0) * iv(j as f64) / tau_i;
            if t0.sup() < a || t0.inf() > b {
                continue;
            }
            return Some((j, t0));
        }
        None
    }

    fn test(&self, a: f64, b: f64) -> Outcome {
        let ev = self.ev;
        let th = ivb(a, b);
        let e = self.e;
        if !ev.g_range(th, e).contains_zero() {
            return Outcome::Proven(TailBoxProof::Exclude);
        }
        let av = ev.a.eval(&th, &e).re;
        if sign(&av) == Some(1) {
            return Outcome::Proven(TailBoxProof::AlphaNegative);
        }
        let lv = ev.line.eval(&th, &e).re;
        if let Some((j, t0)) = self.rzero_in(a, b) {
            if !RealScalar::interior(&t0, &th) || sign(&lv).is_none() {
                return Outcome::Split;
            }
            if ev.q.eval(&t0, &e).contains_zero() {
                return Outcome::Split;
            }
            return Outcome::Proven(TailBoxProof::RZero { j });
        }
        let (Some(_), Some(_)) = (sign(&lv), sign(&ev.g_theta.eval(&th, &e).re)) else {
            return Outcome::Split;
        };
        let (sa, sb) = (
            sign(&ev.g.eval(&iv(a), &e).re),
            sign(&ev.g.eval(&iv(b), &e).re),
        );
        match (sa, sb) {
            (Some(x), Some(y)) if x == -y => {}
            _ => return Outcome::Split,
        }
        if sign(&av) != Some(-1) {
            return Outcome::Split;
        }
        let Some(s) = sign(&ev.d.eval(&th, &e).re) else {
            return Outcome::Split;
        };
        let limit = self.limit_root(a, b, sa.unwrap_or(0));
        Outcome::Proven(TailBoxProof::Root {
            l: 0,
            sign: s,
            limit_root: [f64_decimal(limit.0), f64_decimal(limit.1)],
        })
    }

    /// The zero of `Ĝ(·, 0)` in `[a, b]` (strict signs `sa`, `−sa` at the ends) by bisection.
    fn limit_root(&self, a: f64, b: f64, sa: i8) -> (f64, f64) {
        let z = iv(0.0);
        let (mut lo, mut hi) = (a, b);
        for _ in 0..60 {
            if hi - lo < 1e-11 * lo.abs().max(1.0) {
                break;
            }
            let m = 0.5 * (lo + hi);
            if m <= lo || m >= hi {
                break;
            }
            match sign(&self.ev.g.eval(&iv(m), &z).re) {
                Some(s) if s == sa => lo = m,
                Some(_) => hi = m,
                None => break,
            }
        }
        (lo, hi)
    }

    /// Covers `[a, b]` by proven boxes, bisecting; `Err((lo, hi))` at the first box that fails at
    /// the minimal width.
    fn cover(&self, a: f64, b: f64) -> Result<Boxes, (f64, f64)> {
        let mut out = Vec::new();
        let mut stack = vec![(a, b)];
        while let Some((x, y)) = stack.pop() {
            match self.test(x, y) {
                Outcome::Proven(p) => out.push((x, y, p)),
                Outcome::Split => {
                    let m = 0.5 * (x + y);
                    if y - x < self.min_width || m <= x || m >= y {
                        return Err((x, y));
                    }
                    stack.push((m, y));
                    stack.push((x, m));
                }
            }
        }
        Ok(out)
    }
}

/// Why an attempt at one ε₀ failed.
struct Failure {
    lo: f64,
    hi: f64,
    /// the same box also fails with ε = 0 alone: a property of the limit equation
    intrinsic: bool,
}

/// One attempt at ε₀: the limit stage, one box per zero curve, the gaps, and the last box.
fn attempt(ev: &TailEval, period: Interval, eps0: f64) -> Result<Partition, Failure> {
    let t = period.mid();
    let w0 = t / (8.0 * ev.frequency_index.max(1.0)).ceil();
    let ctx = Ctx {
        ev,
        e: ivb(0.0, eps0),
        min_width: t * 1e-10,
    };
    let h = w0 / 4.0;
    let Some(ts) = find_theta_start(&ctx, w0, h) else {
        return Err(Failure {
            lo: -w0,
            hi: 0.0,
            intrinsic: false,
        });
    };
    let tm = ts + t - 0.5 * h;
    let te = ts + t + 0.5 * h;
    // stage 1: the limit equation alone (ε = 0) locates the zero curves' starting points
    let lim = Ctx {
        ev,
        e: iv(0.0),
        min_width: ctx.min_width,
    };
    let lim_boxes = cover_all(&lim, w0, ts, tm).map_err(|(lo, hi)| Failure {
        lo,
        hi,
        intrinsic: true,
    })?;
    let centres = limit_centres(&lim_boxes);
    // stage 2: one box per zero curve, centred on its limit root, as wide as its neighbours
    // allow (a zero curve sweeping across a fixed grid point would defeat every bisection)
    let roots = root_boxes(&ctx, &centres, ts, tm, w0)?;
    let mut boxes = fill_gaps(&ctx, roots, ts, tm, w0)?;
    // the last box around θ_s + T
    let last = ivb(tm, te);
    if ev.g_range(last, ctx.e).contains_zero() {
        return Err(Failure {
            lo: tm,
            hi: te,
            intrinsic: false,
        });
    }
    boxes.push((tm, te, TailBoxProof::Exclude));
    Ok(Partition {
        theta_start: ts,
        boxes,
    })
}

/// θ_s: a point left of 0 with Ĝ ≠ 0 on `[θ_s − h, θ_s + h]` for every ε (`None` if none found).
fn find_theta_start(ctx: &Ctx, w0: f64, h: f64) -> Option<f64> {
    for k in 1..200 {
        let th = -(w0 * 0.37 * k as f64);
        if !ctx.ev.g_range(ivb(th - h, th + h), ctx.e).contains_zero() {
            return Some(th);
        }
    }
    None
}

/// The end points of a grid on `[a, b]` with steps of at most `w0` (at least one step).
fn grid(w0: f64, a: f64, b: f64) -> Vec<f64> {
    let n = ((b - a) / w0).ceil().max(1.0) as usize;
    (0..=n)
        .map(|i| {
            if i == n {
                b
            } else {
                a + (b - a) * (i as f64 / n as f64)
            }
        })
        .collect()
}

/// Covers `[a, b]` by proven boxes, grid cell by grid cell in parallel; `Err` at the first failure.
fn cover_all(c: &Ctx, w0: f64, a: f64, b: f64) -> Result<Boxes, (f64, f64)> {
    let ends = grid(w0, a, b);
    let parts: Vec<_> = (0..ends.len() - 1)
        .into_par_iter()
        .map(|i| c.cover(ends[i], ends[i + 1]))
        .collect();
    let mut out = Vec::new();
    for p in parts {
        out.extend(p?);
    }
    Ok(out)
}

/// The limit roots' centres `(centre, lo, hi)` of the root boxes of the limit stage.
fn limit_centres(lim_boxes: &[(f64, f64, TailBoxProof)]) -> Vec<(f64, f64, f64)> {
    lim_boxes
        .iter()
        .filter_map(|(a, b, p)| match p {
            TailBoxProof::Root { limit_root, .. } => {
                let lo: f64 = limit_root[0].parse().ok()?;
                let hi: f64 = limit_root[1].parse().ok()?;
                Some((0.5 * (lo + hi), *a, *b))
            }
            _ => None,
        })
        .collect()
}

/// One proven root box per centre, as wide as its neighbours allow, halving until it is proven.
fn root_boxes(
    ctx: &Ctx,
    centres: &[(f64, f64, f64)],
    ts: f64,
    tm: f64,
    w0: f64,
) -> Result<Boxes, Failure> {
    let mut roots: Vec<(f64, f64, TailBoxProof)> = Vec::new();
    for (i, (c, _, _)) in centres.iter().enumerate() {
        let left = if i == 0 { ts } else { centres[i - 1].0 };
        let right = if i + 1 == centres.len() {
            tm
        } else {
            centres[i + 1].0
        };
        let mut h = 0.45 * (c - left).min(right - c).min(2.0 * w0);
        let mut done = None;
        while h > ctx.min_width {
            if let Outcome::Proven(p @ TailBoxProof::Root { .. }) = ctx.test(c - h, c + h) {
                done = Some((c - h, c + h, p));
                break;
            }
            h *= 0.5;
        }
        match done {
            Some(b) => roots.push(b),
            None => {
                return Err(Failure {
                    lo: c - 1e-9,
                    hi: c + 1e-9,
                    intrinsic: false,
                })
            }
        }
    }
    Ok(roots)
}

/// Covers the gaps between the root boxes on `[ts, tm]` and interleaves them with the root boxes.
fn fill_gaps(ctx: &Ctx, roots: Boxes, ts: f64, tm: f64, w0: f64) -> Result<Boxes, Failure> {
    let mut boxes = Vec::new();
    let mut at = ts;
    for r in roots
        .into_iter()
        .chain(std::iter::once((tm, tm, TailBoxProof::Exclude)))
    {
        if r.0 > at {
            boxes.extend(cover_all(ctx, w0, at, r.0).map_err(|(lo, hi)| Failure {
                lo,
                hi,
                intrinsic: false,
            })?);
        }
        at = r.1;
        if r.0 < r.1 {
            boxes.push(r);
        }
    }
    Ok(boxes)
}

/// A proven tail with its head.
#[derive(Clone, Debug)]
pub struct TailRun {
    pub claim: TailClaim,
    /// The head: the critical set up to `from_beta`, with crossings.
    pub head: ComponentRun,
    /// Encloses the limit value of the scaled crossing expression `D̂(θ̃_l, 0)` (the periodic
    /// limiting sequence Υ, up to a positive factor), per limit root.
    pub upsilon: Vec<Interval>,
    /// How many boxes of each kind (exclude, alpha_negative, r_zero, root).
    pub box_counts: [usize; 4],
}

/// Proves the tail of component `comp` of `model` (see [`TailClaim`] for what is guaranteed),
/// with B chosen automatically, and certifies the head up to B; `Err` with the reason otherwise.
pub fn certify_tail(model: &Model, comp: &Component) -> Result<TailRun, TailError> {
    certify_tail_from(model, comp, 0.0)
}

/// As [`certify_tail`], with the head bound B at least `min_beta` (so one completeness claim up
/// to B also serves a frequency bound below it, e.g. the stability windows').
pub fn certify_tail_from(
    model: &Model,
    comp: &Component,
    min_beta: f64,
) -> Result<TailRun, TailError> {
    let p = model.charfn(comp);
    let (ev, g) = TailEval::new(&p)?;
    let period = period_enclosure(&g);
    let t = period.mid();
    let mut b0 = 8.0f64;
    while b0 < 2.0 * t {
        b0 *= 2.0;
    }
    let mut last_reason = String::new();
    let part = loop {
        if b0 > MAX_B {
            return Err(nc(format!(
                "the uniform proof on [0, T] × [0, 1/B] did not succeed up to B = {MAX_B}: \
                 {last_reason}"
            )));
        }
        let eps0 = 1.0 / b0;
        match attempt(&ev, period, eps0) {
            Ok(p) => break p,
            Err(f) => {
                let where_ = format!("θ ∈ [{:.6}, {:.6}] (mod T)", f.lo, f.hi);
                if f.intrinsic {
                    return Err(nc(format!(
                        "the limit equation (ε = 0) is degenerate at {where_}: {} (a higher-order \
                         expansion would be needed)",
                        ev.diagnose(f.lo, f.hi)
                    )));
                }
                last_reason = format!("the box {where_} could not be decided for ε ≤ 1/{b0}");
                b0 *= 2.0;
            }
        }
    };
    let eps0 = 1.0 / b0;
    finish(model, comp, &ev, &g, period, part, (eps0, min_beta))
}

/// Places the junction and the head bound B, certifies the head up to B, and assembles the claim.
fn finish(
    model: &Model,
    comp: &Component,
    ev: &TailEval,
    g: &Rational,
    period: Interval,
    part: Partition,
    (eps0, min_beta): (f64, f64),
) -> Result<TailRun, TailError> {
    let (jlo, jhi) = junction_box(&part)?;
    let eps_s = f64_decimal_directed(eps0, rug::float::Round::Down);
    let eps_q = parse_dec_point(&eps_s).map_err(nc)?;
    let from = place_head_bound(period, (eps0, min_beta), &eps_q, jlo, jhi)?;
    let head = certify_head(model, comp, &from)?;
    let roots = reduced_roots(&part.boxes, period)?;
    let mut boxes = part.boxes;
    let (limit_roots, signs, upsilon) = number_roots(ev, &mut boxes, &roots);
    let m = comp.multiplicity;
    let crossing_numbers: Vec<i64> = signs.iter().map(|s| -(*s as i64) * m as i64).collect();
    let counts = box_counts(&boxes);
    let claim = TailClaim {
        component: comp.name.clone(),
        delay_unit: hopfcert_model::exact_string(g),
        period: dec_pair_f64(period),
        eps_max: eps_s,
        from_beta: from.1,
        head_count: head.points.len(),
        theta_start: f64_decimal(part.theta_start),
        boxes: boxes
            .into_iter()
            .map(|(lo, hi, proof)| TailBox {
                lo: f64_decimal(lo),
                hi: f64_decimal(hi),
                proof,
            })
            .collect(),
        points_per_period: signs.len(),
        limit_roots,
        sum_per_period: crossing_numbers.iter().sum(),
        crossing_numbers,
        signs,
        upsilon: upsilon.iter().map(|u| dec_pair_f64(*u)).collect(),
        multiplicity: m,
    };
    Ok(TailRun {
        claim,
        head,
        upsilon,
        box_counts: counts,
    })
}

/// The junction: the widest box that is not a root box.
fn junction_box(part: &Partition) -> Result<(f64, f64), TailError> {
    part.boxes
        .iter()
        .filter(|b| !matches!(b.2, TailBoxProof::Root { .. }))
        .map(|b| (b.0, b.1))
        .max_by(|x, y| (x.1 - x.0).total_cmp(&(y.1 - y.0)))
        .ok_or_else(|| nc("no box without a critical point"))
}

/// B = kT + the junction's middle (rounded down to a decimal) with B·ε₀ ≥ 1, B ≥ `min_beta`
/// and B mod T inside the junction box; returns B and its decimal.
fn place_head_bound(
    period: Interval,
    (eps0, min_beta): (f64, f64),
    eps_q: &Rational,
    jlo: f64,
    jhi: f64,
) -> Result<(f64, String), TailError> {
    let t = period.mid();
    let b0 = (1.0 / eps0).max(min_beta);
    let c = 0.5 * (jlo + jhi);
    let mut k = ((b0 - c) / t).ceil().max(1.0);
    loop {
        let bh = c + k * t;
        let s = f64_decimal_directed(bh, rug::float::Round::Down);
        let q = parse_dec_point(&s).map_err(nc)?;
        let qi = <Interval as RealScalar>::from_rational(&q, 53);
        let th = qi - period * iv(k);
        let ok_eps = Rational::from(&q * eps_q) >= 1;
        let ok_min = Rational::from_f64(min_beta).is_none_or(|m| q >= m);
        if ok_eps && ok_min && RealScalar::interior(&th, &ivb(jlo, jhi)) {
            return Ok((bh, s));
        }
        k += 1.0;
        if k > 1e9 {
            return Err(nc("could not place the head bound"));
        }
    }
}

/// Certifies the head (critical set with crossings) up to `from` and checks its cover ends there.
fn certify_head(
    model: &Model,
    comp: &Component,
    from: &(f64, String),
) -> Result<ComponentRun, TailError> {
    let head = certify_component(
        model,
        comp,
        Range::BetaMax(from.0),
        &Options {
            digits: None,
            crossing: true,
        },
    )
    .map_err(|e| match e {
        CriticalError::BadRequest(s) => nc(format!("the head up to B = {}: {s}", from.1)),
        e => nc(format!("the head up to B = {}: {e}", from.1)),
    })?;
    if head.completeness.beta_max != from.1 {
        return Err(nc(format!(
            "the head cover ends at {}, not at B = {}",
            head.completeness.beta_max, from.1
        )));
    }
    Ok(head)
}

/// The root boxes' limit roots reduced to `[0, T)`, sorted increasing, with their box indices.
fn reduced_roots(
    boxes: &[(f64, f64, TailBoxProof)],
    period: Interval,
) -> Result<Vec<(usize, Interval)>, TailError> {
    let mut roots: Vec<(usize, Interval)> = Vec::new();
    for (i, b) in boxes.iter().enumerate() {
        if let TailBoxProof::Root { limit_root, .. } = &b.2 {
            let lo: f64 = limit_root[0].parse().unwrap_or(f64::NAN);
            let hi: f64 = limit_root[1].parse().unwrap_or(f64::NAN);
            let r = if lo >= 0.0 {
                ivb(lo, hi)
            } else if hi < 0.0 {
                ivb(lo, hi) + period
            } else {
                return Err(nc("a limit root sits at θ = 0 (ambiguous reduction)"));
            };
            roots.push((i, r));
        }
    }
    roots.sort_by(|x, y| x.1.inf().total_cmp(&y.1.inf()));
    Ok(roots)
}

/// Numbers the root boxes in the order of `roots`; returns the limit roots, signs and Υ values.
fn number_roots(
    ev: &TailEval,
    boxes: &mut Boxes,
    roots: &[(usize, Interval)],
) -> (Vec<[String; 2]>, Vec<i8>, Vec<Interval>) {
    let mut limit_roots = Vec::new();
    let mut signs = Vec::new();
    let mut upsilon = Vec::new();
    for (l, (i, r)) in roots.iter().enumerate() {
        if let TailBoxProof::Root {
            l: ref mut ll,
            sign,
            ref limit_root,
        } = boxes[*i].2
        {
            *ll = l;
            signs.push(sign);
            let lr = ivb(
                limit_root[0].parse().unwrap_or(0.0),
                limit_root[1].parse().unwrap_or(0.0),
            );
            upsilon.push(ev.d.eval(&lr, &iv(0.0)).re);
        }
        limit_roots.push(dec_pair_f64(*r));
    }
    (limit_roots, signs, upsilon)
}

/// How many boxes of each kind (exclude, alpha_negative, r_zero, root).
fn box_counts(boxes: &[(f64, f64, TailBoxProof)]) -> [usize; 4] {
    let mut counts = [0usize; 4];
    for b in boxes {
        counts[match b.2 {
            TailBoxProof::Exclude => 0,
            TailBoxProof::AlphaNegative => 1,
            TailBoxProof::RZero { .. } => 2,
            TailBoxProof::Root { .. } => 3,
        }] += 1;
    }
    counts
}

impl TailRun {
    /// Appends the head's claims (critical points, completeness, root counts), the tail claim
    /// and the summary's `tail` entry (and `complete_up_to_beta`) to `cert`.
    pub fn add_to(&self, cert: &mut hopfcert_certificate::Certificate) {
        use hopfcert_certificate::Claim;
        for c in &self.head.points {
            cert.claims.push(Claim::CriticalPoint(c.clone()));
        }
        cert.claims
            .push(Claim::CriticalSetComplete(self.head.completeness.clone()));
        for r in &self.head.root_claims {
            cert.claims.push(Claim::RootCount(r.clone()));
        }
        let signs = hopfcert_certificate::tail::head_signs(
            &self.claim.component,
            self.claim.head_count,
            &cert.claims,
        );
        if let Some(s) = cert.summary.spectrum_mut() {
            s.critical_points.get_or_insert_with(Vec::new).extend(
                self.head
                    .points
                    .iter()
                    .map(hopfcert_certificate::summary::CriticalPointEntry::of),
            );
            s.complete_up_to_beta = Some(self.head.completeness.beta_max.clone());
            s.tail = Some(hopfcert_certificate::tail::TailEntry::of(
                &self.claim,
                signs,
            ));
        }
        cert.claims.push(Claim::Tail(self.claim.clone()));
    }
}
