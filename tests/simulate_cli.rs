//! `hopfcert simulate` end to end: CSV format, plots, and clear errors on bad input.

mod common;
use common::{bin, success, tmp, words};

use hopfcert::simulate::{Dde, History, Kind, Konst, System};

#[test]
fn csv_has_header_rows_and_final_time() {
    let out = tmp("uav.csv");
    let svg = tmp("uav.svg");
    let png = tmp("uav.png");
    success(
        bin()
            .args(words(
                "simulate --alpha 6.2 --t-end 3.05 --dt 0.5 --perturb noise:1e-3:3",
            ))
            .arg("-o")
            .arg(&out)
            .arg("--plot")
            .arg(&svg),
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "t,x1,x2,x3,x4,x5,x6");
    // rows at 0, 0.5, …, 3.0 and the final 3.05
    assert_eq!(lines.len(), 1 + 7 + 1);
    assert!(lines.last().unwrap().starts_with("3.05,"));
    assert!(lines[1..].iter().all(|l| l.split(',').count() == 7));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("<svg") && s.contains("x1"));
    success(
        bin()
            .args(words(
                "simulate --alpha 6.2 --t-end 2 --history const:0.01,0,0,0,0,-0.01",
            ))
            .arg("--plot")
            .arg(&png),
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

#[test]
fn verified_csv_has_enclosure_columns_containing_the_midpoint() {
    let out = tmp("ver.csv");
    success(
        bin()
            .args(words(
                "simulate --alpha 6 --t-end 1 --dt 0.25 --verified --step 0.0625",
            ))
            .args(["--history", "const:0.1,0,-0.1,0,0.05,0"])
            .arg("-o")
            .arg(&out),
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("t,x1,x2,x3,x4,x5,x6,x1_lo,x1_hi,x2_lo"));
    assert_eq!(lines.len(), 6);
    for l in &lines[1..] {
        let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
        for i in 0..6 {
            let (x, lo, hi) = (v[1 + i], v[7 + 2 * i], v[8 + 2 * i]);
            assert!(lo <= x && x <= hi && hi - lo < 1e-8, "{l}");
        }
    }
}

fn model_file(name: &str, body: &str) -> std::path::PathBuf {
    let p = tmp(name);
    std::fs::write(&p, body).unwrap();
    p
}

fn expect_bad(args: &[&str], model: Option<&std::path::Path>, needle: &str) {
    let mut c = bin();
    c.arg("simulate");
    if let Some(m) = model {
        c.arg(m);
    }
    let out = c.args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(needle), "expected '{needle}' in: {err}");
}

const NEUTRAL: &str = r#"
name = "neutral pair"
kind = "neutral"
[parameters]
a = "0.5"
b = "0.2"
gamma = "GAMMA"
tau1 = "0.5"
tau2 = "TAU2"
[network]
agents = 2
symmetry = ["(1,2)"]
coupling = [["0", "0.1"], ["0.1", "0"]]
[[component]]
name = "V0"
mu = "0.1"
[[component]]
name = "V1"
mu = "-0.1"
"#;

#[test]
fn bad_input_gives_clear_errors() {
    let base = ["--alpha", "0.2", "--t-end", "1"];
    let m = model_file(
        "g.toml",
        &NEUTRAL.replace("GAMMA", "1.2").replace("TAU2", "2"),
    );
    expect_bad(&base, Some(&m), "|gamma|");
    let m = model_file(
        "n.toml",
        &NEUTRAL.replace("GAMMA", "0.2").replace("TAU2", "-2"),
    );
    expect_bad(&base, Some(&m), "must be > 0");
    let ok = model_file(
        "ok.toml",
        &NEUTRAL.replace("GAMMA", "0.2").replace("TAU2", "2"),
    );
    expect_bad(
        &["--alpha", "0.2", "--t-end", "1", "--history", "const:1,2,3"],
        Some(&ok),
        "3 values but the system has 2 agents",
    );
    expect_bad(
        &["--alpha", "6", "--t-end", "1", "--history", "const:1,2"],
        None,
        "2 values but the system has 6 agents",
    );
    expect_bad(
        &["--alpha", "6", "--t-end", "1", "--perturb", "noise:abc"],
        None,
        "noise",
    );
    expect_bad(&["--alpha", "x", "--t-end", "1"], None, "--alpha");
    expect_bad(&["--alpha", "6", "--t-end", "-1"], None, "--t-end");
    // the neutral model runs when |gamma| < 1
    success(
        bin()
            .arg("simulate")
            .arg(&ok)
            .args(words("--alpha 0.2 --t-end 3 --history const:0.1,-0.1")),
    );
}

#[test]
fn library_rejects_bad_systems() {
    let mut s = System::uav_octahedron();
    s.kind = Kind::Neutral;
    s.gamma = Konst::exact(1.0);
    s.tau1 = Konst::exact(0.5);
    let e = s.validate().unwrap_err().to_string();
    assert!(e.contains("|gamma| < 1"), "{e}");
    let mut s = System::uav_octahedron();
    s.tau = Konst::exact(-1.0);
    assert!(s.validate().unwrap_err().to_string().contains("positive"));
    let d = Dde::wright(Konst::exact(1.0)).unwrap();
    let e = hopfcert::simulate::sample(
        &d,
        &History::constant(vec![0.0, 1.0]),
        1.0,
        0.1,
        &Default::default(),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("2 components but the system has 1"),
        "{e}"
    );
}

