//! The critical set of one component: every `(α, β)`, α > 0, β > 0, with `P(α, iβ) = 0`, each in a
//! Krawczyk box, with a proof of completeness: a cover of `[0, B]` by β-pieces, each either holding
//! one listed critical point or excluded by a recorded test (see [`PieceProof`](hopfcert_certificate::critical::PieceProof)).
//!
//! Route (affine dependence `P = Q + αR`): every critical point is a zero of
//! `g(β) = Im(Q(iβ) conj R(iβ))` (see [`super::axis`]). The β-range is subdivided; each piece is
//! tested in double-precision interval arithmetic; chunks of the range run in parallel (rayon).

use hopfcert_interval::next_up;
use inari::Interval;
use rayon::prelude::*;
use rug::Rational;

use super::axis::{r_zero_beta, split_affine, AffineSplit, AxisJet, FastAxis};
use super::krawczyk::{krawczyk, Box2};
use hopfcert_charfn::{CharFn, Kernel};
use hopfcert_interval::{CInterval, RealScalar};

/// A piece of the cover with the Krawczyk box of its critical point, if it holds one.
pub type PieceResult = (CoverPiece, Option<Box2<Interval>>);
/// The outcome of one piece test: `None` means subdivide.
type TestOutcome = Option<(Proof, Option<Box2<Interval>>)>;

/// What was proven about one β-piece (mirrors `certificate::critical::PieceProof`).
#[derive(Clone, Debug, PartialEq)]
pub enum Proof {
    GNonzero,
    AlphaNegative,
    MonotoneFromZero,
    MonotoneNoSignChange,
    RZero(u64),
    /// Holds the critical point with this index (0-based in the component's list).
    Critical(usize),
    NegativeAlphaZero(Box2<Interval>),
}

/// One piece `[lo, hi]` of the cover with its proof.
#[derive(Clone, Debug, PartialEq)]
pub struct CoverPiece {
    pub lo: f64,
    pub hi: f64,
    pub proof: Proof,
}

/// A certified critical point: its box holds exactly one zero of `(Re P, Im P)(α, iβ)`
/// (Krawczyk), `alpha > 0`, `beta > 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalPoint {
    /// 1-based index by increasing β.
    pub n: usize,
    /// The Krawczyk box (what a certificate stores and `verify` re-checks).
    pub bx: Box2<Interval>,
}

/// The critical set of one component up to `complete_up_to`.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalSet {
    /// By increasing β; exactly the critical points with `β ≤ complete_up_to`.
    pub points: Vec<CriticalPoint>,
    /// Contiguous cover of `[0, complete_up_to]`.
    pub pieces: Vec<CoverPiece>,
    pub complete_up_to: f64,
}

/// Why the critical set could not be certified.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CriticalError {
    #[error("not certified (completeness needs affine dependence on α)")]
    NotAffine,
    #[error("not certified: no α-dependence (R = 0), the critical set is not a discrete set")]
    NoAlpha,
    #[error("not certified: could not decide the piece β ∈ [{lo}, {hi}]: {reason}")]
    Undecided {
        lo: f64,
        hi: f64,
        reason: UndecidedPiece,
    },
    #[error("bad request: {0}")]
    BadRequest(String),
    #[error(
        "not certified: budget exhausted ({budget}) while covering β ∈ [{lo}, {hi}]; the cover \
         below β = {lo} was complete (raise --max-time)"
    )]
    Budget { lo: f64, hi: f64, budget: String },
}

/// Why one piece of the cover could not be decided.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UndecidedPiece {
    #[error(
        "the zero of g at β ≈ {beta0} has α ≈ 0 (a root on the imaginary axis at α = 0?); undecided"
    )]
    AlphaNearZero { beta0: f64 },
    #[error(
        "no test succeeded down to the double-precision piece-width floor (≈ 1e-13·β): a multiple or tangential zero of g, or R and Q vanishing together"
    )]
    MinimalWidth,
    #[error(
        "g changes sign on the piece, but no Krawczyk box for its zero could be proven in double precision down to the piece-width floor {floor:.1e} (≈ 1e-13·β)"
    )]
    UnboxedSignChange { floor: f64 },
}

/// The largest cover a request may ask for (in initial pieces).
pub const MAX_PIECES: f64 = 1e7;

/// How far to look.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    /// Every critical point with `β ≤ B`.
    BetaMax(f64),
    /// The first N by increasing β (searched up to the search's `beta_cap`).
    Count(usize),
    /// The first N by increasing β, but only those with `β ≤ B`.
    CountWithin(usize, f64),
}

