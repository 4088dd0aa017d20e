//! Basic degrees deg_V ∈ A(Γ) of irreducible Γ-representations.
//!
//! For a real irreducible V, deg_V = Σ n_H (H) with
//! n_H = [(−1)^{dim V^H} − Σ_{(K)>(H)} n_K n(H,K)|W(K)|] / |W(H)|,
//! i.e. the unique element whose mark at every (H) is (−1)^{dim V^H}. For a complex or quaternionic
//! character (Frobenius–Schur indicator 0 or −1) the real irreducible has even-dimensional fixed
//! spaces at every subgroup and deg_V is the unit (Γ).

use super::burnside::{BurnsideElement, BurnsideRing};
use super::DegreeError;

/// The basic degree of the real representation V with `dim_fixed_real[h]` = dim_R V^H for each class
/// H. The result is exact; an error is returned if a division in the recurrence is not exact (the
/// input cannot be the fixed-point dimensions of a representation) — never rounded.
pub fn basic_degree(
    ring: &BurnsideRing,
    dim_fixed_real: &[u64],
) -> Result<BurnsideElement, DegreeError> {
    let n = ring.rank();
    if dim_fixed_real.len() != n {
        return Err(DegreeError::Shape(format!(
            "{} fixed-point dimensions for {n} subgroup classes",
            dim_fixed_real.len()
        )));
    }
    let signs: Vec<i64> = dim_fixed_real
        .iter()
        .map(|d| if d % 2 == 0 { 1 } else { -1 })
        .collect();
    // The recurrence n_H = [sign_H − Σ_{K>H} n_K n(H,K)|W(K)|]/|W(H)| is the back substitution of
    // the triangular system "marks of deg_V = signs".
    ring.from_marks(&signs)
}

/// The basic degree of the irreducible character with Frobenius–Schur indicator `indicator` and
/// complex fixed-point dimensions `dim_fixed_complex[h]` = ⟨χ|_H, 1⟩: for indicator 1 the real
/// form has dim_R V^H = ⟨χ|_H, 1⟩ and the recurrence applies; for 0 or −1 the result is the unit.
pub fn basic_degree_of_character(
    ring: &BurnsideRing,
    indicator: i32,
    dim_fixed_complex: &[u64],
) -> Result<BurnsideElement, DegreeError> {
    match indicator {
        1 => basic_degree(ring, dim_fixed_complex),
        0 | -1 => {
            if dim_fixed_complex.len() != ring.rank() {
                return Err(DegreeError::Shape(format!(
                    "{} fixed-point dimensions for {} subgroup classes",
                    dim_fixed_complex.len(),
                    ring.rank()
                )));
            }
            Ok(ring.unit())
        }
        other => Err(DegreeError::Shape(format!(
            "Frobenius–Schur indicator {other} (must be 1, 0 or −1)"
        ))),
    }
}
