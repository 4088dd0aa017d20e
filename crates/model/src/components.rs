//! Isotypic components of a network model, and exact linear algebra to check listed ones.

use super::{Component, Location, ModelError, Network};
use rug::Rational;

/// The `Gamma_0`-isotypic components of `R^n` for `network` (contract §2.2).
///
/// Computed exactly by the group stage ([`hopfcert_groups::decompose_network`]): every component
/// with its irreducible type, dimension, multiplicity and coupling eigenvalue μ_j (exact when
/// rational, else a rational enclosure). Errors when C breaks the symmetry or assumption (C4),
/// and [`ModelError::Stopped`] when the group stage's watch stops it (a time budget).
pub fn derive_components(network: &Network) -> Result<Vec<Component>, ModelError> {
    let derived =
        hopfcert_groups::decompose_network(network.agents, &network.generators, &network.coupling)
            .map_err(|e| match e {
                hopfcert_groups::GroupError::Stopped(_) => ModelError::Stopped {
                    origin: String::new(),
                    message: e.to_string(),
                },
                _ => ModelError::Invalid {
                    at: Location {
                        origin: String::new(),
                        key: Some("network".into()),
                        line_col: None,
                    },
                    message: e.to_string(),
                },
            })?;
    Ok(derived
        .into_iter()
        .map(|c| Component {
            name: c.name,
            mu: c.mu,
            dim: c.dim,
            multiplicity: c.multiplicity,
        })
        .collect())
}

/// `dim ker(C − mu·I)`, exactly (Gaussian elimination over the rationals). `c` must be square.
pub fn nullity(c: &[Vec<Rational>], mu: &Rational) -> usize {
    let n = c.len();
    let mut m: Vec<Vec<Rational>> = c
        .iter()
        .enumerate()
        .map(|(i, row)| {
            row.iter()
                .enumerate()
                .map(|(k, x)| {
                    if i == k {
                        Rational::from(x - mu)
                    } else {
                        x.clone()
                    }
                })
                .collect()
        })
        .collect();
    let mut rank = 0;
    for col in 0..n {
        let Some(p) = (rank..n).find(|&r| m[r][col] != 0) else {
            continue;
        };
        m.swap(rank, p);
        let pivot_row = m[rank].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != rank && row[col] != 0 {
                let f = Rational::from(&row[col] / &pivot_row[col]);
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *x -= Rational::from(&f * p);
                }
            }
        }
        rank += 1;
    }
    n - rank
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nullity_of_small_matrices() {
        let q = |x: i64| Rational::from(x);
        let c = vec![vec![q(0), q(1)], vec![q(1), q(0)]];
        assert_eq!(nullity(&c, &q(1)), 1);
        assert_eq!(nullity(&c, &q(-1)), 1);
        assert_eq!(nullity(&c, &q(0)), 0);
        let z = vec![vec![q(0); 3]; 3];
        assert_eq!(nullity(&z, &q(0)), 3);
    }
}
