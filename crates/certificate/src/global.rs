//! Claim types of the global layer: stability windows over α.
//!
//! A windows claim orders every critical α of every component up to `alpha_max` (Hopf points and
//! steady states) and states, on every open α-interval between consecutive critical values, the
//! number of characteristic roots with `Re λ > 0`, counted with multiplicity over the whole
//! system (a root of component j counts `weight = dim_j · m_j` times).

use serde::{Deserialize, Serialize};

use crate::critical::DecInterval;

/// Claim: for every α in `(0, alpha_max]` that is not one of `critical_alphas`, the system has
/// exactly the stated number of roots with `Re λ > 0`, piecewise constant on the `windows`.
///
/// Composition (each part re-checked by `verify`): per component, a frequency bound valid for
/// α ∈ [0, alpha_max] (no root with `Re λ ≥ 0` has `|λ| ≥ frequency_bound`) and the critical set
/// complete up to it, so every imaginary-axis root for α ≤ alpha_max is a listed critical point
/// (or λ = 0 at the steady state); the listed α-enclosures are pairwise disjoint and ordered; at
/// `base_alpha`, a right-half-plane root count per component anchors the count; across each
/// critical α the count changes by `2 · weight · sign` (a Hopf pair, `sign` of Re dλ/dα) or
/// `weight · sign` (a real root through 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowsClaim {
    /// The α range's upper end (exact decimal), not inside any critical α enclosure.
    pub alpha_max: String,
    /// Where the anchor counts are taken (exact decimal in `[0, first critical α)`).
    pub base_alpha: String,
    pub components: Vec<WindowComponent>,
    /// Every critical α ≤ alpha_max, by increasing α.
    pub critical_alphas: Vec<CriticalAlpha>,
    /// The windows between consecutive critical α (one more than `critical_alphas`).
    pub windows: Vec<Window>,
    /// Direct right-half-plane counts inside some windows (cross-checks of the propagation).
    pub checks: Vec<WindowCheck>,
}

/// One component's part of a windows claim.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowComponent {
    pub component: String,
    /// `dim · multiplicity`: how often each root of this component's P_j is a root of the system.
    pub weight: u64,
    /// Exact decimal: every root with `Re λ ≥ 0`, for any α ∈ [0, alpha_max], has `|λ|` below it.
    pub frequency_bound: String,
    /// The right-half-plane root count of P_j at `base_alpha` (a `root_count` claim).
    pub base_count: u64,
}

/// One critical α: a Hopf point (`n` = its index in the component's critical set) or a
/// steady state (`n` absent: a real root through λ = 0).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CriticalAlpha {
    pub component: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n: Option<usize>,
    pub alpha: DecInterval,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<DecInterval>,
    /// The sign of dλ/dα at the crossing root (Re dλ/dα for a Hopf pair).
    pub sign: i8,
    /// For a Hopf point: the critical point's crossing number t = −sign · m_j.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossing_number: Option<i64>,
    /// The change of the system's unstable count across this α.
    pub change: i64,
}

/// An α-window: the count holds on the open interval between the two critical values around
/// it; `alpha` = [FROM, TO] are inner bounds (the upper end of the critical α enclosure before,
/// the lower end of the one after; 0 and alpha_max at the ends).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Window {
    pub alpha: DecInterval,
    pub unstable_roots: u64,
}

/// A direct count at `alpha` inside window `window`: Σ weight · (root count of each component).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowCheck {
    pub window: usize,
    pub alpha: String,
    pub unstable_roots: u64,
}

/// Claim: the global statements the degree gives per twisted orbit type (H) of fold 1, over
/// every critical point with α ≤ `alpha_max` (the windows claim's `critical_alphas`), from the
/// certificate's degree claims at those points (erratum 13: only what the Rabinowitz
/// alternative gives, summed across components).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct VerdictsClaim {
    pub alpha_max: String,
    pub orbit_types: Vec<OrbitTypeVerdict>,
    /// Present when every component has a proven tail (a `tail` claim in the certificate): the
    /// degree along each tail, on which the verdicts over *all* critical points rest (each
    /// orbit type's `global`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tails: Option<Vec<TailDegrees>>,
}

