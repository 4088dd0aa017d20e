//! Critical surfaces and double-Hopf curves over a parameter plane (issue 11, `--what surfaces`
//! and `--what double-hopf`); search only, every box proven by the checker's own test
//! ([`joint_krawczyk`]) before it is recorded.
//!
//! Both follow critical points of the joint system "K critical points at one α" from a guess
//! (certified critical sets at one parameter point, Newton in doubles) over a piece of the
//! plane: the box is the guess widened by the first-order motion of the solution over the piece
//! (the tangent `−J⁻¹ ∂F/∂p` times the piece's half-widths), by growing factors, until the
//! Krawczyk test holds. A double-Hopf seed is a sign change of `α_a − α_b` between two
//! followed critical points a, b (the two least α at both scan points: the primary curves,
//! where the first Hopf switches between them) along a scan of y at the centre of a grid
//! column; a column whose box fails is halved down to the depth bound.

use rug::Rational;

use hopfcert_certificate::chart::{DoubleHopfBox, PointIndex, SurfaceBox};
use hopfcert_certificate::critical::{Piece, PieceProof};
use hopfcert_charfn::{CharFn, RatInterval};
use hopfcert_interval::{f64_decimal_directed, CRect, ComplexScalar, Interval};
use hopfcert_model::{exact_string, Component, Model, ParamBox};
use hopfcert_verify::chart::Axis;
use hopfcert_verify::chart_dhopf::{piece_interval, read_interval};
use hopfcert_verify::chart_krawczyk::{beta_ratio, invert, joint_krawczyk, JointBox};
use rug::float::Round;

use super::critical::{critical_set, Proof, Range, Search};
use super::report::piece_record;

/// Widening factors of the first-order box, tried in turn.
const FACTORS: [f64; 4] = [1.5, 3.0, 6.0, 12.0];

/// Scan points of y per grid cell of the y-axis (double-Hopf seeds).
const SCAN_PER_CELL: u32 = 3;

type C64 = CRect<f64>;

fn rat(x: f64) -> Rational {
    Rational::from_f64(x).unwrap_or_default()
}

fn mid(iv: &RatInterval) -> Rational {
    Rational::from(&iv.lo + &iv.hi) / 2u32
}

fn half(iv: &RatInterval) -> f64 {
    (Rational::from(&iv.hi - &iv.lo) / 2u32).to_f64()
}

/// The joint system of `comps` (one β each) at one α, with `y` an unknown when named.
struct Joint<'a> {
    model: &'a Model,
    comps: Vec<&'a Component>,
    y: Option<String>,
}

