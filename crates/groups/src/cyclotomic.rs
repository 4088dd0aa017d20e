//! Exact cyclotomic numbers: elements of `Q(ζ_n)`, `ζ_n = exp(2πi/n)`, with integer
//! coefficients in the power basis `1, ζ, …, ζ^{φ(n)−1}` (reduced modulo the cyclotomic
//! polynomial Φ_n, hence a canonical form: equal numbers have equal vectors).
//!
//! Output follows GAP: the number is written in the Zumbroich basis of its smallest cyclotomic
//! field `Q(ζ_N)` (N = conductor, never ≡ 2 mod 4) as `c*E(N)^k` terms by increasing k
//! (`E(5)^2+E(5)^3`, `-E(3)^2`, `1+E(4)`), a rational as an integer or `a/b`. GAP's order of
//! cyclotomics (used to sort characters): rationals first by value, then by conductor, then
//! lexicographically by the Zumbroich coefficient vector indexed by exponent `0..N−1`.

// Index loops mirror the matrix formulas they implement.
#![allow(clippy::needless_range_loop)]

use super::GroupError;
use std::cmp::Ordering;
use std::sync::Arc;

pub use super::arith::{euler_phi, factor};

/// The cyclotomic polynomial Φ_n, coefficients from degree 0 (monic, integer), by
/// `Φ_n = Π_{d | n} (x^d − 1)^{μ(n/d)}` (exact integer arithmetic).
pub fn cyclotomic_polynomial(n: u64) -> Vec<i64> {
    let primes: Vec<u64> = factor(n).iter().map(|&(p, _)| p).collect();
    let mut up = Vec::new();
    let mut down = Vec::new();
    // square-free divisors s of n: μ(s) = (−1)^ω(s), d = n / s
    for mask in 0u32..(1 << primes.len()) {
        let mut sq = 1;
        for (i, &p) in primes.iter().enumerate() {
            if mask & (1 << i) != 0 {
                sq *= p;
            }
        }
        if mask.count_ones() % 2 == 0 {
            up.push(n / sq);
        } else {
            down.push(n / sq);
        }
    }
    let mut poly = vec![1i64];
    for d in up {
        // multiply by x^d − 1
        let d = d as usize;
        let mut out = vec![0i64; poly.len() + d];
        for (i, &c) in poly.iter().enumerate() {
            out[i + d] += c;
            out[i] -= c;
        }
        poly = out;
    }
    for d in down {
        // divide exactly by x^d − 1: p_i = q_{i−d} − q_i, so q_i = q_{i−d} − p_i from the bottom
        let d = d as usize;
        let qn = poly.len() - d;
        let mut q = vec![0i64; qn];
        for i in 0..qn {
            let below = if i >= d { q[i - d] } else { 0 };
            q[i] = below - poly[i];
        }
        poly = q;
    }
    poly
}

/// The field `Q(ζ_n)` in its power basis.
#[derive(Clone, Debug)]
pub struct CycField {
    /// n
    pub n: u64,
    /// φ(n), the dimension.
    pub phi: usize,
    /// Φ_n without its leading term: `(degree, coefficient)`, non-zero coefficients only.
    tail: Vec<(usize, i64)>,
}

/// An element of `Q(ζ_n)`: integer power-basis coefficients (basis `1, ζ, …, ζ^{φ(n)−1}`,
/// reduced mod Φ_n, hence canonical), stored sparsely: only the non-zero ones, by increasing
/// exponent. The coefficient list is shared (cloning a number is a reference count increment:
/// a table stores classes² of them).
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Cyclotomic {
    /// The field: `Q(ζ_n)`.
    pub n: u64,
    /// `(k, c_k)` with `c_k ≠ 0`, `k < φ(n)`, increasing k.
    terms: Arc<[(u32, i64)]>,
}

