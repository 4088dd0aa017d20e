//! Canonical, unambiguous names of subgroup classes of Γ and of twisted classes of Γ × S¹.
//!
//! Subgroups of Γ0 get structure names in the dissertation's style: Z_n (cyclic), D1 (an involution
//! that is neither central nor a square), V4 (normal Klein four) or D2
//! (non-normal Klein four), D_n (dihedral of order 2n), Q8, A4, S4, A5, S5, products of cyclic
//! groups for other abelian groups, and `G<order>` otherwise. When Γ = Γ0 × Z2 with an antipodal
//! central involution c (the last generator), a subgroup H with projection H0 ≤ Γ0 and
//! H' = H ∩ Γ0 is written (appendix, amalgamated notation): H0^p (H = H0 × Z2), H0 (H ≤ Γ0), and
//! for [H0 : H'] = 2: H0^z (dihedral, H' cyclic), H0^d (H0 = D_{2n}, H' named D_n), H0^d̂ (the other
//! dihedral index-2 subgroup), H0^- (the index-2 subgroup is unique up to conjugacy), else
//! H0^{H'}. A twisted class K^{θ,l} with |θ(K)| = m is written Z_{ml}^{Z_l} ×^{ker θ} K.
//! Where names still coincide, subgroup classes get an index `[1]`, `[2]`, … in class order, and
//! twisted classes a suffix ` #1`, ` #2`, …, so no two classes of one group share a name.

use super::engine::DegreeEngine;
use super::table::{GroupTable, Subgroup};
use super::twisted::OFF;
use std::collections::HashMap;

/// Names of every subgroup class and every twisted class of one engine.
#[derive(Clone, Debug)]
pub struct Names {
    /// Name of each subgroup class of Γ.
    pub classes: Vec<String>,
    /// Name of each twisted class at fold 1 (see [`Names::twisted`] for other folds).
    twisted_parts: Vec<(u32, String, String, String)>,
    twisted_suffix: Vec<String>,
}

impl Names {
    /// Names for the engine's classes. `antipodal` = Some(c) when Γ = Γ0 × ⟨c⟩ with c a central
    /// involution and Γ0 = `gamma0` (then the p/z/d/- notation is used).
    pub fn new(engine: &DegreeEngine, antipodal: Option<(u32, &Subgroup)>) -> Names {
        let t = &engine.table;
        let cls = &engine.classes;
        let base: Vec<String> = cls
            .reps
            .iter()
            .map(|h| match antipodal {
                Some((c, g0)) => product_name(t, h, c, g0),
                None => structure_name(t, h, &t_whole(t)),
            })
            .collect();
        let classes = disambiguate(&base);
        let tl = engine.module.lattice();
        let mut parts = Vec::new();
        for c in &tl.classes {
            let k = &cls.reps[c.subgroup_class];
            let ker = c.kernel(t, k);
            let kname = cls
                .class_of(&ker)
                .map(|i| classes[i].clone())
                .unwrap_or_else(|| format!("?{}", ker.order()));
            parts.push((
                c.image_order,
                kname,
                classes[c.subgroup_class].clone(),
                String::new(),
            ));
        }
        let keys: Vec<String> = parts
            .iter()
            .map(|(m, a, b, _)| format!("{m}|{a}|{b}"))
            .collect();
        let idx = disambiguate(&keys);
        // classes the notation cannot separate (e.g. θ and θ̄ on one K) get " #k"
        let twisted_suffix = idx
            .iter()
            .zip(&keys)
            .map(|(d, k)| {
                let tail = &d[k.len()..];
                match tail.strip_prefix('[').and_then(|x| x.strip_suffix(']')) {
                    Some(i) => format!(" #{i}"),
                    None => String::new(),
                }
            })
            .collect();
        Names {
            classes,
            twisted_parts: parts,
            twisted_suffix,
        }
    }

    /// The name of twisted class `t` at fold `l`: Z_{ml}^{Z_l} ×^{ker θ} K (plus an index if needed).
    pub fn twisted(&self, t: usize, fold: u32) -> String {
        let (m, ker, k, _) = &self.twisted_parts[t];
        format!(
            "Z{}^{{Z{}}} ×^{{{}}} {}{}",
            m * fold,
            fold,
            ker,
            k,
            self.twisted_suffix[t]
        )
    }
}

fn t_whole(t: &GroupTable) -> Subgroup {
    t.subgroup_from(0..t.order(), vec![])
}

/// Appends `[k]` to names shared by several entries (k = 1, 2, … in order).
fn disambiguate(names: &[String]) -> Vec<String> {
    let mut count: HashMap<&str, usize> = HashMap::new();
    for n in names {
        *count.entry(n).or_default() += 1;
    }
    let mut seen: HashMap<&str, usize> = HashMap::new();
    names
        .iter()
        .map(|n| {
            if count[n.as_str()] > 1 {
                let k = seen.entry(n).or_default();
                *k += 1;
                format!("{n}[{k}]")
            } else {
                n.clone()
            }
        })
        .collect()
}