impl Joint<'_> {
    /// `pbox` with y at `z[0]` when y is an unknown.
    fn point_box(&self, pbox: &ParamBox, z: &[f64]) -> ParamBox {
        let mut p = pbox.clone();
        if let Some(y) = &self.y {
            p.insert(y.clone(), RatInterval::point(rat(z[0])));
        }
        p
    }

    /// F and its Jacobian in the unknowns (y?, α, β…) at a point, in doubles.
    fn eval(&self, pbox: &ParamBox, z: &[f64]) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
        let n = z.len();
        let off = usize::from(self.y.is_some());
        let p = self.point_box(pbox, z);
        let mut f = Vec::with_capacity(n);
        let mut j = vec![vec![0.0; n]; n];
        for (i, c) in self.comps.iter().enumerate() {
            let ch = self.model.charfn_over(c, &p).ok()?;
            let lam = C64::new(0.0, z[off + 1 + i]);
            let jet = ch.eval_jet::<C64>(&z[off], &lam);
            f.extend([jet.v.re(), jet.v.im()]);
            let db = jet.d_l.mul_i();
            (j[2 * i][off], j[2 * i + 1][off]) = (jet.d_a.re(), jet.d_a.im());
            (j[2 * i][off + 1 + i], j[2 * i + 1][off + 1 + i]) = (db.re(), db.im());
            if let Some(y) = &self.y {
                let s = self.slope(&p, c, y, z[off], z[off + 1 + i])?;
                (j[2 * i][0], j[2 * i + 1][0]) = s;
            }
        }
        Some((f, j))
    }

    /// `(Re, Im) ∂P_c/∂name` at (α, iβ), in doubles.
    fn slope(&self, p: &ParamBox, c: &Component, name: &str, a: f64, b: f64) -> Option<(f64, f64)> {
        let s: CharFn = self.model.charfn_slope(c, p, name).ok()?;
        let v = s.eval::<C64>(&a, &C64::new(0.0, b));
        Some((v.re(), v.im()))
    }

    /// Newton's method from `z`; `None` unless it converges.
    fn newton(&self, pbox: &ParamBox, mut z: Vec<f64>) -> Option<Vec<f64>> {
        for _ in 0..30 {
            let (f, j) = self.eval(pbox, &z)?;
            let dz = mat_vec(&invert(j)?, &f);
            let mut size = 0f64;
            for (zi, d) in z.iter_mut().zip(&dz) {
                *zi -= d;
                size = size.max(d.abs() / (1.0 + zi.abs()));
            }
            if !size.is_finite() {
                return None;
            }
            if size < 1e-14 {
                return Some(z);
            }
        }
        None
    }

    /// `|dz/dp| · h_p` summed over the moving parameters: the first-order motion of the zero.
    fn motion(&self, pbox: &ParamBox, z: &[f64], moving: &[(String, f64)]) -> Option<Vec<f64>> {
        let (_, j) = self.eval(pbox, z)?;
        let inv = invert(j)?;
        let p = self.point_box(pbox, z);
        let off = usize::from(self.y.is_some());
        let mut r = vec![0.0; z.len()];
        for (name, h) in moving {
            let mut col = Vec::new();
            for (i, c) in self.comps.iter().enumerate() {
                let (re, im) = self.slope(&p, c, name, z[off], z[off + 1 + i])?;
                col.extend([re, im]);
            }
            for (ri, t) in r.iter_mut().zip(mat_vec(&inv, &col)) {
                *ri += t.abs() * h;
            }
        }
        Some(r)
    }

    /// The first box around `z` (radius `factor · motion`, plus a relative floor) that the
    /// checker's Krawczyk test proves over `over`, as recorded strings and the proven image.
    fn prove(
        &self,
        over: &ParamBox,
        z: &[f64],
        motion: &[f64],
    ) -> Option<(Vec<[String; 2]>, JointBox, Vec<Interval>)> {
        FACTORS.iter().find_map(|f| {
            let strings: Vec<[String; 2]> = z
                .iter()
                .zip(motion)
                .map(|(zi, m)| {
                    let r = f * m + 1e-11 * (1.0 + zi.abs());
                    [
                        f64_decimal_directed(zi - r, Round::Down),
                        f64_decimal_directed(zi + r, Round::Up),
                    ]
                })
                .collect();
            let b = self.joint_box(&strings)?;
            let image = joint_krawczyk(self.model, &self.comps, over, &b)?;
            Some((strings, b, image))
        })
    }

    /// The exact box the recorded strings stand for.
    fn joint_box(&self, s: &[[String; 2]]) -> Option<JointBox> {
        let iv: Vec<RatInterval> = s
            .iter()
            .map(|v| read_interval(v, "box").ok())
            .collect::<Option<_>>()?;
        let off = usize::from(self.y.is_some());
        Some(JointBox {
            y: self.y.clone().map(|n| (n, iv[0].clone())),
            alpha: iv[off].clone(),
            beta: iv[off + 1..].to_vec(),
        })
    }
}

fn mat_vec(a: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    a.iter()
        .map(|r| r.iter().zip(v).map(|(x, y)| x * y).sum())
        .collect()
}

/// The first `n_max` certified critical points (n, α, β) of `comp` at a parameter point
/// (search); `None` if the critical set fails or holds fewer.
fn critical_points(
    model: &Model,
    comp: &Component,
    p: &ParamBox,
    n_max: usize,
) -> Option<Vec<(usize, f64, f64)>> {
    let f = model.charfn_over(comp, p).ok()?;
    let set = critical_set(&f, Range::Count(n_max)).ok()?;
    let pts: Vec<_> = set
        .points
        .iter()
        .take(n_max)
        .map(|q| (q.n, q.bx.alpha.mid(), q.bx.beta.mid()))
        .collect();
    (pts.len() == n_max).then_some(pts)
}

