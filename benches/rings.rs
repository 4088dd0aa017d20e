//! Growth of the whole certificate with the size of the symmetry group: `certify all` (stability,
//! 12 critical points per component, degree claims) and `verify` on rings of N agents with D_N
//! symmetry (distributed kind, a = b = τ = 1, nearest-neighbour coupling 1/4), N = 10 … 160.
//! Target (issue 10 §4): N = 80 in < 2 s. Run: `cargo bench --bench rings`.

use std::time::Instant;

use hopfcert::workflow::certify::{certify_all, AllOptions};

/// The ring model of `n` agents: rotation (1,…,n) and reflection i ↔ n+2−i.
fn ring(n: usize) -> String {
    let rot: Vec<String> = (1..=n).map(|i| i.to_string()).collect();
    let refl: String = (2..=n)
        .filter(|&i| i < n + 2 - i)
        .map(|i| format!("({i},{})", n + 2 - i))
        .collect();
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<&str> = (0..n)
                .map(|j| {
                    if j == (i + 1) % n || j == (i + n - 1) % n {
                        "\"1/4\""
                    } else {
                        "\"0\""
                    }
                })
                .collect();
            format!("  [{}],", r.join(", "))
        })
        .collect();
    format!(
        "name = \"ring of {n}\"\nkind = \"distributed\"\n[parameters]\na = \"1\"\nb = \"1\"\ntau = \"1\"\n\
         [network]\nagents = {n}\nsymmetry = [\"({})\", \"{refl}\"]\ncoupling = [\n{}\n]\n",
        rot.join(","),
        rows.join("\n")
    )
}

/// The ring sizes: `RINGS=10,80` in the environment picks some (for profiling), else all.
fn sizes() -> Vec<usize> {
    std::env::var("RINGS")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![10, 20, 40, 80, 160])
}

fn main() {
    println!("rings: certify all + verify (release, this machine)");
    println!(
        "{:>5} {:>8} {:>12} {:>10} {:>10} {:>9}",
        "N", "claims", "certify (s)", "verify (s)", "total (s)", "× N=10"
    );
    let mut base = None;
    for n in sizes() {
        let text = ring(n);
        let t0 = Instant::now();
        let model = hopfcert::model::parse_str(&text, "ring").expect("ring model");
        let out = certify_all(&model, &AllOptions::default());
        let t1 = t0.elapsed().as_secs_f64();
        let t = Instant::now();
        let report = hopfcert::verify::verify_certificate(&out.certificate);
        let t2 = t.elapsed().as_secs_f64();
        assert!(out.certified() && report.ok(), "ring {n} not certified");
        let total = t1 + t2;
        let b = *base.get_or_insert(total);
        println!(
            "{n:>5} {:>8} {t1:>12.3} {t2:>10.3} {total:>10.3} {:>9.1}",
            out.certificate.claims.len(),
            total / b
        );
        if n == 80 {
            println!(
                "      target N = 80 certify all < 2 s: {:.3} s ({})",
                t1,
                if t1 < 2.0 { "met" } else { "NOT met" }
            );
        }
    }
}
