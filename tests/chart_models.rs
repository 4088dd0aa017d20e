//! Charts of the seed models against other certified machinery: the UAV chart along α at a = 1
//! must agree with `certify global`'s stability windows (critical sets, crossings and anchor
//! counts — a different proof), and the chart's command line writes a certificate, CSV and SVG
//! that verify and parse.

mod common;

use hopfcert::model::number::parse_exact;
use hopfcert::spectrum::chart::{ChartOptions, ChartSpec};
use hopfcert::workflow::chart::{chart_stability, parse_axis};
use hopfcert::workflow::global::{certify_global, GlobalOptions};
use rug::Rational;

fn q(s: &str) -> Rational {
    parse_exact(s).unwrap()
}

#[test]
fn uav_chart_along_alpha_agrees_with_the_stability_windows() {
    let model = hopfcert::model::default_model();
    let global = certify_global(
        &model,
        &GlobalOptions {
            alpha_max: Some(q("12")),
        },
    )
    .unwrap();
    let windows = global.result.unwrap().claim;
    // α ∈ [0, 12] in 24 cells; a ∈ [1, 1 + 1/256] (a thin band containing the model's a = 1)
    let spec = ChartSpec {
        x: parse_axis("alpha=0:12:24", "--x").unwrap(),
        y: parse_axis("a=1:1.00390625:1", "--y").unwrap(),
        alpha: None,
        components: Vec::new(),
    };
    let out = chart_stability(&model, &spec, &ChartOptions::default()).unwrap();
    assert!(hopfcert::verify::verify_certificate(&out.certificate).ok());
    let claim = out.claim().unwrap();
    // the leaves whose a-range contains a = 1 (quadtree leaves may hold only a > 1)
    let at_one: Vec<_> = claim.cells.iter().filter(|c| q(&c.y[0]) == 1).collect();
    let mut seen = std::collections::BTreeSet::new();
    for cell in &at_one {
        let [a0, a1] = [q(&cell.x[0]), q(&cell.x[1])];
        let Some(k) = cell.unstable else { continue };
        let w = windows
            .windows
            .iter()
            .find(|w| q(&w.alpha[0]) <= a0 && a1 <= q(&w.alpha[1]))
            .unwrap_or_else(|| panic!("counted cell α ∈ [{a0}, {a1}] meets a critical α"));
        assert_eq!(k, w.unstable_roots, "cell α ∈ [{a0}, {a1}]");
        seen.insert(k);
    }
    // every window is represented: 0, 4, 10, 12 roots in Re λ > 0
    assert_eq!(seen.into_iter().collect::<Vec<_>>(), vec![0, 4, 10, 12]);
    for c in &windows.critical_alphas {
        let mid = (q(&c.alpha[0]) + q(&c.alpha[1])) / 2u32;
        let covered = claim
            .cells
            .iter()
            .any(|cell| cell.unstable.is_none() && q(&cell.x[0]) <= mid && mid <= q(&cell.x[1]));
        assert!(
            covered,
            "critical α {:?} is not in a boundary cell",
            c.alpha
        );
    }
}

#[test]
fn chart_command_writes_certificate_csv_and_svg() {
    let dir = common::tmp("chart-cli");
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("chart.json");
    let csv = dir.join("chart.csv");
    let svg = dir.join("chart.svg");
    let (code, _, err) = common::run(&[
        "chart",
        &common::root("examples/hayes.toml"),
        "--x",
        "a=-2:1:4",
        "--y",
        "b=-3:1:4",
        "--depth",
        "1",
        "-o",
        cert.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("cells counted"), "{err}");
    let (code, out, _) = common::run(&["verify", cert.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("a_lo,a_hi,b_lo,b_hi,unstable"));
    assert!(lines.all(|l| l.split(',').count() == 5));
    let pic = std::fs::read_to_string(&svg).unwrap();
    for label in ["<svg", "\na\n", "\nb\n", "k = 0", "boundary"] {
        assert!(pic.contains(label), "the SVG lacks {label:?}");
    }
}

#[test]
fn chart_command_rejects_bad_input() {
    let hayes = common::root("examples/hayes.toml");
    for (args, what) in [
        (vec!["--x", "tau=-1:1:2", "--y", "b=0:1:2"], "delay"),
        (vec!["--x", "a=0:1:2", "--y", "b=0:1"], "NAME=LO:HI:N"),
        (
            vec![
                "--x",
                "a=0:1:2",
                "--y",
                "b=0:1:2",
                "--what",
                "double-hopf",
                "--n-max",
                "0",
            ],
            "--n-max must be 1 to",
        ),
        (
            vec!["--x", "a=0:1:2", "--y", "b=0:1:2", "--component", "V7"],
            "no component",
        ),
    ] {
        let mut full = vec!["chart", hayes.as_str()];
        full.extend(args);
        let (code, _, err) = common::run(&full);
        assert_eq!(code, 2, "{full:?}: {err}");
        assert!(err.contains(what), "{full:?}: {err}");
    }
}
