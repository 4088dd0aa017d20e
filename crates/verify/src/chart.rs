//! Re-checking chart claims (trusted base): the cell tiling, every leaf's box, and every counted
//! leaf's half-plane root counts over the leaf's parameter box.
//!
//! The leaves must be, per grid cell and in order, the leaves of one quadtree of depth at most
//! `max_depth` (so they tile the chart's rectangle, or of a shard its share of the grid cells); each box is recomputed exactly from its grid
//! index and path. A counted leaf's counts are re-walked by [`check_root_count_charfn`] on the
//! characteristic function built over the leaf's parameter box ([`Model::charfn_over`]), with
//! the leaf's α-interval; the unstable number is recomputed from them. No search.

use rayon::prelude::*;
use rug::Rational;

use hopfcert_certificate::chart::{ChartAxis, ChartCell, ChartClaim, ChartWhat, FirstHopfCell};
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_charfn::RatInterval;
use hopfcert_model::number::parse_exact;
use hopfcert_model::{Component, Model, ParamBox};

use crate::roots::check_root_count_charfn;

/// The name of the α axis.
pub const ALPHA: &str = "alpha";

/// Largest accepted quadtree depth (a leaf is 2^−depth of its grid cell per axis).
pub const MAX_DEPTH: u32 = 30;

/// An axis read exactly: `lo < hi`, at least one cell.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub name: String,
    pub lo: Rational,
    pub hi: Rational,
    pub cells: u32,
}

impl Axis {
    /// Reads a recorded axis; the reason (naming the field) when it is not valid.
    pub fn read(a: &ChartAxis, which: &str) -> Result<Axis, String> {
        let q =
            |s: &str, f: &str| parse_exact(s).map_err(|e| format!("chart {which}.{f} {s:?}: {e}"));
        let axis = Axis {
            name: a.name.clone(),
            lo: q(&a.lo, "lo")?,
            hi: q(&a.hi, "hi")?,
            cells: a.cells,
        };
        if axis.lo >= axis.hi {
            return Err(format!("chart {which}: lo must be < hi"));
        }
        if axis.cells == 0 {
            return Err(format!("chart {which}: cells must be ≥ 1"));
        }
        Ok(axis)
    }

    /// The exact sub-interval of grid cell `index` at quadtree offsets `bits` (the halves chosen
    /// from the top, most significant first) at depth `depth`.
    pub fn sub_interval(&self, index: u32, bits: u64, depth: u32) -> RatInterval {
        let width = Rational::from(&self.hi - &self.lo) / self.cells;
        let leaf = width.clone() / (Rational::from(1) << depth);
        let lo = Rational::from(&width * index) + &self.lo + Rational::from(&leaf * bits);
        let hi = Rational::from(&lo + &leaf);
        RatInterval { lo, hi }
    }
}

/// The exact x- and y-intervals of the leaf at `grid` with quadrant digits `path` (see
/// [`ChartCell::path`]); `None` if a digit is not 0–3 or the path is longer than [`MAX_DEPTH`].
pub fn leaf_box(x: &Axis, y: &Axis, grid: [u32; 2], path: &str) -> Option<[RatInterval; 2]> {
    let depth = u32::try_from(path.len()).ok().filter(|d| *d <= MAX_DEPTH)?;
    let (mut bx, mut by) = (0u64, 0u64);
    for c in path.chars() {
        let d = c.to_digit(4)? as u64;
        bx = 2 * bx + (d & 1);
        by = 2 * by + (d >> 1);
    }
    Some([
        x.sub_interval(grid[0], bx, depth),
        y.sub_interval(grid[1], by, depth),
    ])
}

