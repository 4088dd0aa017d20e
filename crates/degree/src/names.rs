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
use super::twisted::OFF;
use hopfcert_groups::{Bits, PermGroup};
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
    pub fn new(engine: &DegreeEngine, antipodal: Option<(usize, &Bits)>) -> Names {
        let g = &engine.group;
        let lat = &engine.lattice;
        let whole = whole_group(g);
        let base: Vec<String> = lat
            .classes
            .iter()
            .map(|c| match antipodal {
                Some((z, g0)) => product_name(g, &c.elements, z, g0),
                None => structure_name(g, &c.elements, &whole),
            })
            .collect();
        let classes = disambiguate(&base);
        let tl = engine.module.lattice();
        let mut parts = Vec::new();
        for c in &tl.classes {
            let ker = c.kernel();
            let kname = lat
                .class_of(&ker)
                .map(|i| classes[i].clone())
                .unwrap_or_else(|| format!("?{}", ker.count()));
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
        // in u64: m·fold of a recorded fold (untrusted, up to u32::MAX) cannot overflow
        format!(
            "Z{}^{{Z{}}} ×^{{{}}} {}{}",
            u64::from(*m) * u64::from(fold),
            fold,
            ker,
            k,
            self.twisted_suffix[t]
        )
    }
}

fn whole_group(g: &PermGroup) -> Bits {
    let mut b = g.empty_set();
    for x in 0..g.order() {
        b.insert(x);
    }
    b
}

