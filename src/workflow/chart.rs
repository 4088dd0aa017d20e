//! `hopfcert chart`: certified stability charts over a parameter plane (issue 11), the CSV form.
//!
//! The proofs are in `spectrum::chart` (search) and `verify::chart` (re-check); this file parses
//! the axis syntax, runs the chart into a certificate, writes the CSV, and joins the shard
//! certificates of a sharded run (`chart --shard I/N`, `chart merge`).

use std::time::Instant;

use hopfcert_certificate::chart::{ChartCell, ChartClaim, ChartShard, ChartWhat, DoubleHopfBox};
use hopfcert_certificate::{Certificate, Claim};
use hopfcert_model::number::parse_exact;
use hopfcert_model::Model;
use hopfcert_spectrum::chart::{stability_chart, ChartError, ChartOptions, ChartSpec};
use hopfcert_verify::chart::{check_tiling, Axis};

use super::WorkflowError;

/// Largest number of grid cells per axis (a chart ends in bounded time).
pub const MAX_CELLS: u32 = 2000;

/// Parses `NAME=LO:HI:N` (exact LO < HI, 1 ≤ N ≤ [`MAX_CELLS`]); `flag` names the option in
/// errors.
pub fn parse_axis(text: &str, flag: &str) -> Result<Axis, WorkflowError> {
    let bad = |m: String| WorkflowError::BadInput(format!("{flag} {text:?}: {m}"));
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=LO:HI:N".into()))?;
    let parts: Vec<&str> = range.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(bad("expected NAME=LO:HI:N (three fields after `=`)".into()));
    };
    let q = |s: &str, f: &str| parse_exact(s.trim()).map_err(|e| bad(format!("{f}: {e}")));
    let cells: u32 = n
        .trim()
        .parse()
        .map_err(|_| bad(format!("N = {n:?} is not a whole number")))?;
    if cells == 0 || cells > MAX_CELLS {
        return Err(bad(format!("N must be 1 to {MAX_CELLS}")));
    }
    let axis = Axis {
        name: name.trim().to_owned(),
        lo: q(lo, "LO")?,
        hi: q(hi, "HI")?,
        cells,
    };
    if axis.lo >= axis.hi {
        return Err(bad("LO must be < HI".into()));
    }
    Ok(axis)
}

/// A finished chart: the certificate (one chart claim) and the tallies.
#[derive(Clone, Debug)]
pub struct ChartOutcome {
    pub certificate: Certificate,
    /// Leaves counted, leaves left as boundary.
    pub counted: usize,
    pub boundary: usize,
    pub seconds: f64,
}

impl ChartOutcome {
    /// The chart claim of the certificate.
    pub fn claim(&self) -> Option<&ChartClaim> {
        self.certificate.claims.iter().find_map(|c| match c {
            Claim::Chart(x) => Some(x),
            _ => None,
        })
    }
}