impl CycField {
    /// `Q(ζ_n)`, n ≥ 1.
    pub fn new(n: u64) -> Self {
        let poly = cyclotomic_polynomial(n);
        let phi = poly.len() - 1;
        debug_assert_eq!(phi as u64, euler_phi(n));
        let tail = poly[..phi]
            .iter()
            .enumerate()
            .filter(|(_, &c)| c != 0)
            .map(|(k, &c)| (k, c))
            .collect();
        CycField { n, phi, tail }
    }
    /// The element `Σ_k dense[k] ζ^k` (any length), reduced.
    pub fn from_dense(&self, dense: &[i64]) -> Cyclotomic {
        self.from_terms(
            dense
                .iter()
                .enumerate()
                .filter(|(_, &x)| x != 0)
                .map(|(k, &x)| (k as u64, x)),
        )
    }
    /// The element `Σ c ζ^k` over the given `(k, c)` (any exponents, repeats allowed), reduced.
    pub fn from_terms(&self, terms: impl IntoIterator<Item = (u64, i64)>) -> Cyclotomic {
        let n = self.n as usize;
        let mut dense = vec![0i64; n];
        let mut top = 0usize;
        for (k, c) in terms {
            if c != 0 {
                let k = (k % self.n) as usize;
                dense[k] += c;
                top = top.max(k);
            }
        }
        self.reduce_dense(dense, top)
    }
    /// Reduces `Σ_k dense[k] ζ^k` (length n, entries above `top` zero) modulo Φ_n, from the
    /// top exponent down: `ζ^t = −Σ tail_j ζ^{t−φ+j}` only lowers exponents.
    fn reduce_dense(&self, mut dense: Vec<i64>, top: usize) -> Cyclotomic {
        let phi = self.phi;
        if top >= phi {
            for t in (phi..=top).rev() {
                let c = dense[t];
                if c == 0 {
                    continue;
                }
                dense[t] = 0;
                let base = t - phi;
                for &(j, pj) in &self.tail {
                    dense[base + j] -= c * pj;
                }
            }
        }
        Cyclotomic {
            n: self.n,
            terms: dense[..phi.min(top + 1)]
                .iter()
                .enumerate()
                .filter(|(_, &c)| c != 0)
                .map(|(k, &c)| (k as u32, c))
                .collect(),
        }
    }
    /// The integer `q`.
    pub fn int(&self, q: i64) -> Cyclotomic {
        Cyclotomic {
            n: self.n,
            terms: if q == 0 {
                Arc::new([])
            } else {
                Arc::new([(0, q)])
            },
        }
    }
    /// `ζ_n^k`.
    pub fn root(&self, k: u64) -> Cyclotomic {
        self.from_terms([(k, 1)])
    }
    /// `ζ · a`.
    pub fn mul_zeta(&self, a: &Cyclotomic) -> Cyclotomic {
        let phi = self.phi as u32;
        if a.terms.last().is_none_or(|&(k, _)| k + 1 < phi) {
            return Cyclotomic {
                n: self.n,
                terms: a.terms.iter().map(|&(k, c)| (k + 1, c)).collect(),
            };
        }
        self.from_terms(a.terms.iter().map(|&(k, c)| (k as u64 + 1, c)))
    }
    /// All powers `ζ^0, …, ζ^{n−1}`, reduced.
    pub fn all_roots(&self) -> Vec<Cyclotomic> {
        let mut out = Vec::with_capacity(self.n as usize);
        let mut cur = self.int(1);
        for _ in 0..self.n {
            let next = self.mul_zeta(&cur);
            out.push(cur);
            cur = next;
        }
        out
    }
    /// `Σ c ζ^k` over the given `(k, c)` (k any exponent), from the table `roots` of all
    /// reduced powers ([`Self::all_roots`] of this field): a sum of reduced vectors, no
    /// reduction modulo Φ_n (cheaper than [`Self::from_terms`] when n has several prime factors).
    pub fn sum_of_roots(
        &self,
        roots: &[Cyclotomic],
        terms: impl IntoIterator<Item = (u64, i64)>,
    ) -> Cyclotomic {
        debug_assert_eq!(roots.len() as u64, self.n);
        let mut dense = vec![0i64; self.phi];
        for (k, c) in terms {
            if c != 0 {
                for &(j, x) in roots[(k % self.n) as usize].terms.iter() {
                    dense[j as usize] += c * x;
                }
            }
        }
        Cyclotomic {
            n: self.n,
            terms: dense
                .iter()
                .enumerate()
                .filter(|(_, &c)| c != 0)
                .map(|(k, &c)| (k as u32, c))
                .collect(),
        }
    }
    fn merge(&self, a: &Cyclotomic, b: &Cyclotomic, sign: i64) -> Cyclotomic {
        let (x, y) = (&a.terms, &b.terms);
        let mut out = Vec::with_capacity(x.len() + y.len());
        let (mut i, mut j) = (0, 0);
        while i < x.len() || j < y.len() {
            if j == y.len() || (i < x.len() && x[i].0 < y[j].0) {
                out.push(x[i]);
                i += 1;
            } else if i == x.len() || y[j].0 < x[i].0 {
                out.push((y[j].0, sign * y[j].1));
                j += 1;
            } else {
                let c = x[i].1 + sign * y[j].1;
                if c != 0 {
                    out.push((x[i].0, c));
                }
                i += 1;
                j += 1;
            }
        }
        Cyclotomic {
            n: self.n,
            terms: out.into(),
        }
    }
    /// `a + b`.
    pub fn add(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        self.merge(a, b, 1)
    }
    /// `a − b`.
    pub fn sub(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        self.merge(a, b, -1)
    }
    /// `q · a` for an integer q.
    pub fn scale(&self, a: &Cyclotomic, q: i64) -> Cyclotomic {
        Cyclotomic {
            n: self.n,
            terms: if q == 0 {
                Arc::new([])
            } else {
                a.terms.iter().map(|&(k, c)| (k, c * q)).collect()
            },
        }
    }
    /// Whether `q · a = b`, exactly (no allocation, no overflow: compared in 128 bits).
    pub fn is_scaled(&self, a: &Cyclotomic, q: i64, b: &Cyclotomic) -> bool {
        if q == 0 || a.terms.is_empty() {
            return b.terms.is_empty();
        }
        a.terms.len() == b.terms.len()
            && a.terms
                .iter()
                .zip(b.terms.iter())
                .all(|(&(i, x), &(j, y))| i == j && i128::from(x) * i128::from(q) == i128::from(y))
    }
    /// `a · b`.
    pub fn mul(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        if let Some(q) = a.as_integer() {
            return self.scale(b, q);
        }
        if let Some(q) = b.as_integer() {
            return self.scale(a, q);
        }
        let n = self.n as usize;
        let mut dense = vec![0i64; n];
        let mut top = 0usize;
        for &(i, x) in a.terms.iter() {
            for &(j, y) in b.terms.iter() {
                let k = (i as usize + j as usize) % n;
                dense[k] += x * y;
                top = top.max(k);
            }
        }
        self.reduce_dense(dense, top)
    }
    /// The image under the Galois automorphism `ζ ↦ ζ^t` (t coprime to n).
    pub fn galois(&self, a: &Cyclotomic, t: u64) -> Cyclotomic {
        let n = self.n;
        self.from_terms(a.terms.iter().map(|&(k, c)| ((k as u64 * t) % n, c)))
    }
    /// The complex conjugate.
    pub fn conj(&self, a: &Cyclotomic) -> Cyclotomic {
        self.galois(a, self.n - 1)
    }

