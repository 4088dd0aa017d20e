//! First-Hopf charts (issue 11, `--what first-hopf`): α̂ over each cell as a certified interval.
//!
//! At the cell's centre and corners the certified critical sets of the components (first few
//! points by β) give guesses of α̂ and the components attaining it (search only). Then two
//! proofs over the whole cell, both half-plane counts whose contour proofs are uniform over the
//! cell's box: `above`, a guessed component's count at α = hi (above the largest guess) is
//! positive; `below`, every component's count is 0 on every piece of a cover of [0, lo] (lo
//! below the least guess), the pieces halved where a count fails. So α̂ ∈ [lo, hi] at every
//! parameter point of the cell (see [`FirstHopfCell`]); `lo` and `hi` move away from the
//! guesses until both proofs succeed.

use std::collections::HashMap;
use std::sync::Mutex;

use rug::Rational;

use hopfcert_certificate::chart::FirstHopfCell;
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_charfn::{CharFn, RatInterval};
use hopfcert_model::{exact_string, Component, Model};
use hopfcert_verify::chart::parameter_box;

use super::bounds::count_right_half_plane;
use super::chart::{ChartOptions, ChartSpec};
use super::critical::{critical_set, Range};

/// Relative distances of `lo` and `hi` from the guess, tried in turn.
const MARGINS: [f64; 4] = [1.0 / 512.0, 1.0 / 64.0, 1.0 / 8.0, 1.0 / 2.0];

/// Largest number of α-pieces in the cover of [0, lo].
const MAX_PIECES: usize = 48;

/// Critical points per component searched at the centre for the guess.
const GUESS_POINTS: usize = 8;

/// The certified enclosure of α̂ over the leaf `bx × by` with its proof, or `None` when the
/// guess or a proof fails (the leaf is then split or left as boundary).
pub fn first_hopf_leaf(
    model: &Model,
    spec: &ChartSpec,
    comps: &[&Component],
    opts: &ChartOptions,
    (bx, by): (&RatInterval, &RatInterval),
    cache: &GuessCache,
) -> Option<FirstHopfCell> {
    let (pbox, _) = parameter_box(&spec.x, &spec.y, bx, by, &None);
    let fs: Vec<CharFn> = comps
        .iter()
        .map(|c| model.charfn_over(c, &pbox).ok())
        .collect::<Option<_>>()?;
    let guesses = corner_guesses(model, spec, comps, (bx, by), cache)?;
    let (g_lo, g_hi) = guesses
        .iter()
        .fold((f64::INFINITY, 0f64), |(l, h), (a, _, _)| {
            (l.min(*a), h.max(*a))
        });
    let mut order: Vec<usize> = Vec::new();
    for (_, c, _) in &guesses {
        if !order.contains(c) {
            order.push(*c);
        }
    }
    let (hi, ci, above) = MARGINS.iter().find_map(|m| {
        let hi = dyadic(g_hi * (1.0 + m), true)?;
        order.iter().find_map(|&ci| {
            let c = count(&fs[ci], &RatInterval::point(hi.clone()), opts)?;
            (c.count > 0).then(|| (hi.clone(), ci, c.to_claim(&comps[ci].name)))
        })
    })?;
    let (lo, below) = MARGINS.iter().find_map(|m| {
        let lo = dyadic(g_lo * (1.0 - m), false).filter(|lo| *lo > 0)?;
        let below = cover_below(&fs, comps, &lo, opts)?;
        Some((lo, below))
    })?;
    Some(FirstHopfCell {
        alpha: [exact_string(&lo), exact_string(&hi)],
        component: comps[ci].name.clone(),
        below,
        above,
    })
}

/// The half-plane count of `f` over `alpha`, or `None` if not certified.
fn count(
    f: &CharFn,
    alpha: &RatInterval,
    opts: &ChartOptions,
) -> Option<super::bounds::HalfPlaneCount> {
    count_right_half_plane(f, alpha, &opts.count).ok()
}

/// Counts 0 for every component on pieces covering [0, lo] (in order, components inner); the
/// pieces are halved where a count fails; `None` if a count is positive or the pieces run out.
fn cover_below(
    fs: &[CharFn],
    comps: &[&Component],
    lo: &Rational,
    opts: &ChartOptions,
) -> Option<Vec<RootCountClaim>> {
    let mut todo = vec![RatInterval {
        lo: Rational::new(),
        hi: lo.clone(),
    }];
    let mut out = Vec::new();
    let mut pieces = 0usize;
    while let Some(piece) = todo.pop() {
        pieces += 1;
        if pieces > MAX_PIECES {
            return None;
        }
        match piece_counts(fs, comps, &piece, opts) {
            Some(Ok(claims)) => out.extend(claims),
            Some(Err(())) => return None,
            None => {
                let mid = Rational::from(&piece.lo + &piece.hi) / 2u32;
                // the upper half is done after the lower one (the stack is last in, first out)
                todo.push(RatInterval {
                    lo: mid.clone(),
                    hi: piece.hi,
                });
                todo.push(RatInterval {
                    lo: piece.lo,
                    hi: mid,
                });
            }
        }
    }
    Some(out)
}

