//! Benchmarks of the critical set (issue targets, §6), printed as figures:
//! - 1000 critical points of UAV V2 certified at double precision (target < 0.1 s);
//! - 100 critical points of UAV V2 certified to 30 digits (target < 0.1 s), against the mpmath
//!   anchor (0.28 s when measured for the issue; non-rigorous, hand-derived starting guesses),
//!   run in the same bench when `python3 -c "import mpmath"` works.
//!
//! `cargo bench --bench critical`

use std::process::Command;
use std::time::{Duration, Instant};

use hopfcert::model;
use hopfcert::spectrum::report::{certify_component, Options};
use hopfcert::spectrum::Range;

/// The best of `reps` runs (the machine is shared; the minimum is the least disturbed figure).
fn best<F: FnMut()>(reps: usize, mut f: F) -> Duration {
    let mut b = Duration::MAX;
    for _ in 0..reps {
        let t = Instant::now();
        f();
        b = b.min(t.elapsed());
    }
    b
}

fn run(count: usize, digits: Option<u32>, crossing: bool) -> Duration {
    let m = model::default_model();
    let comp = m.component("V2").expect("V2").clone();
    let opts = Options { digits, crossing };
    best(5, || {
        let r = certify_component(&m, &comp, Range::Count(count), &opts).expect("certified");
        assert_eq!(r.points.len(), count);
        assert!(r.problems.is_empty());
    })
}

fn mpmath_anchor() -> Option<f64> {
    let ok = Command::new("python3")
        .args(["-c", "import mpmath"])
        .output()
        .ok()?
        .status
        .success();
    if !ok {
        return None;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/mpmath_anchor.py");
    let mut best: Option<f64> = None;
    for _ in 0..3 {
        let o = Command::new("python3").arg(script).output().ok()?;
        let t: f64 = String::from_utf8_lossy(&o.stdout)
            .lines()
            .last()?
            .trim()
            .parse()
            .ok()?;
        best = Some(best.map_or(t, |b| b.min(t)));
    }
    best
}

fn main() {
    // `cargo test --benches` runs benches with `--test`-like flags; keep that quick
    let quick = std::env::args().any(|a| a == "--test");
    let (n1, n2) = if quick { (50, 10) } else { (1000, 100) };
    println!(
        "critical set of UAV V2 (distributed kind), best of 5 runs, {} threads",
        rayon::current_num_threads()
    );
    let t = run(n1, None, false);
    println!("  {n1:>5} critical points, double precision, Krawczyk + completeness: {:>9.3} ms  (target < 100 ms for 1000)", t.as_secs_f64() * 1e3);
    let t = run(n1, None, true);
    println!(
        "  {n1:>5} critical points, double precision, with crossings:          {:>9.3} ms",
        t.as_secs_f64() * 1e3
    );
    let t30 = run(n2, Some(30), false);
    println!("  {n2:>5} critical points, 30 digits (MPFR), Krawczyk + completeness:   {:>9.3} ms  (target < 100 ms for 100)", t30.as_secs_f64() * 1e3);
    let t30c = run(n2, Some(30), true);
    println!(
        "  {n2:>5} critical points, 30 digits (MPFR), with crossings:          {:>9.3} ms",
        t30c.as_secs_f64() * 1e3
    );
    if let Ok(l) = std::fs::read_to_string("/proc/loadavg") {
        println!(
            "  load average (1, 5, 15 min): {}",
            l.split_whitespace().take(3).collect::<Vec<_>>().join(" ")
        );
    }
    if quick {
        return;
    }
    match mpmath_anchor() {
        Some(a) => println!(
            "  mpmath anchor (100 points, 30 digits, non-rigorous, this machine): {:>9.3} ms  → hopfcert is {:.1}× faster (rigorous)",
            a * 1e3,
            a / t30.as_secs_f64()
        ),
        None => println!("  mpmath anchor skipped: `python3 -c \"import mpmath\"` does not work here (pip install mpmath)"),
    }
}
