//! Exact elements of the cyclotomic ring `Z[ζ_n]`, ζ_n = exp(2πi/n), enough to evaluate character
//! sums such as Σ_k χ(k) θ(k) exactly and to decide whether they are rational integers.
//!
//! An element is stored as Σ_j c_j ζ_n^j (j = 0..n−1); this representation is not unique, so
//! equality and integrality are decided by reduction modulo the cyclotomic polynomial Φ_n.

use super::DegreeError;

/// Σ_j coeffs_j ζ_n^j with n = coeffs.len().
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Cyclo {
    pub coeffs: Vec<i64>,
}

impl Cyclo {
    /// Zero in `Z[ζ_n]`.
    pub fn zero(n: u32) -> Self {
        Cyclo {
            coeffs: vec![0; n.max(1) as usize],
        }
    }
    /// The integer c in `Z[ζ_n]`.
    pub fn integer(n: u32, c: i64) -> Self {
        let mut z = Cyclo::zero(n);
        z.coeffs[0] = c;
        z
    }
    /// The modulus n.
    pub fn modulus(&self) -> u32 {
        self.coeffs.len() as u32
    }
    /// The same number in `Z[ζ_m]` for a multiple m of n (errors otherwise).
    pub fn lift(&self, m: u32) -> Result<Cyclo, DegreeError> {
        let n = self.modulus();
        if m % n != 0 {
            return Err(DegreeError::Shape(format!(
                "cannot lift Z[ζ_{n}] to Z[ζ_{m}]"
            )));
        }
        let f = (m / n) as usize;
        let mut out = Cyclo::zero(m);
        for (j, &c) in self.coeffs.iter().enumerate() {
            out.coeffs[j * f] = c;
        }
        Ok(out)
    }
    /// Adds c·ζ_n^j·self into acc (same modulus), exactly.
    pub fn add_scaled_rotated(&self, acc: &mut Cyclo, j: u32, c: i64) -> Result<(), DegreeError> {
        let n = self.coeffs.len();
        for (i, &v) in self.coeffs.iter().enumerate() {
            if v != 0 {
                let t = v.checked_mul(c).ok_or(DegreeError::Overflow)?;
                let k = (i + j as usize) % n;
                acc.coeffs[k] = acc.coeffs[k].checked_add(t).ok_or(DegreeError::Overflow)?;
            }
        }
        Ok(())
    }
    /// The complex conjugate (ζ^j ↦ ζ^{−j}).
    pub fn conj(&self) -> Cyclo {
        let n = self.coeffs.len();
        let mut out = Cyclo::zero(n as u32);
        for (j, &c) in self.coeffs.iter().enumerate() {
            out.coeffs[(n - j) % n] += c;
        }
        out
    }
    /// The canonical form: the remainder modulo Φ_n (coefficients of 1, ζ, …, ζ^{φ(n)−1}).
    pub fn reduced(&self) -> Vec<i64> {
        let n = self.modulus();
        let phi = cyclotomic_polynomial(n);
        poly_rem_monic(&self.coeffs, &phi)
    }
    /// Some(c) if this number is the rational integer c, None otherwise (exact).
    pub fn as_integer(&self) -> Option<i64> {
        let r = self.reduced();
        if r.iter().skip(1).all(|&c| c == 0) {
            Some(r.first().copied().unwrap_or(0))
        } else {
            None
        }
    }
    /// A floating-point approximation (display only; never used in a decision).
    pub fn to_f64(&self) -> (f64, f64) {
        let n = self.coeffs.len() as f64;
        let mut re = 0.0;
        let mut im = 0.0;
        for (j, &c) in self.coeffs.iter().enumerate() {
            let a = 2.0 * std::f64::consts::PI * j as f64 / n;
            re += c as f64 * a.cos();
            im += c as f64 * a.sin();
        }
        (re, im)
    }

    /// Parses GAP cyclotomic notation: sums of terms `c`, `c*E(n)^k`, `E(n)`, `-E(n)^k`, … into
    /// `Z[ζ_m]` for a given m that every E(n) divides (error otherwise or on bad syntax).
    pub fn parse_gap(s: &str, m: u32) -> Result<Cyclo, DegreeError> {
        let bad = |msg: &str| DegreeError::Input(format!("cyclotomic '{s}': {msg}"));
        let t: String = s.chars().filter(|c| !c.is_whitespace()).collect();
        let mut out = Cyclo::zero(m);
        let bytes = t.as_bytes();
        let mut i = 0;
        if t.is_empty() {
            return Err(bad("empty"));
        }
        while i < bytes.len() {
            let mut sign = 1i64;
            if bytes[i] == b'+' || bytes[i] == b'-' {
                if bytes[i] == b'-' {
                    sign = -1;
                }
                i += 1;
            }
            let start = i;
            while i < bytes.len() && bytes[i] != b'+' && bytes[i] != b'-' {
                // a '-' inside E(...)^k never occurs (exponents are positive)
                i += 1;
            }
            let term = &t[start..i];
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
            let exp = match root {
                None => 0u32,
                Some(r) => {
                    let r = r.strip_prefix("E(").ok_or_else(|| bad("expected E(n)"))?;
                    let (nstr, rest) = r.split_once(')').ok_or_else(|| bad("missing ')'"))?;
                    let n: u32 = nstr.parse().map_err(|_| bad("bad E(n)"))?;
                    let k: u32 = if rest.is_empty() {
                        1
                    } else {
                        rest.strip_prefix('^')
                            .ok_or_else(|| bad("expected ^k"))?
                            .parse()
                            .map_err(|_| bad("bad exponent"))?
                    };
                    if n == 0 || m % n != 0 {
                        return Err(bad(&format!("E({n}) is not in Q(ζ_{m})")));
                    }
                    ((k % n) * (m / n)) % m
                }
            };
            out.coeffs[exp as usize] += sign * coef;
        }
        Ok(out)
    }
}

