//! Rigorous root counts in rectangles by the argument principle.
//!
//! Each side of the rectangle is subdivided adaptively until the interval image of every piece
//! under P(α, ·) lies in an open half-plane — one of sixteen with exact Gaussian-integer normals
//! ([`hopfcert_certificate::roots::NORMALS`]); the winding number then follows exactly from the
//! sequence of half-plane labels (see [`hopfcert_verify::roots`], whose piece test and winding rule
//! this search uses, so the recorded subdivision re-verifies bit for bit). Piece images use the
//! mean-value and second-order Taylor forms with P_λ, P_λλ from the jet, projected on the normal
//! before rounding to a box, so few pieces suffice; piece lengths are predicted from the previous
//! piece's Taylor form. A piece that cannot be resolved down to the minimum width (a root on or
//! extremely near the contour) makes the count fail with its location; nothing is guessed.
//!
//! Piece endpoints are dyadic fractions of each side, `start + (end − start)·k/2^max_depth`,
//! exact rationals; the corners are the exact rationals the caller gave.

use hopfcert_interval::consts::HALF;
use hopfcert_interval::point;
use inari::Interval;
use rayon::prelude::*;
use rug::Rational;

use hopfcert_certificate::roots::{EdgeRecord, Label, RectRecord, RootCountClaim, Side};
use hopfcert_charfn::{CharFn, Compiled, RatInterval};
use hopfcert_model::exact_string;
use hopfcert_model::number::parse_exact;
use hopfcert_verify::roots::{
    along, along_product, alpha_interval, piece_box, piece_image, rational_interval, winding_steps,
    PieceImage,
};

/// A closed rectangle `[re_min, re_max] × [im_min, im_max]` with exact corners,
/// `re_min < re_max` and `im_min < im_max`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rect {
    pub re_min: Rational,
    pub re_max: Rational,
    pub im_min: Rational,
    pub im_max: Rational,
}

/// Why a rectangle was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RectError {
    #[error("empty rectangle: RE_MIN = {} is not below RE_MAX = {}", exact_string(.0), exact_string(.1))]
    EmptyRe(Rational, Rational),
    #[error("empty rectangle: IM_MIN = {} is not below IM_MAX = {}", exact_string(.0), exact_string(.1))]
    EmptyIm(Rational, Rational),
    #[error("--rect `{text}`: expected four numbers RE_MIN,RE_MAX,IM_MIN,IM_MAX, got {count}")]
    FieldCount { text: String, count: usize },
    #[error("--rect {field}: {reason}")]
    Field {
        field: &'static str,
        reason: hopfcert_model::number::NumberError,
    },
    #[error("--rect `{text}`: {reason}")]
    Empty {
        text: String,
        reason: Box<RectError>,
    },
}

impl Rect {
    /// The rectangle with these corners; an error unless `re_min < re_max` and `im_min < im_max`.
    pub fn new(
        re_min: Rational,
        re_max: Rational,
        im_min: Rational,
        im_max: Rational,
    ) -> Result<Rect, RectError> {
        if re_min >= re_max {
            return Err(RectError::EmptyRe(re_min, re_max));
        }
        if im_min >= im_max {
            return Err(RectError::EmptyIm(im_min, im_max));
        }
        Ok(Rect {
            re_min,
            re_max,
            im_min,
            im_max,
        })
    }

    /// Parses `RE_MIN,RE_MAX,IM_MIN,IM_MAX` (four exact decimals or rationals).
    pub fn parse(text: &str) -> Result<Rect, RectError> {
        let fields: Vec<&str> = text.split(',').collect();
        let Ok::<[&str; 4], _>([a, b, c, d]) = fields.as_slice().try_into() else {
            return Err(RectError::FieldCount {
                text: text.to_owned(),
                count: fields.len(),
            });
        };
        let read = |f: &str, field: &'static str| {
            parse_exact(f).map_err(|reason| RectError::Field { field, reason })
        };
        let (a, b) = (read(a, "RE_MIN")?, read(b, "RE_MAX")?);
        let (c, d) = (read(c, "IM_MIN")?, read(d, "IM_MAX")?);
        Rect::new(a, b, c, d).map_err(|e| RectError::Empty {
            text: text.to_owned(),
            reason: Box::new(e),
        })
    }

    /// `true` if the rectangle is symmetric about the real axis (`im_min = −im_max`).
    pub fn is_conj_symmetric(&self) -> bool {
        Rational::from(-&self.im_min) == self.im_max
    }

    /// The certificate form (exact strings).
    pub fn to_record(&self) -> RectRecord {
        RectRecord {
            re_min: exact_string(&self.re_min),
            re_max: exact_string(&self.re_max),
            im_min: exact_string(&self.im_min),
            im_max: exact_string(&self.im_max),
        }
    }
}

