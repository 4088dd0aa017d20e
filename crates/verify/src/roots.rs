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
use hopfcert_interval::directed::{add, mul, sub};
use hopfcert_interval::{point, CInterval, RealScalar};
use hopfcert_model::number::{parse_exact, NumberError};
use hopfcert_model::Model;

/// Why a root-count claim is not accepted: which field, side, piece or check.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RootCountRejection {
    #[error("root count: {0}")]
    Component(String),
    #[error("root count: {field}: {reason}")]
    Unreadable { field: String, reason: NumberError },
    #[error("root count: alpha: LO > HI")]
    AlphaReversed,
    #[error("root count: empty rectangle (need re_min < re_max, im_min < im_max)")]
    EmptyRect,
    #[error("root count: conjugate_symmetric needs im_min = -im_max")]
    NotSymmetric,
    #[error("root count: {stored} sides stored, expected {expected}")]
    SideCount { stored: usize, expected: usize },
    #[error("root count: side {index} is `{found}`, expected `{expected}`")]
    Side {
        index: usize,
        found: &'static str,
        expected: &'static str,
    },
    #[error("root count: {side}: fixed coordinate {found} is not {expected}")]
    Fixed {
        side: &'static str,
        found: Rational,
        expected: Rational,
    },
    #[error("root count: {side}: bad label `{label}` (a hex digit 0-9, a-f)")]
    Label { side: &'static str, label: char },
    #[error(
        "root count: {side}: {points} points and {labels} labels (need n+1 points for n >= 1 labels)"
    )]
    PieceCount {
        side: &'static str,
        points: usize,
        labels: usize,
    },
    #[error("root count: {side}: the pieces must run from {start} to {end}")]
    Ends {
        side: &'static str,
        start: Rational,
        end: Rational,
    },
    #[error("root count: {side}: points {k} and {next} are not strictly monotone")]
    NotMonotone {
        side: &'static str,
        k: usize,
        next: usize,
    },
    #[error("root count: half_plane_radius {0} is not covered by the rectangle")]
    RadiusNotCovered(Rational),
    #[error("root count: half-plane bound: {0}")]
    Bound(MarginError),
    #[error(
        "root count: half-plane bound: |λ| < {radius} for roots with Re λ ≥ {re_min} is not proven"
    )]
    BoundNotProven { radius: Rational, re_min: Rational },
    #[error(
        "root count: {side} piece {k} (Re λ in [{re_lo}, {re_hi}], Im λ in [{im_lo}, {im_hi}]): the image is not \
         proven to lie in half-plane {label}"
    )]
    Image {
        side: &'static str,
        k: usize,
        re_lo: f64,
        re_hi: f64,
        im_lo: f64,
        im_hi: f64,
        label: char,
    },
    #[error("{0}")]
    Winding(WindingError),
    #[error("root count: count too large")]
    CountTooLarge,
    #[error("root count: the labels give winding number {steps}/16, the claim says {claimed}")]
    Count { steps: i64, claimed: u64 },
}

/// Certified iff the root-count claim re-checks against `model` (see [`root_count`]); the
/// reason as text otherwise (the form `verify`'s report keeps).
pub fn check_root_count(claim: &RootCountClaim, model: &Model) -> Result<(), String> {
    root_count(claim, model).map_err(|e| e.to_string())
}

/// Checks a [`RootCountClaim`] against `model`: rebuilds the component's characteristic function,
/// checks that the stored pieces tile the rectangle's boundary (exact rationals, counterclockwise,
/// or its upper half with `conjugate_symmetric`), re-evaluates P on every piece, checks each label
/// and recomputes the winding number from the labels; with `half_plane_radius`, also re-proves the
/// a-priori modulus bound ([`modulus_margin`]). `Ok(())` only if the claim is proven; otherwise
/// the reason (which piece, which check). Depends on nothing in `spectrum`.
pub fn root_count(claim: &RootCountClaim, model: &Model) -> Result<(), RootCountRejection> {
    let comp = model
        .component(&claim.component)
        .map_err(|e| RootCountRejection::Component(e.to_string()))?;
    check_root_count_charfn(claim, &model.charfn(comp))
}

/// A recorded rational of a root-count claim, naming the field when it does not read.
fn read(s: &str, field: &str) -> Result<Rational, RootCountRejection> {
    parse_exact(s).map_err(|reason| RootCountRejection::Unreadable {
        field: field.to_owned(),
        reason,
    })
}