/// The search context for one component.
pub struct Search {
    pub p: CharFn,
    pub split: AffineSplit,
    /// Initial piece width.
    pub h0: f64,
    /// In count mode: give up beyond this β.
    pub beta_cap: f64,
    r_zero_tau_f64: Option<f64>,
    fast: FastAxis,
}

impl Search {
    /// Prepares the search for `p`; fails if P is not affine in α.
    pub fn new(p: &CharFn) -> Result<Search, CriticalError> {
        let split = split_affine(p).ok_or(CriticalError::NotAffine)?;
        if split.r.terms.is_empty() {
            return Err(CriticalError::NoAlpha);
        }
        let mut tau_max = 0.0f64;
        for t in &p.terms {
            if let Kernel::Exp { tau } | Kernel::Phi { tau } = &t.kernel {
                tau_max = tau_max.max(tau.to_f64());
            }
        }
        // a power of two near π/(4τ): grid points are dyadic, so roots at rational multiples
        // of π (Wright's equation) never sit on them
        let h0 = if tau_max > 0.0 {
            2f64.powi((std::f64::consts::PI / (4.0 * tau_max)).log2().floor() as i32)
        } else {
            0.25
        };
        let r_zero_tau_f64 = split.r_zero_tau.as_ref().map(|t| t.to_f64());
        Ok(Search {
            fast: FastAxis::new(&split),
            p: p.clone(),
            split,
            h0,
            beta_cap: h0 * 20_000.0,
            r_zero_tau_f64,
        })
    }

    fn jet(&self, b: Interval) -> AxisJet<CInterval> {
        self.fast
            .jet(b)
            .unwrap_or_else(|| self.split.axis_jet::<CInterval>(&b))
    }

    fn g_point(&self, b: f64) -> Interval {
        self.jet(Interval::from_f64(b, 53)).g()
    }

    /// Tests one piece; `Ok(None)` means: subdivide.
    fn test_piece(&self, a: f64, b: f64) -> Result<TestOutcome, UndecidedPiece> {
        let bi = Interval::from_f64_bounds(a, b, 53);
        let m = 0.5 * (a + b);
        let mi = Interval::from_f64(m, 53);
        let fp = self.fast.piece(bi);
        let jb = match &fp {
            Some(f) => f.jet(),
            None => self.split.axis_jet::<CInterval>(&bi),
        };
        if !jb.g().contains_zero() {
            return Ok(Some((Proof::GNonzero, None)));
        }
        if RealScalar::sign(&jb.re_qr()) == Some(1) {
            return Ok(Some((Proof::AlphaNegative, None)));
        }
        let jm = match &fp {
            Some(f) => f.mid_jet(),
            None => self.split.axis_jet::<CInterval>(&mi),
        };
        let dg_b = jb.dg();
        let off = bi - mi;
        let g = {
            let mv = jm.g() + dg_b * off;
            jb.g().intersect(&mv).unwrap_or(mv)
        };
        if !g.contains_zero() {
            return Ok(Some((Proof::GNonzero, None)));
        }
        let dg = {
            let mv = jm.dg() + jb.ddg() * off;
            dg_b.intersect(&mv).unwrap_or(mv)
        };
        // a zero of R (known exactly) in or next to the piece
        if let (Some(tau), Some(tf)) = (&self.split.r_zero_tau, self.r_zero_tau_f64) {
            let period = 2.0 * std::f64::consts::PI / tf;
            let k_lo = ((a / period).floor() as i64 - 1).max(1) as u64;
            let k_hi = (b / period).ceil() as u64 + 1;
            for k in k_lo..=k_hi {
                let bk: Interval = r_zero_beta(k, tau, 53);
                if bk.sup() < a || bk.inf() > b {
                    continue;
                }
                return Ok(self.r_zero_test(k, bi, tau).map(|pr| (pr, None)));
            }
        }
        if dg.contains_zero() {
            return Ok(None);
        }
        if a == 0.0 {
            return Ok(Some((Proof::MonotoneFromZero, None)));
        }
        let (gav, gbv) = (self.g_point(a), self.g_point(b));
        let ga = RealScalar::sign(&gav);
        let gb = RealScalar::sign(&gbv);
        match (ga, gb) {
            (Some(x), Some(y)) if x == y => Ok(Some((Proof::MonotoneNoSignChange, None))),
            (Some(x), Some(y)) if x == -y => {
                // start from the secant through the end values
                let (u, v) = (gav.mid(), gbv.mid());
                let start = a - u * (b - a) / (v - u);
                let beta0 = self.g_root_f64(a, b, x, start);
                match self.krawczyk_box(beta0, bi) {
                    Some(bx) => {
                        if bx.alpha.inf() > 0.0 && bx.beta.inf() > 0.0 {
                            Ok(Some((Proof::Critical(0), Some(bx))))
                        } else if bx.alpha.sup() < 0.0 {
                            Ok(Some((Proof::NegativeAlphaZero(bx.clone()), None)))
                        } else {
                            Err(UndecidedPiece::AlphaNearZero { beta0 })
                        }
                    }
                    None => Ok(None),
                }
            }
            _ => Ok(None),
        }
    }

