//! Benchmark: the QPmR benchmark's 139 roots in [−10,7]×[0,200] (counted in [−10,7]×[−1/128,200],
//! see tests/roots_qpmr.rs for why that is the same count), certified by the argument principle.
//! Anchor: QPmR (heuristic) takes 202 ms for this count (issue 2, §6); target < 50 ms.
//!
//! Prints the median wall time over repeated runs (parallel and sequential), the process CPU time,
//! the ratio to the 202 ms anchor, the number of pieces and evaluations, and the time `verify`
//! takes to re-walk the recorded subdivision. Run with `cargo bench --bench roots`.

use std::time::Instant;

use hopfcert::charfn::RatInterval;
use hopfcert::model::parse_str;
use hopfcert::spectrum::roots::{count_in_rect, CountOptions, Rect};
use hopfcert::verify::roots::check_root_count;
use rug::Rational;

const QPMR_MS: f64 = 202.0;

const MODEL: &str = r#"
name = "QPmR benchmark"
kind = "quasipolynomial"
[[term]]
coeff = "1.5"
power = 3
[[term]]
coeff = "0.2"
power = 2
[[term]]
coeff = "20.1"
[[term]]
coeff = "1"
power = 3
tau = "1.3"
[[term]]
coeff = "-2.1"
power = 1
tau = "1.3"
[[term]]
coeff = "3.2"
power = 1
tau = "3.5"
[[term]]
coeff = "1.4"
tau = "4.3"
"#;

/// CPU time of the whole process (all threads), in seconds, from /proc (Linux); None elsewhere.
fn process_cpu() -> Option<f64> {
    let mut total = 0u64;
    for t in std::fs::read_dir("/proc/self/task").ok()? {
        let s = std::fs::read_to_string(t.ok()?.path().join("schedstat")).ok()?;
        total += s.split_whitespace().next()?.parse::<u64>().ok()?;
    }
    Some(total as f64 * 1e-9)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let model = parse_str(MODEL, "bench").expect("model");
    let comp = &model.components[0];
    let f = model.charfn(comp);
    let rect = Rect::parse("-10,7,-1/128,200").expect("rect");
    let alpha = RatInterval::point(Rational::new());
    let runs = 15;
    for parallel in [true, false] {
        let opts = CountOptions {
            parallel,
            ..CountOptions::default()
        };
        let _ = count_in_rect(&f, &alpha, &rect, &opts); // warm-up (rayon pool, caches)
        let mut wall = Vec::new();
        let cpu0 = process_cpu();
        let mut last = None;
        for _ in 0..runs {
            let t = Instant::now();
            let c = count_in_rect(&f, &alpha, &rect, &opts).expect("certified");
            wall.push(t.elapsed().as_secs_f64() * 1e3);
            last = Some(c);
        }
        let cpu_ms = match (cpu0, process_cpu()) {
            (Some(a), Some(b)) => Some((b - a) * 1e3 / runs as f64),
            _ => None,
        };
        let cpu = match cpu_ms {
            Some(x) => format!(
                "{x:.1} ms ({})",
                if x < 50.0 { "< 50 ms" } else { "≥ 50 ms" }
            ),
            None => "n/a".into(),
        };
        let c = last.expect("runs > 0");
        assert_eq!(c.count, 139);
        let med = median(wall);
        println!(
            "roots/qpmr_139 ({}): {:.1} ms median wall over {runs} runs (wall target < 50 ms: {}), \
             CPU {cpu} per run; ratio of wall to QPmR's 202 ms: {:.3}; {} pieces, {} evaluations",
            if parallel { "rayon" } else { "1 thread" },
            med,
            if med < 50.0 { "met" } else { "NOT met" },
            med / QPMR_MS,
            c.pieces(),
            c.evaluations
        );
        if parallel {
            let claim = c.to_claim(&comp.name);
            let t = Instant::now();
            check_root_count(&claim, &model).expect("verifies");
            println!(
                "roots/qpmr_139 verify (re-walk of the stored subdivision): {:.1} ms",
                t.elapsed().as_secs_f64() * 1e3
            );
        }
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "machine: {} cores available, load average {} (wall times grow with the load; \
         CPU time does not)",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        load.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    );
}
