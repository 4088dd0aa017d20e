//! Re-checking surfaces and double-Hopf charts (trusted base): every stored box by the
//! parametric Krawczyk test of [`crate::chart_krawczyk`], the double-Hopf boxes' x-pieces
//! recomputed exactly from column and path, and their β-ratio enclosures. No search.

use rayon::prelude::*;
use rug::Rational;

use hopfcert_certificate::chart::{ChartClaim, DoubleHopfBox, PointIndex, SurfaceBox};
use hopfcert_certificate::critical::Piece;
use hopfcert_charfn::RatInterval;
use hopfcert_model::number::parse_exact;
use hopfcert_model::{Component, Model, ParamBox};

use crate::chart::{Axis, MAX_DEPTH};
use crate::chart_krawczyk::{beta_ratio, joint_krawczyk, JointBox};

/// Largest `n_max` of a surfaces or double-Hopf chart.
pub const MAX_N: usize = 64;

/// An exact interval from a recorded `[LO, HI]` (decimals or rationals), `LO ≤ HI`.
pub fn read_interval(s: &[String; 2], field: &str) -> Result<RatInterval, String> {
    let q = |v: &str| parse_exact(v).map_err(|e| format!("{field} {v:?}: {e}"));
    let (lo, hi) = (q(&s[0])?, q(&s[1])?);
    if lo > hi {
        return Err(format!("{field}: LO > HI"));
    }
    Ok(RatInterval { lo, hi })
}

fn positive(iv: &RatInterval, field: &str) -> Result<(), String> {
    if iv.lo > 0 {
        Ok(())
    } else {
        Err(format!("{field} must be > 0"))
    }
}

/// A surfaces leaf (see [`SurfaceBox`]): empty (boundary, no cover), or `n_max` boxes labelled
/// 1, 2, … in order, positive, disjoint and increasing in β, each proven by Krawczyk over
/// `pbox`, and a cover proving their indices by β ([`crate::critical::cover_over`] on P over
/// `pbox`).
pub fn check_surfaces(
    (boxes, cover): (&[SurfaceBox], &[Piece]),
    n_max: Option<usize>,
    model: &Model,
    comp: &Component,
    pbox: &ParamBox,
) -> Result<(), String> {
    if boxes.is_empty() {
        return match cover.is_empty() {
            true => Ok(()),
            false => Err("a boundary surfaces leaf carries a cover".into()),
        };
    }
    if Some(boxes.len()) != n_max {
        return Err("a surfaces leaf needs one box per n ≤ n_max".into());
    }
    if let Some((i, s)) = boxes.iter().enumerate().find(|(i, s)| s.n != i + 1) {
        return Err(format!("surface box {i}: n = {}, {} is due", s.n, i + 1));
    }
    let pairs = boxes.iter().map(|b| (&b.alpha, &b.beta));
    check_point_boxes(pairs, model, comp, pbox).map_err(|e| format!("surface {e}"))?;
    let p = model.charfn_over(comp, pbox).map_err(|e| e.to_string())?;
    let betas: Vec<[String; 2]> = boxes.iter().map(|b| b.beta.clone()).collect();
    crate::critical::cover_over(&p, &comp.name, cover, &betas)
        .map_err(|e| format!("the cover of the surface indices: {e}"))?;
    Ok(())
}

/// Critical-point boxes `(alpha, beta)` of `comp`, n = 1, 2, … in order: α positive, the
/// β-intervals increasing and disjoint, each proven by the K = 1 Krawczyk test over `pbox` (so
/// each holds exactly one critical point at every point of `pbox`). `Ok` gives the top of the
/// last β-interval (0 for none); an error names the box by its n.
fn check_point_boxes<'a>(
    boxes: impl Iterator<Item = (&'a [String; 2], &'a [String; 2])>,
    model: &Model,
    comp: &Component,
    pbox: &ParamBox,
) -> Result<Rational, String> {
    let mut floor = Rational::new();
    for (i, (a, b)) in boxes.enumerate() {
        let n = i + 1;
        let (alpha, beta) = (read_interval(a, "alpha")?, read_interval(b, "beta")?);
        positive(&alpha, "alpha")?;
        if beta.lo <= floor {
            return Err(format!("n = {n}: β not above the previous box"));
        }
        floor = beta.hi.clone();
        let jb = JointBox {
            y: None,
            alpha,
            beta: vec![beta],
        };
        joint_krawczyk(model, &[comp], pbox, &jb)
            .ok_or_else(|| format!("n = {n}: the Krawczyk test fails on the box"))?;
    }
    Ok(floor)
}

