//! Re-checking root-count claims (trusted base): re-walks the stored contour subdivision.
//!
//! The argument principle made exact. Every piece of the boundary carries a label c naming an
//! open half-plane `{z : Re(conj(u_c) z) > 0}` with an exact Gaussian-integer normal u_c
//! ([`NORMALS`](hopfcert_certificate::roots::NORMALS): sixteen directions with strictly increasing
//! arguments, u_{c+8} = −u_c), checked to contain the image of the piece (a rigorous lower bound
//! of Re(conj(u_c)·P) > 0 on the piece).
//! On piece k a continuous branch of arg P stays in the open arc of length π centred at a lifted
//! normal direction C_k. Consecutive pieces share an endpoint whose value lies in both arcs, so
//! |C_{k+1} − C_k| < π; by the monotonicity of the normals' arguments the step is the
//! representative in {−7, …, 7} of the label difference mod 16, measured in index units (a
//! difference of 8 — opposite half-planes — is impossible and rejected). Around the closed contour
//! the index steps sum to 16 × the winding number, an exact integer; by the argument principle
//! (P is entire and, by the piece checks, zero-free on the contour) that is the number of roots
//! inside, with multiplicity.
//!
//! The search (`spectrum::roots`) uses [`piece_image`], [`PieceImage::best_label`] and
//! [`winding_steps`] from here, so what it accepts this checker accepts bit for bit; this file
//! depends only on `interval`, `charfn`, `model` and the certificate types.

use inari::Interval;
use rayon::prelude::*;
use rug::Rational;

use hopfcert_certificate::roots::{Label, RootCountClaim, Side};
use hopfcert_charfn::{CharFn, Compiled, RatInterval};
use hopfcert_interval::consts::{HALF, ONE, ZERO};
use hopfcert_interval::{point, CInterval, RealScalar};
use hopfcert_model::number::parse_exact;
use hopfcert_model::Model;

/// Checks a [`RootCountClaim`] against `model`: rebuilds the component's characteristic function,
/// checks that the stored pieces tile the rectangle's boundary (exact rationals, counterclockwise,
/// or its upper half with `conjugate_symmetric`), re-evaluates P on every piece, checks each label
/// and recomputes the winding number from the labels; with `half_plane_radius`, also re-proves the
/// a-priori modulus bound ([`modulus_margin`]). `Ok(())` only if the claim is proven; otherwise
/// the reason (which piece, which check). Depends on nothing in `spectrum`.
pub fn check_root_count(claim: &RootCountClaim, model: &Model) -> Result<(), String> {
    let comp = model
        .component(&claim.component)
        .map_err(|e| format!("root count: {e}"))?;
    check_root_count_charfn(claim, &model.charfn(comp))
}

