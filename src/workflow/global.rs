//! `certify global`: the global picture over α — every critical α of every component up to
//! `alpha_max` ordered by α, and the certified unstable root count on every window between them
//! (see [`crate::spectrum::windows`]).

use rug::Rational;

use crate::certificate::global::VerdictsClaim;
use crate::certificate::{Certificate, Claim};
use crate::model::{exact_string, Model};
use crate::spectrum::report::{certify_component, Options};
use crate::spectrum::windows::{certify_windows, Windows, WindowsError};
use crate::spectrum::Range;
use crate::workflow::at_point::degree_at_point;
use crate::workflow::certify::add_run;
use crate::workflow::WorkflowError;

/// How many critical points (by β) of each component the default `alpha_max` passes.
pub const DEFAULT_POINTS: usize = 4;

/// Options of `certify global`.
#[derive(Clone, Debug, Default)]
pub struct GlobalOptions {
    /// The α range's upper end; `None`: past the first [`DEFAULT_POINTS`] critical points of
    /// every component (see [`default_alpha_max`]).
    pub alpha_max: Option<Rational>,
}

/// What `certify global` proved, with its certificate.
pub struct GlobalOutcome {
    pub alpha_max: Rational,
    pub result: Result<Windows, WindowsError>,
    /// The verdicts per orbit type (network models with certified windows), or why not.
    pub verdicts: Option<Result<VerdictsClaim, String>>,
    /// The oscillation pattern in words of each orbit type, from the classifications at the
    /// points (for the text; not a claim).
    pub patterns: Vec<(String, String)>,
    pub certificate: Certificate,
}

impl GlobalOutcome {
    /// `true` iff the windows (and, for a network model, the verdicts) were certified.
    pub fn certified(&self) -> bool {
        self.result.is_ok() && !matches!(self.verdicts, Some(Err(_)))
    }
}

/// The degree claim at every Hopf point of the windows (added to `cert`), then the verdicts
/// per orbit type over them (ω_G and the fixed-point-reduced invariant).
fn verdicts(
    model: &Model,
    w: &Windows,
    cert: &mut Certificate,
    patterns: &mut Vec<(String, String)>,
) -> Result<VerdictsClaim, String> {
    use crate::certificate::global::derive_verdicts;
    let sys = crate::workflow::classify::symmetric_system(model).map_err(|e| e.to_string())?;
    let mut claims = Vec::new();
    for c in &w.claim.critical_alphas {
        let Some(n) = c.n else { continue };
        let point = w
            .runs
            .iter()
            .filter(|r| r.component == c.component)
            .flat_map(|r| r.points.iter())
            .find(|p| p.n == n)
            .ok_or(format!("{} n={n}: no critical point", c.component))?;
        let d = degree_at_point(model, &sys, point, &w.runs, 1)
            .map_err(|e| format!("{} n={n}: {e}", c.component))?;
        for o in &d.classification.orbit_types {
            if let Some(p) = &o.pattern {
                if !patterns.iter().any(|(k, _)| *k == o.name) {
                    patterns.push((o.name.clone(), p.text.clone()));
                }
            }
        }
        claims.push(d.claim);
    }
    let degree = |comp: &str, n: usize| claims.iter().find(|d| d.component == comp && d.n == n);
    let mut orbit_types = derive_verdicts(&w.claim.critical_alphas, degree, false)?;
    orbit_types.extend(derive_verdicts(&w.claim.critical_alphas, degree, true)?);
    cert.claims.extend(claims.into_iter().map(Claim::Degree));
    Ok(VerdictsClaim {
        alpha_max: w.claim.alpha_max.clone(),
        orbit_types,
    })
}

/// 1.25 × the largest α among the first [`DEFAULT_POINTS`] critical points (by β) of every
/// component, rounded up to two significant digits (a search choice, not a claim).
pub fn default_alpha_max(model: &Model) -> Result<Rational, WorkflowError> {
    let opts = Options {
        digits: None,
        crossing: false,
    };
    let mut top = 0f64;
    for comp in &model.components {
        let run = certify_component(model, comp, Range::Count(DEFAULT_POINTS), &opts)
            .map_err(|e| WorkflowError::NotCertified(format!("component {}: {e}", comp.name)))?;
        for p in &run.points {
            let hi: f64 = p.alpha[1].parse().unwrap_or(0.0);
            top = top.max(hi);
        }
    }
    if top <= 0.0 {
        return Err(WorkflowError::NotCertified(
            "no critical point found to choose a default --alpha-max; give one".into(),
        ));
    }
    let x = 1.25 * top;
    let scale = 10f64.powf(x.log10().floor() - 1.0);
    let r = (x / scale).ceil() * scale;
    let s = format!("{r:.12}");
    crate::model::number::parse_exact(s.trim_end_matches('0').trim_end_matches('.'))
        .map_err(|e| WorkflowError::NotCertified(format!("default --alpha-max: {e}")))
}

/// Certifies the stability windows of `model` up to `opts.alpha_max` and writes the
/// certificate: the critical sets, the anchor and check counts, the windows claim, and the
/// summary's `critical_alphas` and `windows` (contract §4). A failure is `result = Err`, with a
/// not-certified certificate.
pub fn certify_global(model: &Model, opts: &GlobalOptions) -> Result<GlobalOutcome, WorkflowError> {
    let alpha_max = match &opts.alpha_max {
        Some(a) => a.clone(),
        None => default_alpha_max(model)?,
    };
    let mut certificate = Certificate::new(model);
    let mut verdicts_out = None;
    let mut patterns = Vec::new();
    let result = certify_windows(model, &alpha_max);
    match &result {
        Ok(w) => {
            for run in &w.runs {
                add_run(&mut certificate, run);
            }
            for r in &w.root_claims {
                certificate.claims.push(Claim::RootCount(r.clone()));
            }
            certificate.claims.push(Claim::Windows(w.claim.clone()));
            if model.network.is_some() {
                let v = verdicts(model, w, &mut certificate, &mut patterns);
                if let Ok(v) = &v {
                    certificate.claims.push(Claim::Verdicts(v.clone()));
                }
                verdicts_out = Some(v);
            }
            if let Some(s) = certificate.summary.spectrum_mut() {
                s.critical_alphas = Some(w.claim.critical_alphas.clone());
                s.windows = Some(w.claim.windows.clone());
                s.orbit_types = verdicts_out
                    .as_ref()
                    .and_then(|v| v.as_ref().ok())
                    .map(|v| v.orbit_types.clone());
            }
        }
        Err(WindowsError::BadRequest(m)) => return Err(WorkflowError::BadInput(m.clone())),
        Err(e) => {
            certificate.summary = crate::certificate::Summary::NotCertified(
                crate::certificate::summary::NotCertifiedSummary {
                    certified: false,
                    reason: format!("windows up to α = {}: {e}", exact_string(&alpha_max)),
                    critical_points: None,
                    complete_up_to_beta: None,
                    complete_up_to_beta_by_component: None,
                    degree: None,
                },
            );
        }
    }
    Ok(GlobalOutcome {
        alpha_max,
        result,
        verdicts: verdicts_out,
        patterns,
        certificate,
    })
}