    /// `a` (an element of `Q(ζ_m)`, m | n) as an element of this field, through
    /// `ζ_m = ζ_n^{n/m}`; `None` if m does not divide n.
    pub fn embed(&self, a: &Cyclotomic) -> Option<Cyclotomic> {
        if a.n == 0 || self.n % a.n != 0 {
            return None;
        }
        let f = self.n / a.n;
        Some(self.from_terms(a.terms.iter().map(|&(k, c)| (k as u64 * f, c))))
    }

    /// `Σ c · ζ^r · a` over the given `(a, r, c)` (every `a` in this field), exactly, with one
    /// reduction modulo Φ_n at the end; `None` if an intermediate integer leaves the `i64` range.
    pub fn sum_rotated<'a>(
        &self,
        terms: impl IntoIterator<Item = (&'a Cyclotomic, u64, i64)>,
    ) -> Option<Cyclotomic> {
        let n = self.n as usize;
        let mut dense = vec![0i64; n];
        let mut top = 0usize;
        for (a, r, c) in terms {
            debug_assert_eq!(a.n, self.n);
            if c == 0 {
                continue;
            }
            for &(k, x) in a.terms.iter() {
                let j = (k as usize + (r % self.n) as usize) % n;
                dense[j] = dense[j].checked_add(x.checked_mul(c)?)?;
                top = top.max(j);
            }
        }
        Some(self.reduce_dense(dense, top))
    }