/// As [`check_root_count`], for an explicit characteristic function `f` (the claim's `component`
/// field is not used).
pub fn check_root_count_charfn(claim: &RootCountClaim, f: &CharFn) -> Result<(), String> {
    let q = |s: &str, what: &str| parse_exact(s).map_err(|e| format!("root count: {what}: {e}"));
    let alpha = RatInterval {
        lo: q(&claim.alpha[0], "alpha[0]")?,
        hi: q(&claim.alpha[1], "alpha[1]")?,
    };
    if alpha.lo > alpha.hi {
        return Err("root count: alpha: LO > HI".into());
    }
    let re_min = q(&claim.rect.re_min, "rect.re_min")?;
    let re_max = q(&claim.rect.re_max, "rect.re_max")?;
    let im_min = q(&claim.rect.im_min, "rect.im_min")?;
    let im_max = q(&claim.rect.im_max, "rect.im_max")?;
    if re_min >= re_max || im_min >= im_max {
        return Err("root count: empty rectangle (need re_min < re_max, im_min < im_max)".into());
    }
    let zero = Rational::new();
    let sym = claim.conjugate_symmetric;
    if sym && Rational::from(-&im_min) != im_max {
        return Err("root count: conjugate_symmetric needs im_min = -im_max".into());
    }
    // (side, fixed coordinate, start, end) of each stored side, in the order of traversal.
    let lower = if sym { &zero } else { &im_min };
    let mut expected = Vec::new();
    if !sym {
        expected.push((Side::Bottom, &im_min, &re_min, &re_max));
    }
    expected.push((Side::Right, &re_max, lower, &im_max));
    expected.push((Side::Top, &im_max, &re_max, &re_min));
    expected.push((Side::Left, &re_min, &im_max, lower));
    if claim.edges.len() != expected.len() {
        return Err(format!(
            "root count: {} sides stored, expected {}",
            claim.edges.len(),
            expected.len()
        ));
    }

    // Parse and check the structure; collect every piece as a box.
    let mut pieces: Vec<(usize, usize, CInterval, Label)> = Vec::new();
    for (ei, (edge, (side, fixed, start, end))) in claim.edges.iter().zip(&expected).enumerate() {
        let name = side.as_str();
        if edge.side != *side {
            return Err(format!(
                "root count: side {ei} is `{}`, expected `{name}`",
                edge.side.as_str()
            ));
        }
        let fx = q(&edge.fixed, name)?;
        if &fx != *fixed {
            return Err(format!(
                "root count: {name}: fixed coordinate {fx} is not {fixed}"
            ));
        }
        let pts = edge
            .points
            .iter()
            .map(|s| q(s, name))
            .collect::<Result<Vec<_>, _>>()?;
        let labels = edge
            .labels
            .chars()
            .map(|c| {
                Label::from_char(c).ok_or_else(|| {
                    format!("root count: {name}: bad label `{c}` (a hex digit 0-9, a-f)")
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        if pts.len() < 2 || labels.len() != pts.len() - 1 {
            return Err(format!(
                "root count: {name}: {} points and {} labels (need n+1 points for n >= 1 labels)",
                pts.len(),
                labels.len()
            ));
        }
        if &pts[0] != *start || &pts[pts.len() - 1] != *end {
            return Err(format!(
                "root count: {name}: the pieces must run from {start} to {end}"
            ));
        }
        let increasing = start < end;
        for (k, w) in pts.windows(2).enumerate() {
            let ok = if increasing { w[0] < w[1] } else { w[0] > w[1] };
            if !ok {
                return Err(format!(
                    "root count: {name}: points {k} and {} are not strictly monotone",
                    k + 1
                ));
            }
        }
        let fixed_iv = rational_interval(&fx);
        let ivs: Vec<Interval> = pts.iter().map(rational_interval).collect();
        for (k, l) in labels.iter().enumerate() {
            let bx = piece_box(*side, fixed_iv, ivs[k], ivs[k + 1]);
            pieces.push((ei, k, bx, *l));
        }
    }

    let alpha_iv = alpha_interval(&alpha);
    let compiled = f.compile::<Interval>(53);
    // The a-priori modulus bound that extends the count to the half-plane Re λ ≥ re_min.
    if let Some(rs) = &claim.half_plane_radius {
        let r = q(rs, "half_plane_radius")?;
        if r <= 0 || re_max < r || im_max < r || Rational::from(-&im_min) < r {
            return Err(format!(
                "root count: half_plane_radius {r} is not covered by the rectangle"
            ));
        }
        let m = modulus_margin(f, &alpha_iv, &re_min, rational_interval(&r))
            .map_err(|e| format!("root count: half-plane bound: {e}"))?;
        if m.is_nan() || m <= 0.0 {
            return Err(format!(
                "root count: half-plane bound: |λ| < {r} for roots with Re λ ≥ {re_min} is not proven"
            ));
        }
    }

    // Every piece's image lies in its half-plane.
    let bad = pieces
        .par_iter()
        .find_first(|(_, _, bx, l)| !piece_image(&compiled, &alpha_iv, bx).proves(*l));
    if let Some((ei, k, bx, l)) = bad {
        return Err(format!(
            "root count: {} piece {k} (Re λ in [{}, {}], Im λ in [{}, {}]): the image is not \
             proven to lie in half-plane {}",
            claim.edges[*ei].side.as_str(),
            bx.re.inf(),
            bx.re.sup(),
            bx.im.inf(),
            bx.im.sup(),
            l.as_char()
        ));
    }

    // The winding number from the labels alone. With conjugate symmetry the lower half is the
    // mirror image of the stored upper half, traversed backwards: every function of the term
    // language has real coefficients (rational intervals, real α, rational delays), so the image of
    // the mirrored piece is the conjugate of the stored piece's image and lies in the conjugate
    // half-plane.
    let mut seq: Vec<Label> = pieces.iter().map(|p| p.3).collect();
    if sym {
        let mirror: Vec<Label> = seq.iter().rev().map(|l| l.conj()).collect();
        seq.extend(mirror);
    }
    let steps = winding_steps(&seq)?;
    let claimed = i64::try_from(claim.count).map_err(|_| "root count: count too large")?;
    if steps != i64::from(Label::N) * claimed {
        return Err(format!(
            "root count: the labels give winding number {steps}/16, the claim says {}",
            claim.count
        ));
    }
    Ok(())
}

/// The smallest interval of doubles containing the rational `q`.
pub fn rational_interval(q: &Rational) -> Interval {
    <Interval as RealScalar>::from_rational(q, 53)
}

/// The smallest interval of doubles containing the rational interval `alpha`.
pub fn alpha_interval(alpha: &RatInterval) -> Interval {
    <Interval as RealScalar>::from_rat(alpha, 53)
}

/// The box containing the segment of side `side` with fixed coordinate in `fixed` and moving
/// coordinate from a point of `a` to a point of `b`.
pub fn piece_box(side: Side, fixed: Interval, a: Interval, b: Interval) -> CInterval {
    let moving = a.convex_hull(b);
    if side.is_horizontal() {
        CInterval {
            re: moving,
            im: fixed,
        }
    } else {
        CInterval {
            re: fixed,
            im: moving,
        }
    }
}

/// Enclosures of P(α, ·) on a box: the value and derivatives at its midpoint m, and the value
/// and first and second derivatives on the whole box, for every α in the α-interval.
#[derive(Clone, Copy, Debug)]
pub struct PieceImage {
    /// P(m), P_λ(m)
    pub v_m: CInterval,
    pub d_m: CInterval,
    /// P(bx), P_λ(bx), P_λλ(bx)
    pub v_b: CInterval,
    pub d_b: CInterval,
    pub dd_b: CInterval,
    /// bx − m and its square
    pub s: CInterval,
    pub s2: CInterval,
}

/// The jets of `f` (compiled at 53 bits) at the midpoint of `bx` and on `bx`, for α in `alpha`.
pub fn piece_image(f: &Compiled<Interval>, alpha: &Interval, bx: &CInterval) -> PieceImage {
    let m = bx.mid();
    let jm = f.eval_jet::<CInterval>(alpha, &m);
    let jb = f.eval_jet::<CInterval>(alpha, bx);
    let s = *bx - m;
    PieceImage {
        v_m: jm.v,
        d_m: jm.d_l,
        v_b: jb.v,
        d_b: jb.d_l,
        dd_b: jb.d_ll,
        s,
        s2: s.sqr(),
    }
}

/// Contains Re(conj(u)·z) for every z in `z`, u = p + iq exact.
pub fn along(u: (i32, i32), z: &CInterval) -> Interval {
    let p = point(f64::from(u.0));
    let q = point(f64::from(u.1));
    p * z.re + q * z.im
}

/// Contains Re(conj(u)·a·s) for all a in `a`, s in `s` (linear in the parts of s, so the
/// cancellation along u is kept).
pub fn along_product(u: (i32, i32), a: &CInterval, s: &CInterval) -> Interval {
    let p = point(f64::from(u.0));
    let q = point(f64::from(u.1));
    // w = conj(u)·a = (p − iq)(x + iy) = (px + qy) + i(py − qx)
    let w_re = p * a.re + q * a.im;
    let w_im = p * a.im - q * a.re;
    w_re * s.re - w_im * s.im
}

impl PieceImage {
    /// A lower bound of Re(conj(u_c)·P(α, λ)) over the box and the α-interval: the best of the
    /// direct enclosure, the mean-value form P(m) + P_λ(bx)(λ − m) and the Taylor form
    /// P(m) + P_λ(m)(λ − m) + ½P_λλ(bx)(λ − m)² (integral remainder along the segment from m,
    /// which stays in the box), each projected on u_c before any rounding to a box.
    pub fn lower_bound(&self, l: Label) -> f64 {
        let u = l.normal();
        let half = HALF;
        let direct = along(u, &self.v_b);
        let mean_value = along(u, &self.v_m) + along_product(u, &self.d_b, &self.s);
        let taylor = along(u, &self.v_m)
            + along_product(u, &self.d_m, &self.s)
            + along_product(u, &self.dd_b.scale(&half), &self.s2);
        [direct, mean_value, taylor]
            .iter()
            .filter(|x| !x.is_empty())
            .map(|x| x.inf())
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// `true` only if the image of the box lies in the open half-plane `l`.
    pub fn proves(&self, l: Label) -> bool {
        self.lower_bound(l) > 0.0
    }

    /// The index of the label direction nearest to the argument of the midpoint value P(m) (a
    /// guess, not a proof); `None` when that value is zero or not finite.
    pub fn nearest_label(&self) -> Option<u8> {
        let (x, y) = (self.v_m.re.mid(), self.v_m.im.mid());
        if !(x.is_finite() && y.is_finite()) || (x == 0.0 && y == 0.0) {
            return None;
        }
        let n = f64::from(Label::N);
        Some(
            (y.atan2(x) / std::f64::consts::TAU * n)
                .round()
                .rem_euclid(n) as u8,
        )
    }

    /// A label whose half-plane provably contains the image, among the three directions nearest
    /// to the argument of P(m) (the one with the largest normalised margin); `None` if none of
    /// them works, e.g. if P may vanish on the box.
    pub fn best_label(&self) -> Option<Label> {
        let c = self.nearest_label()?;
        [c, (c + 1) % Label::N, (c + Label::N - 1) % Label::N]
            .into_iter()
            .filter_map(Label::new)
            .map(|l| {
                let (p, q) = l.normal();
                (l, self.lower_bound(l) / f64::from(p * p + q * q).sqrt())
            })
            .filter(|(_, m)| *m > 0.0)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(l, _)| l)
    }
}

/// The sum of the index steps between cyclically consecutive labels of a closed contour
/// (16 × its winding number, see the module doc); an error if two consecutive labels are opposite.
pub fn winding_steps(labels: &[Label]) -> Result<i64, String> {
    if labels.is_empty() {
        return Err("root count: no pieces".into());
    }
    let n = labels.len();
    let big = i64::from(Label::N);
    let mut sum = 0i64;
    for k in 0..n {
        let a = i64::from(labels[k].index());
        let b = i64::from(labels[(k + 1) % n].index());
        let d = (b - a).rem_euclid(big);
        if d == big / 2 {
            return Err(format!(
                "root count: pieces {k} and {} have opposite labels {} and {}",
                (k + 1) % n,
                labels[k].as_char(),
                labels[(k + 1) % n].as_char()
            ));
        }
        sum += if d > big / 2 { d - big } else { d };
    }
    if sum.rem_euclid(big) != 0 {
        return Err(format!(
            "root count: index steps {sum} not a multiple of 16"
        ));
    }
    Ok(sum)
}

/// A lower bound of `g(r) = |D|_min − Σ_d B_d r^{d−n}` for the characteristic function `f` on the
/// half-plane `Re λ ≥ s`, for every α in `alpha`, at every radius in `r` (r > 0).
///
/// Write P = λⁿ·D(λ) + (terms of lower degree), where D collects the top-degree terms (a constant
/// plus exponentials c_τ e^{−λτ}; a distributed kernel λ^{k}(1 − e^{−λτ})/λ has degree k − 1), and
/// bound each lower term by B_d |λ|^d using |e^{−λτ}| ≤ e^{−sτ}. Then |P(λ)| ≥ |λ|ⁿ g(|λ|) with g
/// increasing, so `g(R) > 0` proves: every root with Re λ ≥ s has |λ| < R. Returns an error if D is
/// not proven bounded away from 0 on the half-plane (e.g. a neutral kind with |γ| e^{−sτ1} ≥ 1)
/// or if a delay is negative.
pub fn modulus_margin(
    f: &CharFn,
    alpha: &Interval,
    s: &Rational,
    r: Interval,
) -> Result<f64, String> {
    use hopfcert_charfn::Kernel;
    use std::collections::BTreeMap;
    let s_iv = rational_interval(s);
    let zero = ZERO;
    let one = ONE;
    // |e^{−λτ}| ≤ e^{−sτ} on Re λ ≥ s, τ ≥ 0.
    let exp_bound = |tau: &Rational| (-(s_iv * rational_interval(tau))).exp();
    // (degree, constant part, exponential parts by τ, or a bound B for a lower-degree term)
    struct Part {
        deg: i64,
        konst: Interval,
        exps: Vec<(Rational, Interval)>,
        bound: Interval,
    }
    let mut parts = Vec::new();
    for t in &f.terms {
        let mut c = zero;
        for a in t.coeff.iter().rev() {
            c = c * *alpha + alpha_interval(a);
        }
        if c.inf() == 0.0 && c.sup() == 0.0 {
            continue;
        }
        let k = i64::from(t.power);
        let cmag = Interval::from_f64_bounds(0.0, c.mag(), 53);
        let part = match &t.kernel {
            Kernel::One => Part {
                deg: k,
                konst: c,
                exps: vec![],
                bound: cmag,
            },
            Kernel::Exp { tau } => {
                if *tau < 0 {
                    return Err(format!("a negative delay {tau} (advanced term)"));
                }
                if *tau == 0 {
                    Part {
                        deg: k,
                        konst: c,
                        exps: vec![],
                        bound: cmag,
                    }
                } else {
                    let b = cmag * exp_bound(tau);
                    Part {
                        deg: k,
                        konst: zero,
                        exps: vec![(tau.clone(), c)],
                        bound: b,
                    }
                }
            }
            Kernel::Phi { tau } => {
                if *tau < 0 {
                    return Err(format!("a negative window {tau}"));
                }
                if *tau == 0 {
                    continue;
                }
                // λ^k (1 − e^{−λτ})/λ: degree k − 1, |·| ≤ |c| (1 + e^{−sτ}) |λ|^{k−1}.
                let b = cmag * (one + exp_bound(tau));
                Part {
                    deg: k - 1,
                    konst: c,
                    exps: vec![(tau.clone(), -c)],
                    bound: b,
                }
            }
        };
        parts.push(part);
    }
    let n = parts
        .iter()
        .map(|p| p.deg)
        .max()
        .ok_or("the characteristic function has no terms")?;
    if n < 0 {
        return Err("no term of degree ≥ 0 in λ".into());
    }
    let mut konst = zero;
    let mut exps: BTreeMap<Rational, Interval> = BTreeMap::new();
    let mut lower = zero;
    for p in &parts {
        if p.deg == n {
            konst += p.konst;
            for (tau, c) in &p.exps {
                let e = exps.entry(tau.clone()).or_insert(zero);
                *e += *c;
            }
        } else {
            // B_d r^{d−n} = B_d / r^{n−d}
            let pw = u32::try_from(n - p.deg).map_err(|_| "degree overflow")?;
            lower += p.bound / r.powi(pw as i32);
        }
    }
    let mut kappa = point(konst.mig());
    for (tau, c) in &exps {
        kappa -= Interval::from_f64_bounds(0.0, c.mag(), 53) * exp_bound(tau);
    }
    if kappa.inf().is_nan() || kappa.inf() <= 0.0 {
        return Err(format!(
            "the top-degree part D(λ) of P = λ^{n} D(λ) + … is not proven bounded away from 0 on \
             Re λ ≥ {s} (lower bound {:.3e}; for the neutral kind this needs |γ| e^(-s·τ1) < 1: the \
             difference operator must be stable)",
            kappa.inf()
        ));
    }
    Ok((kappa - lower).inf())
}
