//! Linear algebra over a prime field F_p (p < 2³¹), for Dixon's character table method.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

/// Arithmetic modulo a prime p < 2³¹ (reductions by Barrett's method, exact).
#[derive(Clone, Copy, Debug)]
pub struct Fp {
    /// The prime.
    pub p: u64,
    /// `⌊(2⁶⁴ − 1) / p⌋`.
    m: u64,
}

impl Fp {
    /// Arithmetic modulo `p` (a prime, `2 ≤ p < 2³¹`).
    pub fn new(p: u64) -> Self {
        assert!((2..1 << 31).contains(&p), "modulus {p} out of range");
        Fp { p, m: u64::MAX / p }
    }
    /// `x mod p` for any `x < 2⁶⁴`: with q = ⌊x m / 2⁶⁴⌋, `⌊x/p⌋ − 2 ≤ q ≤ ⌊x/p⌋`
    /// (as `2⁶⁴ − p m ≤ p`), so `x − q p < 3p` needs at most two subtractions.
    #[inline]
    pub fn reduce(&self, x: u64) -> u64 {
        let q = ((x as u128 * self.m as u128) >> 64) as u64;
        let mut r = x - q * self.p;
        while r >= self.p {
            r -= self.p;
        }
        r
    }
    /// Whether a sum of `terms` products of residues fits in a u64 (`terms (p−1)² < 2⁶⁴`), so it
    /// can be reduced once.
    #[inline]
    pub fn sums_fit(&self, terms: usize) -> bool {
        (terms as u128) * ((self.p - 1) as u128).pow(2) < (1u128 << 64)
    }
    /// `a · b mod p`.
    #[inline]
    pub fn mul(&self, a: u64, b: u64) -> u64 {
        self.reduce(a * b)
    }
    /// `a + b mod p`.
    #[inline]
    pub fn add(&self, a: u64, b: u64) -> u64 {
        self.reduce(a + b)
    }
    /// `a − b mod p`.
    #[inline]
    pub fn sub(&self, a: u64, b: u64) -> u64 {
        self.reduce(a + self.p - self.reduce(b))
    }
    /// `a^e mod p`.
    pub fn pow(&self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1 % self.p;
        a %= self.p;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mul(r, a);
            }
            a = self.mul(a, a);
            e >>= 1;
        }
        r
    }
    /// `a⁻¹ mod p` (a ≠ 0).
    pub fn inv(&self, a: u64) -> u64 {
        self.pow(a, self.p - 2)
    }
    /// The residue of a signed integer.
    pub fn from_i64(&self, a: i64) -> u64 {
        a.rem_euclid(self.p as i64) as u64
    }
    /// The symmetric residue in `(−p/2, p/2]`.
    pub fn to_symmetric(&self, a: u64) -> i64 {
        if a > self.p / 2 {
            a as i64 - self.p as i64
        } else {
            a as i64
        }
    }

    /// Synthetic division of `poly` (coefficient i of x^i) by x − λ: (quotient, remainder
    /// poly(λ)); `poly` must not be empty.
    pub fn divide_linear(&self, poly: &[u64], lam: u64) -> (Vec<u64>, u64) {
        let mut q = vec![0u64; poly.len() - 1];
        let mut acc = 0u64;
        for i in (0..poly.len()).rev() {
            acc = self.add(self.mul(acc, lam), poly[i]);
            if i > 0 {
                q[i - 1] = acc;
            }
        }
        (q, acc)
    }

    /// A basis of the null space `{x : A x = 0}` of the `n × n` matrix `a` (row-major).
    pub fn nullspace(&self, a: &[Vec<u64>]) -> Vec<Vec<u64>> {
        let cols = a.first().map_or(0, |r| r.len());
        let (m, pivots) = self.echelon(a.to_vec());
        let free: Vec<usize> = (0..cols).filter(|c| !pivots.contains(c)).collect();
        free.iter()
            .map(|&f| {
                let mut v = vec![0u64; cols];
                v[f] = 1;
                for (k, &pc) in pivots.iter().enumerate() {
                    v[pc] = self.sub(0, m[k][f]);
                }
                v
            })
            .collect()
    }

    /// Row-reduces the vectors (as rows) to reduced echelon form; returns (rows, pivot columns).
    pub fn echelon(&self, vecs: Vec<Vec<u64>>) -> (Vec<Vec<u64>>, Vec<usize>) {
        let mut m = vecs;
        let rows = m.len();
        let cols = if rows == 0 { 0 } else { m[0].len() };
        let mut pivots = Vec::new();
        let mut r = 0;
        for c in 0..cols {
            if r == rows {
                break;
            }
            let Some(pr) = (r..rows).find(|&i| m[i][c] != 0) else {
                continue;
            };
            m.swap(r, pr);
            let iv = self.inv(m[r][c]);
            for x in m[r].iter_mut() {
                *x = self.mul(*x, iv);
            }
            // row r vanishes left of column c (pivot columns are cleared, the others are zero
            // from row r on): row_i −= f row_r on columns c.. only, one reduction per entry
            let pivot_row = m[r].clone();
            for i in 0..rows {
                if i != r && m[i][c] != 0 {
                    let nf = self.p - m[i][c];
                    for j in c..cols {
                        m[i][j] = self.reduce(m[i][j] + nf * pivot_row[j]);
                    }
                }
            }
            pivots.push(c);
            r += 1;
        }
        m.truncate(r);
        (m, pivots)
    }

    /// The characteristic polynomial `det(xI − A)` of a square matrix, coefficients from degree 0.
    pub fn charpoly(&self, a: &[Vec<u64>]) -> Vec<u64> {
        let n = a.len();
        let mut h: Vec<Vec<u64>> = a.to_vec();
        // reduce to upper Hessenberg form by similarity transformations
        for c in 0..n.saturating_sub(2) {
            let Some(pr) = (c + 1..n).find(|&i| h[i][c] != 0) else {
                continue;
            };
            if pr != c + 1 {
                h.swap(pr, c + 1);
                for row in h.iter_mut() {
                    row.swap(pr, c + 1);
                }
            }
            let iv = self.inv(h[c + 1][c]);
            // H ← L H L⁻¹ with L = I − Σ_i f_i e_i e_{c+1}ᵀ (the elementary steps commute):
            // rows i −= f_i row_{c+1}, then col_{c+1} += Σ_i f_i col_i, row by row
            let fs: Vec<(usize, u64)> = (c + 2..n)
                .filter(|&i| h[i][c] != 0)
                .map(|i| (i, self.mul(h[i][c], iv)))
                .collect();
            if fs.is_empty() {
                continue;
            }
            let pivot_row = h[c + 1].clone();
            for &(i, f) in &fs {
                let nf = self.p - f;
                // row_i and row_{c+1} vanish left of column c
                for j in c..n {
                    h[i][j] = self.reduce(h[i][j] + nf * pivot_row[j]);
                }
            }
            let lazy = self.sums_fit(fs.len() + 1);
            for row in h.iter_mut() {
                row[c + 1] = if lazy {
                    self.reduce(fs.iter().fold(row[c + 1], |acc, &(i, f)| acc + f * row[i]))
                } else {
                    fs.iter().fold(row[c + 1], |acc, &(i, f)| {
                        self.add(acc, self.mul(f, row[i]))
                    })
                };
            }
        }
        // recurrence on leading principal submatrices
        let mut polys: Vec<Vec<u64>> = vec![vec![1]];
        for m in 0..n {
            // p_{m+1} = (x − h[m][m]) p_m − Σ_{i<m} h[i][m] (Π_{k=i+1}^{m} h[k][k−1]) p_i
            let pm = &polys[m];
            let mut next = vec![0u64; m + 2];
            for (k, &c) in pm.iter().enumerate() {
                next[k + 1] = self.add(next[k + 1], c);
                let t = self.mul(h[m][m], c);
                next[k] = self.sub(next[k], t);
            }
            let mut prod = 1u64;
            for i in (0..m).rev() {
                prod = self.mul(prod, h[i + 1][i]);
                if prod == 0 {
                    break;
                }
                let f = self.mul(h[i][m], prod);
                if f != 0 {
                    for (k, &c) in polys[i].iter().enumerate() {
                        let t = self.mul(f, c);
                        next[k] = self.sub(next[k], t);
                    }
                }
            }
            polys.push(next);
        }
        // `polys` starts with p_0 = 1 and only grows
        polys.pop().unwrap_or_default()
    }

    /// All roots in F_p of a polynomial (brute force; p is small here), increasing.
    pub fn roots(&self, poly: &[u64]) -> Vec<u64> {
        (0..self.p)
            .filter(|&x| {
                let mut v = 0u64;
                for &c in poly.iter().rev() {
                    v = self.add(self.mul(v, x), c);
                }
                v == 0
            })
            .collect()
    }
}