/// The claim's rectangle, read exactly.
struct RectQ {
    re_min: Rational,
    re_max: Rational,
    im_min: Rational,
    im_max: Rational,
}

/// A piece of the stored contour: its side's index, its index on the side, its box, its label.
type StoredPiece = (usize, usize, CInterval, Label);

/// As [`root_count`], for an explicit characteristic function `f` (the claim's `component`
/// field is not used).
pub fn check_root_count_charfn(
    claim: &RootCountClaim,
    f: &CharFn,
) -> Result<(), RootCountRejection> {
    let alpha = RatInterval {
        lo: read(&claim.alpha[0], "alpha[0]")?,
        hi: read(&claim.alpha[1], "alpha[1]")?,
    };
    if alpha.lo > alpha.hi {
        return Err(RootCountRejection::AlphaReversed);
    }
    let rect = RectQ {
        re_min: read(&claim.rect.re_min, "rect.re_min")?,
        re_max: read(&claim.rect.re_max, "rect.re_max")?,
        im_min: read(&claim.rect.im_min, "rect.im_min")?,
        im_max: read(&claim.rect.im_max, "rect.im_max")?,
    };
    if rect.re_min >= rect.re_max || rect.im_min >= rect.im_max {
        return Err(RootCountRejection::EmptyRect);
    }
    let sym = claim.conjugate_symmetric;
    if sym && Rational::from(-&rect.im_min) != rect.im_max {
        return Err(RootCountRejection::NotSymmetric);
    }
    let pieces = read_contour(claim, &rect)?;
    let alpha_iv = alpha_interval(&alpha);
    if let Some(rs) = &claim.half_plane_radius {
        check_half_plane(f, &alpha_iv, &rect, &read(rs, "half_plane_radius")?)?;
    }
    check_images(claim, &f.compile::<Interval>(53), &alpha_iv, &pieces)?;
    check_winding(claim, &pieces)
}

/// The stored sides, checked to tile the boundary of `rect` (or its upper half) in order, each
/// from its start to its end with strictly monotone points; every piece as a box.
fn read_contour(
    claim: &RootCountClaim,
    rect: &RectQ,
) -> Result<Vec<StoredPiece>, RootCountRejection> {
    let zero = Rational::new();
    let sym = claim.conjugate_symmetric;
    // (side, fixed coordinate, start, end) of each stored side, in the order of traversal.
    let lower = if sym { &zero } else { &rect.im_min };
    let mut expected = Vec::new();
    if !sym {
        expected.push((Side::Bottom, &rect.im_min, &rect.re_min, &rect.re_max));
    }
    expected.push((Side::Right, &rect.re_max, lower, &rect.im_max));
    expected.push((Side::Top, &rect.im_max, &rect.re_max, &rect.re_min));
    expected.push((Side::Left, &rect.re_min, &rect.im_max, lower));
    if claim.edges.len() != expected.len() {
        return Err(RootCountRejection::SideCount {
            stored: claim.edges.len(),
            expected: expected.len(),
        });
    }
    let mut pieces = Vec::new();
    for (ei, (edge, (side, fixed, start, end))) in claim.edges.iter().zip(&expected).enumerate() {
        if edge.side != *side {
            return Err(RootCountRejection::Side {
                index: ei,
                found: edge.side.as_str(),
                expected: side.as_str(),
            });
        }
        let fx = read(&edge.fixed, side.as_str())?;
        if &fx != *fixed {
            return Err(RootCountRejection::Fixed {
                side: side.as_str(),
                found: fx,
                expected: (*fixed).clone(),
            });
        }
        let (pts, labels) = read_side(edge, *side, start, end)?;
        let fixed_iv = rational_interval(&fx);
        let ivs: Vec<Interval> = pts.iter().map(rational_interval).collect();
        for (k, l) in labels.iter().enumerate() {
            let bx = piece_box(*side, fixed_iv, ivs[k], ivs[k + 1]);
            pieces.push((ei, k, bx, *l));
        }
    }
    Ok(pieces)
}

