//! Certified stability charts over a parameter plane (issue 11, the `stability` chart).
//!
//! Every cell of the plane is a box of parameters (α, model coefficients, delays). A cell is
//! counted when, for every listed component, the half-plane count on `Re λ ≥ 0`
//! ([`count_right_half_plane`]) succeeds with the characteristic function built over the whole
//! box ([`Model::charfn_over`]) and the cell's α-interval: the contour proof is uniform in the
//! parameters, so no root lies on the imaginary axis anywhere in the cell and the count is the
//! same at every point. A cell that fails is cut into four (quadtree) down to `max_depth`; the
//! leaves that still fail are "boundary" (not certified): they shrink around the crossing curves.

use rayon::prelude::*;
use rug::Rational;

use hopfcert_certificate::chart::{
    ChartAxis, ChartCell, ChartClaim, ChartShard, ChartWhat, DoubleHopfBox, FirstHopfCell,
    SurfaceBox,
};
use hopfcert_certificate::critical::Piece;
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_charfn::RatInterval;
use hopfcert_model::{exact_string, Component, Model, ModelError};
use hopfcert_verify::chart::{leaf_box, parameter_box, Axis, ALPHA, MAX_DEPTH};
use hopfcert_verify::chart_dhopf::MAX_N;

use super::bounds::count_right_half_plane;
use super::chart_dhopf::{double_hopf_column, surfaces_leaf};
use super::chart_hopf::{first_hopf_leaf, GuessCache};
use super::roots::CountOptions;

/// What to chart: the two axes, α when it is no axis, the components counted.
#[derive(Clone, Debug, PartialEq)]
pub struct ChartSpec {
    pub x: Axis,
    pub y: Axis,
    /// α when no axis is `alpha` (0 if `None`).
    pub alpha: Option<Rational>,
    /// Component names; empty means every component of the model.
    pub components: Vec<String>,
}

/// How hard to try: the quadtree depth and the contour options of each count.
#[derive(Clone, Debug)]
pub struct ChartOptions {
    /// Refinement depth of a grid cell (0: grid cells only); at most [`MAX_DEPTH`].
    pub max_depth: u32,
    /// Options of each half-plane count (a low contour depth fails fast on boundary cells).
    pub count: CountOptions,
    /// Grid cells in parallel (rayon).
    pub parallel: bool,
    /// Only this share of the grid cells (a sharded run; `chart merge` joins the shares).
    pub shard: Option<ChartShard>,
    /// What each leaf certifies.
    pub what: ChartWhat,
    /// Surfaces and double-Hopf charts: the critical points n = 1..`n_max` followed.
    pub n_max: usize,
}

impl Default for ChartOptions {
    fn default() -> Self {
        ChartOptions {
            max_depth: 3,
            count: CountOptions {
                max_depth: 18,
                symmetry: true,
                parallel: false,
                // cells run in parallel, each count is sequential: no chunks on the sides
                initial_depth: 0,
            },
            parallel: true,
            shard: None,
            what: ChartWhat::Stability,
            n_max: 3,
        }
    }
}

/// Bad chart input, naming what is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ChartError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("{0}")]
    Invalid(String),
}

/// The chart claim of `spec`: every leaf counted (proven for its whole box) or "boundary".
/// Deterministic: the same input gives the same claim whatever the thread count.
pub fn stability_chart(
    model: &Model,
    spec: &ChartSpec,
    opts: &ChartOptions,
) -> Result<ChartClaim, ChartError> {
    let comps = check_spec(model, spec, opts)?;
    let curves = match opts.what {
        ChartWhat::DoubleHopf => double_hopf(model, spec, &comps, opts),
        _ => Vec::new(),
    };
    let nx = spec.x.cells;
    let grid: Vec<[u32; 2]> = (0..spec.y.cells)
        .flat_map(|iy| (0..nx).map(move |ix| [ix, iy]))
        .filter(|[ix, iy]| {
            let g = u64::from(*iy) * u64::from(nx) + u64::from(*ix);
            opts.shard.is_none_or(|s| s.holds(g)) && opts.what != ChartWhat::DoubleHopf
        })
        .collect();
    let ctx = Ctx {
        model,
        spec,
        comps: &comps,
        opts,
        guesses: GuessCache::default(),
    };
    let run = |g: &[u32; 2]| -> Vec<ChartCell> {
        let mut out = Vec::new();
        let leaf = Leaf {
            grid: *g,
            path: String::new(),
            first: 0,
        };
        refine(&ctx, leaf, &mut out);
        out
    };
    let leaves: Vec<Vec<ChartCell>> = if opts.parallel {
        grid.par_iter().map(run).collect()
    } else {
        grid.iter().map(run).collect()
    };
    Ok(ChartClaim {
        x: axis_record(&spec.x),
        y: axis_record(&spec.y),
        what: opts.what,
        alpha: alpha_record(spec, opts.what),
        components: comps.iter().map(|c| c.name.clone()).collect(),
        max_depth: opts.max_depth,
        n_max: matches!(opts.what, ChartWhat::Surfaces | ChartWhat::DoubleHopf)
            .then_some(opts.n_max),
        shard: opts.shard,
        cells: leaves.into_iter().flatten().collect(),
        double_hopf: curves,
    })
}

