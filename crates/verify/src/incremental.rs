//! Verifying many small changes of one certificate without re-checking what they cannot
//! affect (the mutation test's every-mutant run: thousands of one-leaf changes of one
//! certificate). [`Baseline::verify_changed`] and [`Baseline::verify_with_leaves`] give the same
//! [`Report`] as [`verify_certificate`] of the changed certificate; they only skip re-checks
//! whose outcome is known.
//!
//! Why the outcome of a skipped check is known. [`verify_certificate`] is
//! (1) the model text parsed, (2) one check per claim, (3) the document-wide checks (duplicate
//! keys, the model record, the summary fields, no vacuous pass, the certified flags, the tail
//! summary), all recomputed here for every changed certificate. A claim's check (2) is a
//! deterministic function of the claim, the parsed model, and the values of the index lookups
//! it makes: no claim check reads `cert.claims` or the summary itself, every cross-reference is
//! an [`Index`](crate::index::Index) accessor, and the lookups of a key `k` return values
//! determined by the ordered list of the claims whose key is `k` (or, for [`Key::Len`], by
//! their number). So when the model text is the same, a claim's content is the same and no key
//! it read in the base run has a different claim list in the changed certificate, every lookup
//! it makes returns what it returned in the base run (by induction over the lookups, the check
//! takes the same path), and its outcome is the base outcome. Any other claim is re-checked.
//! The degree data of Γ and the outcomes of degree records are functions of the model text
//! (and the record) only, so they are carried over too.
//!
//! A chart claim is one claim of many leaves; [`Baseline::verify_with_leaves`] re-checks only the
//! changed leaves and double-Hopf boxes (see [`chart_leaves_ok`]).

use std::collections::HashMap;

use hopfcert_certificate::chart::{ChartCell, ChartClaim, ChartWhat, DoubleHopfBox};
use hopfcert_certificate::{Certificate, Claim};

use crate::index::Key;
use crate::{verify_certificate, verify_with, ClaimOutcome, Report, Reuse};

/// A verified certificate with what its checks read, to verify changed copies of it.
pub struct Baseline<'a> {
    cert: &'a Certificate,
    report: Report,
    /// Per claim, the keys its check read.
    reads: Vec<Vec<Key>>,
    /// The model text parsed once.
    model: Option<hopfcert_model::Model>,
    /// The degree data and degree records of the model, carried from change to change.
    cache: std::cell::RefCell<Reuse<'static>>,
}

/// The ordered claims of every key in `claims` (by position).
fn by_key(claims: &[Claim]) -> HashMap<Key, Vec<&Claim>> {
    let mut m: HashMap<Key, Vec<&Claim>> = HashMap::new();
    for c in claims {
        m.entry(Key::of(c)).or_default().push(c);
    }
    m
}

/// The keys whose ordered claim lists differ between `a` and `b` (and [`Key::Len`] if their
/// lengths differ): every key a lookup can answer differently for `b` than for `a`.
pub fn changed_keys(a: &[Claim], b: &[Claim]) -> std::collections::HashSet<Key> {
    let (ka, kb) = (by_key(a), by_key(b));
    let mut out: std::collections::HashSet<Key> = ka
        .iter()
        .filter(|(k, v)| kb.get(*k) != Some(*v))
        .map(|(k, _)| k.clone())
        .collect();
    out.extend(kb.keys().filter(|k| !ka.contains_key(*k)).cloned());
    if a.len() != b.len() {
        out.insert(Key::Len);
    }
    out
}