/// The surfaces α_{n,j}, n ≤ `n_max`, over the leaf `pbox` (x and y over their intervals):
/// one proven box per n and the cover proving their indices (see [`SurfaceBox`]), or `None`
/// if a proof fails.
pub fn surfaces_leaf(
    model: &Model,
    comp: &Component,
    pbox: &ParamBox,
    n_max: usize,
) -> Option<(Vec<SurfaceBox>, Vec<Piece>)> {
    let out = boxes_over(model, comp, pbox, n_max)?;
    let betas: Vec<[String; 2]> = out.iter().map(|b| b.beta.clone()).collect();
    let cover = proven_cover(model, comp, pbox, &betas)?;
    Some((out, cover))
}

/// The first `count` critical points of `comp` (by β at the centre of `pbox`), each in a box
/// proven over `pbox` (see [`SurfaceBox`]), disjoint and increasing in β; `None` if one fails.
fn boxes_over(
    model: &Model,
    comp: &Component,
    pbox: &ParamBox,
    count: usize,
) -> Option<Vec<SurfaceBox>> {
    if count == 0 {
        return Some(Vec::new());
    }
    let centre: ParamBox = pbox
        .iter()
        .map(|(k, v)| (k.clone(), RatInterval::point(mid(v))))
        .collect();
    let moving: Vec<(String, f64)> = pbox.iter().map(|(k, v)| (k.clone(), half(v))).collect();
    let joint = Joint {
        model,
        comps: vec![comp],
        y: None,
    };
    let mut out: Vec<SurfaceBox> = Vec::new();
    for (n, a, b) in critical_points(model, comp, &centre, count)? {
        let z = joint.newton(&centre, vec![a, b])?;
        let m = joint.motion(&centre, &z, &moving)?;
        let (s, bx, _) = joint.prove(pbox, &z, &m)?;
        if out.last().is_some_and(|p| {
            read_interval(&p.beta, "").ok().map(|q| q.hi) >= Some(bx.beta[0].lo.clone())
        }) {
            return None;
        }
        out.push(SurfaceBox {
            n,
            alpha: s[0].clone(),
            beta: s[1].clone(),
        });
    }
    Some(out)
}

/// A cover over `pbox` naming `betas` in order ([`cover_around`]), re-checked by the checker's
/// own test before it is returned.
fn proven_cover(
    model: &Model,
    comp: &Component,
    pbox: &ParamBox,
    betas: &[[String; 2]],
) -> Option<Vec<Piece>> {
    let f = model.charfn_over(comp, pbox).ok()?;
    let cover = cover_around(&f, betas)?;
    hopfcert_verify::critical::cover_over(&f, &comp.name, &cover, betas).ok()?;
    Some(cover)
}

/// The index proof of a double-Hopf box's critical point (see [`PointIndex`]): the `n − 1`
/// critical points below it proven over `region`, and the cover naming them and `beta`.
fn point_index(
    model: &Model,
    comp: &Component,
    region: &ParamBox,
    n: usize,
    beta: &[String; 2],
) -> Option<PointIndex> {
    let below = boxes_over(model, comp, region, n.checked_sub(1)?)?;
    let mut betas: Vec<[String; 2]> = below.iter().map(|b| b.beta.clone()).collect();
    betas.push(beta.clone());
    let cover = proven_cover(model, comp, region, &betas)?;
    Some(PointIndex {
        n,
        below: below.into_iter().map(|b| [b.alpha, b.beta]).collect(),
        cover,
    })
}

/// A cover of `[0, end]` in β for `f` (P over a parameter box) naming the β-intervals `betas`
/// in order: around each a piece naming it (the checker tests g′ ≠ 0 there), the gaps covered
/// by the critical-set search, which must find no critical point in them. `None` if the search
/// fails or finds one; the caller re-checks the cover with the checker's own test.
fn cover_around(f: &CharFn, betas: &[[String; 2]]) -> Option<Vec<Piece>> {
    let search = Search::new(f).ok()?;
    let mut out: Vec<Piece> = Vec::new();
    let mut a = 0.0f64;
    for (i, b) in betas.iter().enumerate() {
        let beta = read_interval(b, "").ok()?;
        let (lo, hi) = (beta.lo.to_f64(), beta.hi.to_f64());
        let pad = (hi - lo).max(1e-9 * hi.max(1.0));
        let (c_lo, c_hi) = (lo - pad, hi + pad);
        if !(c_lo > a && rat(c_lo) <= beta.lo && rat(c_hi) >= beta.hi) {
            return None;
        }
        for (pc, _) in search.cover_chunk(a, c_lo).ok()? {
            if matches!(pc.proof, Proof::Critical(_)) {
                return None;
            }
            out.push(piece_record(&pc));
        }
        out.push(Piece {
            lo: hopfcert_interval::f64_decimal(c_lo),
            hi: hopfcert_interval::f64_decimal(c_hi),
            proof: PieceProof::CriticalPoint { n: i + 1 },
        });
        a = c_hi;
    }
    Some(out)
}

