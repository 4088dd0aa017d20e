//! Exact integer arithmetic shared by the group and degree stages: gcd, lcm, factorisation,
//! Euler's φ, prime powers (one copy each; `u64`, overflow checks on in every profile).

/// Greatest common divisor.
pub fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

/// Least common multiple (panics on u64 overflow: impossible for the orders handled here).
pub fn lcm(a: u64, b: u64) -> u64 {
    if a == 0 || b == 0 {
        return 0;
    }
    (a / gcd(a, b)).checked_mul(b).expect("lcm overflows u64")
}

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

/// Whether n = p^a for a prime p and a ≥ 1.
pub fn is_prime_power(mut n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut p = 2;
    while p * p <= n {
        if n % p == 0 {
            while n % p == 0 {
                n /= p;
            }
            return n == 1;
        }
        p += 1;
    }
    true
}