/// The double-Hopf boxes of every grid column (of a shard: its columns), in column order
/// (columns in parallel).
fn double_hopf(
    model: &Model,
    spec: &ChartSpec,
    comps: &[&Component],
    opts: &ChartOptions,
) -> Vec<DoubleHopfBox> {
    let run = |ix: &u32| {
        let axes = (&spec.x, &spec.y);
        double_hopf_column(model, comps, axes, *ix, opts.n_max, opts.max_depth)
    };
    let cols: Vec<u32> = (0..spec.x.cells)
        .filter(|ix| opts.shard.is_none_or(|s| s.holds(u64::from(*ix))))
        .collect();
    let out: Vec<Vec<DoubleHopfBox>> = if opts.parallel {
        cols.par_iter().map(run).collect()
    } else {
        cols.iter().map(run).collect()
    };
    out.into_iter().flatten().collect()
}

/// The components to count, after checking the axes name α or model parameters (a delay axis
/// within its valid range).
fn check_spec<'m>(
    model: &'m Model,
    spec: &ChartSpec,
    opts: &ChartOptions,
) -> Result<Vec<&'m Component>, ChartError> {
    if spec.x.name == spec.y.name {
        return Err(ChartError::Invalid(format!(
            "--x and --y both name `{}`",
            spec.x.name
        )));
    }
    if let Some(s) = opts.shard.filter(|s| !s.is_valid()) {
        return Err(ChartError::Invalid(format!(
            "--shard {}/{}: I must be 1 to N",
            s.index, s.count
        )));
    }
    let on_axis = spec.x.name == ALPHA || spec.y.name == ALPHA;
    if !opts.what.is_stability() && (on_axis || spec.alpha.is_some()) {
        return Err(ChartError::Invalid(
            "--what first-hopf, surfaces, double-hopf: α is what is charted; it can be neither an axis nor --alpha".into(),
        ));
    }
    let curves = matches!(opts.what, ChartWhat::Surfaces | ChartWhat::DoubleHopf);
    if curves && !(1..=MAX_N).contains(&opts.n_max) {
        return Err(ChartError::Invalid(format!("--n-max must be 1 to {MAX_N}")));
    }
    if opts.max_depth > MAX_DEPTH {
        return Err(ChartError::Invalid(format!(
            "--depth {} is above {MAX_DEPTH}",
            opts.max_depth
        )));
    }
    let whole = |a: &Axis| RatInterval {
        lo: a.lo.clone(),
        hi: a.hi.clone(),
    };
    let probe = parameter_box(&spec.x, &spec.y, &whole(&spec.x), &whole(&spec.y), &None);
    model.check_box(&probe.0)?;
    let comps: Vec<&Component> = if spec.components.is_empty() {
        model.components.iter().collect()
    } else {
        spec.components
            .iter()
            .map(|n| model.component(n).map_err(ChartError::from))
            .collect::<Result<_, _>>()?
    };
    if opts.what == ChartWhat::Surfaces && comps.len() != 1 {
        return Err(ChartError::Invalid(
            "--what surfaces: name one component (--component NAME)".into(),
        ));
    }
    Ok(comps)
}

fn axis_record(a: &Axis) -> ChartAxis {
    ChartAxis {
        name: a.name.clone(),
        lo: exact_string(&a.lo),
        hi: exact_string(&a.hi),
        cells: a.cells,
    }
}

fn alpha_record(spec: &ChartSpec, what: ChartWhat) -> Option<String> {
    let on_axis = spec.x.name == ALPHA || spec.y.name == ALPHA;
    (!on_axis && what.is_stability()).then(|| exact_string(&spec.alpha.clone().unwrap_or_default()))
}