/// Detects Γ = Γ0 × ⟨c⟩ with c the last generator a central involution outside ⟨other generators⟩;
/// returns (c, Γ0).
pub fn detect_antipodal(t: &GroupTable, gens: &[u32]) -> Option<(u32, Subgroup)> {
    let (&c, rest) = gens.split_last()?;
    if t.element_order(c) != 2 || (0..t.order() as u32).any(|g| t.mul(g, c) != t.mul(c, g)) {
        return None;
    }
    let g0 = t.closure(rest);
    if g0.contains(c) || 2 * g0.order() != t.order() {
        return None;
    }
    Some((c, g0))
}

fn product_name(t: &GroupTable, h: &Subgroup, c: u32, g0: &Subgroup) -> String {
    // projection to Γ0 and intersection with Γ0
    let mut proj = vec![false; t.order()];
    for &x in &h.elems {
        let y = if g0.contains(x) { x } else { t.mul(x, c) };
        proj[y as usize] = true;
    }
    let h0 = t.subgroup_from((0..t.order()).filter(|&i| proj[i]), vec![]);
    let h1 = t.subgroup_from(
        h.elems
            .iter()
            .map(|&x| x as usize)
            .filter(|&x| g0.contains(x as u32)),
        vec![],
    );
    let n0 = structure_name(t, &h0, g0);
    // a compound name takes its decoration outside parentheses: (S4×Z2)^p
    let n0 = if n0.contains('×') {
        format!("({n0})")
    } else {
        n0
    };
    if h1.order() == h0.order() {
        return if h.contains(c) { format!("{n0}^p") } else { n0 };
    }
    // index 2: decorate by the kernel H'
    let n1 = structure_name(t, &h1, g0);
    let dihedral = |s: &str| s.starts_with('D') && s[1..].parse::<u32>().is_ok();
    if dihedral(&n0) {
        let n: u32 = n0[1..].parse().unwrap_or(0);
        if n1.starts_with('Z') {
            return format!("{n0}^z");
        }
        if n % 2 == 0 && n1 == format!("D{}", n / 2) {
            return format!("{n0}^d");
        }
        return format!("{n0}^d̂");
    }
    // is the index-2 subgroup unique up to conjugacy in N_{Γ0}(H0)?
    let index2 = index_two_subgroups(t, &h0);
    let n_h0: Vec<u32> = g0
        .elems
        .iter()
        .copied()
        .filter(|&g| h0.elems.iter().all(|&x| h0.contains(t.conj(x, g))))
        .collect();
    let conj_to_h1 = |s: &Subgroup| {
        n_h0.iter()
            .any(|&g| s.elems.iter().all(|&x| h1.contains(t.conj(x, g))))
    };
    if index2.iter().all(conj_to_h1) {
        format!("{n0}^-")
    } else {
        format!("{n0}^{{{n1}}}")
    }
}

/// The subgroups of index 2 of H (kernels of the non-trivial homomorphisms H → Z2).
fn index_two_subgroups(t: &GroupTable, h: &Subgroup) -> Vec<Subgroup> {
    let mut out: Vec<Subgroup> = Vec::new();
    let mut sorted = h.clone();
    sorted.gens = super::twisted::small_generating_set(t, &h.elems);
    for th in super::twisted::homomorphisms(t, &sorted) {
        let e = t.exponent();
        // values of order ≤ 2: θ(x) ∈ {0, E/2}
        if th.iter().any(|&v| v != OFF && v != 0 && 2 * v != e)
            || th.iter().all(|&v| v == OFF || v == 0)
        {
            continue;
        }
        let k = t.subgroup_from((0..th.len()).filter(|&x| th[x] == 0), vec![]);
        if !out.iter().any(|o| o.elems == k.elems) {
            out.push(k);
        }
    }
    out
}