    /// Whether `a` is real (exact: equal to its complex conjugate).
    pub fn is_real(&self, a: &Cyclotomic) -> bool {
        self.conj(a) == *a
    }

    /// The sign of a real `a`: `Some(1)`, `Some(−1)` or `Some(0)`, certified (exact zero and
    /// reality tests, then a floating-point value with a rigorous bound on its rounding error);
    /// `None` if `a` is not real or the float cannot decide.
    pub fn real_sign(&self, a: &Cyclotomic) -> Option<i32> {
        if !self.is_real(a) {
            return None;
        }
        if a.is_zero() {
            return Some(0);
        }
        let mut re = 0.0;
        let mut bound = 1e-300;
        for &(k, c) in a.terms.iter() {
            re += c as f64 * (2.0 * std::f64::consts::PI * k as f64 / self.n as f64).cos();
            // each term c·cos(2πk/n) carries an error below |c|·1e-14 (cos, product, sum)
            bound += (c as f64).abs() * 1e-14;
        }
        if re > bound {
            Some(1)
        } else if re < -bound {
            Some(-1)
        } else {
            None
        }
    }

    /// Parses GAP cyclotomic notation (sums of terms `c`, `c*E(m)^k`, `E(m)`, `-E(m)^k`, …)
    /// into this field; `Err` on bad syntax or an `E(m)` with m not dividing n.
    pub fn parse_gap(&self, s: &str) -> Result<Cyclotomic, GroupError> {
        let bad = |msg: &str| GroupError::Spec(format!("cyclotomic `{s}`: {msg}"));
        let t: String = s.chars().filter(|c| !c.is_whitespace()).collect();
        if t.is_empty() {
            return Err(bad("empty"));
        }
        let mut terms = Vec::new();
        let bytes = t.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            let mut sign = 1i64;
            if bytes[i] == b'+' || bytes[i] == b'-' {
                if bytes[i] == b'-' {
                    sign = -1;
                }
                i += 1;
            }
            let start = i;
            // a '-' inside E(...)^k never occurs (exponents are positive)
            while i < bytes.len() && bytes[i] != b'+' && bytes[i] != b'-' {
                i += 1;
            }
            let (coef, exp) = self.parse_gap_term(&t[start..i], &bad)?;
            terms.push((exp, sign * coef));
        }
        Ok(self.from_terms(terms))
    }

    /// One term `c`, `c*E(m)^k`, `E(m)^k` or `E(m)`: (coefficient, exponent of ζ_n).
    fn parse_gap_term(
        &self,
        term: &str,
        bad: &dyn Fn(&str) -> GroupError,
    ) -> Result<(i64, u64), GroupError> {
        if term.is_empty() {
            return Err(bad("empty term"));
        }
        let (coef, root) = match term.split_once('*') {
            Some((c, r)) => (
                c.parse::<i64>().map_err(|_| bad("bad coefficient"))?,
                Some(r),
            ),
            None if term.starts_with("E(") => (1, Some(term)),
            None => (term.parse::<i64>().map_err(|_| bad("bad integer"))?, None),
        };
        let Some(r) = root else {
            return Ok((coef, 0));
        };
        let r = r.strip_prefix("E(").ok_or_else(|| bad("expected E(m)"))?;
        let (mstr, rest) = r.split_once(')').ok_or_else(|| bad("missing ')'"))?;
        let m: u64 = mstr.parse().map_err(|_| bad("bad E(m)"))?;
        let k: u64 = if rest.is_empty() {
            1
        } else {
            rest.strip_prefix('^')
                .ok_or_else(|| bad("expected ^k"))?
                .parse()
                .map_err(|_| bad("bad exponent"))?
        };
        if m == 0 || self.n % m != 0 {
            return Err(bad(&format!("E({m}) is not in Q(ζ_{})", self.n)));
        }
        Ok((coef, (k % m) * (self.n / m)))
    }
}