    fn r_zero_test(&self, k: u64, bi: Interval, tau: &Rational) -> Option<Proof> {
        let bk: Interval = r_zero_beta(k, tau, 53);
        let j = bi.convex_hull(bk);
        let jj = self.jet(j);
        let m = Interval::from_f64(j.mid(), 53);
        let jm = self.jet(m);
        let dg = {
            let mv = jm.dg() + jj.ddg() * (j - m);
            jj.dg().intersect(&mv).unwrap_or(mv)
        };
        if dg.contains_zero() {
            return None;
        }
        let jk = self.jet(bk);
        if jk.q.contains_zero() {
            return None;
        }
        Some(Proof::RZero(k))
    }

    /// A double near the zero of g in `[a, b]`, where g has sign `sa` at a and −sa at b.
    fn g_root_f64(&self, a: f64, b: f64, sa: i8, start: f64) -> f64 {
        let (mut lo, mut hi) = (a, b);
        let mut x = if start > a && start < b {
            start
        } else {
            0.5 * (a + b)
        };
        for _ in 0..80 {
            let (gx, d) = self.g_dg_f64(x);
            let s = if gx > 0.0 { 1 } else { -1 };
            if gx == 0.0 {
                return x;
            }
            if s == sa {
                lo = x;
            } else {
                hi = x;
            }
            let step = gx / d;
            if step.abs() <= 4e-16 * x.abs() {
                return x;
            }
            let nx = x - step;
            x = if nx.is_finite() && nx > lo && nx < hi {
                nx
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 4.0 * f64::EPSILON * hi.abs() {
                break;
            }
        }
        x
    }

    /// A Krawczyk box around the zero of P near `(α(β0), β0)`, with β inside `piece`.
    /// `(g, g')` near β (doubles near the midpoints of rigorous enclosures; a guess only).
    fn g_dg_f64(&self, x: f64) -> (f64, f64) {
        let j = self.jet(Interval::from_f64(x, 53));
        (j.g().mid(), j.dg().mid())
    }

    /// A Krawczyk box around the zero of P near `(α(β0), β0)`, with β well inside `piece`.
    fn krawczyk_box(&self, beta0: f64, piece: Interval) -> Option<Box2<Interval>> {
        let j = self.jet(Interval::from_f64(beta0, 53));
        let alpha0 = j.alpha().mid();
        if !alpha0.is_finite() {
            return None;
        }
        let (a, b) = (alpha0, beta0);
        // keep a few ulps between the box and the piece's ends (the record rounds outward)
        let inner = {
            let (mut lo, mut hi) = (piece.inf(), piece.sup());
            for _ in 0..4 {
                lo = next_up(lo);
                hi = -next_up(-hi);
            }
            if lo >= hi {
                return None;
            }
            Interval::from_f64_bounds(lo, hi, 53)
        };
        // the α- and β-radii are chosen apart: at large β, α ~ β² needs a relative radius
        // far above the β-room a narrow piece leaves (one common relative radius made the
        // neutral markets' V1 cover fail near β ≈ 1454.6)
        let room = 0.5 * (b - inner.inf()).min(inner.sup() - b);
        for rel in [1e-14, 1e-12, 1e-10, 1e-8, 1e-6] {
            let ra = rel * a.abs().max(1e-300);
            let rb = (rel * b.abs()).min(room);
            if rb.is_nan() || rb <= 0.0 {
                break;
            }
            let x = Box2 {
                alpha: Interval::from_f64_bounds(a - ra, a + ra, 53),
                beta: Interval::from_f64_bounds(b - rb, b + rb, 53),
            };
            if !RealScalar::interior(&x.beta, &inner) {
                break;
            }
            if self.krawczyk_fast(&x) {
                return Some(x);
            }
        }
        None
    }

    /// The Krawczyk test for `F = (Re, Im)(Q + αR)(iβ)` with the fast axis evaluation, required
    /// with margin: `K(X)` inside the middle half of X (so the outward-rounded record, a few ulps
    /// wider, passes the generic test of `verify` too). Falls back to the generic test.
    fn krawczyk_fast(&self, x: &Box2<Interval>) -> bool {
        let Some((jb, jm)) = self.fast.jets(x.beta) else {
            return krawczyk::<CInterval>(&self.p, x).is_some();
        };
        let am = Interval::from_f64(x.alpha.mid(), 53);
        // F(x̃) = Q + α̃ R at the midpoint; J(X) columns P_α = R, ∂_β P = i(Q_λ + α R_λ)
        let f = jm.q + jm.r.scale(&am);
        let pa = jb.r;
        let pl = jb.q1 + jb.r1.scale(&x.alpha);
        let pb = pl.mul_i();
        let j = [[pa.re, pb.re], [pa.im, pb.im]];
        let (a, b, c, d) = (j[0][0].mid(), j[0][1].mid(), j[1][0].mid(), j[1][1].mid());
        let det = a * d - b * c;
        if !(det.is_finite() && det != 0.0) {
            return false;
        }
        let y = [[d / det, -b / det], [-c / det, a / det]];
        let yi = |i: usize, k: usize| Interval::from_f64(y[i][k], 53);
        let fv = [f.re, f.im];
        let xm = [am, Interval::from_f64(x.beta.mid(), 53)];
        let xs = [x.alpha, x.beta];
        for i in 0..2 {
            let mut k = xm[i] - (yi(i, 0) * fv[0] + yi(i, 1) * fv[1]);
            for col in 0..2 {
                let yj = yi(i, 0) * j[0][col] + yi(i, 1) * j[1][col];
                let m = if i == col {
                    Interval::one(53) - yj
                } else {
                    -yj
                };
                k += m * (xs[col] - xm[col]);
            }
            let (c0, r) = (xs[i].mid(), xs[i].rad());
            let half = Interval::from_f64_bounds(c0 - 0.5 * r, c0 + 0.5 * r, 53);
            if !RealScalar::interior(&k, &half) {
                return false;
            }
        }
        true
    }

    /// Covers `[lo, hi]` (a chunk) by pieces, subdividing as needed; if a zero of g sits on a
    /// grid point, retries once with a shifted grid.
    pub fn cover_chunk(&self, lo: f64, hi: f64) -> Result<Vec<PieceResult>, CriticalError> {
        self.cover_chunk_grid(lo, hi, 0.0)
            .or_else(|_| self.cover_chunk_grid(lo, hi, 0.381966))
    }

    fn cover_chunk_grid(
        &self,
        lo: f64,
        hi: f64,
        shift: f64,
    ) -> Result<Vec<PieceResult>, CriticalError> {
        // left to right with step control: grow the piece after a success, halve it after a
        // failure (endpoints stay dyadic when the chunk's are)
        let mut out = Vec::new();
        let wmax = 4.0 * self.h0;
        let mut w = if shift == 0.0 {
            self.h0
        } else {
            self.h0 * shift
        };
        let mut a = lo;
        let mut streak = 0u32;
        while a < hi {
            if super::budget::exhausted() {
                return Err(CriticalError::Budget {
                    lo: a,
                    hi,
                    budget: super::budget::budget_text(),
                });
            }
            let mut b = a + w;
            if b >= hi || hi - b < 0.25 * w {
                b = hi;
            }
            match self
                .test_piece(a, b)
                .map_err(|reason| CriticalError::Undecided {
                    lo: a,
                    hi: b,
                    reason,
                })? {
                Some((proof, bx)) => {
                    out.push((
                        CoverPiece {
                            lo: a,
                            hi: b,
                            proof,
                        },
                        bx,
                    ));
                    a = b;
                    // grow only after two successes in a row
                    if streak >= 1 {
                        w = (2.0 * w).min(wmax);
                    }
                    streak += 1;
                }
                None => {
                    streak = 0;
                    w = 0.5 * (b - a);
                    if a + w <= a || w.is_nan() || w <= 1e-13 * b.abs().max(1.0) {
                        // name the cause: a strict sign change of g means a zero of odd
                        // multiplicity that double precision could not box
                        let (ga, gb) = (
                            RealScalar::sign(&self.g_point(a)),
                            RealScalar::sign(&self.g_point(b)),
                        );
                        let reason = match (ga, gb) {
                            (Some(x), Some(y)) if x == -y => UndecidedPiece::UnboxedSignChange {
                                floor: 1e-13 * b.abs().max(1.0),
                            },
                            _ => UndecidedPiece::MinimalWidth,
                        };
                        return Err(CriticalError::Undecided {
                            lo: a,
                            hi: b,
                            reason,
                        });
                    }
                }
            }
        }
        Ok(out)
    }

    /// Covers `[lo, hi]` by chunks in parallel.
    fn cover_parallel(
        &self,
        lo: f64,
        hi: f64,
        chunk: f64,
    ) -> Result<Vec<PieceResult>, CriticalError> {
        let n = (((hi - lo) / chunk).ceil() as usize).max(1);
        let bounds: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let a = if i == 0 { lo } else { lo + chunk * i as f64 };
                let b = if i + 1 == n {
                    hi
                } else {
                    lo + chunk * (i + 1) as f64
                };
                (a, b)
            })
            .collect();
        let parts: Result<Vec<_>, _> = bounds
            .par_iter()
            .map(|&(a, b)| self.cover_chunk(a, b))
            .collect();
        Ok(parts?.into_iter().flatten().collect())
    }

    /// The cover of `(0, bmax]` (a request of at most [`MAX_PIECES`] initial pieces).
    fn cover_to(&self, bmax: f64, chunk: f64) -> Result<Vec<PieceResult>, CriticalError> {
        if bmax.is_nan() || bmax <= 0.0 || !bmax.is_finite() {
            return Err(CriticalError::BadRequest(format!(
                "--beta-max must be a positive number, got {bmax}"
            )));
        }
        if bmax / self.h0 > MAX_PIECES {
            return Err(CriticalError::BadRequest(format!(
                "--beta-max {bmax} is too large for this model: the cover would need more \
                 than {MAX_PIECES:e} pieces of width {}",
                self.h0
            )));
        }
        self.cover_parallel(0.0, bmax, chunk)
    }

    /// The cover from 0 up to the `n`-th critical point (or to `cap`, whichever comes first),
    /// grown in batches sized by the density of points found so far.
    fn cover_count(
        &self,
        n: usize,
        cap: f64,
        chunk: f64,
    ) -> Result<Vec<PieceResult>, CriticalError> {
        if cap.is_nan() || cap <= 0.0 {
            return Err(CriticalError::BadRequest(format!(
                "β bound {cap} must be positive"
            )));
        }
        if n == 0 {
            return Err(CriticalError::BadRequest(
                "--count must be at least 1".into(),
            ));
        }
        let mut all = Vec::new();
        let mut found = 0usize;
        let mut lo = 0.0;
        let mut batch = chunk * 4.0;
        while found < n && lo < cap {
            let hi = (lo + batch).min(cap);
            let part = self.cover_parallel(lo, hi, chunk)?;
            found += part.iter().filter(|(_, b)| b.is_some()).count();
            all.extend(part);
            // grow the batch towards the expected remaining range
            let density = found as f64 / hi;
            let want = if density > 0.0 {
                (n.saturating_sub(found)) as f64 / density * 1.1
            } else {
                batch * 2.0
            };
            batch = want.clamp(chunk, batch * 8.0).max(chunk);
            lo = hi;
        }
        // keep the pieces up to the n-th critical point
        let mut cut = all.len();
        let mut k = 0;
        for (i, (_, b)) in all.iter().enumerate() {
            if b.is_some() {
                k += 1;
                if k == n {
                    cut = i + 1;
                    break;
                }
            }
        }
        all.truncate(cut);
        Ok(all)
    }

    /// The certified critical set in `range`.
    pub fn run(&self, range: Range) -> Result<CriticalSet, CriticalError> {
        let chunk = self.h0 * 32.0;
        let raw = match range {
            Range::BetaMax(bmax) => self.cover_to(bmax, chunk)?,
            Range::Count(n) => self.cover_count(n, self.beta_cap, chunk)?,
            Range::CountWithin(n, b) => self.cover_count(n, b.min(self.beta_cap), chunk)?,
        };
        let mut points = Vec::new();
        let mut pieces = Vec::with_capacity(raw.len());
        for (mut piece, bx) in raw {
            if let Some(bx) = bx {
                piece.proof = Proof::Critical(points.len());
                points.push(CriticalPoint {
                    n: points.len() + 1,
                    bx,
                });
            }
            pieces.push(piece);
        }
        let complete_up_to = pieces.last().map(|p| p.hi).unwrap_or(0.0);
        Ok(CriticalSet {
            points,
            pieces,
            complete_up_to,
        })
    }
}

/// Certified critical set of `p` in `range` (see [`CriticalSet`] for what is guaranteed).
pub fn critical_set(p: &CharFn, range: Range) -> Result<CriticalSet, CriticalError> {
    Search::new(p)?.run(range)
}