/// The degree at the tail points of one component (every critical point with β above its tail
/// claim's `from_beta`).
///
/// Proof (each part re-checked by `verify`): on every root box of the tail claim, uniformly in
/// ε ∈ [0, eps_max], `α = s(θ, ε)·β^k` with `s` enclosed, so every tail point has α in
/// [`alpha_floor`, `alpha_ceiling`]; every component's zero-mode sign P_i(α, 0) is constant
/// there; no other component has a root at iβ at the same α (`Q_i R_j − Q_j R_i ≠ 0` on the
/// root boxes); so the degree at a tail point with crossing sign s is the recorded one for s.
///
/// [`alpha_floor`]: TailDegrees::alpha_floor
/// [`alpha_ceiling`]: TailDegrees::alpha_ceiling
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TailDegrees {
    pub component: String,
    /// Exact decimal: every tail point has α ≥ it.
    pub alpha_floor: String,
    /// Exact decimal: every tail point has α ≤ it; absent when α is unbounded along the tail.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_ceiling: Option<String>,
    /// One degree claim per crossing sign s that occurs in the tail: `n = 0`, `alpha` =
    /// [floor, ceiling] (or [floor, floor] when unbounded), mode-1 crossing −s·m on this
    /// component and no other crossing, no resonance record.
    pub degrees: Vec<crate::degree::DegreeClaim>,
}

/// What the degree says about branches of orbit type ≥ (H).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OrbitTypeVerdict {
    /// The orbit type's canonical name (as in the degree claims' terms).
    pub name: String,
    /// `true`: the terms of the fixed-point-reduced invariant; `false`: those of ω_G.
    pub reduced: bool,
    /// The components at whose critical points (H) has a non-zero coefficient.
    pub components: Vec<String>,
    /// c_n = coeff^H at every Hopf point with α ≤ alpha_max, in increasing α.
    pub head: Vec<PointCoefficient>,
    /// `global.verdict` when that is `"every-branch-unbounded"` or
    /// `"all-but-finitely-many-unbounded"`; otherwise `"windows-only"` (only the window
    /// statements below hold) or `"none"` (no window sum is non-zero).
    pub verdict: String,
    /// The windows (0, x), x in window `window` of the windows claim, over which Σ c_n ≠ 0:
    /// some branch of type ≥ (H) from a point in (0, x) reaches x or is unbounded (in amplitude
    /// or period).
    pub windows: Vec<WindowSum>,
    /// The verdict over every critical point of every component (head and tail), when the
    /// claim has `tails`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub global: Option<GlobalVerdict>,
}

/// What the Rabinowitz alternative gives over all critical points (erratum 13: no more).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct GlobalVerdict {
    /// Σ c_n over the head points (β ≤ their tail's `from_beta`, every component) with c_n > 0.
    pub head_positive: i64,
    /// Σ |c_n| over the head points with c_n < 0.
    pub head_negative: i64,
    /// The coefficient at every tail point of root `l` of `component` (in every period).
    pub tail: Vec<TailCoefficient>,
    /// `"every-branch-unbounded"`: every non-zero c_n has one sign, so every branch of type
    /// ≥ (H) from a point with c_n ≠ 0 is unbounded; `"all-but-finitely-many-unbounded"`: the
    /// tail has one sign and the head's opposite-sign weight is `weight` = W, so at most W of
    /// the same-sign points lie on bounded branches and infinitely many branches are unbounded;
    /// `"no-global-claim"`: the tail has both signs (or only finitely many non-zero c_n of both
    /// signs) — nothing over all α follows from the degree alone; see the window statements.
    pub verdict: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<i64>,
}

/// The coefficient of an orbit type at the tail points of one limit root.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TailCoefficient {
    pub component: String,
    pub l: usize,
    pub coeff: i64,
}

/// The tail facts [`derive_verdicts`] needs for verdicts over all critical points: per
/// component, its tail claim's `head_count` and `signs`, and the claim's [`TailDegrees`].
pub struct GlobalInput<'a> {
    pub components: Vec<(&'a str, usize, &'a [i8])>,
    pub tails: &'a [TailDegrees],
}

/// The coefficient of one orbit type at one critical point.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PointCoefficient {
    pub component: String,
    pub n: usize,
    pub coeff: i64,
}

/// Σ c_n over the critical points below window `window` (the window (0, x) for every x in it).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct WindowSum {
    pub window: usize,
    pub sum: i64,
}

