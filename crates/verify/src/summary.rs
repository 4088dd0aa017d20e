//! The summary fields against the claims: every critical point and degree entry must be the
//! entry of a claim of the certificate, every completeness bound at most the proven cover, and
//! the stability fields those of the stability claim.

use hopfcert_certificate::parse_dec_point;
use hopfcert_certificate::roots::{RectRecord, RootCountClaim};
use hopfcert_certificate::summary::{
    CriticalPointEntry, DegreeEntry, RootCountSummary, StabilitySummary, Summary,
};

use crate::critical::completeness_of;
use crate::Context;

/// Checks that the summary says what the claims prove; one message per disagreement.
pub fn check_summary(ctx: &Context) -> Vec<String> {
    let s = &ctx.cert.summary;
    let mut errs = Vec::new();
    let comps = check_points(ctx, s.critical_points(), &mut errs);
    check_completeness(ctx, s, &comps, &mut errs);
    if let Some(st) = s.spectrum().and_then(|x| x.stability.as_ref()) {
        check_stability(ctx, st, &mut errs);
    }
    if let Summary::RootCount(r) = s {
        check_root_count(ctx, r, &mut errs);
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
    let Some(w) = ctx.index.windows() else {
        errs.push("critical_alphas/windows without a windows claim".into());
        return;
    };
    if s.critical_alphas.as_ref() != Some(&w.critical_alphas) {
        errs.push("critical_alphas differs from the windows claim".into());
    }
    if s.windows.as_ref() != Some(&w.windows) {
        errs.push("windows differs from the windows claim".into());
    }
    let verdicts = ctx.index.verdicts().map(|v| &v.orbit_types);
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
        match ctx.index.point(comp, n) {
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

/// The stability fields are the stability claim's: α̂, the first component and point, the
/// kind of loss, whether α = 0 is included (no `base_alpha`); `certified` is true (a
/// not-certified result has the not-certified shape).
fn check_stability(ctx: &Context, st: &StabilitySummary, errs: &mut Vec<String>) {
    if !st.certified {
        errs.push("certified: false in a spectral summary (use the not-certified shape)".into());
        return;
    }
    let Some(claim) = ctx.index.stability() else {
        errs.push("certified stability without a stability claim".into());
        return;
    };
    let fields = [
        (
            "stable_for_alpha_below",
            st.stable_for_alpha_below == claim.alpha_hat,
        ),
        (
            "first_component",
            st.first_component == claim.first_component,
        ),
        ("first_n", st.first_n == claim.first_n),
        ("loss", st.loss == claim.loss),
        (
            "alpha_zero_included",
            st.alpha_zero_included == claim.base_alpha.is_none(),
        ),
    ];
    for (name, _) in fields.iter().filter(|(_, same)| !same) {
        errs.push(format!("{name} differs from the stability claim"));
    }
}

/// The root-count summary is the entry of the certificate's root-count claim of its component:
/// the same α (an exact point), rectangle, count and number of contour pieces.
fn check_root_count(ctx: &Context, s: &RootCountSummary, errs: &mut Vec<String>) {
    if !s.certified {
        errs.push("certified: false in a root-count summary with a count".into());
    }
    let rect = |r: &RectRecord| {
        [
            r.re_min.clone(),
            r.re_max.clone(),
            r.im_min.clone(),
            r.im_max.clone(),
        ]
    };
    // the stored pieces (the upper half only, with conjugate symmetry)
    let pieces =
        |r: &RootCountClaim| -> usize { r.edges.iter().map(|e| e.labels.chars().count()).sum() };
    let found = ctx.index.root_counts(&s.component).iter().any(|r| {
        r.alpha[0] == s.alpha
            && r.alpha[1] == s.alpha
            && rect(&r.rect) == s.rect
            && r.count == s.count
            && pieces(r) == s.pieces
    });
    if !found {
        errs.push(format!(
            "the root-count summary ({} at α = {}: {} roots, {} pieces) is no root-count claim's",
            s.component, s.alpha, s.count, s.pieces
        ));
    }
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
        let is_first = ctx
            .index
            .stability()
            .is_some_and(|s| s.first_component == *comp && s.first_n == Some(n));
        if hopf != is_first {
            errs.push(format!(
                "degree[{i}] ({comp} n={n}): first_hopf = {hopf} disagrees with the stability claim"
            ));
        }
        match ctx.index.degree(comp, n) {
            None => errs.push(format!("degree[{i}] ({comp} n={n}) has no degree claim")),
            Some(d) if DegreeEntry::of(d, hopf) != *e => {
                errs.push(format!("degree[{i}] ({comp} n={n}) differs from its claim"))
            }
            Some(_) => {}
        }
    }
}