#[test]
fn experiment_branches_command_reports_patterns() {
    // exactly symmetric starts keep their pattern once the amplitude has settled (t ≈ 600);
    // at t = 150 it is still growing and no pattern is claimed
    let out = success(bin().args(words(
        "experiment branches --component V2 --t-end 600 --noise 0 --window 50",
    )));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("verdicts: standing 1/3, travelling 1/3, twisted 1/3"),
        "{text}"
    );
    let out = success(bin().args(words(
        "experiment branches --component V2 --t-end 150 --noise 0 --window 50",
    )));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("verdicts: not settled 3/3"), "{text}");
    assert!(text.contains("amplitude still growing"), "{text}");
    let out = bin()
        .args(words(
            "experiment branches --component V2 --t-end 100 --seeds 1 --json",
        ))
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["runs"].as_array().unwrap().len(), 3);
    assert_eq!(v["group_order"], 24);
    // bad input: unknown component, missing patterns for another component
    let out = bin()
        .args(words("experiment branches --component V9"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = bin()
        .args(words("experiment branches --component V3"))
        .args(words("--t-end 5 --window 10"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--window <= --t-end"));
}

#[test]
fn incommensurate_delays_use_the_adaptive_path() {
    let m = model_file(
        "incomm.toml",
        &NEUTRAL
            .replace("GAMMA", "0.2")
            .replace("TAU2", "1.41421356237")
            .replace("neutral\"", "pseudoneutral\""),
    );
    let out = bin()
        .arg("simulate")
        .arg(&m)
        .args(words(
            "--alpha 0.5 --t-end 4 --dt 1 --history const:0.1,-0.05",
        ))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("adaptive"), "{err}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.lines().count(), 1 + 5);
}

#[test]
fn pattern_perturbation_selects_the_branch() {
    // exactly symmetric standing-wave start, the degree stage's representative of the orbit:
    // {1,3} against {2,4,5,6} at half the amplitude (the built-in (−1,−1,−1,−1,2,2) up to symmetry)
    let out = success(bin().args(words(
        "simulate --alpha 6.2 --t-end 60 --dt 60 --perturb pattern:standing:0.05",
    )));
    let text = String::from_utf8_lossy(&out.stdout);
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    assert!(
        (last[1] - last[3]).abs() < 1e-9
            && (last[2] - last[4]).abs() < 1e-9
            && (last[2] - last[5]).abs() < 1e-9
            && (last[5] - last[6]).abs() < 1e-9,
        "{last:?}"
    );
    assert!(
        (last[1] + 2.0 * last[2]).abs() < 0.2 * last[1].abs() + 1e-9,
        "{last:?}"
    );
    let out = bin()
        .args(words(
            "simulate --alpha 6.2 --t-end 1 --perturb pattern:spiral",
        ))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("standing, twisted, travelling"));
}

#[test]
fn phase_portrait_plot() {
    let svg = tmp("phase.svg");
    success(
        bin()
            .args(words(
                "simulate --alpha 6.2 --t-end 20 --perturb pattern:travelling --phase 1,2 -o",
            ))
            .arg(tmp("phase.csv"))
            .arg("--plot")
            .arg(&svg),
    );
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("<svg") && s.contains("x2"));
    let out = bin()
        .args(words("simulate --alpha 6.2 --t-end 1 --phase 1,9 --plot"))
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn other_odd_nonlinearities_run() {
    // f = sin, h = atan, g = tanh on the neutral pair (model nonlinearity keys)
    let body = NEUTRAL.replace("GAMMA", "0.2").replace("TAU2", "2")
        + "[nonlinearity]\nf = \"sin\"\nh = \"atan\"\ng = \"tanh\"\n";
    let m = model_file("odd.toml", &body);
    let out = success(bin().arg("simulate").arg(&m).args(words(
        "--alpha 0.3 --t-end 5 --dt 5 --history const:0.5,-0.2",
    )));
    // the same system with linear nonlinearities differs (the shapes are used)
    let lin = model_file(
        "lin.toml",
        &(NEUTRAL.replace("GAMMA", "0.2").replace("TAU2", "2")
            + "[nonlinearity]\nf = \"linear\"\nh = \"linear\"\ng = \"linear\"\n"),
    );
    let out2 = bin()
        .arg("simulate")
        .arg(&lin)
        .args(words(
            "--alpha 0.3 --t-end 5 --dt 5 --history const:0.5,-0.2",
        ))
        .output()
        .unwrap();
    assert!(out2.status.success());
    assert_ne!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out2.stdout)
    );
}

#[test]
fn the_three_methods_agree() {
    let mut rows = vec![];
    for m in ["grid", "adaptive", "rk"] {
        let out = bin()
            .args([
                "simulate",
                "--alpha",
                "6.2",
                "--t-end",
                "20",
                "--dt",
                "20",
                "--perturb",
                "noise:1e-2:5",
                "--method",
                m,
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{m}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let last: Vec<f64> = text
            .lines()
            .last()
            .unwrap()
            .split(',')
            .map(|s| s.parse().unwrap())
            .collect();
        rows.push(last);
    }
    for r in &rows[1..] {
        for (a, b) in rows[0].iter().zip(r) {
            assert!((a - b).abs() < 1e-8, "{a} vs {b}");
        }
    }
    let out = bin()
        .args(words("simulate --alpha 6 --t-end 1 --method euler"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn lost_enclosure_is_not_certified_exit_1() {
    let out = bin()
        .args(words(
            "simulate --alpha 6.2 --t-end 3 --verified --step 0.5 --history const:1,0,0,0,0,0",
        ))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not certified"));
    // a step that does not divide the delay is bad input
    let out = bin()
        .args(words("simulate --alpha 6 --t-end 1 --verified --step 0.3"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not divide"));
}