/// The verdicts that follow from the critical α `crit` (in increasing α) and the degree claims
/// at their Hopf points (`degree(component, n)`): for every fold-1 orbit type that is maximal
/// at some point, its coefficients, the prefix windows with a non-zero sum, and the verdict.
/// `Err` when a Hopf point has no degree claim, or (for ω_G) its invariant is not determined.
/// This is the definition `verify` re-derives; it is pure bookkeeping over checked claims.
pub fn derive_verdicts<'a>(
    crit: &[CriticalAlpha],
    degree: impl Fn(&str, usize) -> Option<&'a crate::degree::DegreeClaim>,
    global: Option<&GlobalInput<'a>>,
    reduced: bool,
) -> Result<Vec<OrbitTypeVerdict>, String> {
    let mut terms = Vec::new();
    for c in crit {
        let Some(n) = c.n else { continue };
        let d = degree(&c.component, n).ok_or(format!(
            "{} n={n}: no degree claim at this critical point",
            c.component
        ))?;
        if !reduced && !d.invariant_known {
            return Err(format!("{} n={n}: ω_G is not determined", c.component));
        }
        terms.push((c, if reduced { &d.reduced } else { &d.invariant }));
    }
    let mut names: Vec<&str> = terms
        .iter()
        .flat_map(|(_, t)| t.iter())
        .filter(|t| t.fold == 1 && t.maximal)
        .map(|t| t.name.as_str())
        .collect();
    let all = match global {
        Some(g) => Some(all_point_terms(g, &degree, reduced)?),
        None => None,
    };
    if let Some(a) = &all {
        names.extend(
            a.head
                .iter()
                .chain(a.tail.iter().map(|(_, _, t)| t))
                .flat_map(|t| t.iter())
                .filter(|t| t.fold == 1 && t.maximal)
                .map(|t| t.name.as_str()),
        );
    }
    names.sort_unstable();
    names.dedup();
    Ok(names
        .into_iter()
        .map(|name| {
            let mut v = verdict_for(name, crit, &terms, reduced);
            v.global = all.as_ref().map(|a| global_verdict(name, a));
            if let Some(g) = &v.global {
                if g.verdict != "no-global-claim" {
                    v.verdict = g.verdict.clone();
                }
            }
            v
        })
        .collect())
}

type Terms = Vec<crate::degree::DegreeTermRecord>;

/// The terms at every head point and at the tail points of every limit root.
struct AllTerms<'a> {
    head: Vec<&'a Terms>,
    /// (component, l, terms)
    tail: Vec<(&'a str, usize, &'a Terms)>,
}

fn all_point_terms<'a>(
    g: &GlobalInput<'a>,
    degree: &impl Fn(&str, usize) -> Option<&'a crate::degree::DegreeClaim>,
    reduced: bool,
) -> Result<AllTerms<'a>, String> {
    let pick = |d: &'a crate::degree::DegreeClaim, what: &str| -> Result<&'a Terms, String> {
        if !reduced && !d.invariant_known {
            return Err(format!("{what}: ω_G is not determined"));
        }
        Ok(if reduced { &d.reduced } else { &d.invariant })
    };
    let mut head = Vec::new();
    let mut tail = Vec::new();
    for &(comp, head_count, signs) in &g.components {
        for n in 1..=head_count {
            let d = degree(comp, n)
                .ok_or(format!("{comp} n={n}: no degree claim at this head point"))?;
            if d.resonance.is_none() {
                return Err(format!(
                    "{comp} n={n}: the degree claim has no resonance record"
                ));
            }
            head.push(pick(d, &format!("{comp} n={n}"))?);
        }
        let td = g
            .tails
            .iter()
            .find(|t| t.component == comp)
            .ok_or(format!("{comp}: no tail degrees"))?;
        for (l, &s) in signs.iter().enumerate() {
            let d = td
                .degrees
                .iter()
                .find(|d| tail_crossing(d).is_some_and(|t| t.signum() == -i64::from(s)))
                .ok_or(format!(
                    "{comp}: no tail degree claim for crossing sign {s}"
                ))?;
            tail.push((comp, l, pick(d, &format!("{comp} tail l={l}"))?));
        }
    }
    Ok(AllTerms { head, tail })
}

/// The mode-1 crossing number of a tail degree claim on its own component.
pub fn tail_crossing(d: &crate::degree::DegreeClaim) -> Option<i64> {
    d.components
        .iter()
        .find(|c| c.component == d.component)?
        .crossings
        .iter()
        .find(|(k, _)| *k == 1)
        .map(|(_, t)| *t)
}