/// Certified iff the chart claim re-checks against `model`: axes, components, tiling, every
/// leaf's box and every counted leaf's counts; otherwise the first failure, naming the leaf.
pub fn check_chart(claim: &ChartClaim, model: &Model) -> Result<(), String> {
    let x = Axis::read(&claim.x, "x")?;
    let y = Axis::read(&claim.y, "y")?;
    if x.name == y.name {
        return Err(format!("chart: both axes are `{}`", x.name));
    }
    if claim.max_depth > MAX_DEPTH {
        return Err(format!("chart: max_depth above {MAX_DEPTH}"));
    }
    let alpha = chart_alpha(claim, &x, &y)?;
    let comps = chart_components(claim, model)?;
    check_n_max(claim, &comps)?;
    if claim.what == ChartWhat::DoubleHopf {
        return crate::chart_dhopf::check_double_hopf_chart(claim, model, &comps, &x, &y);
    }
    if !claim.double_hopf.is_empty() {
        return Err("chart: double-Hopf boxes in a chart of another kind".into());
    }
    check_tiling(claim, &x, &y)?;
    claim.cells.par_iter().try_for_each(|cell| {
        check_cell(
            cell,
            model,
            &comps,
            (&x, &y),
            &alpha,
            (claim.what, claim.n_max),
        )
        .map_err(|e| format!("chart cell {:?} path {:?}: {e}", cell.grid, cell.path))
    })
}

/// α when no axis is α: recorded exactly; absent when an axis is α (and for a first-Hopf
/// chart, where α is what is charted and no axis may be α).
fn chart_alpha(claim: &ChartClaim, x: &Axis, y: &Axis) -> Result<Option<Rational>, String> {
    let on_axis = x.name == ALPHA || y.name == ALPHA;
    if !claim.what.is_stability() {
        return match (&claim.alpha, on_axis) {
            (None, false) => Ok(None),
            _ => Err(
                "chart: a first-Hopf, surfaces or double-Hopf chart has no alpha and no alpha axis"
                    .into(),
            ),
        };
    }
    match (&claim.alpha, on_axis) {
        (None, true) => Ok(None),
        (Some(a), false) => parse_exact(a)
            .map(Some)
            .map_err(|e| format!("chart alpha {a:?}: {e}")),
        (Some(_), true) => Err("chart: alpha is given but is also an axis".into()),
        (None, false) => Err("chart: no axis is alpha and no alpha is given".into()),
    }
}

/// `n_max` is given (≥ 1) exactly for surfaces and double-Hopf charts; a surfaces chart has
/// one component.
fn check_n_max(claim: &ChartClaim, comps: &[&Component]) -> Result<(), String> {
    let wants = matches!(claim.what, ChartWhat::Surfaces | ChartWhat::DoubleHopf);
    match (claim.n_max, wants) {
        (None, false) => {}
        (Some(n), true) if (1..=crate::chart_dhopf::MAX_N).contains(&n) => {}
        _ => {
            return Err(format!(
            "chart: n_max must be 1 to {} for surfaces and double-Hopf charts, absent otherwise",
            crate::chart_dhopf::MAX_N
        ))
        }
    }
    if claim.what == ChartWhat::Surfaces && comps.len() != 1 {
        return Err("chart: a surfaces chart has exactly one component".into());
    }
    Ok(())
}

fn chart_components<'m>(
    claim: &ChartClaim,
    model: &'m Model,
) -> Result<Vec<&'m Component>, String> {
    if claim.components.is_empty() {
        return Err("chart: no component is counted".into());
    }
    let mut out: Vec<&Component> = Vec::new();
    for name in &claim.components {
        let c = model.component(name).map_err(|e| e.to_string())?;
        if out.iter().any(|o| o.name == c.name) {
            return Err(format!("chart: component {name} listed twice"));
        }
        out.push(c);
    }
    Ok(out)
}

/// The leaves are, grid cell by grid cell in row order (of a shard: its grid cells only),
/// exactly the leaves of a quadtree of depth ≤ `max_depth` in depth-first order.
pub fn check_tiling(claim: &ChartClaim, x: &Axis, y: &Axis) -> Result<(), String> {
    if let Some(s) = &claim.shard {
        if !s.is_valid() {
            return Err(format!(
                "chart: shard {}/{} is not a share",
                s.index, s.count
            ));
        }
    }
    let mut rest = claim.cells.as_slice();
    for iy in 0..y.cells {
        for ix in 0..x.cells {
            let g = u64::from(iy) * u64::from(x.cells) + u64::from(ix);
            if claim.shard.is_some_and(|s| !s.holds(g)) {
                continue;
            }
            let mut path = String::new();
            rest = take_tree(rest, [ix, iy], &mut path, claim.max_depth)
                .ok_or_else(|| format!("chart: the leaves of grid cell [{ix}, {iy}] do not form a quadtree of depth ≤ {}", claim.max_depth))?;
        }
    }
    if !rest.is_empty() {
        return Err(format!("chart: {} leaves beyond the grid", rest.len()));
    }
    Ok(())
}