impl Cyclotomic {
    /// `Some(q)` if the number is the integer q.
    pub fn as_integer(&self) -> Option<i64> {
        match &*self.terms {
            [] => Some(0),
            [(0, q)] => Some(*q),
            _ => None,
        }
    }
    /// Whether the number is zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The non-zero power-basis coefficients `(k, c_k)` (number = Σ c_k ζ_n^k, k < φ(n)),
    /// by increasing k.
    pub fn terms(&self) -> &[(u32, i64)] {
        &self.terms
    }
    /// All power-basis coefficients `c_0, …, c_{φ(n)−1}` (dense).
    pub fn coefficients(&self) -> Vec<i64> {
        let mut c = vec![0i64; euler_phi(self.n) as usize];
        for &(k, x) in self.terms.iter() {
            c[k as usize] = x;
        }
        c
    }
    /// The L1 norm of the power-basis coefficients (bounds |σ(z)| for every embedding σ).
    pub fn l1_norm(&self) -> u128 {
        self.terms
            .iter()
            .map(|&(_, c)| c.unsigned_abs() as u128)
            .sum()
    }
    /// A floating-point approximation `(re, im)` (not rigorous; for display).
    pub fn to_f64(&self) -> (f64, f64) {
        let mut re = 0.0;
        let mut im = 0.0;
        for &(k, x) in self.terms.iter() {
            let t = 2.0 * std::f64::consts::PI * k as f64 / self.n as f64;
            re += x as f64 * t.cos();
            im += x as f64 * t.sin();
        }
        let clean = |v: f64| if v.abs() < 1e-12 { 0.0 } else { v };
        (clean(re), clean(im))
    }
    /// The GAP normal form: conductor N and Zumbroich coefficients indexed by exponent 0..N−1.
    pub fn gap_normal_form(&self) -> (u64, Vec<i64>) {
        let len = self.terms.last().map_or(1, |&(k, _)| k as usize + 1);
        let mut d = vec![0i64; len];
        for &(k, x) in self.terms.iter() {
            d[k as usize] = x;
        }
        gap_normal_form(self.n, &d)
    }
    /// The number as GAP prints it (`E(5)^2+E(5)^3`, `-E(3)^2`, `-1`).
    pub fn to_gap_string(&self) -> String {
        let (n, z) = self.gap_normal_form();
        gap_string(n, &z)
    }
    /// GAP's order of cyclotomics (see the module documentation).
    pub fn gap_cmp(&self, other: &Cyclotomic) -> Ordering {
        let (na, a) = self.gap_normal_form();
        let (nb, b) = other.gap_normal_form();
        gap_cmp_forms(na, &a, nb, &b)
    }
}

/// Compares two GAP normal forms in GAP's order.
pub fn gap_cmp_forms(na: u64, a: &[i64], nb: u64, b: &[i64]) -> Ordering {
    na.cmp(&nb).then_with(|| {
        let len = a.len().max(b.len());
        for k in 0..len {
            let x = a.get(k).copied().unwrap_or(0);
            let y = b.get(k).copied().unwrap_or(0);
            if x != y {
                return x.cmp(&y);
            }
        }
        Ordering::Equal
    })
}

fn modinv(a: u64, m: u64) -> u64 {
    // m ≥ 1, gcd(a, m) = 1
    if m == 1 {
        return 0;
    }
    let (mut t, mut newt) = (0i64, 1i64);
    let (mut r, mut newr) = (m as i64, (a % m) as i64);
    while newr != 0 {
        let q = r / newr;
        (t, newt) = (newt, t - q * newt);
        (r, newr) = (newr, r - q * newr);
    }
    t.rem_euclid(m as i64) as u64
}

/// Conductor and Zumbroich coefficients (dense over exponents 0..N−1) of `Σ_k dense[k] ζ_n^k`.
pub fn gap_normal_form(n: u64, dense: &[i64]) -> (u64, Vec<i64>) {
    let mut v = vec![0i64; n as usize];
    for (k, &x) in dense.iter().enumerate() {
        v[k % n as usize] += x;
    }
    let (mut n, mut v) = odd_half_field(n, v);
    if n == 1 {
        return (1, v);
    }
    zumbroich_convert(n, &mut v);
    // reduce the conductor while possible
    while n > 1 {
        match smaller_conductor(n, &v) {
            Some((m, w)) => (n, v) = (m, w),
            None => break,
        }
    }
    if n == 1 {
        return (1, vec![v[0]]);
    }
    (n, v)
}