/// Tuning of the search (none of it affects correctness).
#[derive(Clone, Debug)]
pub struct CountOptions {
    /// Pieces are never shorter than (side length)·2^−max_depth (at most 60); a piece that
    /// short whose image is not in a half-plane makes the count fail (root on the contour).
    pub max_depth: u32,
    /// Use P(α, λ̄) = conj P(α, λ) (real coefficients) on rectangles symmetric about the real axis:
    /// only the upper half of the boundary is subdivided.
    pub symmetry: bool,
    /// Subdivide the sides in parallel (rayon).
    pub parallel: bool,
    /// Each side is first cut into 2^initial_depth equal chunks, the units of parallel work
    /// (a sequential count needs none: 0 lets the first piece span the whole side).
    pub initial_depth: u32,
}

impl Default for CountOptions {
    fn default() -> Self {
        CountOptions {
            max_depth: 40,
            symmetry: true,
            parallel: true,
            initial_depth: INITIAL_DEPTH,
        }
    }
}

/// The subdivision of one side: `points[k]..points[k+1]` is piece k, labelled `labels[k]`.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeSubdivision {
    pub side: Side,
    pub fixed: Rational,
    pub points: Vec<Rational>,
    pub labels: Vec<Label>,
}

/// A certified root count and its proof.
#[derive(Clone, Debug, PartialEq)]
pub struct CertifiedCount {
    /// The number of roots with multiplicity in the closed rectangle (none on its boundary), for
    /// every α in `alpha`.
    pub count: u64,
    pub alpha: RatInterval,
    pub rect: Rect,
    /// Only the upper half of the boundary is stored (see [`RootCountClaim`]).
    pub symmetric: bool,
    pub edges: Vec<EdgeSubdivision>,
    /// How many piece images the search evaluated (accepted and rejected); informative.
    pub evaluations: usize,
}

impl CertifiedCount {
    /// The number of pieces of the stored subdivision.
    pub fn pieces(&self) -> usize {
        self.edges.iter().map(|e| e.labels.len()).sum()
    }

    /// The certificate claim for component `component` (re-checked by
    /// [`hopfcert_verify::roots::check_root_count`]).
    pub fn to_claim(&self, component: &str) -> RootCountClaim {
        RootCountClaim {
            component: component.to_owned(),
            alpha: [exact_string(&self.alpha.lo), exact_string(&self.alpha.hi)],
            rect: self.rect.to_record(),
            count: self.count,
            conjugate_symmetric: self.symmetric,
            edges: self
                .edges
                .iter()
                .map(|e| EdgeRecord {
                    side: e.side,
                    fixed: exact_string(&e.fixed),
                    points: e.points.iter().map(exact_string).collect(),
                    labels: e.labels.iter().map(|l| l.as_char()).collect(),
                })
                .collect(),
            half_plane_radius: None,
        }
    }
}

/// Where a count failed: a piece of the boundary on which P may vanish.
#[derive(Clone, Debug, PartialEq)]
pub struct Unresolved {
    pub side: Side,
    /// The piece, as a box: `[re_lo, re_hi] × [im_lo, im_hi]` (containing the exact piece).
    pub re: [f64; 2],
    pub im: [f64; 2],
    /// The enclosure of P there is unbounded: double precision overflows (|P| beyond ~1e308),
    /// so nothing can be said, root or not.
    pub overflow: bool,
}

/// Why a root count is not certified.
#[derive(Clone, Debug, PartialEq)]
pub enum CountError {
    /// A root may lie on (or extremely near) the contour: this piece could not be resolved.
    OnContour(Unresolved),
    /// The question itself is invalid (empty rectangle, unbounded half-plane, …).
    Invalid(String),
    /// The time budget (`--max-time`) ran out during the contour walk.
    Budget(String),
}