/// A followed critical point at a scan point: component index, n, α, β.
type Followed = (usize, usize, f64, f64);

/// The double-Hopf boxes of grid column `ix` (see [`DoubleHopfBox`]): seeds from a scan of y at
/// the column's centre, each followed over the column (halved where a box fails, to
/// `max_depth`). Pieces that fail at the depth bound are left out (no claim).
pub fn double_hopf_column(
    model: &Model,
    comps: &[&Component],
    (x, y): (&Axis, &Axis),
    ix: u32,
    n_max: usize,
    max_depth: u32,
) -> Vec<DoubleHopfBox> {
    let Some(col) = piece_interval(x, ix, "", 0) else {
        return Vec::new();
    };
    let mut centre = ParamBox::new();
    centre.insert(x.name.clone(), RatInterval::point(mid(&col)));
    let mut out = Vec::new();
    for (a, b, z) in seeds(model, comps, &centre, y, n_max) {
        let joint = Joint {
            model,
            comps: vec![comps[a.0], comps[b.0]],
            y: Some(y.name.clone()),
        };
        let Some(z) = joint.newton(&centre, z) else {
            continue;
        };
        let pair = [a, b];
        follow(
            &joint,
            (x, y),
            ix,
            &mut String::new(),
            &pair,
            z,
            max_depth,
            &mut out,
        );
    }
    out
}

/// Proves the piece at `path` of column `ix` from the guess `z`, or halves it.
#[allow(clippy::too_many_arguments)]
fn follow(
    joint: &Joint,
    (x, y): (&Axis, &Axis),
    ix: u32,
    path: &mut String,
    pair: &[Followed; 2],
    z: Vec<f64>,
    max_depth: u32,
    out: &mut Vec<DoubleHopfBox>,
) {
    let Some(piece) = piece_interval(x, ix, path, max_depth) else {
        return;
    };
    let mut at = ParamBox::new();
    at.insert(x.name.clone(), RatInterval::point(mid(&piece)));
    let Some(z) = joint.newton(&at, z) else {
        return;
    };
    let mut over = ParamBox::new();
    over.insert(x.name.clone(), piece.clone());
    let proven = joint
        .motion(&at, &z, &[(x.name.clone(), half(&piece))])
        .and_then(|m| joint.prove(&over, &z, &m))
        .filter(|(_, b, _)| inside_y(b, y) && ordered(joint, b));
    if let Some((s, b, image)) = proven {
        if let Some(r) = beta_ratio(&image, &b) {
            let mut region = over.clone();
            let index: Option<Vec<PointIndex>> = read_interval(&s[0], "y").ok().and_then(|yv| {
                region.insert(y.name.clone(), yv);
                (0..2)
                    .map(|k| {
                        point_index(joint.model, joint.comps[k], &region, pair[k].1, &s[2 + k])
                    })
                    .collect()
            });
            out.push(DoubleHopfBox {
                grid_x: ix,
                path: path.clone(),
                x: [exact_string(&piece.lo), exact_string(&piece.hi)],
                components: [joint.comps[0].name.clone(), joint.comps[1].name.clone()],
                y: s[0].clone(),
                alpha: s[1].clone(),
                beta: [s[2].clone(), s[3].clone()],
                ratio: [
                    f64_decimal_directed(r.inf(), Round::Down),
                    f64_decimal_directed(r.sup(), Round::Up),
                ],
                index: index.unwrap_or_default(),
            });
            return;
        }
    }
    if (path.len() as u32) < max_depth {
        for h in ['0', '1'] {
            path.push(h);
            follow(joint, (x, y), ix, path, pair, z.clone(), max_depth, out);
            path.pop();
        }
    }
}