/// A double-Hopf chart: no leaves, `n_max` given, the boxes in column order (of a shard: its
/// columns only), every box re-checked (see [`check_double_hopf`]); the first failure names the
/// box.
pub fn check_double_hopf_chart(
    claim: &ChartClaim,
    model: &Model,
    comps: &[&Component],
    x: &Axis,
    y: &Axis,
) -> Result<(), String> {
    if !claim.cells.is_empty() {
        return Err("chart: a double-Hopf chart has no leaves".into());
    }
    if claim.shard.is_some_and(|s| !s.is_valid()) {
        return Err("chart: the shard is not a share".into());
    }
    let cols: Vec<u32> = claim.double_hopf.iter().map(|b| b.grid_x).collect();
    if cols.windows(2).any(|w| w[0] > w[1]) {
        return Err("chart: double-Hopf boxes out of column order".into());
    }
    if let Some(c) = cols
        .iter()
        .find(|c| claim.shard.is_some_and(|s| !s.holds(u64::from(**c))))
    {
        return Err(format!("chart: column {c} is not in the shard"));
    }
    claim
        .double_hopf
        .par_iter()
        .enumerate()
        .try_for_each(|(i, b)| {
            check_double_hopf(b, model, comps, (x, y), (claim.max_depth, claim.n_max)).map_err(
                |e| {
                    format!(
                        "chart double_hopf[{i}] (column {} path {:?}): {e}",
                        b.grid_x, b.path
                    )
                },
            )
        })
}

/// The x-interval of grid column `grid_x` halved along `path` (`0` lower, `1` upper half);
/// `None` for another digit, a column beyond the axis or a path deeper than `max_depth`.
pub fn piece_interval(x: &Axis, grid_x: u32, path: &str, max_depth: u32) -> Option<RatInterval> {
    let depth = u32::try_from(path.len()).ok()?;
    if depth > max_depth.min(MAX_DEPTH) || grid_x >= x.cells {
        return None;
    }
    let mut bits = 0u64;
    for c in path.chars() {
        bits = 2 * bits + u64::from(c.to_digit(2)?);
    }
    Some(x.sub_interval(grid_x, bits, depth))
}

/// One double-Hopf box (see [`DoubleHopfBox`]): its proven indices at most `n_max`, its piece,
/// its two charted components, the box
/// inside the chart's y-range, positive, β-intervals disjoint for one component, Krawczyk on
/// the joint system over the piece, and the recorded ratio containing the proven one.
pub fn check_double_hopf(
    d: &DoubleHopfBox,
    model: &Model,
    comps: &[&Component],
    (x, y): (&Axis, &Axis),
    (max_depth, n_max): (u32, Option<usize>),
) -> Result<(), String> {
    let piece = piece_interval(x, d.grid_x, &d.path, max_depth).ok_or("unreadable piece")?;
    if let Some(ix) = d.index.iter().find(|ix| Some(ix.n) > n_max) {
        return Err(format!("index n = {} is above the chart's n_max", ix.n));
    }
    if read_interval(&d.x, "x")? != piece {
        return Err("the recorded x is not the piece's interval".into());
    }
    let pair: Vec<&Component> = d
        .components
        .iter()
        .map(|n| comps.iter().copied().find(|c| c.name == *n))
        .collect::<Option<_>>()
        .ok_or("a component of the box is not charted")?;
    let b = joint_box(d, y)?;
    if pair[0].name == pair[1].name && b.beta[0].hi >= b.beta[1].lo {
        return Err("one component: beta[0] must lie below beta[1]".into());
    }
    let mut fixed = ParamBox::new();
    fixed.insert(x.name.clone(), piece);
    let image = joint_krawczyk(model, &pair, &fixed, &b)
        .ok_or("the Krawczyk test fails on the joint system")?;
    let ratio = beta_ratio(&image, &b).ok_or("no ratio enclosure")?;
    let r = read_interval(&d.ratio, "ratio")?;
    let (lo, hi) = (
        Rational::from_f64(ratio.inf()),
        Rational::from_f64(ratio.sup()),
    );
    match (lo, hi) {
        (Some(lo), Some(hi)) if r.lo <= lo && hi <= r.hi => {}
        _ => return Err("the recorded ratio does not contain the proven β₂/β₁".into()),
    }
    check_indices(d, model, &pair, (&x.name, &y.name))
}

