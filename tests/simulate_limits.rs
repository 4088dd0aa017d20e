//! Bad input and limits of `hopfcert simulate` and `experiment branches` (issue 12, found by
//! fuzzing the command line): extreme steps, coupling strengths, delays, horizons and output
//! spacings fail fast with exit 2 and a message naming the option and the cap
//! (`--max-steps`, `--max-memory`), or run within the caps; never a panic (exit 101).

mod common;
use common::{bin, tmp, words};

use proptest::prelude::*;
use std::process::Stdio;
use std::time::{Duration, Instant};

/// Runs hopfcert with `args`, killing it after `limit`; (exit code, stderr, elapsed).
fn timed(args: &[String], limit: Duration) -> (i32, String, Duration) {
    let start = Instant::now();
    let mut child = bin()
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run hopfcert");
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                use std::io::Read;
                let _ = e.read_to_string(&mut err);
            }
            return (status.code().unwrap_or(-1), err, start.elapsed());
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("hopfcert {args:?} ran longer than {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn strings(line: &str) -> Vec<String> {
    words(line).into_iter().map(String::from).collect()
}

/// Asserts exit 2 within a few seconds and that stderr names every word of `names`.
fn rejects(args: Vec<String>, names: &[&str]) {
    // generous bounds (the machine may be loaded): the failure mode is a run of minutes
    let (code, err, took) = timed(&args, Duration::from_secs(60));
    assert_eq!(code, 2, "{args:?}: exit {code}, stderr {err}");
    for n in names {
        assert!(err.contains(n), "{args:?}: stderr does not name {n}: {err}");
    }
    assert!(took < Duration::from_secs(30), "{args:?} took {took:?}");
}

/// The embedded UAV model with tau replaced.
fn model_with_tau(name: &str, tau: &str) -> String {
    let text = std::fs::read_to_string(common::root("examples/uav_octahedron.toml")).unwrap();
    assert!(text.contains("tau = \"1\""));
    let p = tmp(name);
    std::fs::write(&p, text.replace("tau = \"1\"", &format!("tau = \"{tau}\""))).unwrap();
    p.display().to_string()
}

#[test]
fn tiny_step_is_a_clear_error() {
    rejects(
        strings("simulate --alpha 6 --t-end 10 --step 1e-300"),
        &["--step", "--max-memory"],
    );
}

#[test]
fn huge_alpha_is_a_clear_error() {
    rejects(
        strings("simulate --alpha 1e300 --t-end 10"),
        &["--alpha", "--max-"],
    );
}

#[test]
fn huge_delay_is_a_clear_error() {
    let m = model_with_tau("tau_huge.toml", "1e300");
    let mut a = strings("simulate --alpha 6 --t-end 10");
    a.insert(1, m);
    rejects(a, &["tau", "--max-memory"]);
}

#[test]
fn tiny_delay_is_a_clear_error() {
    let m = model_with_tau("tau_tiny.toml", "1e-300");
    let mut a = strings("simulate --alpha 6 --t-end 10");
    a.insert(1, m);
    rejects(a, &["tau", "--max-steps"]);
}

#[test]
fn long_horizon_is_a_clear_error() {
    rejects(
        strings("simulate --alpha 6 --t-end 1e12"),
        &["--t-end", "--max-steps 10000000"],
    );
    rejects(
        strings("simulate --alpha 6 --t-end 1e12 --verified"),
        &["--t-end", "--max-steps 10000000"],
    );
    for m in ["adaptive", "rk"] {
        rejects(
            strings(&format!(
                "simulate --alpha 6 --t-end 1e12 --method {m} --step 0.01"
            )),
            &["--t-end", "--max-steps"],
        );
    }
}

#[test]
fn tiny_output_spacing_is_a_clear_error() {
    rejects(
        strings("simulate --alpha 6 --t-end 10 --dt 1e-12"),
        &["--dt", "--max-memory 2.000 GiB"],
    );
}

#[test]
fn memory_blow_up_is_a_clear_error() {
    rejects(
        strings("simulate --alpha 1e7 --t-end 1"),
        &["--alpha", "--max-memory"],
    );
}

#[test]
fn caps_are_options() {
    // a normal run is under the default caps; a small cap rejects it, naming the cap
    let (code, err, _) = timed(
        &strings("simulate --alpha 6 --t-end 10"),
        Duration::from_secs(60),
    );
    assert_eq!(code, 0, "{err}");
    rejects(
        strings("simulate --alpha 6 --t-end 10 --max-steps 100"),
        &["--max-steps 100"],
    );
    rejects(
        strings("simulate --alpha 6 --t-end 10 --max-memory 1K"),
        &["--max-memory"],
    );
    // variable-step runs stop at the cap while running
    rejects(
        strings("simulate --alpha 6 --t-end 1000 --method rk --max-steps 50"),
        &["--max-steps 50"],
    );
    rejects(
        strings("simulate --alpha 6 --t-end 1 --max-steps 0"),
        &["--max-steps"],
    );
    rejects(
        strings("simulate --alpha 6 --t-end 1 --max-memory lots"),
        &["--max-memory"],
    );
}

#[test]
fn long_branch_experiment_is_a_clear_error() {
    rejects(
        strings("experiment branches --component V2 --t-end 1e9"),
        &["--t-end", "--max-"],
    );
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|e| 10f64.powf(e))
}

fn extreme_or(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => log_uniform(lo, hi),
        1 => prop::sample::select(vec![lo, hi, 1e-300, 1e300, f64::MIN_POSITIVE, f64::MAX]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    /// Random extreme options under small caps: never a panic, always done in bounded time.
    #[test]
    fn options_never_panic(
        alpha in extreme_or(1e-6, 1e12),
        t_end in extreme_or(1e-6, 1e12),
        step in prop::option::of(extreme_or(1e-12, 1e3)),
        dt in prop::option::of(extreme_or(1e-12, 1e6)),
        method in prop::sample::select(vec!["", "--verified", "--method adaptive", "--method rk", "--method grid"]),
    ) {
        let mut a = strings(&format!(
            "simulate --alpha {alpha:e} --t-end {t_end:e} --max-steps 20000 --max-memory 64M {method}"
        ));
        if let Some(h) = step {
            a.extend(["--step".to_string(), format!("{h:e}")]);
        }
        if let Some(d) = dt {
            a.extend(["--dt".to_string(), format!("{d:e}")]);
        }
        let (code, err, took) = timed(&a, Duration::from_secs(90));
        prop_assert!(code == 0 || code == 1 || code == 2, "{:?}: exit {}, {}", a, code, err);
        prop_assert!(!err.contains("panicked"), "{:?}: {}", a, err);
        prop_assert!(took < Duration::from_secs(90), "{:?} took {:?}", a, took);
    }
}
