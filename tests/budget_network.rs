//! Bounded time while reading a large network (issue 13 item 8): deriving the components of a
//! 200-agent D200 ring (its group, character table and 101 isotypic projectors) checks
//! `--max-time` between steps and stops with "not certified: budget exhausted … while reading
//! the input", naming the step (the same name the progress display shows as its stage), exit 1
//! and no certificate.

mod common;

use std::time::Instant;

/// The ring of `n` agents of `benches/rings.rs`: rotation (1,…,n) and reflection i ↔ n+2−i,
/// nearest-neighbour coupling 1/4 (distributed kind).
fn ring(n: usize) -> String {
    let rot: Vec<String> = (1..=n).map(|i| i.to_string()).collect();
    let refl: String = (2..=n)
        .filter(|&i| i < n + 2 - i)
        .map(|i| format!("({i},{})", n + 2 - i))
        .collect();
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let r: Vec<&str> = (0..n)
                .map(|j| match j == (i + 1) % n || j == (i + n - 1) % n {
                    true => "\"1/4\"",
                    false => "\"0\"",
                })
                .collect();
            format!("  [{}],", r.join(", "))
        })
        .collect();
    format!(
        "name = \"ring of {n}\"\nkind = \"distributed\"\n[parameters]\na = \"1\"\nb = \"1\"\n\
         tau = \"1\"\n[network]\nagents = {n}\nsymmetry = [\"({})\", \"{refl}\"]\n\
         coupling = [\n{}\n]\n",
        rot.join(","),
        rows.join("\n")
    )
}

fn ring_file(n: usize) -> String {
    let path = common::tmp(&format!("budget_ring{n}.toml"));
    std::fs::write(&path, ring(n)).unwrap();
    path.display().to_string()
}

#[test]
fn a_tiny_budget_stops_while_reading_the_network() {
    let model = ring_file(200);
    let out = common::tmp("budget_ring200.json");
    let _ = std::fs::remove_file(&out);
    let t0 = Instant::now();
    let (code, text, err) = common::run(&[
        "certify",
        "all",
        &model,
        "-o",
        out.to_str().unwrap(),
        "--max-time",
        "0.001",
    ]);
    assert!(t0.elapsed().as_secs() < 60, "took {:?}", t0.elapsed());
    assert_eq!(code, 1, "{text}{err}");
    assert!(
        err.contains(
            "not certified: budget exhausted (--max-time 0.001 s) while reading the input"
        ),
        "{err}"
    );
    assert!(err.contains("200-agent network"), "{err}");
    assert!(!out.exists(), "a certificate was written");
}

/// Without a budget the same reading finishes (the watch only stops; it changes nothing): a
/// smaller ring's components are the ones of D_N on the ring, ⌊N/2⌋ + 1 of them.
#[test]
fn without_a_budget_the_network_is_read() {
    let model = ring_file(12);
    let (code, text, err) = common::run(&["model", "show", &model]);
    assert_eq!(code, 0, "{text}{err}");
    let m = hopfcert::model::load(std::path::Path::new(&model)).unwrap();
    assert_eq!(m.components.len(), 12 / 2 + 1);
}