/// The box's `index` (see [`PointIndex`]): empty, or per critical point k the boxes below it
/// proven over the region `x × y` of the box and a cover naming them and `beta[k]` in order.
fn check_indices(
    d: &DoubleHopfBox,
    model: &Model,
    pair: &[&Component],
    (x, y): (&str, &str),
) -> Result<(), String> {
    if d.index.is_empty() {
        return Ok(());
    }
    if d.index.len() != 2 {
        return Err("index: one entry per critical point".into());
    }
    let mut region = ParamBox::new();
    region.insert(x.to_owned(), read_interval(&d.x, "x")?);
    region.insert(y.to_owned(), read_interval(&d.y, "y")?);
    for (k, (ix, comp)) in d.index.iter().zip(pair).enumerate() {
        check_index(ix, &d.beta[k], model, comp, &region)
            .map_err(|e| format!("index[{k}] (n = {}): {e}", ix.n))?;
    }
    Ok(())
}

/// One [`PointIndex`]: `n = below.len() + 1`; the boxes below positive, increasing and disjoint
/// in β, each proven by Krawczyk over `region`; the cover over `region` naming them and `beta`.
fn check_index(
    ix: &PointIndex,
    beta: &[String; 2],
    model: &Model,
    comp: &Component,
    region: &ParamBox,
) -> Result<(), String> {
    if ix.n != ix.below.len() + 1 {
        return Err("n must be one more than the boxes below".into());
    }
    let pairs = ix.below.iter().map(|[a, b]| (a, b));
    let floor = check_point_boxes(pairs, model, comp, region)?;
    if read_interval(beta, "beta")?.lo <= floor {
        return Err("the point's β is not above the boxes below".into());
    }
    let p = model.charfn_over(comp, region).map_err(|e| e.to_string())?;
    let mut betas: Vec<[String; 2]> = ix.below.iter().map(|b| b[1].clone()).collect();
    betas.push(beta.clone());
    crate::critical::cover_over(&p, &comp.name, &ix.cover, &betas)
        .map(|_| ())
        .map_err(|e| format!("the cover: {e}"))
}

/// The box of a double-Hopf record, exact; y within the chart's y-range, α and β positive.
fn joint_box(d: &DoubleHopfBox, y: &Axis) -> Result<JointBox, String> {
    let yv = read_interval(&d.y, "y")?;
    if yv.lo < y.lo || yv.hi > y.hi {
        return Err("y leaves the chart's range".into());
    }
    let alpha = read_interval(&d.alpha, "alpha")?;
    positive(&alpha, "alpha")?;
    let beta = [
        read_interval(&d.beta[0], "beta[0]")?,
        read_interval(&d.beta[1], "beta[1]")?,
    ];
    positive(&beta[0], "beta[0]")?;
    positive(&beta[1], "beta[1]")?;
    Ok(JointBox {
        y: Some((y.name.clone(), yv)),
        alpha,
        beta: beta.to_vec(),
    })
}