/// Runs the stability chart of `spec` into a certificate that `verify` re-checks; bad axes or
/// components are [`WorkflowError::BadInput`]. Boundary cells are reported, not an error.
pub fn chart_stability(
    model: &Model,
    spec: &ChartSpec,
    opts: &ChartOptions,
) -> Result<ChartOutcome, WorkflowError> {
    let start = Instant::now();
    crate::spectrum::budget::set_stage("chart cells");
    let claim = stability_chart(model, spec, opts).map_err(|e| match e {
        ChartError::Model(m) => WorkflowError::BadInput(m.to_string()),
        ChartError::Invalid(m) => WorkflowError::BadInput(m),
    })?;
    let boundary = claim
        .cells
        .iter()
        .filter(|c| c.unstable.is_none() && c.first_hopf.is_none() && c.surfaces.is_empty())
        .count();
    let counted = claim.cells.len() - boundary;
    let mut certificate = Certificate::new(model);
    certificate.claims.push(Claim::Chart(claim));
    Ok(ChartOutcome {
        certificate,
        counted,
        boundary,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The chart as CSV: one row per leaf, `x_lo,x_hi,y_lo,y_hi,unstable` with the exact bounds and
/// `k` or `boundary`; a first-Hopf chart: `…,alpha_lo,alpha_hi,component` (empty when not
/// certified); a surfaces chart: `…,n,alpha_lo,alpha_hi,beta_lo,beta_hi`, one row per leaf and
/// n, n the proven index by β (a boundary leaf: one row with empty fields); a double-Hopf
/// chart: [`double_hopf_csv`].
pub fn chart_csv(claim: &ChartClaim) -> String {
    match claim.what {
        ChartWhat::DoubleHopf => return double_hopf_csv(claim),
        ChartWhat::Surfaces => return surfaces_csv(claim),
        _ => {}
    }
    let hopf = claim.what == ChartWhat::FirstHopf;
    let tail = if hopf {
        "alpha_lo,alpha_hi,component"
    } else {
        "unstable"
    };
    let mut s = format!(
        "{x}_lo,{x}_hi,{y}_lo,{y}_hi,{tail}\n",
        x = claim.x.name,
        y = claim.y.name
    );
    for c in &claim.cells {
        let value = match (&c.first_hopf, hopf) {
            (Some(h), _) => format!("{},{},{}", h.alpha[0], h.alpha[1], h.component),
            (None, true) => ",,".to_string(),
            (None, false) => c
                .unstable
                .map_or_else(|| "boundary".to_string(), |k| k.to_string()),
        };
        s.push_str(&format!(
            "{},{},{},{},{value}\n",
            c.x[0], c.x[1], c.y[0], c.y[1]
        ));
    }
    s
}

fn surfaces_csv(claim: &ChartClaim) -> String {
    let mut s = format!(
        "{x}_lo,{x}_hi,{y}_lo,{y}_hi,n,alpha_lo,alpha_hi,beta_lo,beta_hi\n",
        x = claim.x.name,
        y = claim.y.name
    );
    for c in &claim.cells {
        let head = format!("{},{},{},{}", c.x[0], c.x[1], c.y[0], c.y[1]);
        if c.surfaces.is_empty() {
            s.push_str(&format!("{head},,,,,\n"));
        }
        for b in &c.surfaces {
            s.push_str(&format!(
                "{head},{},{},{},{},{}\n",
                b.n, b.alpha[0], b.alpha[1], b.beta[0], b.beta[1]
            ));
        }
    }
    s
}

/// A double-Hopf chart as CSV: one row per box, the piece's x-interval, the box (y, α, β₁, β₂),
/// the two critical points (component and their proven index n by β, empty when not claimed)
/// and the enclosure of β₂/β₁.
pub fn double_hopf_csv(claim: &ChartClaim) -> String {
    let mut s = format!(
        "{x}_lo,{x}_hi,{y}_lo,{y}_hi,alpha_lo,alpha_hi,component_1,n_1,beta_1_lo,beta_1_hi,\
         component_2,n_2,beta_2_lo,beta_2_hi,ratio_lo,ratio_hi\n",
        x = claim.x.name,
        y = claim.y.name
    );
    for d in &claim.double_hopf {
        let n = |k: usize| d.index.get(k).map_or_else(String::new, |i| i.n.to_string());
        let (n1, n2) = (n(0), n(1));
        let fields = [
            &d.x[0],
            &d.x[1],
            &d.y[0],
            &d.y[1],
            &d.alpha[0],
            &d.alpha[1],
            &d.components[0],
            &n1,
            &d.beta[0][0],
            &d.beta[0][1],
            &d.components[1],
            &n2,
            &d.beta[1][0],
            &d.beta[1][1],
            &d.ratio[0],
            &d.ratio[1],
        ];
        let row: Vec<&str> = fields.iter().map(|f| f.as_str()).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

/// Joins the shard certificates of one sharded chart run into the certificate the unsharded
/// run writes (byte for byte, through the same writer). Each shard is first verified in full
/// (`verify_certificate`); then they must agree on everything but their share and cells,
/// carry every share 1..N of one N exactly once, and the joined leaves must tile the grid.
/// An error (bad input) names the shard and the disagreement.
pub fn merge_shards(shards: &[Certificate]) -> Result<Certificate, WorkflowError> {
    let bad = WorkflowError::BadInput;
    let first = shards.first().ok_or_else(|| bad("no shard given".into()))?;
    let claims: Vec<&ChartClaim> = shards
        .iter()
        .enumerate()
        .map(|(i, c)| shard_claim(c).map_err(|m| bad(format!("shard {}: {m}", i + 1))))
        .collect::<Result<_, _>>()?;
    let n = claims[0].shard.map_or(0, |s| s.count);
    let mut by_index: Vec<Option<&ChartClaim>> = vec![None; n as usize];
    for (i, (cert, claim)) in shards.iter().zip(&claims).enumerate() {
        let s = claim.shard.unwrap_or(ChartShard { index: 0, count: 0 });
        if s.count != n || !same_run(first, claims[0], cert, claim) {
            return Err(bad(format!(
                "shard {} ({}/{}) is not a share of the same chart run as the first",
                i + 1,
                s.index,
                s.count
            )));
        }
        let slot = &mut by_index[(s.index - 1) as usize];
        if slot.replace(claim).is_some() {
            return Err(bad(format!("share {}/{n} is given twice", s.index)));
        }
    }
    let shares: Vec<&ChartClaim> = by_index
        .iter()
        .enumerate()
        .map(|(i, c)| c.ok_or_else(|| bad(format!("share {}/{n} is missing", i + 1))))
        .collect::<Result<_, _>>()?;
    let merged = join_cells(claims[0], &shares)?;
    let mut out = first.clone();
    out.claims = vec![Claim::Chart(merged)];
    Ok(out)
}

/// The one chart claim of a shard certificate, after the certificate verifies.
fn shard_claim(cert: &Certificate) -> Result<&ChartClaim, String> {
    let claim = match cert.claims.as_slice() {
        [Claim::Chart(c)] => c,
        _ => return Err("not a chart certificate (one chart claim)".into()),
    };
    if claim.shard.is_none() {
        return Err("a whole chart, not a shard".into());
    }
    let report = hopfcert_verify::verify_certificate(cert);
    let failure = report.errors.first().cloned().or_else(|| {
        report
            .outcomes
            .iter()
            .find_map(|o| o.result.clone().err().map(|e| format!("{}: {e}", o.what)))
    });
    match failure {
        Some(e) => Err(format!("does not verify: {e}")),
        None => Ok(claim),
    }
}

/// Same model, provenance, summary and chart parameters (everything but share and cells).
fn same_run(c0: &Certificate, k0: &ChartClaim, c: &Certificate, k: &ChartClaim) -> bool {
    let strip = |k: &ChartClaim| ChartClaim {
        shard: None,
        cells: Vec::new(),
        double_hopf: Vec::new(),
        ..k.clone()
    };
    c.model == c0.model
        && c.provenance == c0.provenance
        && c.summary == c0.summary
        && strip(k) == strip(k0)
}

/// The leaves of every grid cell in row order (the double-Hopf boxes of every column in column
/// order), each taken from its share; the result's tiling is re-checked.
fn join_cells(template: &ChartClaim, shares: &[&ChartClaim]) -> Result<ChartClaim, WorkflowError> {
    let bad = WorkflowError::BadInput;
    let n = shares.len() as u64;
    let mut rest: Vec<&[ChartCell]> = shares.iter().map(|s| s.cells.as_slice()).collect();
    let mut cells = Vec::new();
    let nx = template.x.cells;
    for iy in 0..template.y.cells {
        for ix in 0..nx {
            let g = u64::from(iy) * u64::from(nx) + u64::from(ix);
            let r = &mut rest[(g % n) as usize];
            let k = r.iter().take_while(|c| c.grid == [ix, iy]).count();
            cells.extend_from_slice(&r[..k]);
            *r = &r[k..];
        }
    }
    let mut boxes: Vec<&[DoubleHopfBox]> =
        shares.iter().map(|s| s.double_hopf.as_slice()).collect();
    let mut double_hopf = Vec::new();
    for ix in 0..nx {
        let r = &mut boxes[(u64::from(ix) % n) as usize];
        let k = r.iter().take_while(|b| b.grid_x == ix).count();
        double_hopf.extend_from_slice(&r[..k]);
        *r = &r[k..];
    }
    if cells.len() != shares.iter().map(|s| s.cells.len()).sum::<usize>()
        || double_hopf.len() != shares.iter().map(|s| s.double_hopf.len()).sum::<usize>()
    {
        return Err(bad(
            "a share holds leaves or boxes outside its grid cells".into()
        ));
    }
    let merged = ChartClaim {
        shard: None,
        cells,
        double_hopf,
        ..template.clone()
    };
    let x = Axis::read(&merged.x, "x").map_err(bad)?;
    let y = Axis::read(&merged.y, "y").map_err(bad)?;
    if merged.what != ChartWhat::DoubleHopf {
        check_tiling(&merged, &x, &y).map_err(bad)?;
    }
    Ok(merged)
}