impl std::fmt::Display for CountError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CountError::OnContour(u) if u.overflow => write!(
                f,
                "P overflows double precision on the {} side near Re λ ∈ [{}, {}], \
                 Im λ ∈ [{}, {}]: choose a smaller rectangle",
                u.side.as_str(),
                u.re[0],
                u.re[1],
                u.im[0],
                u.im[1]
            ),
            CountError::OnContour(u) => write!(
                f,
                "a root may lie on the contour: on the {} side near Re λ ∈ [{}, {}], Im λ ∈ [{}, {}] \
                 the image of P is not separated from 0 at the minimum piece width",
                u.side.as_str(),
                u.re[0],
                u.re[1],
                u.im[0],
                u.im[1]
            ),
            CountError::Invalid(s) => write!(f, "{s}"),
            CountError::Budget(b) => write!(
                f,
                "not certified: budget exhausted ({b}) during the contour walk (raise --max-time)"
            ),
        }
    }
}

impl std::error::Error for CountError {}

/// Denominator exponent of the dyadic positions along a side (positions are k/2^POS_BITS).
const POS_BITS: u32 = 62;

/// One side to subdivide: fixed coordinate, start and end of the moving coordinate.
struct EdgeJob {
    side: Side,
    fixed: Rational,
    start: Rational,
    end: Rational,
}

/// Maps a dyadic position k/2^POS_BITS of a side to the smallest double interval containing the
/// exact point `start + (end − start)·k/2^POS_BITS` (the same interval the checker computes from the
/// exact rational).
struct Positions {
    start: Rational,
    span: Rational,
    /// Both ends are doubles: the fast path in double interval arithmetic applies.
    fast: Option<(f64, f64)>,
}

impl Positions {
    fn new(start: &Rational, end: &Rational) -> Positions {
        let span = Rational::from(end - start);
        let f = |q: &Rational| {
            let x = q.to_f64();
            (x.is_finite() && Rational::from_f64(x).as_ref() == Some(q)).then_some(x)
        };
        let fast = match (f(start), f(end)) {
            (Some(a), Some(b)) => Some((a, b)),
            _ => None,
        };
        Positions {
            start: start.clone(),
            span,
            fast,
        }
    }

    fn exact(&self, k: u64) -> Rational {
        let u = Rational::from((rug::Integer::from(k), rug::Integer::from(1u64) << POS_BITS));
        Rational::from(&self.span * &u) + &self.start
    }

    fn interval(&self, k: u64) -> Interval {
        if let Some((a, b)) = self.fast {
            // u = k/2^62 is a double exactly (k has at most max_depth + 1 significant bits).
            let u = k as f64 / (1u64 << POS_BITS) as f64;
            if (u * (1u64 << POS_BITS) as f64) as u64 == k {
                let ai = point(a);
                let bi = point(b);
                let ui = point(u);
                let t = ai + (bi - ai) * ui;
                if t.inf() == t.sup() {
                    // A point interval is exact: it is the checker's interval of the exact rational.
                    return t;
                }
            }
        }
        rational_interval(&self.exact(k))
    }
}

/// Safety factor on the predicted piece length.
const PREDICT: f64 = 0.8;

/// Heuristic (search only): by what factor the piece could be lengthened and still pass the
/// Taylor-form test of the label nearest to P(m); `None` without a finite prediction. With the projected value v, linear part a·r and
/// quadratic part b·r² (r the half-length), the test holds while v > a·r + b·r².
fn step_scale(img: &PieceImage) -> Option<f64> {
    let l = Label::new(img.nearest_label()?)?;
    let u = l.normal();
    let half = HALF;
    let v = along(u, &img.v_m).mid();
    let a = along_product(u, &img.d_m, &img.s).mag();
    let b = along_product(u, &img.dd_b.scale(&half), &img.s2).mag();
    if !(v > 0.0 && v.is_finite() && a.is_finite() && b.is_finite()) {
        return None;
    }
    // largest t with a·t + b·t² < v (t = 1 is the current piece), in the cancellation-free form
    let t = if a > 0.0 || b > 0.0 {
        2.0 * v / (a + (a * a + 4.0 * b * v).sqrt())
    } else {
        f64::INFINITY
    };
    (!t.is_nan()).then_some(t)
}