/// Consumes the leaves of the subtree at `path`; `None` if they do not form one.
fn take_tree<'c>(
    cells: &'c [ChartCell],
    grid: [u32; 2],
    path: &mut String,
    max_depth: u32,
) -> Option<&'c [ChartCell]> {
    let first = cells.first()?;
    if first.grid == grid && first.path == *path {
        return Some(&cells[1..]);
    }
    if path.len() as u32 >= max_depth {
        return None;
    }
    let mut rest = cells;
    for q in ['0', '1', '2', '3'] {
        path.push(q);
        rest = take_tree(rest, grid, path, max_depth)?;
        path.pop();
    }
    Some(rest)
}

/// One leaf: its recorded box, and for a counted leaf every count and the unstable number.
fn check_cell(
    cell: &ChartCell,
    model: &Model,
    comps: &[&Component],
    (x, y): (&Axis, &Axis),
    alpha: &Option<Rational>,
    (what, n_max): (ChartWhat, Option<usize>),
) -> Result<(), String> {
    let [bx, by] = leaf_box(x, y, cell.grid, &cell.path).ok_or("unreadable path")?;
    same(&cell.x, &bx, "x")?;
    same(&cell.y, &by, "y")?;
    let surfaces = what == ChartWhat::Surfaces;
    let carries = !cell.surfaces.is_empty() || !cell.cover.is_empty();
    if carries && !surfaces {
        return Err("a leaf of another chart carries surface boxes or a cover".into());
    }
    if surfaces || what == ChartWhat::FirstHopf {
        if cell.unstable.is_some() || !cell.counts.is_empty() {
            return Err("a first-Hopf or surfaces leaf carries stability counts".into());
        }
        if surfaces && cell.first_hopf.is_some() {
            return Err("a surfaces leaf carries a first-Hopf enclosure".into());
        }
        let (pbox, _) = parameter_box(x, y, &bx, &by, &None);
        if surfaces {
            return crate::chart_dhopf::check_surfaces(
                (&cell.surfaces, &cell.cover),
                n_max,
                model,
                comps[0],
                &pbox,
            );
        }
        return match &cell.first_hopf {
            Some(h) => check_first_hopf(h, model, comps, &pbox),
            None => Ok(()),
        };
    }
    if cell.first_hopf.is_some() {
        return Err("a stability leaf carries a first-Hopf enclosure".into());
    }
    let Some(k) = cell.unstable else {
        return match cell.counts.is_empty() {
            true => Ok(()),
            false => Err("a boundary cell carries counts".into()),
        };
    };
    if cell.counts.len() != comps.len() {
        return Err("one count per component is required".into());
    }
    let (pbox, alpha_iv) = parameter_box(x, y, &bx, &by, alpha);
    let mut total: u64 = 0;
    for (claim, comp) in cell.counts.iter().zip(comps) {
        check_half_plane(claim, comp, model, &pbox, &alpha_iv)?;
        let weight = (comp.dim as u64).checked_mul(comp.multiplicity as u64);
        total = weight
            .and_then(|w| w.checked_mul(claim.count))
            .and_then(|c| total.checked_add(c))
            .ok_or("the unstable number overflows")?;
    }
    if total != k {
        return Err(format!("unstable {k}, the counts give {total}"));
    }
    Ok(())
}

