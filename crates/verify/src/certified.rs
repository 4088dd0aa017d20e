//! No vacuous pass through a summary flag: a summary field that marks a result "not certified"
//! fails the certificate, and a root-count summary must be the entry of its `root_count` claim.
//! (A certificate without claims, or with the not-certified summary shape, is rejected in
//! `lib.rs`.)

use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_certificate::summary::{RootCountSummary, Summary};
use hopfcert_certificate::Claim;

use crate::Context;

/// One message per summary flag that says "not certified" (stability, root count, tail), and
/// per field of a root-count summary that is not its claim's. Empty when the summary claims
/// everything it lists as certified and the root count is the claim's.
pub fn check_certified_flags(ctx: &Context) -> Vec<String> {
    let mut errs = Vec::new();
    match &ctx.cert.summary {
        Summary::Spectrum(s) => {
            if s.stability.as_ref().is_some_and(|st| !st.certified) {
                errs.push("the summary says stability is not certified (certified: false)".into());
            }
            if let Some(t) = s.tail.as_ref().filter(|t| !t.certified) {
                errs.push(format!(
                    "the summary says the tail of {} is not certified{}",
                    t.component,
                    t.reason
                        .as_ref()
                        .map(|r| format!(": {r}"))
                        .unwrap_or_default()
                ));
            }
        }
        Summary::RootCount(r) => errs.extend(check_root_count_summary(ctx, r)),
        Summary::NotCertified(_) => {}
    }
    errs
}

/// The root-count summary is the entry of exactly one `root_count` claim of the certificate:
/// the same component, point α, rectangle, count, and the number of contour pieces it stores.
fn check_root_count_summary(ctx: &Context, s: &RootCountSummary) -> Vec<String> {
    if !s.certified {
        return vec!["the summary says the root count is not certified (certified: false)".into()];
    }
    let claims: Vec<&RootCountClaim> = ctx
        .cert
        .claims
        .iter()
        .filter_map(|c| match c {
            Claim::RootCount(r) => Some(r),
            _ => None,
        })
        .collect();
    let [claim] = claims.as_slice() else {
        return vec![format!(
            "a root-count summary needs exactly one root_count claim, the certificate has {}",
            claims.len()
        )];
    };
    let rect = &claim.rect;
    let claim_rect = [&rect.re_min, &rect.re_max, &rect.im_min, &rect.im_max];
    let pieces: usize = claim.edges.iter().map(|e| e.labels.chars().count()).sum();
    let fields = [
        ("component", s.component == claim.component),
        ("alpha", claim.alpha.iter().all(|a| *a == s.alpha)),
        ("rect", s.rect.iter().eq(claim_rect)),
        ("count", s.count == claim.count),
        ("pieces", s.pieces == pieces),
    ];
    fields
        .iter()
        .filter(|(_, same)| !same)
        .map(|(f, _)| format!("the root-count summary's {f} differs from its root_count claim"))
        .collect()
}
