//! The entire kernel `φ(z) = (1 − e^{−z})/z = ∫₀¹ e^{−tz} dt` (φ(0) = 1) and its derivatives,
//! evaluated without a pole at 0.
//!
//! Three enclosures, each rigorous, intersected where several apply:
//! * Taylor: `φ⁽ʲ⁾(z) = Σₙ (−1)^{n+j} zⁿ / (n!·(n+j+1))`; the tail after N terms is bounded by
//!   `rᴺ/N! · 1/(1 − r/(N+1))` with `r ≥ |z|` (coefficients are at most 1/n! in modulus). Used when
//!   the box comes within 1 of 0 and `|z| ≤ 8`.
//! * Direct recurrence away from 0 (`|z| ≥ 1` on the box): `φ = (1 − e^{−z})/z` and
//!   `φ⁽ᵏ⁺¹⁾ = ((−1)ᵏ e^{−z} − (k+1) φ⁽ᵏ⁾)/z` (from differentiating `zφ = 1 − e^{−z}`).
//! * The integral bound `|φ⁽ʲ⁾(z)| ≤ max(1, e^{−Re z})/(j+1)`, valid everywhere.
//!
//! On a box `Z` with midpoint `m` the result is moreover intersected with the centred form
//! `φ⁽ʲ⁾(m) + φ⁽ʲ⁺¹⁾(Z)·(Z − m)` (mean value theorem on the segment, which lies in the convex
//! box), so the width is about `width(Z) · |φ⁽ʲ⁺¹⁾|` as Newton/Krawczyk need.

use super::real::RealScalar;
use super::scalar::ComplexScalar;

/// `|z| ≤ TAYLOR_MAX` (with the box within distance 1 of 0) uses the series.
const TAYLOR_MAX: f64 = 8.0;

/// The integral bound: a box containing every `φ⁽ʲ⁾(z)`, z ∈ Z, for j = 0..=k.
fn integral_bound<C: ComplexScalar>(z: &C, k: usize) -> Vec<C> {
    let p = z.prec();
    let e = (-z.re()).exp().sup_f64();
    let b = if e.is_finite() {
        e.max(1.0)
    } else {
        f64::INFINITY
    };
    (0..=k)
        .map(|j| {
            let r = b / (j as f64 + 1.0) * (1.0 + 1e-14);
            if r.is_finite() {
                let s = C::Real::symmetric(r, p);
                C::new(s.clone(), s)
            } else {
                C::entire(p)
            }
        })
        .collect()
}

/// Taylor enclosure of φ⁽ʲ⁾ on Z for j = 0..=k; requires `mag(Z)` finite.
fn taylor<C: ComplexScalar>(z: &C, k: usize) -> Vec<C> {
    let p = z.prec();
    let r = z.mag_f64();
    // number of terms: r^N/N! below 2^-(prec+8), and N > 2r
    let target = -((p + 8) as f64) * std::f64::consts::LN_2;
    let lr = if r > 0.0 { r.ln() } else { -1e300 };
    let mut n_terms = 1usize;
    let mut log_term = 0.0f64; // ln(r^n/n!) for n = n_terms
    loop {
        log_term += lr - (n_terms as f64).ln();
        if (log_term < target && n_terms as f64 > 2.0 * r) || n_terms >= 4000 {
            break;
        }
        n_terms += 1;
    }
    let n_terms = n_terms.max(2);
    // 1/n! for n = 0..=n_terms
    let mut inv_fact: Vec<C::Real> = Vec::with_capacity(n_terms + 1);
    inv_fact.push(C::Real::one(p));
    for n in 1..=n_terms {
        let prev = inv_fact[n - 1].clone();
        inv_fact.push(prev / C::Real::from_i64(n as i64, p));
    }
    // tail bound r^N/N! / (1 − r/(N+1)), rigorous in R
    let rr = C::Real::from_f64(r, p);
    let ratio = rr.clone() / C::Real::from_i64(n_terms as i64 + 1, p);
    let denom = C::Real::one(p) - ratio;
    let tail = (rr.powi(n_terms as u32) * inv_fact[n_terms].clone()) / denom;
    let tail_sup = tail.sup_f64();
    let rem = if tail_sup.is_finite() {
        let s = C::Real::symmetric(tail_sup, p);
        C::new(s.clone(), s)
    } else {
        C::entire(p)
    };
    (0..=k)
        .map(|j| {
            let coeff = |n: usize| -> C::Real {
                let c = inv_fact[n].clone() / C::Real::from_i64((n + j + 1) as i64, p);
                if (n + j) % 2 == 1 {
                    -c
                } else {
                    c
                }
            };
            let mut s = C::from_real(coeff(n_terms - 1));
            for n in (0..n_terms - 1).rev() {
                s = s * z.clone() + C::from_real(coeff(n));
            }
            s + rem.clone()
        })
        .collect()
}