fn global_verdict(name: &str, a: &AllTerms) -> GlobalVerdict {
    let coeff = |t: &Terms| {
        t.iter()
            .find(|x| x.fold == 1 && x.name == name)
            .map_or(0, |x| x.coeff)
    };
    let (mut pos, mut neg) = (0i64, 0i64);
    for t in &a.head {
        let c = coeff(t);
        if c > 0 {
            pos = pos.saturating_add(c);
        } else {
            neg = neg.saturating_add(c.saturating_abs());
        }
    }
    let tail: Vec<TailCoefficient> = a
        .tail
        .iter()
        .map(|(comp, l, t)| TailCoefficient {
            component: comp.to_string(),
            l: *l,
            coeff: coeff(t),
        })
        .collect();
    let tpos = tail.iter().any(|t| t.coeff > 0);
    let tneg = tail.iter().any(|t| t.coeff < 0);
    let (verdict, weight) = match (tpos, tneg) {
        (true, true) => ("no-global-claim", None),
        (true, false) if neg == 0 => ("every-branch-unbounded", None),
        (false, true) if pos == 0 => ("every-branch-unbounded", None),
        (true, false) => ("all-but-finitely-many-unbounded", Some(neg)),
        (false, true) => ("all-but-finitely-many-unbounded", Some(pos)),
        (false, false) if pos == 0 || neg == 0 => ("every-branch-unbounded", None),
        (false, false) => ("no-global-claim", None),
    };
    GlobalVerdict {
        head_positive: pos,
        head_negative: neg,
        tail,
        verdict: verdict.into(),
        weight,
    }
}

type PointTerms<'a> = (&'a CriticalAlpha, &'a Vec<crate::degree::DegreeTermRecord>);

fn verdict_for(
    name: &str,
    crit: &[CriticalAlpha],
    terms: &[PointTerms],
    reduced: bool,
) -> OrbitTypeVerdict {
    let coeff = |c: &CriticalAlpha| -> i64 {
        terms
            .iter()
            .find(|(p, _)| std::ptr::eq(*p, c))
            .and_then(|(_, t)| t.iter().find(|x| x.fold == 1 && x.name == name))
            .map(|x| x.coeff)
            .unwrap_or(0)
    };
    let head: Vec<PointCoefficient> = crit
        .iter()
        .filter_map(|c| {
            c.n.map(|n| PointCoefficient {
                component: c.component.clone(),
                n,
                coeff: coeff(c),
            })
        })
        .collect();
    let mut components: Vec<String> = Vec::new();
    for h in head.iter().filter(|h| h.coeff != 0) {
        if !components.contains(&h.component) {
            components.push(h.component.clone());
        }
    }
    let mut windows = Vec::new();
    let mut sum = 0i64;
    for (k, c) in crit.iter().enumerate() {
        sum = sum.saturating_add(coeff(c));
        if sum != 0 {
            windows.push(WindowSum { window: k + 1, sum });
        }
    }
    OrbitTypeVerdict {
        name: name.to_string(),
        reduced,
        components,
        head,
        verdict: if windows.is_empty() {
            "none"
        } else {
            "windows-only"
        }
        .into(),
        windows,
        global: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::degree::DegreeTermRecord;

    fn terms(coeff: i64) -> Terms {
        vec![DegreeTermRecord {
            fold: 1,
            coeff,
            name: "H".into(),
            order: 2,
            generators: Vec::new(),
            kernel_generators: Vec::new(),
            image_order: 1,
            theta: Vec::new(),
            weyl_order_over_s1: 1,
            maximal: true,
        }]
    }

    /// The verdict of `H` for head coefficients `head` and tail coefficients `tail` (one limit
    /// root each on component V).
    fn verdict(head: &[i64], tail: &[i64]) -> GlobalVerdict {
        let h: Vec<Terms> = head.iter().map(|c| terms(*c)).collect();
        let t: Vec<Terms> = tail.iter().map(|c| terms(*c)).collect();
        let a = AllTerms {
            head: h.iter().collect(),
            tail: t.iter().enumerate().map(|(l, x)| ("V", l, x)).collect(),
        };
        global_verdict("H", &a)
    }

    /// The three cases of the Rabinowitz alternative over all points: one sign everywhere,
    /// a one-signed tail with opposite-sign head weight W, and a tail with both signs.
    #[test]
    fn verdict_cases() {
        let v = verdict(&[-1, 0, -2], &[-1]);
        assert_eq!(
            (v.verdict.as_str(), v.weight),
            ("every-branch-unbounded", None)
        );
        assert_eq!((v.head_positive, v.head_negative), (0, 3));
        let v = verdict(&[1, -1, 2], &[-1, 0]);
        assert_eq!(
            (v.verdict.as_str(), v.weight),
            ("all-but-finitely-many-unbounded", Some(3))
        );
        let v = verdict(&[-1, -1], &[1]);
        assert_eq!(
            (v.verdict.as_str(), v.weight),
            ("all-but-finitely-many-unbounded", Some(2))
        );
        let v = verdict(&[-1], &[1, -1]);
        assert_eq!(v.verdict, "no-global-claim");
        // a zero tail: only the finitely many head points carry the type
        assert_eq!(verdict(&[-1, -1], &[0]).verdict, "every-branch-unbounded");
        assert_eq!(verdict(&[1, -1], &[0]).verdict, "no-global-claim");
    }
}