/// The set with the given elements.
fn set_of(g: &PermGroup, elems: impl IntoIterator<Item = usize>) -> Bits {
    let mut b = g.empty_set();
    for x in elems {
        b.insert(x);
    }
    b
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
pub fn detect_antipodal(g: &PermGroup, gens: &[usize]) -> Option<(usize, Bits)> {
    let (&c, rest) = gens.split_last()?;
    if g.element_order(c) != 2 || (0..g.order()).any(|x| g.mul(x, c) != g.mul(c, x)) {
        return None;
    }
    let g0 = g.closure(rest);
    if g0.contains(c) || 2 * g0.count() != g.order() {
        return None;
    }
    Some((c, g0))
}

fn product_name(g: &PermGroup, h: &Bits, c: usize, g0: &Bits) -> String {
    // projection to Γ0 and intersection with Γ0
    let h0 = set_of(
        g,
        h.iter()
            .map(|x| if g0.contains(x) { x } else { g.mul(x, c) }),
    );
    let h1 = h.and(g0);
    let n0 = structure_name(g, &h0, g0);
    // a compound name takes its decoration outside parentheses: (S4×Z2)^p
    let n0 = if n0.contains('×') {
        format!("({n0})")
    } else {
        n0
    };
    if h1.count() == h0.count() {
        return if h.contains(c) { format!("{n0}^p") } else { n0 };
    }
    // index 2: decorate by the kernel H'
    let n1 = structure_name(g, &h1, g0);
    if let Some(n) = n0.strip_prefix('D').and_then(|d| d.parse::<u32>().ok()) {
        if n1.starts_with('Z') {
            return format!("{n0}^z");
        }
        if n % 2 == 0 && n1 == format!("D{}", n / 2) {
            return format!("{n0}^d");
        }
        return format!("{n0}^d̂");
    }
    // is the index-2 subgroup unique up to conjugacy in N_{Γ0}(H0)?
    let n_h0: Vec<usize> = g0
        .iter()
        .filter(|&x| h0.iter().all(|y| h0.contains(g.conj(y, x))))
        .collect();
    let conj_to_h1 = |s: &Bits| {
        n_h0.iter()
            .any(|&x| s.iter().all(|y| h1.contains(g.conj(y, x))))
    };
    if index_two_subgroups(g, &h0).iter().all(conj_to_h1) {
        format!("{n0}^-")
    } else {
        format!("{n0}^{{{n1}}}")
    }
}

/// The subgroups of index 2 of H (kernels of the non-trivial homomorphisms H → Z2).
fn index_two_subgroups(g: &PermGroup, h: &Bits) -> Vec<Bits> {
    let e = g.exponent() as u32;
    let mut out: Vec<Bits> = Vec::new();
    for th in super::twisted::homomorphisms(g, &g.greedy_generating_set(h)) {
        // values of order ≤ 2: θ(x) ∈ {0, E/2}
        if th.iter().any(|&v| v != OFF && v != 0 && 2 * v != e)
            || th.iter().all(|&v| v == OFF || v == 0)
        {
            continue;
        }
        let k = set_of(g, (0..th.len()).filter(|&x| th[x] == 0));
        if !out.contains(&k) {
            out.push(k);
        }
    }
    out
}

/// A structure name of H as a subgroup of `ambient` (see the module documentation).
pub fn structure_name(g: &PermGroup, h: &Bits, ambient: &Bits) -> String {
    let el: Vec<usize> = h.iter().collect();
    let n = el.len();
    let maxord = el
        .iter()
        .map(|&x| g.element_order(x) as usize)
        .max()
        .unwrap_or(1);
    if maxord == n {
        return cyclic_name(g, &el, ambient);
    }
    let abelian = el
        .iter()
        .all(|&a| el.iter().all(|&b| g.mul(a, b) == g.mul(b, a)));
    if n == 4 && abelian {
        let normal = ambient
            .iter()
            .all(|x| el.iter().all(|&y| h.contains(g.conj(y, x))));
        return if normal { "V4".into() } else { "D2".into() };
    }
    if abelian {
        return abelian_name(g, &el);
    }
    if let Some(name) = small_nonabelian_name(g, &el, maxord) {
        return name;
    }
    // a direct product with a central Z2 factor: "K×Z2"
    for &z in el.iter().filter(|&&x| g.element_order(x) == 2) {
        if el.iter().all(|&x| g.mul(x, z) == g.mul(z, x)) {
            // a complement: a subgroup of index 2 not containing z
            if let Some(k) = index_two_subgroups(g, h)
                .into_iter()
                .find(|k| !k.contains(z))
            {
                return format!("{}×Z2", structure_name(g, &k, ambient));
            }
        }
    }
    symmetric_name(g, &el).unwrap_or_else(|| format!("G{n}"))
}

/// The name of a cyclic H (elements `el`): Z_n, or for order 2 Z2 (a rotation by π: central in
/// `ambient`, or a square there) or D1 (a reflection).
fn cyclic_name(g: &PermGroup, el: &[usize], ambient: &Bits) -> String {
    let n = el.len();
    if n == 2 {
        let s = el[1];
        let central = ambient.iter().all(|x| g.mul(x, s) == g.mul(s, x));
        let square = ambient.iter().any(|x| g.mul(x, x) == s);
        return if central || square {
            "Z2".into()
        } else {
            "D1".into()
        };
    }
    format!("Z{n}")
}

/// D_n, Q8, A4, S4, A5, S5 recognised from element orders (H non-abelian, elements `el`).
fn small_nonabelian_name(g: &PermGroup, el: &[usize], maxord: usize) -> Option<String> {
    let n = el.len();
    let ord = |x: usize| g.element_order(x) as usize;
    if n % 2 == 0 && maxord == n / 2 {
        // dihedral iff every element outside a cyclic subgroup of index 2 is an involution
        if let Some(&r) = el.iter().find(|&&x| ord(x) == n / 2) {
            let cyc = g.closure(&[r]);
            if el.iter().all(|&x| cyc.contains(x) || ord(x) == 2) {
                return Some(format!("D{}", n / 2));
            }
        }
        if n == 8 && el.iter().filter(|&&x| ord(x) == 2).count() == 1 {
            return Some("Q8".into());
        }
    }
    let invol = el.iter().filter(|&&x| ord(x) == 2).count();
    let has = |k: usize| el.iter().any(|&x| ord(x) == k);
    let name = match n {
        12 if maxord == 3 && invol == 3 => "A4",
        24 if maxord == 4 && !has(6) && invol == 9 => "S4",
        60 if maxord == 5 && invol == 15 => "A5",
        120 if maxord == 6 && invol == 25 && has(4) && has(5) => "S5",
        _ => return None,
    };
    Some(name.into())
}

/// S_m or A_m when H (elements `el`) is the full symmetric or alternating group on the m
/// points it moves.
fn symmetric_name(g: &PermGroup, el: &[usize]) -> Option<String> {
    let n = el.len();
    let moved = (0..g.degree())
        .filter(|&p| el.iter().any(|&x| g.element(x).apply(p) != p))
        .count();
    let fact: usize = (1..=moved).product();
    if moved >= 2 && n == fact {
        return Some(format!("S{moved}"));
    }
    // even permutations: Σ (cycle length − 1) is even
    let even = |x: usize| {
        let p = g.element(x);
        let moved_by_cycles: usize = p.cycles().iter().map(|c| c.len() - 1).sum();
        moved_by_cycles % 2 == 0
    };
    if moved >= 3 && 2 * n == fact && el.iter().all(|&x| even(x)) {
        return Some(format!("A{moved}"));
    }
    None
}

/// The invariant-factor name Z_{d1}×Z_{d2}×… (d1 the largest, each a multiple of the next)
/// of an abelian group with elements `el`.
fn abelian_name(g: &PermGroup, el: &[usize]) -> String {
    // per prime, the orders of the cyclic factors of the Sylow subgroup
    let mut per_prime: Vec<Vec<usize>> = hopfcert_groups::arith::factor(el.len() as u64)
        .iter()
        .map(|&(p, _)| sylow_factors(g, el, p as usize))
        .collect();
    // greedy: largest invariant factor = product of the largest power per prime, etc.
    let mut inv: Vec<usize> = Vec::new();
    loop {
        let mut d = 1;
        let mut any = false;
        for list in per_prime.iter_mut() {
            if let Some(q) = list.pop() {
                d *= q;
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

/// The orders p^k of the cyclic factors of the Sylow p-subgroup of an abelian group (elements
/// `el`), increasing: with c_k = log_p #{x : x^{p^k} = 1}, c_k − c_{k−1} factors have order ≥ p^k.
fn sylow_factors(g: &PermGroup, el: &[usize], p: usize) -> Vec<usize> {
    let mut at_least: Vec<u32> = Vec::new(); // at_least[k−1] = #factors of order ≥ p^k
    let mut prev = 0u32;
    let mut k = 1;
    loop {
        let pk = p.pow(k);
        let cnt = el
            .iter()
            .filter(|&&x| pk % (g.element_order(x) as usize) == 0)
            .count();
        let mut c = 0u32;
        let mut q = 1usize;
        while q < cnt {
            q *= p;
            c += 1;
        }
        if c == prev {
            break;
        }
        at_least.push(c - prev);
        prev = c;
        k += 1;
    }
    let mut factors = Vec::new();
    for k in 0..at_least.len() {
        let exactly = at_least[k].saturating_sub(at_least.get(k + 1).copied().unwrap_or(0));
        for _ in 0..exactly {
            factors.push(p.pow(k as u32 + 1));
        }
    }
    factors
}