/// A quadtree leaf to prove: its grid cell, its path, and the component whose count is
/// tried first (the one whose count failed on the parent; search order only).
struct Leaf {
    grid: [u32; 2],
    path: String,
    first: usize,
}

/// What every leaf of one chart shares: its input and the first-Hopf guesses found so far.
struct Ctx<'a> {
    model: &'a Model,
    spec: &'a ChartSpec,
    comps: &'a [&'a Component],
    opts: &'a ChartOptions,
    guesses: GuessCache,
}

/// Certifies the leaf or splits it into its four quadrants (depth first).
fn refine(ctx: &Ctx, leaf: Leaf, out: &mut Vec<ChartCell>) {
    let (model, spec, comps, opts) = (ctx.model, ctx.spec, ctx.comps, ctx.opts);
    let Leaf { grid, path, first } = leaf;
    let Some([bx, by]) = leaf_box(&spec.x, &spec.y, grid, &path) else {
        return;
    };
    let mut failed = first;
    let proof = match opts.what {
        ChartWhat::Stability => count_leaf(model, spec, comps, opts, (&bx, &by), first)
            .map_err(|c| failed = c)
            .ok()
            .map(Proof::Counts),
        ChartWhat::FirstHopf => {
            let leaf = (&bx, &by);
            first_hopf_leaf(model, spec, comps, opts, leaf, &ctx.guesses)
                .map(|f| Proof::Hopf(Box::new(f)))
        }
        ChartWhat::Surfaces => {
            let (pbox, _) = parameter_box(&spec.x, &spec.y, &bx, &by, &None);
            surfaces_leaf(model, comps[0], &pbox, opts.n_max).map(Proof::Surfaces)
        }
        ChartWhat::DoubleHopf => None,
    };
    if proof.is_none() && (path.len() as u32) < opts.max_depth {
        for q in ['0', '1', '2', '3'] {
            let child = Leaf {
                grid,
                path: format!("{path}{q}"),
                first: failed,
            };
            refine(ctx, child, out);
        }
        return;
    }
    let mut cell = ChartCell {
        grid,
        path,
        x: [exact_string(&bx.lo), exact_string(&bx.hi)],
        y: [exact_string(&by.lo), exact_string(&by.hi)],
        unstable: None,
        counts: Vec::new(),
        first_hopf: None,
        surfaces: Vec::new(),
        cover: Vec::new(),
    };
    match proof {
        Some(Proof::Counts(cs)) => {
            let k = cs.iter().zip(comps);
            cell.unstable = Some(
                k.map(|(c, comp)| c.count * (comp.dim * comp.multiplicity) as u64)
                    .sum(),
            );
            cell.counts = cs;
        }
        Some(Proof::Hopf(f)) => cell.first_hopf = Some(*f),
        Some(Proof::Surfaces((b, cover))) => {
            cell.surfaces = b;
            cell.cover = cover;
        }
        None => {}
    }
    out.push(cell);
}

/// A leaf's proof: its counts (stability), its α̂ enclosure (first Hopf) or its surface boxes.
enum Proof {
    Counts(Vec<RootCountClaim>),
    Hopf(Box<FirstHopfCell>),
    Surfaces((Vec<SurfaceBox>, Vec<Piece>)),
}

/// One half-plane count per component over the leaf's box (in component order), or the
/// index of a component whose count fails. The component `first` is tried first, then the
/// others in order: the claims do not depend on that order, a failure ends sooner.
fn count_leaf(
    model: &Model,
    spec: &ChartSpec,
    comps: &[&Component],
    opts: &ChartOptions,
    (bx, by): (&RatInterval, &RatInterval),
    first: usize,
) -> Result<Vec<RootCountClaim>, usize> {
    let alpha = spec.alpha.clone().or(Some(Rational::new()));
    let (pbox, alpha_iv) = parameter_box(&spec.x, &spec.y, bx, by, &alpha);
    let first = first.min(comps.len().saturating_sub(1));
    let order = std::iter::once(first).chain((0..comps.len()).filter(|&i| i != first));
    let mut claims: Vec<Option<RootCountClaim>> = vec![None; comps.len()];
    for i in order {
        let c = comps[i];
        let f = model.charfn_over(c, &pbox).map_err(|_| i)?;
        let hp = count_right_half_plane(&f, &alpha_iv, &opts.count).map_err(|_| i)?;
        claims[i] = Some(hp.to_claim(&c.name));
    }
    Ok(claims.into_iter().flatten().collect())
}