/// Every component's count over `piece`: `Some(Ok)` all 0, `Some(Err)` one positive, `None`
/// one not certified.
fn piece_counts(
    fs: &[CharFn],
    comps: &[&Component],
    piece: &RatInterval,
    opts: &ChartOptions,
) -> Option<Result<Vec<RootCountClaim>, ()>> {
    let mut claims = Vec::with_capacity(fs.len());
    for (f, c) in fs.iter().zip(comps) {
        let hp = count(f, piece, opts)?;
        if hp.count > 0 {
            return Some(Err(()));
        }
        claims.push(hp.to_claim(&c.name));
    }
    Some(Ok(claims))
}

/// α*, the component attaining it and the critical point's n at the centre and the four
/// corners of the leaf (centre first): the least positive α among the first [`GUESS_POINTS`]
/// certified critical points of each component (search; no claim). `None` if a point has no
/// guess.
fn corner_guesses(
    model: &Model,
    spec: &ChartSpec,
    comps: &[&Component],
    (bx, by): (&RatInterval, &RatInterval),
    cache: &GuessCache,
) -> Option<Vec<(f64, usize, usize)>> {
    let mid = |i: &RatInterval| Rational::from(&i.lo + &i.hi) / 2u32;
    let xs = [mid(bx), bx.lo.clone(), bx.hi.clone()];
    let ys = [mid(by), by.lo.clone(), by.hi.clone()];
    let at = [(0, 0), (1, 1), (2, 1), (1, 2), (2, 2)];
    at.iter()
        .map(|&(i, j)| {
            let key = (xs[i].clone(), ys[j].clone());
            if let Some(g) = cache.get(&key) {
                return g;
            }
            let px = RatInterval::point(key.0.clone());
            let py = RatInterval::point(key.1.clone());
            let g = point_guess(model, spec, comps, &px, &py);
            cache.put(key, g);
            g
        })
        .collect()
}

/// The point guesses of one chart by exact parameter point: neighbouring leaves share
/// corners, and a quadrant's corners include its parent's corners and centre. Each value is
/// the deterministic `point_guess` of its point, so the chart does not depend on which leaf
/// computed it first (search only; no claim).
#[derive(Debug, Default)]
pub struct GuessCache {
    known: Mutex<HashMap<(Rational, Rational), Guess>>,
}

/// A point's guess: least critical α, its component's index and n (`None`: no guess).
type Guess = Option<(f64, usize, usize)>;

impl GuessCache {
    fn get(&self, key: &(Rational, Rational)) -> Option<Guess> {
        self.known.lock().ok()?.get(key).copied()
    }
    fn put(&self, key: (Rational, Rational), g: Guess) {
        if let Ok(mut m) = self.known.lock() {
            m.insert(key, g);
        }
    }
}

/// The least positive critical α at one parameter point, with its component's index and n.
fn point_guess(
    model: &Model,
    spec: &ChartSpec,
    comps: &[&Component],
    px: &RatInterval,
    py: &RatInterval,
) -> Option<(f64, usize, usize)> {
    let (pbox, _) = parameter_box(&spec.x, &spec.y, px, py, &None);
    let mut best: Option<(f64, usize, usize)> = None;
    for (i, c) in comps.iter().enumerate() {
        let f = model.charfn_over(c, &pbox).ok()?;
        let Ok(set) = critical_set(&f, Range::Count(GUESS_POINTS)) else {
            continue;
        };
        for p in &set.points {
            let a = p.bx.alpha.mid();
            if a > 0.0 && best.is_none_or(|(b, _, _)| a < b) {
                best = Some((a, i, p.n));
            }
        }
    }
    best
}

/// `x` rounded to 16 significant bits, up or down (exact dyadic); `None` if not finite.
fn dyadic(x: f64, up: bool) -> Option<Rational> {
    if !x.is_finite() || x <= 0.0 {
        return None;
    }
    let e = x.log2().floor() as i32 - 15;
    let unit = 2f64.powi(e);
    let m = if up {
        (x / unit).ceil()
    } else {
        (x / unit).floor()
    };
    Rational::from_f64(m * unit)
}