/// Q(ζ_{2r}) = Q(ζ_r) for odd r: ζ_{2r}^k = (−1)^k ζ_r^{k/2 mod r}; other n unchanged.
fn odd_half_field(n: u64, v: Vec<i64>) -> (u64, Vec<i64>) {
    if n % 4 != 2 {
        return (n, v);
    }
    let r = n / 2;
    let h = modinv(2, r);
    let mut w = vec![0i64; r as usize];
    for (k, &x) in v.iter().enumerate() {
        if x != 0 {
            let s = if k % 2 == 1 { -x } else { x };
            w[((k as u64 * h) % r) as usize] += s;
        }
    }
    (r, w)
}

/// One step down from conductor N (Zumbroich coefficients `v`): the number in Q(ζ_{N/p}) for
/// the first prime p of N that allows it, with its coefficients there; `None` if N is minimal.
fn smaller_conductor(n: u64, v: &[i64]) -> Option<(u64, Vec<i64>)> {
    for (p, a) in factor(n) {
        if a >= 2 {
            // p² | N: in Q(ζ_{N/p}) iff only exponents divisible by p occur
            if v.iter()
                .enumerate()
                .all(|(k, &x)| x == 0 || k as u64 % p == 0)
            {
                let mut w = vec![0i64; (n / p) as usize];
                for (k, &x) in v.iter().enumerate() {
                    if x != 0 {
                        w[k / p as usize] = x;
                    }
                }
                return Some((n / p, w));
            }
        } else if p == 2 {
            // N ≡ 2 mod 4 after a reduction: every basis exponent is even
            let mut w = vec![0i64; (n / 2) as usize];
            for (k, &x) in v.iter().enumerate() {
                if x != 0 {
                    debug_assert!(k % 2 == 0);
                    w[k / 2] += x;
                }
            }
            return Some((n / 2, w));
        } else if let Some(w) = drop_simple_odd_prime(n, v, p) {
            return Some((n / p, w));
        }
    }
    None
}

/// p ∥ N, p odd: the number lies in Q(ζ_{N/p}) iff its coefficients are constant along each
/// coset k + (N/p)Z of the non-basis representatives; then its coefficients there.
fn drop_simple_odd_prime(n: u64, v: &[i64], p: u64) -> Option<Vec<i64>> {
    let step = (n / p) as usize;
    let mut w = vec![0i64; (n / p) as usize];
    for k0 in (0..n as usize).filter(|&k0| k0 as u64 % p == 0) {
        // k0 ranges over the non-basis representatives (u = 0)
        let first = v[(k0 + step) % n as usize];
        if (1..p as usize).any(|j| v[(k0 + j * step) % n as usize] != first) {
            return None;
        }
        w[k0 / p as usize] = -first;
    }
    Some(w)
}

/// Rewrites `v` (dense over exponents mod n, n ≢ 2 mod 4) in the Zumbroich basis of Q(ζ_n).
fn zumbroich_convert(n: u64, v: &mut [i64]) {
    for (p, a) in factor(n) {
        let pa = p.pow(a);
        let r = n / pa;
        let rinv = modinv(r % pa, pa);
        let step = (n / p) as usize;
        let top = pa / p; // p^{a−1}
        for k in 0..n as usize {
            let x = v[k];
            if x == 0 {
                continue;
            }
            let u = (k as u64 % pa) * rinv % pa;
            if p == 2 {
                if u >= top {
                    v[k] = 0;
                    v[(k + step) % n as usize] -= x;
                }
            } else {
                // u = c·p^{a−1} + w with w balanced mod p^{a−1}; basis iff c ≠ 0
                let w = u % top;
                let w_bal = if w > top / 2 {
                    w as i64 - top as i64
                } else {
                    w as i64
                };
                let c = ((u as i64 - w_bal).rem_euclid(pa as i64) as u64) / top;
                if c == 0 {
                    v[k] = 0;
                    for j in 1..p as usize {
                        v[(k + j * step) % n as usize] -= x;
                    }
                }
            }
        }
    }
}

