//! The summary fields against the claims: every critical point and degree entry must be the
//! entry of a claim of the certificate, every completeness bound at most the proven cover, and
//! the stability fields those of the stability claim.

use hopfcert_certificate::critical::StabilityClaim;
use hopfcert_certificate::parse_dec_point;
use hopfcert_certificate::summary::{CriticalPointEntry, DegreeEntry, Summary};
use hopfcert_certificate::Claim;

use crate::critical::completeness_of;
use crate::Context;

/// Checks that the summary says what the claims prove; one message per disagreement.
pub fn check_summary(ctx: &Context) -> Vec<String> {
    let s = &ctx.cert.summary;
    let mut errs = Vec::new();
    let comps = check_points(ctx, s.critical_points(), &mut errs);
    check_completeness(ctx, s, &comps, &mut errs);
    if let Some(st) = s.spectrum().and_then(|x| x.stability.as_ref()) {
        if st.certified {
            match stability_claim(ctx) {
                None => errs.push("certified stability without a stability claim".into()),
                Some(claim) => {
                    if st.stable_for_alpha_below != claim.alpha_hat {
                        errs.push("stable_for_alpha_below differs from the stability claim".into());
                    }
                    if st.first_component != claim.first_component {
                        errs.push("first_component differs from the stability claim".into());
                    }
                }
            }
        }
    }
    if let Some(list) = s.degree() {
        check_degrees(ctx, list, &mut errs);
    }
    if let Some(sp) = s.spectrum() {
        check_windows(ctx, sp, &mut errs);
    }
    errs
}

/// `critical_alphas` and `windows` are the windows claim's own lists.
fn check_windows(
    ctx: &Context,
    s: &hopfcert_certificate::summary::SpectrumSummary,
    errs: &mut Vec<String>,
) {
    if s.critical_alphas.is_none() && s.windows.is_none() {
        return;
    }
    let claim = ctx.cert.claims.iter().find_map(|c| match c {
        Claim::Windows(w) => Some(w),
        _ => None,
    });
    let Some(w) = claim else {
        errs.push("critical_alphas/windows without a windows claim".into());
        return;
    };
    if s.critical_alphas.as_ref() != Some(&w.critical_alphas) {
        errs.push("critical_alphas differs from the windows claim".into());
    }
    if s.windows.as_ref() != Some(&w.windows) {
        errs.push("windows differs from the windows claim".into());
    }
    let verdicts = ctx.cert.claims.iter().find_map(|c| match c {
        Claim::Verdicts(v) => Some(&v.orbit_types),
        _ => None,
    });
    if s.orbit_types.as_ref() != verdicts {
        errs.push("orbit_types differs from the verdicts claim".into());
    }
}

/// Each `critical_points` entry against its claim; returns the components named, in order.
fn check_points(
    ctx: &Context,
    list: Option<&Vec<CriticalPointEntry>>,
    errs: &mut Vec<String>,
) -> Vec<String> {
    let mut comps: Vec<String> = Vec::new();
    for (i, e) in list.into_iter().flatten().enumerate() {
        let (comp, n) = (&e.component, e.n);
        let claim = ctx.cert.claims.iter().find_map(|c| match c {
            Claim::CriticalPoint(p) if p.component == *comp && p.n == n => Some(p),
            _ => None,
        });
        match claim {
            None => errs.push(format!(
                "critical_points[{i}] ({comp} n={n}) has no critical-point claim"
            )),
            Some(c) if CriticalPointEntry::of(c) != *e => errs.push(format!(
                "critical_points[{i}] ({comp} n={n}) differs from its claim"
            )),
            Some(_) => {}
        }
        if !comps.contains(comp) {
            comps.push(comp.clone());
        }
    }
    comps
}

fn stability_claim<'a>(ctx: &'a Context) -> Option<&'a StabilityClaim> {
    ctx.cert.claims.iter().find_map(|c| match c {
        Claim::Stability(p) => Some(p),
        _ => None,
    })
}

/// `b` is at most the proven cover bound of `comp`.
fn le_cover(ctx: &Context, b: &str, comp: &str) -> Result<(), String> {
    let bq = parse_dec_point(b)?;
    let c = completeness_of(ctx, comp)
        .ok_or_else(|| format!("complete_up_to_beta: no completeness claim for {comp}"))?;
    if bq > parse_dec_point(&c.beta_max)? {
        return Err(format!(
            "complete_up_to_beta {b} exceeds the proven cover of {comp} ({})",
            c.beta_max
        ));
    }
    Ok(())
}

/// `complete_up_to_beta` (for every listed component) and the per-component bounds.
fn check_completeness(ctx: &Context, s: &Summary, comps: &[String], errs: &mut Vec<String>) {
    let (up_to, by) = s.completeness();
    if let Some(b) = up_to {
        errs.extend(comps.iter().filter_map(|c| le_cover(ctx, b, c).err()));
        if comps.is_empty() {
            errs.push("complete_up_to_beta without critical_points".into());
        }
    }
    for (comp, b) in by.into_iter().flatten() {
        if let Err(e) = le_cover(ctx, b, comp) {
            errs.push(e);
        }
    }
}

/// The `degree` list: each entry is the entry of a degree claim (same component and n), and
/// `first_hopf` holds exactly for the stability claim's first Hopf point.
fn check_degrees(ctx: &Context, list: &[DegreeEntry], errs: &mut Vec<String>) {
    for (i, e) in list.iter().enumerate() {
        let (comp, n, hopf) = (&e.component, e.n, e.first_hopf);
        let is_first = ctx.cert.claims.iter().any(|x| {
            matches!(x, Claim::Stability(s) if s.first_component == *comp && s.first_n == Some(n))
        });
        if hopf != is_first {
            errs.push(format!(
                "degree[{i}] ({comp} n={n}): first_hopf = {hopf} disagrees with the stability claim"
            ));
        }
        let claim = ctx.cert.claims.iter().find_map(|x| match x {
            Claim::Degree(d) if d.component == *comp && d.n == n => Some(d),
            _ => None,
        });
        match claim {
            None => errs.push(format!("degree[{i}] ({comp} n={n}) has no degree claim")),
            Some(d) if DegreeEntry::of(d, hopf) != *e => {
                errs.push(format!("degree[{i}] ({comp} n={n}) differs from its claim"))
            }
            Some(_) => {}
        }
    }
}