/// `claim` is a half-plane count on `Re λ ≥ 0` of `comp` over `alpha` and the parameter box
/// `pbox`, and it re-checks (the contour re-walked on P built over the box).
fn check_half_plane(
    claim: &RootCountClaim,
    comp: &Component,
    model: &Model,
    pbox: &ParamBox,
    alpha: &RatInterval,
) -> Result<(), String> {
    if claim.component != comp.name {
        return Err(format!(
            "count for {} where {} is due",
            claim.component, comp.name
        ));
    }
    if claim.half_plane_radius.is_none() || parse_exact(&claim.rect.re_min) != Ok(Rational::new()) {
        return Err("a count must be a half-plane count on Re λ ≥ 0".into());
    }
    let a = [parse_exact(&claim.alpha[0]), parse_exact(&claim.alpha[1])];
    if a != [Ok(alpha.lo.clone()), Ok(alpha.hi.clone())] {
        return Err("a count's alpha is not the one due".into());
    }
    let f = model.charfn_over(comp, pbox).map_err(|e| e.to_string())?;
    check_root_count_charfn(claim, &f).map_err(|e| format!("{}: {e}", comp.name))
}

/// A first-Hopf leaf (see [`FirstHopfCell`]): `0 < lo ≤ hi`; `below`, piece by piece of a
/// cover of [0, lo] read off the counts' α-intervals (consecutive, from 0 to lo), one count 0
/// per component in order; `above`, the named component's count at α = hi, positive.
fn check_first_hopf(
    h: &FirstHopfCell,
    model: &Model,
    comps: &[&Component],
    pbox: &ParamBox,
) -> Result<(), String> {
    let q = |s: &str| parse_exact(s).map_err(|e| format!("first_hopf alpha {s:?}: {e}"));
    let (lo, hi) = (q(&h.alpha[0])?, q(&h.alpha[1])?);
    if lo <= 0 || lo > hi {
        return Err("first_hopf: the enclosure must have 0 < lo ≤ hi".into());
    }
    if h.below.is_empty() || h.below.len() % comps.len() != 0 {
        return Err("first_hopf: below needs one count per component per piece".into());
    }
    let mut at = Rational::new();
    for piece in h.below.chunks(comps.len()) {
        let end = q(&piece[0].alpha[1])?;
        if end <= at {
            return Err("first_hopf: the pieces of [0, lo] do not advance".into());
        }
        let iv = RatInterval {
            lo: at.clone(),
            hi: end.clone(),
        };
        for (claim, comp) in piece.iter().zip(comps) {
            check_half_plane(claim, comp, model, pbox, &iv)?;
            if claim.count != 0 {
                return Err(format!(
                    "first_hopf: {} has roots in Re λ ≥ 0 below lo",
                    comp.name
                ));
            }
        }
        at = end;
    }
    if at != lo {
        return Err("first_hopf: the pieces do not end at lo".into());
    }
    let comp = comps
        .iter()
        .find(|c| c.name == h.component)
        .ok_or_else(|| format!("first_hopf: {} is not a charted component", h.component))?;
    check_half_plane(&h.above, comp, model, pbox, &RatInterval::point(hi))?;
    if h.above.count == 0 {
        return Err("first_hopf: no root in Re λ ≥ 0 at hi".into());
    }
    Ok(())
}

/// The model parameters of a leaf and its α-interval.
pub fn parameter_box(
    x: &Axis,
    y: &Axis,
    bx: &RatInterval,
    by: &RatInterval,
    alpha: &Option<Rational>,
) -> (ParamBox, RatInterval) {
    let mut pbox = ParamBox::new();
    let mut alpha_iv = alpha
        .clone()
        .map(RatInterval::point)
        .unwrap_or_else(|| RatInterval::point(Rational::new()));
    for (axis, iv) in [(x, bx), (y, by)] {
        if axis.name == ALPHA {
            alpha_iv = iv.clone();
        } else {
            pbox.insert(axis.name.clone(), iv.clone());
        }
    }
    (pbox, alpha_iv)
}

fn same(rec: &[String; 2], iv: &RatInterval, field: &str) -> Result<(), String> {
    if [parse_exact(&rec[0]), parse_exact(&rec[1])] == [Ok(iv.lo.clone()), Ok(iv.hi.clone())] {
        Ok(())
    } else {
        Err(format!("the recorded {field} is not the leaf's box"))
    }
}