/// A structure name of H as a subgroup of `ambient` (see the module documentation).
pub fn structure_name(t: &GroupTable, h: &Subgroup, ambient: &Subgroup) -> String {
    let n = h.order();
    let el = &h.elems;
    let ord = |x: u32| t.element_order(x) as usize;
    let maxord = el.iter().map(|&x| ord(x)).max().unwrap_or(1);
    if maxord == n {
        if n == 2 {
            let s = el[1];
            let central = ambient.elems.iter().all(|&g| t.mul(g, s) == t.mul(s, g));
            // a rotation by π: central, or the square of an element of order 4
            let square = ambient.elems.iter().any(|&g| t.mul(g, g) == s);
            return if central || square {
                "Z2".into()
            } else {
                "D1".into()
            };
        }
        return format!("Z{n}");
    }
    let abelian = el
        .iter()
        .all(|&a| el.iter().all(|&b| t.mul(a, b) == t.mul(b, a)));
    if n == 4 && abelian {
        let normal = ambient
            .elems
            .iter()
            .all(|&g| el.iter().all(|&x| h.contains(t.conj(x, g))));
        return if normal { "V4".into() } else { "D2".into() };
    }
    if !abelian && n % 2 == 0 && maxord == n / 2 {
        // dihedral iff every element outside a cyclic subgroup of index 2 is an involution
        if let Some(&r) = el.iter().find(|&&x| ord(x) == n / 2) {
            let cyc = t.closure(&[r]);
            if el.iter().all(|&x| cyc.contains(x) || ord(x) == 2) {
                return format!("D{}", n / 2);
            }
        }
        if n == 8 && el.iter().filter(|&&x| ord(x) == 2).count() == 1 {
            return "Q8".into();
        }
    }
    if abelian {
        return abelian_name(t, h);
    }
    let invol = el.iter().filter(|&&x| ord(x) == 2).count();
    let orders: Vec<usize> = el.iter().map(|&x| ord(x)).collect();
    let has = |k: usize| orders.contains(&k);
    match n {
        12 if maxord == 3 && invol == 3 => return "A4".into(),
        24 if maxord == 4 && !has(6) && invol == 9 => return "S4".into(),
        60 if maxord == 5 && invol == 15 => return "A5".into(),
        120 if maxord == 6 && invol == 25 && has(4) && has(5) => return "S5".into(),
        _ => {}
    }
    // a direct product with a central Z2 factor: "K×Z2"
    for &z in el.iter().filter(|&&x| ord(x) == 2) {
        if el.iter().all(|&g| t.mul(g, z) == t.mul(z, g)) {
            // a complement: a subgroup of index 2 not containing z
            for k in index_two_subgroups(t, h) {
                if !k.contains(z) {
                    return format!("{}×Z2", structure_name(t, &k, ambient));
                }
            }
        }
    }
    // the full symmetric or alternating group on the points it moves
    let deg = t.degree();
    let moved = (0..deg)
        .filter(|&p| el.iter().any(|&x| t.perm(x)[p] as usize != p))
        .count();
    let fact: usize = (1..=moved).product();
    if moved >= 2 && n == fact {
        return format!("S{moved}");
    }
    let even = |x: u32| {
        let p = t.perm(x);
        let mut seen = vec![false; p.len()];
        let mut transpositions = 0;
        for s in 0..p.len() {
            let mut len = 0;
            let mut y = s;
            while !seen[y] {
                seen[y] = true;
                y = p[y] as usize;
                len += 1;
            }
            if len > 0 {
                transpositions += len - 1;
            }
        }
        transpositions % 2 == 0
    };
    if moved >= 3 && 2 * n == fact && el.iter().all(|&x| even(x)) {
        return format!("A{moved}");
    }
    format!("G{n}")
}

/// The invariant-factor name Z_{d1}×Z_{d2}×… (d_i | d_{i+1} from the right) of an abelian group.
fn abelian_name(t: &GroupTable, h: &Subgroup) -> String {
    let n = h.order();
    let mut factors: Vec<usize> = Vec::new(); // prime-power cyclic factors
    let mut m = n;
    let mut p = 2;
    while m > 1 {
        if m % p == 0 {
            while m % p == 0 {
                m /= p;
            }
            // c_k = log_p #{x : x^{p^k} = 1}
            let mut prev = 0u32;
            let mut k = 1;
            let mut counts: Vec<u32> = Vec::new();
            loop {
                let pk = p.pow(k);
                let cnt = h
                    .elems
                    .iter()
                    .filter(|&&x| pk % (t.element_order(x) as usize) == 0)
                    .count();
                let mut c = 0u32;
                let mut q = 1usize;
                while q < cnt {
                    q *= p;
                    c += 1;
                }
                counts.push(c - prev);
                if c == prev {
                    break;
                }
                prev = c;
                k += 1;
            }
            // counts[k-1] = number of cyclic p-factors of order ≥ p^k
            for k in 0..counts.len() {
                let ge = counts[k];
                let ge_next = counts.get(k + 1).copied().unwrap_or(0);
                for _ in 0..ge.saturating_sub(ge_next) {
                    factors.push(p.pow(k as u32 + 1));
                }
            }
        }
        p += 1;
    }
    // combine into invariant factors
    let mut by_prime: Vec<Vec<usize>> = Vec::new();
    factors.sort_unstable_by(|a, b| b.cmp(a));
    let mut inv: Vec<usize> = Vec::new();
    for f in factors {
        by_prime.push(vec![f]);
    }
    let _ = &by_prime;
    // greedy: largest invariant factor = product of largest power per prime, etc.
    let mut per_prime: HashMap<usize, Vec<usize>> = HashMap::new();
    for v in by_prime.into_iter().flatten() {
        let mut q = 2;
        while v % q != 0 {
            q += 1;
        }
        per_prime.entry(q).or_default().push(v);
    }
    loop {
        let mut d = 1;
        let mut any = false;
        for list in per_prime.values_mut() {
            if !list.is_empty() {
                list.sort_unstable();
                d *= list.pop().unwrap_or(1);
                any = true;
            }
        }
        if !any {
            break;
        }
        inv.push(d);
    }
    inv.iter()
        .map(|d| format!("Z{d}"))
        .collect::<Vec<_>>()
        .join("×")
}