/// Walks the positions [k0, k1] of one side, each piece's length predicted from the previous
/// piece's Taylor form ([`step_scale`]), at most halved after a rejection (lengths are multiples
/// of `grid`, never shorter). Appends
/// (end position, label) of each accepted piece in order and counts the evaluations. Fails with
/// the first piece that cannot be resolved at the minimum length `grid`.
#[allow(clippy::too_many_arguments)]
fn walk(
    f: &Compiled<Interval>,
    alpha: &Interval,
    side: Side,
    fixed: Interval,
    pos: &Positions,
    k0: u64,
    k1: u64,
    grid: u64,
    out: &mut Vec<(u64, Label)>,
    evals: &mut usize,
) -> Result<(), CountError> {
    let snap = |h: f64| -> u64 {
        let g = (h / grid as f64).floor();
        if g.is_nan() || g < 1.0 {
            grid
        } else if g >= ((k1 - k0) / grid) as f64 {
            k1 - k0
        } else {
            g as u64 * grid
        }
    };
    let mut p = k0;
    let mut a = pos.interval(k0);
    let mut h = k1 - k0;
    while p < k1 {
        if crate::budget::exhausted() {
            return Err(CountError::Budget(crate::budget::budget_text()));
        }
        // End the piece on a multiple of a power of two ≥ grid near h/32, so that the endpoints
        // have few significant bits (short exact decimals in the certificate).
        let mut q = p + h.min(k1 - p);
        if q < k1 {
            let t = ((q - p) / 32).max(grid);
            let quantum = 1u64 << (63 - t.leading_zeros());
            q = q / quantum * quantum;
        }
        let h_now = q - p;
        let b = pos.interval(q);
        let bx = piece_box(side, fixed, a, b);
        let img = piece_image(f, alpha, &bx);
        *evals += 1;
        if let Some(l) = img.best_label() {
            out.push((q, l));
            p = q;
            a = b;
            // no prediction (e.g. an overflowing enclosure): grow by 5/4
            let t = step_scale(&img).map_or(1.25, |t| (PREDICT * t).clamp(0.5, 4.0));
            h = snap(h_now as f64 * t);
        } else {
            if h_now <= grid {
                let finite = |x: Interval| x.inf().is_finite() && x.sup().is_finite();
                return Err(CountError::OnContour(Unresolved {
                    side,
                    re: [bx.re.inf(), bx.re.sup()],
                    im: [bx.im.inf(), bx.im.sup()],
                    overflow: !(finite(img.v_m.re) && finite(img.v_m.im)),
                }));
            }
            let t = step_scale(&img).map_or(0.5, |t| (PREDICT * t).clamp(0.0, 0.5));
            h = snap(h_now as f64 * t).min(snap(h_now as f64 / 2.0));
        }
    }
    Ok(())
}

/// Each side is split first into 2^INITIAL_DEPTH equal chunks by default (units of parallel work).
pub const INITIAL_DEPTH: u32 = 3;

fn subdivide_edge(
    f: &Compiled<Interval>,
    alpha: &Interval,
    job: &EdgeJob,
    opts: &CountOptions,
) -> Result<(EdgeSubdivision, usize), CountError> {
    let pos = Positions::new(&job.start, &job.end);
    let fixed = rational_interval(&job.fixed);
    let max_depth = opts.max_depth.min(POS_BITS - 2);
    let init = opts.initial_depth.min(max_depth);
    let step = 1u64 << (POS_BITS - init);
    let grid = 1u64 << (POS_BITS - max_depth);
    let chunks: Vec<(u64, u64)> = (0..(1u64 << init))
        .map(|i| (i * step, (i + 1) * step))
        .collect();
    let run = |&(k0, k1): &(u64, u64)| -> Result<(Vec<(u64, Label)>, usize), CountError> {
        let mut out = Vec::new();
        let mut evals = 0;
        walk(
            f, alpha, job.side, fixed, &pos, k0, k1, grid, &mut out, &mut evals,
        )?;
        Ok((out, evals))
    };
    let parts: Vec<(Vec<(u64, Label)>, usize)> = if opts.parallel {
        chunks.par_iter().map(run).collect::<Result<_, _>>()?
    } else {
        chunks.iter().map(run).collect::<Result<_, _>>()?
    };
    let mut points = vec![job.start.clone()];
    let mut labels = Vec::new();
    let evaluations = parts.iter().map(|p| p.1).sum();
    for (k, l) in parts.into_iter().flat_map(|p| p.0) {
        points.push(if k == 1u64 << POS_BITS {
            job.end.clone()
        } else {
            pos.exact(k)
        });
        labels.push(l);
    }
    Ok((
        EdgeSubdivision {
            side: job.side,
            fixed: job.fixed.clone(),
            points,
            labels,
        },
        evaluations,
    ))
}

