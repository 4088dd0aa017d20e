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

use std::cmp::Ordering;

/// Euler's φ.
pub fn euler_phi(n: u64) -> u64 {
    factor(n)
        .iter()
        .fold(1, |acc, &(p, a)| acc * (p - 1) * p.pow(a - 1))
}

/// Prime factorisation `[(p, a)]`, increasing p.
pub fn factor(mut n: u64) -> Vec<(u64, u32)> {
    let mut out = Vec::new();
    let mut p = 2;
    while p * p <= n {
        if n % p == 0 {
            let mut a = 0;
            while n % p == 0 {
                n /= p;
                a += 1;
            }
            out.push((p, a));
        }
        p += 1;
    }
    if n > 1 {
        out.push((n, 1));
    }
    out
}

/// The cyclotomic polynomial Φ_n, coefficients from degree 0 (monic, integer).
pub fn cyclotomic_polynomial(n: u64) -> Vec<i64> {
    // Φ_n = (x^n − 1) / Π_{d | n, d < n} Φ_d
    let mut num = vec![0i64; n as usize + 1];
    num[0] = -1;
    num[n as usize] = 1;
    for d in 1..n {
        if n % d == 0 {
            let den = cyclotomic_polynomial(d);
            num = poly_div_exact(&num, &den);
        }
    }
    num
}

fn poly_div_exact(num: &[i64], den: &[i64]) -> Vec<i64> {
    let mut r = num.to_vec();
    let dn = den.len() - 1;
    let qn = r.len() - 1 - dn;
    let mut q = vec![0i64; qn + 1];
    for i in (0..=qn).rev() {
        let c = r[i + dn]; // den is monic
        q[i] = c;
        for (j, &dj) in den.iter().enumerate() {
            r[i + j] -= c * dj;
        }
    }
    debug_assert!(r.iter().all(|&x| x == 0));
    q
}

/// The field `Q(ζ_n)` in its power basis.
#[derive(Clone, Debug)]
pub struct CycField {
    /// n
    pub n: u64,
    /// φ(n), the dimension.
    pub phi: usize,
    poly: Vec<i64>,
}

/// An element of `Q(ζ_n)` with integer power-basis coefficients (length φ(n)), canonical.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Cyclotomic {
    /// The field: `Q(ζ_n)`.
    pub n: u64,
    /// Power-basis coefficients, reduced mod Φ_n.
    pub c: Vec<i64>,
}

impl CycField {
    /// `Q(ζ_n)`, n ≥ 1.
    pub fn new(n: u64) -> Self {
        let poly = cyclotomic_polynomial(n);
        CycField {
            n,
            phi: poly.len() - 1,
            poly,
        }
    }
    /// The element `Σ_k dense[k] ζ^k` (any length), reduced.
    pub fn from_dense(&self, dense: &[i64]) -> Cyclotomic {
        let n = self.n as usize;
        let mut v = vec![0i64; n.max(self.phi)];
        for (k, &x) in dense.iter().enumerate() {
            v[k % n] += x;
        }
        self.reduce(v)
    }
    fn reduce(&self, mut v: Vec<i64>) -> Cyclotomic {
        let phi = self.phi;
        for i in (phi..v.len()).rev() {
            let c = v[i];
            if c != 0 {
                for j in 0..=phi {
                    v[i - phi + j] -= c * self.poly[j];
                }
            }
        }
        v.truncate(phi);
        Cyclotomic { n: self.n, c: v }
    }
    /// The integer `q`.
    pub fn int(&self, q: i64) -> Cyclotomic {
        let mut c = vec![0; self.phi];
        c[0] = q;
        Cyclotomic { n: self.n, c }
    }
    /// `ζ_n^k`.
    pub fn root(&self, k: u64) -> Cyclotomic {
        let mut d = vec![0i64; self.n as usize];
        d[(k % self.n) as usize] = 1;
        self.from_dense(&d)
    }
    /// `a + b`.
    pub fn add(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        Cyclotomic {
            n: self.n,
            c: a.c.iter().zip(&b.c).map(|(x, y)| x + y).collect(),
        }
    }
    /// `a − b`.
    pub fn sub(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        Cyclotomic {
            n: self.n,
            c: a.c.iter().zip(&b.c).map(|(x, y)| x - y).collect(),
        }
    }
    /// `q · a` for an integer q.
    pub fn scale(&self, a: &Cyclotomic, q: i64) -> Cyclotomic {
        Cyclotomic {
            n: self.n,
            c: a.c.iter().map(|x| x * q).collect(),
        }
    }
    /// `a · b`.
    pub fn mul(&self, a: &Cyclotomic, b: &Cyclotomic) -> Cyclotomic {
        if let Some(q) = a.as_integer() {
            return self.scale(b, q);
        }
        if let Some(q) = b.as_integer() {
            return self.scale(a, q);
        }
        let mut v = vec![0i64; 2 * self.phi];
        for (i, &x) in a.c.iter().enumerate() {
            if x != 0 {
                for (j, &y) in b.c.iter().enumerate() {
                    v[i + j] += x * y;
                }
            }
        }
        self.reduce(v)
    }
    /// The image under the Galois automorphism `ζ ↦ ζ^t` (t coprime to n).
    pub fn galois(&self, a: &Cyclotomic, t: u64) -> Cyclotomic {
        let n = self.n;
        let mut d = vec![0i64; n as usize];
        for (k, &x) in a.c.iter().enumerate() {
            d[((k as u64 * t) % n) as usize] += x;
        }
        self.from_dense(&d)
    }
    /// The complex conjugate.
    pub fn conj(&self, a: &Cyclotomic) -> Cyclotomic {
        self.galois(a, self.n - 1)
    }
}

