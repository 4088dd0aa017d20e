//! The certificate's claims indexed once by their keys, so every cross-reference between claims
//! (a cover's critical points, a stability claim's counts, a degree claim's point) is one lookup:
//! verification cost is linear in the number of claims, not quadratic.
//!
//! A key may be held by one claim only: a second critical point (component, n), a second cover,
//! degree claim, tail of a component or a second stability, windows or verdicts claim would let
//! a lookup pick either, so [`Index::build`] reports it as an error of the document.
//!
//! Every cross-reference goes through an accessor here (no checker reads `cert.claims`
//! itself), so an index built with [`Index::build_logged`] records the [`Key`]s a check read:
//! what [`crate::incremental`] needs to know which checks a changed claim can affect.

use std::cell::RefCell;
use std::collections::HashMap;

use hopfcert_certificate::critical::{CompletenessClaim, CriticalPointClaim, StabilityClaim};
use hopfcert_certificate::degree::DegreeClaim;
use hopfcert_certificate::global::{VerdictsClaim, WindowsClaim};
use hopfcert_certificate::roots::RootCountClaim;
use hopfcert_certificate::tail::TailClaim;
use hopfcert_certificate::Claim;

/// What a lookup of the index reads: the claims of one key (in certificate order), or the
/// number of claims. Every claim has exactly one key ([`Key::of`]); a lookup of key `k` returns
/// a value determined by the ordered list of the claims whose key is `k` ([`Key::Len`]: by the
/// number of claims).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Key {
    Point(String, usize),
    Cover(String),
    Degree(String, usize),
    Tail(String),
    RootCounts(String),
    Stability,
    Windows,
    Verdicts,
    Chart,
    Len,
}

impl Key {
    /// The key of a claim: the one under which the index files it.
    pub fn of(c: &Claim) -> Key {
        match c {
            Claim::CriticalPoint(p) => Key::Point(p.component.clone(), p.n),
            Claim::CriticalSetComplete(p) => Key::Cover(p.component.clone()),
            Claim::Degree(d) => Key::Degree(d.component.clone(), d.n),
            Claim::Tail(t) => Key::Tail(t.component.clone()),
            Claim::RootCount(r) => Key::RootCounts(r.component.clone()),
            Claim::Stability(_) => Key::Stability,
            Claim::Windows(_) => Key::Windows,
            Claim::Verdicts(_) => Key::Verdicts,
            Claim::Chart(_) => Key::Chart,
        }
    }
}

/// Every claim of a certificate by its key (the first claim of a key; duplicates are errors).
#[derive(Default)]
pub struct Index<'a> {
    points: HashMap<(&'a str, usize), &'a CriticalPointClaim>,
    covers: HashMap<&'a str, &'a CompletenessClaim>,
    degrees: HashMap<(&'a str, usize), &'a DegreeClaim>,
    tails: HashMap<&'a str, &'a TailClaim>,
    roots: HashMap<&'a str, Vec<&'a RootCountClaim>>,
    stability: Option<&'a StabilityClaim>,
    windows: Option<&'a WindowsClaim>,
    verdicts: Option<&'a VerdictsClaim>,
    len: usize,
    /// The keys read since the last [`Index::take_reads`], when built logged.
    log: Option<RefCell<Vec<Key>>>,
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
        let mut chart = false;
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
                Claim::Windows(w) if ix.windows.is_none() => {
                    ix.windows = Some(w);
                    None
                }
                Claim::Windows(_) => Some(dup("windows".into())),
                Claim::Verdicts(v) if ix.verdicts.is_none() => {
                    ix.verdicts = Some(v);
                    None
                }
                Claim::Verdicts(_) => Some(dup("verdicts".into())),
                Claim::Chart(_) => std::mem::replace(&mut chart, true).then(|| dup("chart".into())),
            };
            errs.extend(e);
        }
        (ix, errs)
    }

    /// [`Index::build`], recording from now on every key a lookup reads.
    pub fn build_logged(claims: &'a [Claim]) -> (Index<'a>, Vec<String>) {
        let (mut ix, errs) = Index::build(claims);
        ix.log = Some(RefCell::new(Vec::new()));
        (ix, errs)
    }

    /// The keys read since the last call (empty when not built logged).
    pub fn take_reads(&self) -> Vec<Key> {
        self.log.as_ref().map(|l| l.take()).unwrap_or_default()
    }

    fn read(&self, k: impl FnOnce() -> Key) {
        if let Some(l) = &self.log {
            l.borrow_mut().push(k());
        }
    }

    /// The number of claims.
    pub fn len(&self) -> usize {
        self.read(|| Key::Len);
        self.len
    }
    /// `true` iff the certificate has no claim.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The critical-point claim (`comp`, `n`).
    pub fn point(&self, comp: &str, n: usize) -> Option<&'a CriticalPointClaim> {
        self.read(|| Key::Point(comp.to_string(), n));
        self.points.get(&(comp, n)).copied()
    }
    /// The completeness claim of `comp`.
    pub fn cover(&self, comp: &str) -> Option<&'a CompletenessClaim> {
        self.read(|| Key::Cover(comp.to_string()));
        self.covers.get(comp).copied()
    }
    /// The degree claim (`comp`, `n`).
    pub fn degree(&self, comp: &str, n: usize) -> Option<&'a DegreeClaim> {
        self.read(|| Key::Degree(comp.to_string(), n));
        self.degrees.get(&(comp, n)).copied()
    }
    /// The tail claim of `comp`.
    pub fn tail(&self, comp: &str) -> Option<&'a TailClaim> {
        self.read(|| Key::Tail(comp.to_string()));
        self.tails.get(comp).copied()
    }
    /// The root-count claims of `comp`, in certificate order.
    pub fn root_counts(&self, comp: &str) -> &[&'a RootCountClaim] {
        self.read(|| Key::RootCounts(comp.to_string()));
        self.roots.get(comp).map(Vec::as_slice).unwrap_or(&[])
    }
    /// The stability claim.
    pub fn stability(&self) -> Option<&'a StabilityClaim> {
        self.read(|| Key::Stability);
        self.stability
    }
    /// The (first) windows claim.
    pub fn windows(&self) -> Option<&'a WindowsClaim> {
        self.read(|| Key::Windows);
        self.windows
    }
    /// The (first) verdicts claim.
    pub fn verdicts(&self) -> Option<&'a VerdictsClaim> {
        self.read(|| Key::Verdicts);
        self.verdicts
    }
}