/// One side's points (from `start` to `end`, strictly monotone) and labels (one per piece).
fn read_side(
    edge: &hopfcert_certificate::roots::EdgeRecord,
    side: Side,
    start: &Rational,
    end: &Rational,
) -> Result<(Vec<Rational>, Vec<Label>), RootCountRejection> {
    let name = side.as_str();
    let pts = edge
        .points
        .iter()
        .map(|s| read(s, name))
        .collect::<Result<Vec<_>, _>>()?;
    let labels = edge
        .labels
        .chars()
        .map(|c| {
            Label::from_char(c).ok_or(RootCountRejection::Label {
                side: name,
                label: c,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if pts.len() < 2 || labels.len() != pts.len() - 1 {
        return Err(RootCountRejection::PieceCount {
            side: name,
            points: pts.len(),
            labels: labels.len(),
        });
    }
    if pts.first() != Some(start) || pts.last() != Some(end) {
        return Err(RootCountRejection::Ends {
            side: name,
            start: start.clone(),
            end: end.clone(),
        });
    }
    let increasing = start < end;
    for (k, w) in pts.windows(2).enumerate() {
        let ok = if increasing { w[0] < w[1] } else { w[0] > w[1] };
        if !ok {
            return Err(RootCountRejection::NotMonotone {
                side: name,
                k,
                next: k + 1,
            });
        }
    }
    Ok((pts, labels))
}

/// The a-priori modulus bound that extends the count to the half-plane `Re λ ≥ re_min`: the
/// radius lies inside the rectangle and every root there has `|λ| < radius` (proven).
fn check_half_plane(
    f: &CharFn,
    alpha: &Interval,
    rect: &RectQ,
    r: &Rational,
) -> Result<(), RootCountRejection> {
    if *r <= 0 || rect.re_max < *r || rect.im_max < *r || Rational::from(-&rect.im_min) < *r {
        return Err(RootCountRejection::RadiusNotCovered(r.clone()));
    }
    let m = modulus_margin(f, alpha, &rect.re_min, rational_interval(r))
        .map_err(RootCountRejection::Bound)?;
    if m.is_nan() || m <= 0.0 {
        return Err(RootCountRejection::BoundNotProven {
            radius: r.clone(),
            re_min: rect.re_min.clone(),
        });
    }
    Ok(())
}

/// Every piece's image lies in its labelled half-plane (the first failing piece otherwise).
fn check_images(
    claim: &RootCountClaim,
    compiled: &Compiled<Interval>,
    alpha: &Interval,
    pieces: &[StoredPiece],
) -> Result<(), RootCountRejection> {
    let bad = pieces
        .par_iter()
        .find_first(|(_, _, bx, l)| !piece_image(compiled, alpha, bx).proves(*l));
    match bad {
        None => Ok(()),
        Some((ei, k, bx, l)) => Err(RootCountRejection::Image {
            side: claim.edges[*ei].side.as_str(),
            k: *k,
            re_lo: bx.re.inf(),
            re_hi: bx.re.sup(),
            im_lo: bx.im.inf(),
            im_hi: bx.im.sup(),
            label: l.as_char(),
        }),
    }
}

/// The winding number from the labels alone equals the claimed count. With conjugate symmetry
/// the lower half is the mirror image of the stored upper half, traversed backwards: every
/// function of the term language has real coefficients (rational intervals, real α, rational
/// delays), so the image of the mirrored piece is the conjugate of the stored piece's image and
/// lies in the conjugate half-plane.
fn check_winding(claim: &RootCountClaim, pieces: &[StoredPiece]) -> Result<(), RootCountRejection> {
    let mut seq: Vec<Label> = pieces.iter().map(|p| p.3).collect();
    if claim.conjugate_symmetric {
        let mirror: Vec<Label> = seq.iter().rev().map(|l| l.conj()).collect();
        seq.extend(mirror);
    }
    let steps = winding_steps(&seq).map_err(RootCountRejection::Winding)?;
    let claimed = i64::try_from(claim.count).map_err(|_| RootCountRejection::CountTooLarge)?;
    if i64::from(Label::N).checked_mul(claimed) != Some(steps) {
        return Err(RootCountRejection::Count {
            steps,
            claimed: claim.count,
        });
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
    add(mul(p, z.re), mul(q, z.im))
}

/// Contains Re(conj(u)·a·s) for all a in `a`, s in `s` (linear in the parts of s, so the
/// cancellation along u is kept).
pub fn along_product(u: (i32, i32), a: &CInterval, s: &CInterval) -> Interval {
    let p = point(f64::from(u.0));
    let q = point(f64::from(u.1));
    // w = conj(u)·a = (p − iq)(x + iy) = (px + qy) + i(py − qx)
    let w_re = add(mul(p, a.re), mul(q, a.im));
    let w_im = sub(mul(p, a.im), mul(q, a.re));
    sub(mul(w_re, s.re), mul(w_im, s.im))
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
        let at_m = along(u, &self.v_m);
        let mean_value = add(at_m, along_product(u, &self.d_b, &self.s));
        let taylor = add(
            add(at_m, along_product(u, &self.d_m, &self.s)),
            along_product(u, &self.dd_b.scale(&half), &self.s2),
        );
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

/// Why a sequence of labels does not close to a winding number.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WindingError {
    #[error("root count: no pieces")]
    NoPieces,
    #[error("root count: pieces {k} and {next} have opposite labels {a} and {b}")]
    Opposite {
        k: usize,
        next: usize,
        a: char,
        b: char,
    },
    #[error("root count: index steps {0} not a multiple of 16")]
    NotMultiple(i64),
}

/// Why the a-priori modulus bound cannot be formed or is not proven.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MarginError {
    #[error("a negative delay {0} (advanced term)")]
    NegativeDelay(Rational),
    #[error("a negative window {0}")]
    NegativeWindow(Rational),
    #[error("the characteristic function has no terms")]
    NoTerms,
    #[error("no term of degree ≥ 0 in λ")]
    NoNonNegativeDegree,
    #[error("degree overflow")]
    DegreeOverflow,
    #[error(
        "the top-degree part D(λ) of P = λ^{degree} D(λ) + … is not proven bounded away from 0 on \
         Re λ ≥ {s} (lower bound {lower:.3e}; for the neutral kind this needs |γ| e^(-s·τ1) < 1: the \
         difference operator must be stable)"
    )]
    TopNotBounded {
        degree: i64,
        s: Rational,
        lower: f64,
    },
}

/// The sum of the index steps between cyclically consecutive labels of a closed contour
/// (16 × its winding number, see the module doc); an error if two consecutive labels are opposite.
pub fn winding_steps(labels: &[Label]) -> Result<i64, WindingError> {
    if labels.is_empty() {
        return Err(WindingError::NoPieces);
    }
    let n = labels.len();
    let big = i64::from(Label::N);
    let mut sum = 0i64;
    for k in 0..n {
        let a = i64::from(labels[k].index());
        let b = i64::from(labels[(k + 1) % n].index());
        let d = (b - a).rem_euclid(big);
        if d == big / 2 {
            return Err(WindingError::Opposite {
                k,
                next: (k + 1) % n,
                a: labels[k].as_char(),
                b: labels[(k + 1) % n].as_char(),
            });
        }
        sum += if d > big / 2 { d - big } else { d };
    }
    if sum.rem_euclid(big) != 0 {
        return Err(WindingError::NotMultiple(sum));
    }
    Ok(sum)
}

/// One term of P on `Re λ ≥ s`: its degree in λ, its constant and exponential parts (by τ), and
/// a bound B with |term| ≤ B |λ|^deg.
struct Part {
    deg: i64,
    konst: Interval,
    exps: Vec<(RatInterval, Interval)>,
    bound: Interval,
}

/// The [`Part`] of term `t` for α in `alpha` (`exp_bound(τ)` bounds |e^{−λτ}|); `None` for a
/// term that vanishes (zero coefficient, or a window of length 0).
fn term_part(
    t: &hopfcert_charfn::Term,
    alpha: &Interval,
    exp_bound: &dyn Fn(&RatInterval) -> Interval,
) -> Result<Option<Part>, MarginError> {
    use hopfcert_charfn::Kernel;
    let mut c = ZERO;
    for a in t.coeff.iter().rev() {
        c = c * *alpha + alpha_interval(a);
    }
    if c.inf() == 0.0 && c.sup() == 0.0 {
        return Ok(None);
    }
    let k = i64::from(t.power);
    let cmag = Interval::from_f64_bounds(0.0, c.mag(), 53);
    let undelayed = Part {
        deg: k,
        konst: c,
        exps: vec![],
        bound: cmag,
    };
    let pt = |tau: &Rational| RatInterval::point(tau.clone());
    let part = match &t.kernel {
        Kernel::One => undelayed,
        Kernel::ExpOver { tau } | Kernel::PhiOver { tau } if tau.lo < 0 || tau.lo > tau.hi => {
            return Err(MarginError::NegativeDelay(tau.lo.clone()))
        }
        // a delay over an interval: |e^{−λτ}| ≤ sup_τ e^{−sτ} (never merged with another)
        Kernel::ExpOver { tau } => Part {
            deg: k,
            konst: ZERO,
            exps: vec![(tau.clone(), c)],
            bound: cmag * exp_bound(tau),
        },
        Kernel::PhiOver { tau } => Part {
            deg: k - 1,
            konst: c,
            exps: vec![(tau.clone(), -c)],
            bound: cmag * (ONE + exp_bound(tau)),
        },
        Kernel::Exp { tau } if *tau < 0 => return Err(MarginError::NegativeDelay(tau.clone())),
        Kernel::Exp { tau } if *tau == 0 => undelayed,
        Kernel::Exp { tau } => Part {
            deg: k,
            konst: ZERO,
            exps: vec![(pt(tau), c)],
            bound: cmag * exp_bound(&pt(tau)),
        },
        Kernel::Phi { tau } if *tau < 0 => return Err(MarginError::NegativeWindow(tau.clone())),
        Kernel::Phi { tau } if *tau == 0 => return Ok(None),
        // λ^k (1 − e^{−λτ})/λ: degree k − 1, |·| ≤ |c| (1 + e^{−sτ}) |λ|^{k−1}.
        Kernel::Phi { tau } => Part {
            deg: k - 1,
            konst: c,
            exps: vec![(pt(tau), -c)],
            bound: cmag * (ONE + exp_bound(&pt(tau))),
        },
    };
    Ok(Some(part))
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
) -> Result<f64, MarginError> {
    Ok(Margin::new(f, alpha, s)?.at(r))
}

/// The part of [`modulus_margin`] that does not depend on the radius, computed once for many
/// radii: the enclosure κ of |D|_min and the lower-order bounds B_d with their powers n − d.
pub struct Margin {
    kappa: Interval,
    lower: Vec<(Interval, i32)>,
}

impl Margin {
    /// The radius-independent data of [`modulus_margin`]`(f, alpha, s, ·)`, with its errors.
    pub fn new(f: &CharFn, alpha: &Interval, s: &Rational) -> Result<Self, MarginError> {
        let s_iv = rational_interval(s);
        let zero = ZERO;
        // |e^{−λτ}| ≤ e^{−sτ} on Re λ ≥ s, τ ≥ 0 (for τ over an interval: the enclosure's sup).
        let exp_bound = |tau: &RatInterval| (-(s_iv * alpha_interval(tau))).exp();
        let mut parts = Vec::new();
        for t in &f.terms {
            if let Some(part) = term_part(t, alpha, &exp_bound)? {
                parts.push(part);
            }
        }
        let n = parts
            .iter()
            .map(|p| p.deg)
            .max()
            .ok_or(MarginError::NoTerms)?;
        if n < 0 {
            return Err(MarginError::NoNonNegativeDegree);
        }
        let mut konst = zero;
        // top-degree exponentials; terms with the same exact delay are merged (their coefficients
        // may cancel), a delay over a proper interval stays alone (two of them need not be equal)
        let mut exps: Vec<(RatInterval, Interval)> = Vec::new();
        let mut lower = Vec::new();
        for p in &parts {
            if p.deg == n {
                konst += p.konst;
                for (tau, c) in &p.exps {
                    let same = |(t, _): &&mut (RatInterval, Interval)| tau.lo == tau.hi && t == tau;
                    match exps.iter_mut().find(same) {
                        Some(e) => e.1 += *c,
                        None => exps.push((tau.clone(), *c)),
                    }
                }
            } else {
                let pw = u32::try_from(n - p.deg).map_err(|_| MarginError::DegreeOverflow)?;
                lower.push((p.bound, pw as i32));
            }
        }
        // in increasing order of the delay (the same rounding as ever for exact delays)
        exps.sort_by(|x, y| (&x.0.lo, &x.0.hi).cmp(&(&y.0.lo, &y.0.hi)));
        let mut kappa = point(konst.mig());
        for (tau, c) in &exps {
            kappa -= Interval::from_f64_bounds(0.0, c.mag(), 53) * exp_bound(tau);
        }
        if kappa.inf().is_nan() || kappa.inf() <= 0.0 {
            return Err(MarginError::TopNotBounded {
                degree: n,
                s: s.clone(),
                lower: kappa.inf(),
            });
        }
        Ok(Margin { kappa, lower })
    }

    /// [`modulus_margin`] at radius `r` (the same interval operations in the same order, so
    /// the same lower bound): κ − Σ_d B_d / r^{n−d}, rounded outward.
    pub fn at(&self, r: Interval) -> f64 {
        let mut lower = ZERO;
        for &(b, pw) in &self.lower {
            // B_d r^{d−n} = B_d / r^{n−d}
            lower += b / r.powi(pw);
        }
        (self.kappa - lower).inf()
    }
}