/// The cyclotomic polynomial Φ_n, coefficients from degree 0 up (monic, integer).
pub fn cyclotomic_polynomial(n: u32) -> Vec<i64> {
    // x^n − 1 divided by Φ_d for every proper divisor d of n.
    let mut p = vec![0i64; n as usize + 1];
    p[0] = -1;
    p[n as usize] = 1;
    for d in 1..n {
        if n % d == 0 {
            let q = cyclotomic_polynomial(d);
            p = poly_div_monic_exact(&p, &q);
        }
    }
    p
}

fn poly_div_monic_exact(p: &[i64], q: &[i64]) -> Vec<i64> {
    let dq = q.len() - 1;
    let mut r = p.to_vec();
    let dp = r.len() - 1;
    let mut quo = vec![0i64; dp - dq + 1];
    for i in (0..=dp - dq).rev() {
        let c = r[i + dq];
        quo[i] = c;
        for (j, &qj) in q.iter().enumerate() {
            r[i + j] -= c * qj;
        }
    }
    quo
}

fn poly_rem_monic(p: &[i64], q: &[i64]) -> Vec<i64> {
    let dq = q.len() - 1;
    let mut r = p.to_vec();
    if r.len() <= dq {
        r.resize(dq, 0);
        return r;
    }
    for i in (dq..r.len()).rev() {
        let c = r[i];
        if c != 0 {
            for (j, &qj) in q.iter().enumerate() {
                r[i - dq + j] -= c * qj;
            }
        }
    }
    r.truncate(dq.max(1));
    r
}

impl Cyclo {
    /// self · other in `Z[ζ_n]` (same modulus), exact.
    pub fn mul(&self, other: &Cyclo) -> Result<Cyclo, DegreeError> {
        let n = self.coeffs.len();
        if other.coeffs.len() != n {
            return Err(DegreeError::Shape(
                "multiplying cyclotomics of different moduli".into(),
            ));
        }
        let mut out = Cyclo::zero(n as u32);
        for (i, &a) in self.coeffs.iter().enumerate() {
            if a == 0 {
                continue;
            }
            for (j, &b) in other.coeffs.iter().enumerate() {
                if b != 0 {
                    let t = a.checked_mul(b).ok_or(DegreeError::Overflow)?;
                    let k = (i + j) % n;
                    out.coeffs[k] = out.coeffs[k].checked_add(t).ok_or(DegreeError::Overflow)?;
                }
            }
        }
        Ok(out)
    }
    /// self + other (same modulus), exact.
    pub fn add(&self, other: &Cyclo) -> Result<Cyclo, DegreeError> {
        let mut acc = self.clone();
        other.add_scaled_rotated(&mut acc, 0, 1)?;
        Ok(acc)
    }
    /// True if the number is zero (exact, by reduction modulo Φ_n).
    pub fn is_zero(&self) -> bool {
        self.reduced().iter().all(|&c| c == 0)
    }
    /// True if the number is real (exact: equal to its conjugate).
    pub fn is_real(&self) -> bool {
        let mut d = self.clone();
        self.conj().add_scaled_rotated(&mut d, 0, -1).is_ok() && d.is_zero()
    }
    /// The sign of a real number: Some(1), Some(−1) or Some(0), certified (exact zero test, then a
    /// floating-point value with a rigorous rounding-error bound); None if not real or undecided.
    pub fn real_sign(&self) -> Option<i32> {
        if !self.is_real() {
            return None;
        }
        if self.is_zero() {
            return Some(0);
        }
        let (re, _) = self.to_f64();
        // each term c·cos(2πj/n) carries an error below |c|·1e-14 (cos and the product)
        let bound: f64 = self
            .coeffs
            .iter()
            .map(|&c| (c as f64).abs() * 1e-14)
            .sum::<f64>()
            + 1e-300;
        if re > bound {
            Some(1)
        } else if re < -bound {
            Some(-1)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cyclotomic_polynomials() {
        assert_eq!(cyclotomic_polynomial(1), vec![-1, 1]);
        assert_eq!(cyclotomic_polynomial(2), vec![1, 1]);
        assert_eq!(cyclotomic_polynomial(4), vec![1, 0, 1]);
        assert_eq!(cyclotomic_polynomial(6), vec![1, -1, 1]);
        assert_eq!(cyclotomic_polynomial(12), vec![1, 0, -1, 0, 1]);
    }

    #[test]
    fn integrality() {
        // 1 + ζ3 + ζ3² = 0 ; ζ3 + ζ3² = −1 ; ζ4 is not an integer
        let z = Cyclo::parse_gap("E(3)+E(3)^2", 12).unwrap();
        assert_eq!(z.as_integer(), Some(-1));
        let z = Cyclo::parse_gap("1+E(3)+E(3)^2", 3).unwrap();
        assert_eq!(z.as_integer(), Some(0));
        assert_eq!(Cyclo::parse_gap("E(4)", 4).unwrap().as_integer(), None);
        assert_eq!(
            Cyclo::parse_gap("-2*E(4)^2", 4).unwrap().as_integer(),
            Some(2)
        );
        assert_eq!(Cyclo::parse_gap("-3", 1).unwrap().as_integer(), Some(-3));
        assert!(Cyclo::parse_gap("E(5)", 12).is_err());
    }
}