impl Cyclotomic {
    /// `Some(q)` if the number is the integer q.
    pub fn as_integer(&self) -> Option<i64> {
        if self.c[1..].iter().all(|&x| x == 0) {
            Some(self.c[0])
        } else {
            None
        }
    }
    /// Whether the number is zero.
    pub fn is_zero(&self) -> bool {
        self.c.iter().all(|&x| x == 0)
    }
    /// A floating-point approximation `(re, im)` (not rigorous; for display).
    pub fn to_f64(&self) -> (f64, f64) {
        let mut re = 0.0;
        let mut im = 0.0;
        for (k, &x) in self.c.iter().enumerate() {
            if x != 0 {
                let t = 2.0 * std::f64::consts::PI * k as f64 / self.n as f64;
                re += x as f64 * t.cos();
                im += x as f64 * t.sin();
            }
        }
        let clean = |v: f64| if v.abs() < 1e-12 { 0.0 } else { v };
        (clean(re), clean(im))
    }
    /// The GAP normal form: conductor N and Zumbroich coefficients indexed by exponent 0..N−1.
    pub fn gap_normal_form(&self) -> (u64, Vec<i64>) {
        gap_normal_form(self.n, &self.c)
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
    let mut n = n;
    let mut v = vec![0i64; n as usize];
    for (k, &x) in dense.iter().enumerate() {
        v[k % n as usize] += x;
    }
    // Q(ζ_{2r}) = Q(ζ_r) for odd r: ζ_{2r}^k = (−1)^k ζ_r^{k/2 mod r}
    if n % 4 == 2 {
        let r = n / 2;
        let h = modinv(2, r);
        let mut w = vec![0i64; r as usize];
        for (k, &x) in v.iter().enumerate() {
            if x != 0 {
                let s = if k % 2 == 1 { -x } else { x };
                w[((k as u64 * h) % r) as usize] += s;
            }
        }
        n = r;
        v = w;
    }
    if n == 1 {
        return (1, v);
    }
    zumbroich_convert(n, &mut v);
    // reduce the conductor while possible
    loop {
        let mut changed = false;
        for (p, a) in factor(n) {
            if a >= 2 {
                if v.iter()
                    .enumerate()
                    .all(|(k, &x)| x == 0 || k as u64 % p == 0)
                {
                    let m = n / p;
                    let mut w = vec![0i64; m as usize];
                    for (k, &x) in v.iter().enumerate() {
                        if x != 0 {
                            w[k / p as usize] = x;
                        }
                    }
                    n = m;
                    v = w;
                    changed = true;
                    break;
                }
            } else if p == 2 {
                // N ≡ 2 mod 4 after a reduction: every basis exponent is even
                let m = n / 2;
                let mut w = vec![0i64; m as usize];
                for (k, &x) in v.iter().enumerate() {
                    if x != 0 {
                        debug_assert!(k % 2 == 0);
                        w[k / 2] += x;
                    }
                }
                n = m;
                v = w;
                changed = true;
                break;
            } else {
                // p ∥ N, p odd: in Q(ζ_r) iff constant along each coset k + (N/p)Z
                let step = (n / p) as usize;
                let mut ok = true;
                let mut w = vec![0i64; (n / p) as usize];
                for k0 in 0..n as usize {
                    if k0 as u64 % p != 0 {
                        continue; // k0 ranges over the non-basis representatives (u = 0)
                    }
                    let first = v[(k0 + step) % n as usize];
                    for j in 1..p as usize {
                        if v[(k0 + j * step) % n as usize] != first {
                            ok = false;
                        }
                    }
                    if !ok {
                        break;
                    }
                    w[k0 / p as usize] = -first;
                }
                if ok {
                    n /= p;
                    v = w;
                    changed = true;
                    break;
                }
            }
        }
        if !changed || n == 1 {
            break;
        }
    }
    if n == 1 {
        return (1, vec![v[0]]);
    }
    (n, v)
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