/// Direct enclosure of φ⁽ʲ⁾ on Z for j = 0..=k; `None` if Z may contain 0.
fn direct<C: ComplexScalar>(z: &C, k: usize) -> Option<Vec<C>> {
    if z.contains_zero() {
        return None;
    }
    let p = z.prec();
    let e = (-z.clone()).exp();
    let inv = C::one(p).checked_div(z)?;
    let mut out = Vec::with_capacity(k + 1);
    out.push((C::one(p) - e.clone()) * inv.clone());
    for j in 0..k {
        let sgn_e = if j % 2 == 0 { e.clone() } else { -e.clone() };
        let prev = out[j].scale(&C::Real::from_i64(j as i64 + 1, p));
        out.push((sgn_e - prev) * inv.clone());
    }
    Some(out)
}

fn meet<C: ComplexScalar>(a: C, b: &C) -> C {
    match a.intersect(b) {
        Some(x) => x,
        // both contain the exact value, so this cannot happen for rigorous types; stay safe
        None => a.hull(b),
    }
}

/// Enclosures of φ⁽ʲ⁾ on Z, j = 0..=k, without the centred form.
fn raw<C: ComplexScalar>(z: &C, k: usize) -> Vec<C> {
    let mig = z.mig_f64();
    let mag = z.mag_f64();
    let enc = if mig >= 1.0 {
        direct(z, k)
    } else if mag <= TAYLOR_MAX {
        Some(taylor(z, k))
    } else {
        direct(z, k)
    };
    match enc {
        // narrow boxes: the integral bound cannot improve the result
        Some(v) if z.rad_f64() <= 1.0 / 64.0 => v,
        Some(v) => {
            let bound = integral_bound(z, k);
            v.into_iter()
                .zip(bound.iter())
                .map(|(a, b)| meet(a, b))
                .collect()
        }
        None => integral_bound(z, k),
    }
}

/// Contains `[φ(z), φ′(z), …, φ⁽ᵏ⁾(z)]` for every z in `z` (k ≤ 8; for Complex64 an approximation).
pub fn phi_derivs<C: ComplexScalar>(z: &C, k: usize) -> Vec<C> {
    assert!(k <= 8, "phi_derivs: k > 8");
    let outer = raw(z, k + 1);
    if !C::RIGOROUS || z.rad_f64() == 0.0 {
        return outer.into_iter().take(k + 1).collect();
    }
    let m = z.mid();
    let at_mid = raw(&m, k);
    let dz = z.clone() - m;
    (0..=k)
        .map(|j| {
            let centred = at_mid[j].clone() + outer[j + 1].clone() * dz.clone();
            meet(outer[j].clone(), &centred)
        })
        .collect()
}

/// Contains `φ(z) = (1 − e^{−z})/z` (`φ(0) = 1`) for every z in `z`.
pub fn phi<C: ComplexScalar>(z: &C) -> C {
    phi_derivs(z, 0).swap_remove(0)
}

/// Contains `[φ(z), φ′(z), φ″(z)]` for every z in `z`.
pub fn phi_jet<C: ComplexScalar>(z: &C) -> [C; 3] {
    let mut v = phi_derivs(z, 2).into_iter();
    [v.next().unwrap(), v.next().unwrap(), v.next().unwrap()]
}