fn inside_y(b: &JointBox, y: &Axis) -> bool {
    b.y.as_ref()
        .is_some_and(|(_, v)| v.lo >= y.lo && v.hi <= y.hi)
}

/// For one component twice, β₁'s interval below β₂'s (as the checker requires).
fn ordered(joint: &Joint, b: &JointBox) -> bool {
    joint.comps[0].name != joint.comps[1].name || b.beta[0].hi < b.beta[1].lo
}

/// Seeds (a, b, (y, α, β_a, β_b)) of the primary double-Hopf points on the line x = centre:
/// for every pair of followed critical points whose `α_a − α_b` changes sign between
/// consecutive scan points of y, the linear interpolation — kept when at the interpolated y no
/// other followed point has a smaller α (the pair is the first Hopf there).
fn seeds(
    model: &Model,
    comps: &[&Component],
    centre: &ParamBox,
    y: &Axis,
    n_max: usize,
) -> Vec<(Followed, Followed, Vec<f64>)> {
    let steps = y.cells.saturating_mul(SCAN_PER_CELL).max(2);
    let (lo, w) = (
        y.lo.to_f64(),
        (y.hi.to_f64() - y.lo.to_f64()) / f64::from(steps),
    );
    let scan: Vec<(f64, Option<Vec<Followed>>)> = (0..=steps)
        .map(|k| {
            let yk = lo + w * (f64::from(k) + if k == steps { -0.01 } else { 0.01 });
            (yk, followed(model, comps, centre, &y.name, yk, n_max))
        })
        .collect();
    let mut out = Vec::new();
    for win in scan.windows(2) {
        let ((y0, Some(p)), (y1, Some(q))) = (&win[0], &win[1]) else {
            continue;
        };
        for (i, u) in p.iter().enumerate() {
            for v in &p[i + 1..] {
                if let Some(s) =
                    crossing(model, comps, centre, (&y.name, *y0, *y1), (u, v), q, n_max)
                {
                    out.push(s);
                }
            }
        }
    }
    out
}

/// The seed of the pair (u, v) (u first by β) between y0 and y1 when `α_u − α_v` changes sign
/// and the pair has the least α at the interpolated y; `None` otherwise.
fn crossing(
    model: &Model,
    comps: &[&Component],
    centre: &ParamBox,
    (name, y0, y1): (&str, f64, f64),
    (u, v): (&Followed, &Followed),
    q: &[Followed],
    n_max: usize,
) -> Option<(Followed, Followed, Vec<f64>)> {
    let find = |f: &Followed| q.iter().find(|g| g.0 == f.0 && g.1 == f.1).copied();
    let (u1, v1) = (find(u)?, find(v)?);
    let (d0, d1) = (u.2 - v.2, u1.2 - v1.2);
    if (d0 < 0.0) == (d1 < 0.0) {
        return None;
    }
    let t = d0 / (d0 - d1);
    let lerp = |a: f64, b: f64| a + t * (b - a);
    let ys = lerp(y0, y1);
    let alpha = lerp(u.2, u1.2);
    let others = followed(model, comps, centre, name, ys, n_max)?;
    let slack = 1e-3 * alpha.abs();
    let first = others
        .iter()
        .filter(|g| !((g.0, g.1) == (u.0, u.1) || (g.0, g.1) == (v.0, v.1)))
        .all(|g| g.2 > alpha - slack);
    let (a, b) = if u.3 <= v.3 { (*u, *v) } else { (*v, *u) };
    let (a1, b1) = if u.3 <= v.3 { (u1, v1) } else { (v1, u1) };
    first.then(|| (a, b, vec![ys, alpha, lerp(a.3, a1.3), lerp(b.3, b1.3)]))
}

/// Every followed critical point (n ≤ `n_max` of each component) at (centre, y = `yv`).
fn followed(
    model: &Model,
    comps: &[&Component],
    centre: &ParamBox,
    y_name: &str,
    yv: f64,
    n_max: usize,
) -> Option<Vec<Followed>> {
    let mut p = centre.clone();
    p.insert(y_name.to_owned(), RatInterval::point(rat(yv)));
    let mut all: Vec<Followed> = Vec::new();
    for (ci, c) in comps.iter().enumerate() {
        let pts = critical_points(model, c, &p, n_max)?;
        all.extend(pts.into_iter().map(|(n, a, b)| (ci, n, a, b)));
    }
    Some(all)
}