/// The sides of `r` to subdivide, counterclockwise: all four, or with `symmetric` those of its
/// upper half (the lower half is the mirror image).
fn edge_jobs(r: &Rect, symmetric: bool) -> Vec<EdgeJob> {
    let zero = Rational::new();
    let lower = if symmetric {
        zero.clone()
    } else {
        r.im_min.clone()
    };
    let mut jobs = Vec::new();
    if !symmetric {
        jobs.push(EdgeJob {
            side: Side::Bottom,
            fixed: r.im_min.clone(),
            start: r.re_min.clone(),
            end: r.re_max.clone(),
        });
    }
    jobs.push(EdgeJob {
        side: Side::Right,
        fixed: r.re_max.clone(),
        start: lower.clone(),
        end: r.im_max.clone(),
    });
    jobs.push(EdgeJob {
        side: Side::Top,
        fixed: r.im_max.clone(),
        start: r.re_max.clone(),
        end: r.re_min.clone(),
    });
    jobs.push(EdgeJob {
        side: Side::Left,
        fixed: r.re_min.clone(),
        start: r.im_max.clone(),
        end: lower,
    });
    jobs
}

/// Counts the roots, with multiplicity, of P(α, ·) = `f` in the closed rectangle `rect`, valid for
/// every α in `alpha`. `Ok` only if proven (none on the boundary); `Err(OnContour)` with the
/// location if P may vanish on the boundary.
pub fn count_in_rect(
    f: &CharFn,
    alpha: &RatInterval,
    rect: &Rect,
    opts: &CountOptions,
) -> Result<CertifiedCount, CountError> {
    let r = Rect::new(
        rect.re_min.clone(),
        rect.re_max.clone(),
        rect.im_min.clone(),
        rect.im_max.clone(),
    )
    .map_err(|e| CountError::Invalid(e.to_string()))?;
    if alpha.lo > alpha.hi {
        return Err(CountError::Invalid("alpha: LO > HI".into()));
    }
    let symmetric = opts.symmetry && r.is_conj_symmetric();
    // The left side first (the imaginary axis of a half-plane count, where roots cross): a
    // count that fails there stops before walking the others. The order of the walks changes
    // no subdivision; the edges are put back in counterclockwise order below.
    let mut jobs = edge_jobs(&r, symmetric);
    jobs.reverse();
    let alpha_iv = alpha_interval(alpha);
    let compiled = f.compile::<Interval>(53);
    let mut edges: Vec<(EdgeSubdivision, usize)> = if opts.parallel {
        jobs.par_iter()
            .map(|j| subdivide_edge(&compiled, &alpha_iv, j, opts))
            .collect::<Result<_, _>>()
    } else {
        jobs.iter()
            .map(|j| subdivide_edge(&compiled, &alpha_iv, j, opts))
            .collect::<Result<_, _>>()
    }?;
    edges.reverse();
    let evaluations = edges.iter().map(|e| e.1).sum();
    let edges: Vec<EdgeSubdivision> = edges.into_iter().map(|e| e.0).collect();
    let mut seq: Vec<Label> = edges
        .iter()
        .flat_map(|e| e.labels.iter().copied())
        .collect();
    if symmetric {
        let mirror: Vec<Label> = seq.iter().rev().map(|l| l.conj()).collect();
        seq.extend(mirror);
    }
    let steps = winding_steps(&seq).map_err(|e| CountError::Invalid(e.to_string()))?;
    let count = u64::try_from(steps / i64::from(Label::N))
        .map_err(|_| CountError::Invalid("negative winding number (inconsistent)".into()))?;
    Ok(CertifiedCount {
        count,
        alpha: alpha.clone(),
        rect: r,
        symmetric,
        edges,
        evaluations,
    })
}

/// As [`count_in_rect`] for α in a double interval (its endpoints are exact rationals).
pub fn count_in_rect_iv(
    f: &CharFn,
    alpha: Interval,
    rect: &Rect,
    opts: &CountOptions,
) -> Result<CertifiedCount, CountError> {
    let q = |x: f64| {
        Rational::from_f64(x)
            .ok_or_else(|| CountError::Invalid(format!("alpha endpoint {x} is not finite")))
    };
    if alpha.is_empty() {
        return Err(CountError::Invalid("alpha: empty interval".into()));
    }
    let a = RatInterval {
        lo: q(alpha.inf())?,
        hi: q(alpha.sup())?,
    };
    count_in_rect(f, &a, rect, opts)
}