/// GAP's printing of a normal form.
pub fn gap_string(n: u64, z: &[i64]) -> String {
    if n == 1 {
        return z[0].to_string();
    }
    let mut s = String::new();
    for (k, &c) in z.iter().enumerate() {
        if c == 0 {
            continue;
        }
        let term = if k == 0 {
            c.abs().to_string()
        } else {
            let e = if k == 1 {
                format!("E({n})")
            } else {
                format!("E({n})^{k}")
            };
            if c.abs() == 1 {
                e
            } else {
                format!("{}*{e}", c.abs())
            }
        };
        if c < 0 {
            s.push('-');
        } else if !s.is_empty() {
            s.push('+');
        }
        s.push_str(&term);
    }
    if s.is_empty() {
        s.push('0');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gap_strings() {
        let f5 = CycField::new(5);
        let a = f5.add(&f5.root(2), &f5.root(3));
        assert_eq!(a.to_gap_string(), "E(5)^2+E(5)^3");
        let f3 = CycField::new(3);
        assert_eq!(f3.scale(&f3.root(2), -1).to_gap_string(), "-E(3)^2");
        // 1 + ζ3 + ζ3² = 0 ; ζ3 + ζ3² = −1
        assert_eq!(f3.add(&f3.root(1), &f3.root(2)).to_gap_string(), "-1");
        // in Q(ζ_12): ζ_12^4 = ζ_3
        let f12 = CycField::new(12);
        assert_eq!(f12.root(4).to_gap_string(), "E(3)");
        assert_eq!(f12.root(3).to_gap_string(), "E(4)");
        assert_eq!(f12.root(6).to_gap_string(), "-1");
        // ζ_6 = −ζ_3²
        let f6 = CycField::new(6);
        assert_eq!(f6.root(1).to_gap_string(), "-E(3)^2");
        // i + 1
        let f4 = CycField::new(4);
        assert_eq!(f4.add(&f4.int(1), &f4.root(1)).to_gap_string(), "1+E(4)");
        // ζ_15^5 = ζ_3 stays E(3); a genuine E(15) element
        let f15 = CycField::new(15);
        assert_eq!(f15.root(5).to_gap_string(), "E(3)");
        assert_eq!(f15.root(1).to_gap_string(), "E(15)");
        // Q(ζ_8): sqrt(2) = ζ8 − ζ8³ = E(8)-E(8)^3
        let f8 = CycField::new(8);
        assert_eq!(
            f8.sub(&f8.root(1), &f8.root(3)).to_gap_string(),
            "E(8)-E(8)^3"
        );
        // ζ_9^3 = E(3); ζ_9 = E(9)? (1 is not a basis exponent of 9: basis 2..7)
        let f9 = CycField::new(9);
        assert_eq!(f9.root(3).to_gap_string(), "E(3)");
        assert_eq!(f9.root(1).to_gap_string(), "-E(9)^4-E(9)^7");
        assert_eq!(f9.root(2).to_gap_string(), "E(9)^2");
    }

    #[test]
    fn gap_order_e3() {
        let f3 = CycField::new(3);
        assert_eq!(f3.root(2).gap_cmp(&f3.root(1)), Ordering::Less);
        assert_eq!(f3.int(1).gap_cmp(&f3.root(1)), Ordering::Less);
        assert_eq!(f3.int(-1).gap_cmp(&f3.int(1)), Ordering::Less);
    }
}

#[cfg(test)]
mod poly_tests {
    use super::*;

    /// x^n − 1 = Π_{d | n} Φ_d(x), for every n ≤ 300 (and the degree is φ(n)).
    #[test]
    fn cyclotomic_polynomials_multiply_to_x_n_minus_1() {
        for n in 1..=300u64 {
            let mut prod = vec![1i64];
            for d in (1..=n).filter(|d| n % d == 0) {
                let f = cyclotomic_polynomial(d);
                assert_eq!(f.len() as u64 - 1, euler_phi(d));
                let mut out = vec![0i64; prod.len() + f.len() - 1];
                for (i, &a) in prod.iter().enumerate() {
                    for (j, &b) in f.iter().enumerate() {
                        out[i + j] += a * b;
                    }
                }
                prod = out;
            }
            let mut want = vec![0i64; n as usize + 1];
            want[0] = -1;
            want[n as usize] = 1;
            assert_eq!(prod, want, "n = {n}");
        }
    }

    /// Sparse arithmetic agrees with the defining relations: ζ^n = 1, ζ^{n/2} = −1,
    /// Σ_k ζ^k = 0, and ζ^a ζ^b = ζ^{a+b}.
    #[test]
    fn sparse_roots() {
        for n in [1u64, 2, 3, 4, 12, 30, 100, 210, 1000, 1999] {
            let f = CycField::new(n);
            let roots = f.all_roots();
            assert_eq!(f.mul_zeta(&roots[n as usize - 1]), f.int(1));
            if n % 2 == 0 {
                assert_eq!(roots[n as usize / 2], f.int(-1));
            }
            let sum = roots.iter().fold(f.int(0), |acc, x| f.add(&acc, x));
            assert_eq!(sum, f.int(if n == 1 { 1 } else { 0 }));
            for (a, b) in [(1u64, 2u64), (n / 2, n / 3 + 1), (n - 1, n - 1)] {
                let (a, b) = (a % n, b % n);
                assert_eq!(
                    f.mul(&roots[a as usize], &roots[b as usize]),
                    roots[((a + b) % n) as usize]
                );
                assert_eq!(f.root(a + b), roots[((a + b) % n) as usize]);
            }
            assert_eq!(
                f.conj(&roots[1 % n as usize]),
                roots[(n as usize - 1) % n as usize]
            );
        }
    }

    /// Φ_n for small n (moved from the degree stage's former `Cyclo` type).
    #[test]
    fn cyclotomic_polynomials() {
        assert_eq!(cyclotomic_polynomial(1), vec![-1, 1]);
        assert_eq!(cyclotomic_polynomial(2), vec![1, 1]);
        assert_eq!(cyclotomic_polynomial(4), vec![1, 0, 1]);
        assert_eq!(cyclotomic_polynomial(6), vec![1, -1, 1]);
        assert_eq!(cyclotomic_polynomial(12), vec![1, 0, -1, 0, 1]);
    }

    /// GAP notation parses exactly; integrality is decided exactly (1 + ζ3 + ζ3² = 0,
    /// ζ3 + ζ3² = −1, ζ4 is not an integer); E(5) is not in Q(ζ_12).
    #[test]
    fn parse_gap_and_integrality() {
        let f12 = CycField::new(12);
        let f3 = CycField::new(3);
        let f4 = CycField::new(4);
        assert_eq!(f12.parse_gap("E(3)+E(3)^2").unwrap().as_integer(), Some(-1));
        assert_eq!(f3.parse_gap("1+E(3)+E(3)^2").unwrap().as_integer(), Some(0));
        assert_eq!(f4.parse_gap("E(4)").unwrap().as_integer(), None);
        assert_eq!(f4.parse_gap("-2*E(4)^2").unwrap().as_integer(), Some(2));
        assert_eq!(
            CycField::new(1).parse_gap("-3").unwrap().as_integer(),
            Some(-3)
        );
        assert!(f12.parse_gap("E(5)").is_err());
        assert!(f12.parse_gap("").is_err());
        assert!(f12.parse_gap("2*X").is_err());
        for s in ["E(5)^2+E(5)^3", "-E(3)^2", "1+E(4)"] {
            let n = if s.contains("E(5)") {
                5
            } else if s.contains("E(3)") {
                3
            } else {
                4
            };
            assert_eq!(CycField::new(n).parse_gap(s).unwrap().to_gap_string(), s);
        }
    }

    /// Embedding, rotated sums and certified signs.
    #[test]
    fn embed_sum_rotated_and_signs() {
        let f12 = CycField::new(12);
        let f3 = CycField::new(3);
        // ζ3 ↦ ζ12^4
        assert_eq!(f12.embed(&f3.root(1)).unwrap(), f12.root(4));
        assert!(f3.embed(&f12.root(1)).is_none());
        // Σ_{j<12} ζ^j = 0, and 1·ζ^3 + 1·ζ^9 = 0
        let one = f12.int(1);
        let s = f12.sum_rotated((0..12).map(|j| (&one, j, 1))).unwrap();
        assert!(s.is_zero());
        assert!(f12
            .sum_rotated([(&one, 3, 1), (&one, 9, 1)])
            .unwrap()
            .is_zero());
        // ζ + ζ⁻¹ = 2 cos(π/6) > 0, ζ^5 + ζ^7 < 0, ζ real? no
        let c = f12.add(&f12.root(1), &f12.root(11));
        assert_eq!(f12.real_sign(&c), Some(1));
        let d = f12.add(&f12.root(5), &f12.root(7));
        assert_eq!(f12.real_sign(&d), Some(-1));
        assert_eq!(f12.real_sign(&f12.root(1)), None);
        assert_eq!(f12.real_sign(&f12.int(0)), Some(0));
    }
}
