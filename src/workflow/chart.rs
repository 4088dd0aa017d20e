//! `hopfcert chart`: certified stability charts over a parameter plane (issue 11), the CSV form.
//!
//! The proofs are in `spectrum::chart` (search) and `verify::chart` (re-check); this file parses
//! the axis syntax, runs the chart into a certificate and writes the CSV.

use std::time::Instant;

use hopfcert_certificate::chart::ChartClaim;
use hopfcert_certificate::{Certificate, Claim};
use hopfcert_model::number::parse_exact;
use hopfcert_model::Model;
use hopfcert_spectrum::chart::{stability_chart, ChartError, ChartOptions, ChartSpec};
use hopfcert_verify::chart::Axis;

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
    let claim = stability_chart(model, spec, opts).map_err(|e| match e {
        ChartError::Model(m) => WorkflowError::BadInput(m.to_string()),
        ChartError::Invalid(m) => WorkflowError::BadInput(m),
    })?;
    let boundary = claim.cells.iter().filter(|c| c.unstable.is_none()).count();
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
/// `k` or `boundary`.
pub fn chart_csv(claim: &ChartClaim) -> String {
    let mut s = format!(
        "{x}_lo,{x}_hi,{y}_lo,{y}_hi,unstable\n",
        x = claim.x.name,
        y = claim.y.name
    );
    for c in &claim.cells {
        let k = c
            .unstable
            .map_or_else(|| "boundary".to_string(), |k| k.to_string());
        s.push_str(&format!(
            "{},{},{},{},{k}\n",
            c.x[0], c.x[1], c.y[0], c.y[1]
        ));
    }
    s
}
