//! The certificate's claims indexed once by their keys, so every cross-reference between claims
//! (a cover's critical points, a stability claim's counts, a degree claim's point) is one lookup:
//! verification cost is linear in the number of claims, not quadratic.
//!
//! A key may be held by one claim only: a second critical point (component, n), a second cover,
//! degree claim, tail of a component or a second stability, windows or verdicts claim would let
//! a lookup pick either, so [`Index::build`] reports it as an error of the document.

use std::collections::HashMap;

use hopfcert_certificate::critical::{CompletenessClaim, CriticalPointClaim, StabilityClaim};
use hopfcert_certificate::degree::DegreeClaim;
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_certificate::tail::TailClaim;
use hopfcert_certificate::Claim;

/// Every claim of a certificate by its key (the first claim of a key; duplicates are errors).
#[derive(Default)]
pub struct Index<'a> {
    points: HashMap<(&'a str, usize), &'a CriticalPointClaim>,
    covers: HashMap<&'a str, &'a CompletenessClaim>,
    degrees: HashMap<(&'a str, usize), &'a DegreeClaim>,
    tails: HashMap<&'a str, &'a TailClaim>,
    roots: HashMap<&'a str, Vec<&'a RootCountClaim>>,
    stability: Option<&'a StabilityClaim>,
    /// Number of claims.
    pub len: usize,
}

/// Inserts `v` under `k`; the message for a second claim of the same key.
fn once<K: std::hash::Hash + Eq, V>(
    map: &mut HashMap<K, V>,
    k: K,
    v: V,
    what: impl FnOnce() -> String,
) -> Option<String> {
    if map.contains_key(&k) {
        return Some(what());
    }
    map.insert(k, v);
    None
}

impl<'a> Index<'a> {
    /// Indexes `claims` in one pass; the second and later claims of a key are reported (one
    /// message each, naming the claim's position) and left out of the index.
    pub fn build(claims: &'a [Claim]) -> (Index<'a>, Vec<String>) {
        let mut ix = Index {
            len: claims.len(),
            ..Index::default()
        };
        let mut errs = Vec::new();
        let (mut windows, mut verdicts, mut chart) = (false, false, false);
        for (i, c) in claims.iter().enumerate() {
            let dup = |what: String| format!("claims[{i}]: a second {what} claim");
            let e = match c {
                Claim::CriticalPoint(p) => once(&mut ix.points, (&p.component, p.n), p, || {
                    dup(format!("critical_point {} n={}", p.component, p.n))
                }),
                Claim::CriticalSetComplete(p) => once(&mut ix.covers, &p.component, p, || {
                    dup(format!("critical_set_complete {}", p.component))
                }),
                Claim::Degree(d) => once(&mut ix.degrees, (&d.component, d.n), d, || {
                    dup(format!("degree {} n={}", d.component, d.n))
                }),
                Claim::Tail(t) => once(&mut ix.tails, &t.component, t, || {
                    dup(format!("tail {}", t.component))
                }),
                Claim::RootCount(r) => {
                    ix.roots.entry(&r.component).or_default().push(r);
                    None
                }
                Claim::Stability(s) if ix.stability.is_none() => {
                    ix.stability = Some(s);
                    None
                }
                Claim::Stability(_) => Some(dup("stability".into())),
                Claim::Windows(_) => {
                    std::mem::replace(&mut windows, true).then(|| dup("windows".into()))
                }
                Claim::Verdicts(_) => {
                    std::mem::replace(&mut verdicts, true).then(|| dup("verdicts".into()))
                }
                Claim::Chart(_) => std::mem::replace(&mut chart, true).then(|| dup("chart".into())),
            };
            errs.extend(e);
        }
        (ix, errs)
    }

    /// The critical-point claim (`comp`, `n`).
    pub fn point(&self, comp: &str, n: usize) -> Option<&'a CriticalPointClaim> {
        self.points.get(&(comp, n)).copied()
    }
    /// The completeness claim of `comp`.
    pub fn cover(&self, comp: &str) -> Option<&'a CompletenessClaim> {
        self.covers.get(comp).copied()
    }
    /// The degree claim (`comp`, `n`).
    pub fn degree(&self, comp: &str, n: usize) -> Option<&'a DegreeClaim> {
        self.degrees.get(&(comp, n)).copied()
    }
    /// The tail claim of `comp`.
    pub fn tail(&self, comp: &str) -> Option<&'a TailClaim> {
        self.tails.get(comp).copied()
    }
    /// The root-count claims of `comp`, in certificate order.
    pub fn root_counts(&self, comp: &str) -> &[&'a RootCountClaim] {
        self.roots.get(comp).map(Vec::as_slice).unwrap_or(&[])
    }
    /// The stability claim.
    pub fn stability(&self) -> Option<&'a StabilityClaim> {
        self.stability
    }
}