/// Whether n is prime (trial division; n < 2⁴⁰ here).
pub fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut d = 2;
    while d * d <= n {
        if n % d == 0 {
            return false;
        }
        d += 1;
    }
    true
}

/// A primitive root modulo the prime p.
pub fn primitive_root(p: u64) -> u64 {
    let f = Fp::new(p);
    let fac = super::cyclotomic::factor(p - 1);
    (2..p)
        .find(|&g| fac.iter().all(|&(q, _)| f.pow(g, (p - 1) / q) != 1))
        .unwrap_or(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Barrett reduction agrees with `%` on edge cases and pseudo-random words, for small and
    /// large primes.
    #[test]
    fn barrett_reduction_is_exact() {
        for p in [2u64, 3, 3001, 65_537, 33_554_393, 2_147_483_647] {
            let f = Fp::new(p);
            let mut x = 0x9E37_79B9_7F4A_7C15u64;
            let edge = [
                0,
                1,
                p - 1,
                p,
                p + 1,
                2 * p,
                3 * p - 1,
                u64::MAX,
                u64::MAX - 1,
            ];
            for &v in &edge {
                assert_eq!(f.reduce(v), v % p, "p = {p}, x = {v}");
            }
            for _ in 0..10_000 {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                assert_eq!(f.reduce(x), x % p, "p = {p}, x = {x}");
                let (a, b) = (x % p, (x >> 17) % p);
                assert_eq!(f.mul(a, b), a * b % p);
                assert_eq!(f.sub(a, b), (a + p - b) % p);
            }
        }
    }

    /// det(M) mod p by Gaussian elimination (independent of `charpoly`).
    fn det(f: &Fp, m: &[Vec<u64>]) -> u64 {
        let n = m.len();
        let mut a = m.to_vec();
        let mut det = 1u64;
        for c in 0..n {
            let Some(pr) = (c..n).find(|&i| a[i][c] != 0) else {
                return 0;
            };
            if pr != c {
                a.swap(pr, c);
                det = f.sub(0, det);
            }
            det = f.mul(det, a[c][c]);
            let iv = f.inv(a[c][c]);
            for i in c + 1..n {
                let t = f.mul(a[i][c], iv);
                for j in c..n {
                    let x = f.mul(t, a[c][j]);
                    a[i][j] = f.sub(a[i][j], x);
                }
            }
        }
        det
    }

    /// The characteristic polynomial agrees with det(xI − A) at many points, for pseudo-random
    /// dense and sparse matrices (sizes 1..12), and is monic of degree n.
    #[test]
    fn charpoly_is_det_x_minus_a() {
        let f = Fp::new(3001);
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            seed >> 33
        };
        for n in 1..=12usize {
            for sparse in [false, true] {
                let a: Vec<Vec<u64>> = (0..n)
                    .map(|_| {
                        (0..n)
                            .map(|_| {
                                let v = next();
                                if sparse && v % 3 != 0 {
                                    0
                                } else {
                                    v % f.p
                                }
                            })
                            .collect()
                    })
                    .collect();
                let cp = f.charpoly(&a);
                assert_eq!(cp.len(), n + 1);
                assert_eq!(cp[n], 1);
                for x in [0u64, 1, 2, 17, 2999] {
                    let xa: Vec<Vec<u64>> = (0..n)
                        .map(|i| {
                            (0..n)
                                .map(|j| {
                                    let d = if i == j { x } else { 0 };
                                    f.sub(d, a[i][j])
                                })
                                .collect()
                        })
                        .collect();
                    let val = cp
                        .iter()
                        .rev()
                        .fold(0u64, |acc, &c| f.add(f.mul(acc, x), c));
                    assert_eq!(val, det(&f, &xa), "n = {n}, x = {x}");
                }
            }
        }
    }
}