impl<'a> Baseline<'a> {
    /// Verifies `cert` once (the report is [`verify_certificate`]'s) and records what each
    /// claim's check read.
    pub fn new(cert: &'a Certificate) -> Baseline<'a> {
        let mut reuse = Reuse {
            log: true,
            ..Reuse::default()
        };
        let report = verify_with(cert, &mut reuse);
        let reads = std::mem::take(&mut reuse.reads);
        reuse.log = false;
        let model = hopfcert_model::parse_str(&cert.model.source_toml, "model").ok();
        Baseline {
            cert,
            model,
            report,
            reads,
            cache: std::cell::RefCell::new(reuse),
        }
    }

    /// The report of the base certificate.
    pub fn report(&self) -> &Report {
        &self.report
    }

    /// The report [`verify_certificate`]`(changed)` gives: with another model text everything is
    /// re-checked; otherwise a claim equal to a base claim near its position (the same, one
    /// before, one after) whose check read no changed key (see [`changed_keys`]) keeps that
    /// base claim's outcome, and everything else is re-checked (the module's argument).
    pub fn verify_changed(&self, changed: &Certificate) -> Report {
        if changed.model.source_toml != self.cert.model.source_toml {
            return verify_certificate(changed);
        }
        let keys = changed_keys(&self.cert.claims, &changed.claims);
        let base = &self.cert.claims;
        let known = |i: usize, c: &Claim| -> Option<Result<(), String>> {
            [Some(i), i.checked_add(1), i.checked_sub(1)]
                .into_iter()
                .flatten()
                .filter(|&j| j < base.len() && base[j] == *c)
                .find(|&j| !self.reads[j].iter().any(|k| keys.contains(k)))
                .map(|j| self.report.outcomes[j].result.clone())
        };
        let mut guard = self.cache.borrow_mut();
        let mut reuse = Reuse {
            outcome: Some(&known),
            log: false,
            reads: Vec::new(),
            system: std::mem::take(&mut guard.system),
            records: std::mem::take(&mut guard.records),
        };
        let report = verify_with(changed, &mut reuse);
        guard.system = reuse.system;
        guard.records = reuse.records;
        report
    }

    /// The report [`verify_certificate`] gives for the base certificate with the chart claim
    /// `claim` changed by `changes`. The document-wide checks read no chart claim (they read
    /// claims through the index, where a chart is only counted and its presence is its key),
    /// and the claim's type, key and the number of claims are unchanged, so the base report's
    /// errors stay; the chart's outcome is [`chart_leaves_ok`]'s when the base chart verified,
    /// else a whole re-check.
    pub fn verify_with_leaves(&self, claim: usize, changes: &[LeafChange]) -> Report {
        let Some(Claim::Chart(c)) = self.cert.claims.get(claim) else {
            return self.report.clone();
        };
        let mut report = self.report.clone();
        let result = match (&self.model, &self.report.outcomes[claim].result) {
            (Some(m), Ok(())) => chart_leaves_ok(c, m, changes),
            (Some(m), Err(_)) => crate::chart::check_chart(&with_leaves(c, changes), m),
            (None, _) => return report,
        };
        report.outcomes[claim] = ClaimOutcome {
            result,
            ..report.outcomes[claim].clone()
        };
        report
    }
}

/// One changed leaf of a chart claim: leaf `k` of `cells`, or box `k` of `double_hopf`,
/// replaced.
#[derive(Clone, Debug)]
pub enum LeafChange {
    Cell(usize, ChartCell),
    DoubleHopf(usize, DoubleHopfBox),
}

/// `claim` with its leaves and boxes replaced as `changes` say (an index beyond the list is
/// ignored).
pub fn with_leaves(claim: &ChartClaim, changes: &[LeafChange]) -> ChartClaim {
    let mut c = claim.clone();
    for ch in changes {
        match ch {
            LeafChange::Cell(k, x) => {
                if let Some(slot) = c.cells.get_mut(*k) {
                    *slot = x.clone();
                }
            }
            LeafChange::DoubleHopf(k, x) => {
                if let Some(slot) = c.double_hopf.get_mut(*k) {
                    *slot = x.clone();
                }
            }
        }
    }
    c
}

/// [`check_chart`](crate::chart::check_chart)`(with_leaves(claim, changes), model)` is `Ok` iff
/// this is `Ok`, given that `check_chart(claim, model)` is `Ok`. A double-Hopf chart is its
/// header checks, the boxes' columns in order (checked here on the changed list) and one
/// independent check per box (its piece, its share, its Krawczyk test): the changed boxes are
/// checked as a chart with the same header holding only them, in their order. Otherwise see
/// [`chart_cells_ok`].
pub fn chart_leaves_ok(
    claim: &ChartClaim,
    model: &hopfcert_model::Model,
    changes: &[LeafChange],
) -> Result<(), String> {
    let mut cells = Vec::new();
    let mut boxes = Vec::new();
    for ch in changes {
        match ch {
            LeafChange::Cell(k, c) => cells.push((*k, c.clone())),
            LeafChange::DoubleHopf(k, b) if *k < claim.double_hopf.len() => boxes.push(b.clone()),
            LeafChange::DoubleHopf(..) => {}
        }
    }
    if !boxes.is_empty() {
        // the one condition across boxes: the columns in order (over the changed list)
        let now = |k: usize| {
            changes.iter().rev().find_map(|c| match c {
                LeafChange::DoubleHopf(j, b) if *j == k => Some(b),
                _ => None,
            })
        };
        let cols: Vec<u32> = (0..claim.double_hopf.len())
            .map(|k| now(k).unwrap_or(&claim.double_hopf[k]).grid_x)
            .collect();
        if cols.windows(2).any(|w| w[0] > w[1]) {
            return Err("chart: double-Hopf boxes out of column order".into());
        }
        let only = ChartClaim {
            double_hopf: boxes,
            ..header(claim, Vec::new())
        };
        if claim.what != ChartWhat::DoubleHopf || !claim.cells.is_empty() {
            return crate::chart::check_chart(&with_leaves(claim, changes), model);
        }
        crate::chart::check_chart(&only, model)?;
    }
    if cells.is_empty() {
        return Ok(());
    }
    chart_cells_ok(claim, model, &cells)
}

/// `claim` with leaf `k` replaced by `cell` for every `(k, cell)` of `cells` (an index beyond
/// the leaves is ignored).
pub fn with_cells(claim: &ChartClaim, cells: &[(usize, ChartCell)]) -> ChartClaim {
    let mut c = claim.clone();
    for (k, cell) in cells {
        if let Some(slot) = c.cells.get_mut(*k) {
            *slot = cell.clone();
        }
    }
    c
}

/// [`check_chart`](crate::chart::check_chart)`(with_cells(claim, cells), model)` is `Ok` iff this
/// is `Ok`, given that `check_chart(claim, model)` is `Ok`. Why: the whole check is the header
/// checks (axes, α, components, `n_max`; unchanged), the tiling (which reads the leaves' grid
/// cells and paths only) and one check per leaf, a function of the leaf's fields, its box
/// (exact, from the axes, its grid cell and its path), the axis names, α, the components, the
/// kind and `n_max`. The unchanged leaves passed in the base run. Here the tiling is re-checked
/// on the changed grid indices and paths (when a changed leaf moved), then each changed leaf
/// is checked as the one leaf of a chart whose axes are the leaf's box (one grid cell, path
/// `""`): that chart's header checks pass as the base's did (same names, α, components, kind,
/// `n_max`; a box has lo < hi), its tiling is the one leaf, and its leaf check is the leaf's
/// check on the same box. A shard is re-checked whole.
pub fn chart_cells_ok(
    claim: &ChartClaim,
    model: &hopfcert_model::Model,
    cells: &[(usize, ChartCell)],
) -> Result<(), String> {
    if claim.shard.is_some() || claim.what == ChartWhat::DoubleHopf {
        return crate::chart::check_chart(&with_cells(claim, cells), model);
    }
    let now = |k: usize| cells.iter().rev().find(|(j, _)| *j == k).map(|(_, c)| c);
    let moved = cells.iter().any(|(k, c)| {
        claim
            .cells
            .get(*k)
            .is_none_or(|b| b.grid != c.grid || b.path != c.path)
    });
    let x = crate::chart::Axis::read(&claim.x, "x")?;
    let y = crate::chart::Axis::read(&claim.y, "y")?;
    if moved {
        crate::chart::check_tiling(&places(claim, &now), &x, &y)?;
    }
    for (_, cell) in cells {
        let [bx, by] = crate::chart::leaf_box(&x, &y, cell.grid, &cell.path).ok_or_else(|| {
            format!(
                "chart cell {:?} path {:?}: unreadable path",
                cell.grid, cell.path
            )
        })?;
        let axis = |a: &hopfcert_certificate::chart::ChartAxis,
                    iv: &hopfcert_charfn::RatInterval| {
            hopfcert_certificate::chart::ChartAxis {
                name: a.name.clone(),
                lo: iv.lo.to_string(),
                hi: iv.hi.to_string(),
                cells: 1,
            }
        };
        let alone = ChartCell {
            grid: [0, 0],
            path: String::new(),
            ..cell.clone()
        };
        let one = ChartClaim {
            x: axis(&claim.x, &bx),
            y: axis(&claim.y, &by),
            ..header(claim, vec![alone])
        };
        crate::chart::check_chart(&one, model).map_err(|e| {
            e.replace(
                "[0, 0] path \"\"",
                &format!("{:?} path {:?}", cell.grid, cell.path),
            )
        })?;
    }
    Ok(())
}

/// `claim`'s header (no double-Hopf boxes) with the leaves `cells`.
fn header(claim: &ChartClaim, cells: Vec<ChartCell>) -> ChartClaim {
    ChartClaim {
        x: claim.x.clone(),
        y: claim.y.clone(),
        what: claim.what,
        alpha: claim.alpha.clone(),
        components: claim.components.clone(),
        max_depth: claim.max_depth,
        n_max: claim.n_max,
        shard: claim.shard,
        cells,
        double_hopf: Vec::new(),
    }
}

/// `claim`'s header with leaves that keep only the grid cell and path of each leaf (`now` of
/// its position when changed): all the tiling check reads.
fn places<'c>(claim: &'c ChartClaim, now: &dyn Fn(usize) -> Option<&'c ChartCell>) -> ChartClaim {
    let cells = (0..claim.cells.len())
        .map(|k| {
            let c = now(k).unwrap_or(&claim.cells[k]);
            ChartCell {
                grid: c.grid,
                path: c.path.clone(),
                x: Default::default(),
                y: Default::default(),
                unstable: None,
                counts: Vec::new(),
                first_hopf: None,
                surfaces: Vec::new(),
                cover: Vec::new(),
            }
        })
        .collect();
    header(claim, cells)
}
